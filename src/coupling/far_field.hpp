#pragma once
// The far field seen by the SPH near field (docs/design.md §1, §4): surface elevation eta(x, t)
// and velocity (u, w)(x, z, t). Two uses, one code path: an analytic wave theory (one-way:
// SPH flumes that generate and absorb waves through open relaxation boundaries, no paddle)
// and, later, the FNPF tank (two-way: it also receives the SPH free surface as feedback).
#include <memory>

#include "waves/wave_theory.hpp"

namespace hywave::io {
struct Case;
}

namespace hywave::coupling {

class FarField {
 public:
  virtual ~FarField() = default;
  virtual double eta(double x, double t) const = 0;
  // Velocity at (x, z); z above eta(x, t) is evaluated as given (wave theories extend
  // smoothly a little above the surface; the SPH asks there only within dx of it).
  virtual waves::Velocity velocity(double x, double z, double t) const = 0;
  // After prepare(t), eta and velocity at that t may be called from several threads at
  // once (a far field that caches per time fills its cache here).
  virtual void prepare(double /*t*/) const {}
  // SPH -> far field feedback (paper §4.2.4: eta^S and w~^S over the coupling zone).
  // One-way far fields ignore it.
  virtual void feedback(double /*x*/, double /*eta_sph*/, double /*w_sph*/, double /*t*/) {}
};

// Still water: eta = 0, u = w = 0.
class StillWater final : public FarField {
 public:
  double eta(double, double) const override { return 0.0; }
  waves::Velocity velocity(double, double, double) const override { return {}; }
};

// A uniform current U over a flat still surface: eta = 0, (u, w) = (r(t) U, 0), with the
// start-up ramp r (waves/ramp.hpp; none for ramp_time 0). Started impulsively, the current
// must first set up the surface slope that accelerates the water between the two open ends
// (a shallow-water adjustment over L / sqrt(g d)); the ramp lets it do so gradually.
class UniformCurrent final : public FarField {
 public:
  explicit UniformCurrent(double U, double ramp_time = 0.0) : U_(U), ramp_time_(ramp_time) {}
  double eta(double, double) const override { return 0.0; }
  waves::Velocity velocity(double, double, double t) const override;

 private:
  double U_, ramp_time_;
};

// A wave theory, multiplied by the start-up ramp r(t) (waves/ramp.hpp) like the FNPF's
// generation zones and the piston, so that coupled and FNPF-only runs start alike.
class TheoryFarField final : public FarField {
 public:
  TheoryFarField(std::unique_ptr<waves::WaveTheory> theory, double ramp_time);
  double eta(double x, double t) const override;
  waves::Velocity velocity(double x, double z, double t) const override;
  const waves::WaveTheory& theory() const { return *theory_; }

 private:
  std::unique_ptr<waves::WaveTheory> theory_;
  double ramp_time_;
};

}  // namespace hywave::coupling
