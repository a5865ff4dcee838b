#pragma once
// The assembly: the one place that reads a case (io::Case) to build the models' own
// configurations. The models (sph, fnpf, coupling, waves) know nothing of the case file.
#include <memory>

#include "coupling/far_field.hpp"
#include "coupling/sph_open.hpp"
#include "io/case.hpp"
#include "sph/flume.hpp"

namespace hywave {

// The SPH flume of the case's sph: section (the bed, the start, the scheme, c0, the
// paddle and the sponges).
sph::FlumeConfig flume_config(const io::Case& c);
// The analytic far field of coupling.source theory | still | current, for the SPH's open
// ends (depth: the generation depth).
std::unique_ptr<coupling::FarField> analytic_far_field(const io::Case& c, double depth);
// The SPH's open ends from coupling.regions (InputError at coupling.regions[i] when a
// region is at neither end, or two at one)
coupling::OpenLayout open_layout(const io::Case& c);
// The open boundaries of the case's coupling: section on `flume` (see coupling/sph_open.hpp)
std::shared_ptr<coupling::OpenBoundaries> attach_open_boundaries(const io::Case& c, sph::Flume& flume,
                                                                 const coupling::OpenLayout& layout,
                                                                 std::shared_ptr<const coupling::FarField> far);

}  // namespace hywave
