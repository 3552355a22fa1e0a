#pragma once
// RecordableSystem: an OdeSystem that also says what to write. The recorder
// (sim/run/trajectory_recorder.h) and the job runner (sim/run/job.h) work with any
// of them: the NESC 6-DOF system and the WBRV mission.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "io/signal_spec.h"
#include "model/state_layout.h"
#include "solvers/ode_system.h"

namespace rlvsim {

class RecordableSystem : public OdeSystem {
 public:
  /// The named state layout (event rows carry the full state).
  virtual const StateLayout& layout() const = 0;
  /// The signals of one output row, in order.
  virtual std::vector<SignalSpec> signal_specs() const = 0;
  /// Evaluates the signals at (t, y) into row (size = sum of columns). Pure.
  virtual void signal_row(double t, std::span<const double> y, std::span<double> row) const = 0;
  /// Which signals (one flag per signal_specs() entry) are kinematic: they
  /// depend on the state, the discrete mode and the environment alone (no
  /// load, guidance or control law; sim/core/core_signals.h SignalDef), so that
  /// kinematic_signal_row() gives them without evaluating the force models.
  /// Default: none.
  virtual std::vector<bool> kinematic_signals() const { return std::vector<bool>(signal_specs().size(), false); }
  /// signal_row() for the kinematic signals only: their columns bit for bit
  /// those of signal_row(), every other column NaN. Pure. Default: signal_row().
  virtual void kinematic_signal_row(double t, std::span<const double> y, std::span<double> row) const {
    signal_row(t, y, row);
  }
  /// Initial state of the run.
  virtual std::vector<double> initial_state() const = 0;
  /// A copy of this system in its present discrete mode, for evaluating
  /// signal_row() on another thread while this one integrates on
  /// (sim/run/trajectory_recorder.h). It may share this system's immutable models,
  /// so it must not outlive this system. nullptr (the default): rows are then
  /// evaluated on the integrating thread.
  virtual std::unique_ptr<const RecordableSystem> snapshot() const { return nullptr; }

  /// "<block>[k]" (or "<block>" for a scalar block) from the layout, for
  /// the integrators' failure messages.
  std::string component_name(std::size_t i) const override {
    for (const auto& b : layout().blocks()) {
      if (i >= b.offset && i < b.offset + b.size) {
        return b.size == 1 ? b.name : b.name + "[" + std::to_string(i - b.offset) + "]";
      }
    }
    return OdeSystem::component_name(i);
  }
};

}  // namespace rlvsim
