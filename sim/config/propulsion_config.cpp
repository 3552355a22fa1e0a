#include "sim/config/propulsion_config.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "io/csv_table.h"
#include "sim/config/config_fields.h"

namespace rlvsim {
namespace {

constexpr double kMaxMisalignment_rad = 0.1;  // [rad] 5.7 deg: real misalignments are ~0.1-0.5 deg
constexpr double kMaxCant_rad = 0.35;         // [rad] 20 deg: beyond any single-nozzle cant
// Dispersion ranges: far beyond any 3-sigma motor or mass-properties
// uncertainty (a few per cent), but excluding nonsense (negative, zero).
constexpr double kMinScale = 0.5, kMaxScale = 1.5;  // [-]
constexpr double kMaxCgOffset_m = 1.0;               // [m]

/// The required string "file"; an empty name is a config error.
std::string file_name(const ConfigNode& node, const std::string& key) {
  const std::string file = node.string(key);
  if (file.empty()) throw ConfigError(node.path() + "/" + key, "expected a file name, got \"\"");
  return file;
}

/// [pitch, yaw] of small angles, each within +-limit.
Eigen::Vector2d angle_pair(const ConfigNode& node, const std::string& key, double limit) {
  if (!node.has(key)) return Eigen::Vector2d::Zero();
  const std::vector<double> v = node.number_array(key, 2);
  for (std::size_t i = 0; i < 2; ++i) {
    if (!(std::abs(v[i]) <= limit)) {
      throw ConfigError(node.path() + "/" + key + "/" + std::to_string(i),
                        "expected a small angle in [-" + std::to_string(limit) + ", " +
                            std::to_string(limit) + "] rad, got " + std::to_string(v[i]));
    }
  }
  return {v[0], v[1]};
}

CsvTable read_file(const ConfigNode& node, const std::string& path,
                   const std::vector<std::string>& columns) {
  try {
    return read_csv_table(path, columns);
  } catch (const std::exception& e) {
    throw ConfigError(node.path() + "/file", e.what());
  }
}

/// A motor or mass-properties object while it is read: its file after every key.
template <class P>
struct WithFile {
  P p;
  std::string file;  ///< as written
};

const Fields<WithFile<SolidMotorParameters>> kSolidMotorFields{
    "/mission/motor",
    {{"file", [](auto& n, auto& k, auto& r) { r.file = file_name(n, k); }},
     {"nozzle_exit_area_m2", [](auto& n, auto& k, auto& r) { r.p.nozzle_exit_area_m2 = n.in_range(k, 0.0, 100.0); }},
     {"nozzle_exit_body_m", [](auto& n, auto& k, auto& r) { r.p.nozzle_exit_body_m = n.vector3(k); }},
     {"mounting_misalignment_rad",
      [](auto& n, auto& k, auto& r) { r.p.mounting_misalignment_rad = angle_pair(n, k, kMaxMisalignment_rad); }},
     {"cant_rad", [](auto& n, auto& k, auto& r) { r.p.cant_rad = n.in_range(k, -kMaxCant_rad, kMaxCant_rad, 0.0); }},
     {"thrust_misalignment_rad",
      [](auto& n, auto& k, auto& r) { r.p.thrust_misalignment_rad = angle_pair(n, k, kMaxMisalignment_rad); }},
     {"mass_consistency_tolerance_kg",
      [](auto& n, auto& k, auto& r) {
        r.p.mass_consistency_tolerance_kg = n.in_range(k, 1e-9, 1e3, r.p.mass_consistency_tolerance_kg);
      }},
     {"thrust_scale", [](auto& n, auto& k, auto& r) { r.p.thrust_scale = n.in_range(k, kMinScale, kMaxScale, 1.0); }},
     {"burn_rate_scale",
      [](auto& n, auto& k, auto& r) { r.p.burn_rate_scale = n.in_range(k, kMinScale, kMaxScale, 1.0); }},
     {"interpolation", [](auto& n, auto& k, auto& r) { r.p.interpolation = table_interpolation(n, k); }},
     text_field<WithFile<SolidMotorParameters>>("description"),
     text_field<WithFile<SolidMotorParameters>>("provenance")}};

const Fields<WithFile<MassPropertiesParameters>> kMassPropertiesFields{
    "/mission/*_mass (mass properties)",
    {{"file", [](auto& n, auto& k, auto& r) { r.file = file_name(n, k); }},
     {"key",
      [](auto& n, auto& k, auto& r) {
        r.p.key = n.one_of(k, {"time", "mass"}, "time") == "mass" ? MassPropertiesKey::kMass : MassPropertiesKey::kTime;
      }},
     {"edge", [](auto& n, auto& k, auto& r) { r.p.edge = parse_edge_policy(n.one_of(k, {"clamp", "error"}, "clamp")); }},
     {"cg_offset_body_m",
      [](auto& n, auto& k, auto& r) {
        r.p.cg_offset_body_m = n.vector3(k, Eigen::Vector3d::Zero());
        for (int i = 0; i < 3; ++i) {
          if (!(std::abs(r.p.cg_offset_body_m[i]) <= kMaxCgOffset_m)) {
            throw ConfigError(n.path() + "/" + k + "/" + std::to_string(i),
                              fmt::format("expected an offset in [-{0}, {0}] m, got {1}", kMaxCgOffset_m,
                                          r.p.cg_offset_body_m[i]));
          }
        }
      }},
     {"inertia_scale", [](auto& n, auto& k, auto& r) { r.p.inertia_scale = n.in_range(k, kMinScale, kMaxScale, 1.0); }},
     {"interpolation", [](auto& n, auto& k, auto& r) { r.p.interpolation = table_interpolation(n, k); }},
     text_field<WithFile<MassPropertiesParameters>>("description"),
     text_field<WithFile<MassPropertiesParameters>>("provenance")}};

}  // namespace

SolidMotorParameters parse_solid_motor(const ConfigNode& node, const std::string& base_directory) {
  WithFile<SolidMotorParameters> r;
  kSolidMotorFields.read(node, r);
  SolidMotorParameters& p = r.p;
  const std::string path = resolve_data_file(base_directory, r.file);
  const CsvTable csv = read_file(node, path,
                                 {"burn_time_s", "thrust_vac_N", "mdot_propellant_kg_s",
                                  "mdot_consumable_kg_s", "propellant_mass_kg", "consumable_mass_kg"});
  SolidMotorTable& t = p.table;
  t.source = path;
  t.line_numbers = csv.line_numbers;
  t.burn_time_s = csv.column("burn_time_s");
  t.thrust_vac_N = csv.column("thrust_vac_N");
  t.mdot_propellant_kg_s = csv.column("mdot_propellant_kg_s");
  t.mdot_consumable_kg_s = csv.column("mdot_consumable_kg_s");
  t.propellant_mass_kg = csv.column("propellant_mass_kg");
  t.consumable_mass_kg = csv.column("consumable_mass_kg");
  try {
    SolidMotor check(p);  // the model's validation, at start-up
  } catch (const std::exception& e) {
    throw ConfigError(node.path() + "/file", e.what());
  }
  return p;
}

MassPropertiesParameters parse_mass_properties(const ConfigNode& node,
                                               const std::string& base_directory) {
  WithFile<MassPropertiesParameters> r;
  kMassPropertiesFields.read(node, r);
  MassPropertiesParameters& p = r.p;
  const std::string path = resolve_data_file(base_directory, r.file);
  const CsvTable csv = read_file(node, path,
                                 {"time_s", "mass_kg", "x_cg_m", "y_cg_m", "z_cg_m", "Ixx_kg_m2",
                                  "Iyy_kg_m2", "Izz_kg_m2", "Ixy_kg_m2", "Ixz_kg_m2", "Iyz_kg_m2"});
  MassPropertiesTable& t = p.table;
  t.source = path;
  t.line_numbers = csv.line_numbers;
  t.time_s = csv.column("time_s");
  t.mass_kg = csv.column("mass_kg");
  t.x_cg_m = csv.column("x_cg_m");
  t.y_cg_m = csv.column("y_cg_m");
  t.z_cg_m = csv.column("z_cg_m");
  t.Ixx_kg_m2 = csv.column("Ixx_kg_m2");
  t.Iyy_kg_m2 = csv.column("Iyy_kg_m2");
  t.Izz_kg_m2 = csv.column("Izz_kg_m2");
  t.Ixy_kg_m2 = csv.column("Ixy_kg_m2");
  t.Ixz_kg_m2 = csv.column("Ixz_kg_m2");
  t.Iyz_kg_m2 = csv.column("Iyz_kg_m2");
  try {
    MassProperties check(p);  // the model's validation, at start-up
  } catch (const std::exception& e) {
    throw ConfigError(node.path() + "/file", e.what());
  }
  return p;
}

MassPropertiesParameters stack_mass_on_burn_clock(MassPropertiesParameters stack_mass,
                                                  const SolidMotorParameters& motor) {
  stack_mass.time_scale = motor.burn_rate_scale;
  return stack_mass;
}

void check_stack_mass_covers_burn(const SolidMotorParameters& motor, const MassPropertiesParameters& stack_mass,
                                  const std::string& stack_mass_path) {
  if (stack_mass.key != MassPropertiesKey::kTime || motor.table.burn_time_s.empty() ||
      stack_mass.table.time_s.size() < 2) {
    return;  // keyed on mass (it follows the mass state), or constant
  }
  const double t_burn = motor.table.burn_time_s.back();
  const double t_end = stack_mass.table.time_s.back();
  constexpr double kSlack_s = 1e-9;  // [s] same breakpoint written twice
  if (t_end + kSlack_s < t_burn) {
    const auto at_last_row = [](const std::string& source, const std::vector<std::size_t>& lines) {
      return lines.empty() ? source : fmt::format("{}:{}", source, lines.back());
    };
    throw ConfigError(stack_mass_path + "/file",
                      fmt::format("{}: the stack mass table ends at time_s = {} s, but the motor burns until {} s "
                                  "({}): the burn time runs past the mass table",
                                  at_last_row(stack_mass.table.source, stack_mass.table.line_numbers), t_end, t_burn,
                                  at_last_row(motor.table.source, motor.table.line_numbers)));
  }
}

}  // namespace rlvsim
