#include "app/stop_signal.hpp"

#include <unistd.h>

#include <csignal>

namespace hywave {

namespace {

// A signal handler can reach only static storage: the one flag of the process.
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int sig) {
  if (g_signal != 0) _exit(128 + sig);
  g_signal = sig;
}

}  // namespace

void install_stop_handlers() {
  g_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
}

int stop_signal() { return g_signal; }

}  // namespace hywave
