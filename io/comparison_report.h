#pragma once
// The result of comparing a run with a reference trajectory (`rlvsim compare
// RUN.h5 REFERENCE.h5`) and its three presentations: a plain-text table for a
// terminal, Markdown and JSON. The numbers are computed by
// compare_trajectories() (sim/reference/trajectory_comparison.h), which documents the
// alignment; this file only holds and formats them.
//
// Sign convention: every deviation is RUN minus REFERENCE, at aligned points.
// Units: SI and radians in the structs and in the JSON (each quantity carries
// its "units"); the text and Markdown tables show km, m/s, deg and s.

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rlvsim {

/// Deviation statistics of one signal over one phase.
struct SignalDeviation {
  std::string signal;           ///< signal name in the files, e.g. "altitude"; "speed" is |velocity_ned|
  std::string units;            ///< SI units of the values below, e.g. "m", "rad"
  std::size_t points = 0;       ///< [-] aligned points used (flight-path angle: only where both speeds are >= 1 m/s)
  double max_abs = 0.0;         ///< [units] max |RUN - REFERENCE| over the compared points
  double value_at_max = 0.0;    ///< [units] RUN - REFERENCE (signed) where max_abs occurs
  double rms = 0.0;             ///< [units] root mean square of RUN - REFERENCE
  double at_time_s = 0.0;       ///< [s] RUN's time where max_abs occurs
  double at_altitude_m = 0.0;   ///< [m] RUN's altitude there
};

/// One flight phase compared point by point.
struct PhaseComparison {
  std::string phase;                    ///< "ascent", "exo-atmospheric descent", "aerodynamic descent"
  std::string alignment;                ///< how points are matched, in words
  std::size_t points_compared = 0;      ///< [-] RUN rows matched with the reference
  std::size_t points_outside = 0;       ///< [-] RUN rows of the phase outside the reference's range
  std::size_t reference_points_dropped = 0;  ///< [-] reference rows left out of a monotone alignment variable
  std::vector<SignalDeviation> deviations;
};

/// One event present in both files (first occurrence of its name).
struct EventTimeDifference {
  std::string name;
  double run_time_s = 0.0;        ///< [s]
  double reference_time_s = 0.0;  ///< [s]
  double difference_s = 0.0;      ///< [s] RUN - REFERENCE
};

/// An event present in only one of the two files (first occurrence).
struct UnmatchedEvent {
  std::string name;
  double time_s = 0.0;  ///< [s]
};

/// The last row of each file (touch down for a complete mission).
struct FinalPointComparison {
  double run_time_s = 0.0, reference_time_s = 0.0;            ///< [s]
  double run_downrange_m = 0.0, reference_downrange_m = 0.0;  ///< [m]
  double run_altitude_m = 0.0, reference_altitude_m = 0.0;    ///< [m]
};

struct TrajectoryComparison {
  std::string run_file, reference_file;
  std::string run_status, reference_status;  ///< root attribute "status" ("unknown" if absent)
  std::vector<PhaseComparison> phases;
  std::vector<EventTimeDifference> events;   ///< in RUN's order
  std::vector<UnmatchedEvent> events_only_in_run, events_only_in_reference;
  std::size_t run_actuator_events = 0, reference_actuator_events = 0;  ///< [-] "actuator_*" events, not compared
  FinalPointComparison final_point;
  std::vector<std::string> notes;  ///< what could not be compared, and why
};

/// Plain-text tables for a terminal.
std::string format_comparison_text(const TrajectoryComparison& comparison);
/// Markdown.
std::string format_comparison_markdown(const TrajectoryComparison& comparison);
/// JSON, SI units and radians, every quantity with its units.
nlohmann::json comparison_to_json(const TrajectoryComparison& comparison);

}  // namespace rlvsim
