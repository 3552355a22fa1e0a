#pragma once
// Earth shape: the reference ellipsoid of revolution (paper section 3.3,
// eq. 12-14), geodetic <-> ECEF conversions and the local and Earth-rotation
// frames.
//
// Frames
//   ECEF: Earth-centred, Earth-fixed; X toward (latitude 0, longitude 0), Z
//         along the rotation axis toward the north pole, Y = Z x X.
//   ECI:  Earth-centred inertial, frozen at the launch epoch: it coincides with
//         ECEF at t = 0 and shares its Z axis ever after.
//   NED:  local North-East-Down at a geodetic position; down is the inward
//         ellipsoid normal, north is tangent to the meridian toward the pole.
//
// Equations
//   Geodetic -> ECEF (exact; e.g. EPSG Guidance Note 7-2, method 9602):
//     N = a / sqrt(1 - e^2 sin^2(phi_D))       prime-vertical radius
//     x = (N + h) cos(phi_D) cos(lambda)
//     y = (N + h) cos(phi_D) sin(lambda)
//     z = (N (1 - e^2) + h) sin(phi_D)
//   ECEF -> geodetic: closed form of Vermeille (2011), "An analytical method to
//     transform geocentric into geodetic coordinates", J. Geodesy 85:105-117,
//     exact (no iteration, so no Newton refinement is needed) and free of
//     division by zero at the poles and on the equatorial plane. Inside the
//     evolute of the meridian ellipse (within about e^2 a = 43 km of the
//     centre) it takes the trigonometric root of the cubic, i.e. the nearest
//     of the several foot points. Round trip better than 1e-8 m and 1e-15 rad
//     from -10 km to 1000 km altitude at every latitude, poles included.
//   Paper eq. 12: geocentric latitude phi = asin(Z / |r|);
//     on the surface, phi_D = atan((R_E / R_P)^2 tan(phi)).
//   Paper eq. 13: R_phi = R_E / sqrt(1 + ((R_E / R_P)^2 - 1) sin^2(phi)),
//     h_paper = |r| - R_phi (approximate altitude, see below).
//   Paper eq. 14: Earth rotation angle theta_E = Omega_E t, so the longitude is
//     atan2(Y_eci, X_eci) - Omega_E t and r_ecef = C_eci_to_ecef(theta_E) r_eci.
//
// Parameters (EarthConstants, config /earth/...): equatorial radius a = R_E
//   [m] > 0 and flattening f in [0, 1); f = 0 is a sphere of radius R_E (the
//   "round Earth" of the NESC cases, combined with GravityModel::kPointMass).
//   Only these two members are used here.
//
// Assumptions and limits: oblate (f >= 0) ellipsoid of revolution, no geoid.
//   geodetic_from_ecef, geocentric_latitude and altitude_above_ellipsoid_paper
//   throw std::domain_error for |r| < kMinimumRadius_m (1 km; latitude is
//   undefined at the centre). Between 1 km and the evolute (~43 km) several
//   normals pass through a point and the nearest foot point is returned.
//   On the polar axis the longitude is indeterminate: it is atan2(y, x) of
//   whatever equatorial components remain, 0 if both are exactly zero.

#include <Eigen/Core>

#include "model/earth_constants.h"

namespace rlvsim {

class Ellipsoid {
 public:
  /// A position in geodetic coordinates.
  struct Geodetic {
    double latitude_rad = 0.0;   ///< [rad] geodetic latitude phi_D, in [-pi/2, pi/2]
    double longitude_rad = 0.0;  ///< [rad] longitude east of Greenwich, atan2(y, x), in [-pi, pi]
    double altitude_m = 0.0;     ///< [m] height above the ellipsoid along its normal
  };

  /// [m] below this distance from the centre the inverse conversions throw.
  static constexpr double kMinimumRadius_m = 1000.0;

  /// Throws std::invalid_argument unless R_E > 0 and 0 <= f < 1.
  explicit Ellipsoid(const EarthConstants& earth);

  /// [m] equatorial radius a = R_E.
  double equatorial_radius_m() const { return a_m_; }
  /// [m] polar radius b = R_P = R_E (1 - f).
  double polar_radius_m() const { return b_m_; }
  /// [-] first eccentricity squared e^2 = f (2 - f).
  double eccentricity_squared() const { return e2_; }

  /// [m] ECEF position of a geodetic position (exact closed form).
  Eigen::Vector3d ecef_from_geodetic(const Geodetic& geodetic) const;

  /// Geodetic coordinates of an ECEF position r_ecef [m] (Vermeille 2011).
  /// Throws std::domain_error if |r_ecef| < kMinimumRadius_m.
  Geodetic geodetic_from_ecef(const Eigen::Vector3d& r_ecef) const;

  /// [rad] geocentric latitude asin(z / |r|) (eq. 12, first part). r [m] may be
  /// in ECI or ECEF: both share the Z axis. Throws std::domain_error if
  /// |r| < kMinimumRadius_m.
  double geocentric_latitude(const Eigen::Vector3d& r_ecef) const;

  /// [rad] geodetic latitude of the SURFACE point with geocentric latitude
  /// phi [rad] (eq. 12): atan((R_E/R_P)^2 tan(phi)), evaluated with atan2 so
  /// it is exact at +-pi/2. Above the surface the true geodetic latitude of a
  /// point differs (WGS-84: up to 5.2e-5 rad at 100 km, 4.6e-4 rad at
  /// 1000 km, at 45 deg); use geodetic_from_ecef there.
  double geodetic_from_geocentric_latitude(double geocentric_latitude_rad) const;

  /// [m] distance from the centre to the ellipsoid surface along geocentric
  /// latitude phi [rad] (eq. 13).
  double radius_at_geocentric_latitude(double geocentric_latitude_rad) const;

  /// [m] the paper's approximate altitude |r| - R_phi (eq. 13), measured along
  /// the radius rather than the ellipsoid normal. It is exact on the surface,
  /// at the equator and at the poles, and exceeds the geodetic altitude
  /// elsewhere (WGS-84, worst at 45 deg: 0.056 m at 10 km, 0.56 m at 100 km,
  /// 4.9 m at 1000 km). The exact geodetic altitude is
  /// geodetic_from_ecef().altitude_m.
  /// r [m] in ECI or ECEF. Throws std::domain_error if |r| < kMinimumRadius_m.
  double altitude_above_ellipsoid_paper(const Eigen::Vector3d& r_ecef) const;

  /// Direction cosines from ECEF to the local North-East-Down frame at
  /// geodetic latitude and longitude [rad]: v_ned = C_ecef_to_ned * v_ecef.
  /// Rows are the north, east and down unit vectors in ECEF.
  static Eigen::Matrix3d C_ecef_to_ned(double geodetic_latitude_rad, double longitude_rad);

  /// Direction cosines from ECI to ECEF for the Earth rotation angle
  /// theta_E = Omega_E t [rad] (eq. 14): a rotation of the axes about Z by
  /// +theta_E, r_ecef = C_eci_to_ecef * r_eci.
  static Eigen::Matrix3d C_eci_to_ecef(double earth_rotation_angle_rad);

 private:
  double a_m_;           ///< [m] equatorial radius
  double b_m_;           ///< [m] polar radius
  double e2_;            ///< [-] first eccentricity squared
  double e4_;            ///< [-] e^4
  double one_minus_e2_;  ///< [-] 1 - e^2 = (b/a)^2
};

}  // namespace rlvsim
