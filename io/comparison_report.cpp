#include "io/comparison_report.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace rlvsim {

namespace {

/// How a signal is shown in the text and Markdown tables: unit, scale from SI, decimals.
struct Display {
  const char* units;
  double scale;
  int decimals;
};

Display display_of(const std::string& signal) {
  if (signal == "flight_path_angle") return {"deg", 180.0 / std::numbers::pi, 3};
  if (signal == "speed") return {"m/s", 1.0, 2};
  if (signal == "mach") return {"-", 1.0, 4};
  if (signal == "dynamic_pressure") return {"Pa", 1.0, 1};
  if (signal == "time") return {"s", 1.0, 3};
  return {"m", 1.0, 1};  // altitude, downrange, crossrange
}

std::string fixed(double value, int decimals) { return fmt::format("{:.{}f}", value, decimals); }

/// A table of strings, rendered as aligned text or as Markdown.
struct Table {
  std::vector<std::string> headers;
  std::vector<std::vector<std::string>> rows;

  std::string text() const {
    std::vector<std::size_t> width(headers.size());
    for (std::size_t c = 0; c < headers.size(); ++c) {
      width[c] = headers[c].size();
      for (const auto& r : rows) width[c] = std::max(width[c], r[c].size());
    }
    auto line = [&](const std::vector<std::string>& cells) {
      std::string out;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        // first column (a name) left-aligned, numbers right-aligned
        out += c == 0 ? fmt::format("{:<{}}", cells[c], width[c]) : fmt::format("  {:>{}}", cells[c], width[c]);
      }
      return out + "\n";
    };
    std::string out = line(headers);
    for (const auto& r : rows) out += line(r);
    return out;
  }

  std::string markdown() const {
    auto line = [](const std::vector<std::string>& cells) {
      std::string out = "|";
      for (const auto& cell : cells) {
        std::string escaped;  // a '|' inside a cell would end it
        for (const char ch : cell) escaped += ch == '|' ? std::string("\\|") : std::string(1, ch);
        out += " " + escaped + " |";
      }
      return out + "\n";
    };
    std::string out = line(headers) + "|";
    for (std::size_t c = 0; c < headers.size(); ++c) out += "---|";
    out += "\n";
    for (const auto& r : rows) out += line(r);
    return out;
  }
};

Table deviation_table(const PhaseComparison& p) {
  Table t{{"signal", "units", "max |run - ref|", "run - ref at max", "RMS", "at t [s]", "at h [km]", "points"}, {}};
  for (const auto& d : p.deviations) {
    const Display s = display_of(d.signal);
    t.rows.push_back({d.signal, s.units, fixed(d.max_abs * s.scale, s.decimals),
                      fixed(d.value_at_max * s.scale, s.decimals), fixed(d.rms * s.scale, s.decimals),
                      fixed(d.at_time_s, 3), fixed(d.at_altitude_m * 1e-3, 3), std::to_string(d.points)});
  }
  return t;
}

Table event_table(const TrajectoryComparison& c) {
  Table t{{"event", "run t [s]", "reference t [s]", "run - ref [s]"}, {}};
  for (const auto& e : c.events) {
    t.rows.push_back({e.name, fixed(e.run_time_s, 3), fixed(e.reference_time_s, 3), fixed(e.difference_s, 3)});
  }
  return t;
}

Table final_point_table(const FinalPointComparison& f) {
  auto row = [](const char* quantity, double run, double ref, int decimals) {
    return std::vector<std::string>{quantity, fixed(run, decimals), fixed(ref, decimals), fixed(run - ref, decimals)};
  };
  return {{"last row", "run", "reference", "run - ref"},
          {row("time [s]", f.run_time_s, f.reference_time_s, 3),
           row("downrange [m]", f.run_downrange_m, f.reference_downrange_m, 1),
           row("altitude [m]", f.run_altitude_m, f.reference_altitude_m, 1)}};
}

std::string phase_summary(const PhaseComparison& p) {
  std::string s = fmt::format("aligned {}; {} points compared, {} outside the reference's range", p.alignment,
                              p.points_compared, p.points_outside);
  if (p.reference_points_dropped > 0) {
    s += fmt::format("; {} reference points left out of its monotone energy envelope", p.reference_points_dropped);
  }
  return s;
}

std::string event_list(const std::vector<UnmatchedEvent>& events) {
  if (events.empty()) return "none";
  std::string s;
  for (const auto& e : events) s += fmt::format("{}{} ({:.3f} s)", s.empty() ? "" : ", ", e.name, e.time_s);
  return s;
}

