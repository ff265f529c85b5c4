// SPDX-License-Identifier: MIT
// Numeric CSV tables the program wrote itself (timeseries.csv, fields.csv), read by column
// (app layer).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace graindrag::app {

/// A CSV file of numbers with a header row; "nan" and "inf" cells are read as such.
struct CsvColumns {
    std::filesystem::path path;
    std::vector<std::string> names;
    std::vector<std::vector<double>> columns;  ///< columns[c][row]

    /// The column named `name`; throws IoError naming the file and the column if absent.
    [[nodiscard]] const std::vector<double>& operator[](const std::string& name) const;
    [[nodiscard]] std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
};

/// Read the whole file. Throws IoError naming the path (and the line) if it cannot be read, a
/// cell is not a number, or a row has another number of cells than the header.
CsvColumns read_csv_columns(const std::filesystem::path& path);

}  // namespace graindrag::app
