// Rigid bodies of the SPH near field (sph/rigid_body.hpp), without the fluid: the mass
// properties, the kinematics, the loads and the drift-kick-drift integrator against closed
// forms, the validation's messages and the checkpoint's bytes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "core/archive.hpp"
#include "core/error.hpp"
#include "sph/rigid_body.hpp"

using namespace hywave;
using namespace hywave::sph;

namespace {

constexpr double kPi = 3.141592653589793238462643383279;
constexpr double kG = 9.81;

// the measured number behind an assertion, in the test's output and its XML report
void measured(const char* what, double value) {
  std::printf("[ measured ] %s = %.6e\n", what, value);
  ::testing::Test::RecordProperty(what, std::to_string(value));
}

std::vector<Point2> rectangle(double x0, double z0, double x1, double z1) {
  return {{x0, z0}, {x1, z0}, {x1, z1}, {x0, z1}};
}

RigidBodyConfig box(Motion motion) {
  RigidBodyConfig c;
  c.name = "box";
  c.polygon = rectangle(-0.2, -0.1, 0.2, 0.1);  // 0.4 m x 0.2 m about the origin
  c.density = 500.0;
  c.motion = motion;
  return c;
}

// times of the upward crossings of q(t) - q_eq, linear between samples
std::vector<double> upward_crossings(const std::vector<double>& t, const std::vector<double>& q,
                                     double q_eq) {
  std::vector<double> out;
  for (std::size_t k = 1; k < q.size(); ++k) {
    const double a = q[k - 1] - q_eq, b = q[k] - q_eq;
    if (a < 0.0 && b >= 0.0) out.push_back(t[k - 1] + (t[k] - t[k - 1]) * a / (a - b));
  }
  return out;
}

double mean_period(const std::vector<double>& crossings) {
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

// n sub-steps of dt, sampling the state's q(body) after each
void run(RigidBody& b, double dt, long n, const std::function<double(const RigidBody&)>& q,
         std::vector<double>& t, std::vector<double>& qs,
         const std::function<Load(const RigidBody&)>& fluid = {}) {
  t.push_back(b.time()), qs.push_back(q(b));
  for (long k = 0; k < n; ++k) {
    b.substep(dt, fluid);
    t.push_back(b.time()), qs.push_back(q(b));
  }
}

double z_of(const RigidBody& b) { return b.state().z; }

}  // namespace

TEST(RigidBody, RectangleMassProperties) {
  const double b = 2.0, h = 0.75;
  const PolygonProperties p = polygon_properties(rectangle(1.0, -0.5, 1.0 + b, -0.5 + h));
  EXPECT_NEAR(p.area, b * h, 1e-14);
  EXPECT_NEAR(p.centroid[0], 2.0, 1e-14);
  EXPECT_NEAR(p.centroid[1], -0.125, 1e-14);
  EXPECT_NEAR(p.polar_moment, b * h * (b * b + h * h) / 12.0, 1e-13);  // bh (b^2 + h^2) / 12
  // reversed: the signed area flips
  std::vector<Point2> cw = rectangle(1.0, -0.5, 1.0 + b, -0.5 + h);
  std::reverse(cw.begin(), cw.end());
  EXPECT_NEAR(polygon_properties(cw).area, -b * h, 1e-14);
  // mass = rho A, I_cg = rho J_c
  RigidBodyConfig c = box(Motion::free);
  c.polygon = rectangle(1.0, -0.5, 1.0 + b, -0.5 + h);
  const MassProperties m = mass_properties(c);
  EXPECT_NEAR(m.mass, 500.0 * b * h, 1e-10);
  EXPECT_NEAR(m.inertia, 500.0 * b * h * (b * b + h * h) / 12.0, 1e-10);
  EXPECT_NEAR(m.cg[0], 2.0, 1e-14);
}

TEST(RigidBody, TriangleMassProperties) {
  // any triangle: A = |cross| / 2, centroid the vertices' mean, J_c = A (a^2 + b^2 + c^2) / 36
  for (double shift : {0.0, 1.0e4}) {
    const Point2 P{0.3 + shift, -0.2}, Q{1.7 + shift, 0.1}, R{0.9 + shift, 1.3};
    const double area = 0.5 * ((Q[0] - P[0]) * (R[1] - P[1]) - (R[0] - P[0]) * (Q[1] - P[1]));
    auto d2 = [](const Point2& a, const Point2& b) {
      return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]);
    };
    const double J = area * (d2(P, Q) + d2(Q, R) + d2(R, P)) / 36.0;
    const PolygonProperties p = polygon_properties({P, Q, R});
    EXPECT_NEAR(p.area, area, 1e-10 * area);
    EXPECT_NEAR(p.centroid[0], (P[0] + Q[0] + R[0]) / 3.0, 1e-10);
    EXPECT_NEAR(p.centroid[1], (P[1] + Q[1] + R[1]) / 3.0, 1e-10);
    EXPECT_NEAR(p.polar_moment, J, 1e-10 * J) << "shift " << shift;
    // a cg off the centroid: the parallel-axis theorem; a given mass sets the density
    RigidBodyConfig c;
    c.name = "wedge";
    c.polygon = {P, Q, R};
    c.mass = 120.0;
    c.centre_of_gravity = Point2{p.centroid[0] + 0.1, p.centroid[1] - 0.2};
    const MassProperties m = mass_properties(c);
    EXPECT_NEAR(m.inertia, 120.0 / area * (J + area * (0.01 + 0.04)), 1e-9 * m.inertia);
    c.inertia = 7.5;
    EXPECT_EQ(mass_properties(c).inertia, 7.5);
  }
}

