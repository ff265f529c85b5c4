// SPDX-License-Identifier: MIT
// LAMMPS data file writer and reader (atom_style sphere, 2D). Numbers are written in shortest
// round-trip form (fmt "{}") and parsed with std::from_chars, so write → read is exact.
#include "graindrag/io/lammps_data.hpp"
#include "graindrag/io/text.hpp"
#include "graindrag/io/text_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numeric>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>
#include <unordered_map>

#include "graindrag/core/error.hpp"

namespace graindrag::io {
namespace {

constexpr std::string_view kGeneratorTag = "graindrag";
constexpr std::string_view kBoxRecord = "# graindrag box:";
constexpr std::string_view kMarginMarker = "widened by 1 d beyond the wall-grain centres";
constexpr std::string_view kAtomsFields = "id type diameter density x y z";
constexpr std::string_view kVelocityFields = "id vx vy vz wx wy wz";

using text::trim;

std::vector<std::string_view> split_ws(std::string_view s) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
        const std::size_t start = i;
        while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
        if (i > start) out.push_back(s.substr(start, i - start));
    }
    return out;
}

using text::to_double;

std::optional<long long> to_integer(std::string_view s) {
    if (s.size() > 1 && s.front() == '+') s.remove_prefix(1);
    long long v = 0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc{} || ptr != s.data() + s.size()) return std::nullopt;
    return v;
}

/// A whole file and its lines without their terminators ('\r' of CRLF files removed too), as
/// views into one buffer: a line costs 16 bytes instead of a string and its allocation, which
/// for a 10⁶-grain file was most of the program's peak memory. Filled in place (`read_lines`):
/// the views point into `text`, so a FileLines must not be copied or moved once filled.
struct FileLines {
    FileLines() = default;
    FileLines(const FileLines&) = delete;  // the views would dangle (short texts live in the object)
    FileLines& operator=(const FileLines&) = delete;
    std::string text;
    std::vector<std::string_view> lines;
};

void read_lines(const std::string& path, std::string_view what, FileLines& out) {
    std::ifstream is(path, std::ios::binary);
    if (!is) {
        std::error_code ec;
        const bool exists = std::filesystem::exists(path, ec);
        throw IoError(fmt::format("{}: cannot open {} for reading ({})", path, what,
                                  exists ? "permission denied or not a regular file"
                                         : "no such file"));
    }
    std::ostringstream buffer;
    buffer << is.rdbuf();
    if (is.bad()) throw IoError(fmt::format("{}: read error", path));
    out.text = std::move(buffer).str();
    out.lines.clear();
    const std::string_view all = out.text;
    std::size_t start = 0;
    while (start < all.size()) {
        std::size_t end = all.find('\n', start);
        if (end == std::string_view::npos) end = all.size();
        std::string_view line = all.substr(start, end - start);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        out.lines.push_back(line);
        start = end + 1;
    }
}

/// Parser of one data file; every error names path:line.
class DataReader {
public:
    DataReader(std::string path, bool periodic_y)
        : path_(std::move(path)), periodic_y_(periodic_y) {}

    LoadedData read() {
        read_lines(path_, "LAMMPS data file", file_);
        if (file_.lines.empty()) fail_file("empty file, expected a LAMMPS data file");
        written_by_graindrag_ = file_.lines[0].find(kGeneratorTag) != std::string::npos;
        std::size_t i = parse_header();
        parse_sections(i);
        return finish();
    }

private:
    struct Atom {
        long long id = 0;
        int type = 0;
        engine::LoadedGrain grain;
        bool has_velocity = false;
    };
    enum class Section { none, atoms, velocities, skipped };

    [[noreturn]] void fail(std::size_t line_index, const std::string& msg) const {
        throw IoError(fmt::format("{}:{}: {}", path_, line_index + 1, msg));
    }
    [[noreturn]] void fail_file(const std::string& msg) const {
        throw IoError(fmt::format("{}: {}", path_, msg));
    }

