#pragma once
// The WBRV mission section of a config ("mission"), parsed into the
// parameter structs of every model of the paper's Figure 1. Each sub-section
// is either an object or the name of a JSON file beside the config (so the
// vehicle data can be swapped as a whole): "motor": "booster/motor.json".
//
//   mission {
//     launch_azimuth_rad              launch azimuth, from north towards east
//     separation_dynamic_pressure_Pa  separation when q falls below it after burnout (paper: 2 kPa)
//     motor                           sim/config/propulsion_config.h parse_solid_motor
//     stack_mass, winged_body_mass    sim/config/propulsion_config.h parse_mass_properties
//     stack_aero                      sim/config/aero_config.h parse_ascent_aero (eq. 20-22)
//     winged_body_aero                sim/config/aero_config.h parse_winged_body_aero (eq. 23-30)
//     actuators                       sim/config/actuator_config.h (list of actuators)
//     navigation, heating             sim/config/navigation_config.h
//     gnc                             sim/config/gnc_config.h (guidance, autopilot, control sharing)
//     fins {area_m2, normal_force_slope_per_rad, station_m, radius_m}   fin-tip control surfaces
//     booster {drag_coefficient, reference_area_m2}   the spent booster after separation (3-DOF)
//   }

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/actuator.h"
#include "model/mass_properties.h"
#include "model/solid_motor.h"
#include "model/winged_body_aero.h"
#include "sim/config/aero_config.h"
#include "sim/config/gnc_config.h"
#include "sim/config/navigation_config.h"

namespace rlvsim {

/// The booster's four fins (fin-tip control, section 3.8): each a flat
/// surface whose normal force is q S CN_delta delta at the given station.
struct FinParameters {
  double area_m2 = 0.3;                     ///< [m^2] planform area of one fin
  double normal_force_slope_per_rad = 3.0;  ///< [1/rad] CN_delta of one fin on its own area
  double station_m = -14.5;                 ///< [m] body x of the fins' centre of pressure (nose tip = 0)
  double radius_m = 0.8;                    ///< [m] distance of the fin centre of pressure from the body axis
};

/// The spent booster after separation: a ballistic point mass (3-DOF).
struct BoosterBodyParameters {
  double drag_coefficient = 0.8;       ///< [-] C_D on the reference area, tumbling cylinder
  double reference_area_m2 = 9.0;      ///< [m^2] e.g. length x diameter of a tumbling 9 m x 1 m booster
};

struct MissionConfig {
  double launch_azimuth_rad = 1.5707963267948966;
  double separation_dynamic_pressure_Pa = 2000.0;
  SolidMotorParameters motor;
  MassPropertiesParameters stack_mass;
  MassPropertiesParameters winged_body_mass;
  AscentAeroConfig stack_aero;
  WingedBodyAeroParameters winged_body_aero;
  std::vector<ActuatorParameters> actuators;
  NavigationParameters navigation;
  HeatingParameters heating;
  GncParameters gnc;
  FinParameters fins;
  BoosterBodyParameters booster;
};

/// Parses /mission (node path "/mission"); base_directory resolves files.
MissionConfig parse_mission(const ConfigNode& node, const std::string& base_directory);

}  // namespace rlvsim
