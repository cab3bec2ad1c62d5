// vs_config.h: the constants of the VS algorithm: timing, device prices, range bounds.
//
// Everything the VS kernels need to know about the devices and the flight envelope lives
// here, as named constant expressions, so that the annotations in vs.h read as physics and
// a reviewer can check each bound against its justification in one place. Units: rad, s,
// dimensionless; "arcsec" etc. only in the names of conversion factors.
#ifndef VS_CONFIG_H
#define VS_CONFIG_H

namespace vs {

constexpr double kPi = 3.14159265358979323846;
constexpr double kArcsec = kPi / (180.0 * 3600.0); // rad per arc second
constexpr double kArcmin = kPi / (180.0 * 60.0);   // rad per arc minute
constexpr double kDeg = kPi / 180.0;               // rad per degree

// ---- Timing (vs-algorithm.md section 5) ----
constexpr int kTicksPerT0 = 15;       // gyro ticks per GSP interval
constexpr int kT0PerCycle = 16;       // GSP intervals per estimation cycle
constexpr double kDt = 0.004;         // s, gyro tick
constexpr double kT0 = kTicksPerT0 * kDt;   // 0.06 s, GSP sampling interval
constexpr double kTcycle = kT0PerCycle * kT0; // 0.96 s, estimation cycle T

constexpr int kGyros = 4;
constexpr int kParams = 16; // (alpha_1..4, beta_1..4, delta_1..4, eps_1..4)

// ---- Path rule for the GSP angles (vs-algorithm.md section 4) ----
// The angle path over one GSP interval [t_j, t_j+1] is the interpolating polynomial of
// degree kStencil-1 through the samples t_j-kDelay+1 .. t_j+kDelay; ∫A(q) dq over the
// interval is evaluated at 3 Gauss-Legendre points. Measured alternatives are in
// algorithm/README.md. kDelay samples of delay are the price of the centred stencil.
constexpr int kStencil = 6;
constexpr int kDelay = kStencil / 2 - 1; // samples the integrated interval lags behind
constexpr int kGauss = 3;
// Tapered cycle window (block 4.1): the last kRamp GSP intervals of a cycle count into it with
// weights falling linearly from 1 to 0, and into the next cycle with the complement, so the
// windows overlap and sum to 1 on every interval. A rectangular window puts the full 1"
// quantisation error of one GSP sample at each cycle boundary; the taper spreads it over
// kRamp samples, whose independent errors average (variance 1/kRamp of it). Chosen by
// measurement (algorithm/README.md, "With noise: the measurement window").
constexpr int kRamp = 12;

// ---- Device prices (dictated, FX_PRICE) ----
// Gyro: one output pulse of the FOG = 0.05 arcsec of angle about its sensitive axis
// [assumption: a navigation-grade FOG of the ARW class of vs-algorithm.md section 8;
// the paper does not give the pulse weight].
constexpr double kGyroLsb = 0.05 * kArcsec;
// GSP: gimbal angle encoders, 1 arcsec per count (vs-algorithm.md section 8).
constexpr double kGspLsb = 1.0 * kArcsec;

// ---- Range bounds of the inputs ----
// Gyro measuring range: |rate| <= 14.3 deg/s about any axis, so one 4 ms increment is at
// most 1e-3 rad. The flight profile stays below 5 deg/s (paper, section 9 of the spec:
// increments up to 3.1e-4 rad); the bound is the device's saturation, not the flight's.
constexpr double kMaxRate = 0.25;              // rad/s (14.3 deg/s), gyro saturation
constexpr double kMaxInc = kMaxRate * kDt;     // 1e-3 rad per tick
// GSP gimbal angles: outer psi and inner gamma are unrestricted in principle but the
// ascent stays within +-180 deg; the middle gimbal theta is kept away from gimbal lock,
// |theta| <= 80 deg (vs-algorithm.md section 8).
constexpr double kMaxOuter = kPi;
constexpr double kMaxMiddle = 80.0 * kDeg;
constexpr double kMaxInner = kPi;

// ---- Error-parameter bounds (loop-carried estimates) ----
// Draws are zero-mean normal with 3 sigma = 60' at most and are truncated at 5 sigma by
// the simulation (algorithm/sim/sim_truth.cpp), so |alpha|, |beta| <= 100'. The estimate is
// allowed twice that before the algorithm is considered diverged.
constexpr double kMaxMisalign = 200.0 * kArcmin; // 0.058 rad
// Scale factor: 3 sigma = 0.01 %, truncated at 5 sigma = 1.67e-4; estimate bound 2x.
constexpr double kMaxScale = 2.0 * 5.0 * (0.01e-2 / 3.0);
// Bias: 3 sigma = 0.01 arcmin/min = 0.01 arcsec/s; 5 sigma, estimate bound 2x.
constexpr double kMaxBias = 2.0 * 5.0 * (0.01 * kArcsec / 3.0);

// One estimation cycle integrates at most kMaxRate * T of angle about any axis. Sums of
// kMaxInc in double are a few ulps above the product, so the sums' bounds carry a
// relative margin of 1e-9 (fxscale proves ranges in exact real arithmetic).
constexpr double kMargin = 1.0 + 1e-9;
constexpr double kMaxCycleAngle = kMaxRate * kTcycle * kMargin; // 0.24 rad
constexpr double kMaxT0Angle = kMaxRate * kT0 * kMargin;        // 0.015 rad
// Gimbal-angle rates: the body rate bound divided by cos of the middle gimbal's travel
// (psi' = (w_X cos g - w_Y sin g) / cos theta); the increment of a gimbal angle over one
// GSP interval is at most that times T0 (used as an fx::range assumption in block 4.1).
constexpr double kMaxGimbalRate = 2.0 * kMaxRate / 0.17364817766693041; // cos 80 deg
constexpr double kMaxT0GimbalStep = kMaxGimbalRate * kT0;

// Counters: saturate, so their ranges are proven. 2^20 cycles of 0.96 s = 11.6 days.
constexpr int kMaxCycles = 1 << 20;

// ---- The program (paper section 7, Fig. 3) ----
// Estimation intervals [t_start, t_end) a schedule can hold (the paper's counter maxAn counts
// them down), and the dispatcher's clock: T0 steps since switch-on, 2^24 T0 = 11.6 days.
constexpr int kMaxEstIntervals = 8;
constexpr int kMaxT0Count = 1 << 24;
// The window of an interval's first cycle has no rising ramp: its length (the bias'
// influence function) is kRamp/2 intervals shorter than T.
constexpr double kTwFirst = kTcycle - 0.5 * kRamp * kT0;
// A corrected gyro increment (eq. 2 with the calibration values, block 4.3's output): at most
// the measured range plus the largest scale and bias corrections.
constexpr double kMaxCorrectedInc = kMaxInc * (1.0 + kMaxScale) + kMaxBias * kDt;

} // namespace vs

#endif // VS_CONFIG_H
