#include "model/launch_frame.h"

#include <cmath>

#include "model/ellipsoid.h"

namespace rlvsim {

LaunchFrame::LaunchFrame(const Eigen::Vector3d& r_launch_eci, double geodetic_latitude_rad,
                         double longitude_rad, double azimuth_rad)
    : r_launch_eci_(r_launch_eci), azimuth_rad_(azimuth_rad) {
  const Eigen::Matrix3d C_eci_to_ned = Ellipsoid::C_ecef_to_ned(geodetic_latitude_rad, longitude_rad);
  const Eigen::Vector3d north_eci = C_eci_to_ned.row(0).transpose();
  const Eigen::Vector3d east_eci = C_eci_to_ned.row(1).transpose();
  const Eigen::Vector3d down_eci = C_eci_to_ned.row(2).transpose();
  const Eigen::Vector3d x_l = -down_eci;
  const Eigen::Vector3d z_l = std::cos(azimuth_rad) * north_eci + std::sin(azimuth_rad) * east_eci;
  const Eigen::Vector3d y_l = z_l.cross(x_l);
  C_eci_to_lpi_.row(0) = x_l.transpose();
  C_eci_to_lpi_.row(1) = y_l.transpose();
  C_eci_to_lpi_.row(2) = z_l.transpose();
}

Eigen::Vector3d LaunchFrame::position_lpi(const Eigen::Vector3d& r_eci) const {
  return C_eci_to_lpi_ * (r_eci - r_launch_eci_);
}

}  // namespace rlvsim
