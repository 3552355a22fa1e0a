#include "model/solid_motor.h"

#include <array>
#include <charconv>
#include <cmath>
#include <span>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>

#include "model/table_source.h"

namespace rlvsim {
namespace {

std::string where(const SolidMotorTable& t, std::size_t row) {
  return table_row_location(t.source, t.line_numbers, row);
}

void check_column(const SolidMotorTable& t, const std::vector<double>& column, const char* name) {
  if (column.size() != t.burn_time_s.size()) {
    throw std::invalid_argument(t.source + ": column " + name + " has " +
                                std::to_string(column.size()) + " rows, burn_time_s has " +
                                std::to_string(t.burn_time_s.size()));
  }
  for (std::size_t i = 0; i < column.size(); ++i) {
    if (!std::isfinite(column[i]) || column[i] < 0.0) {
      throw std::invalid_argument(where(t, i) + name + " = " + format_number(column[i]) +
                                  " (expected a finite number >= 0)");
    }
  }
}

/// Mass column equal to its first value minus the trapezoidal integral of the
/// flow column (the exact integral of the linearly interpolated flow).
void check_mass_consistency(const SolidMotorTable& t, const std::vector<double>& mass,
                            const std::vector<double>& mdot, const char* mass_name,
                            const char* mdot_name, double tolerance_kg) {
  double integral = 0.0;
  for (std::size_t i = 1; i < mass.size(); ++i) {
    integral += 0.5 * (mdot[i - 1] + mdot[i]) * (t.burn_time_s[i] - t.burn_time_s[i - 1]);
    const double expected = mass.front() - integral;
    if (std::abs(mass[i] - expected) > tolerance_kg) {
      throw std::invalid_argument(
          where(t, i) + mass_name + " = " + format_number(mass[i]) + " kg, but the initial " +
          format_number(mass.front()) + " kg minus the trapezoidal integral of " + mdot_name +
          " gives " + format_number(expected) + " kg (tolerance " + format_number(tolerance_kg) +
          " kg): the mass and flow columns disagree");
    }
  }
}

SolidMotorParameters validated(SolidMotorParameters p) {
  const SolidMotorTable& t = p.table;
  const std::size_t n = t.burn_time_s.size();
  if (n < 2) {
    throw std::invalid_argument(t.source + ": a solid motor table needs at least 2 rows, got " +
                                std::to_string(n));
  }
  if (!t.line_numbers.empty() && t.line_numbers.size() != n) {
    throw std::invalid_argument(t.source + ": " + std::to_string(t.line_numbers.size()) +
                                " line numbers for " + std::to_string(n) + " rows");
  }
  if (t.burn_time_s.front() != 0.0) {
    throw std::invalid_argument(where(t, 0) + "burn_time_s must start at 0 (ignition), got " +
                                format_number(t.burn_time_s.front()));
  }
  for (std::size_t i = 1; i < n; ++i) {
    if (!std::isfinite(t.burn_time_s[i]) || !(t.burn_time_s[i] > t.burn_time_s[i - 1])) {
      throw std::invalid_argument(where(t, i) + "burn_time_s = " + format_number(t.burn_time_s[i]) +
                                  " after " + format_number(t.burn_time_s[i - 1]) +
                                  " (expected strictly increasing, finite times)");
    }
  }
  check_column(t, t.thrust_vac_N, "thrust_vac_N");
  check_column(t, t.mdot_propellant_kg_s, "mdot_propellant_kg_s");
  check_column(t, t.mdot_consumable_kg_s, "mdot_consumable_kg_s");
  check_column(t, t.propellant_mass_kg, "propellant_mass_kg");
  check_column(t, t.consumable_mass_kg, "consumable_mass_kg");
  for (const auto& [name, value] : {std::pair{"thrust_scale", p.thrust_scale}, std::pair{"burn_rate_scale", p.burn_rate_scale}}) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw std::invalid_argument(t.source + ": " + name + " must be a finite number > 0, got " + format_number(value));
    }
  }
  if (!(p.mass_consistency_tolerance_kg > 0.0) || !std::isfinite(p.mass_consistency_tolerance_kg)) {
    throw std::invalid_argument(t.source + ": mass_consistency_tolerance_kg must be a finite number > 0, got " +
                                format_number(p.mass_consistency_tolerance_kg));
  }
  check_mass_consistency(t, t.propellant_mass_kg, t.mdot_propellant_kg_s, "propellant_mass_kg",
                         "mdot_propellant_kg_s", p.mass_consistency_tolerance_kg);
  check_mass_consistency(t, t.consumable_mass_kg, t.mdot_consumable_kg_s, "consumable_mass_kg",
                         "mdot_consumable_kg_s", p.mass_consistency_tolerance_kg);
  if (!std::isfinite(p.nozzle_exit_area_m2) || p.nozzle_exit_area_m2 < 0.0) {
    throw std::invalid_argument(t.source + ": nozzle_exit_area_m2 must be a finite number >= 0, got " +
                                format_number(p.nozzle_exit_area_m2));
  }
  if (!p.nozzle_exit_body_m.allFinite() || !p.mounting_misalignment_rad.allFinite() ||
      !p.thrust_misalignment_rad.allFinite() || !std::isfinite(p.cant_rad)) {
    throw std::invalid_argument(t.source +
                                ": nozzle position and thrust-direction angles must be finite");
  }
  return p;
}

