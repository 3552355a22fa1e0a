#include "solvers/cvode_integrator.h"
#include "solvers/block_triangular_linear_solver.h"
#include "solvers/eigen_dense_linear_solver.h"
#include "solvers/eigen_dense_matrix_ops.h"
#include "solvers/eigen_serial_vector_ops.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "solvers/sundials_handles.h"

namespace rlvsim {

namespace {

/// CVODE's name of a return flag; CVodeGetReturnFlagName returns malloc'd text.
std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string text = name != nullptr ? name : fmt::format("CVODE flag {}", flag);
  std::free(name);
  return text;
}

std::span<double> as_span(N_Vector v) {
  return {N_VGetArrayPointer(v), static_cast<std::size_t>(N_VGetLength(v))};
}

/// State shared with the C callbacks through CVODE's user data.
struct CallbackData {
  const OdeSystem* system = nullptr;
  std::vector<std::size_t> root_to_event;  ///< CVODE root index -> system event index
  std::vector<double> g_all;               ///< scratch: g of every system event

  // Failure recorded by a callback (fatal RhsStatus, non-finite value, exception).
  std::string callback_failure;  ///< empty if no callback failed
  double failure_t = 0.0;        ///< [s] time of the failed call
  std::vector<double> failure_y; ///< state of the failed call

  std::string last_error;                  ///< CVODE's text of the last error
  std::vector<std::string>* warnings = nullptr;

  void record_failure(std::string what, double t, std::span<const double> y) {
    callback_failure = std::move(what);
    failure_t = t;
    failure_y.assign(y.begin(), y.end());
  }
};

int rhs_callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto& data = *static_cast<CallbackData*>(user_data);
  // Sticky: after a fatal failure every further call fails too, so that no
  // later trial value can look healthy (see drive(): CVODE's fixed-point
  // solver treats a fatal RHS return like a convergence failure and retries).
  if (!data.callback_failure.empty()) return -1;
  const std::span<const double> y_span = as_span(y);
  const std::span<double> ydot_span = as_span(ydot);
  try {
    const RhsStatus status = data.system->rhs(t, y_span, ydot_span);
    if (status == RhsStatus::kRecoverable) return 1;
    if (status != RhsStatus::kOk) {
      std::string what = "right-hand side returned kFatal";
      for (std::size_t i = 0; i < ydot_span.size(); ++i) {
        if (!std::isfinite(ydot_span[i])) {
          what += fmt::format(" (first non-finite derivative: {})", data.system->component_name(i));
          break;
        }
      }
      data.record_failure(std::move(what), t, y_span);
      return -1;
    }
    for (std::size_t i = 0; i < ydot_span.size(); ++i) {
      if (!std::isfinite(ydot_span[i])) {
        data.record_failure(
            fmt::format("right-hand side returned a non-finite derivative of {} (ydot[{}] = {})",
                        data.system->component_name(i), i, ydot_span[i]),
            t, y_span);
        return -1;
      }
    }
    return 0;
  } catch (const std::exception& e) {
    data.record_failure(fmt::format("exception in right-hand side: {}", e.what()), t, y_span);
  } catch (...) {
    data.record_failure("unknown exception in right-hand side", t, y_span);
  }
  return -1;
}

int root_callback(sunrealtype t, N_Vector y, sunrealtype* gout, void* user_data) {
  auto& data = *static_cast<CallbackData*>(user_data);
  const std::span<const double> y_span = as_span(y);
  try {
    data.system->event_functions(t, y_span, data.g_all);
    const std::vector<EventSpec>& specs = data.system->events();
    for (std::size_t j = 0; j < data.root_to_event.size(); ++j) {
      const std::size_t i = data.root_to_event[j];
      if (!std::isfinite(data.g_all[i])) {
        data.record_failure(
            fmt::format("event function of \"{}\" is {}", specs[i].name, data.g_all[i]), t,
            y_span);
        return -1;
      }
      gout[j] = data.g_all[i];
    }
    return 0;
  } catch (const std::exception& e) {
    data.record_failure(fmt::format("exception in event functions: {}", e.what()), t, y_span);
  } catch (...) {
    data.record_failure("unknown exception in event functions", t, y_span);
  }
  return -1;
}

