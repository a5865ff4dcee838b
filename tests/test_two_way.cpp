// Two-way SPH-FNPF coupling (paper §4.2.4, §4.3, Fig. 2): the FNPF far field in time
// between FNPF states, the FNPF coupling zone driven by the SPH surface (P21, P32),
// coupled still water end to end, and the FNPF gauges of a multi-rate run at the SPH time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/simulation.hpp"
#include "core/error.hpp"
#include "coupling/feedback.hpp"
#include "coupling/fnpf_far_field.hpp"
#include "fnpf/tank.hpp"
#include "io/case.hpp"

using namespace hywave;

namespace {

// A walled tank of one wavelength with a linear standing wave, kh = 1
std::unique_ptr<fnpf::Tank> standing_tank(double A) {
  fnpf::TankConfig c;
  c.x_min = 0;
  c.x_max = 2 * M_PI;
  c.nx = 65;
  c.nz = 9;
  c.solver.tolerance = 1e-12;
  auto tank = std::make_unique<fnpf::Tank>(c, [](double) { return 1.0; }, 0.0);
  std::vector<double> eta(c.nx), phi(c.nx, 0.0);
  for (int i = 0; i < c.nx; ++i) eta[i] = A * std::cos(tank->grid().x(i));
  tank->set_state(eta, phi);
  return tank;
}

// A still tank 0-6 m (121 x 8, depth 0.5 m, phi_s = phi0) with one coupling zone [4, 6]
// of weight gamma(x), the SPH side at 6 m.
std::unique_ptr<fnpf::Tank> coupling_tank(std::function<double(double)> gamma, double phi0) {
  fnpf::TankConfig c;
  c.x_min = 0;
  c.x_max = 6;
  c.nx = 121;
  c.nz = 8;
  auto tank = std::make_unique<fnpf::Tank>(c, [](double) { return 0.5; }, 0.0);
  tank->set_state(std::vector<double>(c.nx, 0.0), std::vector<double>(c.nx, phi0));
  fnpf::RelaxationZone z;
  z.x_min = 4.0;
  z.x_max = 6.0;
  z.kind = fnpf::ZoneKind::coupling;
  z.interior_at_max = false;
  z.weight = std::move(gamma);
  tank->add_zone(z);
  return tank;
}

// Runs a case into `out` (one thread: ctest runs two tests at once; quiet); its summary.json.
nlohmann::json run_and_summarise(const io::Case& c, const std::string& out) {
  Simulation sim(c);
  RunOptions opt;
  opt.out_dir = out;
  opt.progress = false;
  opt.threads = 1;
  sim.run(opt);
  nlohmann::json s;
  std::ifstream(out + "/summary.json") >> s;
  return s;
}

// A gauges.csv as columns: t, then one per gauge.
std::vector<std::vector<double>> read_gauges(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string v;
    for (std::size_t k = 0; std::getline(ss, v, ','); ++k) {
      if (cols.size() <= k) cols.emplace_back();
      cols[k].push_back(std::stod(v));
    }
  }
  return cols;
}

// The timestep values of a ParaView collection, in file order.
std::vector<double> pvd_times(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  std::vector<double> t;
  const std::string key = "timestep=\"";
  while (std::getline(in, line)) {
    const auto p = line.find(key);
    if (p != std::string::npos) t.push_back(std::stod(line.substr(p + key.size())));
  }
  return t;
}

// the first line of a file (a CSV's header)
std::string first_line(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

}  // namespace

