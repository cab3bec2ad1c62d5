// vs_blocks.cpp: blocks 0.1, 0.3, 4.1, 4.3, the measurement model and the dispatchers.
//
// In: device increments and GSP angles per T0 (VsInput). Out: the state of vs.h, whose
// xhat converges to the 16 error parameters. Formulas: vs-algorithm.md sections 3 to 7.
#include "vs.h"

#include <cmath>

namespace vs {

// Path rule (block 4.1). Over one GSP interval, normalised to tau in [0, 1], the angles
// are the degree-5 Lagrange polynomial through the samples at tau = -2..3 (q_hist[0..5]).
// ∫ A(q) dq over the interval = Σ_g w_g A(q(tau_g)) q'(tau_g) with the 3-point
// Gauss-Legendre rule on [0, 1] (tau_g = 1/2 -+ sqrt(15)/10, 1/2; w = 5/18, 8/18, 5/18).
// kPathLag[g][m] = L_m(tau_g), kPathDer[g][m] = L_m'(tau_g); the interval length cancels, so no
// time step appears. The test suite recomputes both tables from their definition.
const double kPathGaussW[kGauss] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
const double kPathLag[kGauss][kStencil] = {
    {0.0050527720855862981, -0.047968832671610513, 0.94719097220764181,
     0.12030902779235823, -0.028281167328389478, 0.0036972279144137014},
    {0.01171875, -0.09765625, 0.5859375, 0.5859375, -0.09765625, 0.01171875},
    {0.0036972279144137014, -0.028281167328389478, 0.12030902779235823,
     0.94719097220764181, -0.047968832671610527, 0.0050527720855862981},
};
const double kPathDer[kGauss][kStencil] = {
    {0.039252347340234653, -0.35223954266440821, -0.59784613800915964,
     1.1271538619908401, -0.2480728759977415, 0.031752347340234653},
    {-0.0046874999999999998, 0.065104166666666671, -1.171875, 1.171875,
     -0.065104166666666671, 0.0046874999999999998},
    {-0.031752347340234653, 0.2480728759977415, -1.1271538619908401,
     0.59784613800915987, 0.35223954266440821, -0.03925234734023466},
};

// The tapered cycle window (block 4.1, vs_config.h kRamp): interval p of a cycle (p = 0..15)
// counts with weight 1 into its cycle, except the last kRamp, whose weights fall as
// 1 - (p - (16 - kRamp) + 1/2) / kRamp (23/24 .. 1/24 for kRamp = 12); the next cycle takes
// the complement. Computed, not a table: a table of per-element prices indexed by p is a
// value whose price an analyser without relations (Frama-C EVA) cannot follow.
double cycle_weight(int p) { return fmin((kT0PerCycle - 0.5 - p) * (1.0 / kRamp), 1.0); }

void actual_axes(const VsAxes &nominal, double a, double b, VsAxes &out) {
  const double ca = cos(a), sa = sin(a), cb = cos(b), sb = sin(b);
  for (int i = 0; i < 3; ++i) {
    const double ox = nominal.v[0][i], oy = nominal.v[1][i], oz = nominal.v[2][i];
    // Components of unit vectors (a rotation of the orthonormal O_k): |.| <= 1. Intervals
    // cannot see the orthonormality, so the bound is enforced by saturation.
    out.v[0][i] = fmin(fmax(ca * cb * ox + sb * oy - sa * cb * oz, -1.0), 1.0);  // e  = O M_y M_z (1,0,0)
    out.v[1][i] = fmin(fmax(-ca * sb * ox + cb * oy + sa * sb * oz, -1.0), 1.0); // ey = O M_y M_z (0,1,0)
    out.v[2][i] = fmin(fmax(sa * ox + ca * oz, -1.0), 1.0);                      // ez = O M_y M_z (0,0,1)
  }
}

void measure_gyro(const VsState &s, int k, const VsAxes &ax, double b, double dl, double ep,
                  VsGyroMeas &m) {
  double ix = 0.0, iy = 0.0, iz = 0.0;
  for (int i = 0; i < 3; ++i) {
    ix += ax.v[0][i] * s.W[i];
    iy += ax.v[1][i] * s.W[i];
    iz += ax.v[2][i] * s.W[i];
  }
  // eq. 2 with the parameters, then eq. 3: z = I^X - S.
  // ix (the GSP's rotation W over the cycle, on the gyro's axis) and Sig[k] (the gyro's own
  // sum) measure one rotation: they differ by what the axis, scale and bias errors make the
  // gyro miss, and its noise, at most kMaxResidual (vs.h). Intervals cannot see that, and
  // put |ix - Sig| at 0.96 rad; stated as a relation (an assumption: fxscale verify and the
  // flights check it), it narrows ix and proves the miss's and z's ranges from it.
  fx::assume(ix <= s.Sig[k] + kMaxResidual && ix >= s.Sig[k] - kMaxResidual);
  const double miss = fx::range(ix - s.Sig[k], -kMaxResidual, kMaxResidual);
  // The correction by the estimates, dl Sig + ep Tw, formed first at its own fine price.
  // (dl Sig, not (1 + dl) Sig: fxscale found that 1 + dl keeps only 19 of dl's bits at the
  // price 1 needs, fx-precision-loss; the product dl Sig keeps them.)
  const double tw = s.n_cycles == 0 ? kTwFirst : kTcycle; // the window's length
  const double correction = dl * s.Sig[k] + ep * tw;
  m.z = miss - correction;
  // eq. 4: dz/d(x - x̂) for alpha, beta, delta, eps.
  m.h[0] = cos(b) * iz;
  m.h[1] = -iy;
  m.h[2] = s.Sig[k];
  m.h[3] = tw;
}

// Block 0.1: the orientation matrices from the unit's geometry (spec section 2). With c, s the
// cosine and sine of the cone's half angle and phi_k gyro k's azimuth:
// OX = (c, s cos phi, s sin phi), OY = (0, -sin phi, cos phi), OZ = (s, -c cos phi, -c sin phi).
FX_KERNEL void block01_orientation(VsState &s, const VsConfig &cfg) {
  const double c = cos(cfg.unit.cone), sn = sin(cfg.unit.cone);
  for (int k = 0; k < kGyros; ++k) {
    const double cp = cos(cfg.unit.azimuth[k]), sp = sin(cfg.unit.azimuth[k]);
    s.nominal[k].v[0][0] = c;
    s.nominal[k].v[0][1] = sn * cp;
    s.nominal[k].v[0][2] = sn * sp;
    s.nominal[k].v[1][0] = 0.0;
    s.nominal[k].v[1][1] = -sp;
    s.nominal[k].v[1][2] = cp;
    s.nominal[k].v[2][0] = sn;
    s.nominal[k].v[2][1] = -c * cp;
    s.nominal[k].v[2][2] = -c * sp;
  }
}

// The dispatcher's next interval from the schedule (paper Fig. 3, "forming the estimation
// interval"), or none: then the bounds are left as they were and never compared.
static void form_interval(VsState &s) {
  if (s.intervals_left == 0)
    return;
  const int i = s.next_interval < kMaxEstIntervals ? s.next_interval : kMaxEstIntervals - 1;
  s.t_start = s.schedule.start[i];
  s.t_end = s.schedule.end[i];
}

// Block 0.3: the initial values: the calibration values known before the flight (the prior
// of the error model's parameters), the tuning of the estimation, and the dispatcher's
// counter of estimation intervals with the first interval.
FX_KERNEL void block03_initial(VsState &s, const VsConfig &cfg) {
  for (int k = 0; k < kGyros; ++k) {
    s.calib.alpha[k] = cfg.prior.alpha[k];
    s.calib.beta[k] = cfg.prior.beta[k];
    s.calib.delta[k] = cfg.prior.delta[k];
    s.calib.eps[k] = cfg.prior.eps[k];
    actual_axes(s.nominal[k], s.calib.alpha[k], s.calib.beta[k], s.calib_axes[k]);
  }
  s.sig0[0] = cfg.sig_misalign;
  s.sig0[1] = cfg.sig_misalign;
  s.sig0[2] = cfg.sig_scale;
  s.sig0[3] = cfg.sig_bias;
  s.inv_meas_sigma = 1.0 / cfg.meas_sigma;
  s.meas_var = cfg.meas_sigma * cfg.meas_sigma;
  s.schedule.count = cfg.schedule.count;
  for (int i = 0; i < kMaxEstIntervals; ++i) {
    s.schedule.start[i] = cfg.schedule.start[i];
    s.schedule.end[i] = cfg.schedule.end[i];
  }
  s.intervals_left = cfg.schedule.count;
  s.next_interval = 0;
  s.t_start = 0;
  s.t_end = 0;
  s.estimating = 0;
  s.t0 = 0;
  form_interval(s);
  start_interval(s);
}

// The start of an estimation interval (the dispatcher's, before block 4.0 sets the filter's
// prior): the estimation starts from the calibration values, with empty windows and stencil.
void start_interval(VsState &s) {
  for (int k = 0; k < kGyros; ++k) {
    s.xhat.alpha[k] = s.calib.alpha[k];
    s.xhat.beta[k] = s.calib.beta[k];
    s.xhat.delta[k] = s.calib.delta[k];
    s.xhat.eps[k] = s.calib.eps[k];
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < 3; ++i)
        s.actual[k].v[a][i] = s.calib_axes[k].v[a][i];
    s.Sig[k] = 0.0;
    s.Sign[k] = 0.0;
    for (int d = 0; d < kDelay; ++d)
      s.sig_delay[d][k] = 0.0;
  }
  for (int m = 0; m < kStencil; ++m)
    for (int c = 0; c < 3; ++c)
      s.q_hist[m][c] = 0.0;
  for (int i = 0; i < 3; ++i) {
    s.W[i] = 0.0;
    s.Wn[i] = 0.0;
  }
  s.n_samples = 0;
  s.n_intervals = 0;
  s.n_cycles = 0;
}

