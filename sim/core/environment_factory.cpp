#include "sim/core/environment_factory.h"

#include <filesystem>

#include "io/config_reader.h"
#include "io/csv_table.h"
#include "model/table_atmosphere.h"
#include "model/us1976_atmosphere.h"
#include "model/vacuum_above_atmosphere.h"

namespace rlvsim {

std::string resolve_data_path(const SimConfig& config, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute() || config.base_directory.empty()) return path;
  return (std::filesystem::path(config.base_directory) / p).lexically_normal().string();
}

Gravity make_gravity(const SimConfig& config) {
  return Gravity(config.earth,
                 config.gravity.model == "point_mass" ? GravityModel::kPointMass : GravityModel::kJ2);
}

namespace {
std::unique_ptr<Atmosphere> make_base_atmosphere(const SimConfig& config) {
  const AtmosphereConfig& a = config.atmosphere;
  if (a.model == "table") {
    const std::string path = resolve_data_path(config, a.file);
    const CsvTable csv =
        read_csv_table(path, {"altitude_m", "temperature_K", "pressure_Pa", "density_kg_m3"});
    AtmosphereTableData data{csv.column("altitude_m"), csv.column("temperature_K"),
                             csv.column("pressure_Pa"), csv.column("density_kg_m3")};
    TableAtmosphereParameters params;
    params.edge = a.altitude_policy == "error" ? EdgePolicy::kError : EdgePolicy::kClamp;
    try {
      return std::make_unique<TableAtmosphere>(data, params);
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ": " + e.what());
    }
  }
  US1976AtmosphereConfig c;
  c.out_of_domain = a.altitude_policy == "error" ? US1976AtmosphereConfig::OutOfDomain::kThrow
                                                 : US1976AtmosphereConfig::OutOfDomain::kClamp;
  return std::make_unique<US1976Atmosphere>(c);
}
}  // namespace

std::unique_ptr<Atmosphere> make_atmosphere(const SimConfig& config) {
  std::unique_ptr<Atmosphere> base;
  try {
    base = make_base_atmosphere(config);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {  // the table file: name its JSON path too
    throw ConfigError("/atmosphere/file", e.what());
  }
  if (!config.atmosphere.vacuum_above_m) return base;
  return std::make_unique<VacuumAboveAtmosphere>(std::move(base), *config.atmosphere.vacuum_above_m);
}

WindPerturbation make_wind_perturbation(const SimConfig& config, const WindPerturbationConfig& w) {
  WindPerturbationParameters p;
  try {
    const std::string path = resolve_data_path(config, w.file);
    const CsvTable csv = read_csv_table(path, {w.altitude_column, w.north_sigma_column, w.east_sigma_column});
    p.altitude_m = csv.column(w.altitude_column);
    p.sigma_north_m_s = csv.column(w.north_sigma_column);
    p.sigma_east_m_s = csv.column(w.east_sigma_column);
    p.source = path;
  } catch (const std::exception& e) {
    throw ConfigError(w.path + "/file", e.what());
  }
  p.correlation_length_m = w.correlation_length_m;
  p.north_amplitudes = w.north_amplitudes;
  p.east_amplitudes = w.east_amplitudes;
  try {
    return WindPerturbation(std::move(p));
  } catch (const std::exception& e) {  // too few amplitudes for L, or a bad sigma row (the message says which)
    throw ConfigError(w.path, e.what());
  }
}

namespace {
WindModel make_wind_model(const SimConfig& config) {
  const WindConfig& w = config.wind;
  if (w.model == "constant") return WindModel::constant(w.constant_ned_m_s);
  if (w.model == "profile") {
    const std::string path = resolve_data_path(config, w.file);
    CsvTable csv = read_csv_table(path, {w.altitude_column, w.north_column, w.east_column});
    csv.scale_column(w.altitude_column, w.altitude_scale_m);
    Table north = table_from_csv(csv, w.altitude_column, w.north_column, EdgePolicy::kClamp, w.interpolation);
    Table east = table_from_csv(csv, w.altitude_column, w.east_column, EdgePolicy::kClamp, w.interpolation);
    if (w.scale != 1.0) {
      auto scaled = [&](const Table& t) {
        std::vector<double> v = t.values();
        for (double& x : v) x *= w.scale;
        return Table(t.name(), t.axes(), v);
      };
      north = scaled(north);
      east = scaled(east);
    }
    WindModel model = WindModel::profile(std::move(north), std::move(east));
    if (w.perturbation) model = model.with_perturbation(make_wind_perturbation(config, *w.perturbation));
    return model;
  }
  return WindModel();
}
}  // namespace

WindModel make_wind(const SimConfig& config) {
  try {
    return make_wind_model(config);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {  // the profile file: name its JSON path too
    throw ConfigError("/wind/file", e.what());
  }
}

}  // namespace rlvsim