TEST(RigidBody, RigidVelocityIsThePoseDerivative) {
  RigidBodyConfig c = box(Motion::free);
  c.initial = InitialMotion{0.05, -0.02, 0.3, 0.4, -0.7, 1.3};
  RigidBody b(c, 0.0, 0.0);
  const Point2 p0{0.17, 0.06};  // a vertex-like point at t = 0
  const Point2 r = b.to_world(p0), v = b.velocity_at(r);
  const Point2 back = b.to_body(r);
  EXPECT_NEAR(back[0], p0[0], 1e-15);
  EXPECT_NEAR(back[1], p0[1], 1e-15);
  // central difference of the pose in time (free drift: exact rigid rotation about the cg)
  const double h = 1e-6;
  RigidBody plus = b, minus = b;
  plus.drift(h), minus.drift(-h);
  const Point2 rp = plus.to_world(p0), rm = minus.to_world(p0);
  EXPECT_NEAR((rp[0] - rm[0]) / (2 * h), v[0], 1e-8);
  EXPECT_NEAR((rp[1] - rm[1]) / (2 * h), v[1], 1e-8);
  // theta > 0 turns +x towards -z
  RigidBodyConfig t = box(Motion::free);
  t.initial.theta = 0.5 * kPi;
  const Point2 tip = RigidBody(t, 0, 0).to_world({0.2, 0.0});
  EXPECT_NEAR(tip[0], 0.0, 1e-15);
  EXPECT_NEAR(tip[1], -0.2, 1e-15);
  // a force at r: its power F.v(r) is F.v_cg + m_y omega with m_y = (z - z_cg) Fx - (x - x_cg) Fz
  const double Fx = 3.0, Fz = -2.0;
  const Load l = moment_moved(Load{Fx, Fz, 0.0}, r, {b.state().x, b.state().z});
  EXPECT_NEAR(Fx * v[0] + Fz * v[1], l.fx * b.state().u + l.fz * b.state().w + l.my * b.state().omega, 1e-14);
}

TEST(RigidBody, FreeFallIsExact) {
  RigidBodyConfig c = box(Motion::free);
  c.initial.u = 0.3, c.initial.omega = 0.2;
  RigidBody b(c, 0.0, -kG);
  double err = 0.0;
  for (int k = 0; k < 400; ++k) {
    b.substep(k % 3 == 0 ? 1.3e-3 : 0.7e-3, {});  // uneven sub-steps, as the SPH's are
    const double t = b.time();
    err = std::max(err, std::abs(b.state().z - (-0.5 * kG * t * t)));
    ASSERT_NEAR(b.state().x, 0.3 * t, 1e-12);
    ASSERT_NEAR(b.state().theta, 0.2 * t, 1e-12);
  }
  measured("free fall |z - (-g t^2/2)| max [m]", err);
  EXPECT_LT(err, 1e-12);  // drift-kick-drift is exact for a constant force (round-off only)
  EXPECT_NEAR(b.acceleration()[1], -kG, 1e-9);
}

