#pragma once
// Piston wave maker for SPH-only flumes (the left wall moves).
// First order: stroke S from the linear transfer function (Dean & Dalrymple 1991, 6.2)
//   H / S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh),   X1(t) = S/2 sin(omega t),
// which gives eta ~ H/2 cos(k x - omega t) away from the paddle. Second order (Madsen
// 1971) adds the motion that cancels the spurious free second harmonic:
//   X2(t) = H^2 / (32 h) (3 cosh kh / sinh^3 kh - 2 / m1) sin(2 omega t),  m1 = H / S.
// Both are multiplied by the ramp r(t) = (1 - cos(pi t / T_ramp)) / 2 for t < T_ramp;
// velocity and acceleration are the exact time derivatives of r(t) X(t).
namespace hywave::sph {

class PistonWaveMaker {
 public:
  PistonWaveMaker(double height, double period, double depth, double g, int order, double ramp_time);
  double displacement(double t) const;
  double velocity(double t) const;
  double acceleration(double t) const;
  double stroke() const { return stroke_; }

 private:
  void motion(double t, double& X, double& U, double& A) const;
  double omega_, stroke_, a2_, ramp_;
};

}  // namespace hywave::sph
