// vs.h: the vector-matching (VS) calibration of 4 redundant gyros, as annotated float C++.
//
// This is the input fxscale reads (the subset: scalars, fixed-size arrays, structs and
// references to them, constant-trip loops, if/else, non-recursive calls, sin/cos/sqrt).
// The method is ../../shared/design/vs-algorithm.md sections 3 to 7; block numbers are the
// paper's (Fig. 3, 4): 0.1 orientation matrices, 0.3 initial error-model values, 4.0 prior,
// 4.1 influence functions (per T0), 4.2 estimation and 4.3 correction (per cycle T).
//
// Two estimators share one interface (vs_start_*, vs_step_*, the same VsState):
//   dense: the paper's 16-state Kalman filter in covariance form, raw units;
//   split: four 4-state filters with scalar measurements, state normalised by its prior
//          sigma and measurement whitened by its sigma, Potter square-root form
//          (P = S S^T). Because H is block-diagonal by gyro and P0, R are diagonal the two
//          are mathematically identical; the split form keeps every value near unit size,
//          which is what a 32-bit fixed-point version needs (spec section 9).
// Both use the feedback form (estimate of x - x̂ restarts at 0 each cycle) and update once
// per cycle, as the paper does (an EKF step linearised at the current estimate; three
// re-linearisations, measured, changed no Table 2 cell past the paper's and cost 3.4x the
// machine time: algorithm/README.md).
//
// Every FX_RANGE on an input or on loop-carried state has its justification next to it;
// the numbers are in vs_config.h.
#ifndef VS_H
#define VS_H

#include "fx/annotate.h"
#include "vs_config.h"

#include <cmath>

