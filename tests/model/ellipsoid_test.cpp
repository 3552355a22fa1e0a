// Validates model/ellipsoid: geodetic <-> ECEF conversions, the paper's
// eq. 12-13 (geocentric latitude, surface radius, approximate altitude), the
// NED frame and the ECI -> ECEF rotation of eq. 14.
//
// Truth:
//  - analytic points of the ellipse (equator x = a + h, pole z = b + h) and
//    of a sphere (geodetic = geocentric);
//  - the published WGS-84 example of EPSG Guidance Note 7-2 (method 9602,
//    Geographic/geocentric conversions), quoted e.g. at
//    https://epsg.io/9603-method ("XA = 3771 793.97m YA = 140 253.34m
//    ZA = 5124 304.35m" for 53 48'33.820"N, 2 07'46.380"E, h = 73.0 m);
//  - the NESC initial-conditions sheet (NASA/TM-2015-218675),
//    /work/shared/validation/nesc/initial_conditions_csv/
//    Initial_Conditions_sheet_Atmos.csv, cases 11 and 15 (latitudes 36 and
//    89.95 deg): geodetic coordinates with their ECEF X, Y, Z and geocentric
//    latitude. The sheet converts with 1 m = 3.28084 ft (its WGS-84 radius,
//    20925646.99508 ft, is exactly 6378137 m * 3.28084), so we do too;
//  - geometry: the surface normal is the gradient of x^2/a^2 + y^2/a^2 +
//    z^2/b^2, north and east are the directions of increasing latitude and
//    longitude.
//
// Tolerances: the round trip is limited by double rounding of 7e6 m
// coordinates (1 ulp = 1e-9 m); 1e-6 m and 1e-12 rad are the brief's
// accuracy goal, three decades above that. Published values carry their own
// rounding (see each constant).

#include "model/ellipsoid.h"

#include <doctest/doctest.h>

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "model/earth_constants.h"

namespace rlvsim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// [m] accuracy goal of the inverse conversion (brief), 1000x above rounding.
constexpr double kPositionTolerance_m = 1e-6;
// [rad] accuracy goal for latitudes and longitudes (brief); 1e-6 m / 6.4e6 m
// would be 1.6e-13 rad, so this is the looser of the two goals.
constexpr double kAngleTolerance_rad = 1e-12;
// [-] machine-precision checks on direction cosine matrices (a few ulps).
constexpr double kMatrixTolerance = 1e-14;

// WGS-84 defining constants (NIMA TR8350.2, 3rd ed., Table 3.1).
EarthConstants wgs84() {
  EarthConstants earth;
  earth.equatorial_radius_m = 6378137.0;
  earth.flattening = 1.0 / 298.257223563;
  return earth;
}

// [ft/m] the NESC sheet's conversion factor (see the file comment).
constexpr double kSheetFeetPerMetre = 3.28084;

double wrapped_difference(double a_rad, double b_rad) {
  return std::remainder(a_rad - b_rad, 2.0 * kPi);
}

