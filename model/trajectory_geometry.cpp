#include "model/trajectory_geometry.h"

#include <algorithm>
#include <cmath>

#include "model/air_data.h"
#include "model/rotation.h"

namespace rlvsim {

GroundRange ground_range(double lat0, double lon0, double azimuth, double lat, double lon, double R) {
  return GroundTrack(lat0, lon0, azimuth, R).range(lat, lon);
}

GroundTrack::GroundTrack(double lat0, double lon0, double azimuth, double R)
    : lat0_(lat0), lon0_(lon0), azimuth_(azimuth), radius_m_(R), sin_lat0_(std::sin(lat0)), cos_lat0_(std::cos(lat0)) {}

GroundRange GroundTrack::range(double lat, double lon) const {
  const double dlon = lon - lon0_;
  // Each sine and cosine once (the values of the formulas as written with
  // repeated calls: the same functions of the same arguments).
  const double sin_lat = std::sin(lat), cos_lat = std::cos(lat);
  const double sin_dlon = std::sin(dlon), cos_dlon = std::cos(dlon);
  // Central angle (haversine, accurate for small distances) and initial bearing.
  const double a = std::pow(std::sin(0.5 * (lat - lat0_)), 2) + cos_lat0_ * cos_lat * std::pow(std::sin(0.5 * dlon), 2);
  const double d = 2.0 * std::atan2(std::sqrt(a), std::sqrt(std::max(0.0, 1.0 - a)));
  const double bearing = std::atan2(sin_dlon * cos_lat, cos_lat0_ * sin_lat - sin_lat0_ * cos_lat * cos_dlon);
  const double sin_d = std::sin(d);
  const double x = std::asin(std::clamp(sin_d * std::sin(bearing - azimuth_), -1.0, 1.0));
  // Right spherical triangle: cos d = cos s cos x; sign of s from cos(bearing - azimuth).
  const double s = std::atan2(sin_d * std::cos(bearing - azimuth_), std::cos(d));
  return {radius_m_ * s, radius_m_ * x};
}

double flight_path_angle(const Eigen::Vector3d& v_ned) {
  const double v = v_ned.norm();
  return v > 0.0 ? std::asin(std::clamp(-v_ned.z() / v, -1.0, 1.0)) : 0.0;
}

double velocity_heading(const Eigen::Vector3d& v_ned) { return std::atan2(v_ned.y(), v_ned.x()); }

double bank_angle(const Eigen::Matrix3d& C_body_from_ned, double alpha_rad, double beta_rad) {
  const Eigen::Matrix3d C_wind_from_ned = C_wind_from_body(alpha_rad, beta_rad) * C_body_from_ned;
  return roll321_from_dcm(C_wind_from_ned);
}

}  // namespace rlvsim
