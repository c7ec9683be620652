#pragma once
// Small helpers shared by the unit tests: temporary directories, file writing, substring and exception checks.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>

#include "core/Errors.hpp"

namespace testsupport {
namespace fs = std::filesystem;

// A fresh directory under the system's temporary directory, removed with everything in it at the end of scope.
class TempDir {
public:
    TempDir() {
        std::string pattern = (fs::temp_directory_path() / "ofreq-unit-XXXXXX").string();
        if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
        path_ = pattern;
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const fs::path& path() const { return path_; }
    fs::path operator/(const std::string& relative) const { return path_ / relative; }

private:
    fs::path path_;
};

// Writes `text` to `path`, creating the parent directories.
inline void writeFile(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + path.string());
}

inline std::string readFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline testing::AssertionResult containsText(const char* haystackExpr, const char* needleExpr,
                                             const std::string& haystack, const std::string& needle) {
    if (haystack.find(needle) != std::string::npos) return testing::AssertionSuccess();
    return testing::AssertionFailure() << haystackExpr << " does not contain " << needleExpr << "\n  text:   \""
                                       << haystack << "\"\n  wanted: \"" << needle << "\"";
}

// Runs f and returns the exception of type E it throws; a test failure (and an empty E) when it throws none.
template <class E, class F>
E thrown(F&& f) {
    try {
        f();
    } catch (const E& e) {
        return e;
    }
    ADD_FAILURE() << "expected an exception, none was thrown";
    if constexpr (std::is_same_v<E, ofreq::InputError>)
        return E({}, "(no exception was thrown)");
    else
        return E("(no exception was thrown)");
}

}  // namespace testsupport

#define EXPECT_CONTAINS(haystack, needle) EXPECT_PRED_FORMAT2(::testsupport::containsText, haystack, needle)
