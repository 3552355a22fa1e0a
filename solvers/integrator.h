#pragma once
// Integrator interface and settings shared by CVODE (BDF, Adams) and the
// fixed-step RK4 and Euler baselines.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "solvers/ode_system.h"

namespace rlvsim {

enum class IntegratorKind { kBdf, kAdams, kRk4, kEuler };

/// Parses "bdf", "adams", "rk4", "euler"; throws std::invalid_argument otherwise.
IntegratorKind parse_integrator_kind(const std::string& name);
std::string to_string(IntegratorKind kind);

/// The direct solver of BDF's Newton systems (CVODE only; config key /solver/linear_solver).
enum class LinearSolverKind {
  kEigenLu,        ///< "eigen_lu": Eigen's partial-pivoting LU (solvers/eigen_dense_linear_solver.h)
  kSundialsDense,  ///< "sundials_dense": SUNLinSol_Dense
  /// "block_triangular": LU of the diagonal blocks of the Newton matrix's
  /// block triangular form (solvers/block_triangular_linear_solver.h)
  kBlockTriangular,
};
/// Parses "eigen_lu", "sundials_dense", "block_triangular"; throws std::invalid_argument otherwise.
LinearSolverKind parse_linear_solver_kind(const std::string& name);
std::string to_string(LinearSolverKind kind);

/// Settings of one run (config key /solver/...).
struct IntegratorSettings {
  IntegratorKind kind = IntegratorKind::kBdf;
  double rtol = 1e-10;           ///< [-] relative tolerance (CVODE only)
  double max_step = 0.0;         ///< [s] largest step, 0 = unlimited (CVODE only)
  double fixed_step = 1e-3;      ///< [s] step of RK4 / Euler
  /// CVodeSetMaxNumSteps (per CVode call). CVODE runs in CV_ONE_STEP mode here,
  /// so the drivers apply the limit to the number of steps between two
  /// consecutive output rows, as one CV_NORMAL call per output interval would.
  /// More steps fail the run (CV_TOO_MUCH_WORK); this also ends a Zeno run
  /// (events ever closer together, e.g. a ball bouncing to rest).
  long max_steps = 1000000;
  double output_interval = 0.1;  ///< [s] uniform output grid spacing, > 0
  int max_order = 0;             ///< 0 = CVODE default (5 BDF, 12 Adams)
  /// BDF Newton matrix reuse (CVODE only; 0 = CVODE's default): the largest
  /// number of steps between Jacobian evaluations (CVodeSetJacEvalFrequency,
  /// default 51) and between linear solver setups, i.e. refactorisations of
  /// I - gamma J (CVodeSetLSetupFrequency, default 20).
  long jacobian_max_age_steps = 0;
  LinearSolverKind linear_solver = LinearSolverKind::kBlockTriangular;
  long linear_setup_max_age_steps = 0;
  /// BDF: the relative change of gamma = h l_0 (the step's factor in
  /// I - gamma J) beyond which CVODE refactorises (CVodeSetDeltaGammaMaxLSetup;
  /// 0 = CVODE's default, 0.3). Larger keeps an older factorisation over
  /// step-size changes; Newton then converges more slowly.
  double delta_gamma_max_setup = 0.0;
  /// Root location tolerance for fixed-step integrators [s]; CVODE locates
  /// roots to its own precision (about 100 * unit roundoff * (|t| + |h|)).
  double event_time_tolerance = 1e-12;
};

/// Counters of a run, summed over every restart (CVodeReInit resets CVODE's).
struct SolverStats {
  long steps = 0;
  long rhs_evaluations = 0;       ///< including those for finite-difference Jacobians
  long jacobian_evaluations = 0;
  long linear_setups = 0;         ///< factorisations of I - gamma J (BDF)
  long error_test_failures = 0;
  long nonlinear_iterations = 0;
  long nonlinear_convergence_failures = 0;
  long root_evaluations = 0;
  long restarts = 0;              ///< reinitialisations at events and discontinuities
};

/// How a run ended.
struct RunResult {
  bool success = false;
  bool stopped_by_event = false;  ///< an event handler returned kStop
  bool interrupted = false;       ///< the sink's stop_requested() ended the run (success = false)
  double t_end = 0.0;             ///< [s] time reached
  std::string message;            ///< on failure: time, phase, signal and solver flag
  SolverStats stats;
  /// Solver warnings in the order raised (e.g. CVODE's "t + h = t"), which
  /// CVODE would otherwise print to stderr; at most kMaxWarnings are kept.
  std::vector<std::string> warnings;
  static constexpr std::size_t kMaxWarnings = 100;
};

/// Integrates an OdeSystem from (t0, y0) to t_final, feeding an OutputSink.
///
/// Behaviour common to every integrator (CvodeIntegrator, FixedStepIntegrator):
/// - Output: the first row at t0 before stepping, then the OutputGrid rows
///   (dense output between step ends), then a final row at the end time.
/// - Discontinuities: the run stops exactly at every system.discontinuity_times()
///   in (t0, t_final) and restarts there; f(t_d) must be the value after the
///   switch (write the switch as t >= t_d). The list is read at the start and
///   again after every handled event (a handler may schedule a switch).
/// - Events: only enabled events are searched, with their direction filter; an
///   event whose g is exactly zero at a (re)start is not reported there. At a
///   root t_r (the end of the final bracket, where g has changed sign), in this
///   order: grid rows up to t_r; for every event found at t_r, in index order,
///   sink.on_event(name, t_r, y) with the same pre-event state y; then every
///   handler in index order on one working copy of y (a later handler sees the
///   changes of an earlier one); the most severe action wins. kStop: final row
///   at t_r with the handled state, success, stopped_by_event. kFail: final
///   row at t_r with the state before the handlers, success = false, message
///   event_failure_message() (the system left its models' domain). kResetState, or
///   a change of the enabled set: restart at (t_r, handled state). A handler
///   that changes y must return kResetState or kStop; changing y and returning
///   kContinue throws std::runtime_error (the change would otherwise be lost).
/// - Interruption: sink.stop_requested() is polled before every step; when it
///   is true the run ends at the current time t with a final row there,
///   success = false, interrupted = true, message "t = <t> s, phase <phase>:
///   interrupted".
/// - Failure (solver error, fatal or non-finite right-hand side, exception from
///   rhs() or event_functions()): success = false and message
///   "t = <t> s, phase <phase>: <what failed> (<flag>)[: <system.diagnose()>]",
///   naming system.component_name() of the offending derivative or, for CVODE
///   step failures, of the largest weighted local error;
///   rows already emitted stay emitted, y holds the last good state. An
///   exception thrown by handle_event() or by the sink propagates unchanged.
/// - Invalid arguments (y.size() != system.size(), t_final < t0, non-finite
///   times, bad absolute tolerances) throw std::invalid_argument.
class Integrator {
 public:
  virtual ~Integrator() = default;
  /// y0 is taken as the initial state; on return y holds the final state.
  virtual RunResult integrate(OdeSystem& system, double t0, std::vector<double>& y,
                              double t_final, OutputSink& sink) = 0;
};

/// Factory for the kind in settings (validates them first).
std::unique_ptr<Integrator> make_integrator(const IntegratorSettings& settings);

/// Throws std::invalid_argument naming the config key (/solver/rtol, ...,
/// /output/interval_s) of the first setting out of range: rtol > 0,
/// max_step >= 0, fixed_step > 0, max_steps > 0, output_interval > 0,
/// 0 <= max_order <= 5 (BDF) or 12 (Adams), event_time_tolerance > 0, all finite.
void validate(const IntegratorSettings& settings);

/// The most severe of two event actions: kFail > kStop > kResetState > kContinue.
EventAction most_severe(EventAction a, EventAction b);

// ---- Helpers shared by the integrators (the protocol documented on Integrator) ----

/// [s] Round-off slack for comparing times near t: 100 unit roundoffs of
/// max(|a|, |b|), CVODE's FUZZ_FACTOR. Two times closer than this are the same
/// time for stop and restart decisions.
double time_fuzz(double a, double b);

/// Whether the integration at t has reached target (target - t <= time_fuzz).
bool time_reached(double t, double target);

/// Throws std::invalid_argument (naming `who`) unless y.size() == system.size(),
/// every y0 component, t0 and t_final are finite, and t_final >= t0.
void validate_run_arguments(const OdeSystem& system, double t0, const std::vector<double>& y,
                            double t_final, const char* who);

/// system.discontinuity_times() in (t - time_fuzz, t_final - time_fuzz),
/// sorted and de-duplicated; throws std::invalid_argument on a non-finite time.
/// Times within round-off of t are included so that the caller, which has
/// reached them, restarts there.
std::vector<double> upcoming_discontinuities(const OdeSystem& system, double t, double t_final);

/// Indices of the events enabled in the system's current mode, ascending.
std::vector<std::size_t> enabled_events(const OdeSystem& system);

/// The event protocol at a root t (see Integrator): sink.on_event for every
/// event in `fired` (ascending indices) with the state y before any handler,
/// then every handler in that order on y, which holds the handled state on
/// return (for kFail the state before the handlers). Returns the most severe
/// action; throws std::runtime_error if y was changed but every handler
/// returned kContinue.
EventAction dispatch_events(OdeSystem& system, OutputSink& sink,
                            const std::vector<std::size_t>& fired, double t,
                            std::vector<double>& y);

/// The failure message of a run ended by kFail at (t, y_before, the state
/// before the handlers): "t = <t> s, phase <phase>: <event_failure(i)>" for
/// each fired event that gives a reason, else "event <names> ended the run".
std::string event_failure_message(const OdeSystem& system, const std::vector<std::size_t>& fired,
                                  double t, std::span<const double> y_before);

/// The uniform output grid of a run, shared by every integrator.
///
/// Rows are emitted at t_k = t0 + k * interval (computed so, never by
/// accumulation) for every t_k the run passes, plus one final row at the time
/// the run ends (t_final, or the root time of a stop event) unless a row was
/// already emitted at exactly that time. A grid time within
/// kMergeFraction * interval below t_final is not emitted as a grid row: the
/// final row at t_final stands for it, so that rounding in t0 + k * interval
/// (e.g. 3 * 0.3 = 0.8999999999999999 for t_final = 0.9) never yields two rows
/// a few ulp apart.
class OutputGrid {
 public:
  /// Fraction of the output interval below t_final within which a grid time
  /// is merged into the final row [-].
  static constexpr double kMergeFraction = 1e-9;