// Block 4.1, once per T0: take the new GSP sample and the 15 gyro increments; once the
// stencil is full, integrate ω over the interval kDelay samples back and add it, and the
// gyro sum of that same interval, to the cycle's accumulators.
FX_KERNEL void block41_influence(VsState &s, const VsInput &in) {
  for (int m = 0; m + 1 < kStencil; ++m)
    for (int c = 0; c < 3; ++c)
      s.q_hist[m][c] = s.q_hist[m + 1][c];
  s.q_hist[kStencil - 1][0] = in.psi;
  s.q_hist[kStencil - 1][1] = in.theta;
  s.q_hist[kStencil - 1][2] = in.gamma;

  double ready[kGyros];
  for (int k = 0; k < kGyros; ++k) {
    double sum = 0.0;
    for (int t = 0; t < kTicksPerT0; ++t)
      sum += in.dgamma[t][k];
    ready[k] = s.sig_delay[0][k];
    for (int d = 0; d + 1 < kDelay; ++d)
      s.sig_delay[d][k] = s.sig_delay[d + 1][k];
    s.sig_delay[kDelay - 1][k] = sum;
  }
  if (s.n_samples < kStencil)
    s.n_samples = s.n_samples + 1;
  if (s.n_samples < kStencil)
    return;

  // This interval's place in its cycle (n_intervals < 16 whenever block 4.3 follows the
  // 16th interval, as the dispatcher does) and its weights in this cycle and the next.
  const int p = s.n_intervals < kT0PerCycle ? s.n_intervals : kT0PerCycle - 1;
  const double wc = cycle_weight(p);
  const double wn = 1.0 - wc;
  double dw[3];
  for (int i = 0; i < 3; ++i)
    dw[i] = 0.0;
  for (int g = 0; g < kGauss; ++g) {
    double q[3], dq[3];
    for (int c = 0; c < 3; ++c) {
      double acc_q = 0.0, acc_dq = 0.0;
      for (int m = 0; m < kStencil; ++m) {
        acc_q += kPathLag[g][m] * s.q_hist[m][c];
        acc_dq += kPathDer[g][m] * s.q_hist[m][c];
      }
      q[c] = acc_q;
      // dq = dq/dtau: the gimbal angle's rate times T0. The samples' ranges alone allow
      // |dq| up to ~8 rad; the gimbal-rate bound (vs_config.h) is an assumption here.
      dq[c] = fx::range(acc_dq, -kMaxT0GimbalStep, kMaxT0GimbalStep);
    }
    // ω = A(q) q' (spec section 4): rotation sequence X (psi), Y (theta), Z (gamma).
    const double st = sin(q[1]), ct = cos(q[1]), sg = sin(q[2]), cg = cos(q[2]);
    dw[0] += kPathGaussW[g] * (dq[1] * sg + dq[0] * ct * cg);
    dw[1] += kPathGaussW[g] * (dq[1] * cg - dq[0] * ct * sg);
    dw[2] += kPathGaussW[g] * (dq[2] + dq[0] * st);
  }
  // Accumulators of the two windows, saturated at what a cycle can integrate (vs_config.h).
  for (int i = 0; i < 3; ++i) {
    s.W[i] = fmin(fmax(s.W[i] + wc * dw[i], -kMaxCycleAngle), kMaxCycleAngle);
    s.Wn[i] = fmin(fmax(s.Wn[i] + wn * dw[i], -kMaxCycleAngle), kMaxCycleAngle);
  }
  for (int k = 0; k < kGyros; ++k) {
    s.Sig[k] = fmin(fmax(s.Sig[k] + wc * ready[k], -kMaxCycleAngle), kMaxCycleAngle);
    s.Sign[k] = fmin(fmax(s.Sign[k] + wn * ready[k], -kMaxCycleAngle), kMaxCycleAngle);
  }
  if (s.n_intervals < kT0PerCycle)
    s.n_intervals = s.n_intervals + 1;
}