TEST(FnpfFarField, LinearInTimeBetweenTwoStatesAndExtrapolatedPastTheNewest) {
  // The far field blends the two newest FNPF states node by node: eta is exactly linear in
  // time anywhere, the velocity exactly at the nodes, and elsewhere to within the change
  // of the sigma mapping between the states (relative 1e-5 for this amplitude).
  auto tank = standing_tank(1e-3);
  coupling::FnpfFarField far({tank.get()});
  const int node = 21;
  const double xn = tank->grid().x(node), x = 1.3, z = -0.4, dt = 0.05;
  far.record(0.0);
  const auto k0 = tank->kinematics(0.0);
  double u0, w0;
  tank->velocity_at(x, z, u0, w0);
  tank->step(0.0, dt);
  far.record(dt);
  const auto k1 = tank->kinematics(dt);
  double u1, w1;
  tank->velocity_at(x, z, u1, w1);
  const int nz = tank->grid().nz, top = node * nz + nz - 1;  // the surface node
  ASSERT_GT(std::abs(k1.eta[node] - k0.eta[node]), 1e-6);  // the state moved: the test can tell
  ASSERT_GT(std::abs(w1 - w0), 1e-6);
  for (double th : {0.0, 0.3, 1.0, 1.5}) {
    const double t = th * dt;
    EXPECT_NEAR(far.eta(x, t), (1 - th) * tank->eta_at(x, k0.eta) + th * tank->eta_at(x, k1.eta),
                1e-15);
    const double eta_n = (1 - th) * k0.eta[node] + th * k1.eta[node];
    EXPECT_NEAR(far.eta(xn, t), eta_n, 1e-15);
    const auto vs = far.velocity(xn, eta_n, t);  // at the surface node
    EXPECT_NEAR(vs.u, (1 - th) * k0.u[top] + th * k1.u[top], 1e-15);
    EXPECT_NEAR(vs.w, (1 - th) * k0.w[top] + th * k1.w[top], 1e-15);
    const auto v = far.velocity(x, z, t);
    EXPECT_NEAR(v.u, u0 + th * (u1 - u0), 1e-5 * std::max(std::abs(u0), std::abs(u1)));
    EXPECT_NEAR(v.w, w0 + th * (w1 - w0), 1e-5 * std::max(std::abs(w0), std::abs(w1)));
  }
  // at most one interval past the newest state
  EXPECT_NEAR(far.eta(x, 10 * dt), far.eta(x, 2 * dt), 1e-15);
  EXPECT_NEAR(far.eta(x, 2 * dt), 2 * tank->eta_at(x, k1.eta) - tank->eta_at(x, k0.eta), 1e-15);
}

TEST(FnpfFarField, KinematicsAreThoseOfTheStateNotOfTheLastRungeKuttaStage) {
  // after a step, w at the surface of the state must satisfy the kinematic condition's
  // linearisation d eta/dt = w at the nodes to the time-stepping accuracy: compare the
  // velocity of the recorded state with the one solved afresh from (eta, phi_s)
  auto tank = standing_tank(1e-4);
  tank->step(0.0, 0.1);
  fnpf::Tank::Kinematics k = tank->kinematics(0.1);
  auto fresh = standing_tank(1e-4);
  fresh->set_state(tank->eta(), tank->phi_s());
  const auto& w_fresh = fresh->nodal_w();
  double worst = 0.0, scale = 0.0;
  for (std::size_t q = 0; q < w_fresh.size(); ++q) {
    worst = std::max(worst, std::abs(k.w[q] - w_fresh[q]));
    scale = std::max(scale, std::abs(w_fresh[q]));
  }
  EXPECT_LT(worst, 1e-8 * scale + 1e-14);
}

