// vs_split.cpp: four 4-state filters with scalar measurements, normalised Potter
// square-root form.
//
// Gyro k's parameters (alpha_k, beta_k, delta_k, eps_k) are normalised by their prior
// sigmas, u = (x - x̂) / sig0, and its residual is whitened by the measurement sigma, so
// the scalar measurement is y' = h' u + v' with h'_j = h_j sig0_j / ms, v' ~ N(0, 1). The
// covariance of u is S S^T, S = I at the start (block 4.0). Potter's update for one scalar
// measurement (no process noise):
//   phi = S^T h',  a = 1 / (phi·phi + 1),  g = a / (1 + sqrt(a)) (computed as g / a),
//   K = a S phi,   u += K (y' - h' u),     S <- S - g (S phi) phi^T,
// which gives exactly P - K h P for P = S S^T. a is in (0, 1] and g in (0, 1/2], and S
// stays in [-1, 1]: the whole update lives near unit size (spec section 9).
// Iterated as in vs_dense.cpp: each iteration restarts from the same S.
#include "vs.h"

#include <cmath>

namespace vs {

FX_KERNEL void block40_prior_split(VsSplit &f) {
  for (int k = 0; k < kGyros; ++k)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        f.S[k][i][j] = (i == j) ? 1.0 : 0.0;
}

FX_KERNEL void block42_estimate_split(const VsState &s, VsSplit &f, VsParams &dx) {
  for (int k = 0; k < kGyros; ++k) {
    double u[4]; // current iterate, normalised
    double Sw[4][4];
    for (int j = 0; j < 4; ++j)
      u[j] = 0.0;
    for (int it = 0; it < kIterations; ++it) {
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          Sw[i][j] = f.S[k][i][j];
      const double a = s.xhat.alpha[k] + s.sig0[0] * u[0];
      const double b = s.xhat.beta[k] + s.sig0[1] * u[1];
      const double dl = s.xhat.delta[k] + s.sig0[2] * u[2];
      const double ep = s.xhat.eps[k] + s.sig0[3] * u[3];
      VsAxes ax;
      if (it == 0)
        ax = s.actual[k];
      else
        actual_axes(s.nominal[k], a, b, ax);
      VsGyroMeas m;
      measure_gyro(s, k, ax, b, dl, ep, m);
      double hn[4];
      // The pseudo-measurement z(x_i) + H_i d_i in rad, then whitened: two variables, as
      // the two differ by the factor 1/ms (~1e5) and each needs its own price.
      double r = m.z;
      for (int j = 0; j < 4; ++j) {
        hn[j] = m.h[j] * s.sig0[j] * s.inv_meas_sigma;
        r += m.h[j] * s.sig0[j] * u[j];
      }
      // |r| is the angle the axis, scale and bias errors make the gyro miss over one cycle
      // (eq. 3), plus noise: at most 2 kMaxMisalign kMaxCycleAngle + kMaxScale kMaxCycleAngle
      // + kMaxBias T + 1e-4 rad of noise (40 sigma). The static range of r (about 1 rad) cannot
      // see that e.W and Sig measure the same rotation; stated as an assumption, it gives the
      // whitened residual 6 more bits.
      const double y = fx::range(r, -kMaxResidual, kMaxResidual) * s.inv_meas_sigma;
      double phi[4], sphi[4];
      double pp = 0.0;
      for (int j = 0; j < 4; ++j) {
        phi[j] = 0.0;
        for (int i = 0; i < 4; ++i)
          phi[j] += Sw[i][j] * hn[i];
        pp += phi[j] * phi[j];
      }
      const double an = 1.0 / (pp + 1.0);
      // Potter's g / a, in [1/2, 1). sqrt(an) >= 5.9e-5 (fxscale proves it from the bound of
      // |phi|), so the floor kSqrtFloor never acts, in float or in fixed point; it is there
      // for Frama-C EVA, whose intervals cannot follow the integer square root's loop and
      // would let the denominator be 1 and ga reach 1.0, one LSB past its price.
      const double ga = 1.0 / (1.0 + fmax(sqrt(an), kSqrtFloor));
      for (int i = 0; i < 4; ++i) {
        sphi[i] = 0.0;
        for (int j = 0; j < 4; ++j)
          sphi[i] += Sw[i][j] * phi[j];
      }
      for (int i = 0; i < 4; ++i) {
        // The normalised gain K_i = a (S phi)_i: |S phi| <= |phi| (S S^T <= I), so
        // |K| <= |phi| / (1 + |phi|^2) <= 1/2; and |K_i phi_j| <= |phi|^2 / (1 + |phi|^2) < 1.
        // Intervals cannot see either (they treat phi and a as unrelated): both bounds are
        // stated as assumptions, which the verification build checks at run time.
        // Computed as sphi / (pp + 1) rather than a * sphi: a spans 28 bits (fxscale's
        // fx-dynamic-range at the line of a), so a * sphi would keep only a few of them.
        const double kg = fx::range(sphi[i] / (pp + 1.0), -0.5, 0.5);
        // new estimate from a zero start: K y'. Saturations (never active in a healthy
        // run): u at kMaxNormErr; S at 1, since S S^T <= I keeps every entry in [-1, 1].
        u[i] = fmin(fmax(kg * y, -kMaxNormErr), kMaxNormErr);
        for (int j = 0; j < 4; ++j) {
          // g (S phi)_i phi_j = (g / a) K_i phi_j
          const double kphi = fx::range(kg * phi[j], -1.0, 1.0);
          Sw[i][j] = fmin(fmax(Sw[i][j] - ga * kphi, -1.0), 1.0);
        }
      }
    }
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        f.S[k][i][j] = Sw[i][j];
    dx.alpha[k] = s.sig0[0] * u[0];
    dx.beta[k] = s.sig0[1] * u[1];
    // sig0 has one annotation for its four groups, so inputs inside it (a delta prior sigma
    // as large as alpha's) can carry delta and eps beyond their physical bounds: fxscale
    // names such inputs (fx-refuted-range). With the priors block 0.3 sets from VsConfig
    // they stay inside; stated here as assumptions, checked at run time.
    dx.delta[k] = fx::range(s.sig0[2] * u[2], -kMaxScale, kMaxScale);
    dx.eps[k] = fx::range(s.sig0[3] * u[3], -kMaxBias, kMaxBias);
  }
}

} // namespace vs
