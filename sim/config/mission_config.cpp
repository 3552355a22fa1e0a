#include "sim/config/mission_config.h"

#include "io/config_reader.h"
#include "sim/config/actuator_config.h"
#include "sim/config/config_fields.h"
#include "sim/config/config_section.h"
#include "sim/config/propulsion_config.h"

namespace rlvsim {

namespace {

/// /mission while it is read.
struct MissionReading {
  MissionConfig m;
  std::string base_directory;
};

const Fields<FinParameters> kFinFields{
    "/mission/fins",
    {note_field<FinParameters>("description"),
     {"area_m2", [](auto& n, auto& k, auto& f) { f.area_m2 = n.positive(k); }},
     {"normal_force_slope_per_rad", [](auto& n, auto& k, auto& f) { f.normal_force_slope_per_rad = n.positive(k); }},
     {"station_m", [](auto& n, auto& k, auto& f) { f.station_m = n.number(k); }},
     {"radius_m", [](auto& n, auto& k, auto& f) { f.radius_m = n.positive(k); }}}};

const Fields<BoosterBodyParameters> kBoosterFields{
    "/mission/booster",
    {note_field<BoosterBodyParameters>("description"),
     {"drag_coefficient", [](auto& n, auto& k, auto& b) { b.drag_coefficient = n.non_negative(k); }},
     {"reference_area_m2", [](auto& n, auto& k, auto& b) { b.reference_area_m2 = n.positive(k); }}}};

/// Field `key`: a section (inline object or JSON file, sim/config/config_section.h)
/// parsed by `parse` into the member the setter names.
template <class T>
Field<MissionReading> section_field(std::string key, T MissionConfig::*member,
                                    T (*parse)(const ConfigNode&, const std::string&)) {
  return {std::move(key), [member, parse](const ConfigNode& n, const std::string& k, MissionReading& r) {
            r.m.*member = section<T>(n, k, r.base_directory, parse);
          }};
}

const Fields<MissionReading> kMissionFields{
    "/mission",
    {note_field<MissionReading>("description"),
     {"launch_azimuth_rad",
      [](auto& n, auto& k, auto& r) { r.m.launch_azimuth_rad = n.in_range(k, -6.283185307179586, 6.283185307179586); }},
     {"separation_dynamic_pressure_Pa",
      [](auto& n, auto& k, auto& r) { r.m.separation_dynamic_pressure_Pa = n.positive(k, 2000.0); }},
     section_field("motor", &MissionConfig::motor, parse_solid_motor),
     {"stack_mass",
      [](auto& n, auto& k, auto& r) {
        // The stack table is read on the motor's burn clock (its burn-rate scale, model/solid_motor.h).
        r.m.stack_mass = stack_mass_on_burn_clock(
            section<MassPropertiesParameters>(n, k, r.base_directory, parse_mass_properties), r.m.motor);
        check_stack_mass_covers_burn(r.m.motor, r.m.stack_mass, n.path() + "/" + k);
      }},
     section_field("winged_body_mass", &MissionConfig::winged_body_mass, parse_mass_properties),
     section_field("stack_aero", &MissionConfig::stack_aero, parse_ascent_aero),
     section_field("winged_body_aero", &MissionConfig::winged_body_aero, parse_winged_body_aero),
     section_field("actuators", &MissionConfig::actuators, parse_actuators),
     section_field("navigation", &MissionConfig::navigation, parse_navigation),
     section_field("heating", &MissionConfig::heating, parse_heating),
     section_field("gnc", &MissionConfig::gnc, parse_gnc),
     {"fins", [](auto& n, auto& k, auto& r) {
        if (const auto f = n.optional_child(k)) kFinFields.read(*f, r.m.fins);
      }},
     {"booster", [](auto& n, auto& k, auto& r) {
        if (const auto b = n.optional_child(k)) kBoosterFields.read(*b, r.m.booster);
      }}}};

}  // namespace

MissionConfig parse_mission(const ConfigNode& n, const std::string& base) {
  MissionReading r;
  r.base_directory = base;
  kMissionFields.read(n, r);
  return std::move(r.m);
}

}  // namespace rlvsim