TEST(CouplingZone, FnpfSurfaceFollowsTheSphSurfaceWithTheSphBlendWeight) {
  // A still tank whose coupling zone [4, 6] is fed a raised SPH surface eta^S = 1 mm with
  // w^S = 0. gamma = 1 - alpha_r: 1 at L_a = 4 (FNPF), 0 at L_b = 6 (SPH). After one step
  // eta at L_b is eta^S exactly, at L_a it is the FNPF's own, and between the weight
  // orders the blend.
  auto tank_p = coupling_tank(
      [](double x) {  // 1 - alpha_r of (P20), chi = |x - L_b| / (L_b - L_a)
        const double chi = std::abs(x - 6.0) / 2.0;
        return (std::exp(std::pow(chi, 3.5)) - 1.0) / (std::exp(1.0) - 1.0);
      },
      0.0);
  fnpf::Tank& tank = *tank_p;
  const auto& zone = tank.zones()[0];
  ASSERT_EQ(zone.nodes.size(), 41u);
  EXPECT_NEAR(zone.gamma.front(), 1.0, 1e-14);
  EXPECT_NEAR(zone.gamma.back(), 0.0, 1e-14);
  const double eta_s = 1e-3;
  tank.set_feedback(0, std::vector<double>(41, eta_s), std::vector<double>(41, 0.0));
  const double V0 = tank.volume();
  tank.step(0.0, 0.01);
  EXPECT_NEAR(tank.eta()[120], eta_s, 1e-12);
  EXPECT_LT(std::abs(tank.eta()[80]), 1e-5);
  EXPECT_GT(tank.eta()[110], tank.eta()[90]);
  // the volume the zone brought in is on the ledger
  EXPECT_NEAR(tank.volume() - V0, tank.relaxation_inflow(), 1e-9);
  EXPECT_GT(tank.relaxation_inflow(), 0.1 * eta_s);
}

TEST(CouplingZone, SurfacePotentialFromTheSurfaceVelocityIsSecondOrder) {
  // A linear wave A cos(kx) on depth h, kh = 1, kA = 0.1: phi = (g A/omega) cosh k(z + h) /
  // cosh kh sin kx. The potential at the surface z = eta(x), phi_s(x) = phi(x, eta(x)),
  // has d phi_s/dx = u + w eta_x exactly; integrating that from the sampled (eta, u, w)
  // must give phi_s - phi_s(x_0) with an error falling as dx^2.
  const double g = 9.81, h = 1.0, k = 1.0, A = 0.1;
  const double omega = std::sqrt(g * k * std::tanh(k * h)), c = g * A / omega / std::cosh(k * h);
  auto err = [&](int n) {
    std::vector<double> x(n), eta(n), u(n), w(n), exact(n);
    for (int q = 0; q < n; ++q) {
      x[q] = 0.3 + 4.0 * q / (n - 1);
      eta[q] = A * std::cos(k * x[q]);
      const double z = eta[q];
      u[q] = c * k * std::cosh(k * (z + h)) * std::cos(k * x[q]);
      w[q] = c * k * std::sinh(k * (z + h)) * std::sin(k * x[q]);
      exact[q] = c * std::cosh(k * (z + h)) * std::sin(k * x[q]);
    }
    const auto phi = coupling::SurfaceFeedback::surface_potential(x, eta, u, w);
    double e = 0.0;
    for (int q = 0; q < n; ++q) e = std::max(e, std::abs(phi[q] - (exact[q] - exact[0])));
    return e;
  };
  const double e1 = err(41), e2 = err(81), e3 = err(161);
  // the trapezoid's bound (L/12) dx^2 max|phi_s'''|, with a factor 2 for the centred eta_x
  const double dx3 = 4.0 / 160;
  EXPECT_LT(e3, 2.0 * (4.0 / 12.0) * dx3 * dx3 * c * k * k * k);
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.15);
  EXPECT_NEAR(std::log2(e2 / e3), 2.0, 0.15);
}

