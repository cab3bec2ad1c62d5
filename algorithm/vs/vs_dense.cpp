// vs_dense.cpp: the paper-faithful estimator: one 16-state Kalman filter, covariance form.
//
// Blocks 4.0 (prior P0 = diag of the draw variances) and 4.2 (update with the 4-vector
// measurement of one cycle). R is diagonal, so the 4 measurements are processed one after
// another as scalars: exactly the batch update, with 4 divisions per cycle as the paper
// counts. Nothing exploits the sparsity of H or P: this is the reference form whose cost
// and dynamic range the split form is compared against.
//
// One update per cycle, as the paper's: the EKF step, linearised at the current estimate
// (the feedback form: the estimate of x - x̂ starts at 0 each cycle).
//
// Fixed point: the covariance is in raw units, from the misalignment variances (3.4e-5 rad²)
// down to the bias variances (1e-18 (rad/s)²), so P, P hᵀ, the gain, h P hᵀ and the estimate
// are double words (FX_WIDE; P in vs.h). The update's bounds rest on P staying a covariance
// (symmetric, positive semi-definite, its diagonal never above the prior's: no process
// noise), which intervals cannot see; it is stated below as fx::assume relations and the
// fx::range bounds that follow from them, each with its argument.
#include "vs.h"

#include <cmath>

