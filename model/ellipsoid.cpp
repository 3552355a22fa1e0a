#include "model/ellipsoid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rlvsim {

namespace {

void require_outside_centre_region(const Eigen::Vector3d& r, const char* where) {
  const double r_norm_m = r.norm();
  if (!(r_norm_m >= Ellipsoid::kMinimumRadius_m)) {
    throw std::domain_error(std::string("Ellipsoid::") + where + ": position is " +
                            std::to_string(r_norm_m) + " m from the Earth's centre, below " +
                            std::to_string(Ellipsoid::kMinimumRadius_m) +
                            " m, where latitude and altitude are not defined");
  }
}

}  // namespace

Ellipsoid::Ellipsoid(const EarthConstants& earth) {
  if (!(earth.equatorial_radius_m > 0.0)) {
    throw std::invalid_argument("Ellipsoid: /earth equatorial_radius_m must be > 0, got " +
                                std::to_string(earth.equatorial_radius_m));
  }
  if (!(earth.flattening >= 0.0 && earth.flattening < 1.0)) {
    throw std::invalid_argument(
        "Ellipsoid: /earth flattening must be in [0, 1) (0 = sphere, oblate only), got " +
        std::to_string(earth.flattening));
  }
  a_m_ = earth.equatorial_radius_m;
  b_m_ = earth.polar_radius_m();
  e2_ = earth.eccentricity_squared();
  e4_ = e2_ * e2_;
  one_minus_e2_ = 1.0 - e2_;
}

Eigen::Vector3d Ellipsoid::ecef_from_geodetic(const Geodetic& geodetic) const {
  const double sin_lat = std::sin(geodetic.latitude_rad);
  const double cos_lat = std::cos(geodetic.latitude_rad);
  // [m] prime-vertical radius of curvature N
  const double n_m = a_m_ / std::sqrt(1.0 - e2_ * sin_lat * sin_lat);
  const double r_axis_m = (n_m + geodetic.altitude_m) * cos_lat;  // distance from Z axis
  return {r_axis_m * std::cos(geodetic.longitude_rad), r_axis_m * std::sin(geodetic.longitude_rad),
          (n_m * one_minus_e2_ + geodetic.altitude_m) * sin_lat};
}

Ellipsoid::Geodetic Ellipsoid::geodetic_from_ecef(const Eigen::Vector3d& r_ecef) const {
  require_outside_centre_region(r_ecef, "geodetic_from_ecef");
  const double x_m = r_ecef.x();
  const double y_m = r_ecef.y();
  const double z_m = r_ecef.z();
  const double r_axis_m = std::hypot(x_m, y_m);  // distance from the Z axis

  Geodetic out;
  out.longitude_rad = (x_m == 0.0 && y_m == 0.0) ? 0.0 : std::atan2(y_m, x_m);

  // Vermeille (2011), in the normalised variables p, q, r of that paper.
  const double p = (r_axis_m / a_m_) * (r_axis_m / a_m_);
  const double q = one_minus_e2_ * (z_m / a_m_) * (z_m / a_m_);
  const double r = (p + q - e4_) / 6.0;

  if (e4_ * q == 0.0 && r <= 0.0) {
    // On the equatorial plane inside the evolute (|r| < e^2 a): the general
    // formulas give 0/0. Limit z -> 0: the nearest foot points lie at
    // cos(phi) ~ sqrt(p), sin(phi) ~ sqrt((e^4 - p) / (1 - e^2)), h = -N (1 - e^2).
    const double sin_scaled = std::sqrt(std::max(0.0, e4_ - p) / one_minus_e2_);
    const double cos_scaled = std::sqrt(p);
    out.latitude_rad = std::copysign(std::atan2(sin_scaled, cos_scaled), z_m);
    out.altitude_m = -a_m_ * one_minus_e2_ * std::hypot(sin_scaled, cos_scaled) / e2_;
    return out;
  }

  // Largest real root u of Vermeille's cubic. disc >= 0 outside the evolute.
  const double s = e4_ * p * q / 4.0;
  const double r2 = r * r;
  const double r3 = r2 * r;
  const double disc = s * (2.0 * r3 + s);
  double u = r;
  if (disc >= 0.0) {
    // Cube root of s + r^3 +- sqrt(disc), sign chosen to avoid cancellation;
    // the other sign gives r^2 / t, so u = r + t + r^2 / t is unchanged.
    double t3 = s + r3;
    t3 += (t3 < 0.0) ? -std::sqrt(disc) : std::sqrt(disc);
    const double t = std::cbrt(t3);
    u += t + (t != 0.0 ? r2 / t : 0.0);
  } else {
    // Inside the evolute (implies r < 0): three real roots, trigonometric form.
    const double angle = std::atan2(std::sqrt(-disc), -(s + r3));
    u += 2.0 * r * std::cos(angle / 3.0);
  }
  const double v = std::sqrt(u * u + e4_ * q);
  const double u_plus_v = (u < 0.0) ? e4_ * q / (v - u) : u + v;  // no cancellation
  const double w = std::max(0.0, e2_ * (u_plus_v - q) / (2.0 * v));
  const double k = u_plus_v / (std::sqrt(u_plus_v + w * w) + w);  // > 0 here
  // Geodetic latitude from tan(phi) = z (k + e^2) / (k r_axis) without a
  // division by r_axis (0 on the polar axis).
  out.latitude_rad = std::atan2(z_m / k, r_axis_m / (k + e2_));
  const double d_m = k * r_axis_m / (k + e2_);
  out.altitude_m = (1.0 - one_minus_e2_ / k) * std::hypot(d_m, z_m);
  return out;
}

