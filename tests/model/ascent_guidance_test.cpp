// Open-loop ascent guidance (paper section 3.10, model/ascent_guidance.h).
// Truth: hand calculations and definitions.
//  - Linear interpolation of a steering table between two breakpoints (the
//    midpoint value is the mean), held constant beyond the ends.
//  - At pitch 90 deg body x is the local up of the launch point, the ellipsoid
//    normal (cos phi cos lambda, cos phi sin lambda, sin phi) in ECEF = ECI at
//    the epoch; at pitch theta and yaw 90 deg body x is cos theta east +
//    sin theta up with east = (-sin lambda, cos lambda, 0), and the right wing
//    (body y) points south, -north = (sin phi cos lambda, sin phi sin lambda, -cos phi).
//  - The relabelling of LPI as launch NED equals the NED frame of the launch
//    point (both are defined by the same axes: section 2.3 and model/ellipsoid.h).
// Tolerance 1e-12: double round-off on unit vectors and O(1) angles.

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "model/ascent_guidance.h"
#include "model/ellipsoid.h"
#include "model/launch_frame.h"

using namespace rlvsim;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kTol = 1e-12;  // round-off on unit vectors and O(1) angles

// Sriharikota, the WBRV launch site (hex01_public_facts.csv: 13.72 N, 80.23 E).
const double kLat = 13.72 * kDeg;
const double kLon = 80.23 * kDeg;

Table angle_vs_time(const char* name, std::vector<double> t, std::vector<double> deg) {
  for (double& v : deg) v *= kDeg;
  return Table(name, {TableAxis{"time_since_liftoff_s", std::move(t), EdgePolicy::kClamp}}, std::move(deg));
}

/// Vertical to 6 s, 60 deg at 30 s, due east, wings level.
AscentGuidanceParameters simple_program() {
  AscentGuidanceParameters p;
  p.schedule = SteeringSchedule::kTimeSinceLiftoff;
  p.vertical_rise_end = 6.0;
  p.pitch_rad = angle_vs_time("pitch", {0.0, 6.0, 30.0}, {90.0, 90.0, 60.0});
  p.yaw_rad = angle_vs_time("yaw", {0.0, 30.0}, {90.0, 90.0});
  p.roll_rad = angle_vs_time("roll", {0.0, 30.0}, {0.0, 0.0});
  return p;
}

LaunchFrame sriharikota(double azimuth_rad) {
  const Ellipsoid ellipsoid{EarthConstants{}};
  return LaunchFrame(ellipsoid.ecef_from_geodetic({kLat, kLon, 0.0}), kLat, kLon, azimuth_rad);
}

}  // namespace

TEST_CASE("the steering table interpolates linearly between breakpoints and holds beyond its end") {
  const AscentGuidance g(simple_program());
  // Hand: halfway from (6 s, 90 deg) to (30 s, 60 deg) is 18 s, 75 deg.
  const SteeringAngles a = g.steering_angles(18.0, 0.0, AscentGuidanceMode::kPitchProgram);
  CHECK(std::abs(a.pitch_rad - 75.0 * kDeg) < kTol);
  CHECK(std::abs(a.yaw_rad - 90.0 * kDeg) < kTol);
  CHECK(std::abs(a.roll_rad) < kTol);
  CHECK(std::abs(g.steering_angles(100.0, 0.0, AscentGuidanceMode::kPitchProgram).pitch_rad - 60.0 * kDeg) < kTol);
}

TEST_CASE("pitch 90 deg puts body x along the local up of the launch point") {
  const AscentGuidance g(simple_program());
  const Eigen::Matrix3d C = g.C_eci_to_body_commanded(3.0, 50.0, sriharikota(90.0 * kDeg),
                                                        AscentGuidanceMode::kVerticalRise);
  const Eigen::Vector3d x_body_eci = C.transpose() * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d up(std::cos(kLat) * std::cos(kLon), std::cos(kLat) * std::sin(kLon), std::sin(kLat));
  CHECK((x_body_eci - up).norm() < kTol);
}

