#pragma once
// Fixed solid bodies inside the SPH domain: polygons, closed and counter-clockwise, with
// regional ghost particles (Marrone et al. 2011's fixed ghosts, one set per side of the
// body: the paper's refs [69, 74]), so that a wall only 2-4 dx thick with water on both
// sides works.
//
// The boundary's features are its edges and its convex vertices. Every point of the water
// within reach of a body belongs to the region of its nearest feature. Each lattice site
// inside a body within the kernel support of its boundary holds one ghost per feature
// within twice the support: the ghost of feature f mirrors the site across f (across the
// edge's line; through the vertex) and carries, as the walls' ghosts do
// (ghost_boundary.hpp),
//   p_g = p_n + rho_n g.(r_g - r_n),
//   u_g = u_n - 2 (u_n.n) n (an edge: free slip),  u_g = u_n - (u_n.m) m (a convex vertex),
//   rho_g from p = c0^2 (rho - rho0),  m_g = rho_g dx^2,
// where m is the direction from the vertex to the node, and the normal velocity at the node
// is carried linearly from zero at the feature (each neighbour's u_j.n scaled by
// d_node/d_j, d the distance to the edge's line or to the vertex). Both rules keep the flow
// under a lip's tip from feeding vortices: with the plain average the mirrored ghosts
// approach the water faster than its image (a vortex along the lip's faces), and mirroring
// the component along m at a vertex, which has no normal of its own, makes the corner's
// ghosts draw water in and jet it out below the tip
// (SphStructure.FlowAroundALipsTipComesToRest; docs/validation/sph_chamber.md),
// with the node's values the Shepard average of the water on f's side of it (the half
// plane of the edge; the wedge of the vertex) and p_g = 0 where that water's fraction is
// below 0.3 (a splash, or above the surface). A water particle of region f interacts
// with the ghosts of f only (rhs.hpp, regions_meet; water with water always): each side
// of a thin wall sees the wall's ghosts with its own side's values, and every site once.
//
// The force per metre width on a body is the reaction to what its ghosts exert on the
// water, the pressure and viscous pair terms of the momentum equation (rhs.hpp):
//   F = -sum_i sum_{g of the body, region of i} m_i a_ig,   M_y about the centroid;
// a chamber's air adds its pressure on the body's faces (pressure_load; Flume::structure_forces).
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sph/cell_list.hpp"
#include "sph/fluid.hpp"
#include "sph/kernel.hpp"
#include "sph/particles.hpp"
#include "sph/rhs.hpp"

namespace hywave::sph {

struct Body {
  std::string name;
  std::vector<std::array<double, 2>> polygon;  // (x, z), counter-clockwise, not closed
};

struct StructureSettings {
  double dx = 0.01;       // the fluid's lattice spacing
  double support = 0.04;  // kernel support radius
  double reach = 0.05;    // the pair lists' radius (support + skin): water nearer than
                          // this to a body gets its region
  Fluid fluid;            // rho0, c0 (the equation of state)
  double gx = 0.0, gz = -9.81;
  double x_origin = 0.0, z_origin = 0.0;  // a lattice corner: sites at origin + (k + 1/2) dx
  // linear MLS at the nodes where well conditioned and within the neighbours' range, as
  // the walls' ghosts (GhostSettings::mls); else the Shepard average with its carries
  bool mls = false;
};

struct BodyForce {
  double fx = 0.0, fz = 0.0;  // [N/m]
  double my = 0.0;            // about the centroid, (r x F).y = z Fx - x Fz [N m/m]
};

class Structures {
 public:
  // Throws std::invalid_argument for a polygon of fewer than 3 points, a clockwise or
  // degenerate one, or more features than a region id holds.
  Structures(std::vector<Body> bodies, StructureSettings settings);

