#include "sim/config/mission_config.h"

#include "io/config_reader.h"
#include "sim/config/actuator_config.h"
#include "sim/config/config_section.h"
#include "sim/config/propulsion_config.h"

namespace rlvsim {


MissionConfig parse_mission(const ConfigNode& n, const std::string& base) {
  n.expect_only({"description", "launch_azimuth_rad", "separation_dynamic_pressure_Pa", "motor", "stack_mass",
                 "winged_body_mass", "stack_aero", "winged_body_aero", "actuators", "navigation", "heating", "gnc",
                 "fins", "booster"});
  MissionConfig m;
  m.launch_azimuth_rad = n.in_range("launch_azimuth_rad", -6.283185307179586, 6.283185307179586);
  m.separation_dynamic_pressure_Pa = n.positive("separation_dynamic_pressure_Pa", 2000.0);
  m.motor = section<SolidMotorParameters>(n, "motor", base, parse_solid_motor);
  // The stack table is read on the motor's burn clock (its burn-rate scale, model/solid_motor.h).
  m.stack_mass = stack_mass_on_burn_clock(
      section<MassPropertiesParameters>(n, "stack_mass", base, parse_mass_properties), m.motor);
  check_stack_mass_covers_burn(m.motor, m.stack_mass, n.path() + "/stack_mass");
  m.winged_body_mass = section<MassPropertiesParameters>(n, "winged_body_mass", base, parse_mass_properties);
  m.stack_aero = section<AscentAeroConfig>(n, "stack_aero", base, parse_ascent_aero);
  m.winged_body_aero = section<WingedBodyAeroParameters>(n, "winged_body_aero", base, parse_winged_body_aero);
  m.actuators = section<std::vector<ActuatorParameters>>(n, "actuators", base, parse_actuators);
  m.navigation = section<NavigationParameters>(n, "navigation", base, parse_navigation);
  m.heating = section<HeatingParameters>(n, "heating", base, parse_heating);
  m.gnc = section<GncParameters>(n, "gnc", base, parse_gnc);
  if (const auto f = n.optional_child("fins")) {
    f->expect_only({"description", "area_m2", "normal_force_slope_per_rad", "station_m", "radius_m"});
    m.fins.area_m2 = f->positive("area_m2");
    m.fins.normal_force_slope_per_rad = f->positive("normal_force_slope_per_rad");
    m.fins.station_m = f->number("station_m");
    m.fins.radius_m = f->positive("radius_m");
  }
  if (const auto b = n.optional_child("booster")) {
    b->expect_only({"description", "drag_coefficient", "reference_area_m2"});
    m.booster.drag_coefficient = b->non_negative("drag_coefficient");
    m.booster.reference_area_m2 = b->positive("reference_area_m2");
  }
  return m;
}

}  // namespace rlvsim
