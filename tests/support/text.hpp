// SPDX-License-Identifier: MIT
// Reading the files the tests write: whole texts, lines, CSV rows of numbers.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace graindrag::support {

/// The whole file, byte for byte ("" if it cannot be read).
inline std::string read_all(const std::filesystem::path& path) {
    std::ifstream is(path, std::ios::binary);
    std::stringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

/// The lines of a text, without their newlines.
inline std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream is(text);
    for (std::string l; std::getline(is, l);) out.push_back(l);
    return out;
}

/// The numbers of one CSV row.
inline std::vector<double> csv_numbers(const std::string& line) {
    std::vector<double> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(std::stod(cell));
    return cells;
}

}  // namespace graindrag::support