TEST_CASE(
    "a geodetic position survives the round trip through ECEF at every latitude, "
    "longitude and altitude") {
  const Ellipsoid ellipsoid(wgs84());
  std::vector<double> latitudes_deg = {-90.0, -89.9999999, 89.9999999, 90.0, 0.0, 1e-9, -1e-9};
  for (double lat = -85.0; lat <= 85.0; lat += 5.0) latitudes_deg.push_back(lat);
  const std::vector<double> longitudes_deg = {-180.0, -135.0, -90.0, -30.0, 0.0,
                                              45.0,   90.0,   179.9, 180.0};
  const std::vector<double> altitudes_m = {-10000.0, 0.0, 1.0, 10000.0, 100000.0, 400000.0, 1.0e6};

  double worst_position_m = 0.0;
  double worst_latitude_rad = 0.0;
  double worst_altitude_m = 0.0;
  for (double lat_deg : latitudes_deg) {
    for (double lon_deg : longitudes_deg) {
      for (double h_m : altitudes_m) {
        const Ellipsoid::Geodetic in{lat_deg * kDeg, lon_deg * kDeg, h_m};
        const Eigen::Vector3d r_ecef = ellipsoid.ecef_from_geodetic(in);
        const Ellipsoid::Geodetic out = ellipsoid.geodetic_from_ecef(r_ecef);
        const Eigen::Vector3d r_back_ecef = ellipsoid.ecef_from_geodetic(out);

        CAPTURE(lat_deg);
        CAPTURE(lon_deg);
        CAPTURE(h_m);
        REQUIRE(std::isfinite(out.latitude_rad));
        REQUIRE(std::isfinite(out.altitude_m));
        CHECK((r_back_ecef - r_ecef).norm() < kPositionTolerance_m);
        CHECK(std::abs(out.latitude_rad - in.latitude_rad) < kAngleTolerance_rad);
        CHECK(std::abs(out.altitude_m - in.altitude_m) < kPositionTolerance_m);
        if (std::abs(lat_deg) < 90.0) {  // longitude is indeterminate on the axis
          CHECK(std::abs(wrapped_difference(out.longitude_rad, in.longitude_rad)) <
                kAngleTolerance_rad);
        }
        worst_position_m = std::max(worst_position_m, (r_back_ecef - r_ecef).norm());
        worst_latitude_rad =
            std::max(worst_latitude_rad, std::abs(out.latitude_rad - in.latitude_rad));
        worst_altitude_m = std::max(worst_altitude_m, std::abs(out.altitude_m - in.altitude_m));
      }
    }
  }
  MESSAGE("worst round trip: position ", worst_position_m, " m, latitude ", worst_latitude_rad,
          " rad, altitude ", worst_altitude_m, " m");
}

TEST_CASE("points on the equator and on the polar axis convert to the analytic ECEF values") {
  const EarthConstants earth = wgs84();
  const Ellipsoid ellipsoid(earth);
  const double a_m = earth.equatorial_radius_m;
  const double b_m = earth.polar_radius_m();
  for (double h_m : {-10000.0, 0.0, 30000.0, 1.0e6}) {
    CAPTURE(h_m);
    // Equator, longitude 0: x = a + h (the normal is the radius there).
    const Eigen::Vector3d r_eq_ecef = ellipsoid.ecef_from_geodetic({0.0, 0.0, h_m});
    CHECK(r_eq_ecef.x() == doctest::Approx(a_m + h_m).epsilon(1e-15));
    CHECK(std::abs(r_eq_ecef.y()) < kPositionTolerance_m);
    CHECK(std::abs(r_eq_ecef.z()) < kPositionTolerance_m);
    // Equator, longitude 90 deg E: y = a + h.
    const Eigen::Vector3d r_e90_ecef = ellipsoid.ecef_from_geodetic({0.0, 90.0 * kDeg, h_m});
    CHECK(std::abs(r_e90_ecef.x()) < kPositionTolerance_m);
    CHECK(r_e90_ecef.y() == doctest::Approx(a_m + h_m).epsilon(1e-15));
    // North and south poles: z = +-(b + h).
    const Eigen::Vector3d r_np_ecef = ellipsoid.ecef_from_geodetic({90.0 * kDeg, 0.3, h_m});
    CHECK(std::hypot(r_np_ecef.x(), r_np_ecef.y()) < kPositionTolerance_m);
    CHECK(r_np_ecef.z() == doctest::Approx(b_m + h_m).epsilon(1e-15));
    const Eigen::Vector3d r_sp_ecef = ellipsoid.ecef_from_geodetic({-90.0 * kDeg, 0.0, h_m});
    CHECK(r_sp_ecef.z() == doctest::Approx(-(b_m + h_m)).epsilon(1e-15));

    // Inverse from exact axis points (x = y = 0 exactly: no division by zero).
    const Ellipsoid::Geodetic np = ellipsoid.geodetic_from_ecef(Eigen::Vector3d(0, 0, b_m + h_m));
    CHECK(np.latitude_rad == doctest::Approx(kPi / 2).epsilon(1e-15));
    CHECK(np.longitude_rad == 0.0);
    CHECK(std::abs(np.altitude_m - h_m) < kPositionTolerance_m);
    const Ellipsoid::Geodetic sp =
        ellipsoid.geodetic_from_ecef(Eigen::Vector3d(0, 0, -(b_m + h_m)));
    CHECK(sp.latitude_rad == doctest::Approx(-kPi / 2).epsilon(1e-15));
    CHECK(std::abs(sp.altitude_m - h_m) < kPositionTolerance_m);
    const Ellipsoid::Geodetic eq =
        ellipsoid.geodetic_from_ecef(Eigen::Vector3d(0, -(a_m + h_m), 0));
    CHECK(eq.latitude_rad == 0.0);
    CHECK(eq.longitude_rad == doctest::Approx(-kPi / 2).epsilon(1e-15));
    CHECK(std::abs(eq.altitude_m - h_m) < kPositionTolerance_m);
  }
}

