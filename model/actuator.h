#pragma once
// Actuator: a control-surface or thrust-vector actuator as a second-order
// system with a rate limit and hard position stops, written as a hybrid
// system (continuous dynamics per discrete mode, mode switches at located
// events) so that the right-hand side stays pure.
//
// The paper models the fin and SITVC actuators, and the actuators of the
// aerodynamic surfaces, as second-order systems (sections 3.8 and 3.11); it
// gives no natural frequency, damping, rate or position limit except the
// maximum body flap (+-20 deg) and elevon (+-30 deg) deflections (section 4).
// The WBRV values are representative estimates in config/wbrv/actuators.json.
//
// State (one StateLayout block "actuator_<name>" of size 2, units "rad, rad/s"):
//   delta      [rad]    deflection (the surface angle, or the equivalent jet
//                       deflection of the SITVC)
//   delta_dot  [rad/s]  deflection rate
// Parameters: ActuatorParameters below (config keys and valid ranges in
// sim/config/actuator_config.h).
// Input: command u [rad], the autopilot's deflection command (a pure function
// of the vehicle state; it must be continuous in time between events, see
// "Discontinuous commands" below).
//
// Dynamics per mode, with wn the natural frequency, zeta the damping ratio,
// R the rate limit and [delta_min, delta_max] the stops:
//   a_lin(delta, delta_dot, u) = wn^2 (u - delta) - 2 zeta wn delta_dot   [rad/s^2]
//   kLinear           delta' = delta_dot   delta_dot' = a_lin(delta, delta_dot, u)
//   kRateLimitedUp    delta' = +R          delta_dot' = 0   (delta_dot held at +R)
//   kRateLimitedDown  delta' = -R          delta_dot' = 0   (delta_dot held at -R)
//   kAtUpperStop      delta' = 0           delta_dot' = 0   (delta = delta_max, delta_dot = 0)
//   kAtLowerStop      delta' = 0           delta_dot' = 0   (delta = delta_min, delta_dot = 0)
// This is the order JSBSim's FGActuator applies its effects (lag, then rate
// limit, then position limit "hard stops"), made continuous: the linear
// dynamics drive the rate, the rate saturates at +-R (the rate integrator
// stops integrating while the linear acceleration pushes outward: a saturated
// integrator), and the position is held at a stop. Unlike a clip of the output
// only, the stop acts on the state: hitting it is an inelastic impact
// (delta_dot -> 0), so there is no wind-up behind the stop and the surface
// leaves the stop as soon as the linear acceleration points back inside.
//
// Guards (event functions) with their crossing direction. Each is continuous
// in (delta, delta_dot, u), independent of the mode; only the guards active in
// the current mode are to be root-searched:
//   guard                 g                               direction  active in
//   kEntersRateLimitUp    delta_dot - R          [rad/s]    rising     kLinear
//   kEntersRateLimitDown  delta_dot + R          [rad/s]    falling    kLinear
//   kHitsUpperStop        delta - delta_max      [rad]      rising     kLinear, kRateLimitedUp
//   kHitsLowerStop        delta - delta_min      [rad]      falling    kLinear, kRateLimitedDown
//   kLeavesRateLimitUp    a_lin(delta, +R, u)    [rad/s^2]  falling    kRateLimitedUp
//   kLeavesRateLimitDown  a_lin(delta, -R, u)    [rad/s^2]  rising     kRateLimitedDown
//   kLeavesUpperStop      a_lin(delta_max, 0, u) [rad/s^2]  falling    kAtUpperStop
//   kLeavesLowerStop      a_lin(delta_min, 0, u) [rad/s^2]  rising     kAtLowerStop
// The release guards use the held values (+-R, the stop) rather than the
// state, so a round-off drift of a held state cannot move them.
//
// Reset at a crossed guard (on_guard): first the state is put exactly on the
// guard's surface (entering or leaving a rate limit: delta_dot = +-R; hitting
// or leaving a stop: delta = stop, delta_dot = 0), then settle() chooses the
// mode from that state and the command, by the rules below. The new mode is
// therefore never chosen from the crossed guard alone: a surface that
// overshoots into a stop while the command lies inside bounces off (kLinear at
// the stop with delta_dot = 0) instead of sticking, and a rate peak that only
// touches R stays linear.
//
// settle(mode, delta, delta_dot, u): the consistent mode of a state.
//   1. Project the state onto the current mode's manifold (kRateLimitedUp:
//      delta_dot = +R; kAtUpperStop: delta = delta_max, delta_dot = 0; ...).
//   2. At or beyond a stop and not moving back inside (delta >= delta_max and
//      delta_dot >= 0): delta = delta_max, delta_dot = 0; kAtUpperStop if
//      a_lin(delta_max, 0, u) > 0, else kLinear. Mirrored for the lower stop.
//   3. Beyond a stop but moving back inside: delta is clamped to the stop.
//   4. At or beyond a rate limit (delta_dot >= R): delta_dot = R;
//      kRateLimitedUp if a_lin(delta, R, u) > 0, else kLinear. Mirrored.
//   5. Otherwise kLinear.
// A saturated mode is chosen only if its release guard is strictly positive
// (negative for the lower/down modes): a tangency stays linear, because a
// saturated mode whose release guard starts at exactly zero could never be
// released (CVODE ignores a root at the start and its sign reference would
// then start on the far side).
//
// No chattering (Drake's rimless-wheel habit). After every reset the active
// guards of the new mode are strictly on their pre-crossing side or exactly
// zero with the motion leaving the surface:
// - entering a rate limit: a_lin > 0 (step 4), so the release guard is
//   strictly positive; the stop guard is unchanged.
// - at a stop: the release guard a_lin(stop, 0, u) is strictly positive.
// - kLinear after a release or a bounce: the guard just left is exactly zero
//   (not reported at a restart) and the linear motion leaves it, since a_lin
//   points inside. Re-entering needs a finite excursion, so two switches of
//   one actuator are separated by a finite time set by wn, R and the command.
// The same decision rule, evaluated with the same expression a_lin as the
// guards, makes the reset consistent with the root the integrator located.
//
// Discontinuous commands. A release guard depends on the command; if the
// command jumps (a guidance or autopilot phase switch at an event), a
// saturated mode's release guard may jump to the far side, where no crossing
// would ever be seen. Every event handler that can change a command
// discontinuously must therefore call settle() (ActuatorBank::settle) on the
// handled state with the commands after the switch.
//
// Limits of event location. The integrator sees a guard only through sign
// changes between step ends: a crossing and re-crossing within one step (a
// grazing overshoot into a stop, a rate peak just above R) goes unseen. Bound
// the step (solver max_step_s) well below 1 / wn where that matters. A
// tangency (a guard touching zero without crossing) is resolved as linear.
//
// Units and signs: radians and seconds. Sign conventions of the deflections
// are those of the surfaces (paper, section 4): elevon and body flap trailing
// edge down positive; rudder towards the right (seen from the nose) positive.
// No hinge-moment load, deadband, hysteresis or backlash is modelled.

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "model/state_layout.h"