  const std::vector<Body>& bodies() const { return bodies_; }
  // inside a body, or within `margin` of its boundary
  bool inside(double x, double z, double margin = 0.0) const;
  // Appends the ghosts (kind ghost, rho0, mass rho0 dx^2) to P.
  void create(Particles& P);
  // region[i] for every particle of P: a ghost of these bodies its feature | kGhostRegion,
  // water within `reach` of a body its nearest feature, anything else 0.
  void assign_regions(const Particles& P, std::vector<std::uint16_t>& region) const;
  // Sets p, rho, m, u, w of every ghost from the water around its node. Called by every
  // thread of an enclosing parallel region (they share the work); `cells` built on P.
  void update_shared(Particles& P, const CellList& cells, const Kernel& K);
  void update(Particles& P, const CellList& cells, const Kernel& K);
  // A water particle found inside a body is mirrored back across its nearest feature, its
  // velocity into the body reversed. Returns how many.
  std::size_t reflect_penetrating(Particles& P) const;
  // The force on each body (the order of bodies()); `cells` built on P.
  std::vector<BodyForce> forces(const Particles& P, const CellList& cells, const Kernel& K,
                                const RhsParams& prm) const;
  std::size_t ghost_count() const { return node_x_.size(); }
  // A point inside a body mirrored out across the body's nearest feature (an edge's line;
  // through a vertex) whose image lies outside every body and where water(x, z) holds, into
  // (xo, zo); false, and nothing written, outside every body or with no such feature. The
  // bed's ghosts beneath a body standing on the bed take their nodes from it
  // (Flume::Flume): a node first mirrored across the bed into the body is mirrored again
  // into the water beside it, a point reflection through the foot's corner.
  bool mirror_out(double x, double z, const std::function<bool(double, double)>& water, double& xo,
                  double& zo) const;
  // Moves the nodes that `remap` maps elsewhere (it returns true and the new node), before
  // the first update; each ghost keeps its feature and its mirror normal. A sloping face's
  // ghosts near a foot on the bed mirror into the bed: their nodes are mirrored again,
  // across the bed, into the water (Flume::Flume).
  void remap_nodes(const std::function<bool(double, double, double&, double&)>& remap);
  // The load -p n ds of a pressure field p(x, z) on body b's boundary, p taken just
  // outside it (a chamber's air on its walls), in pieces no longer than dx / 4, and its
  // moment about the body's centroid.
  BodyForce pressure_load(int b, const std::function<double(double, double)>& p) const;

 private:
  struct Feature {
    int body = 0;
    bool vertex = false;
    double ax = 0, az = 0, bx = 0, bz = 0;  // the edge a -> b (a vertex: a)
    double nx = 0, nz = 0;                  // the edge's outward normal
  };
  // the nearest feature of body b to (x, z) (index into features_) and the distance
  int nearest_feature(int b, double x, double z, double& distance) const;
  double distance_to(const Feature& f, double x, double z) const;
  // (x, z) mirrored across f: across its edge's line, or through its vertex
  static void image(const Feature& f, double x, double z, double& xi, double& zi);
  bool in_polygon(int b, double x, double z) const;
  // the water on feature f's side of the node (xn, zn)
  bool on_side(const Feature& f, double xn, double zn, double x, double z) const;

  std::vector<Body> bodies_;
  StructureSettings s_;
  std::vector<Feature> features_;            // region id = index + 1
  std::vector<std::array<double, 4>> bbox_;  // per body: x0, x1, z0, z1
  std::vector<std::array<double, 2>> centroid_;
  std::vector<std::pair<int, int>> body_features_;  // per body: [first, last) in features_
  std::int64_t first_id_ = -1;
  // per ghost (id - first_id_): its feature, node and mirror normal
  std::vector<std::uint16_t> feature_;
  std::vector<double> node_x_, node_z_, mx_, mz_;
  // particle indices of the ghosts, for the layout they were found in
  std::vector<std::size_t> index_;
  std::uint64_t index_layout_ = ~std::uint64_t{0};
  std::size_t index_size_ = 0;
};

}  // namespace hywave::sph