TEST_CASE(
    "the EPSG Guidance Note 7-2 WGS-84 example converts to the published geocentric "
    "coordinates") {
  const Ellipsoid ellipsoid(wgs84());
  // EPSG GN 7-2, method 9602 example: 53 deg 48' 33.820" N, 2 deg 07' 46.380" E, h = 73.0 m.
  const Ellipsoid::Geodetic point{(53.0 + 48.0 / 60.0 + 33.820 / 3600.0) * kDeg,
                                  (2.0 + 7.0 / 60.0 + 46.380 / 3600.0) * kDeg, 73.0};
  // Published to 0.01 m (same source).
  const Eigen::Vector3d r_published_ecef(3771793.97, 140253.34, 5124304.35);
  // [m] half a unit in the last published digit.
  constexpr double kPublishedRounding_m = 0.005;
  // The input angles are given to 0.001" = 4.8e-9 rad = 0.031 m on the ground,
  // and h to 0.1 m, but the published X, Y, Z were computed from exactly these
  // digits, so only the output rounding applies.

  const Eigen::Vector3d r_ecef = ellipsoid.ecef_from_geodetic(point);
  CHECK(std::abs(r_ecef.x() - r_published_ecef.x()) <= kPublishedRounding_m);
  CHECK(std::abs(r_ecef.y() - r_published_ecef.y()) <= kPublishedRounding_m);
  CHECK(std::abs(r_ecef.z() - r_published_ecef.z()) <= kPublishedRounding_m);

  // Inverse of the published (rounded) point: a position error of at most
  // sqrt(3) * 5 mm moves the latitude by at most that over the radius of
  // curvature (> 6.33e6 m) and the height by at most that.
  const double rounding_norm_m = std::sqrt(3.0) * kPublishedRounding_m;
  const Ellipsoid::Geodetic back = ellipsoid.geodetic_from_ecef(r_published_ecef);
  CHECK(std::abs(back.latitude_rad - point.latitude_rad) < rounding_norm_m / 6.33e6);
  CHECK(std::abs(back.longitude_rad - point.longitude_rad) <
        rounding_norm_m / (6.33e6 * std::cos(point.latitude_rad)));
  CHECK(std::abs(back.altitude_m - point.altitude_m) < rounding_norm_m);
}

