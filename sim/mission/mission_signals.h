#pragma once
// The signals of one evaluation of the WBRV mission (MissionSignals), the
// output-only signals derived from them outside the right-hand side
// (MissionOutputSignals: ranges, flight-path and bank angles, q-alpha, heat
// load, the booster's geodetic position), and the list of output signals
// written under /trajectory. Shared by the 6-DOF mission (sim/mission/mission_system.h)
// and the point-mass mode (sim/mission/point_mass_mission.h), so both write the same
// layout; the point mass leaves out what has no meaning without rotational
// dynamics (body rates, moments, sensed attitude, actuator states).

#include <array>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "model/actuator.h"
#include "model/ascent_aero.h"
#include "model/autopilot.h"
#include "model/control_allocation.h"
#include "model/descent_guidance.h"
#include "model/ellipsoid.h"
#include "model/heating.h"
#include "model/ins.h"
#include "model/mass_properties.h"
#include "model/solid_motor.h"
#include "model/trajectory_geometry.h"
#include "sim/core/core_signals.h"
#include "sim/core/flight_environment.h"
#include "sim/core/flight_signals.h"
#include "sim/config/mission_config.h"
#include "sim/mission/mission_phases.h"

namespace rlvsim {

/// One value per actuator of the bank, held in place: an evaluation (one per
/// right-hand side, root function and output row) allocates nothing.
class ActuatorValues {
 public:
  /// The mission's bank has 13 actuators; MissionSystem rejects a config with more than this.
  static constexpr std::size_t kCapacity = 32;

  /// n values v; std::length_error beyond kCapacity.
  void assign(std::size_t n, double v);
  std::size_t size() const { return size_; }
  double& operator[](std::size_t k) { return values_[k]; }
  double operator[](std::size_t k) const { return values_[k]; }
  operator std::span<const double>() const { return {values_.data(), size_}; }

 private:
  std::array<double, kCapacity> values_{};
  std::size_t size_ = 0;
};

/// Everything one evaluation derives, for the derivatives and the output.
struct MissionSignals {
  FlightSignals flight;
  MissionPhase phase = MissionPhase::kOnPad;
  double time_since_liftoff_s = 0.0;
  MassPropertiesState mass_properties;
  SolidMotorOutput motor;
  InsOutput ins;
  Eigen::Matrix3d C_eci_to_cmd_body = Eigen::Matrix3d::Identity();
  DescentGuidanceInputs descent_inputs;    ///< what the descent guidance saw (winged body)
  DescentGuidanceCommand descent_command;  ///< what it commanded (the bank-reversal g reads its heading error)
  double alpha_cmd_rad = 0.0, bank_cmd_rad = 0.0;
  Eigen::Vector3d omega_cmd_body = Eigen::Vector3d::Zero();  ///< [rad/s] commanded body rate (ascent programme)
  AutopilotOutput autopilot;
  ControlAllocationOutput allocation;
  ActuatorValues actuator_command_rad;
  ActuatorValues actuator_position_rad;
  Eigen::Vector3d F_fins_body = Eigen::Vector3d::Zero(), M_fins_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d M_rcs_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d trim_moment_body_N_m = Eigen::Vector3d::Zero();  ///< [N m] feedforward of the winged body
  double speed_brake_flare_rad = 0.0;  ///< [rad] rudder flare, (right - left) / 2
  double heat_flux_W_m2 = 0.0;
  double q_alpha_Pa_rad = 0.0;
  double downrange_m = 0.0, crossrange_m = 0.0;
  double flight_path_angle_rad = 0.0, bank_angle_rad = 0.0;
  double load_factor = 0.0;  ///< |F_aero| / (m g0)
  Eigen::Vector3d booster_r_eci = Eigen::Vector3d::Zero(), booster_v_eci = Eigen::Vector3d::Zero();
  double booster_altitude_m = 0.0;
  Ellipsoid::Geodetic booster_geodetic;
  double booster_downrange_m = 0.0;
  double heat_load_J_m2 = 0.0;
  double weight_N = 0.0;
};

/// The discrete state of the mission, changed only by event handlers.
struct MissionMode {
  MissionPhase phase = MissionPhase::kOnPad;
  AscentAeroMode ascent_aero = AscentAeroMode::kLiftoffNodal;
  ControlModes control;
  BankSide bank_side = BankSide::kRight;
  std::vector<ActuatorMode> actuators;
  double t_liftoff_s = 0.0;
  /// [s] time of the last bank reversal (-infinity: none yet; the lockout of model/descent_guidance.h)
  double last_bank_reversal_s = -std::numeric_limits<double>::infinity();
  bool booster_impacted = false;
  double booster_mass_kg = 0.0;
};

/// Derives the output-only signals (kept out of the right-hand side).
class MissionOutputSignals {
 public:
  /// Keeps references to the environment and the heating model (members of the same system).
  MissionOutputSignals(const FlightEnvironment& environment, const StagnationHeating& heating,
                       Ellipsoid::Geodetic launch_point, double launch_azimuth_rad)
      : environment_(environment), heating_(heating), launch_point_(launch_point),
        track_(launch_point.latitude_rad, launch_point.longitude_rad, launch_azimuth_rad,
               environment.earth().equatorial_radius_m) {}

  /// Geodetic position of the booster from s.booster_r_eci.
  void locate_booster(MissionSignals& s) const;
  /// Heat load, q-alpha, downrange and crossrange, flight-path and bank angles, booster range.
  void derive(std::span<const double> y, MissionSignals& s) const;
  const Ellipsoid::Geodetic& launch_point() const { return launch_point_; }

 private:
  const FlightEnvironment& environment_;
  const StagnationHeating& heating_;
  Ellipsoid::Geodetic launch_point_;
  GroundTrack track_;  ///< downrange and crossrange from the launch point along the launch azimuth
};

/// [m/s^2] the spent booster's acceleration in ECI after separation (3-DOF,
/// ballistic): gravitation and the drag of its C_D A on the Earth-relative
/// velocity, from s.booster_r_eci, s.booster_v_eci and s.booster_altitude_m.
Eigen::Vector3d booster_acceleration_eci(const FlightEnvironment& environment, const BoosterBodyParameters& booster,
                                         double booster_mass_kg, const MissionSignals& s);

/// The mission's output signals: the core set, then the mission's, then two
/// per actuator (deflection_<name>, command_<name>). rotational = false (the
/// point mass): without omega_body, aero_moment_body, the sensed rates and
/// attitude, the moment demand, RCS and trim moments; the speed-brake flare is
/// written as trim_speed_brake.
std::vector<SignalDef<MissionSignals>> mission_signal_defs(const std::vector<std::string>& actuator_names,
                                                         bool rotational);

}  // namespace rlvsim