TEST(CouplingZone, MultiRateFeedbackCarriedToTheRelaxationTimeIsSecondOrder) {
  // Multi-rate: the SPH surface sin(omega t) is averaged over each FNPF step [t_n, t_n+1]
  // (8 samples, right-point weights, as TwoWayCoupling samples it) and the FNPF step that
  // receives it relaxes at t_n+1 + D, 1.5 D after the mean's centre. The mean itself lags
  // by 1.5 D (first order in D); carried along the last two means it is second order.
  const double omega = M_PI;  // T = 2 s
  auto errors = [&](double D) {
    double e_mean = 0, e_carry = 0, prev = 0, t_prev = 0;
    bool has_prev = false;
    for (int n = 0; n < 40; ++n) {
      const double t0 = 4.0 + n * D;
      double sum = 0, wsum = 0, tsum = 0;
      for (int q = 1; q <= 8; ++q) {
        const double t = t0 + q * D / 8;
        sum += (D / 8) * std::sin(omega * t);
        tsum += (D / 8) * t;
        wsum += D / 8;
      }
      const double mean = sum / wsum, t_c = tsum / wsum, t_relax = t0 + 2 * D;
      const double exact = std::sin(omega * t_relax);
      if (has_prev) {
        e_mean = std::max(e_mean, std::abs(mean - exact));
        e_carry = std::max(e_carry, std::abs(coupling::carry_to(t_relax, mean, t_c, prev, t_prev) - exact));
      }
      prev = mean, t_prev = t_c, has_prev = true;
    }
    return std::make_pair(e_mean, e_carry);
  };
  const auto [m1, c1] = errors(0.04);
  const auto [m2, c2] = errors(0.02);
  EXPECT_NEAR(std::log2(m1 / m2), 1.0, 0.1);
  EXPECT_NEAR(std::log2(c1 / c2), 2.0, 0.15);
  // their ratio is about (omega^2 1.5 D 2.5 D / 2) / (omega 1.5 D) = 1.25 omega D, 8 % at T/100
  EXPECT_LT(c2, 0.1 * m2);
}

TEST(CouplingZone, MultiRateFeedbackCarriedAlongTheQuadraticIsThirdOrder) {
  // The same means as above (the signal cos(omega t) + 0.3 sin(2 omega t), with a second
  // harmonic as a steep wave has), carried along the quadratic through the last three,
  // each first taken back from its mean to a point value with its samples' variance.
  const double omega = M_PI;
  auto f = [&](double t) { return std::cos(omega * t) + 0.3 * std::sin(2 * omega * t); };
  auto errors = [&](double D) {
    double e_line = 0, e_quad = 0;
    std::vector<coupling::TimeMean> h;  // newest first
    for (int n = 0; n < 40; ++n) {
      const double t0 = 4.0 + n * D;
      double sum = 0, wsum = 0, tsum = 0, t2sum = 0;
      for (int q = 1; q <= 8; ++q) {
        const double t = t0 + q * D / 8;
        sum += (D / 8) * f(t);
        tsum += (D / 8) * t;
        t2sum += (D / 8) * t * t;
        wsum += D / 8;
      }
      const double t_c = tsum / wsum;
      const coupling::TimeMean m{sum / wsum, t_c, t2sum / wsum - t_c * t_c};
      const double t_relax = t0 + 2 * D, exact = f(t_relax);
      if (h.size() == 2) {
        e_line = std::max(e_line, std::abs(coupling::carry_to(t_relax, m.value, m.t, h[0].value, h[0].t) - exact));
        e_quad = std::max(e_quad, std::abs(coupling::carry_to(t_relax, m, h[0], h[1]) - exact));
      }
      h.insert(h.begin(), m);
      if (h.size() > 2) h.pop_back();
    }
    return std::make_pair(e_line, e_quad);
  };
  const auto [l1, q1] = errors(0.04);
  const auto [l2, q2] = errors(0.02);
  EXPECT_NEAR(std::log2(l1 / l2), 2.0, 0.15);
  EXPECT_NEAR(std::log2(q1 / q2), 3.0, 0.2);
  // at T/100 steps: 1.6e-3 against 1.3e-2 (their ratio is about 1.2 omega D per harmonic,
  // 0.07 for the first, 0.15 for the second)
  EXPECT_LT(q2, 0.2 * l2);
  // a quadratic is carried exactly: its means' offsets p'' var / 2 are taken back
  auto p = [](double t) { return 1.0 - 2.0 * t + 3.0 * t * t; };
  auto mean_of = [&](double a, double b) {  // exact mean of p over [a, b]
    auto P = [](double t) { return t - t * t + t * t * t; };
    return coupling::TimeMean{(P(b) - P(a)) / (b - a), 0.5 * (a + b), (b - a) * (b - a) / 12};
  };
  EXPECT_NEAR(coupling::carry_to(1.3, mean_of(0.9, 1.0), mean_of(0.75, 0.9), mean_of(0.7, 0.75)),
              p(1.3), 1e-12);
}

