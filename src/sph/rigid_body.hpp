#pragma once
// Moving and floating rigid bodies of the SPH near field: the model core, the
// mass properties, the kinematics, the loads of gravity, moorings and a linear PTO, and the
// Newton-Euler integrator in 2D (per metre width). The SPH side (the moving ghosts and the
// fluid load) is structure.cpp's.
//
// Frames and signs. World (x, z), x right, z up; y = z^ x x^ points into the x-z picture.
// theta is the rotation about +y, so theta > 0 turns +x towards -z (clockwise as drawn) and
//   v(r) = (u, w) + omega y^ x (r - r_cg) = (u + omega (z - z_cg), w - omega (x - x_cg)),
//   m_y  = (r - r_cg) x F . y^ = (z - z_cg) F_x - (x - x_cg) F_z,
// the convention of BodyForce (structure.hpp), so that F . v(r) = F_x u + F_z w + m_y omega.
// The body frame is the world frame at t = 0 carried with the body: a point p0 given at
// t = 0 (a polygon vertex, a fairlead) is at
//   r(t) = r_cg(t) + R(theta) (p0 - r_cg(0)),   R(theta) = [cos  sin; -sin  cos]  (x, z).
// Displacements (the PTO's, prescribed motion, `initial`) are from the t = 0 pose.
//
// Degrees of freedom and their generalised coordinate q, force Q and inertia M:
//   free        (x, z, theta)  (F_x, F_z, m_y)                      (m, m, I_cg)
//   heave       z - z_cg(0)    F_z                                   m
//   surge       x - x_cg(0)    F_x                                   m
//   pitch       theta          m_y (about the cg, which stays)       I_cg
//   hinge       theta          m_h = m_y + (r_cg - r_h) x F . y^     I_h = I_cg + m |r_cg - r_h|^2
//               (the cg on the circle r_h + R(theta) (r_cg(0) - r_h); parallel-axis theorem)
//   prescribed  kinematics from t; the loads are only reported.
// The PTO acts on the one-DOF motions: Q_pto = -k q - c dq/dt; its power absorbed is
// -Q_pto dq/dt. A mooring is a linear spring from its anchor (world) to its fairlead (body)
// that pulls only when stretched: T = k max(L - L0, 0), along the line, towards the anchor.
//
// The integrator is the SPH sub-step's (solver.cpp, step_dual): per acoustic sub-step dt,
// the Stormer-Verlet drift-kick-drift (position form) the water makes,
//   drift(dt/2):  q^{k+1/2} = q^k + dt/2 dq^k                       (r^{k+1/2}, before_rhs)
//   kick(dt, F):  M (v^{k+1} - v^k) = dt Q(q^{k+1/2}, F^{k+1/2}, (v^k + v^{k+1})/2)
//   drift(dt/2):  q^{k+1} = q^{k+1/2} + dt/2 dq^{k+1}                (r^{k+1}, before continuity)
// with F^{k+1/2} the fluid's load of the momentum pass at r^{k+1/2}, the pass that kicks the
// water: body and water are kicked by the same action and reaction and drift together, so
// the moving ghosts are placed at the body's q^{k+1/2} (v^k) for momentum and at q^{k+1}
// (v^{k+1}) for continuity. Conservative loads (gravity, moorings, the PTO's spring) are
// taken at q^{k+1/2}: the scheme is symplectic and second order for them (energy bounded,
// no drift; a constant force exact), stable to omega dt < 2. The PTO's damping is the
// trapezoidal (v^k + v^{k+1})/2, solved exactly (it is linear): unconditionally stable,
// and the energy it removes per kick is exactly c vbar^2 dt (in pto_work, with the
// spring's k q^{k+1/2} vbar dt).
//
// Added mass. A partitioned explicit coupling responds to the fluid's reaction to the
// body's last acceleration; for an ideal fluid F = -m_a a^{k-1} makes a^k = -(m_a/m) a^{k-1},
// unstable once m_a > m (light bodies, 0.3 rho0 and below). Two things hold it here:
//  - the weakly compressible water answers a body's motion by an acoustic wave: within a
//    sub-step its reaction is the piston's -rho0 c0 L v (L the face normal to the motion),
//    a damping, and the explicit kick of it is stable while dt rho0 c0 L / m < 2, i.e.
//    c0 dt < 2 (rho_b / rho0) A / L, A / L the body's extent along the motion (c0 dt about
//    0.8 dx at cfl_acoustic 0.6; at 0.3 rho0 a body more than about 1.3 dx thick);
//  - for the incompressible limit, Soding's (2001) stabilisation: an estimate m~ of the
//    added mass per DOF (added_mass; added_mass_estimate) on both sides,
//      (M + m~) a^k = Q + m~ a^{k-1},
//    a^k = a^{k-1} at the fixed point (the same solution), and the lagged-added-mass
//    amplification (m~ - m_a) / (M + m~) has modulus < 1 for any m~ >= (m_a - M) / 2:
//    any overestimate, and an underestimate down to half (RigidBody.AddedMassStabilised).
//    The cost is the lag m~ (a^{k-1} - a^k) = -m~ dt da/dt in the load: with the fluid's
//    m_a, a damping of the motion at m~ < m_a and an anti-damping at m~ > m_a, the
//    amplitude changing by exp((m~ - m_a) / (M + m_a) omega dt / 2) per radian of motion
//    (a factor-two overestimate: at most pi omega dt per period, 1 % at omega dt = 3e-3,
//    a wave of 1 s at the acoustic sub-step of dx = 0.01 m); its work is booked
//    (stabilisation_work), and the estimate is best kept at or below m_a.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/archive.hpp"

