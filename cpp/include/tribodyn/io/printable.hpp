#pragma once
// User text quoted in an error message, made printable: control characters (a newline inside a TOML string
// value, the raw byte a parse error "saw") are written as escapes, so every error stays on one line.
#include <cstdio>
#include <string>
#include <string_view>

namespace tribodyn::io {

inline std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '\n') out += "\\n";
        else if (c == '\r') out += "\\r";
        else if (c == '\t') out += "\\t";
        else if (u < 0x20 || u == 0x7f) {
            char b[8];
            std::snprintf(b, sizeof b, "\\x%02x", u);
            out += b;
        } else out += c;
    }
    return out;
}

}  // namespace tribodyn::io
