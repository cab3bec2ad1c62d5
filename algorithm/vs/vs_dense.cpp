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
  double dn[kParams]; // estimate of x - x̂ after the cycle's measurements, from 0
  double Pw[kParams][kParams];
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
    const double innov = m.z - hdn;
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
    for (int j = 0; j < kParams; ++j)
      f.P[i][j] = 0.5 * (Pw[i][j] + Pw[j][i]);
  for (int k = 0; k < kGyros; ++k) {
    dx.alpha[k] = dn[k];
    dx.beta[k] = dn[kGyros + k];
    dx.delta[k] = dn[2 * kGyros + k];
    dx.eps[k] = dn[3 * kGyros + k];
  }
}

} // namespace vs
