// PID speed loop for a brushless drive, 1 kHz, with anti-windup.
// Ranges: setpoint and measured speed are shaft speed in rad/s; the motor tops
// out at +/-400 rad/s, so the error is within +/-800 rad/s. The command is a
// normalised duty cycle in [-1, 1]. The integrator (already scaled by ki) is
// clamped to +/-0.8 duty: it may never hold more than the bridge can deliver.
// Anti-windup is twofold: clamping, plus conditional integration (the
// integrator freezes while the output saturates in the direction of the error).
#include <cmath>
#include "fx/annotate.h"

struct PidState {
    double integ FX_RANGE(-0.8, 0.8);          // integral term, duty units
    double prev_err FX_RANGE(-800.0, 800.0);   // error of the previous step, rad/s
};

FX_KERNEL double pid_step(double setpoint FX_RANGE(-400.0, 400.0),
                          double meas FX_RANGE(-400.0, 400.0),
                          PidState& st) FX_RANGE(-1.0, 1.0)
{
    const double kp = 0.004;        // duty per rad/s
    const double ki = 0.02;         // duty per rad
    const double kd = 0.00001;      // duty per rad/s^2
    const double dt = 0.001;        // s
    const double kd_dt = kd / dt;
    const double u_max = 1.0;
    const double i_max = 0.8;

    double err = setpoint - meas;
    double p = kp * err;
    double d = kd_dt * (err - st.prev_err);
    double u = p + st.integ + d;

    if (fabs(u) < u_max || u * err < 0.0) {
        st.integ = fmax(-i_max, fmin(i_max, st.integ + ki * dt * err));
    }
    st.prev_err = err;
    return fmax(-u_max, fmin(u_max, u));
}