/// The whole report; heading(level, title) and table(t) give the two styles.
template <class Heading, class Render>
std::string format_comparison(const TrajectoryComparison& c, Heading heading, Render render) {
  std::string out = heading(1, "Trajectory comparison");
  out += fmt::format("- run: {} (status {})\n- reference: {} (status {})\n\nDeviations are run minus reference.\n",
                     c.run_file, c.run_status, c.reference_file, c.reference_status);
  for (const auto& p : c.phases) {
    out += heading(2, p.phase);
    out += phase_summary(p) + ".\n\n";
    if (!p.deviations.empty()) out += render(deviation_table(p));
  }
  out += heading(2, "event times (first occurrence)");
  out += render(event_table(c));
  out += fmt::format("\n- only in the run: {}\n- only in the reference: {}\n- actuator limit events (not compared): run "
                     "{}, reference {}\n",
                     event_list(c.events_only_in_run), event_list(c.events_only_in_reference), c.run_actuator_events,
                     c.reference_actuator_events);
  out += heading(2, "final point");
  out += render(final_point_table(c.final_point));
  if (!c.notes.empty()) {
    out += heading(2, "notes");
    for (const auto& n : c.notes) out += "- " + n + "\n";
  }
  return out;
}

}  // namespace

std::string format_comparison_text(const TrajectoryComparison& c) {
  return format_comparison(
      c, [](int level, const std::string& title) { return level == 1 ? title + "\n" : "\n" + title + "\n"; },
      [](const Table& t) { return t.text(); });
}

std::string format_comparison_markdown(const TrajectoryComparison& c) {
  return format_comparison(
      c,
      [](int level, const std::string& title) {
        return (level == 1 ? std::string() : std::string("\n")) + std::string(static_cast<std::size_t>(level), '#') +
               " " + title + "\n\n";
      },
      [](const Table& t) { return t.markdown(); });
}

nlohmann::json comparison_to_json(const TrajectoryComparison& c) {
  nlohmann::json j;
  j["run"] = {{"file", c.run_file}, {"status", c.run_status}};
  j["reference"] = {{"file", c.reference_file}, {"status", c.reference_status}};
  j["sign_convention"] = "run minus reference";
  j["phases"] = nlohmann::json::array();
  for (const auto& p : c.phases) {
    nlohmann::json jp = {{"phase", p.phase},
                         {"alignment", p.alignment},
                         {"points_compared", p.points_compared},
                         {"points_outside_reference", p.points_outside},
                         {"reference_points_dropped", p.reference_points_dropped},
                         {"deviations", nlohmann::json::array()}};
    for (const auto& d : p.deviations) {
      jp["deviations"].push_back({{"signal", d.signal},
                                  {"units", d.units},
                                  {"points", d.points},
                                  {"max_abs", d.max_abs},
                                  {"value_at_max", d.value_at_max},
                                  {"rms", d.rms},
                                  {"at_time_s", d.at_time_s},
                                  {"at_altitude_m", d.at_altitude_m}});
    }
    j["phases"].push_back(jp);
  }
  j["events"] = nlohmann::json::array();
  for (const auto& e : c.events) {
    j["events"].push_back({{"name", e.name},
                           {"run_time_s", e.run_time_s},
                           {"reference_time_s", e.reference_time_s},
                           {"difference_s", e.difference_s}});
  }
  auto unmatched = [](const std::vector<UnmatchedEvent>& events) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& e : events) a.push_back({{"name", e.name}, {"time_s", e.time_s}});
    return a;
  };
  j["events_only_in_run"] = unmatched(c.events_only_in_run);
  j["events_only_in_reference"] = unmatched(c.events_only_in_reference);
  j["actuator_events"] = {{"run", c.run_actuator_events}, {"reference", c.reference_actuator_events}};
  const auto& f = c.final_point;
  j["final_point"] = {{"run_time_s", f.run_time_s},
                      {"reference_time_s", f.reference_time_s},
                      {"time_difference_s", f.run_time_s - f.reference_time_s},
                      {"run_downrange_m", f.run_downrange_m},
                      {"reference_downrange_m", f.reference_downrange_m},
                      {"downrange_difference_m", f.run_downrange_m - f.reference_downrange_m},
                      {"run_altitude_m", f.run_altitude_m},
                      {"reference_altitude_m", f.reference_altitude_m},
                      {"altitude_difference_m", f.run_altitude_m - f.reference_altitude_m}};
  j["notes"] = c.notes;
  return j;
}

}  // namespace rlvsim