namespace vs {


// Largest prior standard deviation of each group (the 60' case), for the range of P.
constexpr double kMaxSigMisalign = 60.0 * kArcmin / 3.0;
constexpr double kMaxVar = kMaxSigMisalign * kMaxSigMisalign * kMargin;

// The 16 error parameters (or a correction of them), by group. Bounds: 2x the 5-sigma
// truncation of the draws of the widest case (vs_config.h); a correction is the
// difference of two estimates that each stay inside half of it in any non-diverged run.
struct VsParams {
  double alpha[kGyros] FX_RANGE(-kMaxMisalign, kMaxMisalign);
  double beta[kGyros] FX_RANGE(-kMaxMisalign, kMaxMisalign);
  double delta[kGyros] FX_RANGE(-kMaxScale, kMaxScale);
  double eps[kGyros] FX_RANGE(-kMaxBias, kMaxBias);
};

// The gyro unit's geometry (block 0.1's input, spec section 2): the four sensitive axes lie on a
// cone about the case's X axis; gyro k's axis has the cone's half angle and azimuth phi_k.
// Another unit is other numbers here, not other code.
struct VsUnit {
  double cone FX_RANGE(0.0, 0.5 * kPi);                // half angle (arccos(1/sqrt 3) nominal)
  double azimuth[kGyros] FX_RANGE(-2.0 * kPi, 2.0 * kPi); // phi_k (45 + 90 (k - 1) deg nominal)
};

// When to estimate (the dispatcher, paper Fig. 3): up to kMaxEstIntervals intervals
// [start, end) in T0 steps since switch-on (step n takes the GSP sample of time n T0). Each
// interval restarts the estimation (block 4.0) from the calibration values and ends with the
// final correction, which makes its estimates the calibration values the gyro output is
// corrected with (block 4.3). Intervals are taken in order; one that starts before the
// previous one ended starts at the step after it.
struct VsSchedule {
  int count FX_RANGE(0, kMaxEstIntervals); // maxAn: how many intervals
  int start[kMaxEstIntervals] FX_RANGE(0, kMaxT0Count);
  int end[kMaxEstIntervals] FX_RANGE(0, kMaxT0Count);
};

// Tuning of one run: prior sigmas (block 4.0) and the measurement noise sigma (R = ms^2).
// The ranges are the envelope the fixed-point build supports: the paper's values with
// room either way. The noise-free simulation's meas_sigma (1e-9, conditioning only) is
// outside it on purpose: a 32-bit target runs the filter with its real noise model
// (algorithm/README.md, "Fixed point").
// The measurement sigma the fixed-point build supports (VsConfig::meas_sigma's range).
constexpr double kMinMeasSigma = 1e-6, kMaxMeasSigma = 1e-4;
struct VsConfig {
  // Prior sigma of alpha_k, beta_k: 20'/3 or 60'/3 (the two paper cases).
  double sig_misalign FX_RANGE(1.0 * kArcmin, kMaxSigMisalign);
  // Prior sigma of delta_k: at most 0.01 %/3 (paper). The estimates' bounds (VsParams)
  // are kMaxNormErr times these maxima, so the two must change together.
  double sig_scale FX_RANGE(1e-6, 0.01e-2 / 3.0);
  // Prior sigma of eps_k: at most 0.01 arcsec/s / 3 (paper).
  double sig_bias FX_RANGE(1e-9, 0.01 * kArcsec / 3.0);
  // Sigma of one cycle's residual z_k (rad): ARW and quantisation (1.36e-6 with the
  // default sensors; algorithm/README.md).
  double meas_sigma FX_RANGE(kMinMeasSigma, kMaxMeasSigma);
  VsUnit unit;         // block 0.1
  VsParams prior;      // block 0.3: the calibration values known before the flight
  VsSchedule schedule; // the dispatcher's estimation intervals
};

// What arrives every T0 = 0.06 s: 15 gyro increments per gyro, then the GSP angles
// sampled at the end of the interval.
struct VsInput {
  // Increment of the integral of the rate on each sensitive axis over one 4 ms tick,
  // in gyro pulses of kGyroLsb; bounded by the gyro's measuring range (vs_config.h).
  double dgamma[kTicksPerT0][kGyros] FX_PRICE(kGyroLsb) FX_RANGE(-kMaxInc, kMaxInc);
  // GSP gimbal angles (outer psi about X, middle theta about Y, inner gamma about Z), in
  // encoder counts of kGspLsb; ranges: the gimbals' travel used by the ascent.
  double psi FX_PRICE(kGspLsb) FX_RANGE(-kMaxOuter, kMaxOuter);
  double theta FX_PRICE(kGspLsb) FX_RANGE(-kMaxMiddle, kMaxMiddle);
  double gamma FX_PRICE(kGspLsb) FX_RANGE(-kMaxInner, kMaxInner);
};

// Three unit vectors: the columns of an orientation matrix, v[0] = OX (sensitive axis),
// v[1] = OY, v[2] = OZ, each in case (K) axes. Unit vectors: every component in [-1, 1].
struct VsAxes {
  double v[3][3] FX_RANGE(-1.0, 1.0);
};

struct VsState {
  VsAxes nominal[kGyros]; // O_k (block 0.1)
  VsAxes actual[kGyros];  // O'_k(x̂): e, ey, ez with the current estimates (block 4.3)
  VsParams xhat;          // current estimates of the 16 parameters
  // The calibration values the gyro output is corrected with: the prior (block 0.3), then
  // each estimation interval's final estimates (its final correction); and their axes O'_k.
  VsParams calib;
  VsAxes calib_axes[kGyros];
  // The dispatcher (paper Fig. 3): the schedule, the estimation intervals left (the counter
  // maxAn), the next interval's index and bounds, whether one is running, and the clock.
  VsSchedule schedule;
  int intervals_left FX_RANGE(0, kMaxEstIntervals);
  int next_interval FX_RANGE(0, kMaxEstIntervals);
  int t_start FX_RANGE(0, kMaxT0Count);
  int t_end FX_RANGE(0, kMaxT0Count);
  int estimating FX_RANGE(0, 1);
  int t0 FX_RANGE(0, kMaxT0Count); // T0 steps since switch-on, saturating
  // Prior sigma per group (alpha, beta, delta, eps) and 1 / meas_sigma (block 0.3).
  double sig0[4] FX_RANGE(1e-9, kMaxSigMisalign);
  // 1 / meas_sigma and meas_sigma^2 over VsConfig's range; the bounds are widened by
  // 1e-9 because 1 / double(1e-12) is above 1e12 by a few ulps in exact arithmetic.
  double inv_meas_sigma FX_RANGE(1e4 / kMargin, 1e6 * kMargin);
  double meas_var FX_RANGE(1e-12 / kMargin, 1e-8 * kMargin);
  // The last kStencil GSP samples, oldest first: [sample][psi, theta, gamma].
  double q_hist[kStencil][3] FX_RANGE(-kPi, kPi);
  // Gyro sums of the last kDelay T0 intervals, waiting for their path integral.
  double sig_delay[kDelay][kGyros] FX_RANGE(-kMaxT0Angle, kMaxT0Angle);
  // Over the current cycle's window: W = ∫ω dt in case axes (GSP), Sig_k = ΣΔΓ_k (gyros),
  // each GSP interval weighted by kCycleWeight; Wn, Sign: the next cycle's, which its
  // window's rising ramp (the current cycle's last kRamp intervals) has collected so far.
  // Weights are in [0, 1], so a window integrates at most what a cycle can.
  double W[3] FX_RANGE(-kMaxCycleAngle, kMaxCycleAngle);
  double Sig[kGyros] FX_RANGE(-kMaxCycleAngle, kMaxCycleAngle);
  double Wn[3] FX_RANGE(-kMaxCycleAngle, kMaxCycleAngle);
  double Sign[kGyros] FX_RANGE(-kMaxCycleAngle, kMaxCycleAngle);
  int n_samples FX_RANGE(0, kStencil);     // GSP samples seen this interval, saturating (warm-up)
  int n_intervals FX_RANGE(0, kT0PerCycle); // GSP intervals integrated this cycle
  int n_cycles FX_RANGE(0, kMaxCycles);     // estimation cycles done this interval, saturating
};

// What the program delivers every T0 (block 4.3's output): the 15 gyro increments corrected
// with the calibration values by eq. 2, (1 + delta_k) dGamma_k + eps_k dt, the increment of
// the angle about gyro k's actual axis calib_axes[k].v[0]. Turning four skewed increments into
// the case's rotation is the navigation's (it also does fault detection on them), not VS's.
struct VsOutput {
  double dgamma[kTicksPerT0][kGyros] FX_RANGE(-kMaxCorrectedInc * kMargin, kMaxCorrectedInc * kMargin);
};

// The paper's 16-state filter: covariance of x - x̂ in raw units, state order
// (alpha_1..4, beta_1..4, delta_1..4, eps_1..4). |P_ij| <= sqrt(P_ii P_jj) <= the largest
// prior variance, because without process noise the covariance only decreases.
struct VsDense {
  double P[kParams][kParams] FX_WIDE FX_RANGE(-kMaxVar, kMaxVar);
};

// The largest residual of one cycle (vs_split.cpp, block 4.2).
constexpr double kMaxResidual =
    2.0 * kMaxMisalign * kMaxCycleAngle + kMaxScale * kMaxCycleAngle + kMaxBias * kTcycle + 1e-4;

// A floor for sqrt(a) in Potter's g / a = 1 / (1 + sqrt a) (vs_split.cpp): 2^-29, far
// below the proven minimum of sqrt a; it keeps the denominator visibly above 1 for EVA.
constexpr double kSqrtFloor = 1.0 / (1 << 29);

// A bound of Potter's rank-one correction g (S phi)_i phi_j of an entry of S (vs_split.cpp):
// below 1 - 5.9e-5 (proven bounds of g / a and |K phi| < 1); 1 - 2^-20 leaves the fixed-
// point rounding room and keeps S minus it inside the word at S's price.
constexpr double kPotterBound = 1.0 - 1.0 / (1 << 20);

// The normalised error estimate (x - x̂) / sig0 of the split filter: the draws are
// truncated at 5 sigma; the estimate saturates at twice that.
constexpr double kMaxNormErr = 10.0;

// Four 4-state filters. S[k] is the square-root factor of the covariance of gyro k's
// parameters normalised by their prior sigmas: P_k = diag(sig0) S S^T diag(sig0). It
// starts at I and S S^T only decreases, so every row has norm <= 1.
struct VsSplit {
  double S[kGyros][4][4] FX_RANGE(-1.0, 1.0);
};

// ---- Blocks (each an entry point for fxscale) ----
FX_KERNEL void block01_orientation(VsState &s, const VsConfig &cfg);
FX_KERNEL void block03_initial(VsState &s, const VsConfig &cfg);
FX_KERNEL void block40_prior_dense(VsDense &f, const VsState &s);
FX_KERNEL void block40_prior_split(VsSplit &f);
FX_KERNEL void block41_influence(VsState &s, const VsInput &in);
FX_KERNEL void block42_estimate_dense(const VsState &s, VsDense &f, VsParams &dx);
FX_KERNEL void block42_estimate_split(const VsState &s, VsSplit &f, VsParams &dx);
FX_KERNEL void block43_correct(VsState &s, const VsParams &dx);
FX_KERNEL void block43_final(VsState &s);
FX_KERNEL void block43_output(const VsState &s, const VsInput &in, VsOutput &out);

// ---- Dispatcher (paper Fig. 3, 4) ----
// Start: blocks 0.1 and 0.3 (which forms the counter of estimation intervals and the first
// interval). Step, once per T0: when an interval begins, the state's restart and block 4.0;
// inside it, block 4.1, and
// when a cycle of 16 intervals is complete, blocks 4.2 and 4.3; at its last step the final
// correction, which forms the next interval; and every step, the corrected gyro output.
// Returns what the step did: kStepIdle, kStepIntegrated, kStepEstimated or kStepFinal.
constexpr int kStepIdle = 0;       // outside the estimation intervals
constexpr int kStepIntegrated = 1; // block 4.1 only
constexpr int kStepEstimated = 2;  // a cycle was estimated (blocks 4.2, 4.3)
constexpr int kStepFinal = 3;      // an interval ended with its final correction
FX_KERNEL void vs_start_dense(VsState &s, const VsConfig &cfg);
FX_KERNEL void vs_start_split(VsState &s, const VsConfig &cfg);
FX_KERNEL int vs_step_dense(VsState &s, VsDense &f, const VsInput &in, VsOutput &out);
FX_KERNEL int vs_step_split(VsState &s, VsSplit &f, const VsInput &in, VsOutput &out);

// fxscale verify's draws of block 4.2's state (vs_split.cpp, used by both estimators' FX_DRAW
// functions; host code, neither analysed nor emitted): each gyro sum within the residual's band
// around the GSP's rotation (measure_gyro's relation), the prior sigmas in their groups' ranges.
void draw_consistent_state(VsState &s);

// ---- Constant tables (vs_blocks.cpp; the tests check them against their definitions) ----
extern const double kPathGaussW[kGauss];                // Gauss-Legendre weights on [0, 1]
extern const double kPathLag[kGauss][kStencil];         // L_m(tau_g), nodes tau = -2..3
extern const double kPathDer[kGauss][kStencil];         // L_m'(tau_g)

// ---- Helpers shared by the blocks (also used by the tests) ----
// Saturation to a physical bound, written fmin(fmax(v, lo), hi) in place (a shared helper
// would give its parameter one price for values of very different sizes). In a healthy run
// it never acts; it is what a fixed-point implementation does anyway, and it makes the
// bound of a loop-carried value provable instead of assumed.
// Columns of O'_k = O_k M_y(a) M_z(b) (spec section 3, eq. 1).
void actual_axes(const VsAxes &nominal, double a, double b, VsAxes &out);

// The dispatcher's start of an estimation interval, before block 4.0 (the filter's prior):
// the estimation restarts from the calibration values with empty windows and stencil.
void start_interval(VsState &s);
// The dispatcher's parts shared by both estimators (vs_blocks.cpp): whether this step begins an
// interval (then the state is restarted), and the end of a step (final correction, output, clock).
int interval_begins(VsState &s);
int step_end(VsState &s, const VsInput &in, VsOutput &out, int done);
// The weight of a cycle's GSP interval p (0..15) in its own tapered window (vs_config.h
// kRamp): 1, then falling linearly over the last kRamp intervals; the next window takes 1 minus it.
double cycle_weight(int p);
// Residual and influence row of gyro k at the parameters (a, b, dl, ep) with axes ax
// (which must be actual_axes(nominal[k], a, b)): z = e·W - ((1+dl) Sig_k + ep Tw),
// h = (cos b · ez·W, -ey·W, Sig_k, Tw)  (spec section 6, eq. 3, 4; over the cycle's
// tapered window, which is the same linear model with every interval weighted; Tw is the
// window's length: T, or kTwFirst for an interval's first cycle).
struct VsGyroMeas {
  double z;
  double h[4];
};
void measure_gyro(const VsState &s, int k, const VsAxes &ax, double b, double dl, double ep,
                  VsGyroMeas &m);

} // namespace vs

#endif // VS_H
