#include "solvers/integrator.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

#include "solvers/cvode_integrator.h"
#include "solvers/fixed_step_integrator.h"

namespace rlvsim {

IntegratorKind parse_integrator_kind(const std::string& name) {
  if (name == "bdf") return IntegratorKind::kBdf;
  if (name == "adams") return IntegratorKind::kAdams;
  if (name == "rk4") return IntegratorKind::kRk4;
  if (name == "euler") return IntegratorKind::kEuler;
  throw std::invalid_argument(fmt::format(
      "/solver/integrator: unknown integrator \"{}\" (expected one of bdf, adams, rk4, euler)", name));
}

LinearSolverKind parse_linear_solver_kind(const std::string& name) {
  if (name == "eigen_lu") return LinearSolverKind::kEigenLu;
  if (name == "sundials_dense") return LinearSolverKind::kSundialsDense;
  if (name == "block_triangular") return LinearSolverKind::kBlockTriangular;
  throw std::invalid_argument("linear solver: expected eigen_lu, sundials_dense or block_triangular, got \"" +
                              name + "\"");
}

std::string to_string(LinearSolverKind kind) {
  switch (kind) {
    case LinearSolverKind::kEigenLu: return "eigen_lu";
    case LinearSolverKind::kSundialsDense: return "sundials_dense";
    case LinearSolverKind::kBlockTriangular: return "block_triangular";
  }
  return "invalid";
}

std::string to_string(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::kBdf: return "bdf";
    case IntegratorKind::kAdams: return "adams";
    case IntegratorKind::kRk4: return "rk4";
    case IntegratorKind::kEuler: return "euler";
  }
  throw std::invalid_argument(
      fmt::format("to_string: invalid IntegratorKind value {}", static_cast<int>(kind)));
}

namespace {

void require(bool ok, const char* key, double value, const char* condition) {
  if (!ok) {
    throw std::invalid_argument(
        fmt::format("{} = {} is out of range: must be {}", key, value, condition));
  }
}

}  // namespace

void validate(const IntegratorSettings& s) {
  require(std::isfinite(s.rtol) && s.rtol > 0.0, "/solver/rtol", s.rtol, "finite and > 0");
  require(std::isfinite(s.max_step) && s.max_step >= 0.0, "/solver/max_step_s", s.max_step,
          "finite and >= 0 (0 = unlimited)");
  require(std::isfinite(s.fixed_step) && s.fixed_step > 0.0, "/solver/fixed_step_s",
          s.fixed_step, "finite and > 0");
  require(s.max_steps > 0, "/solver/max_steps", static_cast<double>(s.max_steps), "> 0");
  require(std::isfinite(s.output_interval) && s.output_interval > 0.0, "/output/interval_s",
          s.output_interval, "finite and > 0");
  const int order_limit = s.kind == IntegratorKind::kAdams ? 12 : 5;
  require(s.max_order >= 0 && s.max_order <= order_limit, "/solver/max_order", s.max_order,
          s.kind == IntegratorKind::kAdams ? "in [0, 12] for adams (0 = default 12)"
                                           : "in [0, 5] for bdf (0 = default 5)");
  require(std::isfinite(s.event_time_tolerance) && s.event_time_tolerance > 0.0,
          "IntegratorSettings::event_time_tolerance", s.event_time_tolerance, "finite and > 0");
}

EventAction most_severe(EventAction a, EventAction b) {
  auto rank = [](EventAction x) {
    switch (x) {
      case EventAction::kContinue: return 0;
      case EventAction::kResetState: return 1;
      case EventAction::kStop: return 2;
      case EventAction::kFail: return 3;
    }
    return 3;  // an invalid value is treated as the safest action
  };
  return rank(a) >= rank(b) ? a : b;
}

double time_fuzz(double a, double b) {
  return 100.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b));
}

bool time_reached(double t, double target) { return target - t <= time_fuzz(t, target); }