// Block 4.3: feedback correction x̂ <- x̂ + dx, new actual axes, and the next cycle's window.
FX_KERNEL void block43_correct(VsState &s, const VsParams &dx) {
  for (int k = 0; k < kGyros; ++k) {
    // Estimates saturate at their bounds (vs.h VsParams): inactive unless the filter diverges.
    s.xhat.alpha[k] = fmin(fmax(s.xhat.alpha[k] + dx.alpha[k], -kMaxMisalign), kMaxMisalign);
    s.xhat.beta[k] = fmin(fmax(s.xhat.beta[k] + dx.beta[k], -kMaxMisalign), kMaxMisalign);
    s.xhat.delta[k] = fmin(fmax(s.xhat.delta[k] + dx.delta[k], -kMaxScale), kMaxScale);
    s.xhat.eps[k] = fmin(fmax(s.xhat.eps[k] + dx.eps[k], -kMaxBias), kMaxBias);
    actual_axes(s.nominal[k], s.xhat.alpha[k], s.xhat.beta[k], s.actual[k]);
    s.Sig[k] = s.Sign[k];
    s.Sign[k] = 0.0;
  }
  // The next window starts with what its rising ramp collected.
  for (int i = 0; i < 3; ++i) {
    s.W[i] = s.Wn[i];
    s.Wn[i] = 0.0;
  }
  s.n_intervals = 0;
  if (s.n_cycles < kMaxCycles)
    s.n_cycles = s.n_cycles + 1;
}