  /// t0 [s] first row, interval [s] > 0 spacing, t_final [s] >= t0 end of run.
  OutputGrid(double t0, double interval, double t_final);

  /// [s] time of the next grid row not yet emitted.
  double next_time() const { return t0_ + static_cast<double>(k_) * interval_; }

  /// Calls emit(t_k) in increasing order for every grid time t_k <= t not yet
  /// emitted (merged grid times excepted, see the class comment).
  template <class Emit>
  void emit_through(double t, Emit&& emit) {
    for (double t_k = next_time(); t_k <= t && t_k < t_merge_; t_k = next_time()) {
      emit(t_k);
      last_row_time_ = t_k;
      ++k_;
    }
  }

  /// Calls emit(t_end) unless the last emitted row is at exactly t_end.
  template <class Emit>
  void emit_final(double t_end, Emit&& emit) {
    if (last_row_time_ != t_end) {
      emit(t_end);
      last_row_time_ = t_end;
    }
  }

 private:
  double t0_;        ///< [s] time of row 0
  double interval_;  ///< [s] row spacing
  double t_merge_;   ///< [s] grid times at or above this are left to the final row
  std::int64_t k_ = 0;  ///< index of the next grid row
  double last_row_time_ = std::numeric_limits<double>::quiet_NaN();  ///< [s]
};

}  // namespace rlvsim