TEST(RigidBody, HeaveSpringOscillatesAtSqrtKOverM) {
  RigidBodyConfig c = box(Motion::heave);
  c.pto = LinearPto{0.0, 4000.0};
  c.initial.dz = 0.01;
  RigidBody b(c, 0.0, -kG);
  const double m = b.mass(), k = 4000.0, T = 2 * kPi * std::sqrt(m / k);
  const double z_eq = -m * kG / k;  // gravity shifts the rest position, not the frequency
  std::vector<double> t, z;
  run(b, T / 1000.0, 10000, z_of, t, z);
  const std::vector<double> up = upward_crossings(t, z, z_eq);
  ASSERT_GE(up.size(), 9u);
  const double rel = mean_period(up) / T - 1.0;
  measured("heave spring period relative error", rel);
  EXPECT_LT(std::abs(rel), 1e-4);  // Verlet: (omega dt)^2 / 24 = 1.6e-6
  EXPECT_EQ(b.state().x, 0.0);
  EXPECT_EQ(b.state().theta, 0.0);
  EXPECT_EQ(b.state().u, 0.0);
}

TEST(RigidBody, OneDofSpringsOscillateAtTheirFrequencies) {
  for (Motion motion : {Motion::surge, Motion::pitch}) {
    RigidBodyConfig c = box(motion);
    c.pto = LinearPto{0.0, 250.0};
    if (motion == Motion::surge) c.initial.dx = 0.02;
    else c.initial.theta = 0.05;
    RigidBody b(c, 0.0, -kG);
    const double M = motion == Motion::surge ? b.mass() : b.inertia();
    const double T = 2 * kPi * std::sqrt(M / 250.0);
    std::vector<double> t, q;
    run(b, T / 1000.0, 5000, [](const RigidBody& r) { return r.pto_displacement(); }, t, q);
    const double rel = mean_period(upward_crossings(t, q, 0.0)) / T - 1.0;
    measured(motion == Motion::surge ? "surge period relative error" : "pitch period relative error", rel);
    EXPECT_LT(std::abs(rel), 1e-4);
    EXPECT_EQ(b.state().z, 0.0);  // gravity does not act on these DOFs
  }
}

TEST(RigidBody, DampedHeaveDecaysAtTheAnalyticRate) {
  RigidBodyConfig c = box(Motion::heave);
  RigidBody probe(c, 0.0, 0.0);
  const double m = probe.mass(), k = 4000.0, wn = std::sqrt(k / m), zeta = 0.05;
  c.pto = LinearPto{2.0 * zeta * std::sqrt(k * m), k};
  c.initial.dz = 0.01;
  RigidBody b(c, 0.0, 0.0);
  const double wd = wn * std::sqrt(1 - zeta * zeta), Td = 2 * kPi / wd;
  const BodyEnergy E0 = b.energy();
  std::vector<double> t, z;
  run(b, Td / 1000.0, 5000, z_of, t, z);
  double err = 0.0;  // against z0 e^{-zeta wn t} (cos wd t + zeta wn / wd sin wd t)
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double ex = 0.01 * std::exp(-zeta * wn * t[i]) *
                      (std::cos(wd * t[i]) + zeta * wn / wd * std::sin(wd * t[i]));
    err = std::max(err, std::abs(z[i] - ex) / 0.01);
  }
  measured("damped heave max |z - z_exact| / z0", err);
  EXPECT_LT(err, 1e-4);
  // the logarithmic decrement of successive peaks (parabolas through the samples)
  std::vector<double> peaks;
  for (std::size_t i = 1; i + 1 < z.size(); ++i)
    if (z[i] > z[i - 1] && z[i] >= z[i + 1]) {
      const double a = z[i - 1], bb = z[i], cc = z[i + 1], s = 0.5 * (a - cc) / (a - 2 * bb + cc);
      peaks.push_back(bb - 0.25 * (a - cc) * s);
    }
  ASSERT_GE(peaks.size(), 4u);
  const double delta = std::log(peaks.front() / peaks.back()) / static_cast<double>(peaks.size() - 1);
  const double rel = delta / (2 * kPi * zeta / std::sqrt(1 - zeta * zeta)) - 1.0;
  measured("log decrement relative error", rel);
  EXPECT_LT(std::abs(rel), 1e-4);
  // the PTO absorbed what the body lost, into its spring and its damper: exact, the kicks
  // change the kinetic energy by -pto_power dt (no gravity here)
  const BodyEnergy E = b.energy();
  const double ledger = (E0.body() - E.body() - b.pto_work()) / E0.total();
  measured("(body energy lost - pto_work) / E0", ledger);
  EXPECT_LT(std::abs(ledger), 1e-11);
  const double dissipated = b.pto_work() - (E.pto_spring - E0.pto_spring);
  EXPECT_NEAR(dissipated / E0.total(), 1.0 - E.total() / E0.total(), 1e-5);
  EXPECT_GT(dissipated, 0.9 * E0.total());
}