    static std::string_view content_of(std::string_view raw) {
        const auto hash = raw.find('#');
        return trim(hash == std::string_view::npos ? raw : raw.substr(0, hash));
    }
    static bool starts_section(std::string_view content) {
        return !content.empty() && std::isalpha(static_cast<unsigned char>(content.front()));
    }

    double number(std::size_t li, std::string_view tok, std::string_view what) const {
        const auto v = to_double(tok);
        if (!v) fail(li, fmt::format("{} '{}' is not a finite number", what, tok));
        return *v;
    }
    long long integer(std::size_t li, std::string_view tok, std::string_view what) const {
        const auto v = to_integer(tok);
        if (!v) fail(li, fmt::format("{} '{}' is not an integer", what, tok));
        return *v;
    }

    void read_graindrag_comment(std::string_view raw) {
        if (!written_by_graindrag_) return;
        if (raw.find(kMarginMarker) != std::string_view::npos) has_margin_ = true;
        const auto pos = raw.find(kBoxRecord);
        if (pos == std::string_view::npos) return;
        const auto tok = split_ws(raw.substr(pos + kBoxRecord.size()));
        if (tok.size() >= 4 && tok[0] == "length_x" && tok[2] == "length_y") {
            recorded_lx_ = to_double(tok[1]);
            recorded_ly_ = to_double(tok[3]);
        }
    }

    void read_bounds(std::size_t li, const std::vector<std::string_view>& tok,
                     std::optional<double>& lo, std::optional<double>& hi) const {
        lo = number(li, tok[0], fmt::format("'{}' value", tok[2]));
        hi = number(li, tok[1], fmt::format("'{}' value", tok[3]));
        if (!(*lo < *hi))
            fail(li, fmt::format("{} {} = {} {} is empty, expected {} < {}", tok[2], tok[3],
                                 tok[0], tok[1], tok[2], tok[3]));
    }

    /// Header lines after the title, up to the first section keyword; returns its index.
    std::size_t parse_header() {
        std::size_t i = 1;
        for (; i < file_.lines.size(); ++i) {
            const std::string_view raw = file_.lines[i];
            if (trim(raw).starts_with('#')) {
                read_graindrag_comment(trim(raw));
                continue;
            }
            const auto content = content_of(raw);
            if (content.empty()) continue;
            if (starts_section(content)) break;
            const auto tok = split_ws(content);
            if (tok.size() == 2 && tok[1] == "atoms") {
                const auto n = integer(i, tok[0], "atom count");
                if (n < 0) fail(i, fmt::format("atom count {} is negative", n));
                n_atoms_ = static_cast<std::size_t>(n);
            } else if (tok.size() == 3 && tok[1] == "atom" && tok[2] == "types") {
                const auto n = integer(i, tok[0], "atom type count");
                if (n < 1) fail(i, fmt::format("atom type count {} must be at least 1", n));
                n_types_ = static_cast<int>(std::min<long long>(n, 1 << 30));
            } else if (tok.size() == 4 && tok[2] == "xlo" && tok[3] == "xhi") {
                read_bounds(i, tok, xlo_, xhi_);
            } else if (tok.size() == 4 && tok[2] == "ylo" && tok[3] == "yhi") {
                read_bounds(i, tok, ylo_, yhi_);
            } else if (tok.size() == 4 && tok[2] == "zlo" && tok[3] == "zhi") {
                std::optional<double> zlo, zhi;
                read_bounds(i, tok, zlo, zhi);
            } else if (tok.size() == 6 && tok[3] == "xy" && tok[4] == "xz" && tok[5] == "yz") {
                for (int k = 0; k < 3; ++k)
                    if (number(i, tok[static_cast<std::size_t>(k)], "tilt factor") != 0.0)
                        fail(i, "triclinic box (non-zero xy xz yz) is not supported, expected "
                                "an orthogonal box");
            }
            // Any other header line ("0 bonds", "extra bond per atom", ...) is irrelevant to
            // a sphere-style file; sections it would announce are rejected below.
        }
        return i;
    }

