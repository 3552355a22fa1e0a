#include "model/trajectory_geometry.h"

#include <algorithm>
#include <cmath>

#include "model/air_data.h"
#include "model/rotation.h"

namespace rlvsim {

GroundRange ground_range(double lat0, double lon0, double azimuth, double lat, double lon, double R) {
  return GroundTrack(lat0, lon0, azimuth, R).range(lat, lon);
}

GroundTrack::GroundTrack(double lat0, double lon0, double azimuth, double R) : lon0_(lon0), radius_m_(R) {
  // Unit vectors in the Earth frame turned by -lon0 about the pole (the
  // launch meridian in the x-z plane): L the launch point, T the launch
  // azimuth's direction there (cos A north + sin A east), right = T x L.
  const double sin_lat0 = std::sin(lat0), cos_lat0 = std::cos(lat0);
  const Eigen::Vector3d north(-sin_lat0, 0.0, cos_lat0);
  const Eigen::Vector3d east(0.0, 1.0, 0.0);
  launch_ = Eigen::Vector3d(cos_lat0, 0.0, sin_lat0);
  along_ = std::cos(azimuth) * north + std::sin(azimuth) * east;
  right_ = along_.cross(launch_);
}

GroundRange GroundTrack::range(double lat, double lon) const {
  // The right spherical triangle of the file comment in vectors: with P the
  // sub-vehicle point, cos d = P.L, sin d cos(b - A) = P.T, sin d sin(b - A) =
  // P.right. Two sine-cosine pairs, an atan2 and an asin against the
  // haversine and bearing's eleven calls; it runs twice an output row.
  const double sin_lat = std::sin(lat), cos_lat = std::cos(lat);
  const double dlon = lon - lon0_;
  const Eigen::Vector3d P(cos_lat * std::cos(dlon), cos_lat * std::sin(dlon), sin_lat);
  const double x = std::asin(std::clamp(P.dot(right_), -1.0, 1.0));
  const double s = std::atan2(P.dot(along_), P.dot(launch_));
  return {radius_m_ * s, radius_m_ * x};
}

double flight_path_angle(const Eigen::Vector3d& v_ned) {
  const double v = v_ned.norm();
  return v > 0.0 ? std::asin(std::clamp(-v_ned.z() / v, -1.0, 1.0)) : 0.0;
}

double velocity_heading(const Eigen::Vector3d& v_ned) { return std::atan2(v_ned.y(), v_ned.x()); }

double bank_angle(const Eigen::Matrix3d& C_ned_to_body, double alpha_rad, double beta_rad) {
  const Eigen::Matrix3d C_ned_to_wind = C_body_to_wind(alpha_rad, beta_rad) * C_ned_to_body;
  return roll321_from_dcm(C_ned_to_wind);
}

}  // namespace rlvsim
