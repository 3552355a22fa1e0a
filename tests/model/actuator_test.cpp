// Validates Actuator and ActuatorBank (model/actuator.h): the second-order
// dynamics, the rate limit and the hard stops as a hybrid system whose modes
// switch only at events located by CVODE's root-finding.
//
// Truth:
// - Formulas evaluated by hand at points chosen so that every value is exact in
//   binary floating point (derivatives, guards, settle decisions).
// - The closed-form solution of x'' + 2 zeta wn x' + wn^2 x = 0 and of the
//   step and ramp responses of the second-order system (K. Ogata, Modern
//   Control Engineering, 5th ed., 2010, section 5-3): underdamped
//   x = exp(-zeta wn t) (x0 cos wd t + (v0 + zeta wn x0) / wd sin wd t),
//   wd = wn sqrt(1 - zeta^2); critically damped x = exp(-wn t) (x0 + (v0 + wn x0) t).
//   Saturated phases are straight lines (delta' = +-R) or constants, so a run
//   through several modes is a chain of closed forms joined at switch times
//   found by bisection on the closed form.
// - The invariants the header promises: after a reset the new mode's guards
//   are not beyond their crossing; the number of switches per command period
//   is small and the same in every period (no chattering).
//
// Tolerances:
// - kTrajectory = 1e-8 rad: CVODE at rtol 1e-10 with absolute tolerances of
//   1e-12 on the actuator blocks (tighter than the mission's 1e-9, so that the
//   model, not the tolerance, is under test) keeps the global error near 1e-10
//   rad over these ~10 natural periods; 1e-8 leaves a factor of 100 and still
//   fails for any wrong term (a 1 % error in wn gives ~1e-4 rad).
// - kEventTime = 1e-6 s: the project's acceptance criterion for located events.
// - kRampRoot = 1e-9 s: at a stop the state is frozen and the release guard is
//   linear in t, so CVODE's root (to ~100 unit roundoffs of t) is near exact.
// - kHeldRate = 1e-15 rad/s, a few ulp of R: a held rate has a zero
//   derivative, so it may change only by round-off in the integrator.
// - kSlope = 1e-9 rad/s: slopes of delta between output rows 1 ms apart in a
//   rate-limited phase; round-off alone is ~1e-13 rad/s.
// - Exact comparisons where the contract is exact: a position held at a stop
//   (both derivatives are exactly zero and the reset sets the stop value).

#include "model/actuator.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/state_layout.h"
#include "solvers/integrator.h"
#include "solvers/ode_system.h"

namespace rlvsim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;  // [rad/deg]

constexpr double kTrajectory = 1e-8;   // [rad] see the file comment
constexpr double kEventTime = 1e-6;    // [s]
constexpr double kRampRoot = 1e-9;     // [s]
constexpr double kHeldRate = 1e-15;    // [rad/s]
constexpr double kSlope = 1e-9;        // [rad/s]
constexpr double kTestAbsTol = 1e-12;  // [rad, rad/s] absolute tolerance of the test runs

/// The WBRV fin of config/wbrv/actuators.json: 8 Hz, zeta 0.7, +-15 deg, 100 deg/s.
ActuatorParameters fin(double zeta = 0.7) {
  ActuatorParameters p;
  p.name = "fin";
  p.natural_frequency_rad_s = 2.0 * kPi * 8.0;
  p.damping_ratio = zeta;
  p.position_min_rad = -15.0 * kDeg;
  p.position_max_rad = 15.0 * kDeg;
  p.rate_limit_rad_s = 100.0 * kDeg;
  return p;
}

// ---- Closed forms -----------------------------------------------------------------

struct Motion {
  double x;  ///< [rad]
  double v;  ///< [rad/s]
};

/// Free response of x'' + 2 zeta wn x' + wn^2 x = 0 from (x0, v0) after tau
/// (Ogata, section 5-3), for 0 < zeta <= 1.
Motion free_response(double wn, double zeta, double x0, double v0, double tau) {
  if (zeta == 1.0) {
    const double e = std::exp(-wn * tau);
    return {e * (x0 + (v0 + wn * x0) * tau), e * (v0 - wn * (v0 + wn * x0) * tau)};
  }
  if (!(zeta > 0.0 && zeta < 1.0)) throw std::invalid_argument("free_response: 0 < zeta <= 1");
  const double sigma = zeta * wn;
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double e = std::exp(-sigma * tau);
  const double c = std::cos(wd * tau);
  const double s = std::sin(wd * tau);
  return {e * (x0 * c + (v0 + sigma * x0) / wd * s), e * (v0 * c - (sigma * v0 + wn * wn * x0) / wd * s)};
}