    void end_section(std::size_t li, bool at_eof) const {
        if (section_ != Section::atoms && section_ != Section::velocities) return;
        const std::size_t count = section_ == Section::atoms ? atoms_.size() : n_velocities_;
        if (count == n_atoms_) return;
        const char* name = section_ == Section::atoms ? "Atoms" : "Velocities";
        if (at_eof)
            fail(li, fmt::format("unexpected end of file: {} section has {} of the {} lines "
                                 "declared by '{} atoms'",
                                 name, count, n_atoms_, n_atoms_));
        fail(li, fmt::format("{} section ends after {} lines, expected {} (one per atom)", name,
                             count, n_atoms_));
    }

    void start_section(std::size_t li, std::string_view content, std::string_view raw) {
        end_section(li, false);
        const auto hash = raw.find('#');
        const auto hint =
            hash == std::string_view::npos ? std::string_view{} : trim(raw.substr(hash + 1));
        if (content == "Atoms") {
            if (seen_atoms_) fail(li, "second Atoms section, expected one");
            if (!n_atoms_known()) fail(li, "Atoms section before the 'N atoms' header line");
            if (!hint.empty() && hint != "sphere")
                fail(li, fmt::format("Atoms section style '{}' is not supported, expected "
                                     "'sphere' ({})",
                                     hint, kAtomsFields));
            seen_atoms_ = true;
            section_ = Section::atoms;
        } else if (content == "Velocities") {
            if (seen_velocities_) fail(li, "second Velocities section, expected one");
            if (!n_atoms_known()) fail(li, "Velocities section before the 'N atoms' header line");
            seen_velocities_ = true;
            section_ = Section::velocities;
        } else if (content == "Masses" || content == "Pair Coeffs" ||
                   content == "PairIJ Coeffs") {
            section_ = Section::skipped;
        } else {
            fail(li, fmt::format("unsupported section or keyword '{}', expected Atoms or "
                                 "Velocities (Masses, Pair Coeffs, PairIJ Coeffs are skipped)",
                                 content));
        }
    }

    [[nodiscard]] bool n_atoms_known() const { return n_atoms_ != kUnknown; }

    void parse_atom(std::size_t li, const std::vector<std::string_view>& tok) {
        if (atoms_.size() == n_atoms_)
            fail(li, fmt::format("more Atoms lines than the {} declared by '{} atoms'", n_atoms_,
                                 n_atoms_));
        if (tok.size() != 7 && tok.size() != 10)
            fail(li, fmt::format("Atoms line has {} fields, expected 7 ({}), optionally "
                                 "followed by 3 image flags",
                                 tok.size(), kAtomsFields));
        Atom a;
        a.id = integer(li, tok[0], "atom id");
        if (a.id < 1) fail(li, fmt::format("atom id {} must be positive", a.id));
        const auto type = integer(li, tok[1], "atom type");
        if (type < 1 || type > n_types_)
            fail(li, fmt::format("atom type {} is outside 1..{} (the header's atom types)", type,
                                 n_types_));
        a.type = static_cast<int>(type);
        a.grain.diameter = number(li, tok[2], "diameter");
        if (!(a.grain.diameter > 0.0))
            fail(li, fmt::format("diameter {} must be positive", tok[2]));
        (void)number(li, tok[3], "density");
        a.grain.position = {number(li, tok[4], "x"), number(li, tok[5], "y")};
        (void)number(li, tok[6], "z");
        for (std::size_t k = 7; k < tok.size(); ++k) (void)integer(li, tok[k], "image flag");
        a.grain.fixed = a.type == 3;
        if (!index_of_id_.emplace(a.id, atoms_.size()).second)
            fail(li, fmt::format("atom id {} appears twice in the Atoms section", a.id));
        atoms_.push_back(a);
    }