// Block 4.3 at the end of an estimation interval, the final correction (paper Fig. 3): the
// interval's estimates become the calibration values; the counter of intervals counts down
// and the next interval is formed.
FX_KERNEL void block43_final(VsState &s) {
  for (int k = 0; k < kGyros; ++k) {
    s.calib.alpha[k] = s.xhat.alpha[k];
    s.calib.beta[k] = s.xhat.beta[k];
    s.calib.delta[k] = s.xhat.delta[k];
    s.calib.eps[k] = s.xhat.eps[k];
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < 3; ++i)
        s.calib_axes[k].v[a][i] = s.actual[k].v[a][i];
  }
  s.estimating = 0;
  if (s.intervals_left > 0)
    s.intervals_left = s.intervals_left - 1;
  if (s.next_interval < kMaxEstIntervals)
    s.next_interval = s.next_interval + 1;
  form_interval(s);
}

// Block 4.3's output, every T0: the gyro increments corrected with the calibration values
// (eq. 2; written dG + delta dG: 1 + delta would keep only 19 of delta's bits at the price 1
// needs, as in measure_gyro). The correction is formed first, at its own fine price; adding it
// to the increment rounds it to the output's price, 2^-40 rad (fx-precision-loss says so),
// a millionth of a gyro pulse.
FX_KERNEL void block43_output(const VsState &s, const VsInput &in, VsOutput &out) {
  for (int k = 0; k < kGyros; ++k) {
    const double dl = s.calib.delta[k], bias = s.calib.eps[k] * kDt;
    for (int t = 0; t < kTicksPerT0; ++t) {
      const double corr = dl * in.dgamma[t][k] + bias;
      out.dgamma[t][k] = in.dgamma[t][k] + corr;
    }
  }
}