TEST(CouplingZone, PotentialFeedbackRelaxesPhiUpToTheConstantTheFnpfFixes) {
  // A still tank (phi_s = 0.2 everywhere, an arbitrary constant) whose coupling zone [4, 6]
  // is fed phi~^S = 0.01 (x - 4)^2, known only up to a constant. After one step with
  // tau = 0 (gamma applied once): at L_b (gamma = 0) phi_s = phi~^S + c, where c is the
  // gamma-weighted mean of phi_s - phi~^S; at L_a (gamma = 1) phi_s is untouched.
  auto tank_p = coupling_tank([](double x) { return 1.0 - (x - 4.0) / 2.0; }, 0.2);
  fnpf::Tank& tank = *tank_p;
  const auto& zone = tank.zones()[0];
  std::vector<double> phi_t(zone.nodes.size());
  double s = 0.0, sg = 0.0;
  for (std::size_t n = 0; n < phi_t.size(); ++n) {
    const double x = tank.grid().x(zone.nodes[n]);
    phi_t[n] = 0.01 * (x - 4.0) * (x - 4.0);
    s += zone.gamma[n] * (0.2 - phi_t[n]);
    sg += zone.gamma[n];
  }
  const double offset = s / sg;
  tank.set_feedback(0, std::vector<double>(phi_t.size(), 0.0), {}, phi_t);
  tank.step(0.0, 0.001);
  // one short step of still water moves phi_s by O(dt * g * eta) = 0: the relaxation alone
  EXPECT_NEAR(tank.phi_s()[120], phi_t.back() + offset, 1e-9);
  EXPECT_NEAR(tank.phi_s()[80], 0.2, 1e-9);
  EXPECT_NEAR(tank.phi_s()[100], 0.5 * 0.2 + 0.5 * (phi_t[20] + offset), 1e-9);
}

TEST(TwoWay, CoupledStillWaterStaysStill) {
  // The FNPF over [0, 3] m, the SPH over [2, 5] m, coupled through [2, 3] m, 1.5 s at
  // dx = 0.05 (cases/verification/coupled_still_water.yaml over 20 s is the validation).
  const io::Case c = io::read_case_text(R"(
name: t
water_depth: 0.5
tank: {x_min: 0.0, x_max: 5.0}
time: {end: 1.5}
fnpf: {domains: [{x_min: 0.0, x_max: 3.0, nx: 61, nz: 6}], order: 4}
sph: {x_min: 2.0, x_max: 5.0, dx: 0.05, kernel: gaussian}
coupling: {source: fnpf, regions: [{x_min: 2.0, x_max: 3.0}]}
gauges: [{name: g1, x: 1.0}, {name: g4, x: 4.5}]
output: {gauges_every: 0.5}
)", "inline");
  const std::string out = ::testing::TempDir() + "/hywave_two_way_still";
  const nlohmann::json s = run_and_summarise(c, out);
  EXPECT_EQ(s["status"], "completed");
  // the FNPF gauge (x = 1 m) and the SPH gauge (x = 4.5 m) over the run
  const auto g = read_gauges(out + "/gauges.csv");
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0].size(), 4u);
  double eta_max = 0.0, sph_max = 0.0;
  for (std::size_t i = 0; i < g[0].size(); ++i) {
    eta_max = std::max(eta_max, std::abs(g[1][i]));
    sph_max = std::max(sph_max, std::abs(g[2][i]));
  }
  // The SPH settles by about 1 mm at this coarse dx (H/dx = 10 layers); the FNPF may
  // receive that motion through the coupling zone but must not amplify it.
  EXPECT_LT(eta_max, sph_max);
  EXPECT_LT(sph_max, 2e-3);
  EXPECT_LT(s["sph"]["max_speed"].get<double>(), 0.01 * std::sqrt(9.81 * 0.5));
  EXPECT_LT(std::abs(s["mass_by_model"]["sph"]["relative_error"].get<double>()), 1e-10);
  // the FNPF's ledger (with the coupling zone's eta relaxation and w~ flux) to the level at
  // which its finite differences keep a closed tank's volume (Conservation test: 1e-6)
  EXPECT_LT(std::abs(s["mass_by_model"]["fnpf"]["relative_error"].get<double>()), 1e-6);
  EXPECT_LT(std::abs(s["mass"]["relative_error"].get<double>()), 1e-3);
  // one dt: the FNPF took every SPH step
  EXPECT_EQ(s["fnpf"]["steps"].get<long>(), s["steps"].get<long>());
}

