#include "coupling/sph_open.hpp"

#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/timer.hpp"
#include "sph/kernel.hpp"
#include "sph/solver.hpp"

namespace hywave::coupling {

namespace {

double open_width(const io::Case& c) {
  const sph::Kernel K(sph::Kernel::parse(c.sph.kernel), c.sph.h_over_dx * c.sph.dx);
  return std::ceil(K.support() / c.sph.dx - 1e-9) * c.sph.dx;
}

}  // namespace

OpenLayout open_layout(const io::Case& c) {
  OpenLayout L;
  const double tol = 1e-9 * std::max(1.0, std::abs(c.sph.x_max - c.sph.x_min));
  const double w = open_width(c);
  for (std::size_t i = 0; i < c.coupling.regions.size(); ++i) {
    const auto& r = c.coupling.regions[i];
    OpenEndGeometry g;
    g.beta = c.coupling.beta;
    if (std::abs(r[0] - c.sph.x_min) <= tol && !L.ends.left_outer) {
      g.side = +1;
      g.x_open = r[0];
      g.x_fluid = r[1];
      g.x_outer = r[0] - w;
      L.ends.left_outer = g.x_outer;
    } else if (std::abs(r[1] - c.sph.x_max) <= tol && !L.ends.right_outer) {
      g.side = -1;
      g.x_open = r[1];
      g.x_fluid = r[0];
      g.x_outer = r[1] + w;
      L.ends.right_outer = g.x_outer;
    } else {
      // the case checks report a region touching neither end with its line; here: two
      // regions at one end
      throw InputError(fmt::format("coupling.regions[{}]", i),
                       fmt::format("region [{}, {}]: one coupling region per open end of the "
                                   "SPH domain [{}, {}]",
                                   r[0], r[1], c.sph.x_min, c.sph.x_max));
    }
    L.zones.push_back(g);
  }
  return L;
}

std::shared_ptr<OpenBoundaries> attach_open_boundaries(const io::Case& c, sph::Flume& flume,
                                                       const OpenLayout& layout,
                                                       std::shared_ptr<const FarField> far) {
  sph::Solver& S = flume.solver();
  OpenBoundarySettings s;
  s.dx = c.sph.dx;
  s.rho0 = c.rho0;
  s.c0 = S.config().c0;
  s.g = c.gravity;
  s.z_top = flume.z_top();
  s.fit_terms = c.coupling.open_fit == "linear" ? 3 : c.coupling.open_fit == "shepard" ? 1 : 6;
  s.relax_w = c.coupling.relax_w;
  // the dual scheme's advection steps blend as the paper scheme's steps would over them
  if (S.config().scheme == sph::Scheme::dual) s.blend_dt = c.cfl * S.config().h() / S.config().c0;
  s.inflow = c.coupling.open_inflow == "segments" ? OpenBoundarySettings::Inflow::segments
                                                  : OpenBoundarySettings::Inflow::rows;
  auto ob = std::make_shared<OpenBoundaries>(s, [&c](double x) { return c.bed(x); }, std::move(far));
  if (c.coupling.return_current) ob->enable_return_current(c.coupling.return_current_window);
  for (const auto& g : layout.zones) ob->add_end(g);
  ob->classify_initial(S.particles());
  OpenBoundaries* raw = ob.get();
  S.after_step.push_back([raw](sph::Solver& sv, double dt) {
    raw->apply(sv.particles(), sv.cells(), sv.kernel(), sv.time(), dt);
  });
  return ob;
}

}  // namespace hywave::coupling
