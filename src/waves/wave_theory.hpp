#pragma once
// Wave theories behind one interface. Phase convention (docs/design.md §5):
//   eta = H/2 cos(k (x - x_ref) - omega t) + higher harmonics,
// z up, still water at z = 0, flat bed at z = -depth, velocities u = dphi/dx, w = dphi/dz.
#include <memory>
#include <string>

namespace hywave::waves {

struct Velocity {
  double u = 0.0;  // horizontal, m/s
  double w = 0.0;  // vertical, m/s
};

class WaveTheory {
 public:
  virtual ~WaveTheory() = default;
  virtual std::string name() const = 0;
  // Free-surface elevation eta(x, t) [m].
  virtual double eta(double x, double t) const = 0;
  // Particle velocity at (x, z) [m/s], z in [-depth, eta].
  virtual Velocity velocity(double x, double z, double t) const = 0;
  // Velocity potential phi(x, z, t) [m^2/s]. Includes the uniform Bernoulli drift
  // term (a function of t only), so that phi(x, eta, t) obeys the free-surface
  // dynamic condition phi_t = -g eta - |grad phi|^2 / 2 with zero Bernoulli constant.
  virtual double potential(double x, double z, double t) const = 0;
  // Characteristic (peak) period, wavelength and height, for derived quantities.
  virtual double period() const = 0;
  virtual double wavelength() const = 0;
  virtual double height() const = 0;
  virtual double depth() const = 0;
};

// Linear dispersion: solves omega^2 = g k tanh(k d) for k (Newton, to round-off).
double wavenumber(double omega, double depth, double g);

// Height of the highest (breaking) steady wave of the given period in the given depth:
// Fenton's (1990) rational fit of Williams' (1981) highest-wave solutions, H_max/d as a
// function of L/d, evaluated with the LINEAR wavelength L of the period (see
// breaking_height.cpp: conservative, since the actual highest wave is longer).
double breaking_height(double period, double depth, double g);

enum class WaveType { linear, stokes2, stream_function, jonswap };
const char* to_string(WaveType t);  // "linear", "stokes2", "stream_function", "jonswap"

struct WaveParams {
  WaveType type = WaveType::stokes2;
  double height = 0.0;           // H [m] (regular)
  double period = 0.0;           // T [s] (regular)
  double x_ref = 0.0;            // phase reference [m]
  // stream function
  int order = 20;                // Fourier order N
  double current = 0.0;          // mean Eulerian current [m/s] (0: Stokes' first definition)
  // jonswap
  double hs = 0.0, tp = 0.0, gamma = 3.3;
  unsigned long long seed = 1;
  int components = 256;
  double f_min_factor = 0.5, f_max_factor = 3.0;  // frequency band as multiples of 1/tp
};

// Builds the theory of the given parameters; throws one ParameterError listing every
// impossible one, named as in WaveParams, and "depth" and "g" (e.g. a wave beyond
// breaking for the stream-function solver).
std::unique_ptr<WaveTheory> make_wave_theory(const WaveParams& p, double depth, double g);

}  // namespace hywave::waves
