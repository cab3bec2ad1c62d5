// sim_truth.cpp: the motion, the actual gyro unit, the error draws and their distortion.
#include "sim.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vssim {

const char *case_name(Case c) {
  switch (c) {
  case Case::Zero: return "zero";
  case Case::Arcmin20: return "20arcmin";
  case Case::Arcmin60: return "60arcmin";
  }
  return "?";
}

const char *estimator_name(Estimator e) { return e == Estimator::Dense ? "dense" : "split"; }

Truth make_truth(const Trajectory &traj) {
  // 4-point Gauss-Legendre on [-1, 1]: exact for degree 7; a 4 ms tick spans at most
  // 2 pi * 2.3 Hz * 4 ms = 0.06 rad of the fastest oscillation, so the rule's error is
  // far below double rounding.
  static const double x[4] = {-0.86113631159405258, -0.33998104358485626,
                              0.33998104358485626, 0.86113631159405258};
  static const double w[4] = {0.34785484513745386, 0.65214515486254614,
                              0.65214515486254614, 0.34785484513745386};
  Truth t;
  const int n_int = static_cast<int>(std::llround(traj.duration() / vs::kT0));
  const int n_ticks = n_int * vs::kTicksPerT0;
  t.tick_angle.resize(n_ticks);
  for (int i = 0; i < n_ticks; ++i) {
    const double mid = (i + 0.5) * vs::kDt, half = 0.5 * vs::kDt;
    Eigen::Vector3d acc = Eigen::Vector3d::Zero();
    for (int g = 0; g < 4; ++g)
      acc += w[g] * traj.rate(mid + half * x[g]);
    t.tick_angle[i] = half * acc;
  }
  t.gsp.resize(n_int + 1);
  for (int j = 0; j <= n_int; ++j)
    t.gsp[j] = traj.at(j * vs::kT0).q;
  return t;
}

double noisy_meas_sigma() {
  // The residual of one cycle is taken over its tapered window (vs_config.h kRamp): interval
  // p counts with weight w_p into its cycle and 1 - w_p into the next. Its noise:
  // - ARW: white per tick, so Σ_p (w_p² + (1 - w_p)²) T0 · ARW² over the window's intervals;
  // - GSP angle quantisation (uniform, LSB²/12 per angle, independent from sample to sample):
  //   a sample enters the window's path integral with the difference of the weights of the
  //   intervals on its two sides, 1/kRamp on each ramp, so 2 kRamp (1/kRamp)² LSB²/12 |G|²,
  //   G = A(q)ᵀ e_k the gyro's sensitivity to the three angles. The four axes form a tight
  //   frame (Σ_k (e_k·a)² = 4/3 |a|² for every a) and A's columns are unit vectors, so |G|²
  //   is 1 on average over the gyros; that average is what is used.
  // Gyro pulse quantisation (0.05", the residual carried) enters the same way, 1/400 of the
  // GSP's: left out.
  double w2 = 0.0;
  for (int p = 0; p < vs::kT0PerCycle; ++p)
    w2 += vs::cycle_weight(p) * vs::cycle_weight(p) + (1.0 - vs::cycle_weight(p)) * (1.0 - vs::cycle_weight(p));
  const double arw = w2 * vs::kT0 * kArwRadPerSqrtS * kArwRadPerSqrtS;
  static_assert(vs::kRamp > 0, "the model is of a tapered window");
  const double quant = 2.0 / vs::kRamp * vs::kGspLsb * vs::kGspLsb / 12.0;
  return std::sqrt(arw + quant);
}

vs::VsConfig config_for(Case c, bool noise) {
  vs::VsConfig cfg;
  // The zero case keeps the 20' prior: the filter runs, the truth is zero (method error).
  cfg.sig_misalign = (c == Case::Arcmin60 ? 60.0 : 20.0) * vs::kArcmin / 3.0;
  cfg.sig_scale = 0.01e-2 / 3.0;
  cfg.sig_bias = 0.01 * vs::kArcsec / 3.0;
  // Residual sigma per cycle. Noise-free: a small value for conditioning, above the
  // method error of the path rule (algorithm/README.md). With noise: the model of
  // noisy_meas_sigma() (1.36e-6 rad with kRamp = 12).
  cfg.meas_sigma = noise ? noisy_meas_sigma() : 1e-9;
  cfg.unit = nominal_unit();
  cfg.prior = vs::VsParams{};
  cfg.schedule = vs::VsSchedule{};
  cfg.schedule.count = 1;
  cfg.schedule.start[0] = 0;
  cfg.schedule.end[0] = vs::kMaxT0Count;
  return cfg;
}