namespace rlvsim {

/// Parameters of one actuator (config: one object of /actuators).
struct ActuatorParameters {
  std::string name;                       ///< unique, e.g. "fin_1", "elevon_outer_left"
  double natural_frequency_rad_s = 0.0;   ///< [rad/s] wn > 0 of the linear dynamics
  double damping_ratio = 0.0;             ///< [-] zeta > 0
  double position_min_rad = 0.0;          ///< [rad] lower stop, < position_max_rad
  double position_max_rad = 0.0;          ///< [rad] upper stop
  double rate_limit_rad_s = 0.0;          ///< [rad/s] R > 0, symmetric
};

/// Discrete mode of one actuator (the mission's discrete state).
enum class ActuatorMode { kLinear, kRateLimitedUp, kRateLimitedDown, kAtUpperStop, kAtLowerStop };

/// Event functions of one actuator (see the table in the file comment).
enum class ActuatorGuard {
  kEntersRateLimitUp,
  kEntersRateLimitDown,
  kHitsUpperStop,
  kHitsLowerStop,
  kLeavesRateLimitUp,
  kLeavesRateLimitDown,
  kLeavesUpperStop,
  kLeavesLowerStop,
};
inline constexpr std::size_t kActuatorGuardCount = 8;

/// Sign change a guard reacts to. Same values as EventDirection of
/// solvers/ode_system.h (kRising = 1, kFalling = -1), so the mission maps it
/// with a cast; model/ does not include the integrator's header.
enum class CrossingDirection { kRising = 1, kFalling = -1 };

/// "linear", "rate_limited_up", ..., "at_lower_stop".
std::string to_string(ActuatorMode mode);
/// "enters_rate_limit_up", ..., "leaves_lower_stop".
std::string to_string(ActuatorGuard guard);

/// d/dt of the actuator state.
struct ActuatorDerivatives {
  double delta_dot_rad_s = 0.0;     ///< [rad/s] d delta / dt
  double delta_ddot_rad_s2 = 0.0;   ///< [rad/s^2] d delta_dot / dt
};

/// A mode with the state that goes with it (result of a reset).
struct ActuatorSwitch {
  ActuatorMode mode = ActuatorMode::kLinear;
  double delta_rad = 0.0;        ///< [rad]
  double delta_dot_rad_s = 0.0;  ///< [rad/s]
};

/// One actuator: pure, const evaluation of dynamics, guards and resets.
class Actuator {
 public:
  /// Throws std::invalid_argument naming the actuator and the parameter if
  /// wn or zeta is not a positive finite number, the stops are not finite
  /// with min < max, or R is not a positive finite number.
  explicit Actuator(ActuatorParameters parameters);

  const ActuatorParameters& parameters() const { return p_; }
  const std::string& name() const { return p_.name; }

  /// [rad/s^2] a_lin = wn^2 (u - delta) - 2 zeta wn delta_dot.
  double linear_acceleration(double delta_rad, double delta_dot_rad_s, double command_rad) const;

