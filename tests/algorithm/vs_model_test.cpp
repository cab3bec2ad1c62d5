// vs_model_test.cpp: the VS algorithm's model against its definitions and the simulation:
// orthonormal axes, eq. 1 and 2 against the simulation's own distortion, every column of
// H against finite differences of the model, and the path-rule tables.
#include "sim.h"
#include "vs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using vs::kGyros;

// Gyro k's nominal axes as block 0.1 computes them for the nominal unit.
vs::VsAxes nominal(int k) {
  vs::VsState s{};
  vs::block01_orientation(s, vssim::config_for(vssim::Case::Arcmin20, false));
  return s.nominal[k];
}

double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

void expect_orthonormal(const vs::VsAxes &a, double tol) {
  for (int c = 0; c < 3; ++c)
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(dot3(a.v[c], a.v[d]), c == d ? 1.0 : 0.0, tol) << "columns " << c << "," << d;
  // Right-handed: OX x OY = OZ.
  const double *x = a.v[0], *y = a.v[1], *z = a.v[2];
  EXPECT_NEAR(x[1] * y[2] - x[2] * y[1], z[0], tol);
  EXPECT_NEAR(x[2] * y[0] - x[0] * y[2], z[1], tol);
  EXPECT_NEAR(x[0] * y[1] - x[1] * y[0], z[2], tol);
}

TEST(Geometry, NominalAxesAreOrthonormalAndOnTheCone) {
  for (int k = 0; k < kGyros; ++k) {
    const vs::VsAxes a = nominal(k);
    expect_orthonormal(a, 1e-15);
    EXPECT_NEAR(a.v[0][0], 1.0 / std::sqrt(3.0), 2e-16); // cone half-angle
    // Block 0.1 equals the simulation's independent construction from the azimuths.
    const Eigen::Matrix3d o = vssim::nominal_matrix(k);
    for (int c = 0; c < 3; ++c)
      for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(a.v[c][i], o(i, c), 1e-15);
  }
}

// Another unit is other numbers: block 0.1 puts each axis on the given cone at the given
// azimuth, orthonormal and right-handed.
TEST(Geometry, Block01TakesAnyConeAndAzimuths) {
  vs::VsConfig cfg = vssim::config_for(vssim::Case::Arcmin20, false);
  cfg.unit.cone = 50.0 * vs::kDeg;
  const double az[4] = {10.0, 100.0, 200.0, 290.0};
  for (int k = 0; k < kGyros; ++k)
    cfg.unit.azimuth[k] = az[k] * vs::kDeg;
  vs::VsState s{};
  vs::block01_orientation(s, cfg);
  for (int k = 0; k < kGyros; ++k) {
    const vs::VsAxes &a = s.nominal[k];
    expect_orthonormal(a, 1e-15);
    EXPECT_NEAR(std::acos(a.v[0][0]), cfg.unit.cone, 1e-14) << k;
    double phi = std::atan2(a.v[0][2], a.v[0][1]);
    if (phi < 0)
      phi += 2.0 * M_PI;
    EXPECT_NEAR(phi, cfg.unit.azimuth[k], 1e-14) << k;
    EXPECT_EQ(a.v[1][0], 0.0) << k; // OY is perpendicular to the cone's axis
  }
}

TEST(Geometry, ActualAxesStayOrthonormal) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-vs::kMaxMisalign, vs::kMaxMisalign);
  for (int trial = 0; trial < 200; ++trial)
    for (int k = 0; k < kGyros; ++k) {
      vs::VsAxes a;
      vs::actual_axes(nominal(k), u(rng), u(rng), a);
      expect_orthonormal(a, 1e-15);
    }
}

// Eq. 1: the algorithm's closed form of O'_k equals the simulation's O_k M_y M_z.
TEST(ErrorModel, Eq1MatchesSimulationMatrices) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-vs::kMaxMisalign, vs::kMaxMisalign);
  for (int trial = 0; trial < 100; ++trial)
    for (int k = 0; k < kGyros; ++k) {
      const double a = u(rng), b = u(rng);
      vs::VsAxes ax;
      vs::actual_axes(nominal(k), a, b, ax);
      const Eigen::Matrix3d m = vssim::actual_matrix(k, a, b);
      for (int c = 0; c < 3; ++c)
        for (int i = 0; i < 3; ++i)
          EXPECT_NEAR(ax.v[c][i], m(i, c), 1e-15);
    }
}

