#pragma once
// SignalSelection: which of a system's signals a run writes to /trajectory
// (config /output/signals), and how to evaluate them.
//
//   "all" (default)  every signal of RecordableSystem::signal_specs()
//   "kinematic"      the kinematic signals (RecordableSystem::kinematic_signals():
//                    state, frames, geodetic position, atmosphere, wind, air
//                    data, heat flux, deflections, saturation flags, booster)
//   [names...]       these signals, in the system's row order; "time" is
//                    always written (added first when not listed)
//
// Why: a 100 Hz row of every signal costs a whole model evaluation (the loads,
// guidance, autopilot and allocation), more than the integration's own
// evaluations per unit time (docs/performance.md). The kinematic signals
// need only the environment, so a selection of them is evaluated with
// kinematic_signal_row(), at a fraction of a full row's cost
// (docs/performance.md); every tool of rlvsim
// (report, plot, compare, export) reads only kinematic signals. Values are
// the same numbers whatever the selection: a selected column is bit for bit
// the column of the full row.
//
// Errors name the config path: "/output/signals/3: no signal named "foo"
// (the signals: time, position_eci, ...)".

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "io/signal_spec.h"
#include "sim/core/recordable_system.h"

namespace rlvsim {

struct SignalSelection {
  std::vector<SignalSpec> specs;     ///< the selected signals, in row order
  /// For each column of the selected row, its column in the system's full
  /// row; empty when every signal is selected (the rows are the same).
  std::vector<std::size_t> columns;
  std::size_t full_width = 0;        ///< [values] of the system's full row
  bool kinematic_only = false;       ///< every selected signal is kinematic: kinematic_signal_row() gives them

  std::size_t width() const { return columns.empty() ? full_width : columns.size(); }
  /// Evaluates the selected signals at (t, y) into row (size width()), with
  /// full_row (size full_width) as scratch. Pure.
  void evaluate(const RecordableSystem& system, double t, std::span<const double> y, std::span<double> full_row,
                std::span<double> row) const;
};

/// The selection of `names` (empty or {"all"}: every signal; {"kinematic"}:
/// the kinematic ones; else signal names). config_path names the setting in
/// errors (ConfigError, io/config_reader.h): an unknown name, a name given
/// twice, "kinematic" on a system without kinematic signals.
SignalSelection select_signals(const RecordableSystem& system, const std::vector<std::string>& names,
                               const std::string& config_path = "/output/signals");

}  // namespace rlvsim
