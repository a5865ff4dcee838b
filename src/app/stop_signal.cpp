#include "app/stop_signal.hpp"

#include <time.h>
#include <unistd.h>

#include <atomic>
#include <csignal>

namespace hywave {

namespace {

// A signal handler can reach only static storage: the flag of the process and the time
// of the first signal (lock-free, so that the handler, on whichever thread it runs, and
// the run's loop see one value).
std::atomic<int> g_signal{0};
std::atomic<long long> g_first_ns{0};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<long long>::is_always_lock_free);

long long now_ns() {  // clock_gettime is async-signal-safe (POSIX.1-2008)
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

extern "C" void on_stop_signal(int sig) {
  const long long now = now_ns();
  int none = 0;
  if (g_signal.compare_exchange_strong(none, sig)) {
    g_first_ns.store(now);
    return;
  }
  if (static_cast<double>(now - g_first_ns.load()) * 1e-9 >= kRepeatWindow) _exit(128 + sig);
  // within the window: the same stop, delivered again (to the process and to its group)
}

}  // namespace

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  for (int sig : {SIGTERM, SIGINT, SIGUSR1, SIGUSR2}) {
    struct sigaction old {};
    sigaction(sig, nullptr, &old);
    if (old.sa_handler == SIG_IGN) continue;  // a background job started to ignore it keeps doing so
    sigaction(sig, &sa, nullptr);
  }
}

int stop_signal() { return g_signal.load(); }

}  // namespace hywave