TEST(TwoWay, MultiRateStepsTheFnpfAtItsOwnDtAheadOfTheSph) {
  // the still-water flume above, the FNPF at dt = 0.02 s: 1.5 s take 75 FNPF steps (the
  // FNPF is kept one step ahead of the SPH: 76), the SPH hundreds of sub-steps, and
  // nothing moves
  const io::Case c = io::read_case_text(R"(
name: t
water_depth: 0.5
tank: {x_min: 0.0, x_max: 5.0}
time: {end: 1.5}
fnpf: {domains: [{x_min: 0.0, x_max: 3.0, nx: 61, nz: 6}], order: 4, time_step: 0.02}
sph: {x_min: 2.0, x_max: 5.0, dx: 0.05, kernel: gaussian}
coupling: {source: fnpf, regions: [{x_min: 2.0, x_max: 3.0}]}
gauges: [{name: g1, x: 1.0}]
output: {gauges_every: 0.5}
)", "inline");
  const std::string out = ::testing::TempDir() + "/hywave_two_way_multirate";
  const nlohmann::json s = run_and_summarise(c, out);
  EXPECT_EQ(s["status"], "completed");
  const long fsteps = s["fnpf"]["steps"].get<long>();
  EXPECT_GE(fsteps, 75);
  EXPECT_LE(fsteps, 76);
  // the SPH's acoustic sub-steps (dual; each advection step holds several)
  EXPECT_GT(s["sph"]["substeps"].get<long>(), 10 * fsteps);
  EXPECT_GT(s["steps"].get<long>(), 2 * fsteps);
  EXPECT_LT(s["sph"]["max_speed"].get<double>(), 0.01 * std::sqrt(9.81 * 0.5));
  EXPECT_LT(std::abs(s["mass_by_model"]["fnpf"]["relative_error"].get<double>()), 1e-6);
}

