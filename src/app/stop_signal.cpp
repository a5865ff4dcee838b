#include "app/stop_signal.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>

namespace hywave {

namespace {

// A signal handler can reach only static storage: the one flag of the process (lock-free,
// so that the handler, on whichever thread it runs, and the run's loop see one value).
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_stop_signal(int sig) {
  if (g_signal.load() != 0) _exit(128 + sig);
  g_signal.store(sig);
}

}  // namespace

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  for (int sig : {SIGTERM, SIGINT}) {
    struct sigaction old {};
    sigaction(sig, nullptr, &old);
    if (old.sa_handler == SIG_IGN) continue;  // a background job started to ignore it keeps doing so
    sigaction(sig, &sa, nullptr);
  }
}

int stop_signal() { return g_signal.load(); }

}  // namespace hywave
