#include "model/rotation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rlvsim {

Eigen::Matrix3d frame_rotation(int axis, double angle_rad) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  Eigen::Matrix3d R;
  switch (axis) {
    case 1: R << 1, 0, 0, 0, c, s, 0, -s, c; break;
    case 2: R << c, 0, -s, 0, 1, 0, s, 0, c; break;
    default: R << c, s, 0, -s, c, 0, 0, 0, 1; break;
  }
  return R;
}

Eigen::Matrix3d dcm_a_to_b(const Quaternion& q_in) {
  const Quaternion q = q_in / q_in.norm();
  const double q0 = q[0], q1 = q[1], q2 = q[2], q3 = q[3];
  // Hamilton rotation matrix R(q) takes b components to a components
  // (C_b_to_a); its transpose is C_a_to_b.
  Eigen::Matrix3d C_b_to_a;
  C_b_to_a << q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, 2 * (q1 * q2 - q0 * q3), 2 * (q1 * q3 + q0 * q2),
      2 * (q1 * q2 + q0 * q3), q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3, 2 * (q2 * q3 - q0 * q1),
      2 * (q1 * q3 - q0 * q2), 2 * (q2 * q3 + q0 * q1), q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3;
  return C_b_to_a.transpose();
}

Quaternion quaternion_from_dcm(const Eigen::Matrix3d& C_a_to_b) {
  const Eigen::Matrix3d R = C_a_to_b.transpose();  // Hamilton matrix C_b_to_a
  const double tr = R.trace();
  // Shepperd: pick the largest of 4 q0^2, 4 q1^2, 4 q2^2, 4 q3^2 for stability.
  const double d[4] = {1 + tr, 1 + 2 * R(0, 0) - tr, 1 + 2 * R(1, 1) - tr, 1 + 2 * R(2, 2) - tr};
  int k = 0;
  for (int i = 1; i < 4; ++i) {
    if (d[i] > d[k]) k = i;
  }
  Quaternion q;
  const double s = 2.0 * std::sqrt(d[k]);  // = 4 q_k
  switch (k) {
    case 0:
      q << s / 4, (R(2, 1) - R(1, 2)) / s, (R(0, 2) - R(2, 0)) / s, (R(1, 0) - R(0, 1)) / s;
      break;
    case 1:
      q << (R(2, 1) - R(1, 2)) / s, s / 4, (R(0, 1) + R(1, 0)) / s, (R(0, 2) + R(2, 0)) / s;
      break;
    case 2:
      q << (R(0, 2) - R(2, 0)) / s, (R(0, 1) + R(1, 0)) / s, s / 4, (R(1, 2) + R(2, 1)) / s;
      break;
    default:
      q << (R(1, 0) - R(0, 1)) / s, (R(0, 2) + R(2, 0)) / s, (R(1, 2) + R(2, 1)) / s, s / 4;
      break;
  }
  if (q[0] < 0) q = -q;
  return q / q.norm();
}

Quaternion quaternion_multiply(const Quaternion& p, const Quaternion& q) {
  Quaternion r;
  r[0] = p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3];
  r[1] = p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2];
  r[2] = p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1];
  r[3] = p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0];
  return r;
}

Quaternion quaternion_derivative(const Quaternion& q, const Eigen::Vector3d& w) {
  // Paper eq. 11, [E] written out row by row.
  Quaternion qdot;
  qdot[0] = 0.5 * (-q[1] * w[0] - q[2] * w[1] - q[3] * w[2]);
  qdot[1] = 0.5 * (q[0] * w[0] - q[3] * w[1] + q[2] * w[2]);
  qdot[2] = 0.5 * (q[3] * w[0] + q[0] * w[1] - q[1] * w[2]);
  qdot[3] = 0.5 * (-q[2] * w[0] + q[1] * w[1] + q[0] * w[2]);
  return qdot;
}

Eigen::Vector3d euler321_from_dcm(const Eigen::Matrix3d& C) {
  const double s_theta = std::clamp(-C(0, 2), -1.0, 1.0);
  const double pitch = std::asin(s_theta);
  const double roll = roll321_from_dcm(C);
  const double yaw = std::atan2(C(0, 1), C(0, 0));
  return {roll, pitch, yaw};
}

double roll321_from_dcm(const Eigen::Matrix3d& C) { return std::atan2(C(1, 2), C(2, 2)); }

Eigen::Matrix3d dcm_from_euler321(double roll, double pitch, double yaw) {
  return frame_rotation(1, roll) * frame_rotation(2, pitch) * frame_rotation(3, yaw);
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0;
  return S;
}

double wrap_angle_difference(double a, double b) {
  double d = std::remainder(a - b, 2.0 * std::numbers::pi);
  if (d <= -std::numbers::pi) d += 2.0 * std::numbers::pi;
  return d;
}

}  // namespace rlvsim