TEST_CASE(
    "the NESC initial-conditions sheet positions at 36 and 89.95 deg latitude are "
    "reproduced in both directions") {
  const Ellipsoid ellipsoid(wgs84());
  struct SheetCase {
    const char* name;
    double latitude_deg, longitude_deg, altitude_ft;  // "ECEF Geodetic coordinates"
    double x_ft, y_ft, z_ft;                          // "Inertial coordinates" (t = 0)
    double geocentric_latitude_deg;                   // "ECI Geocentric coordinates"
  };
  // Values copied from Initial_Conditions_sheet_Atmos.csv, cases 11 and 15.
  const SheetCase cases[] = {
      {"case 11", 36.019166666666663, -75.674444444444447, 10013.0, 4194654.5578867262,
       -16425672.196708972, 12243132.746365128, 35.836398440069324},
      {"case 15", 89.95, -45.0, 10000.0, 12962.13567394102, -12962.135673941018, 20865479.264160518,
       89.949663186834286},
  };
  // [m] the sheet prints 17 significant digits (1e-9 ft), so the conversion
  // is exact to double rounding; the common accuracy goal applies.
  for (const SheetCase& c : cases) {
    CAPTURE(c.name);
    const Ellipsoid::Geodetic geodetic{c.latitude_deg * kDeg, c.longitude_deg * kDeg,
                                       c.altitude_ft / kSheetFeetPerMetre};
    const Eigen::Vector3d r_sheet_ecef =
        Eigen::Vector3d(c.x_ft, c.y_ft, c.z_ft) / kSheetFeetPerMetre;

    const Eigen::Vector3d r_ecef = ellipsoid.ecef_from_geodetic(geodetic);
    CHECK((r_ecef - r_sheet_ecef).norm() < kPositionTolerance_m);

    const Ellipsoid::Geodetic back = ellipsoid.geodetic_from_ecef(r_sheet_ecef);
    CHECK(std::abs(back.latitude_rad - geodetic.latitude_rad) < kAngleTolerance_rad);
    CHECK(std::abs(back.longitude_rad - geodetic.longitude_rad) < kAngleTolerance_rad);
    CHECK(std::abs(back.altitude_m - geodetic.altitude_m) < kPositionTolerance_m);

    CHECK(std::abs(ellipsoid.geocentric_latitude(r_sheet_ecef) - c.geocentric_latitude_deg * kDeg) <
          kAngleTolerance_rad);
  }
}

TEST_CASE("eq. 12 and eq. 13 are exact for points on the ellipsoid surface") {
  const EarthConstants earth = wgs84();
  const Ellipsoid ellipsoid(earth);
  // Analytic end points of eq. 13: R_phi(0) = R_E, R_phi(+-90 deg) = R_P.
  CHECK(ellipsoid.radius_at_geocentric_latitude(0.0) ==
        doctest::Approx(earth.equatorial_radius_m).epsilon(1e-15));
  CHECK(ellipsoid.radius_at_geocentric_latitude(kPi / 2) ==
        doctest::Approx(earth.polar_radius_m()).epsilon(1e-15));
  CHECK(ellipsoid.radius_at_geocentric_latitude(-kPi / 2) ==
        doctest::Approx(earth.polar_radius_m()).epsilon(1e-15));
  // eq. 12 at the poles and the equator maps onto itself.
  CHECK(ellipsoid.geodetic_from_geocentric_latitude(kPi / 2) ==
        doctest::Approx(kPi / 2).epsilon(1e-15));
  CHECK(ellipsoid.geodetic_from_geocentric_latitude(-kPi / 2) ==
        doctest::Approx(-kPi / 2).epsilon(1e-15));
  CHECK(ellipsoid.geodetic_from_geocentric_latitude(0.0) == 0.0);

  // A surface point built by the exact EPSG formulas lies at R_phi along its
  // geocentric latitude, and eq. 12 recovers its geodetic latitude.
  for (double lat_deg = -90.0; lat_deg <= 90.0; lat_deg += 2.5) {
    CAPTURE(lat_deg);
    const Eigen::Vector3d r_ecef = ellipsoid.ecef_from_geodetic({lat_deg * kDeg, 0.7, 0.0});
    const double phi_rad = ellipsoid.geocentric_latitude(r_ecef);
    CHECK(std::abs(ellipsoid.radius_at_geocentric_latitude(phi_rad) - r_ecef.norm()) <
          kPositionTolerance_m);
    CHECK(std::abs(ellipsoid.geodetic_from_geocentric_latitude(phi_rad) - lat_deg * kDeg) <
          kAngleTolerance_rad);
    CHECK(std::abs(ellipsoid.altitude_above_ellipsoid_paper(r_ecef)) < kPositionTolerance_m);
  }
}