  /// Derivatives of (delta, delta_dot) in `mode` (table in the file comment).
  ActuatorDerivatives derivatives(ActuatorMode mode, double delta_rad, double delta_dot_rad_s,
                                  double command_rad) const;

  /// Value of one guard; every guard, active or not, in the order of ActuatorGuard.
  double guard(ActuatorGuard guard, double delta_rad, double delta_dot_rad_s,
               double command_rad) const;
  std::array<double, kActuatorGuardCount> guards(double delta_rad, double delta_dot_rad_s,
                                                 double command_rad) const;

  /// Whether `guard` is searched in `mode`.
  static bool guard_active(ActuatorMode mode, ActuatorGuard guard);
  /// Whether `guard` reads the command: the four release guards (a_lin with
  /// the held state); the entry guards read the state alone.
  static bool guard_reads_command(ActuatorGuard guard);
  static CrossingDirection guard_direction(ActuatorGuard guard);

  /// Reset at a located crossing of `crossed` (which must be active in the
  /// mode the actuator was in): snap onto the guard surface, then settle().
  ActuatorSwitch on_guard(ActuatorGuard crossed, double delta_rad, double delta_dot_rad_s,
                          double command_rad) const;

  /// The consistent mode and state (rules in the file comment). For the
  /// initial mode pass kLinear; after a command jump pass the current mode.
  ActuatorSwitch settle(ActuatorMode mode, double delta_rad, double delta_dot_rad_s,
                        double command_rad) const;

 private:
  ActuatorParameters p_;
  double wn2_;            ///< [1/s^2] wn^2
  double two_zeta_wn_;    ///< [1/s] 2 zeta wn
};

/// The set of actuators of a vehicle, laid out in the flat state vector.
///
/// Owns N Actuators and their state blocks; the modes are the caller's
/// discrete state, passed in (one per actuator, in the order of the
/// parameters). Events are numbered e = kActuatorGuardCount * i + guard for
/// actuator i, named "actuator_<name>_<guard>" (e.g.
/// "actuator_fin_1_hits_upper_stop"). Commands are one per actuator [rad].
/// Every span argument is checked for its size (std::invalid_argument).
/// Evaluation is const and allocation-free.
class ActuatorBank {
 public:
  /// Registers "actuator_<name>" (size 2, units "rad, rad/s",
  /// absolute_tolerance for both components) in `layout` for each actuator,
  /// in order. Throws std::invalid_argument on invalid parameters or a
  /// duplicate name (and StateLayout's errors on a clash of block names).
  ActuatorBank(std::vector<ActuatorParameters> parameters, StateLayout& layout,
               double absolute_tolerance = 1e-9);

  std::size_t size() const { return actuators_.size(); }
  const Actuator& actuator(std::size_t i) const { return actuators_.at(i); }
  /// Index of the actuator called `name`; throws std::out_of_range listing the names.
  std::size_t index_of(const std::string& name) const;
  StateBlock block(std::size_t i) const { return blocks_.at(i); }

  /// [rad] delta and [rad/s] delta_dot of actuator i in y.
  double position(std::size_t i, std::span<const double> y) const;
  double rate(std::size_t i, std::span<const double> y) const;

  /// Writes the derivatives of every actuator block into ydot (only there).
  void derivatives(std::span<const ActuatorMode> modes, std::span<const double> y,
                   std::span<const double> commands, std::span<double> ydot) const;

  // ---- Events ----
  std::size_t event_count() const { return kActuatorGuardCount * size(); }
  std::size_t event_index(std::size_t actuator, ActuatorGuard guard) const;
  std::string event_name(std::size_t e) const;
  CrossingDirection event_direction(std::size_t e) const;
  bool event_enabled(std::span<const ActuatorMode> modes, std::size_t e) const;
  /// Whether an enabled guard reads a command: some actuator is rate-limited
  /// or on a stop (its release guard). Otherwise the enabled guards are
  /// functions of the state alone and event_functions may be given NaN
  /// commands (only the disabled guards are then NaN).
  bool enabled_guards_read_commands(std::span<const ActuatorMode> modes) const;
  /// g of every event (enabled or not) into g, size event_count().
  void event_functions(std::span<const double> y, std::span<const double> commands,
                       std::span<double> g) const;
  /// Handles a located root of event e: if its guard is still active in the
  /// actuator's mode (an earlier handler at the same root may have switched
  /// it), applies Actuator::on_guard to the mode and the block in y.
  /// Returns whether the mode or y changed (then the integrator must restart).
  bool handle_event(std::size_t e, std::span<ActuatorMode> modes, std::span<double> y,
                    std::span<const double> commands) const;
  /// Actuator::settle for every actuator; returns whether a mode or y changed.
  /// Call it for the initial state and after any discontinuous command change.
  bool settle(std::span<ActuatorMode> modes, std::span<double> y,
              std::span<const double> commands) const;

 private:
  void check_sizes(std::size_t modes, std::size_t commands, std::size_t state,
                   const char* who) const;

  std::vector<Actuator> actuators_;
  std::vector<StateBlock> blocks_;
  std::size_t state_end_ = 0;  ///< one past the last component of an actuator block
};

}  // namespace rlvsim
