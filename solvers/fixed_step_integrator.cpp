#include "solvers/fixed_step_integrator.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>

#include <fmt/format.h>

namespace rlvsim {

namespace {

constexpr int kMaxRootIterations = 300;  // far above the ~100 that halving every 3rd pass needs

/// Sign-change test with the direction filter (see the header).
bool crosses(double g_lo, double g_hi, EventDirection direction) {
  const bool rising = g_lo < 0.0 && g_hi >= 0.0;
  const bool falling = g_lo > 0.0 && g_hi <= 0.0;
  switch (direction) {
    case EventDirection::kRising: return rising;
    case EventDirection::kFalling: return falling;
    case EventDirection::kEither: return rising || falling;
  }
  return rising || falling;
}

/// Thrown inside a run when f or g fails; caught by the run loop.
struct StepFailure {
  std::string flag;  ///< e.g. "RHS_FATAL"
  std::string what;  ///< human description
  double t;          ///< [s] time of the failed call
  std::vector<double> y;
};

class FixedStepRun {
 public:
  FixedStepRun(const IntegratorSettings& settings, OdeSystem& system, OutputSink& sink,
               double t0, std::vector<double>& y, double t_final)
      : settings_(settings),
        system_(system),
        sink_(sink),
        t0_(t0),
        y_(y),
        t_final_(t_final),
        n_(system.size()),
        rk4_(settings.kind == IntegratorKind::kRk4),
        h_(settings.fixed_step) {
    for (auto* v : {&y_a_, &f_a_, &y_b_, &f_b_, &k2_, &k3_, &k4_, &stage_, &y_tmp_}) {
      v->assign(n_, 0.0);
    }
    const std::size_t m = system.events().size();
    for (auto* v : {&g_a_, &g_b_, &g_tmp_}) v->assign(m, 0.0);
  }

  RunResult run() {
    try {
      return drive();
    } catch (StepFailure& failure) {
      return fail(failure);
    }
  }

 private:
  // ---- evaluations -------------------------------------------------------

  void rhs(double t, const std::vector<double>& y, std::vector<double>& ydot) {
    ++result_.stats.rhs_evaluations;
    RhsStatus status = RhsStatus::kOk;
    try {
      status = system_.rhs(t, y, ydot);
    } catch (const std::exception& e) {
      throw StepFailure{"RHS_EXCEPTION", fmt::format("exception in right-hand side: {}", e.what()),
                        t, y};
    } catch (...) {
      throw StepFailure{"RHS_EXCEPTION", "unknown exception in right-hand side", t, y};
    }
    if (status == RhsStatus::kRecoverable) {
      throw StepFailure{"RHS_RECOVERABLE",
                        "right-hand side returned kRecoverable, which a fixed-step method cannot "
                        "retry with a smaller step",
                        t, y};
    }
    if (status != RhsStatus::kOk) {
      throw StepFailure{"RHS_FATAL", "right-hand side returned kFatal", t, y};
    }
    for (std::size_t i = 0; i < n_; ++i) {
      if (!std::isfinite(ydot[i])) {
        throw StepFailure{"RHS_NONFINITE",
                          fmt::format("right-hand side returned a non-finite derivative "
                                      "of {} (ydot[{}] = {})",
                                      system_.component_name(i), i, ydot[i]),
                          t, y};
      }
    }
  }

  void events(double t, const std::vector<double>& y, std::vector<double>& g) {
    if (g.empty()) return;
    ++result_.stats.root_evaluations;
    try {
      system_.event_functions(t, y, g);
    } catch (const std::exception& e) {
      throw StepFailure{"G_FAIL", fmt::format("exception in event functions: {}", e.what()), t, y};
    } catch (...) {
      throw StepFailure{"G_FAIL", "unknown exception in event functions", t, y};
    }
    const std::vector<EventSpec>& specs = system_.events();
    for (std::size_t i : enabled_) {
      if (!std::isfinite(g[i])) {
        throw StepFailure{"G_FAIL",
                          fmt::format("event function of \"{}\" is {}", specs[i].name, g[i]), t, y};
      }
    }
  }

  // ---- one step and its dense output --------------------------------------

