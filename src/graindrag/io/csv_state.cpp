// SPDX-License-Identifier: MIT
// CSV grain reader and writer. Numbers are written in shortest round-trip form (fmt "{}") and
// parsed with std::from_chars, so a write → read round trip is exact.
#include "graindrag/io/csv_state.hpp"
#include "graindrag/io/text.hpp"

#include <fmt/format.h>

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string_view>
#include <system_error>

#include "graindrag/core/error.hpp"
#include "graindrag/io/text_writer.hpp"

namespace graindrag::io {
namespace {

enum Column : std::size_t { col_x, col_y, col_diameter, col_vx, col_vy, col_omega, col_fixed,
                            n_columns };
constexpr std::array<std::string_view, n_columns> kColumnNames = {
    "x", "y", "diameter", "vx", "vy", "omega", "fixed"};
constexpr std::size_t kRequiredColumns = 3;  // x, y, diameter
constexpr std::size_t kAbsent = static_cast<std::size_t>(-1);

using text::trim;

std::vector<std::string_view> split_commas(std::string_view s) {
    std::vector<std::string_view> out;
    while (true) {
        const auto comma = s.find(',');
        out.push_back(trim(s.substr(0, comma)));
        if (comma == std::string_view::npos) break;
        s.remove_prefix(comma + 1);
    }
    return out;
}

using text::to_double;

std::string known_columns() {
    std::string s;
    for (const auto name : kColumnNames) {
        if (!s.empty()) s += ", ";
        s += name;
    }
    return s;
}

}  // namespace

std::vector<engine::LoadedGrain> read_csv_grains(const std::string& path) {
    std::ifstream is(path, std::ios::binary);
    if (!is) {
        std::error_code ec;
        const bool exists = std::filesystem::exists(path, ec);
        throw IoError(fmt::format("{}: cannot open CSV grain file for reading ({})", path,
                                  exists ? "permission denied or not a regular file"
                                         : "no such file"));
    }
    std::array<std::size_t, n_columns> field_of{};  // column → field index, or kAbsent
    field_of.fill(kAbsent);
    std::size_t n_fields = 0;
    bool have_header = false;
    std::vector<engine::LoadedGrain> grains;

    std::string line;
    std::size_t line_no = 0;
    while (std::getline(is, line)) {
        ++line_no;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const auto content = trim(line);
        if (content.empty() || content.front() == '#') continue;
        const auto fields = split_commas(content);
        const auto fail = [&](const std::string& msg) -> void {
            throw IoError(fmt::format("{}:{}: {}", path, line_no, msg));
        };

        if (!have_header) {
            for (std::size_t f = 0; f < fields.size(); ++f) {
                std::size_t c = 0;
                while (c < n_columns && kColumnNames[c] != fields[f]) ++c;
                if (c == n_columns)
                    fail(fmt::format("header field {} names unknown column '{}', expected one "
                                     "of {}",
                                     f + 1, fields[f], known_columns()));
                if (field_of[c] != kAbsent)
                    fail(fmt::format("header names column '{}' twice", fields[f]));
                field_of[c] = f;
            }
            for (std::size_t c = 0; c < kRequiredColumns; ++c)
                if (field_of[c] == kAbsent)
                    fail(fmt::format("header has no '{}' column (required: x, y, diameter)",
                                     kColumnNames[c]));
            n_fields = fields.size();
            have_header = true;
            continue;
        }

        if (fields.size() != n_fields)
            fail(fmt::format("row has {} fields, expected {} (one per header column)",
                             fields.size(), n_fields));
        std::array<double, n_columns> value{};  // absent optional columns stay 0
        for (std::size_t c = 0; c < n_columns; ++c) {
            if (field_of[c] == kAbsent) continue;
            const auto text = fields[field_of[c]];
            const auto v = to_double(text);
            if (!v)
                fail(fmt::format("column '{}' (field {}): '{}' is not a finite number",
                                 kColumnNames[c], field_of[c] + 1, text));
            value[c] = *v;
        }
        if (!(value[col_diameter] > 0.0))
            fail(fmt::format("column 'diameter' (field {}): {} must be positive",
                             field_of[col_diameter] + 1, fields[field_of[col_diameter]]));
        if (value[col_fixed] != 0.0 && value[col_fixed] != 1.0)
            fail(fmt::format("column 'fixed' (field {}): '{}' must be 0 or 1",
                             field_of[col_fixed] + 1, fields[field_of[col_fixed]]));
        engine::LoadedGrain g;
        g.position = {value[col_x], value[col_y]};
        g.diameter = value[col_diameter];
        g.velocity = {value[col_vx], value[col_vy]};
        g.angular_velocity = value[col_omega];
        g.fixed = value[col_fixed] == 1.0;
        g.id = static_cast<long long>(grains.size()) + 1;  // its row among the grains
        grains.push_back(g);
    }
    if (is.bad()) throw IoError(fmt::format("{}: read error", path));
    if (!have_header)
        throw IoError(fmt::format("{}: no header row, expected a line naming the columns "
                                  "(required: x, y, diameter)",
                                  path));
    return grains;
}

void write_csv_grains(const std::string& path, const engine::State& s) {
    const engine::Disks& d = s.disks;
    TextFileWriter out(path);
    out.print("# graindrag grains: step {}, time {}, box {} x {}, "
              "periodic_y {}; the intruder is not included\n",
              s.step, s.time, s.box.length_x, s.box.length_y, s.box.periodic_y ? 1 : 0);
    out.write("x,y,diameter,vx,vy,omega,fixed\n");
    for (std::size_t i = 0; i < d.size(); ++i)
        out.print("{},{},{},{},{},{},{}\n",
              d.position[i].x, d.position[i].y, 2.0 * d.radius[i], d.velocity[i].x,
              d.velocity[i].y, d.angular_velocity[i], d.is_fixed(i) ? 1 : 0);

    out.finish();
}

}  // namespace graindrag::io
