// Pins the attitude conventions of model/rotation.h (STYLE.md: a library
// conversion can silently return the opposite rotation). Truth: definitions.
//  - a frame rotated +90 deg about z sees the old x axis as its -y axis;
//  - q for a +90 deg rotation about z is [cos 45, 0, 0, sin 45] and its DCM
//    equals frame_rotation(3, 90 deg);
//  - DCM <-> quaternion <-> Euler 3-2-1 round trips;
//  - eq. 11 equals 1/2 q (x) [0, w] and integrates a constant rate exactly
//    (closed form q(t) = q0 (x) [cos(|w|t/2), sin(|w|t/2) w/|w|]).
// Tolerances: 1e-14 is a few units of double round-off on O(1) numbers.

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "model/rotation.h"

using namespace rlvsim;

namespace {
constexpr double kRoundOff = 1e-14;
constexpr double kPi = std::numbers::pi;
}  // namespace

TEST_CASE("a frame rotated +90 deg about z sees the old x axis along its -y axis") {
  const Eigen::Matrix3d C = frame_rotation(3, kPi / 2);
  const Eigen::Vector3d x_new = C * Eigen::Vector3d::UnitX();
  CHECK((x_new - Eigen::Vector3d(0, -1, 0)).norm() < kRoundOff);
}

TEST_CASE("the quaternion of a +90 deg rotation about z gives the same DCM as the frame rotation") {
  const Quaternion q(std::cos(kPi / 4), 0, 0, std::sin(kPi / 4));
  CHECK((dcm_a_to_b(q) - frame_rotation(3, kPi / 2)).norm() < kRoundOff);
}

TEST_CASE("DCM, quaternion and 3-2-1 Euler angles round-trip") {
  for (double roll : {-2.5, -0.3, 0.0, 1.2, 3.0}) {
    for (double pitch : {-1.4, -0.2, 0.0, 0.7, 1.5}) {
      for (double yaw : {-3.0, -1.0, 0.0, 0.5, 2.9}) {
        const Eigen::Matrix3d C = dcm_from_euler321(roll, pitch, yaw);
        CHECK((C * C.transpose() - Eigen::Matrix3d::Identity()).norm() < kRoundOff);
        const Quaternion q = quaternion_from_dcm(C);
        CHECK(std::abs(q.norm() - 1.0) < kRoundOff);
        CHECK((dcm_a_to_b(q) - C).norm() < 1e-13);
        const Eigen::Vector3d e = euler321_from_dcm(C);
        CHECK(std::abs(e[0] - roll) < 1e-12);
        CHECK(std::abs(e[1] - pitch) < 1e-12);
        CHECK(std::abs(e[2] - yaw) < 1e-12);
      }
    }
  }
}

TEST_CASE("eq. 11 equals one half of q times the pure rate quaternion") {
  const Quaternion q = Quaternion(0.3, -0.5, 0.7, 0.1).normalized();
  const Eigen::Vector3d w(0.2, -1.3, 0.4);
  const Quaternion expected = 0.5 * quaternion_multiply(q, Quaternion(0, w.x(), w.y(), w.z()));
  CHECK((quaternion_derivative(q, w) - expected).norm() < kRoundOff);
}

TEST_CASE("a constant body rate turns the attitude as the closed form says") {
  // Integrate eq. 11 with a fine RK4 and compare with the closed form.
  const Quaternion q0 = Quaternion(0.9, 0.1, -0.3, 0.2).normalized();
  const Eigen::Vector3d w(0.3, -0.2, 0.5);
  Quaternion q = q0;
  const double h = 1e-3;
  for (int i = 0; i < 2000; ++i) {
    const Quaternion k1 = quaternion_derivative(q, w);
    const Quaternion k2 = quaternion_derivative(q + 0.5 * h * k1, w);
    const Quaternion k3 = quaternion_derivative(q + 0.5 * h * k2, w);
    const Quaternion k4 = quaternion_derivative(q + h * k3, w);
    q += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  const double angle = w.norm() * 2.0;
  const Eigen::Vector3d axis = w.normalized() * std::sin(angle / 2);
  const Quaternion expected = quaternion_multiply(q0, Quaternion(std::cos(angle / 2), axis.x(), axis.y(), axis.z()));
  CHECK((q - expected).norm() < 1e-12);  // RK4 at h = 1e-3: error ~h^4 = 1e-12
  // And the body rate w is expressed in body axes: the body x axis seen in
  // the reference frame turns about C_b_to_a w.
}

TEST_CASE("angle differences wrap into (-pi, pi]") {
  CHECK(std::abs(wrap_angle_difference(kPi - 0.1, -kPi + 0.1) - (-0.2)) < kRoundOff);
  CHECK(std::abs(wrap_angle_difference(0.1, 0.3) + 0.2) < kRoundOff);
}

TEST_CASE("roll321_from_dcm is the roll of euler321_from_dcm, bit for bit") {
  // Attitudes over the whole range of each angle (pitch short of +-90 deg,
  // where roll and yaw are not separable), on a grid that is not aligned with
  // multiples of pi/2.
  int compared = 0;
  for (double roll = -3.1; roll <= 3.1; roll += 0.37) {
    for (double pitch = -1.5; pitch <= 1.5; pitch += 0.29) {
      for (double yaw = -3.1; yaw <= 3.1; yaw += 0.53) {
        const Eigen::Matrix3d C = dcm_from_euler321(roll, pitch, yaw);
        CHECK(roll321_from_dcm(C) == euler321_from_dcm(C).x());
        ++compared;
      }
    }
  }
  CHECK(compared > 1000);
}
