#pragma once
// A run of one case: builds the models from the case, advances them, writes the outputs
// (gauges.csv, theory.csv, probes.csv, summary.json, fields/*.vtu + .pvd, log.txt).
#include <memory>
#include <string>
#include <vector>

#include "fnpf/tank.hpp"
#include "io/case.hpp"
#include "waves/wave_theory.hpp"

namespace hywave {

// Quantities derived from a case (printed by `hywave check`, logged by `run`).
struct Derived {
  double dt = 0.0;
  long steps = 0;
  double wavelength = 0.0, kh = 0.0, steepness = 0.0, period = 0.0;
  std::vector<double> points_per_wavelength;  // per FNPF domain
  long fnpf_nodes = 0;
  // SPH (when the case has an sph: section)
  long particles = 0;        // fluid particles of the still-water state
  double c0 = 0.0, h = 0.0, sph_dt = 0.0, height_over_dx = 0.0;
  // dual scheme: the advection step in slow flow (|u| <= U_ref) and the acoustic sub-step
  // (sph_dt); paper scheme: sph_dt is its step and sph_dt_advection 0
  double sph_dt_advection = 0.0;
  long sph_substeps = 0;  // acoustic (sub-)steps over the run
  double settle_time = 0.0;  // sph.settle_time (s before t = 0)
  // coupling.return_current with regular waves and one open end: the Stokes transport
  // g H^2 / (8 c) over the depth there, about what the current comes to (summary.json
  // reports the value reached)
  double return_current = 0.0, return_window = 0.0;
  double estimated_seconds = 0.0;
  double estimated_bytes = 0.0;  // peak memory (docs/performance.md: per particle, per node)
  std::vector<std::string> lines() const;
};

Derived derive(const io::Case& c);

// What `check` and `run` refuse to start unless --force: a case beyond these is most often
// a unit or a digit wrong (docs/case-format.md). memory_bytes 0: 80 % of this machine's.
struct RunLimits {
  double particles = 2e7, nodes = 2e7, steps = 1e8, memory_bytes = 0.0;
};
// Throws InputError naming each estimate over its limit and the option that raises it.
void check_limits(const Derived& d, const RunLimits& limits);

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
