// SPDX-License-Identifier: MIT
// A scratch directory for one test, unique to the test process (e2e and file tests).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace graindrag::support {

/// `<temp>/graindrag_<name>_<pid>`, created empty. The process id keeps two test runs at once
/// (CI's clone and a developer's ctest, say) out of each other's files. Removed when the test
/// that made it passed; kept for inspection when it failed.
class ScratchDir {
public:
    explicit ScratchDir(const std::string& name)
        : path_(std::filesystem::temp_directory_path() /
                ("graindrag_" + name + "_" + std::to_string(::getpid()))) {
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ec;
        if (!::testing::Test::HasFailure()) std::filesystem::remove_all(path_, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    [[nodiscard]] const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

}  // namespace graindrag::support
