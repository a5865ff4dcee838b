#include "coupling/sph_open.hpp"

#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "sph/kernel.hpp"
#include "sph/solver.hpp"

namespace hywave::coupling {

double open_width(const sph::Kernel& K, double dx) { return std::ceil(K.support() / dx - 1e-9) * dx; }

OpenLayout open_layout(double x_min, double x_max, const std::vector<std::array<double, 2>>& regions,
                       double beta, double w, std::size_t* index) {
  OpenLayout L;
  const double tol = 1e-9 * std::max(1.0, std::abs(x_max - x_min));
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const auto& r = regions[i];
    OpenEndGeometry g;
    g.beta = beta;
    if (std::abs(r[0] - x_min) <= tol && !L.ends.left_outer) {
      g.side = +1;
      g.x_open = r[0];
      g.x_fluid = r[1];
      g.x_outer = r[0] - w;
      L.ends.left_outer = g.x_outer;
    } else if (std::abs(r[1] - x_max) <= tol && !L.ends.right_outer) {
      g.side = -1;
      g.x_open = r[1];
      g.x_fluid = r[0];
      g.x_outer = r[1] + w;
      L.ends.right_outer = g.x_outer;
    } else {
      if (index) *index = i;
      throw std::invalid_argument(fmt::format("region [{}, {}]: one coupling region per open end of the "
                                              "SPH domain [{}, {}], starting or ending at it",
                                              r[0], r[1], x_min, x_max));
    }
    L.zones.push_back(g);
  }
  return L;
}

std::shared_ptr<OpenBoundaries> attach_open_boundaries(const OpenBoundarySettings& s,
                                                       std::function<double(double)> bed,
                                                       double return_current_window, sph::Flume& flume,
                                                       const OpenLayout& layout,
                                                       std::shared_ptr<const FarField> far) {
  sph::Solver& S = flume.solver();
  auto ob = std::make_shared<OpenBoundaries>(s, std::move(bed), std::move(far));
  if (return_current_window > 0) ob->enable_return_current(return_current_window);
  for (const auto& g : layout.zones) ob->add_end(g);
  ob->classify_initial(S.particles());
  return ob;
}

void open_boundary_step(OpenBoundaries& open, sph::Flume& flume, double dt) {
  sph::Solver& S = flume.solver();
  // one reference captured: the std::function holds it without allocating
  struct Step {
    OpenBoundaries& open;
    double t, dt;
  } step{open, S.time(), dt};
  S.edit_particles([&step](sph::Particles& P, const sph::CellList& cells, const sph::Kernel& K) {
    step.open.apply(P, cells, K, step.t, step.dt);
  });
  flume.exchange_strips();  // distributed: migration and halos of the particles as they are now
}

}  // namespace hywave::coupling
