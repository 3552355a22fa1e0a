#include "sim/run/signal_selection.h"

#include <algorithm>
#include <set>

#include "io/config_reader.h"

namespace rlvsim {

void SignalSelection::evaluate(const RecordableSystem& system, double t, std::span<const double> y,
                               std::span<double> full_row, std::span<double> row) const {
  if (columns.empty()) {
    system.signal_row(t, y, row);
    return;
  }
  if (kinematic_only) {
    system.kinematic_signal_row(t, y, full_row);
  } else {
    system.signal_row(t, y, full_row);
  }
  for (std::size_t c = 0; c < columns.size(); ++c) row[c] = full_row[columns[c]];
}

SignalSelection select_signals(const RecordableSystem& system, const std::vector<std::string>& names,
                               const std::string& config_path) {
  const std::vector<SignalSpec> specs = system.signal_specs();
  const std::vector<bool> kinematic = system.kinematic_signals();
  SignalSelection out;
  for (const SignalSpec& s : specs) out.full_width += s.columns;
  if (names.empty() || (names.size() == 1 && names[0] == "all")) {
    out.specs = specs;
    out.kinematic_only = std::all_of(kinematic.begin(), kinematic.end(), [](bool k) { return k; });
    return out;
  }
  std::vector<bool> chosen(specs.size(), false);
  if (names.size() == 1 && names[0] == "kinematic") {
    chosen = kinematic;
    if (std::none_of(chosen.begin(), chosen.end(), [](bool k) { return k; })) {
      throw ConfigError(config_path, "\"kinematic\": this system marks no signal kinematic; list the signals by name");
    }
  } else {
    std::set<std::string> seen;
    for (std::size_t k = 0; k < names.size(); ++k) {
      const std::string& name = names[k];
      const std::string path = config_path + "/" + std::to_string(k);
      if (name == "all" || name == "kinematic") {
        throw ConfigError(path, "\"" + name + "\" stands alone (\"signals\": \"" + name + "\"), not in a list of names");
      }
      if (!seen.insert(name).second) throw ConfigError(path, "\"" + name + "\" is listed twice");
      const auto it = std::find_if(specs.begin(), specs.end(), [&](const SignalSpec& s) { return s.name == name; });
      if (it == specs.end()) {
        std::string all;
        for (const SignalSpec& s : specs) all += (all.empty() ? "" : ", ") + s.name;
        throw ConfigError(path, "no signal named \"" + name + "\" (the signals: " + all + ")");
      }
      chosen[static_cast<std::size_t>(it - specs.begin())] = true;
    }
  }
  // "time" is always written: every reader keys on it.
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].name == "time") chosen[i] = true;
  }
  out.kinematic_only = true;
  std::size_t offset = 0;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (chosen[i]) {
      out.specs.push_back(specs[i]);
      for (std::size_t c = 0; c < specs[i].columns; ++c) out.columns.push_back(offset + c);
      out.kinematic_only = out.kinematic_only && kinematic[i];
    }
    offset += specs[i].columns;
  }
  if (out.columns.size() == out.full_width) out.columns.clear();  // all chosen
  return out;
}

}  // namespace rlvsim
