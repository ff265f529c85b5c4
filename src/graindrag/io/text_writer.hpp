// SPDX-License-Identifier: MIT
// Formatted text written to a stream or a file in pieces (io layer, internal).
#pragma once

#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "graindrag/core/error.hpp"

namespace graindrag::io {

/// Formats into a buffer and hands it to the stream whenever it passes about 1 MiB, so a large
/// file (a 10⁶-grain snapshot is ~100 MB of text) never sits whole in memory. `finish` reports a
/// failed stream; call it once at the end.
class ChunkedTextWriter {
public:
    explicit ChunkedTextWriter(std::ostream& os, std::string what) : os_(os), what_(std::move(what)) {}

    template <class... Args>
    void print(fmt::format_string<Args...> format, Args&&... args) {
        fmt::format_to(std::back_inserter(buffer_), format, std::forward<Args>(args)...);
        if (buffer_.size() >= kChunk) flush();
    }
    void write(std::string_view text) {
        buffer_.append(text.data(), text.data() + text.size());
        if (buffer_.size() >= kChunk) flush();
    }
    void finish() {
        flush();
        os_.flush();
        if (!os_) throw IoError(fmt::format("{}: write failed (disk full?)", what_));
    }

private:
    static constexpr std::size_t kChunk = std::size_t{1} << 20;
    void flush() {
        os_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
        buffer_.clear();
    }
    std::ostream& os_;
    std::string what_;
    fmt::memory_buffer buffer_;
};

/// A ChunkedTextWriter on a new file at `path` (truncated); throws IoError if it cannot be opened.
class TextFileWriter {
public:
    explicit TextFileWriter(const std::string& path)
        : file_(path, std::ios::binary | std::ios::trunc), writer_(file_, path), path_(path) {
        if (!file_) throw IoError(fmt::format("{}: cannot open for writing", path));
    }
    template <class... Args>
    void print(fmt::format_string<Args...> format, Args&&... args) {
        writer_.print(format, std::forward<Args>(args)...);
    }
    void write(std::string_view text) { writer_.write(text); }
    void finish() {
        writer_.finish();
        file_.close();
        if (!file_) throw IoError(fmt::format("{}: write failed (disk full?)", path_));
    }

private:
    std::ofstream file_;
    ChunkedTextWriter writer_;
    std::string path_;
};

}  // namespace graindrag::io
