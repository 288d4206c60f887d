#pragma once
// Test helpers for case-file text: a file of the source tree, and a text with one piece replaced.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

/// The text of a file given relative to the source tree.
inline std::string read_source_file(const std::string& relative) {
    std::ifstream f(std::string(TRIBODYN_SOURCE_DIR) + "/" + relative);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

/// text with the first `from` replaced by `to` (a test failure when `from` is not there).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}
