#pragma once
// The SPH domain's mean mass balance at its open ends (beyond the paper; docs/theory.md).
//
// Waves carry mass: a second-order Stokes wave transports g H^2 / (8 c) per unit width
// (Stokes drift, with no mean Eulerian current). The far field's velocity at an open end
// brings that transport into the SPH through the segment mass flux (P14-P15). Where the
// SPH domain ends at a wall (regular case 6, the demo) nothing takes it out again, and the
// SPH fills (docs/theory.md, "The return current"). A real flume has no
// net flux through any section once its waves are steady: the transport is returned by a
// current under them. The FNPF lacks it (its absorbing zone swallows the transport).
//
// ReturnCurrent supplies it: the SPH sees the far field with a depth-uniform velocity
// U_r(t) against the inflow added at its open ends, U_r = q_bar / D, where q is the far
// field's net volume inflow through all open ends (per unit width, bed to eta), q_bar its
// causal time mean and D the ends' summed still-water depths. The SPH's mean inflow is then
// zero over the window, and the mean velocity it sees at an end is the far field's mean
// current there less U_r: with one open end, minus the waves' transport over D, whatever
// mean current the FNPF has at that end. The FNPF has one, toward its coupling zone and
// its absorbing zone beyond L_b (open_boundary.csv has the flux below and above the still
// level per end). Returning only the part above the still level (the waves' transport)
// would let that current into the SPH, which would fill: a higher SPH raises the FNPF's
// coupling zone, which drains beyond L_b, which draws more through the open end.
// The mean: two box means of length W in cascade (the response to a frequency f is
// sinc^2(f W): zero at every multiple of 1/W, so exactly none for a periodic wave of
// period W, and below (pi f W)^-2 otherwise).
// Where the SPH is open at both ends (the bar: FNPF on both sides) q counts both: what
// comes in at one end and leaves at the other needs no current; what stays in the SPH
// (the waves it damps carry less out) does. A far field that returns the transport itself
// (an FNPF tank closed under the SPH, as the wall case's) has no mean inflow to return.
#include <memory>
#include <vector>

#include "core/archive.hpp"
#include "coupling/far_field.hpp"

namespace hywave::coupling {

// The far field's volume inflow per unit width [m^2/s] through the vertical at x_outer,
// counted along side * x (side +1: a left end), in two parts: below the still-water level
// z = 0 (from the bed z_bed; the far field's mean current lives there) and above it, to
// eta (negative in a trough; its mean is the waves' mass transport, <eta u_s> to second
// order). Gauss-Legendre in z, 8 points below and 4 above.
struct EndInflow {
  double below = 0.0, above = 0.0;
  double total() const { return below + above; }
};
EndInflow end_inflow(const FarField& far, int side, double x_outer, double z_bed, double t);

class ReturnCurrent {
 public:
  struct End {
    int side;        // +1: a left end (inflow along +x), -1: a right end
    double x_outer;  // the outer boundary, where the mass flux is counted
    double z_bed;    // the bed there
  };
  // window W [s] > 0; the two box means are kept in `bins` time bins of W / bins each
  explicit ReturnCurrent(double window, int bins = 50);
  void add_end(const End& e);  // before the first advance

  // q(t) = sum over ends of end_inflow(...).total(), from the far field without the return
  // current.
  double inflow(const FarField& raw, double t) const;
  const std::vector<End>& ends() const { return ends_; }
  // Adds the inflow over the step [t - dt, t] (its mid-point value) to the means.
  void advance(const FarField& raw, double t, double dt);
  // The inflow q of the last advance() (m^2/s)
  double last_inflow() const { return last_q_; }
  // U_r [m/s], positive against the inflow; changes once per bin.
  double velocity() const { return u_r_; }
  double window() const { return window_; }
  // Which end x belongs to: the side of the nearer end's outer boundary.
  int side_at(double x) const;
  // Checkpoint: the bins of the two box means and the bin being filled
  void serialize(Archive& a) {
    a.section("coupling.return_current");
    a(first_), a(second_), a(head_), a(open_volume_), a(open_time_), a(u_r_), a(last_q_);
  }

 private:
  void close_bin();
  std::vector<End> ends_;
  double window_, bin_;
  double depth_ = 0.0;          // summed still-water depths of the ends
  std::vector<double> first_;   // per bin: its volume q dt (the first box's data)
  std::vector<double> second_;  // per bin end: the first box's mean (the second's data)
  std::size_t head_ = 0;        // the ring position of the next bin
  double open_volume_ = 0.0, open_time_ = 0.0;  // the bin being filled
  double u_r_ = 0.0, last_q_ = 0.0;
};

// The far field as the SPH sees it with the return current: eta unchanged, u reduced by
// U_r toward the outside of the nearer open end.
class ReturnCurrentFarField final : public FarField {
 public:
  ReturnCurrentFarField(std::shared_ptr<const FarField> raw, const ReturnCurrent& current)
      : raw_(std::move(raw)), current_(current) {}
  double eta(double x, double t) const override { return raw_->eta(x, t); }
  waves::Velocity velocity(double x, double z, double t) const override {
    waves::Velocity v = raw_->velocity(x, z, t);
    v.u -= current_.side_at(x) * current_.velocity();
    return v;
  }
  void prepare(double t) const override { raw_->prepare(t); }

 private:
  std::shared_ptr<const FarField> raw_;
  const ReturnCurrent& current_;
};

}  // namespace hywave::coupling
