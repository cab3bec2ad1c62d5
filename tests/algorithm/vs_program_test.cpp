// vs_program_test.cpp: the VS program as the paper runs it (section 7, Fig. 3): the dispatcher's
// estimation intervals, their counter and the final correction; block 0.3 starting from prior
// calibration values; block 4.3's corrected gyro output against the simulation's truth; and
// the whole program in fixed point (the emitted, checked build), against float.
#include "sim.h"
#include "vs.h"
#include "vs_fixed.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

const vssim::Truth &truth400() {
  static const vssim::Truth t = vssim::make_truth(vssim::Trajectory(400.0));
  return t;
}

// The dispatcher through the float kernels, on a synthetic motion: steps before an interval
// are idle; an interval begins with block 4.0, estimates a cycle every 16 integrated T0 once
// the stencil is full, and ends at its last step with the final correction, which alone moves
// the calibration values; the counter of intervals counts down to 0, and then all is idle.
TEST(Program, DispatcherRunsTheScheduleOfFig3) {
  vs::VsConfig cfg = vssim::config_for(vssim::Case::Arcmin20, true);
  cfg.schedule = vs::VsSchedule{};
  cfg.schedule.count = 2;
  cfg.schedule.start[0] = 10, cfg.schedule.end[0] = 60;   // 50 steps
  cfg.schedule.start[1] = 100, cfg.schedule.end[1] = 140; // 40 steps
  vs::VsState s{};
  vs::VsSplit f{};
  vs::VsOutput out{};
  vs::vs_start_split(s, cfg);
  EXPECT_EQ(s.intervals_left, 2);
  EXPECT_EQ(s.t_start, 10);
  EXPECT_EQ(s.t_end, 60);
  vs::VsInput in{};
  std::vector<int> done(200);
  int cycles_seen[2] = {0, 0};
  vs::VsParams calib_before = s.calib;
  for (int n = 0; n < 200; ++n) {
    // a slow coning motion and gyro increments that disagree with it: the estimates move
    in.psi = 0.02 * std::sin(0.3 * n);
    in.theta = 0.01 * std::cos(0.2 * n);
    in.gamma = 0.005 * n * vs::kT0;
    for (int t = 0; t < vs::kTicksPerT0; ++t)
      for (int k = 0; k < vs::kGyros; ++k)
        in.dgamma[t][k] = 1e-5 * (k + 1) * std::sin(0.01 * (n * vs::kTicksPerT0 + t));
    done[n] = vs::vs_step_split(s, f, in, out);
    if (done[n] == vs::kStepEstimated)
      ++cycles_seen[n < 100 ? 0 : 1];
    if (done[n] != vs::kStepFinal) {
      for (int k = 0; k < vs::kGyros; ++k)
        ASSERT_EQ(s.calib.alpha[k], calib_before.alpha[k]) << "step " << n;
    } else {
      for (int k = 0; k < vs::kGyros; ++k) {
        EXPECT_EQ(s.calib.alpha[k], s.xhat.alpha[k]);
        EXPECT_EQ(s.calib.eps[k], s.xhat.eps[k]);
        EXPECT_EQ(s.calib_axes[k].v[0][1], s.actual[k].v[0][1]);
      }
      EXPECT_NE(s.calib.alpha[0], calib_before.alpha[0]) << "the interval estimated something";
      calib_before = s.calib;
    }
  }
  for (int n = 0; n < 200; ++n) {
    const bool inside = (n >= 10 && n < 60) || (n >= 100 && n < 140);
    if (n == 59 || n == 139)
      EXPECT_EQ(done[n], vs::kStepFinal) << n;
    else if (inside)
      EXPECT_TRUE(done[n] == vs::kStepIntegrated || done[n] == vs::kStepEstimated) << n;
    else
      EXPECT_EQ(done[n], vs::kStepIdle) << n;
  }
  // the stencil fills over kStencil - 1 steps, then every 16 integrated steps are a cycle
  EXPECT_EQ(cycles_seen[0], (50 - (vs::kStencil - 1)) / vs::kT0PerCycle);
  EXPECT_EQ(cycles_seen[1], (40 - (vs::kStencil - 1)) / vs::kT0PerCycle);
  EXPECT_EQ(s.intervals_left, 0);
  EXPECT_EQ(s.next_interval, 2);
  EXPECT_EQ(s.t0, 200);
  EXPECT_EQ(s.estimating, 0);
}

