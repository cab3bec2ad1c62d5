// vs_dense.cpp: the paper-faithful estimator: one 16-state Kalman filter, covariance form.
//
// Blocks 4.0 (prior P0 = diag of the draw variances) and 4.2 (update with the 4-vector
// measurement of one cycle). R is diagonal, so the 4 measurements are processed one after
// another as scalars: exactly the batch update, with 4 divisions per cycle as the paper
// counts. Nothing exploits the sparsity of H or P: this is the reference form whose cost
// and dynamic range the split form is compared against.
//
// Iterated update (Gauss-Newton on the cycle's measurement): iteration i linearises the
// model at x_i = x̂ + d_i and processes the pseudo-measurement y = z(x_i) + H_i d_i, whose
// model is y = H_i (x - x̂) + v, from the same prior P; d_0 = 0 is the ordinary EKF step.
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

FX_KERNEL void block42_estimate_dense(const VsState &s, VsDense &f, VsParams &dx) {
  double d[kParams];  // current iterate, x_i - x̂
  double Pw[kParams][kParams];
  for (int i = 0; i < kParams; ++i)
    d[i] = 0.0;
  for (int it = 0; it < kIterations; ++it) {
    double dn[kParams]; // estimate of x - x̂ after this iteration's measurements
    for (int i = 0; i < kParams; ++i) {
      dn[i] = 0.0;
      for (int j = 0; j < kParams; ++j)
        Pw[i][j] = f.P[i][j];
    }
    for (int k = 0; k < kGyros; ++k) {
      const double a = s.xhat.alpha[k] + d[k];
      const double b = s.xhat.beta[k] + d[kGyros + k];
      const double dl = s.xhat.delta[k] + d[2 * kGyros + k];
      const double ep = s.xhat.eps[k] + d[3 * kGyros + k];
      VsAxes ax;
      if (it == 0)
        ax = s.actual[k];
      else
        actual_axes(s.nominal[k], a, b, ax);
      VsGyroMeas m;
      measure_gyro(s, k, ax, b, dl, ep, m);
      double h[kParams];
      for (int i = 0; i < kParams; ++i)
        h[i] = 0.0;
      for (int g = 0; g < 4; ++g)
        h[g * kGyros + k] = m.h[g];

      double y = m.z; // pseudo-measurement y = z(x_i) + H_i d_i
      for (int i = 0; i < kParams; ++i)
        y += h[i] * d[i];
      double ph[kParams]; // P h^T
      double hph = 0.0, hdn = 0.0;
      for (int i = 0; i < kParams; ++i) {
        ph[i] = 0.0;
        for (int j = 0; j < kParams; ++j)
          ph[i] += Pw[i][j] * h[j];
      }
      for (int i = 0; i < kParams; ++i) {
        hph += h[i] * ph[i];
        hdn += h[i] * dn[i];
      }
      const double inv_innov_var = 1.0 / (hph + s.meas_var);
      const double innov = y - hdn;
      double gain[kParams];
      for (int i = 0; i < kParams; ++i) {
        gain[i] = ph[i] * inv_innov_var;
        dn[i] += gain[i] * innov;
      }
      for (int i = 0; i < kParams; ++i)
        for (int j = 0; j < kParams; ++j)
          Pw[i][j] -= gain[i] * ph[j];
    }
    for (int i = 0; i < kParams; ++i)
      d[i] = dn[i];
  }
  for (int i = 0; i < kParams; ++i)
    for (int j = 0; j < kParams; ++j)
      f.P[i][j] = 0.5 * (Pw[i][j] + Pw[j][i]);
  for (int k = 0; k < kGyros; ++k) {
    dx.alpha[k] = d[k];
    dx.beta[k] = d[kGyros + k];
    dx.delta[k] = d[2 * kGyros + k];
    dx.eps[k] = d[3 * kGyros + k];
  }
}

} // namespace vs
