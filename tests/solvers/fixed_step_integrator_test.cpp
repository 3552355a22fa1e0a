// Validates FixedStepIntegrator (RK4 and explicit Euler) and the settings
// helpers of solvers/integrator.h: convergence order, dense output (cubic
// Hermite for RK4, linear for Euler), the output grid, event location and
// actions (stop, reset, continue, direction filter, enabling), landing on
// discontinuities, failure reporting and statistics.
//
// Truth: closed-form solutions. Harmonic oscillator x'' = -w^2 x; vertical
// motion in vacuum under constant gravity, whose solution is quadratic in t
// (RK4 integrates it exactly, being exact for polynomials of degree <= 4, and
// the cubic Hermite interpolant reproduces it exactly, so RK4 event times are
// exact up to the root tolerance); Euler's own closed-form solution of the same
// problem, h_n = h0 - g t_n (t_n - dt) / 2, v_n = -g t_n, linear between
// nodes; a bouncing ball; a forcing step.
//
// Tolerances: event times to 1e-6 s (the project's acceptance criterion),
// where the methods are exact up to the root tolerance (1e-12 s) and round-off
// over ~1000 steps (< 1e-11): a failure is a logic error. Convergence ratios:
// halving h divides the global error by 2^p; the bands 12..20 (RK4, p = 4) and
// 1.8..2.2 (Euler, p = 1) allow the next term of the error expansion,
// O(w h)^2 ~ 1e-3 here, with ample margin.

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "solvers/fixed_step_integrator.h"
#include "solvers/integrator.h"
#include "solvers/ode_system.h"
#include "tests/solvers/test_systems.h"

