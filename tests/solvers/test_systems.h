#pragma once
// Test doubles shared by the solver tests (and any test that needs a small
// hybrid ODE): an OdeSystem assembled from lambdas, and an OutputSink that
// records every row and event.

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "solvers/ode_system.h"

namespace rlvsim::test {

/// An OdeSystem assembled from lambdas; counts its calls (test instrumentation
/// only: the counters never influence a result).
class LambdaSystem final : public OdeSystem {
 public:
  using Rhs = std::function<RhsStatus(double, std::span<const double>, std::span<double>)>;
  using EventFunctions = std::function<void(double, std::span<const double>, std::span<double>)>;
  using Handler = std::function<EventAction(std::size_t, double, std::span<double>)>;

  std::size_t n = 0;
  Rhs f;
  std::vector<double> atol;  ///< empty: 1e-12 for every component
  std::vector<EventSpec> specs;
  EventFunctions g = [](double, std::span<const double>, std::span<double>) {};
  Handler handler = [](std::size_t, double, std::span<double>) { return EventAction::kContinue; };
  std::function<bool(std::size_t)> enabled = [](std::size_t) { return true; };
  std::vector<double> discontinuities;
  std::string phase = "flight";
  std::function<std::string(double, std::span<const double>)> diagnosis =
      [](double, std::span<const double>) { return std::string(); };
  std::function<std::string(std::size_t, double, std::span<const double>)> failure =
      [](std::size_t, double, std::span<const double>) { return std::string(); };

  mutable long rhs_calls = 0;
  mutable long g_calls = 0;
  mutable std::vector<double> rhs_times;

  std::size_t size() const override { return n; }
  RhsStatus rhs(double t, std::span<const double> y, std::span<double> ydot) const override {
    ++rhs_calls;
    rhs_times.push_back(t);
    return f(t, y, ydot);
  }
  std::vector<double> absolute_tolerances() const override {
    return atol.empty() ? std::vector<double>(n, 1e-12) : atol;
  }
  const std::vector<EventSpec>& events() const override { return specs; }
  bool event_enabled(std::size_t i) const override { return enabled(i); }
  void event_functions(double t, std::span<const double> y, std::span<double> gv) const override {
    ++g_calls;
    g(t, y, gv);
  }
  EventAction handle_event(std::size_t i, double t, std::span<double> y) override {
    return handler(i, t, y);
  }
  std::vector<double> discontinuity_times() const override { return discontinuities; }
  std::string diagnose(double t, std::span<const double> y) const override {
    return diagnosis(t, y);
  }
  std::string phase_name() const override { return phase; }
  std::string event_failure(std::size_t i, double t, std::span<const double> y) const override {
    return failure(i, t, y);
  }
};

struct Recorder final : OutputSink {
  struct Row {
    double t;
    std::vector<double> y;
  };
  struct Event {
    std::string name;
    double t;
    std::vector<double> y;
  };
  std::vector<Row> rows;
  std::vector<Event> events;
  void on_output(double t, std::span<const double> y) override {
    rows.push_back({t, {y.begin(), y.end()}});
  }
  void on_event(const std::string& name, double t, std::span<const double> y) override {
    events.push_back({name, t, {y.begin(), y.end()}});
  }
};

}  // namespace rlvsim::test
