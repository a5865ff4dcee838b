#pragma once
// An SPH domain's open ends. A coupling region [L_a, L_b] that starts at the SPH domain's
// x_min makes the left end open (relaxation zone [L_a, L_b], open zone [L_a - w_open,
// L_a]); one that ends at its x_max makes the right end open (mirrored). w_open: the
// kernel support rounded up to whole particle layers (open_width).
#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "coupling/open_boundary.hpp"
#include "sph/flume.hpp"

namespace hywave::coupling {

struct OpenLayout {
  sph::FlumeEnds ends;                 // the flume's open ends (outer boundaries)
  std::vector<OpenEndGeometry> zones;  // one per open end
};

// The open zone's width: the kernel support in whole layers of dx.
double open_width(const sph::Kernel& K, double dx);
// Throws std::invalid_argument (with the region's index in `index`) when a region touches
// neither end, or two touch one end.
OpenLayout open_layout(double x_min, double x_max, const std::vector<std::array<double, 2>>& regions,
                       double beta, double w_open, std::size_t* index = nullptr);
// Builds the open boundaries of `flume` (made with layout.ends) and sets the initial
// kinds. return_current_window > 0: with the return current.
std::shared_ptr<OpenBoundaries> attach_open_boundaries(const OpenBoundarySettings& s,
                                                       std::function<double(double)> bed,
                                                       double return_current_window, sph::Flume& flume,
                                                       const OpenLayout& layout,
                                                       std::shared_ptr<const FarField> far);
// The open boundaries' update after an SPH step of dt (OpenBoundaries::apply: the far
// field at the open and relaxation particles, kinds, inflow and outflow), between steps.
void open_boundary_step(OpenBoundaries& open, sph::Flume& flume, double dt);

}  // namespace hywave::coupling