TEST_CASE("at pitch 60 deg due east body x is 60 deg above the horizon towards east and the right wing points south") {
  const AscentGuidance g(simple_program());
  const Eigen::Matrix3d C = g.C_eci_to_body_commanded(30.0, 3000.0, sriharikota(90.0 * kDeg),
                                                        AscentGuidanceMode::kPitchProgram);
  const Eigen::Vector3d up(std::cos(kLat) * std::cos(kLon), std::cos(kLat) * std::sin(kLon), std::sin(kLat));
  const Eigen::Vector3d east(-std::sin(kLon), std::cos(kLon), 0.0);
  const Eigen::Vector3d south(std::sin(kLat) * std::cos(kLon), std::sin(kLat) * std::sin(kLon), -std::cos(kLat));
  const double theta = 60.0 * kDeg;
  CHECK((C.transpose() * Eigen::Vector3d::UnitX() - (std::cos(theta) * east + std::sin(theta) * up)).norm() < kTol);
  CHECK((C.transpose() * Eigen::Vector3d::UnitY() - south).norm() < kTol);
}

TEST_CASE("launch NED relabelled from LPI is the NED frame of the launch point for any azimuth") {
  for (double azimuth_deg : {90.0, 100.0, 225.0}) {
    const LaunchFrame f = sriharikota(azimuth_deg * kDeg);
    const Eigen::Matrix3d C_eci_to_ned =
        AscentGuidance::C_lpi_to_launch_ned(f.azimuth_rad()) * f.C_eci_to_lpi();
    CHECK((C_eci_to_ned - Ellipsoid::C_ecef_to_ned(kLat, kLon)).norm() < kTol);
  }
}

TEST_CASE("the vertical rise holds the table's attitude at its end and its g-function crosses zero there") {
  AscentGuidanceParameters p = simple_program();
  // A table that is not vertical before 6 s: the vertical-rise mode ignores it.
  p.pitch_rad = angle_vs_time("pitch", {0.0, 6.0, 30.0}, {80.0, 90.0, 60.0});
  const AscentGuidance g(p);
  CHECK(std::abs(g.steering_angles(2.0, 10.0, AscentGuidanceMode::kVerticalRise).pitch_rad - 90.0 * kDeg) < kTol);
  // Hand: 80 + (90 - 80) * 2/6 deg at 2 s in the pitch program.
  CHECK(std::abs(g.steering_angles(2.0, 10.0, AscentGuidanceMode::kPitchProgram).pitch_rad -
                 (80.0 + 10.0 * 2.0 / 6.0) * kDeg) < kTol);
  CHECK(g.g_end_of_vertical_rise(2.0, 10.0) == doctest::Approx(-4.0));
  CHECK(g.g_end_of_vertical_rise(6.0, 10.0) == 0.0);
  CHECK(g.g_end_of_vertical_rise(8.0, 10.0) == doctest::Approx(2.0));
  // Continuity at the switch: both modes give the same attitude at 6 s.
  CHECK((g.C_launch_ned_to_body(6.0, 0.0, AscentGuidanceMode::kVerticalRise) -
         g.C_launch_ned_to_body(6.0, 0.0, AscentGuidanceMode::kPitchProgram)).norm() < kTol);
}

TEST_CASE("an altitude schedule reads the table at the altitude and ignores the time") {
  AscentGuidanceParameters p;
  p.schedule = SteeringSchedule::kAltitude;
  p.vertical_rise_end = 200.0;
  auto vs_h = [](const char* name, std::vector<double> deg) {
    for (double& v : deg) v *= kDeg;
    return Table(name, {TableAxis{"altitude_m", {200.0, 10200.0}, EdgePolicy::kClamp}}, std::move(deg));
  };
  p.pitch_rad = vs_h("pitch", {90.0, 50.0});
  p.yaw_rad = vs_h("yaw", {90.0, 90.0});
  p.roll_rad = vs_h("roll", {0.0, 0.0});
  const AscentGuidance g(p);
  // Hand: a quarter of the way (2700 m) from 90 to 50 deg is 80 deg, whatever the time.
  CHECK(std::abs(g.steering_angles(1.0, 2700.0, AscentGuidanceMode::kPitchProgram).pitch_rad - 80.0 * kDeg) < kTol);
  CHECK(std::abs(g.steering_angles(99.0, 2700.0, AscentGuidanceMode::kPitchProgram).pitch_rad - 80.0 * kDeg) < kTol);
  CHECK(g.g_end_of_vertical_rise(99.0, 150.0) == doctest::Approx(-50.0));
}

TEST_CASE("a steering table with two axes is rejected, naming the table") {
  AscentGuidanceParameters p = simple_program();
  p.yaw_rad = Table("yaw2d", {TableAxis{"t", {0.0, 1.0}, EdgePolicy::kClamp}, TableAxis{"h", {0.0, 1.0}, EdgePolicy::kClamp}},
                    {0.0, 0.0, 0.0, 0.0});
  CHECK_THROWS_WITH_AS(AscentGuidance{p}, doctest::Contains("yaw2d"), std::invalid_argument);
}