Table column_table(const SolidMotorTable& t, const std::vector<double>& values, const char* name,
                   TableInterpolation interpolation) {
  return Table(std::string(name) + "(burn_time_s) from " + t.source,
               {TableAxis{"burn_time_s", t.burn_time_s, EdgePolicy::kClamp, interpolation}}, values);
}

}  // namespace

Eigen::Vector3d rotate_pitch_yaw(const Eigen::Vector3d& v, double pitch_rad, double yaw_rad) {
  // R_y(pitch): x' = c x + s z, z' = -s x + c z (right-handed about +y).
  const double cp = std::cos(pitch_rad), sp = std::sin(pitch_rad);
  const Eigen::Vector3d u(cp * v.x() + sp * v.z(), v.y(), -sp * v.x() + cp * v.z());
  // R_z(yaw): x' = c x - s y, y' = s x + c y (right-handed about +z).
  const double cy = std::cos(yaw_rad), sy = std::sin(yaw_rad);
  return {cy * u.x() - sy * u.y(), sy * u.x() + cy * u.y(), u.z()};
}

SolidMotor::SolidMotor(SolidMotorParameters parameters)
    : parameters_(validated(std::move(parameters))),
      thrust_vac_N_(column_table(parameters_.table, parameters_.table.thrust_vac_N, "thrust_vac_N", parameters_.interpolation)),
      mdot_propellant_kg_s_(column_table(parameters_.table, parameters_.table.mdot_propellant_kg_s,
                                         "mdot_propellant_kg_s", parameters_.interpolation)),
      mdot_consumable_kg_s_(column_table(parameters_.table, parameters_.table.mdot_consumable_kg_s,
                                         "mdot_consumable_kg_s", parameters_.interpolation)),
      propellant_mass_kg_(column_table(parameters_.table, parameters_.table.propellant_mass_kg,
                                       "propellant_mass_kg", parameters_.interpolation)),
      consumable_mass_kg_(column_table(parameters_.table, parameters_.table.consumable_mass_kg,
                                       "consumable_mass_kg", parameters_.interpolation)) {
  const SolidMotorTable& t = parameters_.table;
  burn_time_s_ = t.burn_time_s.back() / parameters_.burn_rate_scale;
  for (std::size_t i = 1; i < t.burn_time_s.size(); ++i) {
    total_vacuum_impulse_Ns_ +=
        0.5 * (t.thrust_vac_N[i - 1] + t.thrust_vac_N[i]) * (t.burn_time_s[i] - t.burn_time_s[i - 1]);
  }
  total_vacuum_impulse_Ns_ *= parameters_.thrust_scale;
  // Fixed part of the thrust direction: mounting, then cant, then thrust
  // misalignment (file comment).
  Eigen::Vector3d d = Eigen::Vector3d::UnitX();
  d = rotate_pitch_yaw(d, parameters_.mounting_misalignment_rad[0],
                       parameters_.mounting_misalignment_rad[1]);
  d = rotate_pitch_yaw(d, parameters_.cant_rad, 0.0);
  d = rotate_pitch_yaw(d, parameters_.thrust_misalignment_rad[0],
                       parameters_.thrust_misalignment_rad[1]);
  direction_body_ = d;
}

