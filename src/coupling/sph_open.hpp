#pragma once
// An SPH domain's open ends from a case's coupling: section. A coupling region [L_a, L_b]
// that starts at sph.x_min makes the left end open (relaxation zone [L_a, L_b], open zone
// [L_a - w_open, L_a]); one that ends at sph.x_max makes the right end open (mirrored).
// w_open: the kernel support rounded up to whole particle layers.
#include <memory>
#include <vector>

#include "coupling/open_boundary.hpp"
#include "io/case.hpp"
#include "sph/flume.hpp"

namespace hywave::coupling {

struct OpenLayout {
  sph::FlumeEnds ends;                 // the flume's open ends (outer boundaries)
  std::vector<OpenEndGeometry> zones;  // one per open end
};

// Throws InputError when a region touches neither end of the SPH domain.
OpenLayout open_layout(const io::Case& c);

// Builds the open boundaries of `flume` (made with layout.ends), sets the initial kinds
// and hooks their update after every SPH step. The flume must outlive the result.
std::shared_ptr<OpenBoundaries> attach_open_boundaries(const io::Case& c, sph::Flume& flume,
                                                       const OpenLayout& layout,
                                                       std::shared_ptr<const FarField> far);

}  // namespace hywave::coupling
