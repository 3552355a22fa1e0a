// Wind and air data (paper section 3.4). Truth: definitions and hand
// calculations:
//  - a profile returns the tabulated north/east components at breakpoints and
//    the linear blend between them, zero vertical wind; calm is zero;
//  - alpha = atan2(w, u), beta = asin(v / V), q = rho V^2 / 2, Mach = V / a for
//    a body-axis air velocity with known angles;
//  - the stability-axis transform maps v_air onto the x_s-z_s plane with no
//    z_s component, and wind axes put v_air on x_w.
// Tolerance 1e-12: double round-off on O(1..100) numbers.

#include <doctest/doctest.h>

#include <cmath>

#include "model/air_data.h"
#include "model/wind.h"

using namespace rlvsim;

TEST_CASE("a wind profile interpolates north and east components linearly in altitude") {
  Table north("v_north", {TableAxis{"altitude_m", {0.0, 1000.0, 5000.0}, EdgePolicy::kClamp}}, {1.0, 3.0, -5.0});
  Table east("v_east", {TableAxis{"altitude_m", {0.0, 1000.0, 5000.0}, EdgePolicy::kClamp}}, {10.0, 20.0, 0.0});
  const WindModel wind = WindModel::profile(north, east);
  CHECK((wind.v_wind_ned(1000.0) - Eigen::Vector3d(3.0, 20.0, 0.0)).norm() < 1e-12);
  CHECK((wind.v_wind_ned(3000.0) - Eigen::Vector3d(-1.0, 10.0, 0.0)).norm() < 1e-12);
  CHECK((wind.v_wind_ned(9000.0) - Eigen::Vector3d(-5.0, 0.0, 0.0)).norm() < 1e-12);  // clamped
  CHECK(WindModel().v_wind_ned(100.0).norm() == 0.0);
  CHECK(WindModel().is_calm());
  CHECK_FALSE(wind.is_calm());
}

TEST_CASE("air data follow the definitions of section 3.4") {
  const double V = 300.0, alpha = 0.2, beta = -0.05;
  const Eigen::Vector3d v_air_body(V * std::cos(alpha) * std::cos(beta), V * std::sin(beta),
                                   V * std::sin(alpha) * std::cos(beta));
  const AirData d = air_data_from_body_velocity(v_air_body, 0.5, 300.0);
  CHECK(std::abs(d.airspeed_m_s - V) < 1e-12);
  CHECK(std::abs(d.alpha_rad - alpha) < 1e-12);
  CHECK(std::abs(d.beta_rad - beta) < 1e-12);
  CHECK(std::abs(d.mach - 1.0) < 1e-12);
  CHECK(std::abs(d.dynamic_pressure_Pa - 0.5 * 0.5 * V * V) < 1e-9);
  const Eigen::Vector3d v_stab = C_body_to_stability(alpha) * v_air_body;
  CHECK(std::abs(v_stab.z()) < 1e-12);
  CHECK(std::abs(v_stab.y() - v_air_body.y()) < 1e-12);
  const Eigen::Vector3d v_wind = C_body_to_wind(alpha, beta) * v_air_body;
  CHECK((v_wind - Eigen::Vector3d(V, 0, 0)).norm() < 1e-10);
}

TEST_CASE("zero airspeed gives zero angles and zero dynamic pressure") {
  const AirData d = air_data_from_body_velocity(Eigen::Vector3d::Zero(), 1.2, 340.0);
  CHECK(d.alpha_rad == 0.0);
  CHECK(d.beta_rad == 0.0);
  CHECK(d.dynamic_pressure_Pa == 0.0);
}