double SolidMotor::initial_propellant_mass_kg() const {
  return parameters_.table.propellant_mass_kg.front();
}
double SolidMotor::initial_consumable_mass_kg() const {
  return parameters_.table.consumable_mass_kg.front();
}
double SolidMotor::final_propellant_mass_kg() const {
  return parameters_.table.propellant_mass_kg.back();
}
double SolidMotor::final_consumable_mass_kg() const {
  return parameters_.table.consumable_mass_kg.back();
}

SolidMotorOutput SolidMotor::evaluate(const SolidMotorInput& in) const {
  SolidMotorOutput out;
  out.r_nozzle_from_cm_body_m = parameters_.nozzle_exit_body_m - in.cm_body_m;
  out.thrust_direction_body =
      rotate_pitch_yaw(direction_body_, in.sitvc_deflection_rad[0], in.sitvc_deflection_rad[1]);
  switch (in.mode) {
    case MotorMode::kNotIgnited:
      out.propellant_mass_kg = initial_propellant_mass_kg();
      out.consumable_mass_kg = initial_consumable_mass_kg();
      return out;
    case MotorMode::kBurnedOut:
      out.propellant_mass_kg = final_propellant_mass_kg();
      out.consumable_mass_kg = final_consumable_mass_kg();
      return out;
    case MotorMode::kBurning:
      break;
  }
  const double t_b = in.burn_time_s;
  if (t_b < 0.0) {
    throw std::invalid_argument(parameters_.table.source + ": burn time " + format_number(t_b) +
                                " s is before ignition (mode burning needs t_b >= 0)");
  }
  // Burn-rate and thrust scales (file comment): the tables at k t_b.
  const double k = parameters_.burn_rate_scale;
  const double t_table = k * t_b;
  // The five columns share the burn-time axis (column_table): one location
  // and one set of weights, the numbers of five look-ups bit for bit.
  const std::array<const Table*, 5> tables{&thrust_vac_N_, &mdot_propellant_kg_s_, &mdot_consumable_kg_s_,
                                           &propellant_mass_kg_, &consumable_mass_kg_};
  const AxisLocation where = thrust_vac_N_.locate(0, t_table);
  std::array<double, 5> v{};
  Table::at_same_axes(tables, std::span<const AxisLocation>(&where, 1), v);
  out.thrust_vac_N = (parameters_.thrust_scale * k) * v[0];
  out.mdot_propellant_kg_s = k * v[1];
  out.mdot_consumable_kg_s = k * v[2];
  out.mdot_kg_s = out.mdot_propellant_kg_s + out.mdot_consumable_kg_s;
  out.propellant_mass_kg = v[3];
  out.consumable_mass_kg = v[4];

  // Pressure correction and direction (section 3.5).
  out.thrust_N = out.thrust_vac_N - in.ambient_pressure_Pa * parameters_.nozzle_exit_area_m2;
  const Eigen::Vector3d& r_t = out.r_nozzle_from_cm_body_m;
  out.F_thrust_body_N = out.thrust_N * out.thrust_direction_body;
  out.M_thrust_cm_body_N_m = r_t.cross(out.F_thrust_body_N);
  // Jet damping, eq. 16 and 17.
  out.F_jet_damping_body_N = -out.mdot_kg_s * in.omega_body.cross(r_t);
  out.M_jet_damping_cm_body_N_m = r_t.cross(out.F_jet_damping_body_N);
  out.F_body_N = out.F_thrust_body_N + out.F_jet_damping_body_N;
  out.M_cm_body_N_m = out.M_thrust_cm_body_N_m + out.M_jet_damping_cm_body_N_m;
  return out;
}

}  // namespace rlvsim