FX_KERNEL void vs_start_dense(VsState &s, const VsConfig &cfg) {
  block01_orientation(s, cfg);
  block03_initial(s, cfg);
}

FX_KERNEL void vs_start_split(VsState &s, const VsConfig &cfg) {
  block01_orientation(s, cfg);
  block03_initial(s, cfg);
}

// The step of Fig. 3 and 4, in three parts around the estimator's blocks. An interval begins
// at the first step at or after its start (the state's restart, then block 4.0); its last step
// is the one before its end, or the first if it is empty. interval_begins: whether this step
// begins one (and the dispatcher then restarts the state).
int interval_begins(VsState &s) {
  if (s.estimating == 1 || s.intervals_left == 0 || s.t0 < s.t_start)
    return 0;
  start_interval(s);
  s.estimating = 1;
  return 1;
}

// The end of every step: the final correction at an interval's last step, the corrected gyro
// output, the clock. Returns what the step did, given what the estimation part did.
int step_end(VsState &s, const VsInput &in, VsOutput &out, int done) {
  int result = done;
  if (s.estimating == 1 && s.t0 + 1 >= s.t_end) {
    block43_final(s);
    result = kStepFinal;
  }
  block43_output(s, in, out);
  if (s.t0 < kMaxT0Count)
    s.t0 = s.t0 + 1;
  return result;
}

FX_KERNEL int vs_step_dense(VsState &s, VsDense &f, const VsInput &in, VsOutput &out) {
  if (interval_begins(s) == 1)
    block40_prior_dense(f, s);
  int done = kStepIdle;
  if (s.estimating == 1) {
    block41_influence(s, in);
    done = kStepIntegrated;
    if (s.n_intervals >= kT0PerCycle) {
      VsParams dx;
      block42_estimate_dense(s, f, dx);
      block43_correct(s, dx);
      done = kStepEstimated;
    }
  }
  return step_end(s, in, out, done);
}

FX_KERNEL int vs_step_split(VsState &s, VsSplit &f, const VsInput &in, VsOutput &out) {
  if (interval_begins(s) == 1)
    block40_prior_split(f);
  int done = kStepIdle;
  if (s.estimating == 1) {
    block41_influence(s, in);
    done = kStepIntegrated;
    if (s.n_intervals >= kT0PerCycle) {
      VsParams dx;
      block42_estimate_split(s, f, dx);
      block43_correct(s, dx);
      done = kStepEstimated;
    }
  }
  return step_end(s, in, out, done);
}

} // namespace vs
