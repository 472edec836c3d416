// The extension of a file name, lower-cased with its dot (".vtu"), or "" if it has none:
// how the exports choose their format.
#pragma once
#include <cctype>
#include <string>

namespace ew::io {

inline std::string lower_extension(const std::string& path) {
    const auto slash = path.find_last_of('/');
    const auto dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string e = path.substr(dot);
    for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

}  // namespace ew::io
