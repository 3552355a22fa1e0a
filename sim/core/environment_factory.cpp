#include "sim/core/environment_factory.h"

#include "model/table_atmosphere.h"
#include "model/us1976_atmosphere.h"
#include "model/vacuum_above_atmosphere.h"

namespace rlvsim {

Gravity make_gravity(const SimConfig& config) { return Gravity(config.earth, config.gravity.model); }

namespace {
std::unique_ptr<Atmosphere> make_base_atmosphere(const AtmosphereConfig& a) {
  const bool error_outside = a.altitude_policy == AtmosphereConfig::AltitudePolicy::kError;
  if (a.model == AtmosphereConfig::Model::kTable) {
    TableAtmosphereParameters params;
    params.edge = error_outside ? EdgePolicy::kError : EdgePolicy::kClamp;
    return std::make_unique<TableAtmosphere>(a.table.value(), params);  // checked by parse_config
  }
  US1976AtmosphereConfig c;
  c.out_of_domain = error_outside ? US1976AtmosphereConfig::OutOfDomain::kThrow
                                  : US1976AtmosphereConfig::OutOfDomain::kClamp;
  return std::make_unique<US1976Atmosphere>(c);
}
}  // namespace

std::unique_ptr<Atmosphere> make_atmosphere(const SimConfig& config) {
  std::unique_ptr<Atmosphere> base = make_base_atmosphere(config.atmosphere);
  if (!config.atmosphere.vacuum_above_m) return base;
  return std::make_unique<VacuumAboveAtmosphere>(std::move(base), *config.atmosphere.vacuum_above_m);
}

WindModel make_wind(const SimConfig& config) {
  const WindConfig& w = config.wind;
  if (w.model == WindConfig::Model::kConstant) return WindModel::constant(w.constant_ned_m_s);
  if (w.model == WindConfig::Model::kNone) return WindModel();
  const WindProfileTables& profile = w.profile.value();  // read by parse_config
  Table north = profile.north_m_s;
  Table east = profile.east_m_s;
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
  if (w.perturbation) model = model.with_perturbation(wind_perturbation_model(*w.perturbation));
  return model;
}

}  // namespace rlvsim