namespace rlvsim {
namespace {

// [m/s^2] standard acceleration of gravity (3rd CGPM, 1901; ISO 80000-3).
constexpr double kStandardGravity = 9.80665;
// [s] the project's event-time acceptance criterion.
constexpr double kEventTime = 1e-6;

// ---- Test doubles (same as in cvode_integrator_test.cpp) ---------------------------

using test::LambdaSystem;
using test::Recorder;

/// x' = v, v' = -w^2 x, state (x [m], v [m/s]).
LambdaSystem oscillator(double w) {
  LambdaSystem s;
  s.n = 2;
  s.f = [w](double, std::span<const double> y, std::span<double> ydot) {
    ydot[0] = y[1];
    ydot[1] = -w * w * y[0];
    return RhsStatus::kOk;
  };
  return s;
}

/// Vertical motion in vacuum, state (h [m], v [m/s]): h' = v, v' = -g.
LambdaSystem vertical_motion() {
  LambdaSystem s;
  s.n = 2;
  s.f = [](double, std::span<const double> y, std::span<double> ydot) {
    ydot[0] = y[1];
    ydot[1] = -kStandardGravity;
    return RhsStatus::kOk;
  };
  return s;
}

IntegratorSettings fixed_settings(IntegratorKind kind, double step) {
  IntegratorSettings settings;
  settings.kind = kind;
  settings.fixed_step = step;
  settings.output_interval = 0.1;
  return settings;
}

const IntegratorKind kFixedKinds[] = {IntegratorKind::kRk4, IntegratorKind::kEuler};

// ---- Convergence ------------------------------------------------------------------

/// Error of the state (x, v / w) against (cos w t, -sin w t) at t = 10 s.
double oscillator_error(IntegratorKind kind, double step) {
  const double w = 2.0 * std::numbers::pi;  // [rad/s] period 1 s, 10 periods
  LambdaSystem system = oscillator(w);
  Recorder sink;
  std::vector<double> y = {1.0, 0.0};
  const RunResult result =
      FixedStepIntegrator(fixed_settings(kind, step)).integrate(system, 0.0, y, 10.0, sink);
  REQUIRE(result.success);
  CHECK(result.stats.rhs_evaluations == system.rhs_calls);
  return std::hypot(y[0] - std::cos(w * 10.0), y[1] / w + std::sin(w * 10.0));
}

TEST_CASE("RK4's error on the harmonic oscillator shrinks 16-fold when the step halves") {
  const double coarse = oscillator_error(IntegratorKind::kRk4, 0.01);
  const double fine = oscillator_error(IntegratorKind::kRk4, 0.005);
  INFO("errors " << coarse << " and " << fine);
  CHECK(coarse < 1e-4);  // (w h)^4-sized: a gross error in the stages would show here
  CHECK(coarse / fine > 12.0);
  CHECK(coarse / fine < 20.0);
}

TEST_CASE("Euler's error on the harmonic oscillator halves when the step halves") {
  const double coarse = oscillator_error(IntegratorKind::kEuler, 1e-4);
  const double fine = oscillator_error(IntegratorKind::kEuler, 5e-5);
  INFO("errors " << coarse << " and " << fine);
  CHECK(coarse / fine > 1.8);
  CHECK(coarse / fine < 2.2);
}

TEST_CASE("RK4 takes 4 right-hand side evaluations per step and Euler 1") {
  // 1 s at h = 0.01: 100 steps, plus the evaluation at t0.
  for (IntegratorKind kind : kFixedKinds) {
    CAPTURE(to_string(kind));
    LambdaSystem system = oscillator(1.0);
    Recorder sink;
    std::vector<double> y = {1.0, 0.0};
    const RunResult result =
        FixedStepIntegrator(fixed_settings(kind, 0.01)).integrate(system, 0.0, y, 1.0, sink);
    REQUIRE(result.success);
    CHECK(result.stats.steps == 100);
    CHECK(result.stats.rhs_evaluations == (kind == IntegratorKind::kRk4 ? 401 : 101));
    CHECK(result.stats.rhs_evaluations == system.rhs_calls);
  }
}

// ---- Output grid and dense output ------------------------------------------------

TEST_CASE("output rows lie exactly on t0 + k dt, between steps, with a final row at t_final") {
  // Step 0.03 s against a 0.1 s grid: most rows fall inside a step.
  for (IntegratorKind kind : kFixedKinds) {
    CAPTURE(to_string(kind));
    LambdaSystem system = vertical_motion();
    Recorder sink;
    std::vector<double> y = {0.0, 50.0};
    REQUIRE(FixedStepIntegrator(fixed_settings(kind, 0.03))
                .integrate(system, 0.25, y, 1.0, sink)
                .success);
    REQUIRE(sink.rows.size() == 9);  // 0.25, 0.35, ..., 0.95, then 1.0
    for (std::size_t k = 0; k < 8; ++k) {
      CHECK(sink.rows[k].t == 0.25 + static_cast<double>(k) * 0.1);
    }
    CHECK(sink.rows.back().t == 1.0);
  }
}

TEST_CASE("RK4's Hermite dense output reproduces a quadratic trajectory exactly") {
  // h = 50 (t - t0) - g (t - t0)^2 / 2. A linear interpolant between steps of
  // 0.03 s would be off by up to g h^2 / 8 = 1.1e-3 m; Hermite is exact.
  LambdaSystem system = vertical_motion();
  Recorder sink;
  std::vector<double> y = {0.0, 50.0};
  REQUIRE(FixedStepIntegrator(fixed_settings(IntegratorKind::kRk4, 0.03))
              .integrate(system, 0.25, y, 1.0, sink)
              .success);
  for (const auto& row : sink.rows) {
    CAPTURE(row.t);
    const double tau = row.t - 0.25;
    // [m], [m/s]: round-off on values of ~40 m over ~25 steps
    CHECK(std::abs(row.y[0] - (50.0 * tau - 0.5 * kStandardGravity * tau * tau)) < 1e-11);
    CHECK(std::abs(row.y[1] - (50.0 - kStandardGravity * tau)) < 1e-11);
  }
}

TEST_CASE("Euler's dense output is its own solution, linear between the steps") {
  // Euler on h' = v, v' = -g from (h0, 0) with step dt: v_n = -g t_n and
  // h_n = h0 - g t_n (t_n - dt) / 2; between nodes h = h_n + (t - t_n) v_n.
  const double dt = 0.03;   // [s]
  const double h0 = 100.0;  // [m]
  LambdaSystem system = vertical_motion();
  Recorder sink;
  std::vector<double> y = {h0, 0.0};
  REQUIRE(FixedStepIntegrator(fixed_settings(IntegratorKind::kEuler, dt))
              .integrate(system, 0.0, y, 1.0, sink)
              .success);
  for (const auto& row : sink.rows) {
    CAPTURE(row.t);
    const double t_n = std::floor(row.t / dt + 1e-9) * dt;
    const double h_n = h0 - kStandardGravity * t_n * (t_n - dt) / 2.0;
    const double v_n = -kStandardGravity * t_n;
    CHECK(std::abs(row.y[0] - (h_n + (row.t - t_n) * v_n)) < 1e-11);  // [m] round-off
  }
}

TEST_CASE("the last step is shortened to land exactly on t_final") {
  for (IntegratorKind kind : kFixedKinds) {
    CAPTURE(to_string(kind));
    LambdaSystem system = vertical_motion();
    Recorder sink;
    std::vector<double> y = {0.0, 0.0};
    // 1.005 s at h = 0.01: 100 full steps and one of 0.005 s.
    const RunResult result =
        FixedStepIntegrator(fixed_settings(kind, 0.01)).integrate(system, 0.0, y, 1.005, sink);
    REQUIRE(result.success);
    CHECK(result.stats.steps == 101);
    CHECK(sink.rows.back().t == 1.005);
    // v = -g t; exact for both methods (f is constant in v).
    CHECK(std::abs(y[1] + kStandardGravity * 1.005) < 1e-12);
  }
}

// ---- Events -----------------------------------------------------------------------

TEST_CASE("RK4 at 0.01 s locates the ground impact of a body dropped from 1000 m within "
          "1e-6 s and stops the run there") {
  const double h0 = 1000.0;                                        // [m]
  const double t_impact = std::sqrt(2.0 * h0 / kStandardGravity);  // [s] h0 = g t^2 / 2
  LambdaSystem system = vertical_motion();
  system.specs = {{"ground", EventDirection::kFalling}};
  system.g = [](double, std::span<const double> y, std::span<double> g) { g[0] = y[0]; };
  system.handler = [](std::size_t, double, std::span<double>) { return EventAction::kStop; };
  Recorder sink;
  std::vector<double> y = {h0, 0.0};
  const RunResult result = FixedStepIntegrator(fixed_settings(IntegratorKind::kRk4, 0.01))
                               .integrate(system, 0.0, y, 100.0, sink);
  REQUIRE(result.success);
  CHECK(result.stopped_by_event);
  REQUIRE(sink.events.size() == 1);
  CHECK(std::abs(sink.events[0].t - t_impact) < kEventTime);
  CHECK(result.t_end == sink.events[0].t);
  CHECK(sink.rows.back().t == sink.events[0].t);
  CHECK(std::abs(y[1] + std::sqrt(2.0 * kStandardGravity * h0)) < 1e-9);  // [m/s] exact method
  CHECK(result.stats.root_evaluations == system.g_calls);
}

TEST_CASE("RK4: an event whose handler returns kFail ends the run as failed at the root") {
  const double h0 = 1000.0;                                        // [m]
  const double t_impact = std::sqrt(2.0 * h0 / kStandardGravity);  // [s] h0 = g t^2 / 2
  LambdaSystem system = vertical_motion();
  system.specs = {{"floor", EventDirection::kFalling}};
  system.g = [](double, std::span<const double> y, std::span<double> g) { g[0] = y[0]; };
  system.handler = [](std::size_t, double, std::span<double>) { return EventAction::kFail; };
  system.failure = [](std::size_t, double, std::span<const double>) { return std::string("below the floor"); };
  Recorder sink;
  std::vector<double> y = {h0, 0.0};
  const RunResult result = FixedStepIntegrator(fixed_settings(IntegratorKind::kRk4, 0.01))
                               .integrate(system, 0.0, y, 100.0, sink);
  CHECK_FALSE(result.success);
  REQUIRE(sink.events.size() == 1);
  CHECK(std::abs(sink.events[0].t - t_impact) < kEventTime);
  CHECK(result.t_end == sink.events[0].t);
  CHECK(sink.rows.back().t == sink.events[0].t);
  CHECK(result.message == fmt::format("t = {:.10g} s, phase flight: below the floor", sink.events[0].t));
}

TEST_CASE("Euler locates the ground impact of its own solution") {
  // Root of Euler's piecewise-linear solution (see the dense-output test):
  // in the step where h_n > 0 >= h_{n+1}, t* = t_n + h_n / (g t_n).
  const double dt = 0.01;    // [s]
  const double h0 = 1000.0;  // [m]
  double t_n = 0.0;
  for (int n = 0;; ++n) {
    t_n = n * dt;
    const double t_next = (n + 1) * dt;
    if (h0 - kStandardGravity * t_next * (t_next - dt) / 2.0 <= 0.0) break;
  }
  const double h_n = h0 - kStandardGravity * t_n * (t_n - dt) / 2.0;
  const double t_root = t_n + h_n / (kStandardGravity * t_n);
  LambdaSystem system = vertical_motion();
  system.specs = {{"ground", EventDirection::kFalling}};
  system.g = [](double, std::span<const double> y, std::span<double> g) { g[0] = y[0]; };
  system.handler = [](std::size_t, double, std::span<double>) { return EventAction::kStop; };
  Recorder sink;
  std::vector<double> y = {h0, 0.0};
  const RunResult result = FixedStepIntegrator(fixed_settings(IntegratorKind::kEuler, dt))
                               .integrate(system, 0.0, y, 100.0, sink);
  REQUIRE(result.success);
  REQUIRE(sink.events.size() == 1);
  // Root tolerance 1e-12 s plus round-off of ~1400 additions on 1000 m.
  CHECK(std::abs(sink.events[0].t - t_root) < 1e-9);
  // Euler's first-order error: it falls behind by about dt / 2 (sanity bound).
  CHECK(std::abs(sink.events[0].t - std::sqrt(2.0 * h0 / kStandardGravity)) < dt);
}

TEST_CASE("RK4 and Euler locate the apogee of a vertical shot at 100 m/s within 1e-6 s of "
          "v0 / g") {
  // v = v0 - g t is linear: both methods and both interpolants are exact.
  const double v0 = 100.0;  // [m/s]
  for (IntegratorKind kind : kFixedKinds) {
    CAPTURE(to_string(kind));
    LambdaSystem system = vertical_motion();
    system.specs = {{"apogee", EventDirection::kFalling}};
    system.g = [](double, std::span<const double> y, std::span<double> g) { g[0] = y[1]; };
    system.handler = [](std::size_t, double, std::span<double>) { return EventAction::kStop; };
    Recorder sink;
    std::vector<double> y = {0.0, v0};
    const RunResult result =
        FixedStepIntegrator(fixed_settings(kind, 0.01)).integrate(system, 0.0, y, 100.0, sink);
    REQUIRE(result.success);
    CHECK(result.stopped_by_event);
    REQUIRE(sink.events.size() == 1);
    CHECK(std::abs(sink.events[0].t - v0 / kStandardGravity) < kEventTime);
  }
}

TEST_CASE("a rising-only event is not triggered by a falling crossing") {
  for (IntegratorKind kind : kFixedKinds) {
    CAPTURE(to_string(kind));
    for (EventDirection direction :
         {EventDirection::kRising, EventDirection::kFalling, EventDirection::kEither}) {
      LambdaSystem system = vertical_motion();
      system.specs = {{"v_zero", direction}};
      system.g = [](double, std::span<const double> y, std::span<double> g) { g[0] = y[1]; };
      Recorder sink;
      std::vector<double> y = {0.0, 100.0};  // v falls through zero at 10.2 s
      REQUIRE(FixedStepIntegrator(fixed_settings(kind, 0.01))
                  .integrate(system, 0.0, y, 15.0, sink)
                  .success);
      CHECK(sink.events.size() == (direction == EventDirection::kRising ? 0u : 1u));
    }
  }
}

TEST_CASE("an event that continues is reported once per crossing, never twice at one root") {
  const double v0 = 100.0;     // [m/s]
  const double level = 300.0;  // [m] crossed going up and going down
  const double root = std::sqrt(v0 * v0 - 2.0 * kStandardGravity * level);
  const double t_up = (v0 - root) / kStandardGravity;
  const double t_down = (v0 + root) / kStandardGravity;
  LambdaSystem system = vertical_motion();
  system.specs = {{"level", EventDirection::kEither}};
  system.g = [level](double, std::span<const double> y, std::span<double> g) {
    g[0] = y[0] - level;
  };
  Recorder sink;
  std::vector<double> y = {0.0, v0};
  const RunResult result = FixedStepIntegrator(fixed_settings(IntegratorKind::kRk4, 0.01))
                               .integrate(system, 0.0, y, 20.0, sink);
  REQUIRE(result.success);
  REQUIRE(sink.events.size() == 2);
  CHECK(std::abs(sink.events[0].t - t_up) < kEventTime);
  CHECK(std::abs(sink.events[1].t - t_down) < kEventTime);
  CHECK(result.stats.restarts == 0);  // kContinue: not counted as a restart
  CHECK(sink.rows.back().t == 20.0);
  CHECK(std::abs(y[0] - (v0 * 20.0 - 0.5 * kStandardGravity * 400.0)) < 1e-9);  // [m] exact
}

TEST_CASE("when several events fire together every one is recorded and the most severe "
          "action wins") {
  LambdaSystem system = vertical_motion();
  system.specs = {{"touchdown_log", EventDirection::kFalling},
                  {"touchdown_stop", EventDirection::kFalling}};
  system.g = [](double, std::span<const double> y, std::span<double> g) {
    g[0] = y[0];
    g[1] = y[0];
  };
  system.handler = [](std::size_t i, double, std::span<double>) {
    return i == 1 ? EventAction::kStop : EventAction::kContinue;
  };
  Recorder sink;
  std::vector<double> y = {100.0, 0.0};
  const RunResult result = FixedStepIntegrator(fixed_settings(IntegratorKind::kRk4, 0.01))
                               .integrate(system, 0.0, y, 100.0, sink);
  REQUIRE(result.success);
  CHECK(result.stopped_by_event);
  REQUIRE(sink.events.size() == 2);
  CHECK(sink.events[0].t == sink.events[1].t);
}

LambdaSystem bouncing_ball(int stop_at, int* impacts) {
  LambdaSystem system = vertical_motion();
  system.specs = {{"impact", EventDirection::kFalling}};
  system.g = [](double, std::span<const double> y, std::span<double> g) { g[0] = y[0]; };
  system.handler = [stop_at, impacts](std::size_t, double, std::span<double> y) {
    ++*impacts;
    if (*impacts == stop_at) return EventAction::kStop;
    y[1] = -0.8 * y[1];  // restitution 0.8
    return EventAction::kResetState;
  };
  return system;
}

TEST_CASE("RK4 bouncing ball: bounce times follow the analytic series and restarts count the "
          "bounces") {
  const double h0 = 10.0;  // [m]
  const double e = 0.8;    // [-]
  const double t1 = std::sqrt(2.0 * h0 / kStandardGravity);
  const double expected[] = {t1, t1 + 2.0 * e * t1, t1 + 2.0 * e * t1 + 2.0 * e * e * t1};
  const double t_final = expected[2] + e * e * e * t1;  // apex of the 4th arc
  int impacts = 0;
  LambdaSystem system = bouncing_ball(0, &impacts);
  Recorder sink;
  std::vector<double> y = {h0, 0.0};
  const RunResult result = FixedStepIntegrator(fixed_settings(IntegratorKind::kRk4, 0.01))
                               .integrate(system, 0.0, y, t_final, sink);
  REQUIRE(result.success);
  REQUIRE(sink.events.size() == 3);
  for (int k = 0; k < 3; ++k) CHECK(std::abs(sink.events[k].t - expected[k]) < kEventTime);
  CHECK(result.stats.restarts == 3);
  CHECK(result.stats.rhs_evaluations == system.rhs_calls);
  CHECK(result.stats.root_evaluations == system.g_calls);
  // At the apex of the 4th arc the ball has v = 0 (exact method, exact roots).
  CHECK(std::abs(y[1]) < 1e-9);
  long previous_steps = 0;
  for (int stop_at = 1; stop_at <= 4; ++stop_at) {
    int count = 0;
    LambdaSystem ball = bouncing_ball(stop_at, &count);
    Recorder segment_sink;
    std::vector<double> y_ball = {h0, 0.0};
    const RunResult r = FixedStepIntegrator(fixed_settings(IntegratorKind::kRk4, 0.01))
                            .integrate(ball, 0.0, y_ball, 100.0, segment_sink);
    REQUIRE(r.success);
    CHECK(r.stats.restarts == stop_at - 1);
    CHECK(r.stats.steps > previous_steps);
    previous_steps = r.stats.steps;
  }
}

TEST_CASE("an event enabled by another event's handler fires only after that event") {
  const double v0 = 100.0;
  const double level = 300.0;
  const double root = std::sqrt(v0 * v0 - 2.0 * kStandardGravity * level);
  const double t_down = (v0 + root) / kStandardGravity;
  for (EventAction apogee_action : {EventAction::kResetState, EventAction::kContinue}) {
    CAPTURE(static_cast<int>(apogee_action));
    bool descending = false;
    LambdaSystem system = vertical_motion();
    system.specs = {{"apogee", EventDirection::kFalling}, {"level", EventDirection::kEither}};
    system.g = [level](double, std::span<const double> y, std::span<double> g) {
      g[0] = y[1];
      g[1] = y[0] - level;
    };
    system.enabled = [&descending](std::size_t i) { return i == 0 || descending; };
    system.handler = [&descending, apogee_action](std::size_t i, double, std::span<double>) {
      if (i == 0) {
        descending = true;
        return apogee_action;
      }
      return EventAction::kContinue;
    };
    Recorder sink;
    std::vector<double> y = {0.0, v0};
    const RunResult result = FixedStepIntegrator(fixed_settings(IntegratorKind::kRk4, 0.01))
                                 .integrate(system, 0.0, y, 20.0, sink);
    REQUIRE(result.success);
    REQUIRE(sink.events.size() == 2);
    CHECK(sink.events[0].name == "apogee");
    CHECK(sink.events[1].name == "level");
    CHECK(std::abs(sink.events[1].t - t_down) < kEventTime);
    CHECK(result.stats.restarts == 1);
  }
}

// ---- Discontinuities and failures --------------------------------------------------

TEST_CASE("RK4 and Euler land on a forcing discontinuity, which makes y(2) exact to 1e-10") {
  const double t_switch = 1.234;  // [s] f = 0 before, 1 from t_switch on
  for (IntegratorKind kind : kFixedKinds) {
    CAPTURE(to_string(kind));
    LambdaSystem system;
    system.n = 1;
    system.f = [t_switch](double t, std::span<const double>, std::span<double> ydot) {
      ydot[0] = t >= t_switch ? 1.0 : 0.0;
      return RhsStatus::kOk;
    };
    system.discontinuities = {t_switch};
    Recorder sink;
    std::vector<double> y = {0.0};
    const RunResult result =
        FixedStepIntegrator(fixed_settings(kind, 0.01)).integrate(system, 0.0, y, 2.0, sink);
    REQUIRE(result.success);
    // A step across t_switch would be off by up to h = 0.01; landing on it
    // leaves only the round-off of ~77 steps.
    CHECK(std::abs(y[0] - (2.0 - t_switch)) < 1e-10);
    CHECK(result.stats.restarts == 1);
    std::size_t first_after = 0;
    while (system.rhs_times[first_after] < t_switch) ++first_after;
    CHECK(system.rhs_times[first_after] == t_switch);
    // The row at 1.3 s lies in the first step after the switch: exact too.
    for (const auto& row : sink.rows) {
      CHECK(std::abs(row.y[0] - std::max(0.0, row.t - t_switch)) < 1e-10);
    }
  }
}

TEST_CASE("a fatal right-hand side after t = 0.5 s fails the run with the time, the phase and "
          "the diagnosis in the message") {
  for (IntegratorKind kind : kFixedKinds) {
    CAPTURE(to_string(kind));
    LambdaSystem system = oscillator(2.0 * std::numbers::pi);
    system.phase = "coast";
    const auto healthy = system.f;
    system.f = [healthy](double t, std::span<const double> y, std::span<double> ydot) {
      return t > 0.5 ? RhsStatus::kFatal : healthy(t, y, ydot);
    };
    system.diagnosis = [](double t, std::span<const double>) {
      return t > 0.5 ? std::string("forcing table ends at 0.5 s") : std::string();
    };
    Recorder sink;
    std::vector<double> y = {1.0, 0.0};
    const RunResult result =
        FixedStepIntegrator(fixed_settings(kind, 0.01)).integrate(system, 0.0, y, 2.0, sink);
    REQUIRE_FALSE(result.success);
    INFO(result.message);
    REQUIRE(result.message.rfind("t = ", 0) == 0);
    const double t_message = std::stod(result.message.substr(4));
    CHECK(t_message > 0.5);
    CHECK(t_message < 0.51 + 1e-12);  // within the step that crosses 0.5 s
    CHECK(result.message.find("phase coast") != std::string::npos);
    CHECK(result.message.find("RHS_FATAL") != std::string::npos);
    CHECK(result.message.find(": forcing table ends at 0.5 s") != std::string::npos);
    REQUIRE(sink.rows.size() == 6);  // 0, 0.1, ..., 0.5: rows before the failure
    CHECK(sink.rows.back().t == 0.5);
    CHECK(result.t_end == doctest::Approx(0.5).epsilon(1e-12));
  }
}

TEST_CASE("a recoverable right-hand side failure ends a fixed-step run") {
  LambdaSystem system = oscillator(1.0);
  system.f = [](double t, std::span<const double>, std::span<double> ydot) {
    ydot[0] = 0.0;
    ydot[1] = 0.0;
    return t > 0.25 ? RhsStatus::kRecoverable : RhsStatus::kOk;
  };
  Recorder sink;
  std::vector<double> y = {1.0, 0.0};
  const RunResult result = FixedStepIntegrator(fixed_settings(IntegratorKind::kRk4, 0.01))
                               .integrate(system, 0.0, y, 1.0, sink);
  REQUIRE_FALSE(result.success);
  CHECK(result.message.find("RHS_RECOVERABLE") != std::string::npos);
}

TEST_CASE("a non-finite derivative ends the run and names the component") {
  LambdaSystem system = oscillator(1.0);
  system.f = [](double t, std::span<const double>, std::span<double> ydot) {
    ydot[0] = 0.0;
    ydot[1] = t > 0.25 ? std::nan("") : 0.0;
    return RhsStatus::kOk;
  };
  Recorder sink;
  std::vector<double> y = {1.0, 0.0};
  const RunResult result = FixedStepIntegrator(fixed_settings(IntegratorKind::kEuler, 0.01))
                               .integrate(system, 0.0, y, 1.0, sink);
  REQUIRE_FALSE(result.success);
  CHECK(result.message.find("ydot[1]") != std::string::npos);
  CHECK(std::isfinite(y[1]));  // y holds the last good state
}

// ---- Settings ------------------------------------------------------------------------

TEST_CASE("integrator kinds parse from and print to their config names") {
  for (IntegratorKind kind : {IntegratorKind::kBdf, IntegratorKind::kAdams, IntegratorKind::kRk4,
                              IntegratorKind::kEuler}) {
    CHECK(parse_integrator_kind(to_string(kind)) == kind);
  }
  CHECK(to_string(IntegratorKind::kRk4) == "rk4");
  CHECK_THROWS_AS(parse_integrator_kind("rk45"), std::invalid_argument);
}

TEST_CASE("make_integrator builds the kind asked for and rejects settings out of range") {
  IntegratorSettings settings = fixed_settings(IntegratorKind::kEuler, 0.01);
  CHECK(dynamic_cast<FixedStepIntegrator*>(make_integrator(settings).get()) != nullptr);
  settings.output_interval = 0.0;
  CHECK_THROWS_WITH_AS(make_integrator(settings), doctest::Contains("/output/interval_s"),
                       std::invalid_argument);
  settings.output_interval = 0.1;
  settings.fixed_step = -1.0;
  CHECK_THROWS_WITH_AS(make_integrator(settings), doctest::Contains("/solver/fixed_step_s"),
                       std::invalid_argument);
  settings = fixed_settings(IntegratorKind::kBdf, 0.01);
  settings.max_order = 6;  // BDF is unstable beyond order 5
  CHECK_THROWS_WITH_AS(make_integrator(settings), doctest::Contains("/solver/max_order"),
                       std::invalid_argument);
  CHECK_THROWS_AS(FixedStepIntegrator(fixed_settings(IntegratorKind::kBdf, 0.01)),
                  std::invalid_argument);
}

}  // namespace
}  // namespace rlvsim