TEST(TwoWay, MultiRateGaugesInTheFnpfAreAtTheSphTime) {
  // Multi-rate stepping keeps the FNPF up to one of its steps ahead of the SPH; a gauge in
  // the FNPF region must still give eta at the row's time (the SPH's), interpolated
  // between the FNPF's states. Waves (T = 1 s) from a generation zone pass x = 1.3 m in the
  // first 1.5 s, long before they, or anything from the SPH at 6-8 m, could come back: the
  // coupled FNPF there is the FNPF-only flume's, run at the same dt (0.05 s = T/20) and
  // interpolated linearly to the same times. Read from the FNPF's state, the gauge was up
  // to a step early: 19 % of the peak off.
  const std::string waves = R"(
name: t
water_depth: 0.5
waves: {type: linear, height: 0.04, period: 1.0, ramp_time: 0.5}
gauges: [{name: g, x: 1.3}]
)";
  const io::Case coupled = io::read_case_text(waves + R"(
tank: {x_min: 0.0, x_max: 8.0}
time: {end: 1.5}
fnpf:
  domains: [{x_min: 0.0, x_max: 7.0, nx: 141, nz: 6}]
  order: 4
  time_step: 0.05
  relaxation_zones: [{x_min: 0.0, x_max: 1.0, kind: generate, relaxation_time: 0.05}]
sph: {x_min: 6.0, x_max: 8.0, dx: 0.05, kernel: gaussian}
coupling: {source: fnpf, regions: [{x_min: 6.0, x_max: 7.0}]}
output: {gauges_every: 0.03, fields_every: 0.3}
)", "inline");
  const io::Case alone = io::read_case_text(waves + R"(
tank: {x_min: 0.0, x_max: 7.0}
time: {end: 1.5, dt: 0.05}
fnpf:
  domains: [{x_min: 0.0, x_max: 7.0, nx: 141, nz: 6}]
  order: 4
  relaxation_zones: [{x_min: 0.0, x_max: 1.0, kind: generate, relaxation_time: 0.05}]
output: {gauges_every: 0.05}
)", "inline");
  const std::string out = ::testing::TempDir() + "/hywave_two_way_mr_gauges";
  const nlohmann::json js = run_and_summarise(coupled, out + "_coupled");
  ASSERT_EQ(js["status"], "completed");
  ASSERT_EQ(run_and_summarise(alone, out + "_alone")["status"], "completed");
  const auto c = read_gauges(out + "_coupled/gauges.csv");
  // open_boundary.csv (t, left_q_below, left_q_above, left_mass_in, U_r) at the gauges'
  // times: the one end's net mass in is the SPH's ledger (the last row is the run's end)
  EXPECT_EQ(first_line(out + "_coupled/open_boundary.csv"), "t,left_q_below,left_q_above,left_mass_in,U_r");
  const auto ob = read_gauges(out + "_coupled/open_boundary.csv");
  ASSERT_EQ(ob.size(), 5u);
  ASSERT_EQ(ob[0].size(), c[0].size());
  EXPECT_NEAR(ob[0].back(), 1.5, 1e-3);  // the SPH step that reaches t_end
  const double net = js["mass_by_model"]["sph"]["net_inflow"];
  EXPECT_NEAR(ob[3].back(), net, 1e-9 * std::max(1.0, std::abs(net)));
  EXPECT_NEAR(ob[4].back(), js["sph"]["open_boundary"]["return_current"]["velocity"].get<double>(), 1e-12);
  // sph_ledger.csv: the SPH's mass closed by what the open boundary let in and out
  EXPECT_EQ(first_line(out + "_coupled/sph_ledger.csv"),
            "t,mass,momentum_x,momentum_z,mass_in,mass_out,surface_mass_in,surface_mass_out,residual");
  const auto lg = read_gauges(out + "_coupled/sph_ledger.csv");
  ASSERT_EQ(lg.size(), 9u);
  ASSERT_EQ(lg[0].size(), c[0].size());
  double worst = 0.0;
  for (double r : lg[8]) worst = std::max(worst, std::abs(r));
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR(lg[4].back() - lg[5].back(), net, 1e-9 * std::max(1.0, std::abs(net)));
  EXPECT_NEAR(lg[1].back(), js["mass_by_model"]["sph"]["final"].get<double>(), 1e-9 * lg[1].back());
  EXPECT_LE(lg[6].back(), lg[4].back());  // the surface particles' part of the mass in
  const auto a = read_gauges(out + "_alone/gauges.csv");
  double err = 0.0, peak = 0.0;
  for (std::size_t i = 0; i < c[0].size(); ++i) {
    const double t = c[0][i];
    // the FNPF-only flume's states are at multiples of its dt: linear between them
    const auto k = std::min<std::size_t>(static_cast<std::size_t>(t / 0.05), a[0].size() - 2);
    const double th = (t - a[0][k]) / (a[0][k + 1] - a[0][k]);
    const double ref = (1 - th) * a[1][k] + th * a[1][k + 1];
    err = std::max(err, std::abs(c[1][i] - ref));
    peak = std::max(peak, std::abs(ref));
  }
  ASSERT_GT(peak, 0.005);  // the waves have arrived
  EXPECT_LT(err, 0.01 * peak);  // 1.4e-4 of it; read from the FNPF state, 0.19
  // the fields: the particles at the SPH's time (a gauge row's), the FNPF grid at its own,
  // a whole number of its steps and at most one ahead
  const auto sph_t = pvd_times(out + "_coupled/fields/sph.pvd");
  const auto fnpf_t = pvd_times(out + "_coupled/fields/fnpf.pvd");
  ASSERT_EQ(sph_t.size(), 6u);  // t = 0, 0.3, ..., 1.5
  ASSERT_EQ(fnpf_t.size(), sph_t.size());
  for (std::size_t i = 0; i < sph_t.size(); ++i) {
    double nearest = 1e9;
    for (double t : c[0]) nearest = std::min(nearest, std::abs(t - sph_t[i]));
    EXPECT_LT(nearest, 2e-6) << "sph.pvd time " << sph_t[i];
    EXPECT_GE(fnpf_t[i], sph_t[i] - 1e-9);
    EXPECT_LE(fnpf_t[i], sph_t[i] + 0.05 + 1e-9);
    EXPECT_NEAR(std::remainder(fnpf_t[i], 0.05), 0.0, 1e-9);
  }
}

