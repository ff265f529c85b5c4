// SPDX-License-Identifier: MIT
// Column-wise reading of the program's numeric CSV files (app layer).
#include "csv_table.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "graindrag/core/error.hpp"

namespace graindrag::app {

const std::vector<double>& CsvColumns::operator[](const std::string& name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw IoError(fmt::format("{}: no column '{}'", path.string(), name));
    return columns[static_cast<std::size_t>(it - names.begin())];
}

CsvColumns read_csv_columns(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw IoError(fmt::format("{}: cannot read", path.string()));
    CsvColumns t;
    t.path = path;
    std::string line;
    std::getline(in, line);
    for (std::stringstream h(line); std::getline(h, line, ',');) t.names.push_back(line);
    t.columns.resize(t.names.size());
    for (std::size_t number = 2; std::getline(in, line); ++number) {
        if (line.empty()) continue;
        std::size_t c = 0;
        for (std::stringstream r(line); std::getline(r, line, ','); ++c) {
            char* end = nullptr;
            const double v = std::strtod(line.c_str(), &end);
            if (c >= t.names.size() || end == line.c_str())
                throw IoError(fmt::format("{}:{}: cell {} '{}' is not a number of the header's {} columns",
                                          path.string(), number, c + 1, line, t.names.size()));
            t.columns[c].push_back(v);
        }
        if (c != t.names.size())
            throw IoError(fmt::format("{}:{}: {} cells, the header has {}", path.string(), number, c, t.names.size()));
    }
    return t;
}

}  // namespace graindrag::app