  /// Steps from (t_a_, y_a_, f_a_) to t_b; fills y_b_ and f_b_. If the step
  /// ends on a discontinuity, its end-point evaluations use the left limit.
  void step(double t_b, bool ends_on_discontinuity) {
    const double h = t_b - t_a_;
    const double t_end_eval =
        ends_on_discontinuity ? std::nextafter(t_b, -std::numeric_limits<double>::infinity())
                              : t_b;
    if (rk4_) {
      const double t_mid = t_a_ + 0.5 * h;
      for (std::size_t i = 0; i < n_; ++i) stage_[i] = y_a_[i] + 0.5 * h * f_a_[i];
      rhs(t_mid, stage_, k2_);
      for (std::size_t i = 0; i < n_; ++i) stage_[i] = y_a_[i] + 0.5 * h * k2_[i];
      rhs(t_mid, stage_, k3_);
      for (std::size_t i = 0; i < n_; ++i) stage_[i] = y_a_[i] + h * k3_[i];
      rhs(t_end_eval, stage_, k4_);
      for (std::size_t i = 0; i < n_; ++i) {
        y_b_[i] = y_a_[i] + h / 6.0 * (f_a_[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
      }
    } else {
      for (std::size_t i = 0; i < n_; ++i) y_b_[i] = y_a_[i] + h * f_a_[i];
    }
    for (std::size_t i = 0; i < n_; ++i) {
      if (!std::isfinite(y_b_[i])) {
        throw StepFailure{"STATE_NONFINITE",
                          fmt::format("state component {} is {} at the end of the step from "
                                      "t = {} s",
                                      i, y_b_[i], t_a_),
                          t_b, y_b_};
      }
    }
    rhs(t_end_eval, y_b_, f_b_);
    t_b_ = t_b;
  }

  /// State at t in [t_a_, t_b_] from the step's interpolant (see the header).
  void interpolate(double t, std::vector<double>& y) const {
    if (t == t_b_) {
      y = y_b_;
      return;
    }
    const double h = t_b_ - t_a_;
    if (!rk4_) {
      for (std::size_t i = 0; i < n_; ++i) y[i] = y_a_[i] + (t - t_a_) * f_a_[i];
      return;
    }
    const double s = (t - t_a_) / h;
    const double s2 = s * s;
    const double s3 = s2 * s;
    const double h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
    const double h10 = s3 - 2.0 * s2 + s;
    const double h01 = -2.0 * s3 + 3.0 * s2;
    const double h11 = s3 - s2;
    for (std::size_t i = 0; i < n_; ++i) {
      y[i] = h00 * y_a_[i] + h10 * h * f_a_[i] + h01 * y_b_[i] + h11 * h * f_b_[i];
    }
  }

  /// Root of event i in (t_a_, t_b_] on the interpolant (Illinois method).
  /// Returns the bracket end on the far side of the sign change.
  double locate_root(std::size_t i) {
    double a = t_a_;
    double b = t_b_;
    double g_lo = g_a_[i];
    double g_hi = g_b_[i];
    const double sign_lo = g_lo > 0.0 ? 1.0 : -1.0;  // g_lo != 0 by the crossing rule
    int kept = 0;  // +1: b kept in the last iteration, -1: a kept
    int slow = 0;  // iterations in a row that did not halve the bracket
    for (int iteration = 0; iteration < kMaxRootIterations; ++iteration) {
      const double width = b - a;
      const double resolution = 4.0 * std::numeric_limits<double>::epsilon() *
                                std::max(std::abs(a), std::abs(b));
      if (width <= std::max(settings_.event_time_tolerance, resolution)) break;
      double c = b - g_hi * width / (g_hi - g_lo);
      if (slow >= 2 || !(c > a && c < b)) {
        c = a + 0.5 * width;
        slow = 0;
      }
      if (!(c > a && c < b)) break;  // the bracket is down to adjacent doubles
      interpolate(c, y_tmp_);
      events(c, y_tmp_, g_tmp_);
      const double g_c = g_tmp_[i];
      if (g_c * sign_lo > 0.0) {  // still on the near side: root in (c, b]
        a = c;
        g_lo = g_c;
        if (kept == +1) g_hi *= 0.5;  // b kept twice in a row: Illinois
        kept = +1;
      } else {  // crossed or zero: root in (a, c]
        b = c;
        g_hi = g_c;
        if (kept == -1) g_lo *= 0.5;
        kept = -1;
      }
      slow = (b - a > 0.5 * width) ? slow + 1 : 0;
    }
    return b;
  }

  // ---- driver ---------------------------------------------------------------

  void emit_row(double t, const std::vector<double>& y) {
    sink_.on_output(t, y);
    steps_since_row_ = 0;
  }

  void emit_grid_through(double t) {
    grid_->emit_through(t, [&](double t_k) {
      interpolate(t_k, y_tmp_);
      emit_row(t_k, y_tmp_);
    });
  }

  /// Starts a new step sequence at (t, y_a_): f at t, and g if asked.
  void start_sequence(double t, bool evaluate_g) {
    t_a_ = t;
    t_sequence_ = t;
    steps_in_sequence_ = 0;
    rhs(t_a_, y_a_, f_a_);
    if (evaluate_g) events(t_a_, y_a_, g_a_);
  }

  RunResult drive() {
    grid_.emplace(t0_, settings_.output_interval, t_final_);
    grid_->emit_through(t0_, [&](double t_k) { emit_row(t_k, y_); });
    enabled_ = enabled_events(system_);
    y_a_ = y_;
    start_sequence(t0_, true);

    std::vector<double> discontinuities = upcoming_discontinuities(system_, t0_, t_final_);
    std::size_t next = 0;
    auto pass_reached = [&](double t) {
      bool passed = false;
      while (next < discontinuities.size() && time_reached(t, discontinuities[next])) {
        ++next;
        passed = true;
      }
      return passed;
    };
    pass_reached(t0_);
    const std::vector<EventSpec>& specs = system_.events();
    std::vector<std::size_t> fired;

    while (!time_reached(t_a_, t_final_)) {
      if (sink_.stop_requested()) {  // end at the last accepted step
        y_ = y_a_;
        grid_->emit_final(t_a_, [&](double t_end) { emit_row(t_end, y_); });
        result_.interrupted = true;
        result_.t_end = t_a_;
        result_.message = fmt::format("t = {:.10g} s, phase {}: interrupted", t_a_, system_.phase_name());
        return std::move(result_);
      }
      const bool target_is_discontinuity = next < discontinuities.size();
      const double t_target = target_is_discontinuity ? discontinuities[next] : t_final_;
      double t_b = t_sequence_ + static_cast<double>(steps_in_sequence_ + 1) * h_;
      bool on_target = false;
      if (t_b >= t_target - FixedStepIntegrator::kStepMergeFraction * h_) {
        t_b = t_target;
        on_target = true;
      }
      step(t_b, on_target && target_is_discontinuity);
      ++result_.stats.steps;
      if (++steps_since_row_ > settings_.max_steps) {
        throw StepFailure{"TOO_MUCH_WORK",
                          fmt::format("more than max_steps = {} steps since the last output row",
                                      settings_.max_steps),
                          t_a_, y_a_};
      }
      events(t_b_, y_b_, g_b_);

      // Earliest root over the enabled events that crossed in this step.
      std::optional<double> t_root;
      for (std::size_t i : enabled_) {
        if (crosses(g_a_[i], g_b_[i], specs[i].direction)) {
          const double t_i = locate_root(i);
          if (!t_root || t_i < *t_root) t_root = t_i;
        }
      }

      if (!t_root) {
        emit_grid_through(t_b_);
        t_a_ = t_b_;
        std::swap(y_a_, y_b_);
        std::swap(f_a_, f_b_);
        std::swap(g_a_, g_b_);
        ++steps_in_sequence_;
        if (pass_reached(t_a_)) {  // at a discontinuity: f from the right-hand side
          ++result_.stats.restarts;
          start_sequence(t_a_, false);
        }
        continue;
      }

      const double t_r = *t_root;
      emit_grid_through(t_r);
      std::vector<double> y_event(n_);
      interpolate(t_r, y_event);
      events(t_r, y_event, g_tmp_);
      fired.clear();
      for (std::size_t i : enabled_) {
        if (crosses(g_a_[i], g_tmp_[i], specs[i].direction)) fired.push_back(i);
      }
      const EventAction action = dispatch_events(system_, sink_, fired, t_r, y_event);
      if (action == EventAction::kFail || action == EventAction::kStop) {
        // kStop: the handled state, success; kFail: the state before the handlers, failure.
        const bool failed = action == EventAction::kFail;
        y_ = y_event;
        grid_->emit_final(t_r, [&](double t_end) { emit_row(t_end, y_); });
        result_.success = !failed;
        result_.stopped_by_event = !failed;
        result_.t_end = t_r;
        if (failed) result_.message = event_failure_message(system_, fired, t_r, y_event);
        return std::move(result_);
      }
      std::vector<std::size_t> enabled = enabled_events(system_);
      bool restart = action == EventAction::kResetState || enabled != enabled_;
      enabled_ = std::move(enabled);
      discontinuities = upcoming_discontinuities(system_, t_r, t_final_);
      next = 0;
      if (pass_reached(t_r)) restart = true;
      if (restart) ++result_.stats.restarts;
      y_a_ = std::move(y_event);
      start_sequence(t_r, true);
    }

    y_ = y_a_;
    grid_->emit_final(t_final_, [&](double t_end) { emit_row(t_end, y_); });
    result_.success = true;
    result_.t_end = t_final_;
    return std::move(result_);
  }

  RunResult fail(const StepFailure& failure) {
    y_ = y_a_;  // the last accepted state
    std::string message =
        fmt::format("t = {:.10g} s, phase {}: {} ({} {})", failure.t, system_.phase_name(),
                    failure.what, to_string(settings_.kind), failure.flag);
    std::string diagnosis;
    try {
      diagnosis = system_.diagnose(failure.t, failure.y);
    } catch (const std::exception& e) {
      diagnosis = fmt::format("diagnose() threw: {}", e.what());
    }
    if (!diagnosis.empty()) message += ": " + diagnosis;
    result_.success = false;
    result_.t_end = t_a_;
    result_.message = std::move(message);
    return std::move(result_);
  }

  const IntegratorSettings& settings_;
  OdeSystem& system_;
  OutputSink& sink_;
  double t0_;               ///< [s]
  std::vector<double>& y_;  ///< the caller's state: y0 in, final state out
  double t_final_;          ///< [s]
  std::size_t n_;
  bool rk4_;
  double h_;                ///< [s] fixed step

  RunResult result_;
  std::optional<OutputGrid> grid_;
  std::vector<std::size_t> enabled_;

  double t_a_ = 0.0;          ///< [s] start of the current step
  double t_b_ = 0.0;          ///< [s] end of the current step
  double t_sequence_ = 0.0;   ///< [s] origin of the current step sequence
  long steps_in_sequence_ = 0;
  long steps_since_row_ = 0;
  std::vector<double> y_a_, f_a_, g_a_;  // state, f and g at t_a_
  std::vector<double> y_b_, f_b_, g_b_;  // state, f and g at t_b_
  std::vector<double> k2_, k3_, k4_, stage_, y_tmp_, g_tmp_;
};

}  // namespace

FixedStepIntegrator::FixedStepIntegrator(const IntegratorSettings& settings)
    : settings_(settings) {
  if (settings.kind != IntegratorKind::kRk4 && settings.kind != IntegratorKind::kEuler) {
    throw std::invalid_argument(fmt::format(
        "FixedStepIntegrator: /solver/integrator = {} is not a fixed-step method (rk4 or euler)",
        to_string(settings.kind)));
  }
  validate(settings);
}

RunResult FixedStepIntegrator::integrate(OdeSystem& system, double t0, std::vector<double>& y,
                                         double t_final, OutputSink& sink) {
  validate_run_arguments(system, t0, y, t_final, "FixedStepIntegrator");
  FixedStepRun run(settings_, system, sink, t0, y, t_final);
  return run.run();
}

}  // namespace rlvsim
