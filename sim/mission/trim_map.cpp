#include "sim/mission/trim_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/mission/trim_solver.h"

namespace rlvsim {

namespace {

/// What the map holds per grid point, per unit dynamic pressure: the trim
/// demand D (roll, pitch, yaw) [N m/Pa] and the surfaces' effectiveness [N m/(rad Pa)].
constexpr std::array<const char*, 9> kEntryNames = {
    "demand_roll",         "demand_pitch",       "demand_yaw",         "outer_elevon_roll", "body_flap_pitch",
    "speed_brake_pitch",   "inner_elevon_pitch", "outer_elevon_pitch", "rudder_yaw"};
constexpr std::array<double ControlEffectiveness::*, 6> kEffectiveness = {
    &ControlEffectiveness::outer_elevon_roll,  &ControlEffectiveness::body_flap_pitch,
    &ControlEffectiveness::speed_brake_pitch,  &ControlEffectiveness::inner_elevon_pitch,
    &ControlEffectiveness::outer_elevon_pitch, &ControlEffectiveness::rudder_yaw};

}  // namespace

TrimMapGrid TrimMap::default_grid(const WingedBodyAeroParameters& aero, double alpha_min_rad, double alpha_max_rad,
                                  double mach_min, double mach_max) {
  TrimMapGrid g;
  const auto& mach = aero.basic.Cm.axes().at(0).breakpoints;
  const auto& alpha = aero.basic.Cm.axes().at(1).breakpoints;
  for (double m : mach) {
    if (m >= mach_min && m <= mach_max) g.mach.push_back(m);
  }
  // Alpha: the breakpoints and their midpoints within [alpha_min, alpha_max],
  // plus one point beyond each end so the range is covered.
  std::vector<double> a;
  for (std::size_t i = 0; i < alpha.size(); ++i) {
    a.push_back(alpha[i]);
    if (i + 1 < alpha.size()) a.push_back(0.5 * (alpha[i] + alpha[i + 1]));
  }
  std::size_t lo = 0, hi = a.size() - 1;
  while (lo + 1 < a.size() && a[lo + 1] <= alpha_min_rad) ++lo;
  while (hi > 0 && a[hi - 1] >= alpha_max_rad) --hi;
  g.alpha_rad.assign(a.begin() + static_cast<long>(lo), a.begin() + static_cast<long>(hi) + 1);
  return g;
}

TrimMap::TrimMap(const MissionLoads& loads, const ControlAllocation& allocation, const Eigen::Vector3d& cm,
                 const TrimMapGrid& grid, const TrimMapGrid& speed_brake_grid, double q_ref) {
  closed_ = solve(loads, allocation, cm, grid, q_ref, SpeedBrakeWindow::kClosed);
  if (!speed_brake_grid.mach.empty()) open_ = solve(loads, allocation, cm, speed_brake_grid, q_ref, SpeedBrakeWindow::kOpen);
}

TrimMap::Map TrimMap::solve(const MissionLoads& loads, const ControlAllocation& allocation, const Eigen::Vector3d& cm,
                            const TrimMapGrid& grid, double q_ref, SpeedBrakeWindow window) const {
  if (grid.mach.empty() || grid.alpha_rad.empty()) throw std::invalid_argument("trim map: empty grid");
  ControlModes modes;
  modes.phase = FlightPhase::kDescent;
  modes.effectors = ControlEffectors::kAerodynamic;
  modes.speed_brake = window;
  modes.rudder = RudderYaw::kDisabled;  // no yaw moment to trim at beta = 0 (file comment)
  std::vector<std::vector<double>> values(kEntryNames.size());
  for (double mach : grid.mach) {
    for (double alpha : grid.alpha_rad) {
      AirData air;
      air.mach = mach;
      air.alpha_rad = alpha;
      air.beta_rad = 0.0;
      air.dynamic_pressure_Pa = q_ref;
      air.airspeed_m_s = 300.0 * std::max(mach, 0.1);  // enters only the rate terms, which are zero here
      ControlAllocationInputs ci;
      ci.dynamic_pressure_Pa = q_ref;
      ci.mach = mach;
      ci.alpha_rad = alpha;
      ci.effectiveness = loads.effectiveness(false, air, cm, 0.0, 0.0);
      const TrimSolution t = solve_trim(
          [&](const SurfaceCommands& d) { return loads.winged_body(air, Eigen::Vector3d::Zero(), d, cm); }, allocation,
          ci, modes);
      for (int a = 0; a < 3; ++a) values[a].push_back(t.demand_body_N_m[a] / q_ref);
      for (std::size_t k = 0; k < kEffectiveness.size(); ++k) {
        values[3 + k].push_back(ci.effectiveness.*kEffectiveness[k] / q_ref);
      }
    }
  }
  Map m;
  m.present = true;
  const std::vector<TableAxis> axes = {TableAxis{"mach", grid.mach, EdgePolicy::kClamp},
                                       TableAxis{"alpha_rad", grid.alpha_rad, EdgePolicy::kClamp}};
  for (std::size_t k = 0; k < kEntryNames.size(); ++k) m.entry.emplace_back(kEntryNames[k], axes, values[k]);
  return m;
}

ControlAllocationInputs TrimMap::inputs(SpeedBrakeWindow window, const AirData& air) const {
  const Map& m = (window == SpeedBrakeWindow::kOpen && open_.present) ? open_ : closed_;
  const double q = air.dynamic_pressure_Pa;
  ControlAllocationInputs ci;
  ci.dynamic_pressure_Pa = q;
  ci.mach = air.mach;
  ci.alpha_rad = air.alpha_rad;
  for (int a = 0; a < 3; ++a) ci.moment_demand_body_N_m[a] = q * m.entry[a].at(air.mach, air.alpha_rad);
  for (std::size_t k = 0; k < kEffectiveness.size(); ++k) {
    ci.effectiveness.*kEffectiveness[k] = q * m.entry[3 + k].at(air.mach, air.alpha_rad);
  }
  return ci;
}

}  // namespace rlvsim
