#pragma once
// Whole files that appear complete or not at all: the text goes to PATH.tmp, is synced to
// the disk, and is renamed to PATH (a rename within a folder is atomic on POSIX file
// systems), so that a run killed or out of space while writing leaves the previous PATH, or
// none, never a part. Failures throw OutputError (core/error.hpp) naming the file and the
// operating system's reason, and leave no PATH.tmp behind.
#include <string>
#include <string_view>
#include <vector>

namespace hywave {

void write_file_atomic(const std::string& path, std::string_view text);
void write_file_atomic(const std::string& path, const std::vector<std::string_view>& parts);

}  // namespace hywave
