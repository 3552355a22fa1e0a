#pragma once
// AscentOptimizer: the reference trajectory of paper section 4 (Figure 5) by
// point-mass trajectory optimisation. The design: a vertical rise to clear the
// pad, then the steering that maximises Mach at burn-out, subject to
//   max q            <= max_dynamic_pressure_Pa     (lift-off to separation)
//   max |q alpha|    <= max_q_alpha_Pa_rad          (lift-off to separation, alpha total)
//   apogee in [min_apogee_m, max_apogee_m]          (the mission's 65-70 km)
// flown by the point-mass mission (sim/mission/point_mass_mission.h) with the
// config's Earth, atmosphere, wind, propulsion, mass and aerodynamics.
//
// Parameterisation: the pitch angle (elevation of body x above the
// launch-point horizontal, model/ascent_guidance.h) at knot times after
// lift-off; the profile is 90 deg until the end of the vertical rise, then a
// monotone cubic (model/monotone_cubic.h) through (t_vr, 90 deg) and the knots,
// held after the last knot. Yaw and roll keep the config's table. The profile
// is sampled every table_step_s into the steering table, and the point-mass
// runs fly exactly that table (what is optimised is what is written).
//
// Optimiser: NLopt's COBYLA (M. J. D. Powell 1994, derivative-free with
// nonlinear inequality constraints; libnlopt-cxx-dev), on the knot pitches in
// radians within [min_pitch_rad, max_pitch_rad], constraints scaled to O(1)
// (q and q-alpha by their limits, apogee by 1 km). Deterministic: the same
// config gives the same table.
//
// Settings: config section "optimize" (inline, or a JSON file beside the config):
//   knot_times_s [s] (increasing, after the vertical rise), max_dynamic_pressure_Pa,
//   max_q_alpha_Pa_rad, min_apogee_m, max_apogee_m, max_evaluations,
//   relative_tolerance (on the knot pitches), initial_step_rad,
//   table_step_s, table_end_s, min_pitch_rad, max_pitch_rad, sample_interval_s
//   (the grid on which max q and max q-alpha are taken), constraint_margin.
// The result is the best flight (highest burn-out Mach) that met the true
// limits; COBYLA's own last point is used only if no flight did.

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/config_reader.h"
#include "model/ascent_guidance.h"
#include "sim/config/sim_config.h"

namespace rlvsim {

struct AscentOptimizationSettings {
  std::vector<double> knot_times_s{10, 15, 20, 30, 40, 55, 70, 91, 105, 120};
  double max_dynamic_pressure_Pa = 80000.0;
  double max_q_alpha_Pa_rad = 1000.0;
  double min_apogee_m = 65000.0;
  double max_apogee_m = 70000.0;
  int max_evaluations = 400;
  double relative_tolerance = 1e-4;
  double initial_step_rad = 0.02;
  double table_step_s = 1.0;
  double table_end_s = 140.0;
  double min_pitch_rad = 0.0;
  double max_pitch_rad = 1.5707963267948966;
  double sample_interval_s = 0.05;
  /// [-] COBYLA works to limits tightened by this fraction (q and q-alpha
  /// times 1 - margin; the apogee band shrunk by margin of its width at each end)
  double constraint_margin = 0.02;
};

/// Parses /optimize (ConfigError naming the path).
AscentOptimizationSettings parse_ascent_optimization(const ConfigNode& node, const std::string& base_directory);

/// What one point-mass ascent (lift-off to apogee) gives.
struct AscentPerformance {
  bool success = false;
  std::string message;                ///< the failure, if any
  double burnout_time_s = 0.0;        ///< [s] since the launch epoch
  double burnout_mach = 0.0;          ///< [-]
  double burnout_altitude_m = 0.0;    ///< [m]
  double separation_time_s = 0.0;     ///< [s]
  double apogee_m = 0.0;              ///< [m] geodetic
  double max_dynamic_pressure_Pa = 0.0;   ///< [Pa] lift-off to separation
  double max_q_alpha_Pa_rad = 0.0;        ///< [Pa rad] lift-off to separation
  double max_q_alpha_time_s = 0.0;        ///< [s]
};

struct AscentOptimizationResult {
  std::vector<double> knot_pitch_rad;   ///< optimised knots
  AscentPerformance initial, optimum;   ///< of the starting guess and of the optimum
  AscentGuidanceParameters guidance;    ///< the optimised steering (sampled table)
  int evaluations = 0;
  std::string nlopt_result;             ///< NLopt's return code, in words
  bool feasible = false;                ///< the optimum meets every constraint
};

class AscentOptimizer {
 public:
  /// config: a WBRV mission config (its "optimize" section, or the defaults).
  explicit AscentOptimizer(const SimConfig& config);

  /// The steering of a knot vector (the sampled table; yaw and roll from the config).
  AscentGuidanceParameters steering(const std::vector<double>& knot_pitch_rad) const;
  /// The point-mass ascent with a given steering, lift-off to apogee.
  AscentPerformance fly(const AscentGuidanceParameters& steering) const;
  /// The knots of the config's own steering table (the starting guess).
  std::vector<double> initial_knots() const;
  /// Runs COBYLA from the starting guess; progress (evaluation, performance) to the callback if set.
  AscentOptimizationResult optimize(const std::function<void(int, const AscentPerformance&)>& progress = {}) const;

  const AscentOptimizationSettings& settings() const { return settings_; }

 private:
  SimConfig config_;
  AscentOptimizationSettings settings_;
};

/// Writes the steering as a CSV table (time_s, pitch_deg, yaw_deg, roll_deg)
/// and the ascent_guidance JSON section that names it (same stem, ".csv"),
/// with the optimisation record (objective, constraints, result) as provenance.
/// Returns the CSV path.
std::string write_steering_files(const std::string& json_path, const AscentOptimizationResult& result,
                                 const AscentOptimizationSettings& settings, const std::string& source_config);

}  // namespace rlvsim
