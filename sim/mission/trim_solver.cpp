#include "sim/mission/trim_solver.h"

namespace rlvsim {

TrimSolution solve_trim(const std::function<AeroLoads(const SurfaceCommands&)>& loads_at,
                        const ControlAllocation& allocation, ControlAllocationInputs ci, const ControlModes& modes,
                        int allocations, const std::optional<Eigen::Vector3d>& initial_demand,
                        const std::function<AeroLoads(const SurfaceCommands&)>& final_loads_at) {
  TrimSolution out;
  Eigen::Vector3d D_prev = Eigen::Vector3d::Zero(), R_prev = Eigen::Vector3d::Zero(), D;
  bool have_previous = false;
  if (initial_demand) {
    D = *initial_demand;
  } else {
    out.loads = loads_at(SurfaceCommands{});
    R_prev = out.loads.M_cm_body_N_m;
    D = -R_prev;
    have_previous = true;
  }
  for (int pass = 0; pass < allocations; ++pass) {
    ci.moment_demand_body_N_m = D;
    out.demand_body_N_m = D;
    out.allocation = allocation.allocate(ci, modes);
    const bool last = pass + 1 == allocations;
    out.loads = (last && final_loads_at) ? final_loads_at(out.allocation.deflections) : loads_at(out.allocation.deflections);
    if (last) break;
    const Eigen::Vector3d R = out.loads.M_cm_body_N_m + out.allocation.rcs_torque_body_N_m;
    Eigen::Vector3d D_next;
    for (int a = 0; a < 3; ++a) {
      const double dD = D[a] - D_prev[a], dR = R[a] - R_prev[a];
      const double slope = (have_previous && dD != 0.0) ? dR / dD : 0.0;
      D_next[a] = (slope >= 0.05 && slope <= 20.0) ? D[a] - R[a] / slope : D[a] - R[a];
    }
    have_previous = true;
    D_prev = D;
    R_prev = R;
    D = D_next;
  }
  return out;
}

}  // namespace rlvsim
