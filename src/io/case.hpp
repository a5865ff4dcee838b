#pragma once
// The case file as data (docs/design.md §5). io::read_case fills it and validates it;
// every later stage can rely on what is checked there.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/choices.hpp"
#include "waves/wave_theory.hpp"

namespace hywave::io {

// A bed z_bed(x, y) tabulated on a regular grid (bathymetry.type grid): z[j * x.size() + i]
// at (x[i], y[j]), both axes strictly increasing; bilinear between the nodes.
struct BedGrid {
  std::string file;  // the CSV it was read from (relative paths: to the case file's folder)
  std::vector<double> x, y, z;
  double at(double xp, double yp) const;  // bilinear, constant beyond the grid's edges
};

struct Bathymetry {
  // points: piecewise linear in x; whalin_shoal, berkhoff_shoal: the analytic shoals of
  // fnpf3d/shoals.hpp; grid: tabulated in (x, y). The last three need a 3D case.
  BedForm type = BedForm::points;
  // Piecewise-linear bed: (x, z_bed) points, x strictly increasing, z_bed < 0.
  std::vector<std::array<double, 2>> points;
  double smoothing = 0.0;  // Gaussian smoothing length of the bed [m]; 0: two grid cells
  BedGrid grid;
};

struct FnpfDomain {
  double x_min = 0.0, x_max = 0.0;
  int nx = 0;  // grid points in x (including both ends)
  int nz = 0;  // sigma levels (including bed and surface)
  Sides sides = Sides::walls;
  // 3D (fnpf3d::Tank3): the y extent and its grid points; ny = 0: a 2D (x-z) domain
  double y_min = 0.0, y_max = 0.0;
  int ny = 0;
  Sides y_sides = Sides::walls;
};

struct RelaxationZone {
  double x_min = 0.0, x_max = 0.0;
  // 3D: a zone along y (an absorber at a side wall), its weight varying across
  // [y_min, y_max]; not given: the zone spans the domain's width, its weight varying in x
  std::optional<double> y_min, y_max;
  ZoneType kind = ZoneType::absorb;  // required in the case file
  // Exponent of the relaxation function (P20). Not given: 3.5 (the paper) for generate and
  // coupling zones, 2.0 for absorb zones (least reflection, docs/validation/fnpf_absorbing_zone.md);
  // set by the reader.
  std::optional<double> beta;
  // Relaxation time tau [s]: > 0 relaxes at the rate (1 - gamma)/tau, independent of dt;
  // 0 applies gamma once per step (Larsen & Dancy 1983, the paper). Not given: 0 for
  // generate zones, coupling.relaxation_time for coupling zones, T/10 for absorb zones
  // (0.2 s without waves); set by the reader.
  std::optional<double> relaxation_time;
};

struct FnpfSettings {
  std::vector<FnpfDomain> domains;
  int order = 6;                         // FD order (stencil width order + 1)
  SigmaSpacing sigma = SigmaSpacing::uniform;
  double sigma_stretch = 1.5;            // clustering strength (0 = uniform)
  std::vector<RelaxationZone> relaxation_zones;
  double tolerance = 1e-8;               // GMRES relative residual
  int max_iterations = 50;
  int restart = 20;
  std::optional<double> time_step_seconds;  // fnpf.time_step [s]; empty: same (the SPH's)
  double courant = 1.0;                  // dt = courant * dx / c when time.dt is auto
  // Savitzky-Golay smoothing of eta and phi_s
  int filter_every = 0;                  // steps between filter passes (0: off)
  int filter_half_width = 6;             // window 2m+1 points
  int filter_order = 4;                  // polynomial order
};

struct SphSettings {  // the near field (docs/design.md §3)
  bool present = false;
  double x_min = 0.0, x_max = 0.0, dx = 0.0, h_over_dx = 1.33;
  SphKernel kernel = SphKernel::gaussian;
  // Time stepping (sph/solver.hpp): dual (dual-criteria: advection steps of frozen
  // geometry, acoustic kick-drift-kick sub-steps) | paper (the predictor-corrector (P5) at
  // the acoustic dt, time.cfl)
  SphScheme scheme = SphScheme::dual;
  double cfl_advection = 0.25, cfl_acoustic = 0.6;
  std::optional<double> reference_speed;  // U_ref [m/s], a floor of |u|max in dt_ad; empty: c0 / 10
  SurfaceReading surface_reading = SurfaceReading::fraction;  // sph/gauge.hpp
  GhostInterpolation ghost_interpolation = GhostInterpolation::shepard;  // values at the ghosts' nodes
  std::optional<double> c0;  // empty: auto
  double delta = 0.1;
  std::optional<double> alpha;  // empty: sph::default_alpha (0.01 artificial, 0 riemann)
  SphViscosity viscosity = SphViscosity::artificial;  // artificial (alpha, P4) | riemann (sph/rhs.hpp)
  double riemann_limiter = 3.0;
  std::vector<std::array<double, 2>> damping_zones;
  bool wave_maker = false;
  WaveMakerType wave_maker_type = WaveMakerType::piston;
  double wave_maker_x = 0.0;                // rest position of the paddle [m]
  int wave_maker_order = 2;                 // 1: linear, 2: second order (Madsen 1971)
  // Settling of the start lattice before t = 0 (sph::Flume::settle): the SPH alone from
  // t = -settle_time, its velocities relaxed with the time scale settle_damping_time
  // (not given: L / (pi sqrt(g d)), about critical for the domain's gravest seiche); 0: none.
  double settle_time = 0.0;
  std::optional<double> settle_damping_time;
  // Under mpirun -np N > 1 (sph/decomposition.hpp): advection steps between the strips'
  // load balancing (0: the start's cuts kept), and the fraction of the way each cut moves
  // to the balanced one per balancing.
  int balance_every = 20;
  double balance_relaxation = 0.5;
};

struct CouplingSettings {
  bool present = false;
  FarField source = FarField::fnpf;
  double current = 0.0;
  std::vector<std::array<double, 2>> regions;
  double beta = 3.5;
  // start-up ramp of the analytic far field (s); not given: the waves' ramp_time (theory),
  // none for still water and the current
  std::optional<double> ramp_time;
  // Gaussian smoothing length (standard deviation, m) of the SPH surface data fed back to
  // the FNPF along its coupling zone; not given: the SPH smoothing length h. The
  // particles' disorder puts grid-scale noise on eta^S and w~^S, which the FNPF (no
  // dissipation) would accumulate; at sigma = h a 2 m wave loses 0.1 % of its height.
  std::optional<double> feedback_smoothing;
  // Relaxation time [s] of the FNPF coupling zones made from the regions (and the default
  // of explicit ones); not given: T/10 (0.2 s without waves); set by the reader.
  std::optional<double> relaxation_time;
  // What the FNPF receives (paper §4.2.4): eta (eta^S, relaxed into its coupling zone) |
  // eta_w (also w~^S (P32) blended into the kinematic condition, the paper's; unstable at
  // an FNPF wall at L_b: docs/theory.md).
  Feedback feedback = Feedback::eta;
  // Where the FNPF is relaxed toward the SPH: region (the coupling region [L_a, L_b], the
  // paper's) | sph (on from L_b over the SPH's fluid zone, with the SPH's weight 1 there,
  // to the SPH's far end, or half-way to the next region, within the FNPF domain), so that
  // a wave reflected in the SPH is in the FNPF before it reaches the region.
  FeedbackOver feedback_over = FeedbackOver::region;
  // The return current at the SPH's open ends (coupling/return_current.hpp): the far
  // field's mean net inflow into the SPH returned by a depth-uniform current, so that the
  // waves' mass transport does not fill an SPH domain that ends at a wall; false: the
  // paper's boundary (the far field's velocity as it is).
  bool return_current = true;
  // Its averaging window W [s]: two box means of length W in cascade; auto (not given): the
  // wave period T, 5 T_p for JONSWAP waves (sidelobes (pi f W)^-2 below 0.5 %), 10 s
  // without waves; set by the reader.
  std::optional<double> return_current_window;
  // The open particles' p and w from the interface nodes (P23-P31): quadratic (the paper's
  // MLS, six terms) | linear (three) | shepard (the kernel average carried hydrostatically
  // to the node, dp/dz = -rho0 g): fewer terms, less of the one-sided extrapolation's noise.
  OpenFit open_fit = OpenFit::quadratic;
  // How particles enter through the outer open boundary (coupling/mass_flux.cpp): rows (a
  // particle one dx behind each row's outermost open particle once it has moved a dx in:
  // the open zone's lattice stays whole) | segments (the paper's mass budget per segment,
  // P14-P15, injecting at the segment centres: under waves its injections fall out of step
  // with the rows and the open zone loses water, docs/validation/open_interface_noise.md).
  OpenInflow open_inflow = OpenInflow::rows;
  // (P21) on the relaxation particles' vertical velocity as well as on u_x (the paper
  // relaxes u_x and eta only): w <- alpha_r w + (1 - alpha_r) w^F. It makes the left open
  // interfaces as smooth as the fluid side (the bar 7 -> 2.6-3.2 x the interior) but takes
  // 2-5 % of H off the wave downstream (docs/validation/open_relax_w.md): off.
  bool relax_w = false;
  // The relaxation zone's free-surface particle generation and deletion (paper §4.2.2,
  // Fig. 4): the SPH surface brought to the blended level by adding and removing surface
  // particles. Off, the zone relaxes the velocity only, and the surface is free (the
  // paper's Fig. 25 compares the two).
  bool surface_particles = true;
};

struct Gauge {
  std::string name;
  double x = 0.0;
  double y = 0.0;  // 3D cases (required there); 0 in 2D
};

struct Probe {
  std::string name;
  double x = 0.0, z = 0.0;
};

// A pneumatic chamber over the SPH water (an OWC's air; sph/chamber.hpp).
struct Chamber {
  std::string name;
  double x_min = 0.0, x_max = 0.0, ceiling = 0.0;
  ChamberPto pto = ChamberPto::open;
  double pressure = 0.0, ramp_time = 0.0;                    // constant
  double coefficient = 0.0;                                  // linear
  double opening_ratio = 0.0, discharge_coefficient = 0.6;  // quadratic
  bool compressible = false;
  double p_atm = 101325.0, gamma = 1.4;
  int samples = 5;            // surface readings across the chamber for its level
  double filter_time = 0.05;  // the flux's low-pass [s]
};

// A fixed solid body in the SPH domain: a closed polygon, counter-clockwise.
struct Structure {
  std::string name;
  std::vector<std::array<double, 2>> polygon;  // (x, z) points, not repeated at the end
};

// A moving or floating rigid body in the SPH domain (sph/rigid_body.hpp: the model, its
// frames and signs; docs/case-format.md, "Bodies"). Displacements are from the t = 0 pose;
// rotations in radians, about +y (theta > 0 turns +x towards -z).
struct BodyHarmonic {  // a sin(2 pi t / T + phase)
  double amplitude = 0.0;  // [m] or [rad]
  double period = 1.0;     // [s]
  double phase = 0.0;      // [rad]
};

struct BodyMooring {  // a linear spring that pulls only when stretched
  std::array<double, 2> anchor{};    // world (x, z), fixed
  std::array<double, 2> fairlead{};  // the body frame: the world at t = 0, carried with the body
  double stiffness = 0.0;            // [N/m per m]
  double rest_length = 0.0;          // [m]
};

struct Body {
  std::string name;
  std::vector<std::array<double, 2>> polygon;  // (x, z) at t = 0, counter-clockwise, not closed
  std::optional<double> density;                 // [kg/m^3] (density or mass, one of them)
  std::optional<double> mass;                    // [kg/m]
  std::optional<double> inertia;                 // about the cg [kg m^2/m]; empty: the polygon's
  std::optional<std::array<double, 2>> centre_of_gravity;  // empty: the polygon's centroid
  BodyMotion motion = BodyMotion::free;
  std::array<double, 2> hinge{};  // motion hinge: the fixed point (x, z)
  // motion prescribed: the cg's displacement and the rotation about the cg as sums of
  // harmonics, or a table of rows (t, x, z, theta) read from motion_file
  std::vector<BodyHarmonic> prescribed_x, prescribed_z, prescribed_theta;
  std::string motion_file;  // as given (relative: to the case file's folder)
  std::vector<std::array<double, 4>> motion_table;
  // a linear PTO on the one degree of freedom (heave, surge, pitch, hinge): Q = -k q - c dq/dt
  bool pto = false;
  double pto_damping = 0.0, pto_stiffness = 0.0;
  std::vector<BodyMooring> moorings;
  // the start's displacement (dx, dz, theta) and velocity (u, w, omega) from the t = 0 pose
  std::array<double, 3> initial_displacement{}, initial_velocity{};
  // Soding's added-mass estimate (surge, heave [kg/m], pitch [kg m^2/m]); auto: the one of
  // sph::added_mass_estimate
  std::array<double, 3> added_mass{};
  bool added_mass_auto = false;
  // the range [min, max] of the cg's displacement x, z and the rotation theta the checks
  // sweep the polygon over (empty: the t = 0 and start poses only)
  std::optional<std::array<double, 2>> limit_x, limit_z, limit_theta;
};

struct Case {
  std::string file;  // path it was read from
  std::string name;
  double gravity = 9.81;
  double rho0 = 1000.0;
  // Bed: flat at -water_depth, or piecewise linear.
  double water_depth = 0.0;  // still-water depth at the deepest point when bathymetry is given
  std::optional<Bathymetry> bathymetry;
  double tank_x_min = 0.0, tank_x_max = 0.0;
  // time
  double t_end = 0.0;
  std::optional<double> dt;  // empty: auto
  double cfl = 0.25;
  // initial state
  Initial initial = Initial::still;
  double standing_amplitude = 0.0, standing_wavelength = 0.0;
  // 3D standing_wave: eta = A cos(2 pi x / L) cos(2 pi y / L_y); not given: uniform in y
  std::optional<double> standing_wavelength_y;
  double column_x_max = 0.0;  // water_column: the column's right edge (dam break)
  // waves
  std::optional<waves::WaveParams> waves;
  double ramp_time = 0.0;
  // waves.direction [degrees from the x axis]: 3D cases; 0 in 2D
  double wave_direction = 0.0;
  std::optional<FnpfSettings> fnpf;
  SphSettings sph;
  CouplingSettings coupling;
  std::vector<Gauge> gauges;
  std::vector<Probe> probes;
  std::vector<Structure> structures;
  std::vector<Chamber> chambers;
  std::vector<Body> bodies;
  double gauges_every = 0.01;
  double fields_every = 0.0;  // 0: no field output
  // the .vtu files' form: compressed (appended, zlib), binary (appended raw) or ascii; the
  // binary forms' reals: single or double
  FieldsFormat fields_format = FieldsFormat::compressed;
  FieldsPrecision fields_precision = FieldsPrecision::single;
  // sph_budget.csv: the work of each term of the SPH's right-hand side (sph/dissipation.hpp),
  // over the integrated particles within budget_window (empty: the whole SPH domain)
  bool budget = false;
  std::optional<std::array<double, 2>> budget_window;
  double progress_every = 2.0;  // wall seconds between progress lines
  // Checkpoints (DIR/checkpoint/state.bin): every this many simulated seconds (0: off),
  // and every this many minutes of wall time (0: off); one is always written at the end
  // and when the run is stopped by SIGTERM or SIGINT.
  double checkpoint_every = 0.0;
  double checkpoint_wall = 30.0;
  // Hash of everything in the case that changes the run's steps or outputs (the case
  // after the overrides, without time.end, the checkpoint and progress settings and the
  // fields' format, which change no value): a checkpoint is resumed only by the case it
  // was written for.
  std::uint64_t physics_hash = 0;

