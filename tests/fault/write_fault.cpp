// LD_PRELOAD shim for the fault-injection tests (tests/test_run_integrity.cpp): write(2)
// and writev(2) to regular files fail with ENOSPC, as on a full disk, once
// HYWAVE_FAULT_AFTER bytes have gone to the files whose path contains HYWAVE_FAULT_PATH
// (every regular file when it is unset). Without HYWAVE_FAULT_AFTER it changes nothing.
// A fixture, not a test: the tests that load it assert that the fault took effect (exit 4
// and "No space left on device" naming the file), so a shim that injected nothing fails them.
#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

std::atomic<long long> g_written{0};

long long limit() {
  static const long long n = [] {
    const char* v = std::getenv("HYWAVE_FAULT_AFTER");
    return v ? std::atoll(v) : -1LL;
  }();
  return n;
}

bool watched(int fd) {
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return false;
  const char* part = std::getenv("HYWAVE_FAULT_PATH");
  if (!part || !*part) return true;
  char link[64], path[4096];
  std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = readlink(link, path, sizeof path - 1);
  if (n <= 0) return false;
  path[n] = '\0';
  return std::strstr(path, part) != nullptr;
}

// true: this write of n bytes finds the disk full
bool full(int fd, std::size_t n) {
  if (limit() < 0 || !watched(fd)) return false;
  long long before = g_written.load();
  while (true) {
    if (before + static_cast<long long>(n) > limit()) return true;
    if (g_written.compare_exchange_weak(before, before + static_cast<long long>(n))) return false;
  }
}

}  // namespace

extern "C" ssize_t write(int fd, const void* buf, size_t n) {
  using Fn = ssize_t (*)(int, const void*, size_t);
  static const Fn real = reinterpret_cast<Fn>(dlsym(RTLD_NEXT, "write"));
  if (full(fd, n)) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd, buf, n);
}

extern "C" ssize_t writev(int fd, const struct iovec* iov, int count) {
  using Fn = ssize_t (*)(int, const struct iovec*, int);
  static const Fn real = reinterpret_cast<Fn>(dlsym(RTLD_NEXT, "writev"));
  std::size_t n = 0;
  for (int i = 0; i < count; ++i) n += iov[i].iov_len;
  if (full(fd, n)) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd, iov, count);
}