vs::VsUnit nominal_unit() {
  vs::VsUnit u;
  u.cone = std::acos(1.0 / std::sqrt(3.0));
  for (int k = 0; k < vs::kGyros; ++k)
    u.azimuth[k] = (45.0 + 90.0 * k) * vs::kDeg;
  return u;
}

vs::VsSchedule schedule_for(const std::vector<std::pair<double, double>> &intervals, int steps) {
  vs::VsSchedule s{};
  if (intervals.empty()) {
    s.count = 1;
    s.end[0] = steps;
    return s;
  }
  if (intervals.size() > static_cast<size_t>(vs::kMaxEstIntervals))
    throw std::invalid_argument("at most " + std::to_string(vs::kMaxEstIntervals) + " estimation intervals");
  const double flight = (steps - 1) * vs::kT0;
  double prev_end = 0.0;
  for (size_t i = 0; i < intervals.size(); ++i) {
    const auto [a, b] = intervals[i];
    const std::string name = "estimation interval " + std::to_string(i + 1);
    if (!(a >= prev_end))
      throw std::invalid_argument(name + " starts before the previous one ends, or before 0");
    if (!(b > a))
      throw std::invalid_argument(name + " is empty");
    if (b > flight + vs::kT0 + 1e-9)
      throw std::invalid_argument(name + " ends after the flight");
    prev_end = b;
    // the steps n with a <= n T0 < b (a step's GSP sample is taken at n T0)
    s.start[i] = static_cast<int>(std::ceil(a / vs::kT0 - 1e-9));
    s.end[i] = static_cast<int>(std::ceil(b / vs::kT0 - 1e-9));
  }
  s.count = static_cast<int>(intervals.size());
  return s;
}

vs::VsParams draw_errors(Case c, std::mt19937_64 &rng) {
  std::normal_distribution<double> n01(0.0, 1.0);
  auto draw = [&](double three_sigma) {
    double z;
    do
      z = n01(rng);
    while (std::fabs(z) > 5.0);
    return z * three_sigma / 3.0;
  };
  const double ab3 = c == Case::Arcmin60 ? 60.0 * vs::kArcmin : 20.0 * vs::kArcmin;
  vs::VsParams p;
  for (int k = 0; k < vs::kGyros; ++k) {
    p.alpha[k] = draw(ab3);
    p.beta[k] = draw(ab3);
    p.delta[k] = draw(0.01e-2);
    p.eps[k] = draw(0.01 * vs::kArcsec); // 0.01 arcmin/min = 0.01 arcsec/s
    if (c == Case::Zero)
      p.alpha[k] = p.beta[k] = p.delta[k] = p.eps[k] = 0.0;
  }
  return p;
}

Eigen::Matrix3d nominal_matrix(int k) {
  const double c = 1.0 / std::sqrt(3.0), s = std::sqrt(2.0 / 3.0);
  const double phi = (45.0 + 90.0 * k) * M_PI / 180.0;
  Eigen::Matrix3d o;
  o.col(0) << c, s * std::cos(phi), s * std::sin(phi);
  o.col(1) << 0.0, -std::sin(phi), std::cos(phi);
  o.col(2) << s, -c * std::cos(phi), -c * std::sin(phi);
  return o;
}

Eigen::Matrix3d actual_matrix(int k, double alpha, double beta) {
  Eigen::Matrix3d my, mz;
  my << std::cos(alpha), 0, std::sin(alpha), 0, 1, 0, -std::sin(alpha), 0, std::cos(alpha);
  mz << std::cos(beta), -std::sin(beta), 0, std::sin(beta), std::cos(beta), 0, 0, 0, 1;
  return nominal_matrix(k) * my * mz;
}

double distort(double true_increment, double delta, double eps, double dt) {
  return (true_increment - eps * dt) / (1.0 + delta);
}

} // namespace vssim
