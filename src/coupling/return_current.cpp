#include "coupling/return_current.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hywave::coupling {

ReturnCurrent::ReturnCurrent(double window, int bins) : window_(window) {
  if (!(window > 0.0) || bins < 1) throw std::invalid_argument("ReturnCurrent: window and bins must be positive");
  bin_ = window / bins;
  // still water before t = 0: the means start from zero inflow
  first_.assign(static_cast<std::size_t>(bins), 0.0);
  second_.assign(static_cast<std::size_t>(bins), 0.0);
}

void ReturnCurrent::add_end(const End& e) {
  if (!(e.z_bed < 0.0)) throw std::invalid_argument("ReturnCurrent: an open end is dry");
  ends_.push_back(e);
  depth_ += -e.z_bed;  // still water at z = 0
}

int ReturnCurrent::side_at(double x) const {
  const End* best = &ends_.front();
  for (const End& e : ends_)
    if (std::abs(x - e.x_outer) < std::abs(x - best->x_outer)) best = &e;
  return best->side;
}

namespace {

// Gauss-Legendre nodes and weights on [-1, 1], the positive half
constexpr double xg8[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                           0.9602898564975363};
constexpr double wg8[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                           0.1012285362903763};
constexpr double xg4[2] = {0.3399810435848563, 0.8611363115940526};
constexpr double wg4[2] = {0.6521451548625461, 0.3478548451374538};

// the integral of u(x, z, t) dz from z0 to z1 (signed: negative for z1 < z0)
template <int N>
double integral_u(const FarField& far, double x, double z0, double z1, double t, const double* xg,
                  const double* wg) {
  const double half = 0.5 * (z1 - z0), mid = 0.5 * (z1 + z0);
  double s = 0.0;
  for (int k = 0; k < N; ++k)
    for (double sg : {-1.0, 1.0}) s += wg[k] * far.velocity(x, mid + sg * half * xg[k], t).u;
  return half * s;
}

}  // namespace

EndInflow end_inflow(const FarField& far, int side, double x_outer, double z_bed, double t) {
  EndInflow q;
  const double eta = far.eta(x_outer, t);
  if (!(eta > z_bed)) return q;  // dry
  // below: the bed to z = 0, in a trough through the far field's velocity above its
  // surface; above: z = 0 to eta, signed, so that below + above is the flux bed to eta
  const double z_still = std::max(0.0, z_bed);
  if (z_bed < 0.0) q.below = side * integral_u<4>(far, x_outer, z_bed, 0.0, t, xg8, wg8);
  q.above = side * integral_u<2>(far, x_outer, z_still, eta, t, xg4, wg4);
  return q;
}

double ReturnCurrent::inflow(const FarField& raw, double t) const {
  double q = 0.0;
  for (const End& e : ends_) q += end_inflow(raw, e.side, e.x_outer, e.z_bed, t).total();
  return q;
}

void ReturnCurrent::advance(const FarField& raw, double t, double dt) {
  if (!(dt > 0.0) || ends_.empty()) return;
  const double q = inflow(raw, t - 0.5 * dt);
  last_q_ = q;
  double left = dt;
  while (open_time_ + left >= bin_) {
    const double part = bin_ - open_time_;
    open_volume_ += q * part;
    left -= part;
    close_bin();
  }
  open_volume_ += q * left;
  open_time_ += left;
}

void ReturnCurrent::close_bin() {
  const std::size_t n = first_.size();
  first_[head_] = open_volume_;
  double v = 0.0;  // summed afresh (a running sum drifts by round-off over a long run)
  for (double f : first_) v += f;
  second_[head_] = v / window_;  // the mean inflow over the last W
  double m = 0.0;
  for (double f : second_) m += f;
  head_ = (head_ + 1) % n;
  open_volume_ = 0.0;
  open_time_ = 0.0;
  u_r_ = m / static_cast<double>(n) / depth_;  // its mean over the last W, per depth
}

}  // namespace hywave::coupling
