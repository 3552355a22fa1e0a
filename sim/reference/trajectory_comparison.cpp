#include "sim/reference/trajectory_comparison.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>

namespace rlvsim {

namespace {

/// One compared signal of one file: name, units and one value per row.
struct Series {
  std::string name;
  std::string units;
  std::vector<double> values;
};

/// What the comparison reads from one file.
struct Track {
  std::vector<double> time;      ///< [s]
  std::vector<double> altitude;  ///< [m]
  std::vector<double> energy;    ///< [m] specific energy h + v^2 / (2 g0)
  std::vector<Series> series;    ///< compared signals, in the order of kSignals
  std::optional<double> apogee_s;        ///< [s] first "apogee" event
  std::optional<double> aero_handover_s;  ///< [s] first "aero_handover" event after apogee
  std::vector<TrajectoryReader::Event> events;
};

struct SignalSpecOfComparison {
  const char* name;
  const char* units;
  bool required;
};
/// "speed" is derived from velocity_ned; the others are read as they are.
constexpr SignalSpecOfComparison kSignals[] = {
    {"altitude", "m", true},   {"speed", "m/s", true},   {"flight_path_angle", "rad", true},
    {"downrange", "m", true},  {"crossrange", "m", false}, {"mach", "1", false},
    {"dynamic_pressure", "Pa", false},
};
constexpr const char* kRequiredList = "time, altitude, velocity_ned (3 columns), flight_path_angle and downrange";

/// Index in k.series of a compared signal that the track has.
std::size_t index_of(const Track& k, const std::string& name) {
  const auto it = std::find_if(k.series.begin(), k.series.end(), [&](const Series& s) { return s.name == name; });
  return static_cast<std::size_t>(it - k.series.begin());
}
const std::vector<double>& series(const Track& k, const std::string& name) { return k.series[index_of(k, name)].values; }

bool is_actuator_event(const std::string& name) { return name.rfind("actuator_", 0) == 0; }

std::vector<double> read_signal(const TrajectoryReader& r, const std::set<std::string>& names, const std::string& role,
                                const std::string& name, std::size_t columns) {
  if (!names.count(name)) {
    throw ComparisonInputError(fmt::format("{} file '{}' has no signal /trajectory/{} (compare needs {})", role,
                                           r.path(), name, kRequiredList));
  }
  if (r.columns(name) != columns) {
    throw ComparisonInputError(fmt::format("{} file '{}': /trajectory/{} has {} columns, expected {}", role, r.path(),
                                           name, r.columns(name), columns));
  }
  return r.read(name);
}

/// Reads the signals that both files have; `common` lists the optional ones present in both.
Track read_track(const TrajectoryReader& r, const std::string& role, const std::set<std::string>& common) {
  const auto list = r.signal_names();
  const std::set<std::string> names(list.begin(), list.end());
  Track k;
  k.time = read_signal(r, names, role, "time", 1);
  if (k.time.size() < 2) {
    throw ComparisonInputError(fmt::format("{} file '{}' has {} rows; compare needs at least 2", role, r.path(),
                                           k.time.size()));
  }
  if (!std::is_sorted(k.time.begin(), k.time.end())) {
    throw ComparisonInputError(fmt::format("{} file '{}': /trajectory/time decreases somewhere", role, r.path()));
  }
  const std::vector<double> v_ned = read_signal(r, names, role, "velocity_ned", 3);
  std::vector<double> speed(k.time.size());
  for (std::size_t i = 0; i < speed.size(); ++i) {
    speed[i] = std::hypot(v_ned[3 * i], v_ned[3 * i + 1], v_ned[3 * i + 2]);
  }
  for (const auto& s : kSignals) {
    if (!s.required && !common.count(s.name)) continue;
    std::vector<double> values = std::string(s.name) == "speed" ? speed : read_signal(r, names, role, s.name, 1);
    k.series.push_back({s.name, s.units, std::move(values)});
  }
  k.altitude = series(k, "altitude");
  k.energy.resize(k.time.size());
  for (std::size_t i = 0; i < k.time.size(); ++i) {
    k.energy[i] = k.altitude[i] + speed[i] * speed[i] / (2.0 * kComparisonStandardGravity);
  }
  k.events = r.events();
  for (const auto& e : k.events) {
    if (e.name == "apogee" && !k.apogee_s) k.apogee_s = e.time;
    if (e.name == "aero_handover" && k.apogee_s && !k.aero_handover_s && e.time >= *k.apogee_s) {
      k.aero_handover_s = e.time;
    }
  }
  return k;
}

/// Linear interpolation of y(x) at xq, x non-decreasing, x.front() <= xq <=
/// x.back(). Repeated abscissae (a row at an event that is also on the output
/// grid) are stepped over: the segment used always has positive width. At a
/// node the node's value is returned exactly.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  if (xq >= x.back()) return y.back();
  const auto upper = std::upper_bound(x.begin(), x.end(), xq);  // first node > xq
  const std::size_t i = static_cast<std::size_t>(upper - x.begin()) - 1;
  const double w = (xq - x[i]) / (x[i + 1] - x[i]);
  return y[i] + w * (y[i + 1] - y[i]);
}

/// Running max |d|, sum of squares and where, for one signal.
struct DeviationAccumulator {
  SignalDeviation d;
  double sum_squares = 0.0;
  std::size_t n = 0;
  void add(double deviation, double t, double h) {
    if (n == 0 || std::abs(deviation) > d.max_abs) {
      d.max_abs = std::abs(deviation);
      d.value_at_max = deviation;
      d.at_time_s = t;
      d.at_altitude_m = h;
    }
    sum_squares += deviation * deviation;
    ++n;
  }
  SignalDeviation result() const {
    SignalDeviation out = d;
    out.points = n;
    out.rms = n > 0 ? std::sqrt(sum_squares / static_cast<double>(n)) : 0.0;
    return out;
  }
};

/// [m/s] below this speed (on the pad, at lift-off) the direction of v_ned, and
/// so the flight-path angle, is not defined: the files hold 4 to 53 deg there.
constexpr double kMinSpeedForFlightPathAngle = 1.0;

/// The reference's signals (and its time) tabulated against one abscissa, for interpolation.
struct AlignedReference {
  std::vector<double> x;                    ///< abscissa, non-decreasing
  std::vector<std::vector<double>> values;  ///< one per series of the track, then time
};

/// The reference rows `rows`, tabulated against x(row).
template <class Abscissa>
AlignedReference tabulate(const Track& ref, const std::vector<std::size_t>& rows, Abscissa x) {
  AlignedReference a;
  for (const std::size_t i : rows) a.x.push_back(x(i));
  for (std::size_t s = 0; s <= ref.series.size(); ++s) {
    auto& v = a.values.emplace_back();
    for (const std::size_t i : rows) v.push_back(s < ref.series.size() ? ref.series[s].values[i] : ref.time[i]);
  }
  return a;
}

/// Compares RUN rows `rows` with the reference tabulated against the same
/// abscissa (run_x(row) on RUN's side). Time is a compared signal when with_time.
template <class Abscissa>
PhaseComparison compare_phase(const std::string& phase, const std::string& alignment, const Track& run,
                              const std::vector<std::size_t>& rows, Abscissa run_x, const AlignedReference& ref,
                              bool with_time) {
  PhaseComparison p{phase, alignment, 0, 0, 0, {}};
  const std::size_t n_series = run.series.size();
  std::vector<DeviationAccumulator> acc(n_series + (with_time ? 1 : 0));
  for (std::size_t s = 0; s < n_series; ++s) acc[s].d = {run.series[s].name, run.series[s].units};
  if (with_time) acc.back().d = {"time", "s"};
  const std::size_t speed = index_of(run, "speed"), gamma = index_of(run, "flight_path_angle");
  for (const std::size_t i : rows) {
    const double xq = run_x(i);
    if (ref.x.empty() || xq < ref.x.front() || xq > ref.x.back()) {
      ++p.points_outside;
      continue;
    }
    ++p.points_compared;
    const bool gamma_defined = run.series[speed].values[i] >= kMinSpeedForFlightPathAngle &&
                               interpolate(ref.x, ref.values[speed], xq) >= kMinSpeedForFlightPathAngle;
    for (std::size_t s = 0; s < acc.size(); ++s) {
      if (s == gamma && !gamma_defined) continue;
      const double run_value = s < n_series ? run.series[s].values[i] : run.time[i];
      acc[s].add(run_value - interpolate(ref.x, ref.values[s], xq), run.time[i], run.altitude[i]);
    }
  }
  for (const auto& a : acc) {
    if (a.n > 0) p.deviations.push_back(a.result());
  }
  return p;
}

std::vector<std::size_t> rows_where(const std::vector<double>& time, double t_from, double t_to) {
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] >= t_from && time[i] <= t_to) rows.push_back(i);
  }
  return rows;
}