/// Root of f in [a, b] (f(a), f(b) of opposite signs) by bisection to round-off.
double bisect(const std::function<double(double)>& f, double a, double b) {
  double fa = f(a);
  REQUIRE(fa * f(b) <= 0.0);
  for (int k = 0; k < 200 && b - a > 0.0; ++k) {
    const double m = 0.5 * (a + b);
    if (m == a || m == b) break;
    const double fm = f(m);
    if ((fm < 0.0) == (fa < 0.0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

// ---- A small OdeSystem around an ActuatorBank ---------------------------------------

/// One mode switch as applied by a handler.
struct Switch {
  double t;
  std::size_t actuator;
  std::string event;
  ActuatorMode before, after;
  double delta_before, delta_dot_before, delta_after, delta_dot_after;
};

/// Actuators driven by commands u_i(t, switched), where `switched` is a discrete
/// flag set by a time event at switch_time (the mission's way of switching a
/// command: in a handler, followed by ActuatorBank::settle).
class ActuatorSystem final : public OdeSystem {
 public:
  using Command = std::function<double(std::size_t, double, bool)>;

  ActuatorSystem(std::vector<ActuatorParameters> parameters, Command command,
                 std::optional<double> switch_time = std::nullopt, double atol = kTestAbsTol)
      : bank_(std::move(parameters), layout_, atol),
        command_(std::move(command)),
        switch_time_(switch_time),
        modes_(bank_.size(), ActuatorMode::kLinear) {
    for (std::size_t e = 0; e < bank_.event_count(); ++e) {
      specs_.push_back({bank_.event_name(e),
                        static_cast<EventDirection>(static_cast<int>(bank_.event_direction(e)))});
    }
    specs_.push_back({"command_switch", EventDirection::kRising});
  }

  const ActuatorBank& bank() const { return bank_; }
  const std::vector<ActuatorMode>& modes() const { return modes_; }
  const std::vector<Switch>& switches() const { return switches_; }

  /// Consistent initial modes for y at t0 (ActuatorBank::settle).
  void settle_initial(double t0, std::vector<double>& y) {
    const std::vector<double> u = commands(t0);
    bank_.settle(modes_, y, u);
  }

  std::size_t size() const override { return layout_.size(); }
  RhsStatus rhs(double t, std::span<const double> y, std::span<double> ydot) const override {
    bank_.derivatives(modes_, y, commands(t), ydot);
    return RhsStatus::kOk;
  }
  std::vector<double> absolute_tolerances() const override { return layout_.absolute_tolerances(); }
  const std::vector<EventSpec>& events() const override { return specs_; }
  bool event_enabled(std::size_t i) const override {
    if (i < bank_.event_count()) return bank_.event_enabled(modes_, i);
    return switch_time_.has_value() && !switched_;
  }
  void event_functions(double t, std::span<const double> y, std::span<double> g) const override {
    bank_.event_functions(y, commands(t), g.first(bank_.event_count()));
    g[bank_.event_count()] = switch_time_ ? t - *switch_time_ : -1.0;
  }
  EventAction handle_event(std::size_t i, double t, std::span<double> y) override {
    if (i == bank_.event_count()) {
      switched_ = true;
      bank_.settle(modes_, y, commands(t));
      return EventAction::kResetState;
    }
    const std::size_t a = i / kActuatorGuardCount;
    const StateBlock b = bank_.block(a);
    Switch s{t, a, specs_[i].name, modes_[a], ActuatorMode::kLinear, y[b.offset], y[b.offset + 1],
             0.0, 0.0};
    const bool changed = bank_.handle_event(i, modes_, y, commands(t));
    s.after = modes_[a];
    s.delta_after = y[b.offset];
    s.delta_dot_after = y[b.offset + 1];
    switches_.push_back(s);
    return changed ? EventAction::kResetState : EventAction::kContinue;
  }
  std::string phase_name() const override { return switched_ ? "after_switch" : "before_switch"; }

 private:
  std::vector<double> commands(double t) const {
    std::vector<double> u(bank_.size());
    for (std::size_t i = 0; i < u.size(); ++i) u[i] = command_(i, t, switched_);
    return u;
  }

  StateLayout layout_;  // before bank_: the bank registers its blocks here
  ActuatorBank bank_;
  Command command_;
  std::optional<double> switch_time_;
  bool switched_ = false;
  std::vector<ActuatorMode> modes_;
  std::vector<EventSpec> specs_;
  std::vector<Switch> switches_;
};

struct Recorder final : OutputSink {
  struct Row {
    double t;
    std::vector<double> y;
  };
  std::vector<Row> rows;
  std::vector<std::string> events;
  void on_output(double t, std::span<const double> y) override {
    rows.push_back({t, {y.begin(), y.end()}});
  }
  void on_event(const std::string& name, double, std::span<const double>) override {
    events.push_back(name);
  }
};

IntegratorSettings settings_for(IntegratorKind kind, double rtol = 1e-10) {
  IntegratorSettings s;
  s.kind = kind;
  s.rtol = rtol;
  s.output_interval = 1e-3;
  return s;
}

constexpr IntegratorKind kCvodeKinds[] = {IntegratorKind::kBdf, IntegratorKind::kAdams};

/// Runs the system from rest (or y0) on [0, t_end]; REQUIREs success.
Recorder run(ActuatorSystem& system, std::vector<double> y, double t_end,
             const IntegratorSettings& settings) {
  system.settle_initial(0.0, y);
  Recorder sink;
  const RunResult result = make_integrator(settings)->integrate(system, 0.0, y, t_end, sink);
  INFO(result.message);
  REQUIRE(result.success);
  return sink;
}

}  // namespace

// ---- The model's formulas ------------------------------------------------------------

TEST_CASE("derivatives and guards take the values of their formulas at a hand-computed point") {
  // wn = 8, zeta = 0.5 (2 zeta wn = 8), R = 2, stops [-1, 1.5]; state (0.25, 0.5), u = 0.75.
  ActuatorParameters p{"test", 8.0, 0.5, -1.0, 1.5, 2.0};
  const Actuator a(p);
  const double delta = 0.25, delta_dot = 0.5, u = 0.75;
  // a_lin = 64 (0.75 - 0.25) - 8 * 0.5 = 28.
  CHECK(a.linear_acceleration(delta, delta_dot, u) == 28.0);
  const ActuatorDerivatives lin = a.derivatives(ActuatorMode::kLinear, delta, delta_dot, u);
  CHECK(lin.delta_dot_rad_s == 0.5);
  CHECK(lin.delta_ddot_rad_s2 == 28.0);
  const ActuatorDerivatives up = a.derivatives(ActuatorMode::kRateLimitedUp, delta, delta_dot, u);
  CHECK(up.delta_dot_rad_s == 2.0);
  CHECK(up.delta_ddot_rad_s2 == 0.0);
  const ActuatorDerivatives down = a.derivatives(ActuatorMode::kRateLimitedDown, delta, delta_dot, u);
  CHECK(down.delta_dot_rad_s == -2.0);
  CHECK(down.delta_ddot_rad_s2 == 0.0);
  for (ActuatorMode m : {ActuatorMode::kAtUpperStop, ActuatorMode::kAtLowerStop}) {
    const ActuatorDerivatives d = a.derivatives(m, delta, delta_dot, u);
    CHECK(d.delta_dot_rad_s == 0.0);
    CHECK(d.delta_ddot_rad_s2 == 0.0);
  }
  const auto g = a.guards(delta, delta_dot, u);
  CHECK(g[static_cast<int>(ActuatorGuard::kEntersRateLimitUp)] == -1.5);    // 0.5 - 2
  CHECK(g[static_cast<int>(ActuatorGuard::kEntersRateLimitDown)] == 2.5);   // 0.5 + 2
  CHECK(g[static_cast<int>(ActuatorGuard::kHitsUpperStop)] == -1.25);       // 0.25 - 1.5
  CHECK(g[static_cast<int>(ActuatorGuard::kHitsLowerStop)] == 1.25);        // 0.25 + 1
  CHECK(g[static_cast<int>(ActuatorGuard::kLeavesRateLimitUp)] == 16.0);    // 32 - 8 * 2
  CHECK(g[static_cast<int>(ActuatorGuard::kLeavesRateLimitDown)] == 48.0);  // 32 + 8 * 2
  CHECK(g[static_cast<int>(ActuatorGuard::kLeavesUpperStop)] == -48.0);     // 64 (0.75 - 1.5)
  CHECK(g[static_cast<int>(ActuatorGuard::kLeavesLowerStop)] == 112.0);     // 64 (0.75 + 1)
}

TEST_CASE("each mode searches exactly the guards that can end it, in the documented direction") {
  using G = ActuatorGuard;
  using M = ActuatorMode;
  const auto active = [](M m) {
    std::vector<G> v;
    for (std::size_t k = 0; k < kActuatorGuardCount; ++k) {
      if (Actuator::guard_active(m, static_cast<G>(k))) v.push_back(static_cast<G>(k));
    }
    return v;
  };
  CHECK(active(M::kLinear) ==
        std::vector<G>{G::kEntersRateLimitUp, G::kEntersRateLimitDown, G::kHitsUpperStop, G::kHitsLowerStop});
  CHECK(active(M::kRateLimitedUp) == std::vector<G>{G::kHitsUpperStop, G::kLeavesRateLimitUp});
  CHECK(active(M::kRateLimitedDown) == std::vector<G>{G::kHitsLowerStop, G::kLeavesRateLimitDown});
  CHECK(active(M::kAtUpperStop) == std::vector<G>{G::kLeavesUpperStop});
  CHECK(active(M::kAtLowerStop) == std::vector<G>{G::kLeavesLowerStop});
  CHECK(Actuator::guard_direction(G::kEntersRateLimitUp) == CrossingDirection::kRising);
  CHECK(Actuator::guard_direction(G::kEntersRateLimitDown) == CrossingDirection::kFalling);
  CHECK(Actuator::guard_direction(G::kHitsUpperStop) == CrossingDirection::kRising);
  CHECK(Actuator::guard_direction(G::kHitsLowerStop) == CrossingDirection::kFalling);
  CHECK(Actuator::guard_direction(G::kLeavesRateLimitUp) == CrossingDirection::kFalling);
  CHECK(Actuator::guard_direction(G::kLeavesRateLimitDown) == CrossingDirection::kRising);
  CHECK(Actuator::guard_direction(G::kLeavesUpperStop) == CrossingDirection::kFalling);
  CHECK(Actuator::guard_direction(G::kLeavesLowerStop) == CrossingDirection::kRising);
  // The bank's directions cast onto the integrator's (same values by contract).
  CHECK(static_cast<int>(CrossingDirection::kRising) == static_cast<int>(EventDirection::kRising));
  CHECK(static_cast<int>(CrossingDirection::kFalling) == static_cast<int>(EventDirection::kFalling));
}

TEST_CASE("only the release guards read the command, so a bank with every actuator linear searches state alone") {
  using G = ActuatorGuard;
  using M = ActuatorMode;
  // The guard formulas of the file comment: a_lin appears in the four release guards only.
  const Actuator a(fin());
  for (std::size_t k = 0; k < kActuatorGuardCount; ++k) {
    const auto guard = static_cast<G>(k);
    const bool reads = a.guard(guard, 0.05, 0.3, 0.1) != a.guard(guard, 0.05, 0.3, -0.2);
    CHECK(Actuator::guard_reads_command(guard) == reads);
  }
  StateLayout layout;
  ActuatorParameters flap = fin();
  flap.name = "body_flap";
  const ActuatorBank bank({fin(), flap}, layout);
  CHECK_FALSE(bank.enabled_guards_read_commands(std::vector<M>{M::kLinear, M::kLinear}));
  for (const M saturated : {M::kRateLimitedUp, M::kRateLimitedDown, M::kAtUpperStop, M::kAtLowerStop}) {
    CHECK(bank.enabled_guards_read_commands(std::vector<M>{M::kLinear, saturated}));
    CHECK(bank.enabled_guards_read_commands(std::vector<M>{saturated, M::kLinear}));
  }
  CHECK_THROWS_AS(bank.enabled_guards_read_commands(std::vector<M>{M::kLinear}), std::invalid_argument);
  // With every actuator linear, NaN commands leave every enabled guard as it is.
  const std::vector<double> y = {0.05, 0.3, -0.1, -0.2};
  const std::vector<M> linear = {M::kLinear, M::kLinear};
  std::vector<double> g_command(bank.event_count()), g_nan(bank.event_count());
  bank.event_functions(y, std::vector<double>{0.1, -0.3}, g_command);
  bank.event_functions(y, std::vector<double>(2, std::numeric_limits<double>::quiet_NaN()), g_nan);
  for (std::size_t e = 0; e < bank.event_count(); ++e) {
    if (bank.event_enabled(linear, e)) CHECK(g_nan[e] == g_command[e]);
  }
}

TEST_CASE("settle chooses the mode from the state and the command, saturating only when pushed "
          "outward") {
  // wn = 8, zeta = 0.5, R = 2, stops [-1, 1.5] (values exact in binary).
  const Actuator a(ActuatorParameters{"test", 8.0, 0.5, -1.0, 1.5, 2.0});
  using M = ActuatorMode;
  struct Case {
    const char* what;
    M mode;
    double delta, delta_dot, u;
    M expected_mode;
    double expected_delta, expected_delta_dot;
  };
  const Case cases[] = {
      {"inside both limits stays linear", M::kLinear, 0.25, 0.5, 0.75, M::kLinear, 0.25, 0.5},
      // a_lin(0.25, 2, 2) = 64 * 1.75 - 16 = 96 > 0.
      {"beyond +R and pushed on: rate limited", M::kLinear, 0.25, 3.0, 2.0, M::kRateLimitedUp, 0.25, 2.0},
      // a_lin(0.25, 2, 0.25) = -16 < 0.
      {"at +R but decelerating: linear at R", M::kLinear, 0.25, 2.0, 0.25, M::kLinear, 0.25, 2.0},
      // a_lin(0.25, 2, 0.5) = 16 - 16 = 0: a tangency stays linear.
      {"at +R with zero acceleration: linear", M::kLinear, 0.25, 2.0, 0.5, M::kLinear, 0.25, 2.0},
      {"beyond -R and pushed on: rate limited", M::kLinear, 0.25, -3.0, -1.0, M::kRateLimitedDown, 0.25, -2.0},
      {"beyond the upper stop, pushed outward: at the stop", M::kLinear, 2.0, 0.5, 3.0, M::kAtUpperStop, 1.5, 0.0},
      {"at the upper stop, command inside: bounces (linear)", M::kLinear, 1.5, 1.0, 1.0, M::kLinear, 1.5, 0.0},
      {"at the upper stop moving back in: linear", M::kLinear, 1.5, -0.5, 3.0, M::kLinear, 1.5, -0.5},
      {"beyond the lower stop, pushed outward: at the stop", M::kLinear, -2.0, -0.5, -3.0, M::kAtLowerStop, -1.0, 0.0},
      {"at the lower stop, command inside: linear", M::kLinear, -1.0, 0.0, 0.0, M::kLinear, -1.0, 0.0},
      // Projection onto the current mode's manifold first.
      {"rate limited with a drifted rate: held at exactly R", M::kRateLimitedUp, 0.25, 2.0 - 1e-15, 2.0,
       M::kRateLimitedUp, 0.25, 2.0},
      {"rate limited when the command jumps back: linear at R", M::kRateLimitedUp, 0.25, 2.0, 0.0,
       M::kLinear, 0.25, 2.0},
      {"at the stop when the command jumps inside: linear at the stop", M::kAtUpperStop, 1.5, 0.0, 0.5,
       M::kLinear, 1.5, 0.0},
      {"at the stop, command still outside: stays", M::kAtUpperStop, 1.5, 0.0, 1.75, M::kAtUpperStop, 1.5,
       0.0},
  };
  for (const Case& c : cases) {
    CAPTURE(c.what);
    const ActuatorSwitch s = a.settle(c.mode, c.delta, c.delta_dot, c.u);
    CHECK(to_string(s.mode) == to_string(c.expected_mode));
    CHECK(s.delta_rad == c.expected_delta);
    CHECK(s.delta_dot_rad_s == c.expected_delta_dot);
  }
}

TEST_CASE("after any reset the new mode's guards are not beyond their crossing and the motion "
          "does not cross them at once") {
  // Grid of states around and beyond every guard surface, every reset; the
  // header's no-chattering invariant must hold for each. A short step h of the
  // new mode's dynamics (second-order Taylor, constant command) must not put an
  // active guard past its crossing either.
  const Actuator a(ActuatorParameters{"test", 8.0, 0.5, -1.0, 1.5, 2.0});
  const double h = 1e-6;  // [s] short against 1 / wn = 0.125 s
  const double deltas[] = {-1.5, -1.0, -0.5, 0.25, 1.0, 1.5, 2.0};
  const double rates[] = {-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0};
  const double commands[] = {-3.0, -1.0, -0.5, 0.25, 0.5, 1.5, 3.0};
  long checked = 0;
  for (std::size_t k = 0; k < kActuatorGuardCount; ++k) {
    const auto crossed = static_cast<ActuatorGuard>(k);
    for (double d : deltas) {
      for (double r : rates) {
        for (double u : commands) {
          const ActuatorSwitch s = a.on_guard(crossed, d, r, u);
          const ActuatorDerivatives f = a.derivatives(s.mode, s.delta_rad, s.delta_dot_rad_s, u);
          const double accel = s.mode == ActuatorMode::kLinear ? f.delta_ddot_rad_s2 : 0.0;
          const double d_h = s.delta_rad + f.delta_dot_rad_s * h + 0.5 * accel * h * h;
          const double r_h = s.delta_dot_rad_s + accel * h;
          for (std::size_t j = 0; j < kActuatorGuardCount; ++j) {
            const auto g = static_cast<ActuatorGuard>(j);
            if (!Actuator::guard_active(s.mode, g)) continue;
            CAPTURE(to_string(crossed));
            CAPTURE(to_string(s.mode));
            CAPTURE(to_string(g));
            CAPTURE(d);
            CAPTURE(r);
            CAPTURE(u);
            const double sign = static_cast<int>(Actuator::guard_direction(g));
            // Before the crossing: a rising guard <= 0, a falling one >= 0.
            CHECK(sign * a.guard(g, s.delta_rad, s.delta_dot_rad_s, u) <= 0.0);
            CHECK(sign * a.guard(g, d_h, r_h, u) <= 0.0);
            const bool release = g == ActuatorGuard::kLeavesRateLimitUp ||
                                 g == ActuatorGuard::kLeavesRateLimitDown ||
                                 g == ActuatorGuard::kLeavesUpperStop ||
                                 g == ActuatorGuard::kLeavesLowerStop;
            // A saturated mode starts strictly inside its release guard.
            if (release) CHECK(sign * a.guard(g, s.delta_rad, s.delta_dot_rad_s, u) < 0.0);
            ++checked;
          }
        }
      }
    }
  }
  CHECK(checked > 1000);  // the grid reached every mode's guards
}

TEST_CASE("invalid parameters are refused with the actuator's name") {
  const auto message = [](ActuatorParameters p) {
    try {
      Actuator a(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no exception)");
  };
  ActuatorParameters p = fin();
  p.natural_frequency_rad_s = -1.0;
  CHECK(message(p) == "actuator \"fin\": natural frequency must be a positive number of rad/s, got -1");
  p = fin(0.0);
  CHECK(message(p) == "actuator \"fin\": damping ratio must be a positive number, got 0");
  p = fin();
  p.position_min_rad = 0.5;
  p.position_max_rad = 0.5;
  CHECK(message(p) == "actuator \"fin\": position limits must be finite with min < max, got [0.5, 0.5] rad");
  p = fin();
  p.rate_limit_rad_s = 0.0;
  CHECK(message(p) == "actuator \"fin\": rate limit must be a positive number of rad/s, got 0");
  p = fin();
  p.name = "";
  CHECK(message(p) == "actuator: empty name");
}

TEST_CASE("the bank lays out one named block per actuator and numbers its events per guard") {
  StateLayout layout;
  layout.add_block("position_eci", 3, "m", 1e-3);
  ActuatorParameters flap = fin();
  flap.name = "body_flap";
  const ActuatorBank bank({fin(), flap}, layout);
  REQUIRE(bank.size() == 2);
  CHECK(layout.size() == 7);
  CHECK(layout.block("actuator_fin").offset == 3);
  CHECK(layout.block("actuator_body_flap").offset == 5);
  CHECK(layout.blocks()[1].units == "rad, rad/s");
  CHECK(layout.blocks()[2].absolute_tolerance == 1e-9);  // the documented default
  CHECK(bank.index_of("body_flap") == 1);
  CHECK_THROWS_WITH_AS(bank.index_of("rudder"), "no actuator named \"rudder\" (actuators: fin, body_flap)",
                       std::out_of_range);
  CHECK(bank.event_count() == 16);
  CHECK(bank.event_index(1, ActuatorGuard::kHitsUpperStop) == 10);
  CHECK(bank.event_name(10) == "actuator_body_flap_hits_upper_stop");
  CHECK(bank.event_name(0) == "actuator_fin_enters_rate_limit_up");
  CHECK(bank.event_direction(12) == CrossingDirection::kFalling);  // body_flap leaves_rate_limit_up
  StateLayout other;
  CHECK_THROWS_WITH_AS(ActuatorBank({fin(), fin()}, other), "actuator \"fin\" declared twice",
                       std::invalid_argument);

  // Derivatives land in the actuator blocks only; sizes are checked.
  std::vector<double> y = {7.0, 8.0, 9.0, 0.0, 0.0, 0.1, 0.0};
  std::vector<double> ydot(7, -1.0);
  const std::vector<ActuatorMode> modes = {ActuatorMode::kLinear, ActuatorMode::kAtUpperStop};
  const std::vector<double> u = {0.1, 0.2};
  bank.derivatives(modes, y, u, ydot);
  CHECK(ydot[0] == -1.0);
  CHECK(ydot[3] == 0.0);
  // wn^2 * 0.1 for the fin at rest: (2 pi 8)^2 0.1.
  CHECK(ydot[4] == doctest::Approx(std::pow(2.0 * kPi * 8.0, 2) * 0.1).epsilon(1e-15));
  CHECK(ydot[5] == 0.0);
  CHECK(ydot[6] == 0.0);
  CHECK(bank.position(1, y) == 0.1);
  CHECK_THROWS_AS(bank.derivatives(modes, y, std::vector<double>{0.1}, ydot), std::invalid_argument);
  CHECK_THROWS_AS(bank.derivatives(modes, std::span<const double>(y).first(5), u,
                                   std::span<double>(ydot).first(5)),
                  std::invalid_argument);
}

// ---- Runs through CVODE against closed forms ---------------------------------------

TEST_CASE("a step command inside the limits gives the closed-form second-order step response") {
  const double A = 2.0 * kDeg;  // [rad] small enough that the peak rate stays below R
  for (double zeta : {0.7, 1.0}) {
    for (IntegratorKind kind : kCvodeKinds) {
      CAPTURE(zeta);
      CAPTURE(to_string(kind));
      const ActuatorParameters p = fin(zeta);
      ActuatorSystem system({p}, [A](std::size_t, double, bool) { return A; });
      const Recorder sink = run(system, {0.0, 0.0}, 1.0, settings_for(kind));
      CHECK(system.switches().empty());  // never saturates
      REQUIRE(sink.rows.size() == 1001);
      double worst = 0.0;
      for (const auto& row : sink.rows) {
        // delta = A + x with x the free response from (-A, 0) (Ogata's step response).
        const Motion m = free_response(p.natural_frequency_rad_s, zeta, -A, 0.0, row.t);
        worst = std::max(worst, std::abs(row.y[0] - (A + m.x)));
        CHECK(std::abs(row.y[0] - (A + m.x)) < kTrajectory);
        CHECK(std::abs(row.y[1] - m.v) < kTrajectory * p.natural_frequency_rad_s);
      }
      MESSAGE("largest deflection error " << worst << " rad");
    }
  }
}

TEST_CASE("a large step command makes the deflection rise at exactly the rate limit until the "
          "linear dynamics take over") {
  const ActuatorParameters p = fin();
  const double wn = p.natural_frequency_rad_s, zeta = p.damping_ratio, R = p.rate_limit_rad_s;
  const double A = 10.0 * kDeg;  // [rad] inside the stops; peak linear rate ~4 rad/s > R
  // Phase 1: linear step response until delta_dot = R, before the rate peak at
  // wd t = acos(zeta).
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const auto phase1 = [&](double t) { return free_response(wn, zeta, -A, 0.0, t); };
  const double t1 = bisect([&](double t) { return phase1(t).v - R; }, 0.0, std::acos(zeta) / wd);
  const double delta1 = A + phase1(t1).x;
  // Phase 2: delta = delta1 + R (t - t1) until a_lin(delta, R, A) = 0, i.e.
  // delta = A - 2 zeta R / wn.
  const double delta2 = A - 2.0 * zeta * R / wn;
  const double t2 = t1 + (delta2 - delta1) / R;
  REQUIRE(t2 > t1 + 0.05);  // a rate-limited phase of some length
  // Phase 3: linear from (delta2, R).
  const auto truth = [&](double t) -> Motion {
    if (t <= t1) {
      const Motion m = phase1(t);
      return {A + m.x, m.v};
    }
    if (t <= t2) return {delta1 + R * (t - t1), R};
    const Motion m = free_response(wn, zeta, delta2 - A, R, t - t2);
    return {A + m.x, m.v};
  };
  for (IntegratorKind kind : kCvodeKinds) {
    CAPTURE(to_string(kind));
    ActuatorSystem system({p}, [A](std::size_t, double, bool) { return A; });
    const Recorder sink = run(system, {0.0, 0.0}, 1.0, settings_for(kind));
    const auto& sw = system.switches();
    REQUIRE(sw.size() == 2);
    CHECK(sw[0].event == "actuator_fin_enters_rate_limit_up");
    CHECK(std::abs(sw[0].t - t1) < kEventTime);
    CHECK(sw[0].after == ActuatorMode::kRateLimitedUp);
    CHECK(sw[0].delta_dot_after == R);  // the reset puts the rate exactly on the limit
    CHECK(std::abs(sw[0].delta_dot_before - R) < kTrajectory);
    CHECK(sw[1].event == "actuator_fin_leaves_rate_limit_up");
    CHECK(std::abs(sw[1].t - t2) < kEventTime);
    CHECK(sw[1].after == ActuatorMode::kLinear);
    CHECK(std::abs(sw[1].delta_before - delta2) < kTrajectory);
    // The rate is continuous at the exit: held at R before, starts at R after.
    CHECK(sw[1].delta_dot_before == R);
    CHECK(sw[1].delta_dot_after == R);
    for (std::size_t k = 0; k < sink.rows.size(); ++k) {
      const auto& row = sink.rows[k];
      CAPTURE(row.t);
      CHECK(std::abs(row.y[0] - truth(row.t).x) < kTrajectory);
      if (row.t > sw[0].t && row.t < sw[1].t) {
        CHECK(std::abs(row.y[1] - R) <= kHeldRate);
        const auto& next = sink.rows.at(k + 1);
        if (next.t < sw[1].t) {
          CHECK(std::abs((next.y[0] - row.y[0]) / (next.t - row.t) - R) < kSlope);
        }
      }
      CHECK(row.y[1] <= R + kHeldRate);  // never faster than the limit
    }
  }
}

TEST_CASE("a command beyond the stop holds the deflection exactly at the stop until a command "
          "back inside releases it") {
  ActuatorParameters p = fin();
  p.rate_limit_rad_s = 100.0;  // [rad/s] out of reach: only the stop acts
  const double wn = p.natural_frequency_rad_s, zeta = p.damping_ratio;
  const double stop = p.position_max_rad;
  const double A = 20.0 * kDeg;  // [rad] beyond the 15 deg stop
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  // The step response rises monotonically until its peak at wd t = pi.
  const double t_hit =
      bisect([&](double t) { return A + free_response(wn, zeta, -A, 0.0, t).x - stop; }, 0.0, kPi / wd);

  SUBCASE("released by a command step at a switch event (settle)") {
    const double t_switch = 0.5, u_after = 5.0 * kDeg;  // [s], [rad]
    for (IntegratorKind kind : kCvodeKinds) {
      CAPTURE(to_string(kind));
      ActuatorSystem system(
          {p}, [=](std::size_t, double, bool switched) { return switched ? u_after : A; }, t_switch);
      const Recorder sink = run(system, {0.0, 0.0}, 1.0, settings_for(kind));
      const auto& sw = system.switches();
      REQUIRE(sw.size() == 1);
      CHECK(sw[0].event == "actuator_fin_hits_upper_stop");
      CHECK(std::abs(sw[0].t - t_hit) < kEventTime);
      CHECK(sw[0].after == ActuatorMode::kAtUpperStop);
      CHECK(sw[0].delta_after == stop);
      CHECK(sw[0].delta_dot_after == 0.0);
      CHECK(system.modes()[0] == ActuatorMode::kLinear);  // released by settle at the switch
      for (const auto& row : sink.rows) {
        CAPTURE(row.t);
        if (row.t < t_hit) {
          CHECK(std::abs(row.y[0] - (A + free_response(wn, zeta, -A, 0.0, row.t).x)) < kTrajectory);
        } else if (row.t > sw[0].t && row.t <= t_switch) {
          CHECK(row.y[0] == stop);  // held exactly
          CHECK(row.y[1] == 0.0);
        } else if (row.t > t_switch) {
          // Linear from (stop, 0) towards u_after.
          const Motion m = free_response(wn, zeta, stop - u_after, 0.0, row.t - t_switch);
          CHECK(std::abs(row.y[0] - (u_after + m.x)) < kTrajectory);
        }
        CHECK(row.y[0] <= stop);
      }
    }
  }

  SUBCASE("released by a continuous ramp command at the located release event") {
    const double t_ramp = 0.5, k = 10.0 * kDeg;  // [s], [rad/s] ramp down from A
    const double t_release = t_ramp + (A - stop) / k;  // u = stop
    const auto u = [=](double t) { return t < t_ramp ? A : A - k * (t - t_ramp); };
    for (IntegratorKind kind : kCvodeKinds) {
      CAPTURE(to_string(kind));
      ActuatorSystem system({p}, [=](std::size_t, double t, bool) { return u(t); });
      const Recorder sink = run(system, {0.0, 0.0}, t_release + 0.5, settings_for(kind));
      const auto& sw = system.switches();
      REQUIRE(sw.size() == 2);
      CHECK(sw[0].event == "actuator_fin_hits_upper_stop");
      CHECK(sw[1].event == "actuator_fin_leaves_upper_stop");
      CHECK(std::abs(sw[1].t - t_release) < kRampRoot);
      CHECK(sw[1].after == ActuatorMode::kLinear);
      CHECK(sw[1].delta_after == stop);
      CHECK(sw[1].delta_dot_after == 0.0);
      // After release the tracking error e = delta - u obeys
      // e'' + 2 zeta wn e' + wn^2 e = 2 zeta wn k (u' = -k), from e = 0,
      // e' = k: e = e_ss + free response from (-e_ss, k), e_ss = 2 zeta k / wn.
      const double e_ss = 2.0 * zeta * k / wn;
      for (const auto& row : sink.rows) {
        CAPTURE(row.t);
        if (row.t > sw[0].t && row.t <= sw[1].t) CHECK(row.y[0] == stop);
        if (row.t > sw[1].t) {
          const Motion m = free_response(wn, zeta, -e_ss, k, row.t - t_release);
          CHECK(std::abs(row.y[0] - (u(row.t) + e_ss + m.x)) < kTrajectory);
        }
      }
    }
  }
}

TEST_CASE("an overshoot into the stop with the command inside bounces off instead of sticking") {
  ActuatorParameters p = fin();
  p.rate_limit_rad_s = 100.0;  // [rad/s] out of reach
  const double wn = p.natural_frequency_rad_s, zeta = p.damping_ratio;
  const double stop = p.position_max_rad;
  // Overshoot of zeta 0.7: exp(-zeta pi / sqrt(1 - zeta^2)) = 4.6 %, so a
  // 14.5 deg command peaks at 15.17 deg, beyond the 15 deg stop.
  const double A = 14.5 * kDeg;
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double t_hit =
      bisect([&](double t) { return A + free_response(wn, zeta, -A, 0.0, t).x - stop; }, 0.0, kPi / wd);
  for (IntegratorKind kind : kCvodeKinds) {
    CAPTURE(to_string(kind));
    ActuatorSystem system({p}, [A](std::size_t, double, bool) { return A; });
    const Recorder sink = run(system, {0.0, 0.0}, 1.0, settings_for(kind));
    const auto& sw = system.switches();
    REQUIRE(sw.size() == 1);
    CHECK(sw[0].event == "actuator_fin_hits_upper_stop");
    CHECK(std::abs(sw[0].t - t_hit) < kEventTime);
    CHECK(sw[0].after == ActuatorMode::kLinear);  // inelastic impact, then away from the stop
    CHECK(sw[0].delta_after == stop);
    CHECK(sw[0].delta_dot_after == 0.0);
    for (const auto& row : sink.rows) {
      CAPTURE(row.t);
      if (row.t > sw[0].t) {
        const Motion m = free_response(wn, zeta, stop - A, 0.0, row.t - sw[0].t);
        CHECK(std::abs(row.y[0] - (A + m.x)) < kTrajectory);
        CHECK(row.y[0] < stop);
      }
    }
  }
}

TEST_CASE("a saturating sinusoidal command switches modes a few times per period, the same "
          "number every period, without chattering") {
  // Three actuators in one bank, each commanded at twice its stop with a
  // period it can follow to the stops at its rate limit. Mission tolerances:
  // default absolute tolerance 1e-9, rtol 1e-8 (looser settings are where
  // chattering would show).
  ActuatorParameters sitvc = fin();
  sitvc.name = "sitvc";
  sitvc.natural_frequency_rad_s = 2.0 * kPi * 10.0;
  sitvc.position_min_rad = -4.0 * kDeg;
  sitvc.position_max_rad = 4.0 * kDeg;
  sitvc.rate_limit_rad_s = 40.0 * kDeg;
  ActuatorParameters flap = fin();
  flap.name = "body_flap";
  flap.natural_frequency_rad_s = 2.0 * kPi * 5.0;
  flap.position_min_rad = -20.0 * kDeg;
  flap.position_max_rad = 20.0 * kDeg;
  flap.rate_limit_rad_s = 30.0 * kDeg;
  const std::vector<ActuatorParameters> params = {fin(), sitvc, flap};
  // [s] command periods: travel between the stops at R takes 0.3, 0.2 and 1.33 s.
  const double periods[] = {1.0, 0.5, 4.0};
  const double t_end = 40.0;
  const auto command = [&](std::size_t i, double t, bool) {
    return 2.0 * params[i].position_max_rad * std::sin(2.0 * kPi * t / periods[i]);
  };
  for (IntegratorKind kind : kCvodeKinds) {
    CAPTURE(to_string(kind));
    ActuatorSystem system(params, command, std::nullopt, 1e-9);
    const Recorder sink = run(system, {0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, t_end, settings_for(kind, 1e-8));
    for (std::size_t i = 0; i < params.size(); ++i) {
      CAPTURE(params[i].name);
      std::vector<Switch> mine;
      for (const Switch& s : system.switches()) {
        if (s.actuator == i) mine.push_back(s);
      }
      const auto n_periods = static_cast<std::size_t>(t_end / periods[i]);
      std::vector<int> per_period(n_periods, 0);
      for (const Switch& s : mine) {
        const auto k = static_cast<std::size_t>(s.t / periods[i]);
        if (k < n_periods) ++per_period[k];
      }
      double min_gap = 1e9;
      for (std::size_t k = 1; k < mine.size(); ++k) min_gap = std::min(min_gap, mine[k].t - mine[k - 1].t);
      MESSAGE(params[i].name << ": " << mine.size() << " switches, " << per_period[1]
                             << " per period, closest " << min_gap << " s apart");
      // Per period: at most enter/leave the rate limit and hit/leave the stop,
      // once each way: 8.
      for (std::size_t k = 0; k < n_periods; ++k) CHECK(per_period[k] <= 8);
      // Periodic steady state from the second period on: the same count.
      for (std::size_t k = 2; k < n_periods; ++k) CHECK(per_period[k] == per_period[1]);
      CHECK(per_period[1] >= 4);  // both stops are reached: the test saturates
      // Consecutive switches of one actuator are separated by a finite time
      // (the shortest legitimate one: from a stop to -R takes
      // R / (wn^2 (stop - min)) ~ 2 ms for the fin; a chattering mode repeats
      // within round-off of t).
      CHECK(min_gap > 1e-4);
    }
    for (const auto& row : sink.rows) {
      for (std::size_t i = 0; i < params.size(); ++i) {
        CAPTURE(row.t);
        CHECK(row.y[2 * i] <= params[i].position_max_rad + 1e-12);
        CHECK(row.y[2 * i] >= params[i].position_min_rad - 1e-12);
        CHECK(std::abs(row.y[2 * i + 1]) <= params[i].rate_limit_rad_s + 1e-12);
      }
    }
  }
}

}  // namespace rlvsim