// Block 0.3 takes the calibration values known before the flight: with a prior of tens of
// arc minutes (and a scale and bias prior) the truth is the prior plus the in-run change, and
// the estimation, starting from the prior, gets as close as it does from a zero prior; told
// nothing of the prior (0), the same flights end far worse in alpha and beta.
TEST(Program, EstimationStartsFromThePriorCalibrationValues) {
  vssim::SimOptions o;
  o.error_case = vssim::Case::Arcmin20;
  o.runs = 10;
  o.progress = false;
  o.duration_s = 400.0;
  const vssim::MonteCarloResult zero = vssim::monte_carlo(truth400(), o);
  vs::VsParams prior{};
  for (int k = 0; k < vs::kGyros; ++k) {
    prior.alpha[k] = (40.0 - 25.0 * k) * vs::kArcmin;
    prior.beta[k] = (-30.0 + 20.0 * k) * vs::kArcmin;
    prior.delta[k] = (k % 2 ? 1.0 : -1.0) * 2e-4;
    prior.eps[k] = (k - 1.5) * 0.01 * vs::kArcsec;
  }
  o.prior = prior;
  const vssim::MonteCarloResult with = vssim::monte_carlo(truth400(), o);
  // measured: within 1.5 % of the zero prior's in every group
  EXPECT_LT(with.stat.alpha_arcsec, 1.1 * zero.stat.alpha_arcsec);
  EXPECT_LT(with.stat.beta_arcsec, 1.1 * zero.stat.beta_arcsec);
  EXPECT_LT(with.stat.delta_percent, 1.1 * zero.stat.delta_percent);
  EXPECT_LT(with.stat.eps_arcsec_per_s, 1.1 * zero.stat.eps_arcsec_per_s);
  EXPECT_GT(with.runs[0].truth.alpha[0], 30.0 * vs::kArcmin); // the truth includes the prior

  // The same truths with the prior withheld: the filter's prior sigma (20'/3) is far too small
  // for a 40' start, so the first linearisations lock in errors (measured: alpha 23 times).
  struct WithheldPrior : vssim::Impl {
    std::unique_ptr<vssim::Impl> inner = vssim::make_compiled(vssim::Estimator::Split);
    void start(const vs::VsConfig &c) override {
      vs::VsConfig z = c;
      z.prior = vs::VsParams{};
      inner->start(z);
    }
    int step(const vs::VsInput &in) override { return inner->step(in); }
    vs::VsParams estimate() const override { return inner->estimate(); }
    vs::VsParams calibration() const override { return inner->calibration(); }
    void output(vs::VsOutput &out) const override { inner->output(out); }
    double sigma_ratio(int i) const override { return inner->sigma_ratio(i); }
    int cycles() const override { return inner->cycles(); }
  };
  const vssim::MonteCarloResult withheld =
      vssim::monte_carlo(truth400(), o, [](const vssim::SimOptions &) { return std::make_unique<WithheldPrior>(); });
  EXPECT_GT(withheld.stat.alpha_arcsec, 10.0 * with.stat.alpha_arcsec);
}

// Records each step's input and corrected output, forwarding to an implementation.
struct Tap : vssim::Impl {
  explicit Tap(std::unique_ptr<vssim::Impl> i) : inner(std::move(i)) {}
  std::unique_ptr<vssim::Impl> inner;
  std::vector<vs::VsInput> in;
  std::vector<vs::VsOutput> out;
  std::vector<vs::VsParams> calib; // the calibration values after each step
  std::vector<int> done;
  void start(const vs::VsConfig &c) override { inner->start(c); }
  int step(const vs::VsInput &i) override {
    const int d = inner->step(i);
    vs::VsOutput o;
    inner->output(o);
    in.push_back(i);
    out.push_back(o);
    calib.push_back(inner->calibration());
    done.push_back(d);
    return d;
  }
  vs::VsParams estimate() const override { return inner->estimate(); }
  vs::VsParams calibration() const override { return inner->calibration(); }
  void output(vs::VsOutput &o) const override { inner->output(o); }
  double sigma_ratio(int i) const override { return inner->sigma_ratio(i); }
  int cycles() const override { return inner->cycles(); }
};

// Block 4.3's output after an estimation interval: each gyro's increments corrected by eq. 2
// with the final estimates. Over the 100 s after the interval [0, 300 s), the accumulated
// error against the true increment about the gyro's true axis is a small fraction of the raw
// output's (which misses the scale factor and bias), and the calibrated axes are within 0.1"
// of the true ones (the nominal ones are tens of arc minutes off).
TEST(Program, CorrectedGyroOutputMatchesTheTruth) {
  vssim::SimOptions o;
  o.error_case = vssim::Case::Arcmin20;
  o.duration_s = 400.0;
  o.intervals = {{0.0, 300.0}};
  Tap tap(vssim::make_compiled(vssim::Estimator::Split));
  const vssim::RunResult r = vssim::run_one(truth400(), o, 3, tap);
  const int first_after = static_cast<int>(std::lround(300.0 / vs::kT0));
  ASSERT_EQ(tap.done[first_after - 1], vs::kStepFinal);
  ASSERT_EQ(tap.done[first_after], vs::kStepIdle);
  for (int k = 0; k < vs::kGyros; ++k) {
    const Eigen::Vector3d e = vssim::actual_matrix(k, r.truth.alpha[k], r.truth.beta[k]).col(0);
    double raw = 0.0, corrected = 0.0;
    for (size_t n = first_after; n < tap.in.size(); ++n)
      for (int t = 0; t < vs::kTicksPerT0; ++t) {
        const double truth_inc = e.dot(truth400().tick_angle[(n - 1) * vs::kTicksPerT0 + t]);
        raw += tap.in[n].dgamma[t][k] - truth_inc;
        corrected += tap.out[n].dgamma[t][k] - truth_inc;
      }
    EXPECT_GT(std::fabs(raw), 1e-6) << k; // the raw output really is off (bias 100 s, scale)
    EXPECT_LT(std::fabs(corrected), 1e-3 * std::fabs(raw)) << k;
    const Eigen::Vector3d ec = vssim::actual_matrix(k, r.estimate.alpha[k], r.estimate.beta[k]).col(0);
    EXPECT_LT(std::acos(std::fmin(ec.dot(e), 1.0)) / vs::kArcsec, 0.1) << k;
  }
}

