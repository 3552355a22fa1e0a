#pragma once
// Launch-point inertial frame (LPI, paper section 2.3): frozen at the launch
// epoch, origin at the launch point, X_L along the local vertical (up, the
// ellipsoid normal), Z_L along the launch azimuth in the local horizontal
// plane, Y_L = Z_L x X_L completing the right-handed triad.
//
// Because ECI coincides with ECEF at the launch epoch (section 2.2, eq. 14),
// C_eci_to_lpi is built from the launch point's geodetic latitude and
// longitude: with C_ecef_to_ned the local NED frame there and the azimuth A
// measured from north towards east,
//   X_L = -down,  Z_L = cos A north + sin A east,  Y_L = Z_L x X_L.
// The geographic frame of section 2.4 (x north, y east, z completing: down)
// is the NED frame of model/ellipsoid.h.

#include <Eigen/Dense>

namespace rlvsim {

class LaunchFrame {
 public:
  /// r_launch_eci [m]: launch point (at the epoch, ECI = ECEF); latitude
  /// geodetic [rad]; azimuth [rad] from north towards east.
  LaunchFrame(const Eigen::Vector3d& r_launch_eci, double geodetic_latitude_rad, double longitude_rad,
              double azimuth_rad);

  const Eigen::Matrix3d& C_eci_to_lpi() const { return C_eci_to_lpi_; }
  /// [m] position in LPI axes relative to the launch point.
  Eigen::Vector3d position_lpi(const Eigen::Vector3d& r_eci) const;
  /// Velocity components in LPI axes (same vector, other axes).
  Eigen::Vector3d vector_lpi(const Eigen::Vector3d& v_eci) const { return C_eci_to_lpi_ * v_eci; }
  const Eigen::Vector3d& origin_eci() const { return r_launch_eci_; }
  double azimuth_rad() const { return azimuth_rad_; }

 private:
  Eigen::Vector3d r_launch_eci_;
  Eigen::Matrix3d C_eci_to_lpi_;
  double azimuth_rad_;
};

}  // namespace rlvsim
