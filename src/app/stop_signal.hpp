#pragma once
// SIGTERM and SIGINT during a run: the first asks the run to stop after its current step
// (it then writes a checkpoint and consistent outputs); a second ends the process at once
// with 128 + the signal.
namespace hywave {

void install_stop_handlers();  // at the start of the process (main)
int stop_signal();  // the first signal received, or 0

}  // namespace hywave