namespace hywave::sph {

using Point2 = std::array<double, 2>;  // (x, z)

enum class Motion { free, heave, surge, pitch, hinge, prescribed };
const char* motion_name(Motion m);

// a sin(2 pi t / T + phase), phase in radians: a displacement from the t = 0 pose
struct Harmonic {
  double amplitude = 0.0;  // [m] or [rad]
  double period = 1.0;     // [s]
  double phase = 0.0;      // [rad]
};

// Rows (t, x, z, theta): the cg's displacement and the rotation from the t = 0 pose,
// linear between rows, held at the end values outside [t_0, t_last] (velocity 0 there).
struct MotionTable {
  std::vector<double> t, x, z, theta;
  bool empty() const { return t.empty(); }
};

// Prescribed kinematics: the sums of harmonics per coordinate, or a table (not both).
// theta turns the body about its cg.
struct PrescribedMotion {
  std::vector<Harmonic> x, z, theta;
  MotionTable table;
};

struct LinearPto {
  double damping = 0.0;    // c [N s/m per m] (pitch, hinge: [N m s/rad per m])
  double stiffness = 0.0;  // k [N/m per m] (pitch, hinge: [N m/rad per m])
};

struct Mooring {
  Point2 anchor{};    // world, fixed
  Point2 fairlead{};  // the body frame (the world frame at t = 0, carried with the body)
  double stiffness = 0.0;    // [N/m per m]
  double rest_length = 0.0;  // [m]
};

// The start's displacement and velocity from the t = 0 pose (only on the motion's DOFs;
// hinge: theta and omega).
struct InitialMotion {
  double dx = 0.0, dz = 0.0, theta = 0.0;
  double u = 0.0, w = 0.0, omega = 0.0;
};

// Soding's added-mass estimate per DOF (0: none); pitch is about the cg (hinge: the hinge)
struct AddedMass {
  double surge = 0.0, heave = 0.0;  // [kg/m]
  double pitch = 0.0;               // [kg m^2/m]
};

struct RigidBodyConfig {
  std::string name;
  std::vector<Point2> polygon;  // at t = 0, counter-clockwise, not closed
  std::optional<double> density;  // [kg/m^3]: mass = density * area (per metre width)
  std::optional<double> mass;     // [kg/m] (give density or mass)
  std::optional<double> inertia;  // about the cg [kg m^2/m]; default: the polygon's
  std::optional<Point2> centre_of_gravity;  // default: the polygon's centroid
  Motion motion = Motion::free;
  std::optional<Point2> hinge;  // Motion::hinge: the fixed point
  PrescribedMotion prescribed;  // Motion::prescribed
  std::optional<LinearPto> pto;  // one-DOF motions only
  std::vector<Mooring> moorings;
  InitialMotion initial;
  AddedMass added_mass;
};

// The exact polygon integrals (Green's theorem over the edges): area, centroid, and the
// polar second moment about the centroid, J_c = int |r - r_c|^2 dA [m^4 per m]:
//   A = 1/2 sum c_i,  c_i = x_i z_{i+1} - x_{i+1} z_i,  r_c = sum c_i (r_i + r_{i+1}) / (6 A),
//   J_c = 1/12 sum c_i (x_i^2 + x_i x_{i+1} + x_{i+1}^2 + z_i^2 + z_i z_{i+1} + z_{i+1}^2),
// the last with the points taken from r_c (no cancellation far from the origin).
struct PolygonProperties {
  double area = 0.0;  // signed: > 0 counter-clockwise
  Point2 centroid{};
  double polar_moment = 0.0;  // J_c
};
PolygonProperties polygon_properties(const std::vector<Point2>& polygon);

// The mass, cg and inertia about the cg a configuration gives (validated): mass = density
// A or given; cg given or the centroid; I_cg given or rho (J_c + A |r_cg - r_c|^2), rho =
// mass / A (a uniform body; parallel-axis theorem to the cg).
struct MassProperties {
  double mass = 0.0;
  Point2 cg{};
  double inertia = 0.0;
};
MassProperties mass_properties(const RigidBodyConfig& c);

// Throws ParameterError (an std::invalid_argument) naming the field, the body, and the fix:
// a polygon of fewer than 3 points, clockwise or degenerate; density and mass both or
// neither, or not > 0; inertia not > 0; hinge missing (or given for another motion); a PTO
// on a free or prescribed body, or a negative damping or stiffness; a mooring's negative
// stiffness or rest length; prescribed motion without harmonics and table, with both, a
// period not > 0, a table not increasing in t; an initial motion on a fixed DOF; a negative
// added mass; anything non-finite.
void validate_rigid_body(const RigidBodyConfig& c);

// A CSV (or whitespace-separated) table of t, x, z, theta: '#' comments, blank lines and a
// header line (first field not a number) skipped. Throws ParameterError
// ("prescribed.table") naming `source` and the line.
MotionTable parse_motion_table(const std::string& text, const std::string& source);

// An added-mass estimate for Soding's stabilisation: half the infinite-fluid flat plate's
// of the body's extent normal to each motion, rho0 pi b^2 / 8 (surge: b its height; heave:
// its width), pitch rho0 pi a^4 / 16 (a half the larger extent): the plate's image in the
// free surface (phi = 0 at the sub-steps' high frequencies): a floating semicircle's and
// flat plate's m_a exactly, about a floating box's, half a deeply submerged plate's, so
// above (m_a - M) / 2 (stable) for these. A bed or a wall within about b raises m_a well
// beyond it: give added_mass there.
AddedMass added_mass_estimate(const std::vector<Point2>& polygon, double rho0);

// A load per metre width: force [N/m] and moment about the body's cg [N m/m], m_y as above
struct Load {
  double fx = 0.0, fz = 0.0, my = 0.0;
  Load& operator+=(const Load& o) {
    fx += o.fx, fz += o.fz, my += o.my;
    return *this;
  }
};
// The same load with its moment taken about `to` instead of `from` (BodyForce's moment is
// about the polygon's centroid): m_to = m_from + (z_from - z_to) F_x - (x_from - x_to) F_z.
Load moment_moved(const Load& l, const Point2& from, const Point2& to);

struct RigidBodyState {
  double x = 0.0, z = 0.0, theta = 0.0;  // cg [m], rotation [rad]
  double u = 0.0, w = 0.0, omega = 0.0;  // cg velocity [m/s], [rad/s]
};

// Per metre width [J/m]: kinetic m |v_cg|^2 / 2 + I_cg omega^2 / 2, gravity's -m g.(r_cg -
// r_cg(0)), the moorings' k (L - L0)^2 / 2 (stretched), and the PTO's spring k q^2 / 2.
// The PTO's spring is the PTO's store: pto_work (-Q_pto dq/dt integrated) is its change
// plus what the damping dissipated, and the ledger reads
//   d body()/dt = P_fluid - pto_power + P_stabilisation   (gravity inside body()),
// exactly per kick for the kinetic energy (a kick changes it by dt Q vbar, the loads'
// powers at vbar), to O(dt^2) and bounded for the potential and the moorings' (the drifts
// change them, their forces act in the kicks).
struct BodyEnergy {
  double kinetic = 0.0, potential = 0.0, mooring = 0.0, pto_spring = 0.0;
  double body() const { return kinetic + potential + mooring; }  // the PTO's spring apart
  double total() const { return body() + pto_spring; }
};

// The outputs per body: the pose and velocity now, the fluid's load and the PTO's power of
// the last kick, each mooring's tension now
struct BodyOutput {
  double t = 0.0;
  double x = 0.0, z = 0.0, theta = 0.0, u = 0.0, w = 0.0, omega = 0.0;
  double fx = 0.0, fz = 0.0, my = 0.0;  // the fluid's, my about the cg
  double pto_power = 0.0;               // [W/m], absorbed > 0
  std::vector<double> tensions;         // [N/m]
};

class RigidBody {
 public:
  // Validates (ParameterError); (gx, gz) the gravity [m/s^2]. The state starts at the t = 0
  // pose plus `initial` (prescribed: its kinematics at t = 0).
  RigidBody(RigidBodyConfig config, double gx, double gz);