TEST_CASE(
    "the paper's altitude equals the geodetic altitude at the equator and poles and "
    "exceeds it by the radial-line excess elsewhere") {
  const Ellipsoid ellipsoid(wgs84());
  for (double h_m : {-10000.0, 50000.0, 1.0e6}) {
    for (double lat_deg : {-90.0, 0.0, 90.0}) {
      CAPTURE(h_m);
      CAPTURE(lat_deg);
      const Eigen::Vector3d r_ecef = ellipsoid.ecef_from_geodetic({lat_deg * kDeg, 1.0, h_m});
      CHECK(std::abs(ellipsoid.altitude_above_ellipsoid_paper(r_ecef) - h_m) <
            kPositionTolerance_m);
    }
  }
  // Off the axes the radial line crosses the shell between the surface and
  // height h at the angle delta = phi_D - phi between radius and normal, so
  // it is longer by h (1/cos(delta) - 1) to leading order. Neglected terms
  // are of relative order h / R_E = 1.6e-3 at 10 km, hence a 1 % tolerance.
  constexpr double kLeadingOrderTolerance = 0.01;
  constexpr double h_m = 10000.0;
  for (double lat_deg : {-60.0, 30.0, 45.0, 80.0}) {
    CAPTURE(lat_deg);
    const Eigen::Vector3d r_surface_ecef = ellipsoid.ecef_from_geodetic({lat_deg * kDeg, 0.0, 0.0});
    const double delta_rad = lat_deg * kDeg - ellipsoid.geocentric_latitude(r_surface_ecef);
    const double expected_excess_m = h_m * (1.0 / std::cos(delta_rad) - 1.0);
    const Eigen::Vector3d r_ecef = ellipsoid.ecef_from_geodetic({lat_deg * kDeg, 0.0, h_m});
    const double excess_m = ellipsoid.altitude_above_ellipsoid_paper(r_ecef) - h_m;
    CHECK(excess_m == doctest::Approx(expected_excess_m).epsilon(kLeadingOrderTolerance));
  }
}

TEST_CASE("a sphere (flattening 0) has geodetic latitude equal to geocentric latitude") {
  EarthConstants earth;
  earth.equatorial_radius_m = 6371007.181;  // NESC round Earth (cases 4, 5), README of the data
  earth.flattening = 0.0;
  const Ellipsoid sphere(earth);
  CHECK(sphere.polar_radius_m() == earth.equatorial_radius_m);
  const Eigen::Vector3d r_ecef(3.0e6, -4.0e6, 5.5e6);
  const Ellipsoid::Geodetic g = sphere.geodetic_from_ecef(r_ecef);
  CHECK(std::abs(g.latitude_rad - std::asin(r_ecef.z() / r_ecef.norm())) < kAngleTolerance_rad);
  CHECK(std::abs(g.longitude_rad - std::atan2(-4.0, 3.0)) < kAngleTolerance_rad);
  CHECK(std::abs(g.altitude_m - (r_ecef.norm() - earth.equatorial_radius_m)) <
        kPositionTolerance_m);
  CHECK(std::abs(sphere.altitude_above_ellipsoid_paper(r_ecef) - g.altitude_m) <
        kPositionTolerance_m);
  // Poles of the sphere: no division by zero.
  const Ellipsoid::Geodetic pole = sphere.geodetic_from_ecef(Eigen::Vector3d(0, 0, -7.0e6));
  CHECK(pole.latitude_rad == doctest::Approx(-kPi / 2).epsilon(1e-15));
  CHECK(std::abs(pole.altitude_m - (7.0e6 - earth.equatorial_radius_m)) < kPositionTolerance_m);
}

