// SPDX-License-Identifier: MIT
// Checkpoint serialisation (io layer).
#include "graindrag/io/checkpoint.hpp"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <type_traits>

#include <fmt/format.h>

#include "graindrag/core/error.hpp"

namespace graindrag::io {
namespace {

constexpr char magic[8] = {'G', 'D', 'C', 'K', 'P', 'T', '0', '1'};

class Writer {
public:
    explicit Writer(std::ofstream& os) : os_(os) {}
    template <class T>
    void value(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        os_.write(reinterpret_cast<const char*>(&v), sizeof(T));
    }
    template <class T>
    void vector(const std::vector<T>& v) {
        value(static_cast<std::uint64_t>(v.size()));
        os_.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
    }
    /// The disks' loads as the format has them: the forces, then the torques.
    void loads(const std::vector<engine::Load>& loads) {
        std::vector<Vec2> force(loads.size());
        std::vector<double> torque(loads.size());
        for (std::size_t i = 0; i < loads.size(); ++i) {
            force[i] = loads[i].force;
            torque[i] = loads[i].torque;
        }
        vector(force);
        vector(torque);
    }

private:
    std::ofstream& os_;
};

class Reader {
public:
    Reader(std::ifstream& is, const std::string& path) : is_(is), path_(path) {}
    template <class T>
    void value(T& v) {
        is_.read(reinterpret_cast<char*>(&v), sizeof(T));
        if (!is_) throw IoError(fmt::format("{}: checkpoint is truncated", path_));
    }
    template <class T>
    void vector(std::vector<T>& v) {
        std::uint64_t n = 0;
        value(n);
        if (n > (std::uint64_t{1} << 36)) throw IoError(fmt::format("{}: checkpoint is corrupt", path_));
        v.resize(n);
        is_.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
        if (!is_) throw IoError(fmt::format("{}: checkpoint is truncated", path_));
    }
    void loads(std::vector<engine::Load>& loads) {
        std::vector<Vec2> force;
        std::vector<double> torque;
        vector(force);
        vector(torque);
        if (force.size() != torque.size())
            throw IoError(fmt::format("{}: checkpoint is corrupt ({} forces, {} torques)", path_,
                                      force.size(), torque.size()));
        loads.resize(force.size());
        for (std::size_t i = 0; i < loads.size(); ++i) loads[i] = {force[i], torque[i]};
    }

private:
    std::ifstream& is_;
    const std::string& path_;
};

/// One field list for both directions, so reader and writer cannot drift apart.
template <class Io, class S>
void fields(Io& io, S& s) {
    io.value(s.box.length_x);
    io.value(s.box.length_y);
    io.value(s.box.periodic_y);
    io.value(s.step);
    io.value(s.time);
    auto& d = s.disks;
    io.vector(d.position);
    io.vector(d.image_x);
    io.vector(d.velocity);
    io.vector(d.angle);
    io.vector(d.angular_velocity);
    io.loads(d.load);
    io.vector(d.radius);
    io.vector(d.inv_mass);
    io.vector(d.inv_inertia);
    io.value(d.n_mobile);
    io.vector(d.external_force);
    io.vector(d.external_torque);
    auto& b = s.intruder;
    io.value(b.present);
    io.value(b.semi_major);
    io.value(b.semi_minor);
    io.value(b.mass);
    io.value(b.inertia);
    io.value(b.drag_force);
    io.value(b.position);
    io.value(b.velocity);
    io.value(b.angle);
    io.value(b.angular_velocity);
    io.value(b.contact_force);
    io.value(b.contact_torque);
    io.value(b.n_contacts);
    io.vector(s.springs);
    io.value(s.forces_valid);
}

}  // namespace

void write_checkpoint(const std::string& path, const engine::State& state) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
        if (!os) throw IoError(fmt::format("{}: cannot open for writing", tmp));
        os.write(magic, sizeof magic);
        Writer w(os);
        fields(w, state);
        os.flush();
        if (!os) throw IoError(fmt::format("{}: write failed (disk full?)", tmp));
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw IoError(fmt::format("{}: cannot rename checkpoint into place: {}", path, ec.message()));
}

engine::State read_checkpoint(const std::string& path) {
    std::ifstream is(path, std::ios::binary);
    if (!is) throw IoError(fmt::format("{}: cannot open checkpoint", path));
    char head[sizeof magic] = {};
    is.read(head, sizeof head);
    if (!is || std::memcmp(head, magic, sizeof magic) != 0)
        throw IoError(fmt::format("{}: not a graindrag checkpoint (bad magic)", path));
    engine::State s;
    Reader r(is, path);
    fields(r, s);
    const std::size_t n = s.disks.position.size();
    if (s.disks.velocity.size() != n || s.disks.radius.size() != n || s.disks.n_mobile > n)
        throw IoError(fmt::format("{}: checkpoint arrays are inconsistent", path));
    return s;
}

}  // namespace graindrag::io