// A cycle's accumulators built by the simulation's distortion of a true motion.
vs::VsState cycle_state(const vs::VsParams &truth, std::mt19937_64 &rng) {
  vs::VsState s{};
  vs::VsConfig cfg = vssim::config_for(vssim::Case::Arcmin60, false);
  vs::block01_orientation(s, cfg);
  vs::block03_initial(s, cfg);
  std::normal_distribution<double> n(0.0, 2e-4); // per-tick rotation, rad
  for (int i = 0; i < 3; ++i)
    s.W[i] = 0.0;
  s.n_cycles = 1; // the accumulators below are one cycle's, unweighted: Tw = T
  for (int t = 0; t < vs::kT0PerCycle * vs::kTicksPerT0; ++t) {
    const Eigen::Vector3d w(n(rng), n(rng), n(rng));
    for (int i = 0; i < 3; ++i)
      s.W[i] += w[i];
    for (int k = 0; k < kGyros; ++k) {
      const Eigen::Vector3d e = vssim::actual_matrix(k, truth.alpha[k], truth.beta[k]).col(0);
      s.Sig[k] += vssim::distort(e.dot(w), truth.delta[k], truth.eps[k], vs::kDt);
    }
  }
  return s;
}

vs::VsParams random_params(std::mt19937_64 &rng, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  vs::VsParams p;
  for (int k = 0; k < kGyros; ++k) {
    p.alpha[k] = scale * 0.02 * u(rng);
    p.beta[k] = scale * 0.02 * u(rng);
    p.delta[k] = scale * 1e-4 * u(rng);
    p.eps[k] = scale * 5e-8 * u(rng);
  }
  return p;
}

// z of all four gyros at parameters x (paper order), through the algorithm's own code.
void residuals(const vs::VsState &s, const double x[16], double z[4], double h[4][4]) {
  for (int k = 0; k < kGyros; ++k) {
    vs::VsAxes ax;
    vs::actual_axes(s.nominal[k], x[k], x[4 + k], ax);
    vs::VsGyroMeas m;
    vs::measure_gyro(s, k, ax, x[4 + k], x[8 + k], x[12 + k], m);
    z[k] = m.z;
    for (int g = 0; g < 4; ++g)
      h[k][g] = m.h[g];
  }
}

void to_array(const vs::VsParams &p, double x[16]) {
  for (int k = 0; k < kGyros; ++k) {
    x[k] = p.alpha[k];
    x[4 + k] = p.beta[k];
    x[8 + k] = p.delta[k];
    x[12 + k] = p.eps[k];
  }
}

// Eq. 2 and 3: at the true parameters the corrected gyro sum equals the projected GSP
// integral, so z vanishes to rounding; away from them it does not.
TEST(ErrorModel, Eq2RoundTripCancelsTheDistortion) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const vs::VsParams truth = random_params(rng, 1.0);
    const vs::VsState s = cycle_state(truth, rng);
    double x[16], z[4], h[4][4];
    to_array(truth, x);
    residuals(s, x, z, h);
    for (int k = 0; k < kGyros; ++k)
      EXPECT_NEAR(z[k], 0.0, 1e-16) << "gyro " << k;
    x[0] += 1e-4; // a wrong alpha_1 shows in gyro 1 only
    residuals(s, x, z, h);
    EXPECT_GT(std::fabs(z[0]), 1e-9);
    EXPECT_NEAR(z[1], 0.0, 1e-16);
  }
}

