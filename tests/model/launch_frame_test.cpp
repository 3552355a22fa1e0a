// The launch-point inertial frame of paper section 2.3. Truth: its definition.
// At latitude 0, longitude 0 (ECI x axis through the launch point) with an
// azimuth of 90 deg (due east): X_L = +X_eci (up), Z_L = +Y_eci (east), and
// Y_L = Z_L x X_L = -Z_eci (south). The frame is orthonormal and
// right-handed at any latitude and azimuth; a point 1 km up lies at
// (1000, 0, 0) in LPI. Tolerance 1e-12: round-off on unit vectors.

#include <doctest/doctest.h>

#include <numbers>

#include "model/ellipsoid.h"
#include "model/launch_frame.h"

using namespace rlvsim;

TEST_CASE("at the equator and Greenwich, due east, LPI axes are up, south, east") {
  const LaunchFrame f(Eigen::Vector3d(6378137.0, 0, 0), 0.0, 0.0, std::numbers::pi / 2);
  const Eigen::Matrix3d& C = f.C_eci_to_lpi();
  CHECK((C.row(0) - Eigen::RowVector3d(1, 0, 0)).norm() < 1e-12);
  CHECK((C.row(1) - Eigen::RowVector3d(0, 0, -1)).norm() < 1e-12);
  CHECK((C.row(2) - Eigen::RowVector3d(0, 1, 0)).norm() < 1e-12);
  CHECK((f.position_lpi(Eigen::Vector3d(6379137.0, 0, 0)) - Eigen::Vector3d(1000, 0, 0)).norm() < 1e-9);
}

TEST_CASE("the launch frame at Sriharikota is orthonormal, right-handed, with X along the ellipsoid normal") {
  EarthConstants earth;
  const Ellipsoid ellipsoid(earth);
  const double lat = 13.72 * std::numbers::pi / 180, lon = 80.23 * std::numbers::pi / 180;
  const Eigen::Vector3d r0 = ellipsoid.ecef_from_geodetic({lat, lon, 0.0});
  const LaunchFrame f(r0, lat, lon, 100.0 * std::numbers::pi / 180);
  const Eigen::Matrix3d& C = f.C_eci_to_lpi();
  CHECK((C * C.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-12);
  CHECK(std::abs(C.determinant() - 1.0) < 1e-12);
  const Eigen::Vector3d r_up = ellipsoid.ecef_from_geodetic({lat, lon, 1000.0});
  CHECK((f.position_lpi(r_up) - Eigen::Vector3d(1000, 0, 0)).norm() < 1e-6);
}
