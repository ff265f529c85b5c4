// SPDX-License-Identifier: MIT
// Sampling a run into coarse-grained fields, their restart file and their outputs (app layer).
#include "field_sampler.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "graindrag/core/error.hpp"
#include "graindrag/engine/contact_records.hpp"
#include "run_directory.hpp"

namespace graindrag::app {
namespace {

constexpr char sums_magic[8] = {'G', 'D', 'F', 'I', 'E', 'L', 'D', '1'};

std::filesystem::path fields_dir(const std::filesystem::path& run_dir) { return run_dir / "fields"; }

/// World vector → field frame: a rotation by `angle`.
struct Rotation {
    double c = 1.0, s = 0.0;
    [[nodiscard]] Vec2 operator()(Vec2 v) const { return {c * v.x - s * v.y, s * v.x + c * v.y}; }
};

}  // namespace

FieldSampler::FieldSampler(const FieldsParams& params)
    : params_(params),
      grainer_(analysis::FieldGrid::centred(params.half_width_x, params.half_width_y, params.spacing),
               params.kernel_width) {}

std::uint64_t FieldSampler::steps_to_next(std::uint64_t step) const {
    if (step < params_.start_step) return params_.start_step - step;
    return params_.every - (step - params_.start_step) % params_.every;
}

bool FieldSampler::due(std::uint64_t step) const {
    return step >= params_.start_step && (step - params_.start_step) % params_.every == 0;
}

void FieldSampler::sample(const engine::Simulation& sim) {
    const engine::State& s = sim.state();
    const engine::Disks& d = s.disks;
    const engine::Intruder& body = s.intruder;
    const Vec2 origin = body.present ? body.position : Vec2{};
    const Vec2 frame_velocity = body.present ? body.velocity : Vec2{};
    const double angle = body.present ? 0.5 * M_PI - body.angle : 0.0;
    const Rotation to_frame{std::cos(angle), std::sin(angle)};
    const auto place = [&](Vec2 r) { return to_frame(s.box.minimum_image(r, origin)); };

    position_.clear(); velocity_.clear(); mass_.clear();
    for (std::size_t i = 0; i < d.n_mobile; ++i) {
        position_.push_back(place(d.position[i]));
        velocity_.push_back(to_frame(d.velocity[i] - frame_velocity));
        mass_.push_back(1.0 / d.inv_mass[i]);
    }
    end_.clear(); branch_.clear(); force_.clear();
    for (const engine::ContactRecord& c : engine::contact_records(sim.params(), s, sim.neighbor_list())) {
        end_.push_back(place(d.position[c.i]));
        branch_.push_back(to_frame(c.branch));
        force_.push_back(to_frame(c.force));
    }
    grainer_.add({position_, velocity_, mass_, end_, branch_, force_});
    if (grainer_.snapshots() == 1) first_sample_ = s.step;
    last_sample_ = s.step;
}

void FieldSampler::save(const std::filesystem::path& run_dir) const {
    std::filesystem::create_directories(fields_dir(run_dir));
    const auto path = fields_dir(run_dir) / "sums.bin";
    const auto tmp = fields_dir(run_dir) / "sums.bin.tmp";
    {
        std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
        const analysis::FieldGrid& g = grainer_.grid();
        const std::uint64_t head[5] = {g.nx, g.ny, grainer_.snapshots(), first_sample_, last_sample_};
        const double geometry[4] = {g.x0, g.y0, g.spacing, grainer_.width()};
        os.write(sums_magic, sizeof sums_magic);
        os.write(reinterpret_cast<const char*>(head), sizeof head);
        os.write(reinterpret_cast<const char*>(geometry), sizeof geometry);
        const auto& sums = grainer_.sums();
        os.write(reinterpret_cast<const char*>(sums.data()), static_cast<std::streamsize>(sums.size() * sizeof(double)));
        if (!os) throw IoError(fmt::format("{}: write failed", tmp.string()));
    }
    std::filesystem::rename(tmp, path);
}

void FieldSampler::load_if_present(const std::filesystem::path& run_dir) {
    const auto path = fields_dir(run_dir) / "sums.bin";
    if (!std::filesystem::exists(path)) return;
    std::ifstream is(path, std::ios::binary);
    char magic[8];
    std::uint64_t head[5];
    double geometry[4];
    is.read(magic, sizeof magic);
    is.read(reinterpret_cast<char*>(head), sizeof head);
    is.read(reinterpret_cast<char*>(geometry), sizeof geometry);
    if (!is || std::memcmp(magic, sums_magic, sizeof magic) != 0)
        throw IoError(fmt::format("{}: not a graindrag fields accumulator", path.string()));
    const analysis::FieldGrid& g = grainer_.grid();
    if (head[0] != g.nx || head[1] != g.ny || geometry[0] != g.x0 || geometry[1] != g.y0 ||
        geometry[2] != g.spacing || geometry[3] != grainer_.width())
        throw IoError(fmt::format("{}: accumulated on a {}×{} grid (h = {}, w = {}), the config asks for {}×{} "
                                  "(h = {}, w = {}); the [fields] grid keys must not change across a resume",
                                  path.string(), head[0], head[1], geometry[2], geometry[3], g.nx, g.ny,
                                  g.spacing, grainer_.width()));
    std::vector<double> sums(grainer_.sums().size());
    is.read(reinterpret_cast<char*>(sums.data()), static_cast<std::streamsize>(sums.size() * sizeof(double)));
    if (!is) throw IoError(fmt::format("{}: truncated", path.string()));
    grainer_.restore(head[2], std::move(sums));
    first_sample_ = head[3];
    last_sample_ = head[4];
}

void FieldSampler::write(const std::filesystem::path& run_dir, const RunConfig& cfg) const {
    const auto dir = fields_dir(run_dir);
    std::filesystem::create_directories(dir);
    const analysis::CoarseFields f = grainer_.average();
    const analysis::FieldGrid& g = f.grid;
    {
        std::ofstream os(dir / "fields.csv");
        os << "x,y,density,momentum_x,momentum_y,velocity_x,velocity_y,stress_xx,stress_xy,stress_yy,"
              "contact_xx,contact_xy,contact_yy,contact_antisymmetric,kinetic_xx,kinetic_xy,kinetic_yy\n";
        for (std::size_t l = 0; l < g.ny; ++l)
            for (std::size_t k = 0; k < g.nx; ++k) {
                const std::size_t n = l * g.nx + k;
                const Vec2 r = g.node(k, l);
                const SymTensor2 s = f.stress(n), c = f.contact_stress[n], kin = f.kinetic_stress[n];
                os << fmt::format("{:.6g},{:.6g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},"
                                  "{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n",
                                  r.x, r.y, f.density[n], f.momentum[n].x, f.momentum[n].y, f.velocity[n].x,
                                  f.velocity[n].y, s.xx, s.xy, s.yy, c.xx, c.xy, c.yy,
                                  f.contact_stress_antisymmetric[n], kin.xx, kin.xy, kin.yy);
            }
        if (!os) throw IoError(fmt::format("{}: write failed", (dir / "fields.csv").string()));
    }
    {
        // Legacy VTK structured points: ParaView opens it as an image; undefined velocities
        // (no grain within reach of a node) are written as 0 there.
        std::ofstream os(dir / "fields.vtk");
        os << "# vtk DataFile Version 3.0\ngraindrag coarse-grained fields (intruder frame)\nASCII\n"
           << "DATASET STRUCTURED_POINTS\n"
           << fmt::format("DIMENSIONS {} {} 1\nORIGIN {:.9g} {:.9g} 0\nSPACING {:.9g} {:.9g} 1\nPOINT_DATA {}\n",
                          g.nx, g.ny, g.x0, g.y0, g.spacing, g.spacing, g.size());
        os << "SCALARS density double 1\nLOOKUP_TABLE default\n";
        for (std::size_t n = 0; n < g.size(); ++n) os << fmt::format("{:.9g}\n", f.density[n]);
        os << "VECTORS velocity double\n";
        for (std::size_t n = 0; n < g.size(); ++n) {
            const Vec2 u = f.density[n] > 0.0 ? f.velocity[n] : Vec2{};
            os << fmt::format("{:.9g} {:.9g} 0\n", u.x, u.y);
        }
        os << "TENSORS stress double\n";
        for (std::size_t n = 0; n < g.size(); ++n) {
            const SymTensor2 s = f.stress(n);
            os << fmt::format("{:.9g} {:.9g} 0\n{:.9g} {:.9g} 0\n0 0 0\n", s.xx, s.xy, s.xy, s.yy);
        }
        if (!os) throw IoError(fmt::format("{}: write failed", (dir / "fields.vtk").string()));
    }
    nlohmann::json j{{"frame", cfg.intruder.present ? "intruder: origin at its centre, major axis along +y, velocities "
                                                      "relative to it"
                                                    : "lab"},
                     {"grid", {{"x0", g.x0}, {"y0", g.y0}, {"spacing", g.spacing}, {"nx", g.nx}, {"ny", g.ny}}},
                     {"kernel", "gaussian exp(-r^2/w^2)/(pi w^2), cut off at 3w"},
                     {"kernel_width", grainer_.width()},
                     {"sign", "compressive-positive: sigma = sum m v'v' phi + sum_c b (x) F line-integral of phi"},
                     {"snapshots", grainer_.snapshots()},
                     {"first_sample_step", first_sample_},
                     {"last_sample_step", last_sample_},
                     {"every", params_.every},
                     {"intruder", cfg.intruder.present},
                     {"semi_major", cfg.intruder.semi_major},
                     {"semi_minor", cfg.intruder.semi_minor},
                     {"drag_force", cfg.intruder.drag_force}};
    write_json(dir / "fields.json", j);
}

}  // namespace graindrag::app
