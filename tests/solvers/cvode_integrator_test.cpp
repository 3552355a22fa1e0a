// Validates CvodeIntegrator (BDF and Adams) and its driver: accuracy, the
// output grid, event location and actions (stop, reset, continue, direction
// filter, enabling), stops at discontinuities, failure reporting, statistics
// summed over restarts, and stiffness behaviour.
//
// Truth: closed-form solutions only. Harmonic oscillator x'' = -w^2 x
// (x = cos w t); vertical motion in vacuum under constant gravity (h = h0 +
// v0 t - g t^2 / 2, impact at sqrt(2 h0 / g), apogee at v0 / g); a bouncing
// ball with restitution e (bounce k+1 at t_k + 2 e^k t_1); a forcing step
// (y = max(0, t - t_d)); a stiff linear system with eigenvalues -1 and -1000.
//
// Tolerances: accuracy bounds follow from rtol = 1e-10 (a global error of a
// few hundred local tolerances over 10 periods is normal for CVODE, so 1e-7
// leaves margin without hiding an order-of-magnitude regression). Event times
// are checked to 1e-6 s, the project's acceptance criterion; CVODE locates
// roots to ~100 unit roundoffs of t on an interpolant accurate to ~rtol, so a
// failure means a logic error, not noise. Exact comparisons are used where the
// contract is exact (grid times t0 + k dt, counts).

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "solvers/cvode_integrator.h"
#include "solvers/integrator.h"
#include "solvers/ode_system.h"
#include "tests/solvers/test_systems.h"

