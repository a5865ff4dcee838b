#pragma once
// SIGTERM, SIGINT, SIGUSR1 and SIGUSR2: the first asks the run to stop at the next safe point (after the
// current step, or between the settling's steps, or as soon as the case is read); it then
// writes a checkpoint and consistent outputs. One stop is often delivered more than once
// (`timeout`, batch schedulers and mpirun signal the process and then its group): a
// repeated signal within kRepeatWindow seconds of the first is taken as the same request.
// A signal that comes later ends the process at once with 128 + the signal, as does SIGQUIT
// (its default action) or SIGKILL. Under mpirun, SIGUSR1 or SIGUSR2 is the stop to send:
// OpenMPI's mpirun passes them on to every rank, whereas a SIGTERM makes it kill the ranks
// one second later (odls_base_sigkill_timeout), and a second SIGTERM at once
// (docs/parallel.md).
namespace hywave {

inline constexpr double kRepeatWindow = 2.0;  // [s]

void install_stop_handlers();  // at the start of the process (main)
int stop_signal();  // the first signal received, or 0

}  // namespace hywave
