#pragma once
// solve_trim: the surface deflections (and RCS torque) that cancel the moment
// about the CM, through the mission's control sharing (model/control_allocation.h).
// The demand D on each axis that zeroes the residual R(D) = M(delta(D)) +
// T_rcs(D): one fixed-point step from D = -M(0), then secant steps
// D_{k+1} = D_k - R_k (D_k - D_{k-1}) / (R_k - R_{k-1}) where the last step
// moved the residual in proportion (slope in [0.05, 20]; otherwise, for a
// saturated plant or an axis at rest, a fixed-point step). A fixed number of
// allocations (no convergence test), so the result is a smooth function of
// the flight condition wherever no plant saturates. Used by the point-mass
// mission (sim/mission/point_mass_mission.h) and its trim map (sim/mission/trim_map.h).

#include <functional>
#include <optional>

#include "model/constant_aero.h"
#include "model/control_allocation.h"

namespace rlvsim {

struct TrimSolution {
  ControlAllocationOutput allocation;  ///< deflections and RCS torque of the trim
  AeroLoads loads;                     ///< [N, N m] force and moment (about the CM, without the RCS) at them
  Eigen::Vector3d demand_body_N_m = Eigen::Vector3d::Zero();  ///< [N m] the demand D of the last allocation
};

/// loads_at(d): force and moment about the CM with deflections d; ci carries
/// the flight condition and the effectiveness (its demand is ignored). With an
/// initial demand (e.g. from sim/mission/trim_map.h) the iteration starts there and
/// the moment at zero deflection is not evaluated.
/// final_loads_at, if given, evaluates the last allocation's loads (e.g. the
/// full model after cheaper inner passes).
TrimSolution solve_trim(const std::function<AeroLoads(const SurfaceCommands&)>& loads_at,
                        const ControlAllocation& allocation, ControlAllocationInputs ci, const ControlModes& modes,
                        int allocations = 3, const std::optional<Eigen::Vector3d>& initial_demand = std::nullopt,
                        const std::function<AeroLoads(const SurfaceCommands&)>& final_loads_at = {});

}  // namespace rlvsim
