// trajectory.h: the truth angular motion of the simulation (vs-algorithm.md section 8).
//
// The GSP gimbal angles q = (psi outer about X, theta middle about Y, gamma inner about Z)
// are smooth analytic functions of time, with analytic derivatives, so the body rate
// ω = A(q) q' is exact. The default 600 s ascent-like profile (an assumption; the paper's
// Soyuz-2 telemetry is not available) is documented in algorithm/README.md:
//   - pitch programme: theta from 0 to -70 deg (smoothstep over the whole flight);
//   - roll manoeuvre: psi turns 30 deg around t = 20 s (tanh, peak rate 3.75 deg/s), and
//     back by 20 deg around t = 300 s;
//   - yaw: gamma, a slow +-2 deg swing and a 10 deg step around t = 150 s;
//   - control-like oscillations on every axis: 0.2 to 0.3 deg at 0.33 to 0.47 Hz with a
//     slow amplitude modulation, and 0.02 to 0.03 deg at 1.7 to 2.3 Hz.
#ifndef VS_SIM_TRAJECTORY_H
#define VS_SIM_TRAJECTORY_H

#include <Eigen/Dense>

namespace vssim {

struct AnglesAndRates {
  Eigen::Vector3d q;    // psi, theta, gamma (rad)
  Eigen::Vector3d qdot; // their time derivatives (rad/s)
};

// Ascent: the default profile above. Envelope: a stress profile that sweeps the GSP
// annotations' ranges at rates near the gyros' saturation, for range witnesses (vs-ranges):
// psi and gamma swing +-170 and +-160 deg, theta +-75 deg, with gimbal rates up to 0.08,
// 0.06 and 0.08 rad/s, so |ω| <= 0.22 rad/s (kMaxRate = 0.25) and |theta| < 80 deg.
enum class Profile { Ascent, Envelope };

class Trajectory {
public:
  explicit Trajectory(double duration_s = 600.0, Profile p = Profile::Ascent)
      : duration_(duration_s), profile_(p) {}
  double duration() const { return duration_; }
  Profile profile() const { return profile_; }
  AnglesAndRates at(double t) const;
  // Body rate w.r.t. inertial space in case axes: ω = A(q) q' (spec section 4).
  Eigen::Vector3d rate(double t) const;

private:
  double duration_;
  Profile profile_;
};

// ω = A(q) q' for the X, Y, Z gimbal sequence.
Eigen::Vector3d body_rate(const Eigen::Vector3d &q, const Eigen::Vector3d &qdot);

} // namespace vssim

#endif
