#include "app/assemble.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"
#include "sph/kernel.hpp"
#include "waves/wave_theory.hpp"

namespace hywave {

sph::FlumeConfig flume_config(const io::Case& c) {
  const io::SphSettings& s = c.sph;
  sph::FlumeConfig f;
  f.x_min = s.x_min;
  f.x_max = s.x_max;
  if (c.bathymetry && !c.bathymetry->points.empty())
    f.bed = c.bathymetry->points;
  else
    f.bed = {{s.x_min, -c.water_depth}};
  const double d = c.max_depth(s.x_min, s.x_max);
  std::unique_ptr<waves::WaveTheory> theory;
  if (c.waves) {
    theory = waves::make_wave_theory(*c.waves, d, c.gravity);
    f.wave_height = theory->height();
  }
  sph::SolverConfig& cfg = f.solver;
  cfg.dx = s.dx;
  cfg.h_over_dx = s.h_over_dx;
  cfg.kernel = sph::Kernel::parse(s.kernel);
  cfg.rho0 = c.rho0;
  cfg.c0 = s.c0 ? *s.c0 : 10.0 * std::sqrt(c.gravity * (d + f.wave_height));  // docs/design.md §3
  cfg.gz = -c.gravity;
  cfg.delta = s.delta;
  cfg.alpha = s.alpha;
  cfg.cfl = c.cfl;
  cfg.scheme = s.scheme == "paper" ? sph::Scheme::paper : sph::Scheme::dual;
  cfg.cfl_advection = s.cfl_advection;
  cfg.cfl_acoustic = s.cfl_acoustic;
  if (s.reference_speed) cfg.reference_speed = *s.reference_speed;
  if (c.dt) cfg.fixed_dt = *c.dt;
  using Start = sph::FlumeConfig::Start;
  f.start = c.initial == "standing_wave" ? Start::standing_wave
            : c.initial == "water_column" ? Start::water_column
                                          : Start::still;
  f.standing_amplitude = c.standing_amplitude;
  f.standing_wavelength = c.standing_wavelength;
  f.column_x_max = c.column_x_max;
  if (s.wave_maker) {
    if (!theory) throw InputError("sph.wave_maker", "a wave maker needs a waves: section (height, period)");
    f.piston = sph::FlumeConfig::Piston{theory->height(), theory->period(), c.ramp_time, s.wave_maker_order};
  }
  for (const auto& z : s.damping_zones) f.damping_zones.push_back({z[0], z[1]});
  f.surface_reading = sph::parse_surface_reading(s.surface_reading);
  f.ghost_mls = s.ghost_interpolation == "mls";
  return f;
}

std::unique_ptr<coupling::FarField> analytic_far_field(const io::Case& c, double depth) {
  const std::string& s = c.coupling.source;
  const double ramp = c.coupling.ramp_time;
  if (s == "still") return std::make_unique<coupling::StillWater>();
  if (s == "current") return std::make_unique<coupling::UniformCurrent>(c.coupling.current, std::max(0.0, ramp));
  if (s == "theory") {
    if (!c.waves) throw InputError("coupling.source", "source 'theory' needs a waves: section");
    return std::make_unique<coupling::TheoryFarField>(waves::make_wave_theory(*c.waves, depth, c.gravity),
                                                      ramp >= 0.0 ? ramp : c.ramp_time);
  }
  throw InputError("coupling.source",
                   "source '" + s + "' is not an analytic far field (theory, still or current)");
}

coupling::OpenLayout open_layout(const io::Case& c) {
  const sph::Kernel K(sph::Kernel::parse(c.sph.kernel), c.sph.h_over_dx * c.sph.dx);
  std::size_t i = 0;
  try {
    return coupling::open_layout(c.sph.x_min, c.sph.x_max, c.coupling.regions, c.coupling.beta,
                                 coupling::open_width(K, c.sph.dx), &i);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("coupling.regions[{}]", i), e.what());
  }
}

std::shared_ptr<coupling::OpenBoundaries> attach_open_boundaries(const io::Case& c, sph::Flume& flume,
                                                                 const coupling::OpenLayout& layout,
                                                                 std::shared_ptr<const coupling::FarField> far) {
  const sph::Solver& S = flume.solver();
  coupling::OpenBoundarySettings s;
  s.dx = c.sph.dx;
  s.rho0 = c.rho0;
  s.c0 = S.config().c0;
  s.g = c.gravity;
  s.z_top = flume.z_top();
  s.fit_terms = c.coupling.open_fit == "linear" ? 3 : c.coupling.open_fit == "shepard" ? 1 : 6;
  s.relax_w = c.coupling.relax_w;
  // the dual scheme's advection steps blend as the paper scheme's steps would over them
  if (S.config().scheme == sph::Scheme::dual) s.blend_dt = c.cfl * S.config().h() / S.config().c0;
  s.inflow = c.coupling.open_inflow == "segments" ? coupling::OpenBoundarySettings::Inflow::segments
                                                  : coupling::OpenBoundarySettings::Inflow::rows;
  const sph::FlumeConfig fc = flume_config(c);  // the bed, as the flume has it
  return coupling::attach_open_boundaries(s, [fc](double x) { return fc.bed_z(x); },
                                          c.coupling.return_current ? c.coupling.return_current_window : 0.0,
                                          flume, layout, std::move(far));
}

}  // namespace hywave