void error_handler(int error_code, const char* module, const char* function, char* msg,
                   void* user_data) noexcept {
  auto& data = *static_cast<CallbackData*>(user_data);
  try {
    const std::string text = msg != nullptr ? msg : "";
    if (error_code == CV_WARNING) {
      if (data.warnings != nullptr && data.warnings->size() < RunResult::kMaxWarnings) {
        data.warnings->push_back(
            fmt::format("{} {}: {}", module != nullptr ? module : "CVODE",
                        function != nullptr ? function : "", text));
      }
    } else {
      data.last_error = text;
    }
  } catch (...) {
    // Out of memory while recording a message: nothing sensible left to do.
  }
}

/// Short description of a flag, used when CVODE raised no message of its own.
std::string describe(int flag) {
  switch (flag) {
    case CV_TOO_MUCH_WORK: return "too many steps";
    case CV_TOO_MUCH_ACC: return "too much accuracy requested";
    case CV_ERR_FAILURE: return "error test failed repeatedly";
    case CV_CONV_FAILURE: return "corrector convergence failed repeatedly";
    case CV_RHSFUNC_FAIL: return "right-hand side failed unrecoverably";
    case CV_REPTD_RHSFUNC_ERR: return "right-hand side failed recoverably too often";
    case CV_UNREC_RHSFUNC_ERR: return "right-hand side failed recoverably and could not recover";
    case CV_FIRST_RHSFUNC_ERR: return "right-hand side failed at the first call";
    case CV_RTFUNC_FAIL: return "event functions failed";
    default: return "solver error";
  }
}

/// One run of CVODE on one system: owns the SUNDIALS objects and the driver loop.
class CvodeRun {
 public:
  CvodeRun(const IntegratorSettings& settings, OdeSystem& system, OutputSink& sink, double t0,
           std::vector<double>& y, double t_final)
      : settings_(settings), system_(system), sink_(sink), t0_(t0), y_(y), t_final_(t_final) {}

  RunResult run() {
    setup();
    return drive();
  }

 private:
  void check_setup(int flag, const char* call) {
    if (flag != CV_SUCCESS) {
      throw std::runtime_error(fmt::format("CVODE setup: {} failed with {}: {}", call,
                                           flag_name(flag), data_.last_error));
    }
  }

  void setup() {
    const std::size_t n = system_.size();
    const std::vector<double> atol = system_.absolute_tolerances();
    if (atol.size() != n) {
      throw std::invalid_argument(
          fmt::format("CvodeIntegrator: absolute_tolerances() has {} components, system has {}",
                      atol.size(), n));
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(atol[i]) || atol[i] <= 0.0) {
        throw std::invalid_argument(fmt::format(
            "CvodeIntegrator: absolute tolerance of state component {} is {}, must be > 0", i,
            atol[i]));
      }
    }
    data_.system = &system_;
    data_.g_all.assign(system_.events().size(), 0.0);
    data_.warnings = &result_.warnings;

    context_ = make_sun_context();
    SUNContext ctx = context_.get();
    y_vec_ = make_serial_vector(n, ctx);
    abstol_ = make_serial_vector(n, ctx);
    work_ = make_serial_vector(n, ctx);
    // Bit for bit SUNDIALS' vector operations, compiled with optimisation; CVODE's
    // internal vectors are clones of y_vec_ and carry them; work_ receives CVodeGetDky.
    for (N_Vector v : {y_vec_.get(), abstol_.get(), work_.get()}) use_eigen_serial_vector_ops(v);
    std::copy(y_.begin(), y_.end(), as_span(y_vec_.get()).begin());
    std::copy(atol.begin(), atol.end(), as_span(abstol_.get()).begin());

