// Writes a file through a temporary in the same directory and renames it on success, so
// an interrupted or failed tool never leaves a partial output behind.
#pragma once
#include <string>

namespace ew::cli {

// Writes `bytes` to `path` atomically. DataError-free: failures are std::runtime_error
// with the path and the system's reason ("cannot write out.mat: Permission denied").
void write_file_atomically(const std::string& path, const std::string& bytes);

}  // namespace ew::cli