TEST(RigidBody, HingePendulumPeriod) {
  RigidBodyConfig c = box(Motion::hinge);
  c.hinge = Point2{0.0, 0.35};  // l = 0.35 m above the cg
  c.initial.theta = 1e-3;
  RigidBody b(c, 0.0, -kG);
  const double l = 0.35, Ih = b.inertia() + b.mass() * l * l;
  EXPECT_NEAR(b.rotational_inertia(), Ih, 1e-12);
  const double T = 2 * kPi * std::sqrt(Ih / (b.mass() * kG * l));  // small angle
  std::vector<double> t, th;
  double radius_err = 0.0;
  t.push_back(0.0), th.push_back(b.state().theta);
  for (int k = 0; k < 10000; ++k) {
    b.substep(T / 1000.0, {});
    t.push_back(b.time()), th.push_back(b.state().theta);
    radius_err = std::max(radius_err, std::abs(std::hypot(b.state().x, b.state().z - 0.35) - l));
  }
  const double rel = mean_period(upward_crossings(t, th, 0.0)) / T - 1.0;
  measured("hinge pendulum period relative error", rel);
  EXPECT_LT(std::abs(rel), 1e-4);  // the amplitude's own (theta0^2 / 16 = 6e-8) is below
  EXPECT_LT(radius_err, 1e-14);    // the cg stays on its circle
  // the cg moves with omega about the hinge
  EXPECT_NEAR(b.state().u, b.state().omega * (b.state().z - 0.35), 1e-15);
}

TEST(RigidBody, MooringPullsOnlyWhenStretched) {
  RigidBodyConfig c = box(Motion::free);
  c.moorings.push_back(Mooring{{1.0, -1.0}, {0.2, -0.1}, 800.0, std::hypot(0.8, 0.9)});  // taut at rest
  const double L0 = c.moorings[0].rest_length;
  {
    RigidBodyConfig slack = c;
    slack.initial.dx = 0.1;  // nearer the anchor: compressed
    const RigidBody b(slack, 0.0, 0.0);
    EXPECT_EQ(b.mooring_tensions()[0], 0.0);
    const Load l = b.mooring_load();
    EXPECT_EQ(l.fx, 0.0);
    EXPECT_EQ(l.fz, 0.0);
    EXPECT_EQ(l.my, 0.0);
    EXPECT_EQ(b.energy().mooring, 0.0);
  }
  c.initial.dx = -0.15, c.initial.dz = 0.05, c.initial.theta = 0.1;
  const RigidBody b(c, 0.0, 0.0);
  const Point2 f = b.to_world({0.2, -0.1});
  const double dx = 1.0 - f[0], dz = -1.0 - f[1], L = std::hypot(dx, dz);
  ASSERT_GT(L, L0);
  const double T = 800.0 * (L - L0);
  EXPECT_NEAR(b.mooring_tensions()[0], T, 1e-12);
  const Load l = b.mooring_load();
  EXPECT_NEAR(l.fx, T * dx / L, 1e-12);  // towards the anchor
  EXPECT_NEAR(l.fz, T * dz / L, 1e-12);
  EXPECT_NEAR(l.my, (f[1] - b.state().z) * l.fx - (f[0] - b.state().x) * l.fz, 1e-12);
  EXPECT_NEAR(b.energy().mooring, 0.5 * 800.0 * (L - L0) * (L - L0), 1e-12);
  EXPECT_NEAR(b.output().tensions[0], T, 1e-12);
}