/// First occurrence of each non-actuator event name, in file order; counts the actuator events.
std::vector<const TrajectoryReader::Event*> first_events(const std::vector<TrajectoryReader::Event>& events,
                                                         std::size_t& actuator_events) {
  std::vector<const TrajectoryReader::Event*> out;
  std::set<std::string> seen;
  actuator_events = 0;
  for (const auto& e : events) {
    if (is_actuator_event(e.name)) {
      ++actuator_events;
    } else if (seen.insert(e.name).second) {
      out.push_back(&e);
    }
  }
  return out;
}

void compare_events(const Track& run, const Track& ref, TrajectoryComparison& c) {
  const auto run_events = first_events(run.events, c.run_actuator_events);
  const auto ref_events = first_events(ref.events, c.reference_actuator_events);
  std::map<std::string, double> ref_time;
  for (const auto* e : ref_events) ref_time[e->name] = e->time;
  std::set<std::string> matched;
  for (const auto* e : run_events) {
    const auto it = ref_time.find(e->name);
    if (it == ref_time.end()) {
      c.events_only_in_run.push_back({e->name, e->time});
    } else {
      c.events.push_back({e->name, e->time, it->second, e->time - it->second});
      matched.insert(e->name);
    }
  }
  for (const auto* e : ref_events) {
    if (!matched.count(e->name)) c.events_only_in_reference.push_back({e->name, e->time});
  }
}

}  // namespace