TEST_CASE("positions near the Earth's centre either throw or return a consistent solution") {
  const Ellipsoid ellipsoid(wgs84());
  CHECK_THROWS_AS(ellipsoid.geodetic_from_ecef(Eigen::Vector3d::Zero()), std::domain_error);
  CHECK_THROWS_AS(ellipsoid.geodetic_from_ecef(Eigen::Vector3d(500.0, 0.0, 500.0)),
                  std::domain_error);
  CHECK_THROWS_AS(ellipsoid.geocentric_latitude(Eigen::Vector3d::Zero()), std::domain_error);
  CHECK_THROWS_AS(ellipsoid.altitude_above_ellipsoid_paper(Eigen::Vector3d(0.0, 10.0, 0.0)),
                  std::domain_error);
  // Between 1 km and the evolute (about 43 km) several normals pass through
  // a point; whichever is returned must satisfy the definition: foot point
  // plus h times the normal reproduces the position.
  const Eigen::Vector3d points_ecef[] = {
      {1000.0, 0.0, 0.0},       {0.0, 0.0, 1000.0},   {20000.0, 0.0, 0.0},
      {30000.0, 0.0, 10000.0},  {2000.0, 0.0, 500.0}, {40000.0, 0.0, 1.0},
      {0.0, -5000.0, -30000.0}, {50000.0, 0.0, 0.0},  {20000.0, 20000.0, 20000.0}};
  for (const Eigen::Vector3d& r_ecef : points_ecef) {
    CAPTURE(r_ecef.transpose());
    const Ellipsoid::Geodetic g = ellipsoid.geodetic_from_ecef(r_ecef);
    REQUIRE(std::isfinite(g.latitude_rad));
    REQUIRE(std::isfinite(g.altitude_m));
    CHECK(g.altitude_m < -6.3e6);  // deep inside: about minus the Earth radius
    CHECK((ellipsoid.ecef_from_geodetic(g) - r_ecef).norm() < kPositionTolerance_m);
  }
}

TEST_CASE("invalid Earth constants are rejected at construction") {
  EarthConstants earth = wgs84();
  earth.flattening = -0.01;
  CHECK_THROWS_AS(Ellipsoid{earth}, std::invalid_argument);
  earth.flattening = 1.0;
  CHECK_THROWS_AS(Ellipsoid{earth}, std::invalid_argument);
  earth = wgs84();
  earth.equatorial_radius_m = 0.0;
  CHECK_THROWS_AS(Ellipsoid{earth}, std::invalid_argument);
}

TEST_CASE("the NED frame points north, east and down at latitude 0, longitude 0") {
  const Eigen::Matrix3d C_ecef_to_ned = Ellipsoid::C_ecef_to_ned(0.0, 0.0);
  // north = +Z_ecef, east = +Y_ecef, down = -X_ecef (definition of NED).
  const Eigen::Vector3d north_ned = C_ecef_to_ned * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d east_ned = C_ecef_to_ned * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d down_ned = C_ecef_to_ned * -Eigen::Vector3d::UnitX();
  CHECK((north_ned - Eigen::Vector3d::UnitX()).norm() < kMatrixTolerance);
  CHECK((east_ned - Eigen::Vector3d::UnitY()).norm() < kMatrixTolerance);
  CHECK((down_ned - Eigen::Vector3d::UnitZ()).norm() < kMatrixTolerance);
}