double Ellipsoid::geocentric_latitude(const Eigen::Vector3d& r_ecef) const {
  require_outside_centre_region(r_ecef, "geocentric_latitude");
  // eq. 12, first part, phi = asin(Z / r), written with atan2 for accuracy near +-pi/2.
  return std::atan2(r_ecef.z(), std::hypot(r_ecef.x(), r_ecef.y()));
}

double Ellipsoid::geodetic_from_geocentric_latitude(double geocentric_latitude_rad) const {
  // eq. 12: tan(phi_D) = (R_E / R_P)^2 tan(phi).
  return std::atan2(a_m_ * a_m_ * std::sin(geocentric_latitude_rad),
                    b_m_ * b_m_ * std::cos(geocentric_latitude_rad));
}

double Ellipsoid::radius_at_geocentric_latitude(double geocentric_latitude_rad) const {
  // eq. 13
  const double sin_phi = std::sin(geocentric_latitude_rad);
  const double axis_ratio_sq = (a_m_ / b_m_) * (a_m_ / b_m_);
  return a_m_ / std::sqrt(1.0 + (axis_ratio_sq - 1.0) * sin_phi * sin_phi);
}

double Ellipsoid::altitude_above_ellipsoid_paper(const Eigen::Vector3d& r_ecef) const {
  require_outside_centre_region(r_ecef, "altitude_above_ellipsoid_paper");
  // eq. 13: h = r - R_phi
  return r_ecef.norm() - radius_at_geocentric_latitude(geocentric_latitude(r_ecef));
}

Eigen::Matrix3d Ellipsoid::C_ecef_to_ned(double geodetic_latitude_rad, double longitude_rad) {
  const double sin_lat = std::sin(geodetic_latitude_rad);
  const double cos_lat = std::cos(geodetic_latitude_rad);
  const double sin_lon = std::sin(longitude_rad);
  const double cos_lon = std::cos(longitude_rad);
  Eigen::Matrix3d C_ecef_to_ned;
  C_ecef_to_ned << -sin_lat * cos_lon, -sin_lat * sin_lon, cos_lat,  // north
      -sin_lon, cos_lon, 0.0,                                          // east
      -cos_lat * cos_lon, -cos_lat * sin_lon, -sin_lat;                // down
  return C_ecef_to_ned;
}

Eigen::Matrix3d Ellipsoid::C_eci_to_ecef(double earth_rotation_angle_rad) {
  // eq. 14: the ECEF axes are the ECI axes turned by +Omega_E t about Z.
  const double c = std::cos(earth_rotation_angle_rad);
  const double s = std::sin(earth_rotation_angle_rad);
  Eigen::Matrix3d C_eci_to_ecef;
  C_eci_to_ecef << c, s, 0.0,  //
      -s, c, 0.0,                //
      0.0, 0.0, 1.0;
  return C_eci_to_ecef;
}

}  // namespace rlvsim
