// Direction-cosine-matrix propagation with Premerlani/Bizard orthonormalisation,
// 50 Hz (DCM IMU). R maps body to earth; its entries are direction cosines,
// hence in [-1, 1]. Gyro: 500 deg/s part, +/-8.7 rad/s per axis.
// Step: R <- R (I + [w dt]x); split the orthogonality error between rows 0
// and 1, rebuild row 2 as their cross product, renormalise every row.
// |w| dt <= 0.3, so a row's squared norm before renormalisation is within
// 1 +/- 0.1; [0.8, 1.25] is the assumption.
#include <cmath>
#include "fx/annotate.h"

struct Dcm {
    double R[3][3] FX_RANGE(-1.0, 1.0);
};

struct GyroSample {
    double w[3] FX_RANGE(-8.7, 8.7);   // rad/s
};

FX_KERNEL void dcm_update(Dcm& dcm, const GyroSample& g)
{
    const double dt = 0.02;
    double wx = g.w[0] * dt;
    double wy = g.w[1] * dt;
    double wz = g.w[2] * dt;

    double A[3][3];
    for (int i = 0; i < 3; ++i) {
        double r0 = dcm.R[i][0];
        double r1 = dcm.R[i][1];
        double r2 = dcm.R[i][2];
        A[i][0] = r0 + r1 * wz - r2 * wy;
        A[i][1] = r1 - r0 * wz + r2 * wx;
        A[i][2] = r2 + r0 * wy - r1 * wx;
    }

    double err = 0.0;
    for (int j = 0; j < 3; ++j) {
        err += A[0][j] * A[1][j];
    }
    double B[3][3];
    for (int j = 0; j < 3; ++j) {
        B[0][j] = A[0][j] - 0.5 * err * A[1][j];
        B[1][j] = A[1][j] - 0.5 * err * A[0][j];
    }
    B[2][0] = B[0][1] * B[1][2] - B[0][2] * B[1][1];
    B[2][1] = B[0][2] * B[1][0] - B[0][0] * B[1][2];
    B[2][2] = B[0][0] * B[1][1] - B[0][1] * B[1][0];

    for (int i = 0; i < 3; ++i) {
        double n2 = 0.0;
        for (int j = 0; j < 3; ++j) {
            n2 += B[i][j] * B[i][j];
        }
        double inv = 1.0 / sqrt(fx::range(n2, 0.8, 1.25));
        for (int j = 0; j < 3; ++j) {
            dcm.R[i][j] = B[i][j] * inv;
        }
    }
}

// Added by the fxscale team after the corpus was written: verify draws each entry in
// [-1, 1], which is almost never a rotation (most trials broke the fx::range above and
// were rejected); this turns every draw into one by Gram-Schmidt (FX_DRAW, fx/annotate.h).
FX_DRAW(dcm_update) void rotation_matrix(Dcm& dcm, GyroSample&)
{
    double (&R)[3][3] = dcm.R;
    double n0 = std::sqrt(R[0][0] * R[0][0] + R[0][1] * R[0][1] + R[0][2] * R[0][2]);
    for (int j = 0; j < 3; ++j)
        R[0][j] /= n0;
    const double d = R[1][0] * R[0][0] + R[1][1] * R[0][1] + R[1][2] * R[0][2];
    for (int j = 0; j < 3; ++j)
        R[1][j] -= d * R[0][j];
    double n1 = std::sqrt(R[1][0] * R[1][0] + R[1][1] * R[1][1] + R[1][2] * R[1][2]);
    for (int j = 0; j < 3; ++j)
        R[1][j] /= n1;
    R[2][0] = R[0][1] * R[1][2] - R[0][2] * R[1][1];
    R[2][1] = R[0][2] * R[1][0] - R[0][0] * R[1][2];
    R[2][2] = R[0][0] * R[1][1] - R[0][1] * R[1][0];
}