TEST_CASE(
    "the NED frame is a proper orthonormal frame along the ellipsoid normal and the "
    "directions of increasing latitude and longitude") {
  const EarthConstants earth = wgs84();
  const Ellipsoid ellipsoid(earth);
  const double a_m = earth.equatorial_radius_m;
  const double b_m = earth.polar_radius_m();
  // [rad] finite-difference step for the north/east directions; the central
  // difference error on the direction is of order step^2 = 1e-12.
  constexpr double kStep_rad = 1e-6;
  constexpr double kDirectionTolerance = 1e-9;
  for (double lat_deg : {-89.0, -45.0, -10.0, 0.0, 33.3, 60.0, 89.0}) {
    for (double lon_deg : {-170.0, -60.0, 0.0, 25.0, 120.0}) {
      CAPTURE(lat_deg);
      CAPTURE(lon_deg);
      const double lat = lat_deg * kDeg;
      const double lon = lon_deg * kDeg;
      const Eigen::Matrix3d C_ecef_to_ned = Ellipsoid::C_ecef_to_ned(lat, lon);
      CHECK((C_ecef_to_ned * C_ecef_to_ned.transpose() - Eigen::Matrix3d::Identity()).norm() <
            kMatrixTolerance);
      CHECK(C_ecef_to_ned.determinant() == doctest::Approx(1.0).epsilon(kMatrixTolerance));

      // Down is minus the gradient of x^2/a^2 + y^2/a^2 + z^2/b^2 at the surface point.
      const Eigen::Vector3d r_ecef = ellipsoid.ecef_from_geodetic({lat, lon, 0.0});
      const Eigen::Vector3d outward_normal_ecef =
          Eigen::Vector3d(r_ecef.x() / (a_m * a_m), r_ecef.y() / (a_m * a_m),
                          r_ecef.z() / (b_m * b_m))
              .normalized();
      const Eigen::Vector3d down_ecef = C_ecef_to_ned.row(2).transpose();
      CHECK((down_ecef + outward_normal_ecef).norm() < kDirectionTolerance);

      const Eigen::Vector3d d_lat_ecef = ellipsoid.ecef_from_geodetic({lat + kStep_rad, lon, 0.0}) -
                                         ellipsoid.ecef_from_geodetic({lat - kStep_rad, lon, 0.0});
      const Eigen::Vector3d d_lon_ecef = ellipsoid.ecef_from_geodetic({lat, lon + kStep_rad, 0.0}) -
                                         ellipsoid.ecef_from_geodetic({lat, lon - kStep_rad, 0.0});
      CHECK((C_ecef_to_ned.row(0).transpose() - d_lat_ecef.normalized()).norm() <
            kDirectionTolerance);
      CHECK((C_ecef_to_ned.row(1).transpose() - d_lon_ecef.normalized()).norm() <
            kDirectionTolerance);
    }
  }
}

TEST_CASE("after a quarter turn of the Earth the ECI X axis lies along -Y of ECEF") {
  const Eigen::Matrix3d C_eci_to_ecef = Ellipsoid::C_eci_to_ecef(kPi / 2);
  CHECK((C_eci_to_ecef * Eigen::Vector3d::UnitX() + Eigen::Vector3d::UnitY()).norm() <
        kMatrixTolerance);
  CHECK((C_eci_to_ecef * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm() <
        kMatrixTolerance);
  CHECK((Ellipsoid::C_eci_to_ecef(0.0) - Eigen::Matrix3d::Identity()).norm() == 0.0);
  CHECK((C_eci_to_ecef * C_eci_to_ecef.transpose() - Eigen::Matrix3d::Identity()).norm() <
        kMatrixTolerance);
}

TEST_CASE("the Earth-fixed longitude is the inertial longitude minus Omega_E t (eq. 14)") {
  const EarthConstants earth = wgs84();
  const Ellipsoid ellipsoid(earth);
  const double t_s = 3600.0;  // one hour after the launch epoch
  const double theta_rad = earth.rotation_rate_rad_s * t_s;
  const double inertial_longitude_rad = 30.0 * kDeg;
  const Eigen::Vector3d r_eci(7.0e6 * std::cos(inertial_longitude_rad),
                              7.0e6 * std::sin(inertial_longitude_rad), 1.0e6);
  const Eigen::Vector3d r_ecef = Ellipsoid::C_eci_to_ecef(theta_rad) * r_eci;
  const Ellipsoid::Geodetic g = ellipsoid.geodetic_from_ecef(r_ecef);
  CHECK(std::abs(wrapped_difference(g.longitude_rad, inertial_longitude_rad - theta_rad)) <
        kAngleTolerance_rad);
  CHECK(r_ecef.z() == r_eci.z());
}

}  // namespace
}  // namespace rlvsim
