#pragma once
// The contract between an integrator and whatever it integrates.
//
// solvers/ knows only this: a right-hand side f(t, y), event functions
// g_i(t, y) with a direction filter and a handler, and an output sink. It knows
// no flight physics, so the same drivers run a NESC brick, the WBRV mission and
// a unit-test oscillator.
//
// Purity: rhs() and event_functions() are const and must not change anything
// the next call could see. Discrete logic (phase changes, switching) happens
// only in handle_event(), which the integrator calls at a located root and then
// restarts itself (CVodeReInit) if the handler changed the state or the mode.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace rlvsim {

/// Sign change an event reacts to (Orekit's direction filter).
enum class EventDirection { kRising = 1, kFalling = -1, kEither = 0 };

/// What the integrator does after an event handler returns (Orekit's Action).
enum class EventAction {
  kContinue,    ///< record the event, go on; nothing changed
  kResetState,  ///< handler changed y or the discrete mode: restart integrator
  kStop,        ///< record the event and end the run successfully
  /// record the event and end the run as failed: the system has left the
  /// domain where its models hold (e.g. the range of its aerodynamic tables);
  /// the message is OdeSystem::event_failure()
  kFail,
};

/// Static description of one event of the system.
struct EventSpec {
  std::string name;  ///< recorded in /events, e.g. "burnout", "apogee"
  EventDirection direction = EventDirection::kEither;
};

/// Return code of rhs(), following CVODE's contract.
enum class RhsStatus : int {
  kOk = 0,
  kRecoverable = 1,  ///< e.g. a trial state out of a model's domain: retry with a smaller step
  kFatal = -1,       ///< e.g. NaN: end the run
};

/// A hybrid ODE system: continuous f(t, y) plus located events.
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;

  /// Number of continuous states.
  virtual std::size_t size() const = 0;

  /// ydot = f(t, y). Must be a pure function of (t, y) and the current mode.
  virtual RhsStatus rhs(double t, std::span<const double> y, std::span<double> ydot) const = 0;

  /// Absolute tolerance per state component, for CVodeSVtolerances.
  virtual std::vector<double> absolute_tolerances() const = 0;

  /// All events the system can ever raise (fixed list; enable per mode).
  virtual const std::vector<EventSpec>& events() const = 0;

  /// Whether event i is active in the current mode. Only active events are
  /// root-searched; the set may change only inside handle_event().
  virtual bool event_enabled(std::size_t i) const { return true; }

  /// g_i(t, y) for every event (disabled ones too: the integrator ignores them).
  virtual void event_functions(double t, std::span<const double> y, std::span<double> g) const = 0;

  /// Called once at a located root of an enabled event i, with the state at
  /// the root. May change y and the discrete mode (then return kResetState).
  virtual EventAction handle_event(std::size_t i, double t, std::span<double> y) {
    return EventAction::kContinue;
  }

  /// Times at which f is known to be discontinuous (table breakpoints in time,
  /// scheduled switches): the integrator stops exactly there and restarts.
  virtual std::vector<double> discontinuity_times() const { return {}; }

  /// Diagnosis for a failed step: which named state block or signal is at fault
  /// for the state y (e.g. "velocity_eci is NaN"). Empty if nothing is wrong.
  virtual std::string diagnose(double t, std::span<const double> y) const { return {}; }
  /// Why event i, whose handler returned kFail at (t, y), ends the run: the
  /// signal and the limit it crossed, for the failure message (empty: the
  /// event's name is used).
  virtual std::string event_failure(std::size_t i, double t, std::span<const double> y) const {
    (void)i; (void)t; (void)y;
    return {};
  }

  /// Name of the current discrete phase, for messages and progress.
  virtual std::string phase_name() const { return "flight"; }

  /// Name of state component i for failure messages (e.g. "velocity_eci[1]").
  virtual std::string component_name(std::size_t i) const { return "y[" + std::to_string(i) + "]"; }
};

/// Receives the dense output of a run.
class OutputSink {
 public:
  virtual ~OutputSink() = default;
  /// A row of the uniform output grid (and the initial and final rows).
  virtual void on_output(double t, std::span<const double> y) = 0;
  /// An event located at time t, y the state before the handler ran.
  virtual void on_event(const std::string& name, double t, std::span<const double> y) = 0;
  /// Polled by the integrators between steps (e.g. a Ctrl-C flag). true ends
  /// the run at the end of the last step: a final row there, then
  /// RunResult::interrupted. Must be cheap and must not touch the system.
  virtual bool stop_requested() const { return false; }
};

}  // namespace rlvsim