namespace rlvsim {
namespace {

// [m/s^2] standard acceleration of gravity (3rd CGPM, 1901; ISO 80000-3).
constexpr double kStandardGravity = 9.80665;

// ---- Test doubles ---------------------------------------------------------------

using test::LambdaSystem;
using test::Recorder;

/// x' = v, v' = -w^2 x, state (x [m], v [m/s]).
LambdaSystem oscillator(double w) {
  LambdaSystem s;
  s.n = 2;
  s.atol = {1e-12, 1e-12};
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
  s.atol = {1e-10, 1e-10};
  s.f = [](double, std::span<const double> y, std::span<double> ydot) {
    ydot[0] = y[1];
    ydot[1] = -kStandardGravity;
    return RhsStatus::kOk;
  };
  return s;
}

IntegratorSettings cvode_settings(IntegratorKind kind) {
  IntegratorSettings settings;
  settings.kind = kind;
  settings.rtol = 1e-10;
  settings.output_interval = 0.1;
  return settings;
}

const IntegratorKind kCvodeKinds[] = {IntegratorKind::kBdf, IntegratorKind::kAdams};

// ---- Accuracy and output grid ---------------------------------------------------

TEST_CASE("BDF and Adams at rtol 1e-10 follow the harmonic oscillator within 1e-7 of the "
          "amplitude over 10 periods") {
  const double w = 2.0 * std::numbers::pi;  // [rad/s] period 1 s
  const double kAccuracy = 1e-7;            // [-] relative to the unit amplitude (brief)
  for (IntegratorKind kind : kCvodeKinds) {
    CAPTURE(to_string(kind));
    LambdaSystem system = oscillator(w);
    Recorder sink;
    std::vector<double> y = {1.0, 0.0};
    CvodeIntegrator integrator(cvode_settings(kind));
    const RunResult result = integrator.integrate(system, 0.0, y, 10.0, sink);
    REQUIRE(result.success);
    REQUIRE(sink.rows.size() == 101);  // 0, 0.1, ..., 10
    double max_error = 0.0;
    for (const auto& row : sink.rows) {
      max_error = std::max(max_error, std::abs(row.y[0] - std::cos(w * row.t)));
      max_error = std::max(max_error, std::abs(row.y[1] / w + std::sin(w * row.t)));
    }
    CHECK(max_error < kAccuracy);
    CHECK(std::abs(y[0] - 1.0) < kAccuracy);  // the final state is returned in y
    CHECK(result.t_end == 10.0);
    CHECK(result.stats.steps > 0);
    CHECK(result.stats.rhs_evaluations == system.rhs_calls);
  }
}

TEST_CASE("output rows lie exactly on t0 + k dt and a final row is added at t_final") {
  const double w = 2.0 * std::numbers::pi;
  for (IntegratorKind kind : kCvodeKinds) {
    CAPTURE(to_string(kind));
    IntegratorSettings settings = cvode_settings(kind);
    CvodeIntegrator integrator(settings);

    SUBCASE("t_final between grid points") {
      LambdaSystem system = oscillator(w);
      Recorder sink;
      std::vector<double> y = {std::cos(w * 0.25), -std::sin(w * 0.25) * w};
      REQUIRE(integrator.integrate(system, 0.25, y, 1.0, sink).success);
      // 0.25, 0.35, ..., 0.95 (8 grid rows), then the final row at 1.0.
      REQUIRE(sink.rows.size() == 9);
      for (std::size_t k = 0; k < 8; ++k) {
        CHECK(sink.rows[k].t == 0.25 + static_cast<double>(k) * 0.1);
        CHECK(std::abs(sink.rows[k].y[0] - std::cos(w * sink.rows[k].t)) < 1e-7);
      }
      CHECK(sink.rows.back().t == 1.0);
    }
    SUBCASE("t_final on a grid point gives no duplicate row") {
      settings.output_interval = 0.25;
      CvodeIntegrator quarter(settings);
      LambdaSystem system = oscillator(w);
      Recorder sink;
      std::vector<double> y = {1.0, 0.0};
      REQUIRE(quarter.integrate(system, 0.0, y, 2.0, sink).success);
      REQUIRE(sink.rows.size() == 9);  // 0, 0.25, ..., 2.0
      CHECK(sink.rows.back().t == 2.0);
      CHECK(sink.rows[8 - 1].t == 1.75);
    }
    SUBCASE("a grid time an ulp below t_final is merged into the final row") {
      // 3 * 0.3 = 0.8999999999999999 in binary floating point, below 0.9.
      settings.output_interval = 0.3;
      CvodeIntegrator coarse(settings);
      LambdaSystem system = oscillator(w);
      Recorder sink;
      std::vector<double> y = {1.0, 0.0};
      REQUIRE(coarse.integrate(system, 0.0, y, 0.9, sink).success);
      REQUIRE(sink.rows.size() == 4);
      CHECK(sink.rows[1].t == 0.3);
      CHECK(sink.rows[2].t == 0.6);
      CHECK(sink.rows[3].t == 0.9);
    }
  }
}

// ---- Events ---------------------------------------------------------------------

TEST_CASE("ground impact of a body dropped from 1000 m is located within 1e-6 s and stops "
          "the run there") {
  const double h0 = 1000.0;                                    // [m]
  const double t_impact = std::sqrt(2.0 * h0 / kStandardGravity);  // [s] h0 = g t^2 / 2
  const double kEventTime = 1e-6;  // [s] acceptance criterion of the project
  for (IntegratorKind kind : kCvodeKinds) {
    CAPTURE(to_string(kind));
    LambdaSystem system = vertical_motion();
    system.specs = {{"ground", EventDirection::kFalling}};
    system.g = [](double, std::span<const double> y, std::span<double> g) { g[0] = y[0]; };
    system.handler = [](std::size_t, double, std::span<double>) { return EventAction::kStop; };
    Recorder sink;
    std::vector<double> y = {h0, 0.0};
    const RunResult result = CvodeIntegrator(cvode_settings(kind))
                                 .integrate(system, 0.0, y, 100.0, sink);
    REQUIRE(result.success);
    CHECK(result.stopped_by_event);
    REQUIRE(sink.events.size() == 1);
    CHECK(sink.events[0].name == "ground");
    CHECK(std::abs(sink.events[0].t - t_impact) < kEventTime);
    CHECK(result.t_end == sink.events[0].t);
    CHECK(sink.rows.back().t == sink.events[0].t);  // final row at the root
    // Impact speed sqrt(2 g h0); 1e-6 m/s is rtol-level accuracy on 140 m/s.
    CHECK(std::abs(y[1] + std::sqrt(2.0 * kStandardGravity * h0)) < 1e-6);
    CHECK(std::abs(y[0]) < 1e-6);  // [m] at the root h = 0 up to 1e-6 s * 140 m/s
  }
}

TEST_CASE("an event whose handler returns kFail ends the run as failed at the root, with "
          "the system's reason") {
  // Same drop as above: the "floor" (h = 0) is where the model stops holding.
  const double kEventTime = 1e-6;                                  // [s] as above
  const double h0 = 1000.0;                                        // [m]
  const double t_impact = std::sqrt(2.0 * h0 / kStandardGravity);  // [s] h0 = g t^2 / 2
  for (IntegratorKind kind : kCvodeKinds) {
    CAPTURE(to_string(kind));
    LambdaSystem system = vertical_motion();
    system.phase = "falling";
    system.specs = {{"floor", EventDirection::kFalling}};
    system.g = [](double, std::span<const double> y, std::span<double> g) { g[0] = y[0]; };
    system.handler = [](std::size_t, double, std::span<double> y) {
      y[1] = 0.0;  // a kFail handler's changes are not kept: the state before the handler is
      return EventAction::kFail;
    };
    system.failure = [](std::size_t, double, std::span<const double> y) {
      return fmt::format("left the model at v = {:.1f} m/s", y[1]);
    };
    Recorder sink;
    std::vector<double> y = {h0, 0.0};
    const RunResult result = CvodeIntegrator(cvode_settings(kind)).integrate(system, 0.0, y, 100.0, sink);
    CHECK_FALSE(result.success);
    CHECK_FALSE(result.stopped_by_event);
    REQUIRE(sink.events.size() == 1);
    CHECK(std::abs(sink.events[0].t - t_impact) < kEventTime);
    CHECK(result.t_end == sink.events[0].t);
    CHECK(sink.rows.back().t == sink.events[0].t);  // the last row at the root, the pre-handler state
    CHECK(sink.rows.back().y[1] == sink.events[0].y[1]);
    CHECK(y[1] == sink.events[0].y[1]);
    // The impact speed sqrt(2 g h0) = 140.047 m/s, printed to 0.1 m/s.
    CHECK(result.message == fmt::format("t = {:.10g} s, phase falling: left the model at v = -140.0 m/s",
                                        sink.events[0].t));
    CHECK(result.stats.steps > 0);  // the counters are kept
  }
  // Without a reason from the system the event's name is given.
  LambdaSystem system = vertical_motion();
  system.specs = {{"floor", EventDirection::kFalling}};
  system.g = [](double, std::span<const double> y, std::span<double> g) { g[0] = y[0]; };
  system.handler = [](std::size_t, double, std::span<double>) { return EventAction::kFail; };
  Recorder sink;
  std::vector<double> y = {h0, 0.0};
  const RunResult result =
      CvodeIntegrator(cvode_settings(IntegratorKind::kBdf)).integrate(system, 0.0, y, 100.0, sink);
  CHECK_FALSE(result.success);
  CHECK(result.message.ends_with("phase flight: event floor ended the run"));
}

TEST_CASE("apogee of a vertical shot at 100 m/s is located within 1e-6 s of v0 / g") {
  const double v0 = 100.0;                      // [m/s]
  const double t_apogee = v0 / kStandardGravity;  // [s] v = v0 - g t = 0
  for (IntegratorKind kind : kCvodeKinds) {
    CAPTURE(to_string(kind));
    LambdaSystem system = vertical_motion();
    system.specs = {{"apogee", EventDirection::kFalling}};
    system.g = [](double, std::span<const double> y, std::span<double> g) { g[0] = y[1]; };
    system.handler = [](std::size_t, double, std::span<double>) { return EventAction::kStop; };
    Recorder sink;
    std::vector<double> y = {0.0, v0};
    const RunResult result =
        CvodeIntegrator(cvode_settings(kind)).integrate(system, 0.0, y, 100.0, sink);
    REQUIRE(result.success);
    CHECK(result.stopped_by_event);
    REQUIRE(sink.events.size() == 1);
    CHECK(std::abs(sink.events[0].t - t_apogee) < 1e-6);
    // Apogee height v0^2 / (2 g); 1e-6 m is far above the rtol-level error.
    CHECK(std::abs(sink.events[0].y[0] - v0 * v0 / (2.0 * kStandardGravity)) < 1e-6);
  }
}

TEST_CASE("a rising-only event is not triggered by a falling crossing") {
  const double v0 = 100.0;  // [m/s] v falls through zero at v0 / g
  for (IntegratorKind kind : kCvodeKinds) {
    CAPTURE(to_string(kind));
    for (EventDirection direction :
         {EventDirection::kRising, EventDirection::kFalling, EventDirection::kEither}) {
      LambdaSystem system = vertical_motion();
      system.specs = {{"v_zero", direction}};
      system.g = [](double, std::span<const double> y, std::span<double> g) { g[0] = y[1]; };
      Recorder sink;
      std::vector<double> y = {0.0, v0};
      REQUIRE(CvodeIntegrator(cvode_settings(kind)).integrate(system, 0.0, y, 15.0, sink).success);
      // The control cases show that g does cross zero (falling) in this run.
      CHECK(sink.events.size() == (direction == EventDirection::kRising ? 0u : 1u));
    }
  }
}

TEST_CASE("an event that continues is reported once per crossing, never twice at one root") {
  const double v0 = 100.0;    // [m/s]
  const double level = 300.0;  // [m] below the apogee v0^2/(2g) = 509.86 m
  // h = level at t = (v0 -+ sqrt(v0^2 - 2 g level)) / g, going up then down.
  const double root = std::sqrt(v0 * v0 - 2.0 * kStandardGravity * level);
  const double t_up = (v0 - root) / kStandardGravity;
  const double t_down = (v0 + root) / kStandardGravity;
  for (IntegratorKind kind : kCvodeKinds) {
    CAPTURE(to_string(kind));
    LambdaSystem system = vertical_motion();
    system.specs = {{"level", EventDirection::kEither}};
    system.g = [level](double, std::span<const double> y, std::span<double> g) {
      g[0] = y[0] - level;
    };
    Recorder sink;
    std::vector<double> y = {0.0, v0};
    const RunResult result =
        CvodeIntegrator(cvode_settings(kind)).integrate(system, 0.0, y, 20.0, sink);
    REQUIRE(result.success);
    CHECK_FALSE(result.stopped_by_event);
    REQUIRE(sink.events.size() == 2);
    CHECK(std::abs(sink.events[0].t - t_up) < 1e-6);
    CHECK(std::abs(sink.events[1].t - t_down) < 1e-6);
    CHECK(result.stats.restarts == 0);  // kContinue needs no CVodeReInit
    CHECK(sink.rows.back().t == 20.0);
  }
}

TEST_CASE("when several events fire together every one is recorded and the most severe "
          "action wins") {
  for (IntegratorKind kind : kCvodeKinds) {
    CAPTURE(to_string(kind));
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
    const RunResult result =
        CvodeIntegrator(cvode_settings(kind)).integrate(system, 0.0, y, 100.0, sink);
    REQUIRE(result.success);
    CHECK(result.stopped_by_event);
    REQUIRE(sink.events.size() == 2);
    CHECK(sink.events[0].name == "touchdown_log");
    CHECK(sink.events[1].name == "touchdown_stop");
    CHECK(sink.events[0].t == sink.events[1].t);
  }
}

// ---- Restarts -------------------------------------------------------------------

/// Ball dropped from h0 = 10 m, restitution e = 0.8, reversing at h = 0.
/// Stops at impact number stop_at (0 = never).
LambdaSystem bouncing_ball(int stop_at, int* impacts) {
  LambdaSystem system = vertical_motion();
  system.specs = {{"impact", EventDirection::kFalling}};
  system.g = [](double, std::span<const double> y, std::span<double> g) { g[0] = y[0]; };
  system.handler = [stop_at, impacts](std::size_t, double, std::span<double> y) {
    ++*impacts;
    if (*impacts == stop_at) return EventAction::kStop;
    y[1] = -0.8 * y[1];
    return EventAction::kResetState;
  };
  return system;
}

TEST_CASE("bouncing ball: bounce times follow the analytic series, restarts count the bounces "
          "and the counters add up over the restarts") {
  const double h0 = 10.0;  // [m]
  const double e = 0.8;    // [-] restitution
  const double t1 = std::sqrt(2.0 * h0 / kStandardGravity);  // [s] first impact
  // Each bounce leaves at e times the impact speed, so the next arc lasts
  // 2 e^k t1: t_{k+1} = t_k + 2 e^k t1.
  const double expected[] = {t1, t1 + 2.0 * e * t1, t1 + 2.0 * e * t1 + 2.0 * e * e * t1};
  const double t_final = expected[2] + e * e * e * t1;  // apex of the 4th arc
  for (IntegratorKind kind : kCvodeKinds) {
    CAPTURE(to_string(kind));
    int impacts = 0;
    LambdaSystem system = bouncing_ball(0, &impacts);
    Recorder sink;
    std::vector<double> y = {h0, 0.0};
    const RunResult result =
        CvodeIntegrator(cvode_settings(kind)).integrate(system, 0.0, y, t_final, sink);
    REQUIRE(result.success);
    REQUIRE(sink.events.size() == 3);
    for (int k = 0; k < 3; ++k) CHECK(std::abs(sink.events[k].t - expected[k]) < 1e-6);
    CHECK(result.stats.restarts == 3);
    // CVodeReInit zeroes CVODE's counters: only summing them before every
    // restart makes the totals equal the calls the system actually received.
    CHECK(result.stats.rhs_evaluations == system.rhs_calls);
    CHECK(result.stats.root_evaluations == system.g_calls);

    // Runs that stop at impact 1, 2, 3, 4 cover 1, 2, 3, 4 segments: every
    // counter must grow strictly with the number of segments.
    long previous_steps = 0;
    long previous_rhs = 0;
    for (int stop_at = 1; stop_at <= 4; ++stop_at) {
      int count = 0;
      LambdaSystem ball = bouncing_ball(stop_at, &count);
      Recorder segment_sink;
      std::vector<double> y_ball = {h0, 0.0};
      const RunResult r =
          CvodeIntegrator(cvode_settings(kind)).integrate(ball, 0.0, y_ball, 100.0, segment_sink);
      REQUIRE(r.success);
      CHECK(r.stopped_by_event);
      CHECK(r.stats.restarts == stop_at - 1);
      CHECK(r.stats.rhs_evaluations == ball.rhs_calls);
      CHECK(r.stats.steps > previous_steps);
      CHECK(r.stats.rhs_evaluations > previous_rhs);
      previous_steps = r.stats.steps;
      previous_rhs = r.stats.rhs_evaluations;
    }
  }
}

TEST_CASE("an event enabled by another event's handler fires only after that event") {
  const double v0 = 100.0;    // [m/s]
  const double level = 300.0;  // [m] crossed going up and going down
  const double root = std::sqrt(v0 * v0 - 2.0 * kStandardGravity * level);
  const double t_down = (v0 + root) / kStandardGravity;
  for (IntegratorKind kind : kCvodeKinds) {
    // The contract asks for kResetState when the mode changes; a kContinue
    // that changes the enabled set must work as well (the driver restarts).
    for (EventAction apogee_action : {EventAction::kResetState, EventAction::kContinue}) {
      CAPTURE(to_string(kind));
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
      const RunResult result =
          CvodeIntegrator(cvode_settings(kind)).integrate(system, 0.0, y, 20.0, sink);
      REQUIRE(result.success);
      REQUIRE(sink.events.size() == 2);  // the way-up crossing is not reported
      CHECK(sink.events[0].name == "apogee");
      CHECK(std::abs(sink.events[0].t - v0 / kStandardGravity) < 1e-6);
      CHECK(sink.events[1].name == "level");
      CHECK(std::abs(sink.events[1].t - t_down) < 1e-6);
      CHECK(result.stats.restarts == 1);
    }
  }
}

TEST_CASE("the integrator stops at a forcing discontinuity, which makes y(2) exact to 1e-10") {
  const double t_switch = 1.234;  // [s] f = 0 before, 1 from t_switch on
  for (IntegratorKind kind : kCvodeKinds) {
    CAPTURE(to_string(kind));
    LambdaSystem system;
    system.n = 1;
    system.atol = {1e-12};
    system.f = [t_switch](double t, std::span<const double>, std::span<double> ydot) {
      ydot[0] = t >= t_switch ? 1.0 : 0.0;
      return RhsStatus::kOk;
    };
    system.discontinuities = {t_switch, 5.0};  // 5.0 lies beyond t_final: ignored
    Recorder sink;
    std::vector<double> y = {0.0};
    const RunResult result =
        CvodeIntegrator(cvode_settings(kind)).integrate(system, 0.0, y, 2.0, sink);
    REQUIRE(result.success);
    // y = t - t_switch after the switch; both pieces are polynomials every
    // CVODE order integrates exactly, so only round-off remains (1e-10).
    CHECK(std::abs(y[0] - (2.0 - t_switch)) < 1e-10);
    CHECK(result.stats.restarts == 1);
    // f was never sampled beyond the switch before the integrator got there.
    std::size_t first_after = 0;
    while (system.rhs_times[first_after] < t_switch) ++first_after;
    CHECK(system.rhs_times[first_after] == t_switch);
  }
}

// ---- Failures -------------------------------------------------------------------

TEST_CASE("a fatal right-hand side after t = 0.5 s fails the run with the time, the phase and "
          "the diagnosis in the message") {
  const double w = 2.0 * std::numbers::pi;
  for (IntegratorKind kind : kCvodeKinds) {
    CAPTURE(to_string(kind));
    LambdaSystem system = oscillator(w);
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
        CvodeIntegrator(cvode_settings(kind)).integrate(system, 0.0, y, 2.0, sink);
    REQUIRE_FALSE(result.success);
    INFO(result.message);
    REQUIRE(result.message.rfind("t = ", 0) == 0);
    const double t_message = std::stod(result.message.substr(4));
    CHECK(t_message > 0.5);
    CHECK(t_message < 0.6);  // one step of ~0.01 s beyond 0.5 at rtol 1e-10
    CHECK(result.message.find("phase coast") != std::string::npos);
    CHECK(result.message.find("kFatal") != std::string::npos);
    CHECK(result.message.find("CV_") != std::string::npos);  // CVODE's flag name
    CHECK(result.message.find(": forcing table ends at 0.5 s") != std::string::npos);
    // Rows before the failure stay emitted: 0, 0.1, ..., 0.4 at least.
    REQUIRE(sink.rows.size() >= 5);
    for (const auto& row : sink.rows) CHECK(row.t <= 0.5);
    CHECK(result.t_end <= 0.5);
    CHECK(result.t_end > 0.4);
  }
}

/// Runs `body` with file descriptor 2 redirected to a temporary file and
/// returns what was written to stderr meanwhile.
template <class Body>
std::string captured_stderr(Body&& body) {
  std::fflush(stderr);
  std::FILE* capture = std::tmpfile();
  REQUIRE(capture != nullptr);
  const int saved = dup(2);
  dup2(fileno(capture), 2);
  body();
  std::fflush(stderr);
  dup2(saved, 2);
  close(saved);
  std::rewind(capture);
  std::string text;
  for (int c = std::fgetc(capture); c != EOF; c = std::fgetc(capture)) text += static_cast<char>(c);
  std::fclose(capture);
  return text;
}

TEST_CASE("CVODE's own error text goes into the message, not to stderr") {
  // A right-hand side that asks for a smaller step at its very first call
  // cannot be retried: CVODE reports CV_FIRST_RHSFUNC_ERR with its own text.
  for (IntegratorKind kind : kCvodeKinds) {
    CAPTURE(to_string(kind));
    LambdaSystem system = oscillator(2.0 * std::numbers::pi);
    system.f = [](double, std::span<const double>, std::span<double>) {
      return RhsStatus::kRecoverable;
    };
    Recorder sink;
    std::vector<double> y = {1.0, 0.0};
    RunResult result;
    const std::string stderr_text = captured_stderr([&] {
      result = CvodeIntegrator(cvode_settings(kind)).integrate(system, 0.0, y, 2.0, sink);
    });
    REQUIRE_FALSE(result.success);
    INFO(result.message);
    CHECK(stderr_text.empty());
    CHECK(result.message.find("first call") != std::string::npos);  // CVODE's wording
    CHECK(result.message.find("(CV_FIRST_RHSFUNC_ERR)") != std::string::npos);
    CHECK(result.message.find("phase flight") != std::string::npos);
    CHECK(sink.rows.size() == 1);  // the initial row only
  }
}

TEST_CASE("CVODE's warnings are collected in the result, not printed, and explain a stuck run") {
  // kRecoverable beyond 0.5 s: CVODE shrinks the step ever closer to 0.5 s
  // until t + h == t (its warning) and then stalls; max_steps ends the run.
  for (IntegratorKind kind : kCvodeKinds) {
    CAPTURE(to_string(kind));
    IntegratorSettings settings = cvode_settings(kind);
    settings.max_steps = 2000;  // far above the ~20 steps a healthy 0.1 s row needs
    LambdaSystem system = oscillator(2.0 * std::numbers::pi);
    const auto healthy = system.f;
    system.f = [healthy](double t, std::span<const double> y, std::span<double> ydot) {
      return t > 0.5 ? RhsStatus::kRecoverable : healthy(t, y, ydot);
    };
    Recorder sink;
    std::vector<double> y = {1.0, 0.0};
    RunResult result;
    const std::string stderr_text = captured_stderr([&] {
      result = CvodeIntegrator(settings).integrate(system, 0.0, y, 2.0, sink);
    });
    REQUIRE_FALSE(result.success);
    INFO(result.message);
    CHECK(stderr_text.empty());
    REQUIRE_FALSE(result.warnings.empty());
    CHECK(result.warnings.front().find("t + h = t") != std::string::npos);
    CHECK(result.message.find("CV_TOO_MUCH_WORK") != std::string::npos);
    CHECK(result.message.find("t + h = t") != std::string::npos);
    CHECK(std::abs(result.t_end - 0.5) < 1e-12);  // [s] stalled at the edge of the domain
  }
}

TEST_CASE("max_steps limits the steps between two output rows") {
  IntegratorSettings settings = cvode_settings(IntegratorKind::kAdams);
  settings.max_steps = 200;
  settings.output_interval = 100.0;  // no grid row inside the run
  LambdaSystem system = oscillator(2.0 * std::numbers::pi);
  Recorder sink;
  std::vector<double> y = {1.0, 0.0};
  const RunResult result = CvodeIntegrator(settings).integrate(system, 0.0, y, 10.0, sink);
  REQUIRE_FALSE(result.success);
  CHECK(result.message.find("max_steps = 200") != std::string::npos);
  CHECK(result.message.find("CV_TOO_MUCH_WORK") != std::string::npos);
  // With a row every 0.1 s the same limit is ample.
  settings.output_interval = 0.1;
  Recorder sink2;
  std::vector<double> y2 = {1.0, 0.0};
  const RunResult ok = CvodeIntegrator(settings).integrate(system, 0.0, y2, 10.0, sink2);
  CHECK(ok.success);
  MESSAGE("Adams steps over 10 periods at rtol 1e-10: " << ok.stats.steps);
}

TEST_CASE("a handler that changes the state but returns kContinue is rejected") {
  LambdaSystem system = vertical_motion();
  system.specs = {{"ground", EventDirection::kFalling}};
  system.g = [](double, std::span<const double> y, std::span<double> g) { g[0] = y[0]; };
  system.handler = [](std::size_t, double, std::span<double> y) {
    y[1] = -y[1];
    return EventAction::kContinue;
  };
  Recorder sink;
  std::vector<double> y = {10.0, 0.0};
  CHECK_THROWS_AS(CvodeIntegrator(cvode_settings(IntegratorKind::kBdf))
                      .integrate(system, 0.0, y, 5.0, sink),
                  std::runtime_error);
}

TEST_CASE("invalid arguments are rejected before integrating") {
  LambdaSystem system = oscillator(1.0);
  Recorder sink;
  CvodeIntegrator integrator(cvode_settings(IntegratorKind::kBdf));
  std::vector<double> wrong_size = {1.0};
  CHECK_THROWS_AS(integrator.integrate(system, 0.0, wrong_size, 1.0, sink), std::invalid_argument);
  std::vector<double> y = {1.0, 0.0};
  CHECK_THROWS_AS(integrator.integrate(system, 1.0, y, 0.0, sink), std::invalid_argument);
  system.atol = {1e-12, 0.0};
  CHECK_THROWS_AS(integrator.integrate(system, 0.0, y, 1.0, sink), std::invalid_argument);
  CHECK_THROWS_AS(CvodeIntegrator(IntegratorSettings{.kind = IntegratorKind::kRk4}),
                  std::invalid_argument);
}

// ---- Stiffness ------------------------------------------------------------------

TEST_CASE("BDF integrates a stiff linear system in far fewer steps than Adams") {
  // y1' = -y1, y2' = -1000 (y2 - y1), y(0) = (1, 0): eigenvalues -1 and -1000.
  // y1 = e^-t, y2 = 1000/999 (e^-t - e^-1000t). An explicit-like method (Adams
  // with fixed-point iteration) is held to |h lambda| = O(1), h ~ 1e-3 s, for
  // the whole 10 s, while BDF (A(alpha)-stable, Newton) follows the slow mode
  // with steps of O(0.1 s): a factor > 5 is a property of the methods.
  IntegratorSettings settings;
  settings.rtol = 1e-6;
  settings.output_interval = 1.0;
  long steps[2] = {0, 0};
  for (int m = 0; m < 2; ++m) {
    settings.kind = kCvodeKinds[m];
    CAPTURE(to_string(settings.kind));
    LambdaSystem system;
    system.n = 2;
    system.atol = {1e-10, 1e-10};
    system.f = [](double, std::span<const double> y, std::span<double> ydot) {
      ydot[0] = -y[0];
      ydot[1] = -1000.0 * (y[1] - y[0]);
      return RhsStatus::kOk;
    };
    Recorder sink;
    std::vector<double> y = {1.0, 0.0};
    const RunResult result = CvodeIntegrator(settings).integrate(system, 0.0, y, 10.0, sink);
    REQUIRE(result.success);
    // Both must be right, or the step counts mean nothing. Bound: 100 local
    // tolerances (rtol |y| + atol), the usual global-to-local error ratio.
    REQUIRE(sink.rows.size() == 11);
    for (const auto& row : sink.rows) {
      CAPTURE(row.t);
      const double y1 = std::exp(-row.t);
      const double y2 = 1000.0 / 999.0 * (std::exp(-row.t) - std::exp(-1000.0 * row.t));
      CHECK(std::abs(row.y[0] - y1) < 100.0 * (settings.rtol * y1 + 1e-10));
      CHECK(std::abs(row.y[1] - y2) < 100.0 * (settings.rtol * y2 + 1e-10));
    }
    steps[m] = result.stats.steps;
  }
  INFO("BDF steps " << steps[0] << ", Adams steps " << steps[1]);
  CHECK(steps[0] < steps[1] / 5);
}

}  // namespace
}  // namespace rlvsim