  // A 3D case: its FNPF domains give ny (fnpf3d::Tank3), and it has no SPH.
  bool three_d() const { return fnpf && !fnpf->domains.empty() && fnpf->domains.front().ny > 0; }
  // Bed elevation z_bed(x) (negative below still water), from water_depth or bathymetry
  // (a bed over (x, y): at y = 0).
  double bed(double x) const;
  // Still-water depth -z_bed(x, y) > 0 of every bed form (the points' bed does not vary in y).
  double depth_at(double x, double y) const;
  // Largest still-water depth -bed(x) over [x0, x1] (exact: the bed is piecewise linear).
  double max_depth(double x0, double x1) const;
  // Largest still-water depth depth_at(x, y) at the grid nodes of the FNPF domains (3D).
  double max_depth_nodes() const;
};

// One "--set key.path=value" override, applied to the YAML tree before reading.
struct Override {
  std::string path;   // dotted path; list elements by index: fnpf.domains.0.nx
  std::string value;  // YAML scalar or flow collection
};

// The largest case file read (a regular file; tables such as bathymetry or wave records
// are files the case names)
inline constexpr std::size_t kMaxCaseFileBytes = std::size_t{4} << 20;
inline constexpr std::size_t kMaxBedGridBytes = std::size_t{64} << 20;  // bathymetry.file
inline constexpr std::size_t kMaxCaseNameLength = 128;  // it names out/<name>
inline constexpr std::size_t kMaxPolygonPoints = 200;  // a structure's points (each face costs every step)
inline constexpr double kMinChamberCells = 4;  // a chamber's least width, in dx
inline constexpr double kMaxStructureHeight = 100.0;  // [m] a structure's points from the still water
inline constexpr std::size_t kMaxMotionTableBytes = std::size_t{64} << 20;  // bodies[].motion.file

// Reads and validates a case file. Throws InputError listing every problem found
// (file, line, column, key, what was expected, "did you mean").
Case read_case(const std::string& path, const std::vector<Override>& overrides = {});
// Same from YAML text (tests); `file` names it in messages.
Case read_case_text(const std::string& text, const std::string& file,
                    const std::vector<Override>& overrides = {});

}  // namespace hywave::io
