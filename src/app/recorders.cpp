#include "app/recorders.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "core/error.hpp"

namespace hywave {

namespace fs = std::filesystem;

CsvRecorder::CsvRecorder(const std::string& dir, std::string name, const std::string& header, Row row,
                         const Extents* resume, bool active)
    : name_(std::move(name)), path_(dir + "/" + name_), row_(std::move(row)), active_(active) {
  if (!active_) return;
  if (!resume) {
    f_.open(path_, std::ios::trunc);
    f_ << header;
  } else {
    std::uint64_t size = 0;
    bool found = false;
    for (const auto& [n, sz] : *resume)
      if (n == name_) size = sz, found = true;
    if (!found)
      throw InputError(std::vector<Diagnostic>{
          {path_, 0, 0, "--resume", "the checkpoint has no record of this output: it was written by a "
                                    "run with other outputs; start afresh"}});
    fs::resize_file(path_, size);
    f_.open(path_, std::ios::app);
  }
  if (!f_) throw OutputError(path_, os_reason(errno));
}

void CsvRecorder::check_extents(const std::string& dir, const Extents& resume) {
  for (const auto& [name, size] : resume) {
    const std::string path = dir + "/" + name;
    std::error_code ec;
    const auto have = fs::file_size(path, ec);
    if (ec || have < size)
      throw InputError(std::vector<Diagnostic>{
          {path, 0, 0, "--resume",
           fmt::format("the output is {} ({} bytes at the checkpoint): the run's outputs were "
                       "changed or lost; resume into the run's own directory, or start afresh",
                       ec ? "missing" : fmt::format("shorter than at the checkpoint ({} bytes now)", have),
                       size)}});
  }
}

void CsvRecorder::check() {
  if (!f_) throw OutputError(path_, os_reason(errno));
}

std::pair<std::string, std::uint64_t> CsvRecorder::extent() {
  if (!active_) return {name_, 0};
  f_.flush();
  check();
  return {name_, static_cast<std::uint64_t>(fs::file_size(path_))};
}

}  // namespace hywave
