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
// One update per cycle, as the paper's (an EKF step in the feedback form).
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
  // The normalisation of the influence row, the same for the four gyros: h'_j = h_j sw_j.
  // One statement per element (here and for h' below): the four groups' scales span 29 bits
  // (5.8e3 for alpha's to 1e-5 for eps's), and a loop's one product would round every element
  // to the price the largest needs (fxscale: fx-precision-loss, 18 bits of sw[3] lost).
  double sw[4];
  sw[0] = s.sig0[0] * s.inv_meas_sigma;
  sw[1] = s.sig0[1] * s.inv_meas_sigma;
  sw[2] = s.sig0[2] * s.inv_meas_sigma;
  sw[3] = s.sig0[3] * s.inv_meas_sigma;
  for (int k = 0; k < kGyros; ++k) {
    // The cycle's measurement, linearised at the current estimate (u = 0: the feedback form,
    // actual axes from block 4.3).
    VsGyroMeas m;
    measure_gyro(s, k, s.actual[k], s.xhat.beta[k], s.xhat.delta[k], s.xhat.eps[k], m);
    double hn[4];
    hn[0] = m.h[0] * sw[0];
    hn[1] = m.h[1] * sw[1];
    hn[2] = m.h[2] * sw[2];
    hn[3] = m.h[3] * sw[3];
    // |z| is the angle the axis, scale and bias errors make the gyro miss over one cycle
    // (eq. 3), plus noise: the relation measure_gyro states between the GSP's and the gyro's
    // measure of one rotation bounds it (kMaxResidual and the correction by the estimates).
    const double y = m.z * s.inv_meas_sigma;
    double phi[4];
    for (int j = 0; j < 4; ++j) {
      phi[j] = 0.0;
      for (int i = 0; i < 4; ++i)
        phi[j] += f.S[k][i][j] * hn[i];
    }
    // |phi| = |S^T hn| <= |hn| (S S^T <= I): stated, since the ranges of S cannot say it
    // (assumed, checked by verify's reference run). fxscale narrows each phi_j and pp to it.
    for (int j = 0; j < 4; ++j)
      fx::assume(phi[j] * phi[j] <= hn[0] * hn[0] + hn[1] * hn[1] + hn[2] * hn[2] + hn[3] * hn[3]);
    // |phi|^2 spans 28 bits (up to 1.4e8; near 0 where S has shrunk along hn): one word at
    // the price 1.4e8 needs (2^-3) gave a and the gain a few percent of error wherever |phi|
    // is small, and S an error of 0.011 (fxscale verify on random valid S); in a double word
    // (FX_WIDE, 2^-34) that is 1.1e-5.
    double pp FX_WIDE = 0.0;
    for (int j = 0; j < 4; ++j)
      pp += phi[j] * phi[j];
    fx::assume(pp <= hn[0] * hn[0] + hn[1] * hn[1] + hn[2] * hn[2] + hn[3] * hn[3]);
    const double an = 1.0 / (pp + 1.0);
    // Potter's g / a, in [1/2, 1). sqrt(an) >= 5.9e-5 (fxscale proves it from the bound of
    // |phi|), so the floor kSqrtFloor never acts, in float or in fixed point; it is there
    // for Frama-C EVA, whose intervals cannot follow the integer square root's loop and
    // would let the denominator be 1 and ga reach 1.0, one LSB past its price.
    const double ga = 1.0 / (1.0 + fmax(sqrt(an), kSqrtFloor));
    double u[4]; // the estimate, normalised
    for (int i = 0; i < 4; ++i) {
      // (S phi)_i from row i, which the update below is the last to read: S is updated in
      // place, a row at a time.
      double sphi = 0.0;
      for (int j = 0; j < 4; ++j)
        sphi += f.S[k][i][j] * phi[j];
      // The normalised gain K_i = a (S phi)_i: |S phi| <= |phi| (S S^T <= I), so
      // |K| <= |phi| / (1 + |phi|^2) <= 1/2; and |K_i phi_j| <= |phi|^2 / (1 + |phi|^2) < 1.
      // Intervals cannot see either (they treat phi and a as unrelated). The relation
      // (S phi)_i^2 <= |phi|^2 is stated (an assumption: it rests on S S^T <= I, which the
      // ranges of S cannot express; verify's reference run checks it), and fxscale proves
      // the first bound from it with Z3 (kg's fx::range is proven, its value resting on the
      // relation). The second (gkphi's below) needs a degree-4 argument Z3 does not find
      // within its limits: it stays an fx::range assumption.
      // Computed as sphi / (pp + 1) rather than a * sphi: a spans 28 bits (fxscale's
      // fx-dynamic-range at the line of a), so a * sphi would keep only a few of them.
      fx::assume(sphi * sphi <= pp);
      const double kg = fx::range(sphi / (pp + 1.0), -0.5, 0.5);
      // the estimate from a zero start: K y'. Saturations (never active in a healthy run):
      // u at kMaxNormErr; S at 1, since S S^T <= I keeps every entry in [-1, 1].
      u[i] = fmin(fmax(kg * y, -kMaxNormErr), kMaxNormErr);
      // g (S phi)_i phi_j = (g / a) K_i phi_j, with (g / a) K_i once per row: below
      // kPotterBound in magnitude (g / a <= 1 / (1 + 5.9e-5), |K_i phi_j| < 1), so that
      // S - g (S phi)_i phi_j stays inside S's word (2^-30 holds [-2, 2)).
      const double gk = ga * kg;
      for (int j = 0; j < 4; ++j) {
        const double gkphi = fx::range(gk * phi[j], -kPotterBound, kPotterBound);
        f.S[k][i][j] = fmin(fmax(f.S[k][i][j] - gkphi, -1.0), 1.0);
      }
    }
    dx.alpha[k] = s.sig0[0] * u[0];
    dx.beta[k] = s.sig0[1] * u[1];
    // sig0 has one annotation for its four groups, so inputs inside it (a delta prior sigma
    // as large as alpha's) could carry delta and eps beyond their physical bounds; with the
    // priors block 0.3 sets from VsConfig, sig0 u stays inside them (at kMaxNormErr exactly on
    // them). Saturated there, as u is: never active in a healthy run, and where u is
    // saturated the fixed-point product may round one LSB past the bound (fxscale verify
    // found it when these were fx::range statements).
    dx.delta[k] = fmin(fmax(s.sig0[2] * u[2], -kMaxScale), kMaxScale);
    dx.eps[k] = fmin(fmax(s.sig0[3] * u[3], -kMaxBias), kMaxBias);
  }
}

