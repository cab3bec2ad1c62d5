// trajectory.cpp: the default flight profile and ω = A(q) q'.
#include "trajectory.h"

#include <cmath>

namespace vssim {
namespace {
constexpr double kDeg = M_PI / 180.0;

// A smooth step of height h centred at t0 with time constant tau, and its derivative.
void tanh_step(double t, double t0, double tau, double h, double &v, double &d) {
  const double th = std::tanh((t - t0) / tau);
  v += 0.5 * h * (1.0 + th);
  d += 0.5 * h * (1.0 - th * th) / tau;
}

// An oscillation a (1 + m sin(2 pi t / Tm)) sin(2 pi f t + ph), and its derivative.
void oscillation(double t, double a, double f, double ph, double m, double tm, double &v,
                 double &d) {
  const double w = 2.0 * M_PI * f, wm = 2.0 * M_PI / tm;
  const double env = a * (1.0 + m * std::sin(wm * t));
  const double denv = a * m * wm * std::cos(wm * t);
  v += env * std::sin(w * t + ph);
  d += denv * std::sin(w * t + ph) + env * w * std::cos(w * t + ph);
}
} // namespace

AnglesAndRates Trajectory::at(double t) const {
  AnglesAndRates r;
  double v[3] = {0, 0, 0}, d[3] = {0, 0, 0};
  if (profile_ == Profile::Envelope) {
    // amplitude A and peak gimbal rate w: period 2 pi A / w
    const double amp[3] = {170.0 * kDeg, 75.0 * kDeg, 160.0 * kDeg};
    const double rate[3] = {0.08, 0.06, 0.08};
    const double phase[3] = {0.4, 1.3, 2.2};
    for (int c = 0; c < 3; ++c) {
      const double w = rate[c] / amp[c];
      v[c] = amp[c] * std::sin(w * t + phase[c]);
      d[c] = rate[c] * std::cos(w * t + phase[c]);
    }
    r.q = Eigen::Vector3d(v[0], v[1], v[2]);
    r.qdot = Eigen::Vector3d(d[0], d[1], d[2]);
    return r;
  }
  // psi (outer, about X): roll manoeuvre and its partial return.
  tanh_step(t, 20.0, 4.0, 30.0 * kDeg, v[0], d[0]);
  tanh_step(t, 300.0, 5.0, -20.0 * kDeg, v[0], d[0]);
  // theta (middle, about Y): pitch programme 0 -> -70 deg, smoothstep over the flight.
  const double u = std::fmin(std::fmax(t / duration_, 0.0), 1.0);
  v[1] += -70.0 * kDeg * u * u * (3.0 - 2.0 * u);
  d[1] += -70.0 * kDeg * 6.0 * u * (1.0 - u) / duration_;
  // gamma (inner, about Z): slow swing and a step.
  v[2] += 2.0 * kDeg * std::sin(2.0 * M_PI * t / 240.0);
  d[2] += 2.0 * kDeg * (2.0 * M_PI / 240.0) * std::cos(2.0 * M_PI * t / 240.0);
  tanh_step(t, 150.0, 5.0, 10.0 * kDeg, v[2], d[2]);
  // Control-like oscillations.
  oscillation(t, 0.25 * kDeg, 0.45, 0.3, 0.3, 97.0, v[0], d[0]);
  oscillation(t, 0.30 * kDeg, 0.38, 1.1, 0.3, 83.0, v[1], d[1]);
  oscillation(t, 0.20 * kDeg, 0.33, 2.0, 0.3, 71.0, v[2], d[2]);
  oscillation(t, 0.03 * kDeg, 2.0, 0.7, 0.2, 53.0, v[0], d[0]);
  oscillation(t, 0.02 * kDeg, 2.3, 1.9, 0.2, 61.0, v[1], d[1]);
  oscillation(t, 0.025 * kDeg, 1.7, 2.6, 0.2, 47.0, v[2], d[2]);
  r.q = Eigen::Vector3d(v[0], v[1], v[2]);
  r.qdot = Eigen::Vector3d(d[0], d[1], d[2]);
  return r;
}

Eigen::Vector3d body_rate(const Eigen::Vector3d &q, const Eigen::Vector3d &qd) {
  const double st = std::sin(q[1]), ct = std::cos(q[1]);
  const double sg = std::sin(q[2]), cg = std::cos(q[2]);
  return Eigen::Vector3d(qd[1] * sg + qd[0] * ct * cg, qd[1] * cg - qd[0] * ct * sg,
                         qd[2] + qd[0] * st);
}

Eigen::Vector3d Trajectory::rate(double t) const {
  const AnglesAndRates a = at(t);
  return body_rate(a.q, a.qdot);
}

} // namespace vssim