void validate_run_arguments(const OdeSystem& system, double t0, const std::vector<double>& y,
                            double t_final, const char* who) {
  if (y.size() != system.size()) {
    throw std::invalid_argument(fmt::format("{}: initial state has {} components, system has {}",
                                            who, y.size(), system.size()));
  }
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (!std::isfinite(y[i])) {
      throw std::invalid_argument(fmt::format("{}: initial state component {} is {}", who, i, y[i]));
    }
  }
  if (!std::isfinite(t0) || !std::isfinite(t_final) || t_final < t0) {
    throw std::invalid_argument(fmt::format(
        "{}: need finite t0 <= t_final (forward integration only), got t0 = {} s, t_final = {} s",
        who, t0, t_final));
  }
}

std::vector<double> upcoming_discontinuities(const OdeSystem& system, double t, double t_final) {
  std::vector<double> times;
  for (double d : system.discontinuity_times()) {
    if (!std::isfinite(d)) {
      throw std::invalid_argument(
          fmt::format("discontinuity_times() of the system returned {} (phase {})", d,
                      system.phase_name()));
    }
    if (d > t - time_fuzz(t, d) && d < t_final - time_fuzz(d, t_final)) times.push_back(d);
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

std::vector<std::size_t> enabled_events(const OdeSystem& system) {
  std::vector<std::size_t> enabled;
  const std::size_t count = system.events().size();
  for (std::size_t i = 0; i < count; ++i) {
    if (system.event_enabled(i)) enabled.push_back(i);
  }
  return enabled;
}

EventAction dispatch_events(OdeSystem& system, OutputSink& sink,
                            const std::vector<std::size_t>& fired, double t,
                            std::vector<double>& y) {
  const std::vector<EventSpec>& specs = system.events();
  for (std::size_t i : fired) sink.on_event(specs.at(i).name, t, y);
  const std::vector<double> y_before = y;
  EventAction action = EventAction::kContinue;
  for (std::size_t i : fired) action = most_severe(action, system.handle_event(i, t, y));
  if (action == EventAction::kFail) {
    y = y_before;  // the run ends in the state where the system left its domain
    return action;
  }
  // Bitwise, so that an unchanged NaN does not count as a change.
  const bool changed = std::memcmp(y.data(), y_before.data(), y.size() * sizeof(double)) != 0;
  if (action == EventAction::kContinue && changed) {
    std::string names;
    for (std::size_t i : fired) names += (names.empty() ? "" : ", ") + specs[i].name;
    throw std::runtime_error(fmt::format(
        "event handler of {} at t = {} s (phase {}) changed the state but returned kContinue; "
        "a handler that changes y must return kResetState",
        names, t, system.phase_name()));
  }
  return action;
}

std::string event_failure_message(const OdeSystem& system, const std::vector<std::size_t>& fired,
                                  double t, std::span<const double> y_before) {
  std::string reasons, names;
  for (std::size_t i : fired) {
    names += (names.empty() ? "" : ", ") + system.events().at(i).name;
    const std::string why = system.event_failure(i, t, y_before);
    if (!why.empty()) reasons += (reasons.empty() ? "" : "; ") + why;
  }
  if (reasons.empty()) reasons = "event " + names + " ended the run";
  return fmt::format("t = {:.10g} s, phase {}: {}", t, system.phase_name(), reasons);
}

OutputGrid::OutputGrid(double t0, double interval, double t_final)
    : t0_(t0), interval_(interval), t_merge_(t_final - kMergeFraction * interval) {
  if (!std::isfinite(t0) || !std::isfinite(t_final) || t_final < t0) {
    throw std::invalid_argument(
        fmt::format("OutputGrid: need finite t0 <= t_final, got t0 = {} s, t_final = {} s", t0,
                    t_final));
  }
  if (!std::isfinite(interval) || interval <= 0.0) {
    throw std::invalid_argument(
        fmt::format("/output/interval_s = {} s must be finite and > 0", interval));
  }
}

std::unique_ptr<Integrator> make_integrator(const IntegratorSettings& settings) {
  validate(settings);
  switch (settings.kind) {
    case IntegratorKind::kBdf:
    case IntegratorKind::kAdams:
      return std::make_unique<CvodeIntegrator>(settings);
    case IntegratorKind::kRk4:
    case IntegratorKind::kEuler:
      return std::make_unique<FixedStepIntegrator>(settings);
  }
  throw std::invalid_argument(fmt::format("make_integrator: invalid IntegratorKind value {}",
                                          static_cast<int>(settings.kind)));
}

}  // namespace rlvsim
