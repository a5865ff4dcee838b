#include "app/checkpoint.hpp"

#include <fmt/format.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "core/archive.hpp"
#include "core/error.hpp"

namespace hywave {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'H', 'Y', 'W', 'A', 'V', 'E', 'C', 'K'};
constexpr std::size_t kHeader = 8 + 4 + 8 + 8 + 8;

template <class T>
void put(std::string& s, T v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
T get(const std::string& s, std::size_t at) {
  T v;
  std::memcpy(&v, s.data() + at, sizeof(T));
  return v;
}

[[noreturn]] void refuse(const std::string& file, const std::string& message) {
  throw InputError(std::vector<Diagnostic>{{file, 0, 0, "--resume", message}});
}

}  // namespace

std::string checkpoint_path(const std::string& dir) { return dir + "/checkpoint/state.bin"; }

void write_checkpoint(const std::string& dir, std::uint64_t case_hash, const std::string& payload) {
  const fs::path folder = fs::path(dir) / "checkpoint";
  fs::create_directories(folder);
  std::string head;
  head.append(kMagic, 8);
  put<std::uint32_t>(head, kCheckpointVersion);
  put<std::uint64_t>(head, case_hash);
  put<std::uint64_t>(head, payload.size());
  put<std::uint64_t>(head, fnv1a64(payload));
  const fs::path tmp = folder / "state.tmp", now = folder / "state.bin", prev = folder / "state.prev.bin";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f.write(head.data(), static_cast<std::streamsize>(head.size()));
    f.write(payload.data(), static_cast<std::streamsize>(payload.size()));
    f.flush();
    if (!f)
      throw std::runtime_error(fmt::format("cannot write the checkpoint {} (disk full?)", tmp.string()));
  }
  std::error_code ec;
  if (fs::exists(now)) fs::rename(now, prev, ec);
  fs::rename(tmp, now);
}

std::string read_checkpoint(const std::string& dir, std::uint64_t case_hash) {
  const std::string file = checkpoint_path(dir);
  std::ifstream f(file, std::ios::binary);
  if (!f)
    refuse(file, fmt::format("no checkpoint to resume from in {} (a run writes one at the end, "
                             "when stopped by SIGTERM or SIGINT, and as output.checkpoint_every "
                             "and output.checkpoint_wall ask)",
                             dir));
  std::ostringstream ss;
  ss << f.rdbuf();
  const std::string s = ss.str();
  const std::string prev = " (the previous one, checkpoint/state.prev.bin, may be intact: "
                           "rename it to state.bin to resume from it)";
  if (s.size() < kHeader || std::memcmp(s.data(), kMagic, 8) != 0)
    refuse(file, "not a hywave checkpoint, or truncated" + prev);
  const auto version = get<std::uint32_t>(s, 8);
  if (version != kCheckpointVersion)
    refuse(file, fmt::format("checkpoint format {} is not this build's ({})", version, kCheckpointVersion));
  const auto hash = get<std::uint64_t>(s, 12), size = get<std::uint64_t>(s, 20),
             sum = get<std::uint64_t>(s, 28);
  if (hash != case_hash)
    refuse(file, "the checkpoint was written for another case: the case file or a --set differs "
                 "from the run's (only time.end, output.checkpoint_every, output.checkpoint_wall "
                 "and output.progress_every may change on resume)");
  if (s.size() - kHeader != size)
    refuse(file, fmt::format("the checkpoint is truncated: {} of {} bytes{}", s.size() - kHeader, size, prev));
  std::string payload = s.substr(kHeader);
  if (fnv1a64(payload) != sum) refuse(file, "the checkpoint is corrupted (checksum mismatch)" + prev);
  return payload;
}

}  // namespace hywave