TEST(TwoWay, FeedbackOverTheSphFluidZoneKeepsStillWaterStillAndRefusesOverlaps) {
  // coupling.feedback_over: sph. The FNPF (0-5 m) runs under the whole SPH (2-5 m, open at
  // 2 m, wall at 5 m); its coupling zone goes on from L_b = 3 m to the SPH's wall at 5 m.
  // Still water stays still; an FNPF absorbing zone inside that extent is refused, with
  // where to move it.
  const std::string text = R"(
name: t
water_depth: 0.5
tank: {x_min: 0.0, x_max: 5.0}
time: {end: 1.5}
fnpf: {domains: [{x_min: 0.0, x_max: 5.0, nx: 101, nz: 6}], order: 4, time_step: 0.02}
sph: {x_min: 2.0, x_max: 5.0, dx: 0.05, kernel: gaussian, surface_reading: volume}
coupling: {source: fnpf, regions: [{x_min: 2.0, x_max: 3.0}], feedback_over: sph}
gauges: [{name: g1, x: 1.0}]
output: {gauges_every: 0.5}
)";
  const io::Case c = io::read_case_text(text, "inline");
  EXPECT_EQ(hywave::io::word_of(c.coupling.feedback_over), "sph");
  const std::string out = ::testing::TempDir() + "/hywave_two_way_over";
  const nlohmann::json s = run_and_summarise(c, out);
  EXPECT_EQ(s["status"], "completed");
  EXPECT_LT(s["sph"]["max_speed"].get<double>(), 0.01 * std::sqrt(9.81 * 0.5));
  EXPECT_LT(std::abs(s["mass_by_model"]["fnpf"]["relative_error"].get<double>()), 1e-6);

  std::string bad_text = text;
  const std::string dom = "nz: 6}], ";
  bad_text.insert(bad_text.find(dom) + dom.size(),
                  "relaxation_zones: [{x_min: 4.0, x_max: 5.0, kind: absorb}], ");
  try {  // refused with the case (check and run alike)
    const io::Case bad = io::read_case_text(bad_text, "inline");
    FAIL() << "an absorbing zone inside the extended coupling zone was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("start that zone at or beyond 5 m"), std::string::npos)
        << e.what();
  }
}