TEST(RigidBody, EnergyStaysBoundedOver100Periods) {
  RigidBodyConfig c = box(Motion::heave);
  c.pto = LinearPto{0.0, 4000.0};
  c.initial.dz = 0.01;
  RigidBody b(c, 0.0, 0.0);
  const double T = 2 * kPi * std::sqrt(b.mass() / 4000.0), dt = T / 50.0, wdt = 2 * kPi / 50.0;
  // drift-kick-drift conserves H~ = m v^2 (1 - (omega dt)^2 / 4) / 2 + k q^2 / 2 exactly on
  // a linear spring; E = H~ + (omega dt)^2 m v^2 / 8 then stays within
  // E0 (omega dt)^2 / 4 / (1 - (omega dt)^2 / 4) of E0 (starting at rest), without drift
  auto modified = [&](const RigidBody& r) {
    return 0.5 * r.mass() * r.state().w * r.state().w * (1 - 0.25 * wdt * wdt) + r.energy().pto_spring;
  };
  const double E0 = b.energy().total(), H0 = modified(b);
  double dev = 0.0, drift = 0.0;
  for (int k = 0; k < 5000; ++k) {
    b.substep(dt, {});
    dev = std::max(dev, std::abs(b.energy().total() / E0 - 1.0));
    drift = std::max(drift, std::abs(modified(b) / H0 - 1.0));
  }
  const double bound = 0.25 * wdt * wdt / (1 - 0.25 * wdt * wdt);
  measured("max |E/E0 - 1| over 100 periods (omega dt = 0.126)", dev);
  measured("bound (omega dt)^2/4 / (1 - (omega dt)^2/4)", bound);
  measured("max |H~/H~0 - 1| (the modified energy's drift)", drift);
  EXPECT_LE(dev, bound * (1 + 1e-6));
  EXPECT_GT(dev, 0.99 * bound);  // the bound is reached: it is the scheme's, not slack
  EXPECT_LT(drift, 1e-12);
}

TEST(RigidBody, PrescribedHarmonicsAreReproduced) {
  RigidBodyConfig c = box(Motion::prescribed);
  c.prescribed.x = {Harmonic{0.05, 2.0, 0.3}};
  c.prescribed.z = {Harmonic{0.02, 1.0, 0.0}, Harmonic{0.005, 0.5, 1.0}};
  c.prescribed.theta = {Harmonic{0.1, 3.0, -0.5}};
  RigidBody b(c, 0.0, -kG);
  const double w1 = 2 * kPi / 2.0, w2 = 2 * kPi / 1.0, w3 = 2 * kPi / 0.5, w4 = 2 * kPi / 3.0;
  for (int k = 0; k < 100; ++k) {
    b.substep(0.0137, [](const RigidBody&) { return Load{1.0, 2.0, 3.0}; });
    const double t = b.time();
    EXPECT_NEAR(b.state().x, 0.05 * std::sin(w1 * t + 0.3), 1e-14);
    EXPECT_NEAR(b.state().z, 0.02 * std::sin(w2 * t) + 0.005 * std::sin(w3 * t + 1.0), 1e-14);
    EXPECT_NEAR(b.state().theta, 0.1 * std::sin(w4 * t - 0.5), 1e-14);
    EXPECT_NEAR(b.state().u, 0.05 * w1 * std::cos(w1 * t + 0.3), 1e-13);
    EXPECT_NEAR(b.state().omega, 0.1 * w4 * std::cos(w4 * t - 0.5), 1e-13);
    const Point2 a = b.acceleration_at({b.state().x, b.state().z});
    EXPECT_NEAR(a[0], -0.05 * w1 * w1 * std::sin(w1 * t + 0.3), 1e-12);
  }
  EXPECT_EQ(b.fluid_load().fz, 2.0);  // the loads reported, not acted on
  EXPECT_EQ(b.output().my, 3.0);
  EXPECT_EQ(b.pto_power(), 0.0);
}

