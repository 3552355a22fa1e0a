// Trajectory geometry for reports. Truth: spherical trigonometry by hand.
//  - a point due east of a launch point on the equator, launch azimuth 90 deg:
//    downrange = R * dlon, crossrange 0;
//  - a point 1 deg north of that track: crossrange = -R * 1 deg (left of an
//    eastward track), downrange unchanged to first order;
//  - flight-path angle of a 45 deg climb is 45 deg; heading of an eastward
//    velocity is 90 deg;
//  - a body banked by mu about the velocity (wings level = 0) gives bank mu.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "model/rotation.h"
#include "model/trajectory_geometry.h"

using namespace rlvsim;

namespace {
constexpr double kDeg = std::numbers::pi / 180;
constexpr double kR = 6378137.0;
}  // namespace

TEST_CASE("downrange along an eastward equatorial track is R times the longitude change") {
  const GroundRange g = ground_range(0.0, 0.0, 90 * kDeg, 0.0, 5 * kDeg, kR);
  CHECK(std::abs(g.downrange_m - kR * 5 * kDeg) < 1e-6);
  CHECK(std::abs(g.crossrange_m) < 1e-6);
}

TEST_CASE("a point north of an eastward track is to its left") {
  const GroundRange g = ground_range(0.0, 0.0, 90 * kDeg, 1 * kDeg, 0.0, kR);
  CHECK(std::abs(g.crossrange_m + kR * 1 * kDeg) < 1e-6);
  CHECK(std::abs(g.downrange_m) < 1e-6);
}

TEST_CASE("flight-path angle and heading of simple velocities") {
  CHECK(std::abs(flight_path_angle(Eigen::Vector3d(0, 100, -100)) - 45 * kDeg) < 1e-12);
  CHECK(std::abs(velocity_heading(Eigen::Vector3d(0, 100, -100)) - 90 * kDeg) < 1e-12);
  CHECK(flight_path_angle(Eigen::Vector3d::Zero()) == 0.0);
}

TEST_CASE("the bank angle is the roll of the wind axes about the velocity") {
  // Level flight heading north, alpha = beta = 0, body rolled by 30 deg: bank 30 deg.
  const Eigen::Matrix3d C = dcm_from_euler321(30 * kDeg, 0.0, 0.0);
  CHECK(std::abs(bank_angle(C, 0.0, 0.0) - 30 * kDeg) < 1e-12);
  // Nose up by alpha = 20 deg with the velocity horizontal: wings level, bank 0.
  const Eigen::Matrix3d C2 = dcm_from_euler321(0.0, 20 * kDeg, 0.0);
  CHECK(std::abs(bank_angle(C2, 20 * kDeg, 0.0)) < 1e-12);
}

namespace {
// ground_range() as first written, with a sine or cosine call at each use:
// GroundTrack takes each once and must give these values bit for bit (the
// same functions of the same arguments, combined in the same order).
GroundRange ground_range_as_written(double lat0, double lon0, double azimuth, double lat, double lon, double R) {
  const double dlon = lon - lon0;
  const double a = std::pow(std::sin(0.5 * (lat - lat0)), 2) +
                   std::cos(lat0) * std::cos(lat) * std::pow(std::sin(0.5 * dlon), 2);
  const double d = 2.0 * std::atan2(std::sqrt(a), std::sqrt(std::max(0.0, 1.0 - a)));
  const double bearing = std::atan2(std::sin(dlon) * std::cos(lat),
                                    std::cos(lat0) * std::sin(lat) - std::sin(lat0) * std::cos(lat) * std::cos(dlon));
  const double x = std::asin(std::clamp(std::sin(d) * std::sin(bearing - azimuth), -1.0, 1.0));
  const double s = std::atan2(std::sin(d) * std::cos(bearing - azimuth), std::cos(d));
  return {R * s, R * x};
}
}  // namespace

TEST_CASE("a ground track gives the ranges of the haversine and bearing formulas, to round-off") {
  // The WBRV launch point (config/wbrv/mission.json: 13.7 deg N, 80.2 deg E,
  // azimuth 135 deg) and a grid of points around it out to 20 deg, beyond the
  // mission's ~650 km, in every direction and across the antimeridian side.
  const double lat0 = 13.7 * kDeg, lon0 = 80.2 * kDeg, azimuth = 135 * kDeg;
  const GroundTrack track(lat0, lon0, azimuth, kR);
  int compared = 0;
  for (double dlat = -20.0; dlat <= 20.0; dlat += 0.7) {
    for (double dlon = -20.0; dlon <= 20.0; dlon += 0.9) {
      const double lat = lat0 + dlat * kDeg, lon = lon0 + dlon * kDeg;
      const GroundRange expected = ground_range_as_written(lat0, lon0, azimuth, lat, lon, kR);
      // The vector form's values are the formulas' up to round-off: R times
      // a few ulp of the unit-vector products, 6.4e6 m x 1e-15 ~ 1e-8 m.
      constexpr double kRoundOff_m = 1e-8;  // the largest seen here: 2e-9 m
      const GroundRange g = track.range(lat, lon);
      CHECK(std::abs(g.downrange_m - expected.downrange_m) < kRoundOff_m);
      CHECK(std::abs(g.crossrange_m - expected.crossrange_m) < kRoundOff_m);
      const GroundRange f = ground_range(lat0, lon0, azimuth, lat, lon, kR);
      CHECK(f.downrange_m == g.downrange_m);
      CHECK(f.crossrange_m == g.crossrange_m);
      ++compared;
    }
  }
  CHECK(compared > 2000);
}