    void parse_velocity(std::size_t li, const std::vector<std::string_view>& tok) {
        if (n_velocities_ == n_atoms_)
            fail(li, fmt::format("more Velocities lines than the {} declared by '{} atoms'",
                                 n_atoms_, n_atoms_));
        if (tok.size() != 7)
            fail(li, fmt::format("Velocities line has {} fields, expected 7 ({})", tok.size(),
                                 kVelocityFields));
        const auto id = integer(li, tok[0], "atom id");
        const auto it = index_of_id_.find(id);
        if (it == index_of_id_.end())
            fail(li, fmt::format("Velocities line for atom id {}, which is not in the Atoms "
                                 "section (Atoms must come first)",
                                 id));
        Atom& a = atoms_[it->second];
        if (a.has_velocity) fail(li, fmt::format("atom id {} has two Velocities lines", id));
        a.has_velocity = true;
        a.grain.velocity = {number(li, tok[1], "vx"), number(li, tok[2], "vy")};
        (void)number(li, tok[3], "vz");
        (void)number(li, tok[4], "wx");
        (void)number(li, tok[5], "wy");
        a.grain.angular_velocity = number(li, tok[6], "wz");
        ++n_velocities_;
    }

    void parse_sections(std::size_t i) {
        for (; i < file_.lines.size(); ++i) {
            const std::string_view raw = file_.lines[i];
            const auto content = content_of(raw);
            if (content.empty()) continue;
            if (starts_section(content)) {
                start_section(i, content, raw);
                continue;
            }
            const auto tok = split_ws(content);
            if (section_ == Section::atoms) parse_atom(i, tok);
            else if (section_ == Section::velocities) parse_velocity(i, tok);
        }
        end_section(file_.lines.empty() ? 0 : file_.lines.size() - 1, true);
    }

    LoadedData finish() {
        if (!n_atoms_known()) fail_file("header has no 'N atoms' line");
        if (!xlo_) fail_file("header has no 'xlo xhi' line");
        if (!ylo_) fail_file("header has no 'ylo yhi' line");
        if (n_atoms_ > 0 && !seen_atoms_)
            fail_file(fmt::format("no Atoms section, expected {} atoms", n_atoms_));

        LoadedData out;
        out.box.periodic_y = periodic_y_;
        out.box.length_x = *xhi_ - *xlo_;
        out.box.length_y = *yhi_ - *ylo_;
        const bool margin = written_by_graindrag_ && has_margin_ && !periodic_y_;
        if (margin) {
            out.box.length_y -= 2.0 * lammps_wall_margin;
            if (!(out.box.length_y > 0.0))
                fail_file(fmt::format("ylo yhi = {} {} leaves no room inside the 2 d wall margin",
                                      *ylo_, *yhi_));
        }
        // hi − lo can differ from the written length in the last bit; the writer also records
        // the exact lengths, which win when they agree to rounding.
        const auto snap = [](double& length, std::optional<double> recorded) {
            if (recorded && std::abs(*recorded - length) <= 1e-12 * std::max(1.0, length))
                length = *recorded;
        };
        snap(out.box.length_x, recorded_lx_);
        snap(out.box.length_y, recorded_ly_);

        const double cx = *xlo_ == -*xhi_ ? 0.0 : 0.5 * (*xlo_ + *xhi_);
        const double cy = *ylo_ == -*yhi_ ? 0.0 : 0.5 * (*ylo_ + *yhi_);
        std::vector<std::size_t> order(atoms_.size());
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::sort(order.begin(), order.end(),
                  [&](std::size_t a, std::size_t b) { return atoms_[a].id < atoms_[b].id; });
        out.grains.reserve(atoms_.size());
        const double hx = 0.5 * out.box.length_x, hy = 0.5 * out.box.length_y;
        for (const std::size_t k : order) {
            engine::LoadedGrain g = atoms_[k].grain;
            g.id = atoms_[k].id;
            g.position.x -= cx;
            g.position.y -= cy;
            // Only positions outside the primary cell are wrapped, so in-box values stay exact.
            if (g.position.x < -hx || g.position.x >= hx ||
                (periodic_y_ && (g.position.y < -hy || g.position.y >= hy)))
                out.box.wrap(g.position);
            out.grains.push_back(g);
        }
        return out;
    }

