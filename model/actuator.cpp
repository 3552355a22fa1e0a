#include "model/actuator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace rlvsim {

namespace {

bool positive_finite(double x) { return std::isfinite(x) && x > 0.0; }

std::string format(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

}  // namespace

std::string to_string(ActuatorMode mode) {
  switch (mode) {
    case ActuatorMode::kLinear: return "linear";
    case ActuatorMode::kRateLimitedUp: return "rate_limited_up";
    case ActuatorMode::kRateLimitedDown: return "rate_limited_down";
    case ActuatorMode::kAtUpperStop: return "at_upper_stop";
    case ActuatorMode::kAtLowerStop: return "at_lower_stop";
  }
  return "unknown";
}

std::string to_string(ActuatorGuard guard) {
  switch (guard) {
    case ActuatorGuard::kEntersRateLimitUp: return "enters_rate_limit_up";
    case ActuatorGuard::kEntersRateLimitDown: return "enters_rate_limit_down";
    case ActuatorGuard::kHitsUpperStop: return "hits_upper_stop";
    case ActuatorGuard::kHitsLowerStop: return "hits_lower_stop";
    case ActuatorGuard::kLeavesRateLimitUp: return "leaves_rate_limit_up";
    case ActuatorGuard::kLeavesRateLimitDown: return "leaves_rate_limit_down";
    case ActuatorGuard::kLeavesUpperStop: return "leaves_upper_stop";
    case ActuatorGuard::kLeavesLowerStop: return "leaves_lower_stop";
  }
  return "unknown";
}

// ---- Actuator -------------------------------------------------------------------

Actuator::Actuator(ActuatorParameters parameters) : p_(std::move(parameters)) {
  const std::string who = "actuator \"" + p_.name + "\": ";
  if (p_.name.empty()) throw std::invalid_argument("actuator: empty name");
  if (!positive_finite(p_.natural_frequency_rad_s)) {
    throw std::invalid_argument(who + "natural frequency must be a positive number of rad/s, got " +
                                format(p_.natural_frequency_rad_s));
  }
  if (!positive_finite(p_.damping_ratio)) {
    throw std::invalid_argument(who + "damping ratio must be a positive number, got " +
                                format(p_.damping_ratio));
  }
  if (!std::isfinite(p_.position_min_rad) || !std::isfinite(p_.position_max_rad) ||
      !(p_.position_min_rad < p_.position_max_rad)) {
    throw std::invalid_argument(who + "position limits must be finite with min < max, got [" +
                                format(p_.position_min_rad) + ", " + format(p_.position_max_rad) +
                                "] rad");
  }
  if (!positive_finite(p_.rate_limit_rad_s)) {
    throw std::invalid_argument(who + "rate limit must be a positive number of rad/s, got " +
                                format(p_.rate_limit_rad_s));
  }
  wn2_ = p_.natural_frequency_rad_s * p_.natural_frequency_rad_s;
  two_zeta_wn_ = 2.0 * p_.damping_ratio * p_.natural_frequency_rad_s;
}

double Actuator::linear_acceleration(double delta_rad, double delta_dot_rad_s,
                                     double command_rad) const {
  return wn2_ * (command_rad - delta_rad) - two_zeta_wn_ * delta_dot_rad_s;
}

ActuatorDerivatives Actuator::derivatives(ActuatorMode mode, double delta_rad,
                                          double delta_dot_rad_s, double command_rad) const {
  switch (mode) {
    case ActuatorMode::kLinear:
      return {delta_dot_rad_s, linear_acceleration(delta_rad, delta_dot_rad_s, command_rad)};
    case ActuatorMode::kRateLimitedUp: return {p_.rate_limit_rad_s, 0.0};
    case ActuatorMode::kRateLimitedDown: return {-p_.rate_limit_rad_s, 0.0};
    case ActuatorMode::kAtUpperStop:
    case ActuatorMode::kAtLowerStop: return {0.0, 0.0};
  }
  throw std::logic_error("actuator \"" + p_.name + "\": invalid mode");
}

double Actuator::guard(ActuatorGuard guard, double delta_rad, double delta_dot_rad_s,
                       double command_rad) const {
  const double R = p_.rate_limit_rad_s;
  switch (guard) {
    case ActuatorGuard::kEntersRateLimitUp: return delta_dot_rad_s - R;
    case ActuatorGuard::kEntersRateLimitDown: return delta_dot_rad_s + R;
    case ActuatorGuard::kHitsUpperStop: return delta_rad - p_.position_max_rad;
    case ActuatorGuard::kHitsLowerStop: return delta_rad - p_.position_min_rad;
    case ActuatorGuard::kLeavesRateLimitUp: return linear_acceleration(delta_rad, R, command_rad);
    case ActuatorGuard::kLeavesRateLimitDown: return linear_acceleration(delta_rad, -R, command_rad);
    case ActuatorGuard::kLeavesUpperStop:
      return linear_acceleration(p_.position_max_rad, 0.0, command_rad);
    case ActuatorGuard::kLeavesLowerStop:
      return linear_acceleration(p_.position_min_rad, 0.0, command_rad);
  }
  throw std::logic_error("actuator \"" + p_.name + "\": invalid guard");
}

std::array<double, kActuatorGuardCount> Actuator::guards(double delta_rad, double delta_dot_rad_s,
                                                         double command_rad) const {
  std::array<double, kActuatorGuardCount> g{};
  for (std::size_t k = 0; k < kActuatorGuardCount; ++k) {
    g[k] = guard(static_cast<ActuatorGuard>(k), delta_rad, delta_dot_rad_s, command_rad);
  }
  return g;
}

bool Actuator::guard_active(ActuatorMode mode, ActuatorGuard guard) {
  using G = ActuatorGuard;
  switch (mode) {
    case ActuatorMode::kLinear:
      return guard == G::kEntersRateLimitUp || guard == G::kEntersRateLimitDown ||
             guard == G::kHitsUpperStop || guard == G::kHitsLowerStop;
    case ActuatorMode::kRateLimitedUp:
      return guard == G::kLeavesRateLimitUp || guard == G::kHitsUpperStop;
    case ActuatorMode::kRateLimitedDown:
      return guard == G::kLeavesRateLimitDown || guard == G::kHitsLowerStop;
    case ActuatorMode::kAtUpperStop: return guard == G::kLeavesUpperStop;
    case ActuatorMode::kAtLowerStop: return guard == G::kLeavesLowerStop;
  }
  return false;
}

CrossingDirection Actuator::guard_direction(ActuatorGuard guard) {
  switch (guard) {
    case ActuatorGuard::kEntersRateLimitUp:
    case ActuatorGuard::kHitsUpperStop:
    case ActuatorGuard::kLeavesRateLimitDown:
    case ActuatorGuard::kLeavesLowerStop: return CrossingDirection::kRising;
    case ActuatorGuard::kEntersRateLimitDown:
    case ActuatorGuard::kHitsLowerStop:
    case ActuatorGuard::kLeavesRateLimitUp:
    case ActuatorGuard::kLeavesUpperStop: return CrossingDirection::kFalling;
  }
  return CrossingDirection::kRising;
}

namespace {

/// Steps 2-5 of settle() (see the header): the mode of a state on no
/// particular manifold. Saturated modes need a strictly outward a_lin.
ActuatorSwitch decide(const Actuator& a, double delta, double delta_dot, double u) {
  const ActuatorParameters& p = a.parameters();
  const double R = p.rate_limit_rad_s;
  // 2. At or beyond a stop, not moving back inside: inelastic stop.
  if (delta >= p.position_max_rad && delta_dot >= 0.0) {
    const double g = a.linear_acceleration(p.position_max_rad, 0.0, u);
    return {g > 0.0 ? ActuatorMode::kAtUpperStop : ActuatorMode::kLinear, p.position_max_rad, 0.0};
  }
  if (delta <= p.position_min_rad && delta_dot <= 0.0) {
    const double g = a.linear_acceleration(p.position_min_rad, 0.0, u);
    return {g < 0.0 ? ActuatorMode::kAtLowerStop : ActuatorMode::kLinear, p.position_min_rad, 0.0};
  }
  // 3. Beyond a stop but moving back inside.
  if (delta > p.position_max_rad) delta = p.position_max_rad;
  if (delta < p.position_min_rad) delta = p.position_min_rad;
  // 4. At or beyond a rate limit.
  if (delta_dot >= R) {
    const double g = a.linear_acceleration(delta, R, u);
    return {g > 0.0 ? ActuatorMode::kRateLimitedUp : ActuatorMode::kLinear, delta, R};
  }
  if (delta_dot <= -R) {
    const double g = a.linear_acceleration(delta, -R, u);
    return {g < 0.0 ? ActuatorMode::kRateLimitedDown : ActuatorMode::kLinear, delta, -R};
  }
  // 5.
  return {ActuatorMode::kLinear, delta, delta_dot};
}

}  // namespace

ActuatorSwitch Actuator::on_guard(ActuatorGuard crossed, double delta_rad, double delta_dot_rad_s,
                                  double command_rad) const {
  const double R = p_.rate_limit_rad_s;
  switch (crossed) {
    case ActuatorGuard::kEntersRateLimitUp:
    case ActuatorGuard::kLeavesRateLimitUp: delta_dot_rad_s = R; break;
    case ActuatorGuard::kEntersRateLimitDown:
    case ActuatorGuard::kLeavesRateLimitDown: delta_dot_rad_s = -R; break;
    case ActuatorGuard::kHitsUpperStop:
    case ActuatorGuard::kLeavesUpperStop:
      delta_rad = p_.position_max_rad;
      delta_dot_rad_s = 0.0;
      break;
    case ActuatorGuard::kHitsLowerStop:
    case ActuatorGuard::kLeavesLowerStop:
      delta_rad = p_.position_min_rad;
      delta_dot_rad_s = 0.0;
      break;
  }
  return decide(*this, delta_rad, delta_dot_rad_s, command_rad);
}

ActuatorSwitch Actuator::settle(ActuatorMode mode, double delta_rad, double delta_dot_rad_s,
                                double command_rad) const {
  // 1. Project onto the current mode's manifold.
  switch (mode) {
    case ActuatorMode::kLinear: break;
    case ActuatorMode::kRateLimitedUp: delta_dot_rad_s = p_.rate_limit_rad_s; break;
    case ActuatorMode::kRateLimitedDown: delta_dot_rad_s = -p_.rate_limit_rad_s; break;
    case ActuatorMode::kAtUpperStop:
      delta_rad = p_.position_max_rad;
      delta_dot_rad_s = 0.0;
      break;
    case ActuatorMode::kAtLowerStop:
      delta_rad = p_.position_min_rad;
      delta_dot_rad_s = 0.0;
      break;
  }
  return decide(*this, delta_rad, delta_dot_rad_s, command_rad);
}

// ---- ActuatorBank ---------------------------------------------------------------

ActuatorBank::ActuatorBank(std::vector<ActuatorParameters> parameters, StateLayout& layout,
                           double absolute_tolerance) {
  actuators_.reserve(parameters.size());
  blocks_.reserve(parameters.size());
  for (auto& p : parameters) {
    for (const Actuator& a : actuators_) {
      if (a.name() == p.name) {
        throw std::invalid_argument("actuator \"" + p.name + "\" declared twice");
      }
    }
    actuators_.emplace_back(std::move(p));
  }
  for (const Actuator& a : actuators_) {
    blocks_.push_back(layout.add_block("actuator_" + a.name(), 2, "rad, rad/s", absolute_tolerance));
    state_end_ = blocks_.back().offset + blocks_.back().size;
  }
}

std::size_t ActuatorBank::index_of(const std::string& name) const {
  for (std::size_t i = 0; i < actuators_.size(); ++i) {
    if (actuators_[i].name() == name) return i;
  }
  std::string names;
  for (const Actuator& a : actuators_) names += (names.empty() ? "" : ", ") + a.name();
  throw std::out_of_range("no actuator named \"" + name + "\" (actuators: " + names + ")");
}

double ActuatorBank::position(std::size_t i, std::span<const double> y) const {
  return y[blocks_.at(i).offset];
}

double ActuatorBank::rate(std::size_t i, std::span<const double> y) const {
  return y[blocks_.at(i).offset + 1];
}

void ActuatorBank::check_sizes(std::size_t modes, std::size_t commands, std::size_t state,
                               const char* who) const {
  if (state < state_end_) {
    throw std::invalid_argument(std::string("ActuatorBank::") + who + ": state of size " +
                                std::to_string(state) + " does not hold the actuator blocks (up to " +
                                std::to_string(state_end_) + ")");
  }
  if (modes != size() || commands != size()) {
    throw std::invalid_argument(std::string("ActuatorBank::") + who + ": expected " +
                                std::to_string(size()) + " modes and commands, got " +
                                std::to_string(modes) + " and " + std::to_string(commands));
  }
}

void ActuatorBank::derivatives(std::span<const ActuatorMode> modes, std::span<const double> y,
                               std::span<const double> commands, std::span<double> ydot) const {
  check_sizes(modes.size(), commands.size(), y.size(), "derivatives");
  if (ydot.size() != y.size()) {
    throw std::invalid_argument("ActuatorBank::derivatives: ydot and y differ in size");
  }
  for (std::size_t i = 0; i < size(); ++i) {
    const std::size_t k = blocks_[i].offset;
    const ActuatorDerivatives d = actuators_[i].derivatives(modes[i], y[k], y[k + 1], commands[i]);
    ydot[k] = d.delta_dot_rad_s;
    ydot[k + 1] = d.delta_ddot_rad_s2;
  }
}

std::size_t ActuatorBank::event_index(std::size_t actuator, ActuatorGuard guard) const {
  if (actuator >= size()) {
    throw std::out_of_range("actuator index " + std::to_string(actuator) + " out of range (" +
                            std::to_string(size()) + " actuators)");
  }
  return kActuatorGuardCount * actuator + static_cast<std::size_t>(guard);
}

std::string ActuatorBank::event_name(std::size_t e) const {
  const std::size_t i = e / kActuatorGuardCount;
  return "actuator_" + actuators_.at(i).name() + "_" +
         to_string(static_cast<ActuatorGuard>(e % kActuatorGuardCount));
}

CrossingDirection ActuatorBank::event_direction(std::size_t e) const {
  return Actuator::guard_direction(static_cast<ActuatorGuard>(e % kActuatorGuardCount));
}

bool Actuator::guard_reads_command(ActuatorGuard guard) {
  using G = ActuatorGuard;
  return guard == G::kLeavesRateLimitUp || guard == G::kLeavesRateLimitDown || guard == G::kLeavesUpperStop ||
         guard == G::kLeavesLowerStop;
}

bool ActuatorBank::enabled_guards_read_commands(std::span<const ActuatorMode> modes) const {
  if (modes.size() != size()) {
    throw std::invalid_argument("ActuatorBank::enabled_guards_read_commands: expected " + std::to_string(size()) +
                                " modes, got " + std::to_string(modes.size()));
  }
  // Per mode, from guard_active and guard_reads_command once: the root
  // functions ask at every call (25,000 a mission), for every actuator.
  static const std::array<bool, 5> reads = [] {
    std::array<bool, 5> r{};
    for (std::size_t m = 0; m < r.size(); ++m) {
      for (std::size_t j = 0; j < kActuatorGuardCount; ++j) {
        const auto guard = static_cast<ActuatorGuard>(j);
        r[m] = r[m] || (Actuator::guard_active(static_cast<ActuatorMode>(m), guard) && Actuator::guard_reads_command(guard));
      }
    }
    return r;
  }();
  static_assert(static_cast<std::size_t>(ActuatorMode::kAtLowerStop) == 4, "one entry per ActuatorMode");
  return std::any_of(modes.begin(), modes.end(), [](ActuatorMode m) { return reads[static_cast<std::size_t>(m)]; });
}

bool ActuatorBank::event_enabled(std::span<const ActuatorMode> modes, std::size_t e) const {
  return Actuator::guard_active(modes[e / kActuatorGuardCount],
                                static_cast<ActuatorGuard>(e % kActuatorGuardCount));
}

void ActuatorBank::event_functions(std::span<const double> y, std::span<const double> commands,
                                   std::span<double> g) const {
  check_sizes(size(), commands.size(), y.size(), "event_functions");
  if (g.size() != event_count()) {
    throw std::invalid_argument("ActuatorBank::event_functions: expected " +
                                std::to_string(event_count()) + " event values, got " +
                                std::to_string(g.size()));
  }
  for (std::size_t i = 0; i < size(); ++i) {
    const std::size_t k = blocks_[i].offset;
    const auto gi = actuators_[i].guards(y[k], y[k + 1], commands[i]);
    for (std::size_t j = 0; j < kActuatorGuardCount; ++j) g[kActuatorGuardCount * i + j] = gi[j];
  }
}

bool ActuatorBank::handle_event(std::size_t e, std::span<ActuatorMode> modes, std::span<double> y,
                                std::span<const double> commands) const {
  check_sizes(modes.size(), commands.size(), y.size(), "handle_event");
  const std::size_t i = e / kActuatorGuardCount;
  if (i >= size()) {
    throw std::out_of_range("actuator event " + std::to_string(e) + " out of range (" +
                            std::to_string(event_count()) + " events)");
  }
  const auto guard = static_cast<ActuatorGuard>(e % kActuatorGuardCount);
  if (!Actuator::guard_active(modes[i], guard)) return false;
  const std::size_t k = blocks_[i].offset;
  const ActuatorSwitch s = actuators_[i].on_guard(guard, y[k], y[k + 1], commands[i]);
  const bool changed = s.mode != modes[i] || s.delta_rad != y[k] || s.delta_dot_rad_s != y[k + 1];
  modes[i] = s.mode;
  y[k] = s.delta_rad;
  y[k + 1] = s.delta_dot_rad_s;
  return changed;
}

bool ActuatorBank::settle(std::span<ActuatorMode> modes, std::span<double> y,
                          std::span<const double> commands) const {
  check_sizes(modes.size(), commands.size(), y.size(), "settle");
  bool changed = false;
  for (std::size_t i = 0; i < size(); ++i) {
    const std::size_t k = blocks_[i].offset;
    const ActuatorSwitch s = actuators_[i].settle(modes[i], y[k], y[k + 1], commands[i]);
    changed = changed || s.mode != modes[i] || s.delta_rad != y[k] || s.delta_dot_rad_s != y[k + 1];
    modes[i] = s.mode;
    y[k] = s.delta_rad;
    y[k + 1] = s.delta_dot_rad_s;
  }
  return changed;
}

}  // namespace rlvsim