// The state part of block 4.2's draws (both estimators; vs.h): what the ranges cannot state and
// measure_gyro assumes, or block 0.3 guarantees, made true of the state verify draws inside
// them (every value stays inside its range).
void draw_consistent_state(VsState &s) {
  const double group_lo[4] = {kArcmin, kArcmin, 1e-6, 1e-9};
  const double group_hi[4] = {kMaxSigMisalign, kMaxSigMisalign, 0.01e-2 / 3.0, 0.01 * kArcsec / 3.0};
  for (int g = 0; g < 4; ++g) {
    const double at = (s.sig0[g] - 1e-9) / (kMaxSigMisalign - 1e-9);
    s.sig0[g] = std::fmin(std::fmax(group_lo[g] + at * (group_hi[g] - group_lo[g]), group_lo[g]), group_hi[g]);
  }
  double ix[kGyros], largest = 0.0;
  for (int k = 0; k < kGyros; ++k) {
    ix[k] = 0.0;
    for (int i = 0; i < 3; ++i)
      ix[k] += s.actual[k].v[0][i] * s.W[i];
    largest = std::fmax(largest, std::fabs(ix[k]));
  }
  if (largest > kMaxCycleAngle) {
    const double shrink = kMaxCycleAngle / largest * (1.0 - 1e-9);
    for (int i = 0; i < 3; ++i)
      s.W[i] *= shrink;
    for (int k = 0; k < kGyros; ++k)
      ix[k] *= shrink;
  }
  // the drawn sum, as a fraction of its range, places it inside the residual's band
  for (int k = 0; k < kGyros; ++k)
    s.Sig[k] = std::fmin(std::fmax(ix[k] + 0.999 * (s.Sig[k] / kMaxCycleAngle) * kMaxResidual, -kMaxCycleAngle),
                         kMaxCycleAngle);
}

// fxscale verify's draw for block 4.2 (FX_DRAW, annotations/fx/annotate.h; compiled with the
// float original, neither analysed nor emitted): what the ranges cannot state and the block
// assumes, made true of the state verify draws inside them. Each S[k] becomes a valid
// square-root factor (S S^T <= I, which the Potter relations rest on) by dividing it by its
// largest singular value where that is above 1; each gyro sum Sig[k] is put within
// kMaxResidual of the GSP's rotation on that gyro's axis (measure_gyro's relation), W first
// shrunk where no sum inside its range could be; and the prior sigmas, one annotation for the
// four groups, are each put in its group's range (VsConfig, which block 0.3 copies them from),
// at the same place: a delta sigma as large as alpha's would carry the estimates past the
// bounds block 4.2 states (fx-refuted-range in reports/analysis.md). Every value stays inside
// its range.
FX_DRAW(block42_estimate_split) void draw_estimate_split(VsState &s, VsSplit &f, VsParams &) {
  draw_consistent_state(s);
  for (int k = 0; k < kGyros; ++k) {
    double(&S)[4][4] = f.S[k];
    // the largest eigenvalue of S S^T by power iteration (its Rayleigh quotient converges from
    // below, so a margin of 1e-6 is added; a factor left a little above I is a rejected trial)
    double v[4] = {0.5, 0.5, 0.5, 0.5}, top = 0.0;
    for (int it = 0; it < 200; ++it) {
      double w[4], n = 0.0;
      for (int i = 0; i < 4; ++i) {
        w[i] = 0.0;
        for (int j = 0; j < 4; ++j)
          for (int l = 0; l < 4; ++l)
            w[i] += S[i][j] * S[l][j] * v[l];
        n += w[i] * w[i];
      }
      n = std::sqrt(n);
      if (n == 0.0)
        break;
      top = n;
      for (int i = 0; i < 4; ++i)
        v[i] = w[i] / n;
    }
    const double sv = std::sqrt(top) * (1.0 + 1e-6);
    if (sv > 1.0)
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          S[i][j] /= sv;
  }
}

} // namespace vs
