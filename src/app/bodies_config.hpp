#pragma once
// The case's bodies (io::Body, docs/case-format.md "Bodies") as the rigid-body model's
// configurations (sph::RigidBodyConfig, sph/rigid_body.hpp). The model's defaults stand as
// the model gives them: the mass from the density and the polygon's area, the centre of
// gravity at the centroid, the inertia of a uniform body (sph::mass_properties).
#include <vector>

#include "io/case.hpp"
#include "sph/rigid_body.hpp"

namespace hywave {

// bodies[i] as the model takes it, validated (sph::validate_rigid_body); rho0 the water's
// density (added_mass: auto). Throws InputError at bodies[i].<key> where the model refuses it.
sph::RigidBodyConfig rigid_body_config(const io::Body& b, std::size_t i, double rho0);
std::vector<sph::RigidBodyConfig> rigid_body_configs(const io::Case& c);

// `hywave run` of a case with bodies: the SPH's moving ghosts (the fluid's side of a body)
// are not built, so the run stops before it starts with an InputError at `bodies` (exit 2,
// as the other features a run cannot do); `check` reads and checks them.
void refuse_unsimulated_bodies(const io::Case& c);

}  // namespace hywave
