#pragma once
// A run of one case: builds the models from the case, advances them, writes the outputs
// (gauges.csv, theory.csv, probes.csv, summary.json, fields/*.vtu + .pvd, log.txt).
#include <memory>
#include <string>
#include <vector>

#include "app/assemble.hpp"
#include "io/case.hpp"

namespace hywave {

struct RunOptions {
  std::string out_dir;
  int threads = 0;
  bool progress = true;
  bool resume = false;  // go on from out_dir's checkpoint (app/checkpoint.hpp)
};

class Simulation {
 public:
  explicit Simulation(io::Case c);
  ~Simulation();
  // Runs to the end (returns 0), or until SIGTERM or SIGINT (returns the signal, after a
  // checkpoint, the outputs and the summary); throws UnstableError after writing the last
  // good state and the summary, and InputError when a checkpoint to resume is refused.
  int run(const RunOptions& opt);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hywave