    static constexpr std::size_t kUnknown = static_cast<std::size_t>(-1);
    std::string path_;
    bool periodic_y_ = false;
    FileLines file_;
    bool written_by_graindrag_ = false;
    bool has_margin_ = false;
    std::optional<double> recorded_lx_, recorded_ly_;
    std::size_t n_atoms_ = kUnknown;
    int n_types_ = 3;
    std::optional<double> xlo_, xhi_, ylo_, yhi_;
    Section section_ = Section::none;
    bool seen_atoms_ = false;
    bool seen_velocities_ = false;
    std::vector<Atom> atoms_;
    std::unordered_map<long long, std::size_t> index_of_id_;
    std::size_t n_velocities_ = 0;
};

}  // namespace

int lammps_atom_type(const engine::Disks& disks, std::size_t i) {
    if (disks.is_fixed(i)) return 3;
    return disks.radius[i] > lammps_large_radius ? 2 : 1;
}

LammpsBounds lammps_bounds(const geometry::Box& box) {
    LammpsBounds b;
    b.xhi = 0.5 * box.length_x;
    b.xlo = -b.xhi;
    b.yhi = 0.5 * box.length_y + (box.periodic_y ? 0.0 : lammps_wall_margin);
    b.ylo = -b.yhi;
    return b;
}

void write_lammps_data(const std::string& path, const engine::State& s) {
    const engine::Disks& d = s.disks;
    const std::size_t n = d.size();
    const LammpsBounds b = lammps_bounds(s.box);
    TextFileWriter out(path);

    out.print("LAMMPS data file written by graindrag: step {}, time {}, {} grains "
              "(atom_style sphere, dimension 2)\n",
              s.step, s.time, n);
    out.print("{} length_x {} length_y {} periodic_y {}\n", kBoxRecord,
              s.box.length_x, s.box.length_y, s.box.periodic_y ? 1 : 0);
    out.write("# Units: d = m = k_n = 1 (small-grain diameter, small-grain mass, normal stiffness).\n"
              "# Types: 1 = small mobile grain, 2 = large mobile grain (radius > 0.6 d), "
              "3 = fixed wall grain.\n"
              "# The density column 4/pi gives m_i = (d_i/d)^2 m for discs, but atom_style sphere\n"
              "# computes the mass of a 3D sphere from it unless, after read_data, you run\n"
              "#   set type * density/disc 1.2732395447351628\n"
              "# and integrate only the mobile grains (type 3 is fixed), e.g.\n"
              "#   group mobile type 1 2\n"
              "#   fix 1 mobile nve/sphere disc\n");
    if (!s.box.periodic_y)
        out.print("# y bounds are {} (walls at y = +-L_y/2) so that every atom is "
                      "inside the box.\n",
                  kMarginMarker);
    out.write("# The elliptic intruder is not written: LAMMPS atoms cannot represent it.\n\n");

    out.print("{} atoms\n3 atom types\n\n", n);
    out.print("{} {} xlo xhi\n", b.xlo, b.xhi);
    out.print("{} {} ylo yhi\n", b.ylo, b.yhi);
    out.write("-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n");
    for (std::size_t i = 0; i < n; ++i)
        out.print("{} {} {} {} {} {} 0\n", i + 1,
                  lammps_atom_type(d, i), 2.0 * d.radius[i], lammps_disc_density,
                  d.position[i].x, d.position[i].y);
    out.write("\nVelocities\n\n");
    for (std::size_t i = 0; i < n; ++i)
        out.print("{} {} {} 0 0 0 {}\n", i + 1, d.velocity[i].x,
                  d.velocity[i].y, d.angular_velocity[i]);
    out.finish();
}

LoadedData read_lammps_data(const std::string& path, bool periodic_y) {
    return DataReader(path, periodic_y).read();
}

}  // namespace graindrag::io
