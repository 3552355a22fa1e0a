#pragma once
// Derived trajectory quantities for reports (paper section 4): downrange and
// crossrange from the launch point along the launch azimuth, flight-path
// angle, heading and bank angle.
//
// Downrange/crossrange are measured on a sphere of radius R (the equatorial
// radius; the difference to the ellipsoid is < 0.3 % at these ranges): with
// the launch point L, the current sub-vehicle point P, the great-circle
// central angle d between them and the bearing b from L to P,
//   crossrange angle  x = asin(sin d sin(b - A))   (positive to the right of the track)
//   downrange angle   s = atan2(sin d cos(b - A), cos d)
// Flight-path angle gamma = asin(-v_down / |v|) of the Earth-relative velocity.
// Bank angle mu: the roll angle of the wind axes w.r.t. the local horizon,
// i.e. the roll of the 3-2-1 Euler angles (heading chi, gamma, mu) of
// C_ned_to_wind = C_body_to_wind(alpha, beta) C_ned_to_body.

#include <Eigen/Dense>

namespace rlvsim {

struct GroundRange {
  double downrange_m = 0.0;   ///< [m] along the launch azimuth's great circle
  double crossrange_m = 0.0;  ///< [m] right of it (positive to the right of the track)
};

/// Geodetic latitudes are used as spherical coordinates (documented approximation).
GroundRange ground_range(double launch_latitude_rad, double launch_longitude_rad, double launch_azimuth_rad,
                         double latitude_rad, double longitude_rad, double radius_m);

/// ground_range() from one launch point and azimuth: the same triangle in
/// unit vectors, prepared once (the output takes two ranges a row). The
/// values are those of the formulas above up to round-off (R times a few
/// ulp, tests/model/trajectory_geometry_test.cpp).
class GroundTrack {
 public:
  GroundTrack(double launch_latitude_rad, double launch_longitude_rad, double launch_azimuth_rad, double radius_m);
  GroundRange range(double latitude_rad, double longitude_rad) const;

 private:
  double lon0_, radius_m_;
  Eigen::Vector3d launch_, along_, right_;  ///< [-] unit vectors, launch meridian in the x-z plane
};

/// [rad] flight-path angle of an Earth-relative NED velocity (0 if at rest).
double flight_path_angle(const Eigen::Vector3d& v_ned);

/// [rad] heading (from north towards east) of an Earth-relative NED velocity.
double velocity_heading(const Eigen::Vector3d& v_ned);

/// [rad] bank angle mu of the wind axes about the air-relative velocity.
double bank_angle(const Eigen::Matrix3d& C_ned_to_body, double alpha_rad, double beta_rad);

}  // namespace rlvsim