// The whole program in fixed point: two estimation intervals, every block emitted by fxscale
// and run in the checked build: no overflow, no violated fx::range; the dispatcher does what
// float's does at every step; the calibration values close to float's; and the corrected
// output is eq. 2 with the fixed-point calibration values to 1e-11 rad (the output's price is
// 2^-40, 9.1e-13 rad), so it differs from float's only by what the estimates differ. The
// block-by-block form of the dispatcher (bench/vs_table3_main.cpp's hook) gives the same bits
// as vs_step_split.
TEST(Program, FixedPointRunsTheWholeProgram) {
  vssim::SimOptions o;
  o.error_case = vssim::Case::Arcmin20;
  o.noise = true;
  o.duration_s = 400.0;
  o.intervals = {{0.0, 200.0}, {200.0, 400.0}};
  vsfixed::reset_counters();
  Tap flt(vssim::make_compiled(vssim::Estimator::Split));
  Tap fix(vsfixed::make_fixed());
  Tap blk(vsfixed::make_fixed_by_block([](const char *, bool) {}));
  const vssim::RunResult rf = vssim::run_one(truth400(), o, 0, flt);
  const vssim::RunResult rx = vssim::run_one(truth400(), o, 0, fix);
  const vssim::RunResult rb = vssim::run_one(truth400(), o, 0, blk);
  EXPECT_EQ(vsfixed::overflows(), 0) << vsfixed::first_overflow_site();
  EXPECT_EQ(vsfixed::assumption_violations(), 0) << vsfixed::first_violation_site();
  int finals = 0;
  for (size_t n = 0; n < fix.done.size(); ++n) {
    ASSERT_EQ(fix.done[n], flt.done[n]) << n;
    finals += fix.done[n] == vs::kStepFinal;
    for (int t = 0; t < vs::kTicksPerT0; ++t)
      for (int k = 0; k < vs::kGyros; ++k) {
        const vs::VsParams &c = fix.calib[n], &cf = flt.calib[n];
        const double in = fix.in[n].dgamma[t][k]; // whole gyro pulses: exact at the input's price
        ASSERT_NEAR(fix.out[n].dgamma[t][k], in + c.delta[k] * in + c.eps[k] * vs::kDt, 1e-11) << n;
        const double apart = std::fabs(c.delta[k] - cf.delta[k]) * std::fabs(in) +
                             std::fabs(c.eps[k] - cf.eps[k]) * vs::kDt + 1e-11;
        ASSERT_NEAR(fix.out[n].dgamma[t][k], flt.out[n].dgamma[t][k], apart) << n;
        ASSERT_EQ(blk.out[n].dgamma[t][k], fix.out[n].dgamma[t][k]) << n;
      }
  }
  EXPECT_EQ(finals, 2);
  // The same flight's estimates differ by rounding that the filter carries along: within a part
  // of float's own final sigma, 0.3 (measured on this flight: at most 0.12 sigma in any group).
  for (int k = 0; k < vs::kGyros; ++k) {
    EXPECT_NEAR(rx.estimate.alpha[k], rf.estimate.alpha[k], 0.3 * rf.sigma[k]) << k;
    EXPECT_NEAR(rx.estimate.beta[k], rf.estimate.beta[k], 0.3 * rf.sigma[4 + k]) << k;
    EXPECT_NEAR(rx.estimate.delta[k], rf.estimate.delta[k], 0.3 * rf.sigma[8 + k]) << k;
    EXPECT_NEAR(rx.estimate.eps[k], rf.estimate.eps[k], 0.3 * rf.sigma[12 + k]) << k;
    EXPECT_EQ(rb.estimate.alpha[k], rx.estimate.alpha[k]) << k;
    EXPECT_EQ(rb.estimate.eps[k], rx.estimate.eps[k]) << k;
  }
}

} // namespace
