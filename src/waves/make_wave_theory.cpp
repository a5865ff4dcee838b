// Factory of wave theories. Checks what each theory needs and throws one ParameterError
// listing every problem found (parameters named as in WaveParams).
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/error.hpp"
#include "waves/jonswap_wave.hpp"
#include "waves/linear_wave.hpp"
#include "waves/stokes2_wave.hpp"
#include "waves/stream_function_wave.hpp"
#include "waves/wave_theory.hpp"

namespace hywave::waves {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

const char* to_string(WaveType t) {
  switch (t) {
    case WaveType::linear: return "linear";
    case WaveType::stokes2: return "stokes2";
    case WaveType::stream_function: return "stream_function";
    case WaveType::jonswap: return "jonswap";
  }
  return "?";
}

std::unique_ptr<WaveTheory> make_wave_theory(const WaveParams& p, double depth, double g) {
  std::vector<ParameterError::Problem> errors;
  auto fail = [&errors](const std::string& parameter, const std::string& message) {
    errors.push_back({parameter, message});
  };
  if (!positive(depth)) fail("depth", "water depth must be positive (got " + num(depth) + " m)");
  if (!positive(g)) fail("g", "gravity must be positive (got " + num(g) + " m/s^2)");
  if (!std::isfinite(p.x_ref)) fail("x_ref", "phase reference must be finite");

  if (p.type != WaveType::jonswap) {
    if (!positive(p.height)) fail("height", "wave height must be positive (got " + num(p.height) + " m)");
    if (!positive(p.period)) fail("period", "wave period must be positive (got " + num(p.period) + " s)");
    if (p.type == WaveType::stream_function) {
      if (p.order < 1 || p.order > 128)
        fail("order", "Fourier order must be in 1..128 (got " + std::to_string(p.order) +
                          "); 20 suits most waves, 32 or more the steepest");
      if (!std::isfinite(p.current)) fail("current", "mean Eulerian current must be finite");
    }
    if (errors.empty()) {
      // No regular wave exists at or beyond the highest wave (all theories; see breaking_height.cpp).
      const double hb = breaking_height(p.period, depth, g);
      if (p.height >= hb)
        fail("height", "H = " + num(p.height) + " m is at or beyond the breaking height " + num(hb) +
                           " m for T = " + num(p.period) + " s in d = " + num(depth) +
                           " m (Fenton 1990); lower the height below " + num(hb) + " m");
    }
  } else {
    if (!positive(p.hs)) fail("hs", "significant wave height must be positive (got " + num(p.hs) + " m)");
    if (!positive(p.tp)) fail("tp", "peak period must be positive (got " + num(p.tp) + " s)");
    if (!(std::isfinite(p.gamma) && p.gamma >= 1.0))
      fail("gamma", "peak enhancement factor must be >= 1 (got " + num(p.gamma) +
                        "; 1 is Pierson-Moskowitz, 3.3 the JONSWAP mean)");
    if (p.components < 1 || p.components > 100000)
      fail("components", "number of components must be in 1..100000 (got " +
                             std::to_string(p.components) + ")");
    if (!(positive(p.f_min_factor) && std::isfinite(p.f_max_factor) && p.f_max_factor > p.f_min_factor))
      fail("f_min_factor", "frequency band needs 0 < f_min < f_max, multiples of 1/tp (got " +
                               num(p.f_min_factor) + ", " + num(p.f_max_factor) + ")");
    else if (!(p.f_min_factor < 1.0 && p.f_max_factor > 1.0))
      fail("f_min_factor", "frequency band [" + num(p.f_min_factor) + ", " + num(p.f_max_factor) +
                               "]/tp must contain the peak 1/tp");
    if (errors.empty()) {
      const double hb = breaking_height(p.tp, depth, g);
      if (p.hs >= hb)
        fail("hs", "Hs = " + num(p.hs) + " m is at or beyond the breaking height " + num(hb) +
                       " m of a regular wave of period tp = " + num(p.tp) + " s in d = " +
                       num(depth) + " m; lower Hs");
    }
  }
  if (!errors.empty()) throw ParameterError(std::move(errors));

  if (p.type == WaveType::linear) return std::make_unique<LinearWave>(p.height, p.period, depth, g, p.x_ref);
  if (p.type == WaveType::stokes2) return std::make_unique<Stokes2Wave>(p.height, p.period, depth, g, p.x_ref);
  if (p.type == WaveType::stream_function)
    return std::make_unique<StreamFunctionWave>(p.height, p.period, depth, g, p.x_ref, p.order, p.current);
  JonswapParams j;
  j.hs = p.hs;
  j.tp = p.tp;
  j.gamma = p.gamma;
  j.seed = p.seed;
  j.components = p.components;
  j.f_min_factor = p.f_min_factor;
  j.f_max_factor = p.f_max_factor;
  j.x_ref = p.x_ref;
  return std::make_unique<JonswapWave>(j, depth, g);
}

}  // namespace hywave::waves