  const RigidBodyConfig& config() const { return cfg_; }
  double mass() const { return mass_; }
  double inertia() const { return inertia_; }  // about the cg
  // the rotational inertia of the motion's rotation DOF: I_h for a hinge, else I_cg
  double rotational_inertia() const;
  const Point2& cg0() const { return cg0_; }  // the cg at t = 0
  const RigidBodyState& state() const { return s_; }
  double time() const { return t_; }

  // Kinematics at the pose now
  Point2 to_world(const Point2& p0) const;   // body frame (t = 0 world) -> world
  Point2 to_body(const Point2& r) const;     // world -> body frame
  Point2 velocity_at(const Point2& r) const;  // v(r) of the material point at world r
  // a(r) = a_cg + alpha y^ x (r - r_cg) - omega^2 (r - r_cg), the last kick's (du, dw,
  // domega)/dt (prescribed: the harmonics' exact second derivatives; a table's: 0)
  Point2 acceleration_at(const Point2& r) const;
  std::vector<Point2> polygon_now() const;

  // Loads at the pose now (moment about the cg)
  Load gravity_load() const;
  Load mooring_load() const;
  std::vector<double> mooring_tensions() const;
  double pto_displacement() const;  // q of the one-DOF motions (0 otherwise)
  double pto_rate() const;          // dq/dt

