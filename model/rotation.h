#pragma once
// Attitude conventions of rlvsim, pinned once (and by tests/model/rotation_test.cpp).
//
// Quaternions are scalar-first Eigen::Vector4d [q0, q1, q2, q3] (never Eigen's
// x,y,z,w coeffs()). q_a_to_b is the attitude of frame b relative to frame a:
// the Hamilton quaternion that rotates b-axis components into a-axis components,
//   v_a = q (x) [0, v_b] (x) q*,
// so that the kinematics of the paper's eq. 11 hold with omega in b axes:
//   qdot = 1/2 [E(q)] omega_b = 1/2 q (x) [0, omega_b].
// The direction-cosine matrix that takes a-axis components to b-axis
// components is C_a_to_b = dcm_a_to_b(q_a_to_b) (the transpose of the
// Hamilton rotation matrix of q).
//
// Euler angles are the 3-2-1 (yaw psi, pitch theta, roll phi) sequence of
// frame rotations: C_ned_to_body = R1(phi) R2(theta) R3(psi), where Rk(x)
// is the frame rotation by x about axis k (paper eq. 10 describes the same angles).

#include <Eigen/Dense>

namespace rlvsim {

using Quaternion = Eigen::Vector4d;  ///< scalar first [q0, q1, q2, q3]

/// Frame rotation about axis k (1, 2, 3) by angle x: components in the old
/// frame -> components in the new frame.
Eigen::Matrix3d frame_rotation(int axis, double angle_rad);

/// C_a_to_b from q_a_to_b (q need not be normalised: it is normalised here).
Eigen::Matrix3d dcm_a_to_b(const Quaternion& q_a_to_b);

/// q_a_to_b from C_a_to_b (Shepperd's method), with q0 >= 0.
Quaternion quaternion_from_dcm(const Eigen::Matrix3d& C_a_to_b);

/// Hamilton product p (x) q.
Quaternion quaternion_multiply(const Quaternion& p, const Quaternion& q);

/// Paper eq. 11: qdot = 1/2 [E(q)] omega, omega the rate of b w.r.t. a in b axes.
Quaternion quaternion_derivative(const Quaternion& q_a_to_b, const Eigen::Vector3d& omega_b);

/// 3-2-1 Euler angles [roll, pitch, yaw] of C_a_to_b (yaw in (-pi, pi]).
Eigen::Vector3d euler321_from_dcm(const Eigen::Matrix3d& C_a_to_b);

/// The roll of euler321_from_dcm() alone (the same value, bit for bit),
/// without the pitch and yaw a caller does not need.
double roll321_from_dcm(const Eigen::Matrix3d& C_a_to_b);

/// Whether an evaluation computes Euler angles that only the output reads
/// (FlightEnvironment::evaluate, Ins::sensed): a right-hand side or root
/// function that writes no output row skips their asin and two atan2.
enum class EulerAngles { kCompute, kSkip };

/// C_a_to_b = R1(roll) R2(pitch) R3(yaw).
Eigen::Matrix3d dcm_from_euler321(double roll_rad, double pitch_rad, double yaw_rad);

/// Skew-symmetric matrix [v x] with [v x] w = v x w.
Eigen::Matrix3d skew(const Eigen::Vector3d& v);

/// Angle difference a - b wrapped to (-pi, pi].
double wrap_angle_difference(double a_rad, double b_rad);

}  // namespace rlvsim