TrajectoryComparison compare_trajectories(const TrajectoryReader& run, const TrajectoryReader& reference) {
  // Optional signals are compared when both files have them as scalars.
  std::set<std::string> common;
  const auto a = run.signal_names(), b = reference.signal_names();
  for (const auto& s : kSignals) {
    if (s.required) continue;
    if (std::find(a.begin(), a.end(), s.name) != a.end() && std::find(b.begin(), b.end(), s.name) != b.end() &&
        run.columns(s.name) == 1 && reference.columns(s.name) == 1) {
      common.insert(s.name);
    }
  }
  const Track r = read_track(run, "run", common);
  const Track f = read_track(reference, "reference", common);

  TrajectoryComparison c;
  c.run_file = run.path();
  c.reference_file = reference.path();
  c.run_status = run.root_attribute_string("status").value_or("unknown");
  c.reference_status = reference.root_attribute_string("status").value_or("unknown");

  // Ascent: by time; the reference's ascent rows only, so the comparison ends at the earlier apogee.
  const double run_apogee = r.apogee_s.value_or(r.time.back());
  const double ref_apogee = f.apogee_s.value_or(f.time.back());
  c.phases.push_back(compare_phase("ascent", "by time", r, rows_where(r.time, r.time.front(), run_apogee),
                                   [&](std::size_t i) { return r.time[i]; },
                                   tabulate(f, rows_where(f.time, f.time.front(), ref_apogee),
                                            [&](std::size_t i) { return f.time[i]; }),
                                   false));
  if (!r.apogee_s) c.notes.push_back("the run has no apogee event: all of it is compared as ascent");
  if (!f.apogee_s) c.notes.push_back("the reference has no apogee event: all of it is compared as ascent");
  if (r.apogee_s && f.apogee_s && *r.apogee_s != *f.apogee_s) {
    c.notes.push_back(fmt::format("ascent compared up to the earlier apogee, t = {:.3f} s (run {:.3f} s, reference "
                                  "{:.3f} s)",
                                  std::min(run_apogee, ref_apogee), run_apogee, ref_apogee));
  }
  if (!r.apogee_s || !f.apogee_s) {
    c.notes.push_back("descent not compared: it needs an apogee event in both files");
  } else {
    const auto ref_descent = rows_where(f.time, ref_apogee, f.time.back());
    // Exo-atmospheric descent: by time since apogee, up to the run's aero handover.
    double glide_start = run_apogee;
    if (r.aero_handover_s) {
      glide_start = *r.aero_handover_s;
      c.phases.push_back(compare_phase(
          "exo-atmospheric descent", "by time since apogee", r, rows_where(r.time, run_apogee, glide_start),
          [&](std::size_t i) { return r.time[i] - run_apogee; },
          tabulate(f, ref_descent, [&](std::size_t i) { return f.time[i] - ref_apogee; }), true));
    } else {
      c.notes.push_back("the run has no aero_handover event after apogee: all its descent is aligned by energy");
    }
    // Aerodynamic descent: by specific energy, on the reference's strictly decreasing envelope.
    std::vector<std::size_t> envelope;
    for (const std::size_t i : ref_descent) {
      if (envelope.empty() || f.energy[i] < f.energy[envelope.back()]) envelope.push_back(i);
    }
    std::reverse(envelope.begin(), envelope.end());  // increasing energy, for interpolate()
    PhaseComparison p = compare_phase(
        "aerodynamic descent", "by specific energy h + v^2/(2 g0)", r, rows_where(r.time, glide_start, r.time.back()),
        [&](std::size_t i) { return r.energy[i]; }, tabulate(f, envelope, [&](std::size_t i) { return f.energy[i]; }),
        true);
    p.reference_points_dropped = ref_descent.size() - envelope.size();
    c.phases.push_back(std::move(p));
  }
  for (const auto& p : c.phases) {
    if (p.points_compared == 0) c.notes.push_back(p.phase + ": no point of the run lies inside the reference's range");
  }

  compare_events(r, f, c);

  // Final point: the last row of each file.
  c.final_point = {r.time.back(),
                   f.time.back(),
                   series(r, "downrange").back(),
                   series(f, "downrange").back(),
                   r.altitude.back(),
                   f.altitude.back()};
  return c;
}

}  // namespace rlvsim