TEST(RigidBody, PrescribedTableIsInterpolated) {
  const std::string csv =
      "# a ramp and a hold\n"
      "t, x, z, theta\n"
      "0.0, 0.0, 0.0, 0.0\n"
      "1.0, 0.1, -0.2, 0.05\n"
      "\n"
      "3.0\t0.3\t-0.2\t+0.0   # tabs work too\n";
  RigidBodyConfig c = box(Motion::prescribed);
  c.prescribed.table = parse_motion_table(csv, "motion.csv");
  ASSERT_EQ(c.prescribed.table.t.size(), 3u);
  RigidBody b(c, 0.0, -kG);
  b.drift(0.25);
  EXPECT_NEAR(b.state().x, 0.025, 1e-15);
  EXPECT_NEAR(b.state().z, -0.05, 1e-15);
  EXPECT_NEAR(b.state().theta, 0.0125, 1e-15);
  EXPECT_NEAR(b.state().w, -0.2, 1e-15);  // the segment's slope
  b.drift(1.75);                           // t = 2: the second segment
  EXPECT_NEAR(b.state().x, 0.2, 1e-15);
  EXPECT_NEAR(b.state().z, -0.2, 1e-15);
  EXPECT_NEAR(b.state().theta, 0.025, 1e-15);
  EXPECT_NEAR(b.state().u, 0.1, 1e-15);
  b.drift(5.0);  // past the end: held
  EXPECT_NEAR(b.state().x, 0.3, 1e-15);
  EXPECT_EQ(b.state().u, 0.0);
  try {
    parse_motion_table("t,x,z,theta\n0,0,0,0\n1,0,zero,0\n", "motion.csv");
    FAIL() << "a bad row was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("motion.csv:3"), std::string::npos) << e.what();
  }
}

TEST(RigidBody, AddedMassStabilised) {
  // A heave body at 0.3 rho0 on a spring in an ideal partitioned fluid whose load is the
  // reaction to the body's last acceleration, F = -m_a a^{k-1}, m_a = rho0 A (3.3 m):
  // unstable as it stands, Soding's m~ within a factor of two of m_a holds it, at the
  // period 2 pi sqrt((m + m_a) / k) of the coupled system.
  RigidBodyConfig c = box(Motion::heave);
  c.density = 300.0;
  c.pto = LinearPto{0.0, 4000.0};
  c.initial.dz = 0.01;
  const double ma = 1000.0 * 0.4 * 0.2;
  auto fluid = [ma](const RigidBody& r) { return Load{0.0, -ma * r.acceleration()[1], 0.0}; };
  {
    RigidBody b(c, 0.0, 0.0);
    for (int k = 0; k < 200; ++k) b.substep(1e-3, fluid);
    EXPECT_FALSE(std::abs(b.state().z) < 1.0) << "the lagged added mass should be unstable";
  }
  for (double factor : {0.5, 1.0, 2.0}) {
    c.added_mass.heave = factor * ma;
    RigidBody b(c, 0.0, 0.0);
    const double m = b.mass(), T = 2 * kPi * std::sqrt((m + ma) / 4000.0), dt = T / 1000.0;
    std::vector<double> t, z;
    run(b, dt, 5000, z_of, t, z, fluid);
    const double rel = mean_period(upward_crossings(t, z, 0.0)) / T - 1.0;
    // the lag's (anti-)damping: amplitude x exp((m~ - m_a) / (m + m_a) omega dt / 2 omega t)
    const double omega = 2 * kPi / T;
    const double growth = std::exp((factor - 1) * ma / (m + ma) * 0.5 * omega * dt * omega * t.back());
    const double amplitude = std::hypot(z.back(), b.state().w / omega) / 0.01;  // the phase-plane radius
    const std::string tag = "added mass " + std::to_string(factor) + " m_a: ";
    measured((tag + "period relative error").c_str(), rel);
    measured((tag + "amplitude after 5 periods").c_str(), amplitude);
    measured((tag + "predicted amplitude").c_str(), growth);
    EXPECT_LT(std::abs(rel), 1e-4);
    EXPECT_NEAR(amplitude, growth, 2e-3);
  }
  const AddedMass est = added_mass_estimate(c.polygon, 1000.0);
  EXPECT_NEAR(est.heave, 1000.0 * kPi * 0.4 * 0.4 / 8.0, 1e-9);  // the plate of width 0.4
  EXPECT_NEAR(est.surge, 1000.0 * kPi * 0.2 * 0.2 / 8.0, 1e-9);
  EXPECT_NEAR(est.pitch, 1000.0 * kPi * std::pow(0.2, 4) / 16.0, 1e-12);
}