namespace vs {

FX_KERNEL void block40_prior_dense(VsDense &f, const VsState &s) {
  for (int i = 0; i < kParams; ++i)
    for (int j = 0; j < kParams; ++j)
      f.P[i][j] = 0.0;
  for (int i = 0; i < kParams; ++i) {
    const double sig = s.sig0[i / kGyros];
    f.P[i][i] = sig * sig;
  }
}

// The largest Kalman gain: |gain_i| = |(P hᵀ)_i| / (h P hᵀ + R) <= sqrt(P_ii h P hᵀ) / (h P hᵀ + R)
// <= sqrt(P_ii / R) / 2 (Cauchy-Schwarz, then the largest of sqrt(q) / (q + R) at q = R), with
// P_ii <= kMaxVar and R >= 1e-12 / kMargin (VsState::meas_var).
constexpr double kMaxDenseGain = 0.5 * kMaxSigMisalign * 1e6 * kMargin;
// The estimate's saturation per state: the parameters' own bounds (VsParams), in state order
// (a table, not an index i / kGyros: an integer division per element in the paper's cost).
constexpr double kDenseLimit[kParams] = {kMaxMisalign, kMaxMisalign, kMaxMisalign, kMaxMisalign,
                                         kMaxMisalign, kMaxMisalign, kMaxMisalign, kMaxMisalign,
                                         kMaxScale,    kMaxScale,    kMaxScale,    kMaxScale,
                                         kMaxBias,     kMaxBias,     kMaxBias,     kMaxBias};

FX_KERNEL void block42_estimate_dense(const VsState &s, VsDense &f, VsParams &dx) {
  double dn[kParams] FX_WIDE; // estimate of x - x̂ after the cycle's measurements, from 0
  double Pw[kParams][kParams] FX_WIDE;
  for (int i = 0; i < kParams; ++i) {
    dn[i] = 0.0;
    for (int j = 0; j < kParams; ++j)
      Pw[i][j] = f.P[i][j];
  }
  for (int k = 0; k < kGyros; ++k) {
    VsGyroMeas m;
    measure_gyro(s, k, s.actual[k], s.xhat.beta[k], s.xhat.delta[k], s.xhat.eps[k], m);
    double h[kParams];
    for (int i = 0; i < kParams; ++i)
      h[i] = 0.0;
    for (int g = 0; g < 4; ++g)
      h[g * kGyros + k] = m.h[g];
    double ph[kParams] FX_WIDE; // P h^T
    double hph FX_WIDE = 0.0;
    double hdn FX_WIDE = 0.0;
    for (int i = 0; i < kParams; ++i) {
      ph[i] = 0.0;
      for (int j = 0; j < kParams; ++j)
        ph[i] += Pw[i][j] * h[j];
    }
    for (int i = 0; i < kParams; ++i) {
      hph += h[i] * ph[i];
      hdn += h[i] * dn[i];
    }
    // P is positive semi-definite: h P hᵀ >= 0, and (P hᵀ)_i² <= P_ii h P hᵀ (Cauchy-Schwarz in
    // the inner product P defines). Assumptions: the ranges of P cannot state it (verify's
    // reference run checks them on the float values).
    fx::assume(hph >= 0.0);
    for (int i = 0; i < kParams; ++i)
      fx::assume(ph[i] * ph[i] <= Pw[i][i] * hph);
    // floored at R: the fixed-point h P hᵀ may round below 0 where the float one is 0
    const double innov_var FX_WIDE = fmax(hph, 0.0) + s.meas_var;
    const double inv_innov_var FX_WIDE = 1.0 / innov_var;
    const double innov = m.z - hdn;
    double gain[kParams] FX_WIDE;
    for (int i = 0; i < kParams; ++i) {
      // below kMaxDenseGain by the relations above (its argument at its definition)
      gain[i] = fx::range(ph[i] * inv_innov_var, -kMaxDenseGain, kMaxDenseGain);
      // saturated at the parameters' bounds: never active in a healthy run
      dn[i] = fmin(fmax(dn[i] + gain[i] * innov, -kDenseLimit[i]), kDenseLimit[i]);
    }
    for (int i = 0; i < kParams; ++i)
      for (int j = 0; j < kParams; ++j) {
        // gain_i (P hᵀ)_j = (P hᵀ)_i (P hᵀ)_j / (h P hᵀ + R): at most sqrt(P_ii P_jj) <= kMaxVar in
        // magnitude (Cauchy-Schwarz); and the updated P is a covariance whose diagonal is at
        // most the prior's, so each entry stays within kMaxVar too
        const double gph FX_WIDE = fx::range(gain[i] * ph[j], -kMaxVar, kMaxVar);
        Pw[i][j] = fx::range(Pw[i][j] - gph, -kMaxVar, kMaxVar);
      }
  }
  for (int i = 0; i < kParams; ++i)
    for (int j = 0; j < kParams; ++j)
      f.P[i][j] = 0.5 * (Pw[i][j] + Pw[j][i]);
  for (int k = 0; k < kGyros; ++k) {
    dx.alpha[k] = fmin(fmax(dn[k], -kMaxMisalign), kMaxMisalign);
    dx.beta[k] = fmin(fmax(dn[kGyros + k], -kMaxMisalign), kMaxMisalign);
    dx.delta[k] = fmin(fmax(dn[2 * kGyros + k], -kMaxScale), kMaxScale);
    dx.eps[k] = fmin(fmax(dn[3 * kGyros + k], -kMaxBias), kMaxBias);
  }
}

// fxscale verify's draw for block 4.2 (FX_DRAW, annotations/fx/annotate.h; compiled with the
// float original, neither analysed nor emitted): the state as block 4.2's split form draws it
// (vs_split.cpp: each gyro sum within the residual's band around the GSP's rotation, the
// prior sigmas in their groups' ranges), and P a covariance: the drawn P, B inside its
// range, becomes B Bᵀ / (kParams kMaxVar), positive semi-definite with every entry within
// kMaxVar (less a relative 1e-9, for the sum's rounding).
FX_DRAW(block42_estimate_dense) void draw_estimate_dense(VsState &s, VsDense &f, VsParams &) {
  draw_consistent_state(s);
  double B[kParams][kParams];
  for (int i = 0; i < kParams; ++i)
    for (int j = 0; j < kParams; ++j)
      B[i][j] = f.P[i][j];
  for (int i = 0; i < kParams; ++i)
    for (int j = 0; j < kParams; ++j) {
      double v = 0.0;
      for (int l = 0; l < kParams; ++l)
        v += B[i][l] * B[j][l];
      f.P[i][j] = v / (kParams * kMaxVar * (1.0 + 1e-9));
    }
}

} // namespace vs
