#include "app/checkpoint.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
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

// Writes the whole buffer to `path` and syncs it to the disk (a rename after it then
// never exposes a file whose data is not there yet).
void write_synced(const fs::path& path, const std::string& head, const std::string& payload) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError(path.string(), os_reason(errno));
  for (const std::string* part : {&head, &payload}) {
    const char* p = part->data();
    std::size_t left = part->size();
    while (left > 0) {
      const ssize_t n = ::write(fd, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const int err = errno;
        ::close(fd);
        fs::remove(path);
        throw OutputError(path.string(), os_reason(err));
      }
      p += n;
      left -= static_cast<std::size_t>(n);
    }
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    fs::remove(path);
    throw OutputError(path.string(), os_reason(errno));
  }
}

void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

namespace {
std::string stem(int rank) { return rank == 0 ? "state" : fmt::format("state.rank{}", rank); }
}  // namespace

std::string checkpoint_path(const std::string& dir, int rank) {
  return dir + "/checkpoint/" + stem(rank) + ".bin";
}

void write_checkpoint(const std::string& dir, std::uint64_t case_hash, const std::string& payload, int rank,
                      const std::function<void()>& before_commit) {
  const fs::path folder = fs::path(dir) / "checkpoint";
  fs::create_directories(folder);
  std::string head;
  head.append(kMagic, 8);
  put<std::uint32_t>(head, kCheckpointVersion);
  put<std::uint64_t>(head, case_hash);
  put<std::uint64_t>(head, payload.size());
  put<std::uint64_t>(head, fnv1a64(payload));
  const std::string st = stem(rank);
  const fs::path tmp = folder / (st + ".tmp"), now = folder / (st + ".bin"), prev = folder / (st + ".prev.bin");
  write_synced(tmp, head, payload);
  if (before_commit) before_commit();
  // the previous checkpoint stays as state.prev.bin (a second name of the same file), and
  // state.bin is replaced in one rename: there is always a state.bin
  std::error_code ec;
  if (fs::exists(now)) {
    fs::remove(prev, ec);
    fs::create_hard_link(now, prev, ec);
  }
  fs::rename(tmp, now);
  sync_directory(folder);
}

std::string read_checkpoint(const std::string& dir, std::uint64_t case_hash, int rank) {
  const std::string file = checkpoint_path(dir, rank), st = stem(rank);
  const std::string prev = fmt::format(" (the previous one, checkpoint/{0}.prev.bin, may be intact: "
                                       "rename it to {0}.bin to resume from it)", st);
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    refuse(file, fmt::format("no checkpoint to resume from in {} (a run writes one at the end, "
                             "when stopped by SIGTERM or SIGINT, and as output.checkpoint_every "
                             "and output.checkpoint_wall ask){}",
                             dir, fs::exists(dir + "/checkpoint/" + st + ".prev.bin") ? prev : ""));
  const std::uintmax_t bytes = fs::file_size(file, ec);
  std::ifstream f(file, std::ios::binary);
  std::string head(kHeader, '\0');
  if (ec || bytes < kHeader || !f.read(head.data(), kHeader) || std::memcmp(head.data(), kMagic, 8) != 0)
    refuse(file, "not a hywave checkpoint, or truncated" + prev);
  const auto version = get<std::uint32_t>(head, 8);
  if (version != kCheckpointVersion)
    refuse(file, fmt::format("checkpoint format {} is not this build's ({})", version, kCheckpointVersion));
  const auto hash = get<std::uint64_t>(head, 12), size = get<std::uint64_t>(head, 20),
             sum = get<std::uint64_t>(head, 28);
  if (hash != case_hash)
    refuse(file, "the checkpoint was written for another case: the case file or a --set differs "
                 "from the run's (only time.end, output.checkpoint_every, output.checkpoint_wall, "
                 "output.progress_every, output.fields_format and output.fields_precision may change on resume)");
  if (bytes - kHeader != size)
    refuse(file, fmt::format("the checkpoint is truncated or damaged: {} of {} bytes{}", bytes - kHeader, size, prev));
  std::string payload(size, '\0');
  if (!f.read(payload.data(), static_cast<std::streamsize>(size))) refuse(file, "cannot read the checkpoint" + prev);
  if (fnv1a64(payload) != sum) refuse(file, "the checkpoint is corrupted (checksum mismatch)" + prev);
  return payload;
}

}  // namespace hywave
