#pragma once
// Variable-step, variable-order integration of an OdeSystem with SUNDIALS CVODE
// (BDF with Newton iteration, or Adams-Moulton with fixed-point iteration),
// with root-finding for events, stops at known discontinuities and dense output.
//
// Method (Hindmarsh et al., "SUNDIALS: Suite of nonlinear and differential/
// algebraic equation solvers", ACM TOMS 31(3), 2005; CVODE 6.4 user guide):
// - kBdf: backward differentiation formulas of order 1..5, each step's
//   nonlinear system solved by Newton's method with a dense Jacobian formed by
//   finite differences (SUNDenseMatrix + SUNLinSol_Dense). For stiff systems.
// - kAdams: Adams-Moulton of order 1..12 with fixed-point iteration
//   (SUNNonlinSol_FixedPoint, no Anderson acceleration). For non-stiff systems.
// - Local error control per component: |e_i| <= rtol |y_i| + atol_i
//   (CVodeSVtolerances, atol_i = system.absolute_tolerances()).
//
// Driver (the behaviour all integrators share is documented on Integrator):
// - CVODE runs in CV_ONE_STEP mode with a stop time at min(t_final, next
//   discontinuity). After each step the grid rows in (t_prev, t_now] are
//   interpolated with CVodeGetDky (CVODE's Nordsieck polynomial of the current
//   order, as accurate as the step).
// - Events: CVodeRootInit with the enabled events only (CVODE's root indices
//   are mapped back to the system's), CVodeSetRootDirection with their
//   direction filters. CVODE locates a root to about 100 * unit roundoff *
//   (|t| + |h|) in time on its interpolant; after a kContinue CVODE does not
//   report the same root again.
// - Restarts (CVodeReInit + CVodeRootInit) happen only where needed: after a
//   handler returned kResetState or changed the enabled set, and at every
//   discontinuity time. A restart forgets the step history (order 1 again), and
//   resets CVODE's counters, which are therefore added to SolverStats before
//   every restart and at the end.
// - settings.max_steps limits the steps between two output rows (see
//   IntegratorSettings); more gives a CV_TOO_MUCH_WORK failure.
// - CVODE's error and warning messages are captured by an error handler
//   (CVodeSetErrHandlerFn) into RunResult::message / RunResult::warnings
//   instead of stderr.
// - The right-hand side callback maps RhsStatus to CVODE's 0 / +1 / -1; a
//   non-finite derivative or an exception from rhs() counts as fatal (-1),
//   with its text in the failure message. After a fatal return every further
//   call fails too and the run ends at once: SUNDIALS 6.4's fixed-point solver
//   (Adams) takes a -1 for a convergence failure and would otherwise retry
//   with ever smaller steps.
// - kRecoverable makes CVODE retry with a smaller step. If it persists (a
//   domain edge), CVODE creeps towards it until t + h == t and the run ends
//   by max_steps, with CVODE's warning quoted in the message.
//
// Settings used: kind (kBdf or kAdams), rtol, max_step, max_steps,
// output_interval, max_order. Not used: fixed_step, event_time_tolerance.
//
// Each integrate() call builds its own SUNDIALS context and objects, so one
// CvodeIntegrator may run several systems one after the other (it holds only
// the settings), and concurrent calls on different objects are independent.

#include <vector>

#include "solvers/integrator.h"
#include "solvers/ode_system.h"

namespace rlvsim {

class CvodeIntegrator final : public Integrator {
 public:
  /// Throws std::invalid_argument if settings.kind is not kBdf or kAdams or a
  /// setting is out of range (see validate()).
  explicit CvodeIntegrator(const IntegratorSettings& settings);

  RunResult integrate(OdeSystem& system, double t0, std::vector<double>& y, double t_final,
                      OutputSink& sink) override;

  const IntegratorSettings& settings() const { return settings_; }

 private:
  IntegratorSettings settings_;
};

}  // namespace rlvsim