TEST(RigidBody, InvalidInputsNameTheField) {
  struct Case {
    const char* field;
    std::function<void(RigidBodyConfig&)> spoil;
  };
  const std::vector<Case> cases = {
      {"polygon", [](RigidBodyConfig& c) { std::reverse(c.polygon.begin(), c.polygon.end()); }},
      {"polygon", [](RigidBodyConfig& c) { c.polygon.resize(2); }},
      {"density", [](RigidBodyConfig& c) { c.density = -5.0; }},
      {"mass", [](RigidBodyConfig& c) { c.mass = 10.0; }},  // both given
      {"mass", [](RigidBodyConfig& c) { c.density.reset(), c.mass = 0.0; }},
      {"density", [](RigidBodyConfig& c) { c.density.reset(); }},
      {"inertia", [](RigidBodyConfig& c) { c.inertia = 0.0; }},
      {"hinge", [](RigidBodyConfig& c) { c.motion = Motion::hinge; }},
      {"hinge", [](RigidBodyConfig& c) { c.hinge = Point2{0, 1}; }},
      {"pto", [](RigidBodyConfig& c) { c.pto = LinearPto{1.0, 1.0}; }},  // free
      {"pto.stiffness", [](RigidBodyConfig& c) { c.motion = Motion::heave, c.pto = LinearPto{1.0, -1.0}; }},
      {"pto.damping", [](RigidBodyConfig& c) { c.motion = Motion::pitch, c.pto = LinearPto{-1.0, 0.0}; }},
      {"moorings[1].stiffness",
       [](RigidBodyConfig& c) {
         c.moorings = {Mooring{{0, -1}, {0, 0}, 1, 1}, Mooring{{0, -1}, {0, 0}, -1, 1}};
       }},
      {"moorings[0].rest_length", [](RigidBodyConfig& c) { c.moorings = {Mooring{{0, -1}, {0, 0}, 1, -1}}; }},
      {"prescribed", [](RigidBodyConfig& c) { c.motion = Motion::prescribed; }},
      {"prescribed.z[0].period",
       [](RigidBodyConfig& c) { c.motion = Motion::prescribed, c.prescribed.z = {Harmonic{0.1, 0.0, 0.0}}; }},
      {"prescribed.table",
       [](RigidBodyConfig& c) {
         c.motion = Motion::prescribed;
         c.prescribed.table = MotionTable{{0.0, 1.0, 1.0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
       }},
      {"initial", [](RigidBodyConfig& c) { c.motion = Motion::heave, c.initial.dx = 0.1; }},
      {"added_mass", [](RigidBodyConfig& c) { c.added_mass.heave = -1.0; }},
  };
  for (const Case& k : cases) {
    RigidBodyConfig c = box(Motion::free);
    k.spoil(c);
    try {
      RigidBody b(c, 0.0, -kG);
      ADD_FAILURE() << "accepted a bad " << k.field;
    } catch (const ParameterError& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.problems().at(0).parameter, k.field) << what;
      EXPECT_NE(what.find("body 'box'"), std::string::npos) << what;  // where
    }
  }
}

TEST(RigidBody, CheckpointRoundTripIsByteIdentical) {
  RigidBodyConfig c = box(Motion::free);
  c.moorings.push_back(Mooring{{0.8, -1.0}, {0.2, -0.1}, 500.0, 0.9});
  c.added_mass = AddedMass{10.0, 40.0, 0.5};
  c.initial = InitialMotion{0.0, 0.02, 0.05, 0.1, 0.0, -0.2};
  auto fluid = [](const RigidBody& r) {  // a load of the state: drag and a buoyancy-like spring
    const RigidBodyState& s = r.state();
    return Load{-30.0 * s.u, 392.4 - 2000.0 * s.z - 20.0 * s.w, -3.0 * s.theta};
  };
  RigidBody a(c, 0.0, -kG);
  for (int k = 0; k < 37; ++k) a.substep(k % 2 ? 1.1e-3 : 0.9e-3, fluid);
  Archive save = Archive::for_saving();
  save(a);
  RigidBody b(c, 0.0, -kG);
  Archive load = Archive::for_loading(save.bytes());
  load(b);
  EXPECT_TRUE(load.at_end());
  Archive again = Archive::for_saving();
  again(b);
  EXPECT_EQ(again.bytes(), save.bytes());
  for (int k = 0; k < 50; ++k) a.substep(1e-3, fluid), b.substep(1e-3, fluid);
  Archive sa = Archive::for_saving(), sb = Archive::for_saving();
  sa(a), sb(b);
  EXPECT_EQ(sa.bytes(), sb.bytes());  // the restarted run goes on bit for bit
  EXPECT_EQ(a.state().theta, b.state().theta);
  RigidBodyConfig other = c;
  other.name = "another";
  RigidBody o(other, 0.0, -kG);
  Archive wrong = Archive::for_loading(save.bytes());
  EXPECT_THROW(wrong(o), ArchiveError);
}

TEST(RigidBody, LedgerClosesWithTheFluidsAndThePtosWork) {
  // heave under gravity on a buoyancy-like spring and a drag from the "fluid", with a PTO
  // and a taut mooring: d body()/dt = P_fluid - pto_power (no stabilisation), exact for
  // the kinetic energy and gravity's (a constant force), O(dt^2) through the mooring's
  RigidBodyConfig c = box(Motion::heave);
  c.pto = LinearPto{20.0, 1000.0};
  c.moorings.push_back(Mooring{{0.0, -1.0}, {0.0, -0.1}, 500.0, 0.85});
  c.initial.w = 0.2;
  auto fluid = [](const RigidBody& r) {
    return Load{0.0, 392.4 - 3000.0 * r.state().z - 15.0 * r.state().w, 0.0};
  };
  RigidBody b(c, 0.0, -kG);
  const double E0 = b.energy().body();
  for (int k = 0; k < 4000; ++k) b.substep(5e-4, fluid);
  const double mismatch = (b.energy().body() - E0 - (b.fluid_work() - b.pto_work())) / E0;
  measured("heave ledger mismatch / E0 (dt = 5e-4 s, T = 0.6 s)", mismatch);
  EXPECT_LT(std::abs(mismatch), 1e-5);
  // a free body without gravity: its momentum is the fluid's impulse, exactly
  RigidBodyConfig f = box(Motion::free);
  RigidBody g(f, 0.0, 0.0);
  for (int k = 0; k < 100; ++k)
    g.substep(1e-3, [](const RigidBody& r) {
      return Load{std::sin(40 * r.time()), -2.0, 0.3 * r.state().x};
    });
  EXPECT_NEAR(g.mass() * g.state().u, g.fluid_impulse()[0], 1e-15);
  EXPECT_NEAR(g.mass() * g.state().w, g.fluid_impulse()[1], 1e-15);
  EXPECT_NEAR(g.inertia() * g.state().omega, g.fluid_impulse()[2], 1e-15);
}