// Eq. 4: z(x̂) = H (x - x̂) to first order, so H = -dz/dx̂; every one of the 16 columns of
// the 4x16 H (zeros included) against central differences.
TEST(ErrorModel, InfluenceFunctionsMatchFiniteDifferences) {
  std::mt19937_64 rng(5);
  const double step[4] = {1e-6, 1e-6, 1e-7, 1e-7};
  for (int trial = 0; trial < 20; ++trial) {
    const vs::VsParams truth = random_params(rng, 1.0);
    const vs::VsState s = cycle_state(truth, rng);
    double x[16], z[4], h[4][4];
    to_array(random_params(rng, 0.5), x);
    residuals(s, x, z, h);
    for (int j = 0; j < 16; ++j) {
      double xp[16], xm[16], zp[4], zm[4], hh[4][4];
      std::copy(x, x + 16, xp);
      std::copy(x, x + 16, xm);
      const double d = step[j / 4];
      xp[j] += d;
      xm[j] -= d;
      residuals(s, xp, zp, hh);
      residuals(s, xm, zm, hh);
      for (int k = 0; k < kGyros; ++k) {
        const double fd = -(zp[k] - zm[k]) / (2.0 * d);
        const double analytic = (j % 4 == k) ? h[k][j / 4] : 0.0;
        EXPECT_NEAR(analytic, fd, 1e-6 * std::fabs(analytic) + 1e-12)
            << "row " << k << " column " << j;
      }
    }
  }
}

// The path-rule tables are L_m(tau_g) and L_m'(tau_g) of the Lagrange basis on the nodes
// -kStencil/2+1 .. kStencil/2 at the Gauss-Legendre points of [0, 1].
TEST(PathRule, TablesMatchTheirDefinition) {
  const double r = std::sqrt(15.0) / 10.0;
  const double tau[3] = {0.5 - r, 0.5, 0.5 + r};
  double wsum = 0.0;
  for (int g = 0; g < vs::kGauss; ++g) {
    wsum += vs::kPathGaussW[g];
    for (int m = 0; m < vs::kStencil; ++m) {
      const double xm = m - (vs::kStencil / 2 - 1);
      double val = 1.0, der = 0.0;
      for (int j = 0; j < vs::kStencil; ++j) {
        if (j == m)
          continue;
        const double xj = j - (vs::kStencil / 2 - 1);
        double p = 1.0 / (xm - xj);
        for (int l = 0; l < vs::kStencil; ++l)
          if (l != m && l != j)
            p *= (tau[g] - (l - (vs::kStencil / 2 - 1))) / (xm - (l - (vs::kStencil / 2 - 1)));
        der += p;
        val *= (tau[g] - xj) / (xm - xj);
      }
      EXPECT_NEAR(vs::kPathLag[g][m], val, 1e-15) << g << "," << m;
      EXPECT_NEAR(vs::kPathDer[g][m], der, 1e-15) << g << "," << m;
    }
  }
  EXPECT_NEAR(wsum, 1.0, 1e-16);
}

// The tapered window (vs_config.h kRamp): weight 1 but for the last kRamp intervals, which
// fall as 1 - (i + 1/2) / kRamp; the next cycle takes the complement, so the two sum to 1.
TEST(CycleWindow, WeightsMatchTheirDefinition) {
  double sum = 0.0;
  for (int p = 0; p < vs::kT0PerCycle; ++p) {
    const int i = p - (vs::kT0PerCycle - vs::kRamp);
    const double w = i < 0 ? 1.0 : 1.0 - (i + 0.5) / vs::kRamp;
    EXPECT_NEAR(vs::cycle_weight(p), w, 2.3e-16) << p; // both are the quotient, rounded
    sum += vs::cycle_weight(p);
  }
  // the window's length in intervals: 16 - kRamp/2
  EXPECT_NEAR(sum, vs::kT0PerCycle - 0.5 * vs::kRamp, 1e-14);
}

