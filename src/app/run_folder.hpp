#pragma once
// The output folder of a run (--out DIR). It is created and probed for writing, and locked
// for the run's lifetime (flock on DIR/.hywave.lock, which holds the owner's PID): a second
// run into it is refused (exit 2) naming the first one's PID, and never mixes its rows with
// the first's. A fresh run into a folder that holds another run's outputs is refused unless
// --force, which clears those outputs first; --resume goes on with them. Under mpirun rank 0
// takes the lock and decides for all ranks (collective).
#include <string>
#include <vector>

#include "core/communicator.hpp"

namespace hywave {

// The names hywave writes into a run's folder (files and the folders fields/, checkpoint/).
const std::vector<std::string>& run_output_names();

class RunFolder {
 public:
  // Throws InputError (exit 2) when DIR cannot be written, is held by another run, or holds
  // an earlier run's outputs (a fresh run without `force`).
  RunFolder(const std::string& dir, const Communicator& comm, bool resume, bool force);
  ~RunFolder();  // releases the lock (the lock file stays, so that no other run races its removal)
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  // The earlier run's outputs present in `dir` (names relative to it)
  static std::vector<std::string> earlier_outputs(const std::string& dir);

 private:
  int fd_ = -1;
};

}  // namespace hywave