    const bool bdf = settings_.kind == IntegratorKind::kBdf;
    if (bdf) {
      matrix_ = make_dense_matrix(n, ctx);
      use_eigen_dense_matrix_ops(matrix_.get());  // bit for bit SUNDIALS' copy and scaleaddi, vectorised
      if (settings_.linear_solver == LinearSolverKind::kEigenLu) {
        SUNLinearSolver ls = make_eigen_dense_linear_solver(static_cast<sunindextype>(n), ctx);
        if (ls == nullptr) throw std::runtime_error("CvodeIntegrator: make_eigen_dense_linear_solver failed");
        linear_solver_.reset(ls);
      } else if (settings_.linear_solver == LinearSolverKind::kBlockTriangular) {
        SUNLinearSolver ls = make_block_triangular_linear_solver(static_cast<sunindextype>(n), ctx);
        if (ls == nullptr) throw std::runtime_error("CvodeIntegrator: make_block_triangular_linear_solver failed");
        linear_solver_.reset(ls);
      } else {
        linear_solver_ = make_dense_linear_solver(y_vec_.get(), matrix_.get(), ctx);
      }
    } else {
      nonlinear_solver_ = make_fixed_point_solver(y_vec_.get(), 0, ctx);
    }
    cvode_ = make_cvode_memory(bdf ? CV_BDF : CV_ADAMS, ctx);
    void* mem = cvode_.get();
    check_setup(CVodeSetErrHandlerFn(mem, error_handler, &data_), "CVodeSetErrHandlerFn");
    check_setup(CVodeInit(mem, rhs_callback, t0_, y_vec_.get()), "CVodeInit");
    check_setup(CVodeSetUserData(mem, &data_), "CVodeSetUserData");
    check_setup(CVodeSVtolerances(mem, settings_.rtol, abstol_.get()), "CVodeSVtolerances");
    check_setup(CVodeSetMaxNumSteps(mem, settings_.max_steps), "CVodeSetMaxNumSteps");
    if (settings_.max_step > 0.0) {
      check_setup(CVodeSetMaxStep(mem, settings_.max_step), "CVodeSetMaxStep");
    }
    if (settings_.max_order > 0) {
      check_setup(CVodeSetMaxOrd(mem, settings_.max_order), "CVodeSetMaxOrd");
    }
    if (bdf) {
      check_setup(CVodeSetLinearSolver(mem, linear_solver_.get(), matrix_.get()),
                  "CVodeSetLinearSolver");
      if (settings_.jacobian_max_age_steps > 0) {
        check_setup(CVodeSetJacEvalFrequency(mem, settings_.jacobian_max_age_steps), "CVodeSetJacEvalFrequency");
      }
      if (settings_.delta_gamma_max_setup > 0.0) {
        check_setup(CVodeSetDeltaGammaMaxLSetup(mem, settings_.delta_gamma_max_setup), "CVodeSetDeltaGammaMaxLSetup");
      }
      if (settings_.linear_setup_max_age_steps > 0) {
        check_setup(CVodeSetLSetupFrequency(mem, settings_.linear_setup_max_age_steps), "CVodeSetLSetupFrequency");
      }
    } else {
      check_setup(CVodeSetNonlinearSolver(mem, nonlinear_solver_.get()),
                  "CVodeSetNonlinearSolver");
    }
    data_.root_to_event = enabled_events(system_);
    init_roots();
  }

  /// Registers the enabled events with CVODE. Root memory is freed first, so
  /// that CVODE's per-root state (which roots it treats as inactive because g
  /// was exactly zero at a start) never carries over to a different event set.
  void init_roots() {
    void* mem = cvode_.get();
    check_setup(CVodeRootInit(mem, 0, nullptr), "CVodeRootInit");
    const auto count = static_cast<int>(data_.root_to_event.size());
    if (count == 0) return;
    check_setup(CVodeRootInit(mem, count, root_callback), "CVodeRootInit");
    std::vector<int> directions;
    const std::vector<EventSpec>& specs = system_.events();
    for (std::size_t i : data_.root_to_event) {
      directions.push_back(static_cast<int>(specs[i].direction));
    }
    check_setup(CVodeSetRootDirection(mem, directions.data()), "CVodeSetRootDirection");
  }

  /// Adds CVODE's counters since the last (re)initialisation to the run's stats.
  void add_counters() {
    void* mem = cvode_.get();
    long value = 0;
    SolverStats& s = result_.stats;
    if (CVodeGetNumSteps(mem, &value) == CV_SUCCESS) s.steps += value;
    if (CVodeGetNumRhsEvals(mem, &value) == CV_SUCCESS) s.rhs_evaluations += value;
    if (CVodeGetNumErrTestFails(mem, &value) == CV_SUCCESS) s.error_test_failures += value;
    if (CVodeGetNumNonlinSolvIters(mem, &value) == CV_SUCCESS) s.nonlinear_iterations += value;
    if (CVodeGetNumNonlinSolvConvFails(mem, &value) == CV_SUCCESS) {
      s.nonlinear_convergence_failures += value;
    }
    if (CVodeGetNumGEvals(mem, &value) == CV_SUCCESS) s.root_evaluations += value;
    if (settings_.kind == IntegratorKind::kBdf) {
      // Finite-difference Jacobian columns cost one f evaluation each.
      if (CVodeGetNumLinRhsEvals(mem, &value) == CV_SUCCESS) s.rhs_evaluations += value;
      if (CVodeGetNumJacEvals(mem, &value) == CV_SUCCESS) s.jacobian_evaluations += value;
      if (CVodeGetNumLinSolvSetups(mem, &value) == CV_SUCCESS) s.linear_setups += value;
    }
  }

  void restart(double t) {
    add_counters();
    init_roots();
    check_setup(CVodeReInit(cvode_.get(), t, y_vec_.get()), "CVodeReInit");
    ++result_.stats.restarts;
  }

  long steps_taken() {
    long steps = 0;
    CVodeGetNumSteps(cvode_.get(), &steps);
    return steps;
  }

  void emit_row(double t, std::span<const double> y) {
    sink_.on_output(t, y);
    steps_since_row_ = 0;
    warnings_at_last_row_ = result_.warnings.size();
  }

  /// Grid rows up to t_now, interpolated in the last step (CVodeGetDky, k = 0).
  void emit_grid_through(double t_now) {
    grid_->emit_through(t_now, [&](double t_k) {
      if (t_k == t_now) {
        emit_row(t_k, as_span(y_vec_.get()));
        return;
      }
      const int flag = CVodeGetDky(cvode_.get(), t_k, 0, work_.get());
      if (flag != CV_SUCCESS) {
        throw std::logic_error(fmt::format(
            "CvodeIntegrator: CVodeGetDky at grid time {} s failed with {} ({}); the grid row "
            "lies outside the last step",
            t_k, flag_name(flag), data_.last_error));
      }
      emit_row(t_k, as_span(work_.get()));
    });
  }

  RunResult fail(int flag, double t_ret, const std::string& what) {
    add_counters();
    const std::span<const double> y_last = as_span(y_vec_.get());
    std::copy(y_last.begin(), y_last.end(), y_.begin());
    const bool callback_failed = !data_.callback_failure.empty();
    const double t_fail = callback_failed ? data_.failure_t : t_ret;
    std::string message = fmt::format("t = {:.10g} s, phase {}: {} ({})", t_fail,
                                      system_.phase_name(), what, flag_name(flag));
    if (callback_failed) message += "; " + data_.callback_failure;
    if (!callback_failed) message += worst_component();
    if (result_.warnings.size() > warnings_at_last_row_) {
      // The first warning since the last row tells how the trouble began.
      const std::size_t count = result_.warnings.size() - warnings_at_last_row_;
      message += fmt::format("; solver warning ({} since the last output row): {}", count,
                             result_.warnings[warnings_at_last_row_]);
    }
    std::string diagnosis;
    try {
      diagnosis = callback_failed ? system_.diagnose(t_fail, data_.failure_y)
                                  : system_.diagnose(t_fail, y_last);
    } catch (const std::exception& e) {
      diagnosis = fmt::format("diagnose() threw: {}", e.what());
    }
    if (!diagnosis.empty()) message += ": " + diagnosis;
    result_.success = false;
    result_.t_end = t_ret;
    result_.message = std::move(message);
    return std::move(result_);
  }

  /// "; largest weighted local error in <component>": the state component
  /// that limits the step (CVODE guide: CVodeGetErrWeights x CVodeGetEstLocalErrors
  /// after a failure). Empty if CVODE cannot say.
  std::string worst_component() {
    void* mem = cvode_.get();
    const std::size_t n = system_.size();
    NVectorHandle local_error = make_serial_vector(n, context_.get());
    if (CVodeGetErrWeights(mem, work_.get()) != CV_SUCCESS ||
        CVodeGetEstLocalErrors(mem, local_error.get()) != CV_SUCCESS) {
      return {};
    }
    const std::span<const double> w = as_span(work_.get());
    const std::span<const double> e = as_span(local_error.get());
    std::size_t worst = n;
    double largest = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double weighted = std::abs(w[i] * e[i]);
      if (std::isfinite(weighted) && weighted > largest) {
        largest = weighted;
        worst = i;
      }
    }
    if (worst == n) return {};
    return fmt::format("; largest weighted local error in state {} ({:.3g})",
                       system_.component_name(worst), largest);
  }

  /// The sink asked to stop: final row at t, the state there in y_.
  RunResult interrupt(double t) {
    const std::span<const double> y_now = as_span(y_vec_.get());
    std::copy(y_now.begin(), y_now.end(), y_.begin());
    grid_->emit_final(t, [&](double t_end) { emit_row(t_end, y_); });
    add_counters();
    result_.success = false;
    result_.interrupted = true;
    result_.t_end = t;
    result_.message = fmt::format("t = {:.10g} s, phase {}: interrupted", t, system_.phase_name());
    return std::move(result_);
  }

  RunResult drive() {
    void* mem = cvode_.get();
    grid_.emplace(t0_, settings_.output_interval, t_final_);
    grid_->emit_through(t0_, [&](double t_k) { emit_row(t_k, y_); });

    double t = t0_;
    std::vector<double> discontinuities = upcoming_discontinuities(system_, t, t_final_);
    std::size_t next = 0;
    auto pass_reached = [&] {
      bool passed = false;
      while (next < discontinuities.size() && time_reached(t, discontinuities[next])) {
        ++next;
        passed = true;
      }
      return passed;
    };
    pass_reached();  // a discontinuity within round-off of t0 needs no restart
    std::vector<int> roots_found;
    std::vector<double> y_event;

    while (!time_reached(t, t_final_)) {
      if (sink_.stop_requested()) return interrupt(t);
      const double t_stop = next < discontinuities.size() ? discontinuities[next] : t_final_;
      check_setup(CVodeSetStopTime(mem, t_stop), "CVodeSetStopTime");
      const long steps_before = steps_taken();
      data_.last_error.clear();
      double t_ret = t;
      const int flag = CVode(mem, t_stop, y_vec_.get(), &t_ret, CV_ONE_STEP);
      steps_since_row_ += steps_taken() - steps_before;
      if (flag < 0) {
        return fail(flag, t_ret, data_.last_error.empty() ? describe(flag) : data_.last_error);
      }
      if (!data_.callback_failure.empty()) {
        // SUNDIALS 6.4's Adams + SUNNonlinSol_FixedPoint takes a -1 from the
        // right-hand side for a convergence failure, shrinks the step and
        // returns success: end the run here, as BDF/Newton would.
        return fail(CV_RHSFUNC_FAIL, t_ret, describe(CV_RHSFUNC_FAIL));
      }
      emit_grid_through(t_ret);
      t = t_ret;
      if (steps_since_row_ > settings_.max_steps) {
        return fail(CV_TOO_MUCH_WORK, t,
                    fmt::format("more than max_steps = {} steps since the last output row",
                                settings_.max_steps));
      }

      bool need_restart = false;
      if (flag == CV_ROOT_RETURN) {
        roots_found.assign(data_.root_to_event.size(), 0);
        check_setup(CVodeGetRootInfo(mem, roots_found.data()), "CVodeGetRootInfo");
        std::vector<std::size_t> fired;
        for (std::size_t j = 0; j < roots_found.size(); ++j) {
          if (roots_found[j] != 0) fired.push_back(data_.root_to_event[j]);
        }
        const std::span<const double> y_root = as_span(y_vec_.get());
        y_event.assign(y_root.begin(), y_root.end());
        const EventAction action = dispatch_events(system_, sink_, fired, t, y_event);
        if (action == EventAction::kFail || action == EventAction::kStop) {
          // kStop: the handled state, success; kFail: the state before the handlers, failure.
          const bool failed = action == EventAction::kFail;
          std::copy(y_event.begin(), y_event.end(), y_.begin());
          grid_->emit_final(t, [&](double t_end) { emit_row(t_end, y_); });
          add_counters();
          result_.success = !failed;
          result_.stopped_by_event = !failed;
          result_.t_end = t;
          if (failed) result_.message = event_failure_message(system_, fired, t, y_event);
          return std::move(result_);
        }
        std::vector<std::size_t> enabled = enabled_events(system_);
        need_restart = action == EventAction::kResetState || enabled != data_.root_to_event;
        data_.root_to_event = std::move(enabled);
        std::copy(y_event.begin(), y_event.end(), as_span(y_vec_.get()).begin());
        discontinuities = upcoming_discontinuities(system_, t, t_final_);
        next = 0;
        // A handler may have scheduled a switch inside the step CVODE has
        // already taken past the root: only a restart can stop there.
        sunrealtype t_internal = t;
        CVodeGetCurrentTime(mem, &t_internal);
        if (next < discontinuities.size() && discontinuities[next] < t_internal) {
          need_restart = true;
        }
      }
      // At a discontinuity (stop time reached, or an event within round-off of one).
      if (pass_reached()) need_restart = true;
      if (need_restart && !time_reached(t, t_final_)) restart(t);
    }

    const std::span<const double> y_final = as_span(y_vec_.get());
    std::copy(y_final.begin(), y_final.end(), y_.begin());
    grid_->emit_final(t_final_, [&](double t_end) { emit_row(t_end, y_); });
    add_counters();
    result_.success = true;
    result_.t_end = t_final_;
    return std::move(result_);
  }

  const IntegratorSettings& settings_;
  OdeSystem& system_;
  OutputSink& sink_;
  double t0_;              ///< [s]
  std::vector<double>& y_;  ///< the caller's state: y0 in, final state out
  double t_final_;         ///< [s]

  RunResult result_;
  CallbackData data_;
  std::optional<OutputGrid> grid_;
  long steps_since_row_ = 0;
  std::size_t warnings_at_last_row_ = 0;  ///< warnings raised before the last output row

  // Declaration order = reverse destruction order (see sundials_handles.h).
  SunContextHandle context_;
  NVectorHandle y_vec_;
  NVectorHandle abstol_;
  NVectorHandle work_;
  SunMatrixHandle matrix_;
  SunLinearSolverHandle linear_solver_;
  SunNonlinearSolverHandle nonlinear_solver_;
  CvodeMemoryHandle cvode_;
};

}  // namespace

CvodeIntegrator::CvodeIntegrator(const IntegratorSettings& settings) : settings_(settings) {
  if (settings.kind != IntegratorKind::kBdf && settings.kind != IntegratorKind::kAdams) {
    throw std::invalid_argument(fmt::format(
        "CvodeIntegrator: /solver/integrator = {} is not a CVODE method (bdf or adams)",
        to_string(settings.kind)));
  }
  validate(settings);
}

RunResult CvodeIntegrator::integrate(OdeSystem& system, double t0, std::vector<double>& y,
                                     double t_final, OutputSink& sink) {
  validate_run_arguments(system, t0, y, t_final, "CvodeIntegrator");
  CvodeRun run(settings_, system, sink, t0, y, t_final);
  return run.run();
}

}  // namespace rlvsim