// Through the blocks themselves: the windows of consecutive cycles partition the flight, so
// the cycles' W (and Sig) add up to the whole integral, less what the next window's rising
// ramp holds; and the bias' influence function Tw is the window's length.
TEST(CycleWindow, WindowsOfConsecutiveCyclesPartitionTheFlight) {
  vs::VsState s{};
  const vs::VsConfig cfg = vssim::config_for(vssim::Case::Arcmin20, true);
  vs::block01_orientation(s, cfg);
  vs::block03_initial(s, cfg);
  const double rate = 0.01;       // rad/s about X: psi grows linearly, theta = gamma = 0
  const double inc = 2.5e-5;      // gyro 1's increment per tick
  vs::VsInput in{};
  for (int t = 0; t < vs::kTicksPerT0; ++t)
    in.dgamma[t][0] = inc;
  double w_sum = 0.0, sig_sum = 0.0;
  int integrated = 0, cycles = 0;
  for (int j = 0; j < 5 * vs::kT0PerCycle + vs::kStencil - 1; ++j) {
    in.psi = rate * vs::kT0 * j;
    const int before = s.n_intervals;
    vs::block41_influence(s, in);
    integrated += s.n_intervals - before;
    if (s.n_intervals == vs::kT0PerCycle) {
      const double tw_expected =
          cycles == 0 ? vs::kTcycle - 0.5 * vs::kRamp * vs::kT0 : vs::kTcycle;
      vs::VsGyroMeas m;
      vs::measure_gyro(s, 0, s.actual[0], 0.0, 0.0, 0.0, m);
      EXPECT_NEAR(m.h[3], tw_expected, 1e-15) << cycles; // the bias' influence function
      w_sum += s.W[0];
      sig_sum += s.Sig[0];
      vs::VsParams dx{};
      vs::block43_correct(s, dx);
      ++cycles;
    }
  }
  ASSERT_EQ(cycles, 5);
  ASSERT_EQ(integrated, 5 * vs::kT0PerCycle);
  // After block 4.3, W holds the next window's rising ramp.
  EXPECT_NEAR(w_sum + s.W[0], rate * vs::kT0 * integrated, 1e-12);
  EXPECT_NEAR(sig_sum + s.Sig[0], inc * vs::kTicksPerT0 * integrated, 1e-12);
  EXPECT_GT(s.W[0], 0.0); // the ramp is not empty
}

// The simulation's ω = A(q) q' against the rotation matrix C = Rx(psi) Ry(theta) Rz(gamma):
// C^T dC/dt = [ω x], by central differences of C along the trajectory.
void body_rate_matches(const vssim::Trajectory &traj) {
  auto C = [&](double t) {
    const Eigen::Vector3d q = traj.at(t).q;
    return Eigen::Matrix3d(Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitX()) *
                           Eigen::AngleAxisd(q[1], Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(q[2], Eigen::Vector3d::UnitZ()));
  };
  for (double t : {0.5, 19.7, 21.3, 150.2, 299.9, 455.5}) {
    const double h = 1e-5;
    const Eigen::Matrix3d skew = C(t).transpose() * (C(t + h) - C(t - h)) / (2 * h);
    const Eigen::Vector3d w = traj.rate(t);
    EXPECT_NEAR(skew(2, 1), w[0], 1e-8) << t;
    EXPECT_NEAR(skew(0, 2), w[1], 1e-8) << t;
    EXPECT_NEAR(skew(1, 0), w[2], 1e-8) << t;
    // q' is the derivative of q
    const Eigen::Vector3d dq = (traj.at(t + h).q - traj.at(t - h).q) / (2 * h);
    EXPECT_NEAR((dq - traj.at(t).qdot).norm(), 0.0, 1e-8) << t;
  }
}

TEST(Truth, BodyRateMatchesRotationMatrixDerivative) {
  body_rate_matches(vssim::Trajectory());
  body_rate_matches(vssim::Trajectory(600.0, vssim::Profile::Envelope));
}

// The stress profile stays inside the envelope the annotations state (gyro saturation,
// theta away from gimbal lock, psi and gamma within +-180 deg) and comes near it.
TEST(Truth, EnvelopeProfileSweepsTheAnnotatedRanges) {
  const vssim::Trajectory traj(600.0, vssim::Profile::Envelope);
  double wmax = 0, qmax[3] = {0, 0, 0};
  for (double t = 0; t <= 600.0; t += 0.01) {
    wmax = std::max(wmax, traj.rate(t).norm());
    const Eigen::Vector3d q = traj.at(t).q;
    for (int c = 0; c < 3; ++c)
      qmax[c] = std::max(qmax[c], std::fabs(q[c]));
  }
  EXPECT_LE(wmax, 0.9 * vs::kMaxRate);
  EXPECT_GE(wmax, 0.5 * vs::kMaxRate);
  EXPECT_LE(qmax[1], vs::kMaxMiddle);
  EXPECT_GE(qmax[1], 0.9 * vs::kMaxMiddle);
  EXPECT_LE(qmax[0], vs::kMaxOuter);
  EXPECT_GE(qmax[0], 0.9 * vs::kMaxOuter);
  EXPECT_LE(qmax[2], vs::kMaxInner);
  EXPECT_GE(qmax[2], 0.85 * vs::kMaxInner);
}

} // namespace
