#pragma once
// TrimMap: the winged body's trim against Mach and angle of attack, solved
// once at construction from the aero tables (sim/mission/trim_solver.h through the
// control sharing, aerodynamic effectors) and interpolated bilinearly
// (model/table.h) during the run. It holds, per unit q, the trim demand D given
// to the control sharing and the surfaces' effectiveness, both smooth
// functions of the flight condition (the deflections themselves have kinks
// where a surface saturates and the next takes over, which interpolation would
// smear); the run hands them to the same sharing, so every limit and sequence
// is applied exactly, and the trim iteration (sim/mission/trim_solver.h) starts from
// D. The point-mass descent then costs three aero build-ups per evaluation
// instead of the full trim's fifteen.
//
// Why a map is exact enough: at beta = 0, zero body rates and a CM in the
// plane of symmetry (config/wbrv/mass: y_cg = 0) the lateral moments vanish
// and the pitch trim deflections depend on (Mach, alpha) alone: every moment
// scales with q S, and with the aerodynamic effectors the sharing takes no RCS
// in pitch, so one reference q serves all. The grid has the aero tables' Mach
// breakpoints (the tables are linear in Mach between them) and alpha every
// half of their breakpoint spacing; between grid points the map is an
// interpolation, and the run computes the loads at the resulting
// deflections exactly, so the trim's error shows as the residual moment
// (point-mass signal trim_residual_moment_body). Two maps: speed-brake window
// closed, and open (only its Mach range). Outside the grid the map holds its
// edge values.

#include <array>
#include <vector>

#include "model/control_allocation.h"
#include "model/table.h"
#include "model/winged_body_aero.h"
#include "sim/mission/mission_loads.h"

namespace rlvsim {

struct TrimMapGrid {
  std::vector<double> mach;       ///< [-] strictly increasing
  std::vector<double> alpha_rad;  ///< [rad] strictly increasing
};

class TrimMap {
 public:
  /// Solves the trim at every grid point (closed window on `grid`, open on
  /// `speed_brake_grid`; an empty Mach list means no open-window map).
  TrimMap(const MissionLoads& loads, const ControlAllocation& allocation, const Eigen::Vector3d& cm_body_m,
          const TrimMapGrid& grid, const TrimMapGrid& speed_brake_grid, double reference_q_Pa);

  /// The control-sharing inputs of the trim for the window at this flight
  /// condition: demand and effectiveness (interpolated per unit q, times q).
  ControlAllocationInputs inputs(SpeedBrakeWindow window, const AirData& air) const;

  /// The grid of the map the run uses for a window.
  static TrimMapGrid default_grid(const WingedBodyAeroParameters& aero, double alpha_min_rad, double alpha_max_rad,
                                  double mach_min = 0.0, double mach_max = 1e9);

 private:
  struct Map {
    bool present = false;
    std::vector<Table> entry;  ///< demand (3 axes), then effectiveness (6 plants), per unit q
  };
  Map solve(const MissionLoads& loads, const ControlAllocation& allocation, const Eigen::Vector3d& cm,
            const TrimMapGrid& grid, double q_ref, SpeedBrakeWindow window) const;
  Map closed_, open_;
};

}  // namespace rlvsim