  // The integrator (the header's comment): drift moves the pose by h at the velocity now
  // (prescribed: to its kinematics at t + h); kick advances the velocity by dt under the
  // fluid's load (moment about the cg) and the body's own loads at the pose now (dt > 0,
  // else std::invalid_argument).
  void drift(double h);
  void kick(double dt, const Load& fluid);
  // One sub-step: drift(dt/2), kick(dt, fluid(*this)) at the midpoint, drift(dt/2).
  void substep(double dt, const std::function<Load(const RigidBody&)>& fluid);

  const Load& fluid_load() const { return fluid_; }  // the last kick's
  double pto_power() const { return pto_power_; }   // the last kick's, -Q_pto vbar
  double pto_work() const { return pto_work_; }     // sum of pto_power dt over the kicks
  // the work of Soding's term m~ (a^{k-1} - a^k) on the body, sum m~ (a^{k-1} - a^k) vbar dt
  // (a numerical flux for the ledger: the header's anti-damping or damping)
  double stabilisation_work() const { return stabilisation_work_; }
  // the ledger's exchange with the water: sum F.vbar dt (F.v for prescribed motion) [J/m],
  // and the impulse sum (F_x, F_z, m_y) dt [N s/m, N m s/m]
  double fluid_work() const { return fluid_work_; }
  const std::array<double, 3>& fluid_impulse() const { return fluid_impulse_; }
  // (du/dt, dw/dt, domega/dt) of the last kick, (v^{k+1} - v^k) / dt
  const std::array<double, 3>& acceleration() const { return accel_; }
  BodyEnergy energy() const;
  BodyOutput output() const;

  // Checkpoint: the time, the state, the last kick's acceleration, load, power and the
  // PTO's, the stabilisation's and the fluid's works, the fluid's impulse (the
  // configuration is the case's); the name and the mooring count checked.
  void serialize(Archive& a);

 private:
  void set_prescribed(double t);
  void place_on_hinge();  // the cg and its velocity from theta, omega (hinge)
  // Q and M of DOF i (0 x, 1 z, 2 theta) for the total load, and the DOF's added mass
  double generalised_force(int dof, const Load& total) const;
  double generalised_inertia(int dof) const;
  double added_mass(int dof) const;
  // velocity of DOF i advanced by dt under Q (the PTO's damping implicit), and its power
  double kick_dof(int dof, double dt, double Q, double& v);
  int pto_dof() const;  // the DOF the PTO acts on, -1: none

  RigidBodyConfig cfg_;
  double gx_, gz_;
  double mass_ = 0.0, inertia_ = 0.0, inertia_hinge_ = 0.0;
  Point2 cg0_{};
  RigidBodyState s_;
  double t_ = 0.0;
  std::array<double, 3> accel_{};
  Load fluid_;
  double pto_power_ = 0.0, pto_work_ = 0.0, stabilisation_work_ = 0.0, fluid_work_ = 0.0;
  std::array<double, 3> fluid_impulse_{};
};

}  // namespace hywave::sph
