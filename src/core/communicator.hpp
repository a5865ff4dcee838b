#pragma once
// The ranks of a run and the messages between them: MPI_COMM_WORLD when an MPI launcher
// started the process (core/mpi_environment.hpp), else one rank and no messages. What the
// strip decomposition of the SPH (sph/decomposition.hpp) and the outputs need, without
// MPI's header in the models. Every call but rank() and size() is collective over the
// ranks it names: all ranks make the same calls in the same order.
#include <cstdint>
#include <vector>

#include "core/timer.hpp"

namespace hywave {

class Communicator {
 public:
  Communicator() = default;  // one rank
  // MPI_COMM_WORLD where MPI was initialised (MpiEnvironment), else one rank
  static Communicator world();
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }

  // Reductions over all ranks, element-wise and in place
  void max(double* v, int n) const;
  void sum(double* v, int n) const;
  double max(double v) const { max(&v, 1); return v; }
  double sum(double v) const { sum(&v, 1); return v; }
  std::int64_t sum(std::int64_t v) const;
  void sum(std::int64_t* v, int n) const;
  // Each v[k] from the one rank with mine[k] set (the others' v[k] are not read), NaN
  // carried: every rank then holds the owners' values. One rank: v as it is.
  void from_owners(std::vector<double>& v, const std::vector<std::uint8_t>& mine) const;
  // Every rank's value, in rank order
  std::vector<double> gather(double v) const;
  // Every rank's vector (each of the same length), one after another in rank order
  std::vector<double> gather(const std::vector<double>& v) const;
  // Blocks of doubles to every rank: send[q] goes to rank q, recv[q] comes from it
  // (sizes exchanged first; empty blocks cost no message)
  void all_to_all(const std::vector<std::vector<double>>& send, std::vector<std::vector<double>>& recv) const;
  // Non-blocking point-to-point exchange with known sizes: recv[q] (sized by the caller)
  // from rank q and send[q] to it, for every q with a non-empty block; waits for all.
  // Returns the messages sent.
  int exchange(const std::vector<std::vector<double>>& send, std::vector<std::vector<double>>& recv) const;
  void barrier() const;
  // wall time spent in this communicator's calls (waiting for other ranks included)
  const Stopwatch& wait() const { return wait_; }

 private:
  bool mpi_ = false;
  int rank_ = 0, size_ = 1;
  mutable Stopwatch wait_;
};

}  // namespace hywave
