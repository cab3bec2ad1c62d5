// sim.h: the truth simulation and Monte Carlo of the VS algorithm (vs-algorithm.md sec. 8).
//
// In: a case (error magnitudes), a noise mode, an estimator, a number of runs and a seed.
// Out: per run the drawn errors, the final estimates and the observability of each
// parameter; over the runs the paper's Table 2 statistic. Runs are independent and
// seeded from (seed, run index) only, so results do not depend on the thread count.
// Not read by fxscale: this side may use Eigen, the heap and the standard library.
#ifndef VS_SIM_SIM_H
#define VS_SIM_SIM_H

#include "trajectory.h"
#include "vs.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace vssim {

enum class Case { Zero, Arcmin20, Arcmin60 };
enum class Estimator { Dense, Split };

const char *case_name(Case c);
const char *estimator_name(Estimator e);

struct SimOptions {
  Case error_case = Case::Arcmin20;
  bool noise = false;        // ARW, gyro and GSP quantisation (the realistic mode)
  bool gsp_exact = false;    // with noise: keep the GSP angles unquantised (error budget)
  // With noise: each run draws the zero phase of the GSP angle encoders and of the gyros'
  // pulse counters (uniform over one LSB), as a real unit is switched on at an arbitrary
  // angle; off: every run quantises the same trajectory on the same grid, so the
  // quantisation error is one realisation shared by all runs (a mean error, not noise).
  bool random_phase = true;
  Estimator estimator = Estimator::Split;
  int runs = 100;
  std::uint64_t seed = 1;
  double duration_s = 600.0;
  int threads = 0; // 0: all hardware threads
  bool progress = true;
  double meas_sigma = 0.0; // 0: the default of config_for()
  // The dispatcher's estimation intervals [start, end), in seconds of flight, in order; empty:
  // one interval, the whole flight (the final correction at its last step).
  std::vector<std::pair<double, double>> intervals;
  // The calibration values known before the flight (block 0.3's input). A run's truth is
  // these plus its drawn in-run change; the estimation starts from them.
  vs::VsParams prior{};
};

// Sensor noise of the realistic mode (vs-algorithm.md section 8).
constexpr double kArwRadPerSqrtS = 0.005 * (M_PI / 180.0) / 60.0; // 0.005 deg/sqrt(h)

// What every run shares: the motion. tick_angle[i] = ∫ω dt over gyro tick i (case axes,
// 4-point Gauss-Legendre on each 4 ms tick of the analytic rate); gsp[j] = q(j T0).
struct Truth {
  std::vector<Eigen::Vector3d> tick_angle;
  std::vector<Eigen::Vector3d> gsp;
  int intervals() const { return static_cast<int>(gsp.size()) - 1; }
};
Truth make_truth(const Trajectory &traj);

// Prior sigmas and measurement sigma of a case and noise mode (block 4.0 input).
// Sigma of one cycle's residual with the default sensors (sim_truth.cpp: the model).
double noisy_meas_sigma();
// The unit is the nominal one (vs-algorithm.md section 2), the prior calibration values 0, and
// the schedule one interval from switch-on to the end of the clock.
vs::VsConfig config_for(Case c, bool noise);
// The unit's geometry of spec section 2: half angle arccos(1/sqrt 3), azimuths 45 + 90 (k - 1) deg.
vs::VsUnit nominal_unit();
// The schedule of SimOptions::intervals for a flight of `steps` dispatcher steps (one per T0,
// the first at t = 0): an interval [a, b) s runs the steps n with a <= n T0 < b. Throws
// std::invalid_argument, saying which, for intervals out of order, empty, beyond the flight or
// more than vs::kMaxEstIntervals.
vs::VsSchedule schedule_for(const std::vector<std::pair<double, double>> &intervals, int steps);

// Draw the 16 errors of one run: zero-mean normal, 3 sigma as in the paper, truncated at
// 5 sigma (so that the annotated bounds of vs.h hold).
vs::VsParams draw_errors(Case c, std::mt19937_64 &rng);

// The simulation's own model of the actual unit, written independently of the algorithm's
// closed form: O'_k = O_k M_y(alpha) M_z(beta) as matrices (spec section 3, eq. 1).
Eigen::Matrix3d nominal_matrix(int k);
Eigen::Matrix3d actual_matrix(int k, double alpha, double beta);
// The distortion, inverse of eq. 2: what gyro k outputs for a true axis increment.
double distort(double true_increment, double delta, double eps, double dt);

// An implementation of the VS algorithm the simulation drives, as the on-board dispatcher
// sees it: the compiled float code (make_compiled), or another execution of the same
// source (fxscale's interpreter of its IR, in float or fixed point; bench/).
class Impl {
public:
  virtual ~Impl() = default;
  virtual void start(const vs::VsConfig &cfg) = 0;
  // One dispatcher step; returns what it did (vs::kStepIdle .. vs::kStepFinal).
  virtual int step(const vs::VsInput &in) = 0;
  // The current estimates (VsState::xhat), and the calibration values the output is
  // corrected with (VsState::calib: the prior, then each interval's final estimates).
  virtual vs::VsParams estimate() const = 0;
  virtual vs::VsParams calibration() const = 0;
  // The last step's corrected gyro increments (block 4.3's output).
  virtual void output(vs::VsOutput &out) const = 0;
  virtual double sigma_ratio(int i) const = 0; // final sigma / prior sigma, paper order
  virtual int cycles() const = 0;
};
std::unique_ptr<Impl> make_compiled(Estimator e);
// Makes one Impl per run (called from the Monte Carlo's worker threads).
using ImplFactory = std::function<std::unique_ptr<Impl>(const SimOptions &)>;

struct RunResult {
  vs::VsParams truth;
  vs::VsParams estimate;
  double sigma_ratio[vs::kParams]; // final sigma / prior sigma, paper state order
  double sigma[vs::kParams];       // the filter's own final sigma (rad, 1, rad/s), same order
  int cycles = 0;
};
RunResult run_one(const Truth &truth, const SimOptions &opt, int run_index);
RunResult run_one(const Truth &truth, const SimOptions &opt, int run_index, Impl &impl);

// The paper's statistic per group: max_k 3 sqrt(m^2 + s^2) of (x_k - x̂_k) over the runs,
// in report units (arcsec, arcsec, percent, arcsec/s).
struct GroupStat {
  double alpha_arcsec, beta_arcsec, delta_percent, eps_arcsec_per_s;
};
// Per group, the gyro that sets the statistic: its mean error m and standard deviation σ
// over the runs (report units), and the filter's consistency over all runs and gyros: the
// mean normalised estimation error squared, (x − x̂)² / σ̂², whose expected value is 1 for a
// filter that knows its accuracy (NEES; above 1: it is overconfident).
struct GroupDetail {
  double m[4], s[4], nees[4];
};
GroupDetail group_detail(const std::vector<RunResult> &runs);

struct MonteCarloResult {
  std::vector<RunResult> runs;
  GroupStat stat;
  GroupDetail detail;
  double sigma_ratio_mean[vs::kParams];
  double wall_s = 0.0;
};
MonteCarloResult monte_carlo(const Truth &truth, const SimOptions &opt,
                             const ImplFactory &factory = ImplFactory());
GroupStat group_stat(const std::vector<RunResult> &runs);

std::string to_json(const SimOptions &opt, const MonteCarloResult &r);

} // namespace vssim

#endif
