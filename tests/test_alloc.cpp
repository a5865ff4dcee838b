// The SPH step allocates nothing once its buffers have grown: every array of the step
// (cell and pair lists, the frozen configuration, the ghosts' stencils, the derivatives,
// the sort's reordering) keeps its capacity between steps. Counted by replacing the global
// operator new for this test binary; the count is taken only around the steps. A sloshing
// tank (T = 0.74 s), 20 steps after its first second.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "app/assemble.hpp"
#include "io/case.hpp"
#include "coupling/sph_open.hpp"
#include "sph/flume.hpp"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace hywave;

namespace {
long allocations_in_steps(const char* scheme, int steps, const char* extra = "") {
  const io::Case c = io::read_case_text(std::string(R"(
name: alloc
water_depth: 0.2
tank: {x_min: 0.0, x_max: 0.4}
time: {end: 2.0}
initial: {type: standing_wave, amplitude: 0.01, wavelength: 0.8}
sph: {x_min: 0.0, x_max: 0.4, dx: 0.02, scheme: )") + scheme + extra + "}\n",
                                        "alloc.yaml");
  sph::Flume flume(flume_config(c));
  // the buffers grow to their steady sizes: a whole period of the sloshing (the particles'
  // box at its largest) and the sorts every sort_every steps that carry the derivatives
  while (flume.time() < 1.0) flume.step();
  allocations = 0;
  counting = true;
  for (int k = 0; k < steps; ++k) flume.step();
  counting = false;
  return allocations.load();
}
}  // namespace

TEST(SphSolver, DualStepAllocatesNothingInTheSteadyState) {
  EXPECT_EQ(allocations_in_steps("dual", 20), 0);
}

// the riemann viscosity, and the ghosts' live MLS interpolation (node lists rebuilt with
// every cell list)
TEST(SphSolver, DualStepWithRiemannAndMlsGhostsAllocatesNothing) {
  EXPECT_EQ(allocations_in_steps("dual", 20, ", viscosity: riemann, ghost_interpolation: mls"), 0);
}

TEST(SphSolver, PaperStepAllocatesNothingInTheSteadyState) {
  EXPECT_EQ(allocations_in_steps("paper", 20), 0);
}

// An SPH domain with two open ends (a uniform current through it): the step and the open
// boundaries' update, with particles entering and leaving every few steps.
TEST(SphSolver, OpenBoundaryStepAllocatesNothingInTheSteadyState) {
  const io::Case c = io::read_case_text(R"(
name: alloc_open
water_depth: 0.5
tank: {x_min: 0.0, x_max: 3.0}
time: {end: 3.0}
sph: {x_min: 0.5, x_max: 2.5, dx: 0.05, kernel: gaussian}
coupling: {source: current, current: 0.1, ramp_time: 0.2,
           regions: [{x_min: 0.5, x_max: 1.0}, {x_min: 2.0, x_max: 2.5}]}
)", "alloc_open.yaml");
  const coupling::OpenLayout layout = open_layout(c);
  sph::Flume flume(flume_config(c), layout.ends);
  auto open = attach_open_boundaries(c, flume, layout, analytic_far_field(c, 0.5));
  auto step = [&] { coupling::open_boundary_step(*open, flume, flume.step()); };
  while (flume.time() < 1.0) step();
  const auto in0 = open->ledger().injected, out0 = open->ledger().removed_outside;
  allocations = 0;
  counting = true;
  for (int k = 0; k < 100; ++k) step();
  counting = false;
  EXPECT_GT(open->ledger().injected + open->ledger().removed_outside, in0 + out0);  // it changed
  EXPECT_EQ(allocations.load(), 0);
}
