#include "sim/config/aero_config.h"

#include "io/verified_cache.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace rlvsim {

namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kRadPerDeg = kPi / 180.0;

std::string number_text(double x) {
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

std::string resolve(const std::string& base_directory, const std::string& file) {
  const std::filesystem::path p(file);
  if (p.is_absolute() || base_directory.empty()) return file;
  return (std::filesystem::path(base_directory) / p).lexically_normal().string();
}

std::string column_list(const CsvTable& csv) {
  std::string s;
  for (const std::string& c : csv.columns) s += (s.empty() ? "" : ", ") + c;
  return s;
}

/// Runs `read` and turns any error of the data file into a ConfigError at
/// the JSON path of the key that names the file.
template <typename Result>
Result with_path(const std::string& json_path, const std::function<Result()>& read) {
  try {
    return read();
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw ConfigError(json_path, e.what());
  }
}

/// Angle column `base`_rad, converting `base`_deg if that is what the file has.
std::string angle_column(CsvTable& csv, const std::string& base) {
  const std::string rad = base + "_rad";
  const std::string deg = base + "_deg";
  if (csv.has(rad)) return rad;
  if (csv.has(deg)) {
    csv.scale_column(deg, kRadPerDeg, rad);
    return rad;
  }
  throw std::runtime_error(csv.source + ": no column \"" + deg + "\" or \"" + rad + "\" (columns: " +
                           column_list(csv) + ")");
}

/// Derivative column `base`_per_rad, converting `base`_per_deg if needed.
std::string per_rad_column(CsvTable& csv, const std::string& base) {
  const std::string rad = base + "_per_rad";
  const std::string deg = base + "_per_deg";
  if (csv.has(rad)) return rad;
  if (csv.has(deg)) {
    csv.scale_column(deg, 1.0 / kRadPerDeg, rad);
    return rad;
  }
  throw std::runtime_error(csv.source + ": no column \"" + deg + "\" or \"" + rad + "\" (columns: " +
                           column_list(csv) + ")");
}

std::string table_name(const std::string& value, const std::vector<std::string>& axes, const std::string& file) {
  std::string s = value + "(";
  for (std::size_t i = 0; i < axes.size(); ++i) s += (i ? ", " : "") + axes[i];
  return s + ") from " + file;
}

/// The (mach, alpha[, key]) axes of a winged-body file; key_base "" for none.
std::vector<std::string> wb_axes(CsvTable& csv, const std::string& key_base) {
  std::vector<std::string> axes{"mach", angle_column(csv, "alpha")};
  if (!key_base.empty()) axes.push_back(angle_column(csv, key_base));
  return axes;
}

Table long_table(const CsvTable& csv, const std::vector<std::string>& axes, const std::string& value) {
  return table_from_long_csv(csv, axes, value, table_name(value, axes, csv.source));
}

/// Three tables from one file, each value column optionally a per-degree derivative.
std::array<Table, 3> three_tables(const std::string& path, const std::string& key_base,
                                  const std::array<std::string, 3>& values, bool per_degree) {
  CsvTable csv = read_csv_table(path);
  const std::vector<std::string> axes = wb_axes(csv, key_base);
  std::array<std::string, 3> columns = values;
  if (per_degree) {
    for (std::string& c : columns) c = per_rad_column(csv, c);
  }
  return {long_table(csv, axes, columns[0]), long_table(csv, axes, columns[1]), long_table(csv, axes, columns[2])};
}

LongitudinalTables longitudinal(const std::array<Table, 3>& t) {
  LongitudinalTables out;
  out.CL = t[0];
  out.CD = t[1];
  out.Cm = t[2];
  return out;
}

LateralTables lateral(const std::array<Table, 3>& t) {
  LateralTables out;
  out.CY = t[0];
  out.Cn = t[1];
  out.Cl = t[2];
  return out;
}

/// {scale, offset} of one coefficient (sim/config/aero_config.h).
CoefficientUncertainty coefficient_uncertainty(const ConfigNode& u, const std::string& key) {
  CoefficientUncertainty c;
  if (!u.has(key)) return c;
  const ConfigNode n = u.object(key);
  n.expect_only({"scale", "offset"});
  c.scale = n.in_range("scale", 0.1, 10.0, 1.0);
  c.offset = n.in_range("offset", -1.0, 1.0, 0.0);
  return c;
}

WingedBodyAeroUncertainty winged_body_uncertainty(const ConfigNode& n) {
  WingedBodyAeroUncertainty w;
  if (!n.has("uncertainty")) return w;
  const ConfigNode u = n.object("uncertainty");
  u.expect_only({"CL", "CD", "CS", "Cl", "Cm", "Cn", "description"});
  u.string("description", "");
  w.CL = coefficient_uncertainty(u, "CL");
  w.CD = coefficient_uncertainty(u, "CD");
  w.CS = coefficient_uncertainty(u, "CS");
  w.Cl = coefficient_uncertainty(u, "Cl");
  w.Cm = coefficient_uncertainty(u, "Cm");
  w.Cn = coefficient_uncertainty(u, "Cn");
  return w;
}

AscentAeroUncertainty ascent_uncertainty(const ConfigNode& n) {
  AscentAeroUncertainty a;
  if (!n.has("uncertainty")) return a;
  const ConfigNode u = n.object("uncertainty");
  u.expect_only({"CA", "CN", "CS", "Cm", "Cl", "cp_shift_m", "description"});
  u.string("description", "");
  a.CA = coefficient_uncertainty(u, "CA");
  a.CN = coefficient_uncertainty(u, "CN");
  a.CS = coefficient_uncertainty(u, "CS");
  a.Cm = coefficient_uncertainty(u, "Cm");
  a.Cl = coefficient_uncertainty(u, "Cl");
  a.cp_shift_m = u.in_range("cp_shift_m", -5.0, 5.0, 0.0);
  return a;
}

}  // namespace

namespace {

/// The input of a long table: its columns (axes, then values) and line numbers.
struct LongTableInput {
  std::vector<std::vector<double>> columns;
  std::vector<std::size_t> lines;
};

/// The long tables built so far, by file, columns and name, each with the
/// columns it was built from (io/verified_cache.h). A Monte Carlo campaign
/// parses every run's config again, and building the winged body's 30 grids
/// from their long CSV columns (sorting, locating every row) was about a
/// third of a run's config parsing (callgrind). A table is reused only when
/// its input columns are bitwise those it was built from. At most 8 M input
/// values (64 MB) are kept.
using LongTableCache = VerifiedCache<LongTableInput, Table>;

LongTableCache& long_table_cache() {
  static LongTableCache cache(std::size_t{8} << 20);
  return cache;
}

Table build_table_from_long_csv(const CsvTable& csv, const std::vector<std::string>& axis_columns,
                                const std::string& value_column, const std::string& name);

}  // namespace

Table table_from_long_csv(const CsvTable& csv, const std::vector<std::string>& axis_columns,
                          const std::string& value_column, const std::string& name) {
  const std::size_t D = axis_columns.size();
  if (D < 1 || D > Table::kMaxDimensions) {
    throw std::invalid_argument(csv.source + ": a long table needs 1 to 4 axis columns, got " + std::to_string(D));
  }
  std::vector<const std::vector<double>*> columns;
  std::string key = csv.source + '\n' + std::to_string(csv.header_line) + '\n' + name + '\n' + value_column;
  for (const std::string& c : axis_columns) {
    columns.push_back(&csv.column(c));
    key += '\n' + c;
  }
  columns.push_back(&csv.column(value_column));
  const auto same_input = [&](const LongTableInput& in) {
    if (in.lines != csv.line_numbers || in.columns.size() != columns.size()) return false;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::vector<double>& a = in.columns[c];
      const std::vector<double>& b = *columns[c];
      if (a.size() != b.size() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) != 0) return false;
    }
    return true;
  };
  if (std::optional<Table> cached = long_table_cache().find(key, same_input)) return std::move(*cached);
  Table table = build_table_from_long_csv(csv, axis_columns, value_column, name);
  LongTableInput input{{}, csv.line_numbers};
  std::size_t values = 0;
  for (const auto* c : columns) {
    input.columns.push_back(*c);
    values += c->size();
  }
  long_table_cache().store(key, std::move(input), values, table);
  return table;
}

namespace {

Table build_table_from_long_csv(const CsvTable& csv, const std::vector<std::string>& axis_columns,
                                const std::string& value_column, const std::string& name) {
  const std::size_t D = axis_columns.size();  // 1 to 4 (table_from_long_csv)
  std::vector<const std::vector<double>*> coordinates;
  for (const std::string& c : axis_columns) coordinates.push_back(&csv.column(c));
  const std::vector<double>& values = csv.column(value_column);

  std::vector<std::vector<double>> breakpoints(D);
  std::size_t total = 1;
  for (std::size_t d = 0; d < D; ++d) {
    breakpoints[d] = *coordinates[d];
    std::sort(breakpoints[d].begin(), breakpoints[d].end());
    breakpoints[d].erase(std::unique(breakpoints[d].begin(), breakpoints[d].end()), breakpoints[d].end());
    total *= breakpoints[d].size();
  }
  auto describe = [&](const std::vector<std::size_t>& index) {
    std::string s = "(";
    for (std::size_t d = 0; d < D; ++d) {
      s += (d ? ", " : "") + axis_columns[d] + " " + number_text(breakpoints[d][index[d]]);
    }
    return s + ")";
  };

  std::vector<double> grid(total, std::numeric_limits<double>::quiet_NaN());
  std::vector<std::size_t> line_of(total, 0);
  std::vector<std::size_t> index(D);
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    std::size_t flat = 0;
    for (std::size_t d = 0; d < D; ++d) {
      const std::vector<double>& b = breakpoints[d];
      index[d] = static_cast<std::size_t>(std::lower_bound(b.begin(), b.end(), (*coordinates[d])[r]) - b.begin());
      flat = flat * b.size() + index[d];
    }
    if (line_of[flat] != 0) {
      throw std::runtime_error(csv.source + ":" + std::to_string(csv.line_numbers[r]) + ": grid point " +
                               describe(index) + " repeats line " + std::to_string(line_of[flat]));
    }
    grid[flat] = values[r];
    line_of[flat] = csv.line_numbers[r];
  }
  const std::size_t missing = static_cast<std::size_t>(std::count(line_of.begin(), line_of.end(), 0));
  if (missing > 0) {
    std::size_t flat = static_cast<std::size_t>(std::find(line_of.begin(), line_of.end(), 0) - line_of.begin());
    for (std::size_t d = D; d-- > 0;) {
      index[d] = flat % breakpoints[d].size();
      flat /= breakpoints[d].size();
    }
    throw std::runtime_error(csv.source + ": " + value_column + " is not on a full grid: " +
                             std::to_string(missing) + " of " + std::to_string(total) +
                             " grid points have no row, the first is " + describe(index));
  }
  std::vector<TableAxis> axes;
  for (std::size_t d = 0; d < D; ++d) axes.push_back({axis_columns[d], breakpoints[d], EdgePolicy::kClamp});
  return Table(name, std::move(axes), std::move(grid));
}

}  // namespace

WingedBodyAeroParameters parse_winged_body_aero(const ConfigNode& n, const std::string& base_directory) {
  n.expect_only({"reference_area_m2", "reference_span_m", "reference_chord_m", "mrc_body_m", "elevon_panel_share",
                 "aileron_weight_outer", "aileron_weight_inner", "rudder_share", "min_airspeed_m_s", "tables",
                 "uncertainty"});
  WingedBodyAeroParameters p;
  p.uncertainty = winged_body_uncertainty(n);
  p.reference_area_m2 = n.positive("reference_area_m2", p.reference_area_m2);
  p.reference_span_m = n.positive("reference_span_m", p.reference_span_m);
  p.reference_chord_m = n.positive("reference_chord_m", p.reference_chord_m);
  p.mrc_body_m = n.vector3("mrc_body_m", p.mrc_body_m);
  p.elevon_panel_share = n.in_range("elevon_panel_share", 0.0, 1.0, p.elevon_panel_share);
  if (p.elevon_panel_share == 0.0) {
    throw ConfigError(n.path() + "/elevon_panel_share", "expected a number in (0, 1], got 0");
  }
  p.aileron_weight_outer = n.in_range("aileron_weight_outer", 0.0, 1.0, p.aileron_weight_outer);
  p.aileron_weight_inner = n.in_range("aileron_weight_inner", 0.0, 1.0, p.aileron_weight_inner);
  p.rudder_share = n.in_range("rudder_share", 0.0, 1.0, p.rudder_share);
  if (p.rudder_share == 0.0) throw ConfigError(n.path() + "/rudder_share", "expected a number in (0, 1], got 0");
  p.min_airspeed_m_s = n.positive("min_airspeed_m_s", p.min_airspeed_m_s);

  const ConfigNode t = n.object("tables");
  t.expect_only({"basic", "elevon", "body_flap", "speed_brake", "lateral_basic", "lateral_elevon",
                 "lateral_speed_brake", "aileron", "rudder", "damping_lateral", "pitch_damping"});
  // Every key first (so that a missing one is reported before any file is read).
  std::map<std::string, std::string> files;
  for (const char* key : {"basic", "elevon", "body_flap", "speed_brake", "lateral_basic", "lateral_elevon",
                          "lateral_speed_brake", "aileron", "rudder", "damping_lateral", "pitch_damping"}) {
    files[key] = t.string(key);
    if (files[key].empty()) throw ConfigError(t.path() + "/" + key, "expected a CSV file name or \"none\"");
  }
  // Reads tables/<key> with `read` unless it is "none".
  auto load = [&](const std::string& key, const std::function<void(const std::string&)>& read) {
    const std::string& file = files.at(key);
    if (file == "none") return;
    const std::string path = resolve(base_directory, file);
    with_path<int>(t.path() + "/" + key, [&] {
      read(path);
      return 0;
    });
  };
  load("basic", [&](const std::string& f) { p.basic = longitudinal(three_tables(f, "", {"CL", "CD", "Cm"}, false)); });
  load("elevon", [&](const std::string& f) {
    p.elevon = longitudinal(three_tables(f, "elevon", {"dCL", "dCD", "dCm"}, false));
  });
  load("body_flap", [&](const std::string& f) {
    p.body_flap = longitudinal(three_tables(f, "bodyflap", {"dCL", "dCD", "dCm"}, false));
  });
  load("speed_brake", [&](const std::string& f) {
    p.speed_brake = longitudinal(three_tables(f, "speedbrake", {"dCL", "dCD", "dCm"}, false));
  });
  load("lateral_basic", [&](const std::string& f) {
    p.lateral_basic = lateral(three_tables(f, "beta", {"CY", "Cn", "Cl"}, false));
  });
  load("lateral_elevon", [&](const std::string& f) {
    p.lateral_elevon_per_rad_beta = lateral(three_tables(f, "elevon", {"dCY_beta", "dCn_beta", "dCl_beta"}, true));
  });
  load("lateral_speed_brake", [&](const std::string& f) {
    p.lateral_speed_brake_per_rad_beta =
        lateral(three_tables(f, "speedbrake", {"dCY_beta", "dCn_beta", "dCl_beta"}, true));
  });
  load("aileron", [&](const std::string& f) {
    p.aileron_per_rad = lateral(three_tables(f, "elevon", {"CY_da", "Cn_da", "Cl_da"}, true));
  });
  load("rudder", [&](const std::string& f) {
    p.rudder_per_rad = lateral(three_tables(f, "speedbrake", {"CY_dr", "Cn_dr", "Cl_dr"}, true));
  });
  load("damping_lateral", [&](const std::string& f) {
    const CsvTable csv = read_csv_table(f);
    p.Clp = long_table(csv, {"mach"}, "Clp");
    p.Clr = long_table(csv, {"mach"}, "Clr");
    p.Cnp = long_table(csv, {"mach"}, "Cnp");
    p.Cnr = long_table(csv, {"mach"}, "Cnr");
  });
  load("pitch_damping", [&](const std::string& f) {
    CsvTable csv = read_csv_table(f);
    p.Cmq = long_table(csv, wb_axes(csv, ""), "Cmq");
  });
  // Validate the whole model now, so that a table inconsistent with the model
  // (e.g. a nonzero side force at beta 0) fails at start-up with the path.
  try {
    const WingedBodyAero check(p);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(t.path(), e.what());
  }
  return p;
}

namespace {

AscentAeroParameters read_small_alpha(const std::string& path, AscentAeroParameters p) {
  CsvTable csv = read_csv_table(path);
  const std::vector<std::string> axes{"mach"};
  p.CA = long_table(csv, axes, "CA");
  p.CN_alpha_per_rad = long_table(csv, axes, "CN_alpha_per_rad");
  p.alpha0_rad = long_table(csv, axes, angle_column(csv, "alpha0"));
  p.Cm0 = long_table(csv, axes, "Cm0");
  p.x_cp_normal_m = long_table(csv, axes, "x_cp_normal_m");
  p.CS_beta_per_rad = long_table(csv, axes, "CS_beta_per_rad");
  p.x_cp_side_m = long_table(csv, axes, "x_cp_side_m");
  return p;
}

std::vector<LiftoffNode> read_nodes(const std::string& path) {
  CsvTable csv = read_csv_table(path);
  const std::string angle = angle_column(csv, "alpha_total");
  const std::vector<double>& node = csv.column("node");
  const std::vector<double>& x = csv.column("x_m");
  const std::vector<double>& angles = csv.column(angle);
  const std::vector<double>& sc_n = csv.column("SC_N_m2");
  const std::vector<double>& sc_s = csv.column("SC_S_m2");
  const std::vector<double>& sc_a = csv.column("SC_A_m2");
  const bool has_roll = csv.has("SC_r_m2");
  const std::vector<double> zeros(csv.rows(), 0.0);
  const std::vector<double>& sc_r = has_roll ? csv.column("SC_r_m2") : zeros;

  // Rows of each node, in node order.
  std::map<long, std::vector<std::size_t>> rows_of;
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    if (!(node[r] >= 0.0) || node[r] != std::floor(node[r]) || node[r] > 1e9) {
      throw std::runtime_error(csv.source + ":" + std::to_string(csv.line_numbers[r]) +
                               ": node must be an integer >= 0, got " + number_text(node[r]));
    }
    rows_of[static_cast<long>(node[r])].push_back(r);
  }
  std::vector<LiftoffNode> nodes;
  for (const auto& [id, rows] : rows_of) {
    const std::size_t first = rows.front();
    for (std::size_t r : rows) {
      if (x[r] != x[first]) {
        throw std::runtime_error(csv.source + ":" + std::to_string(csv.line_numbers[r]) + ": node " +
                                 std::to_string(id) + " has x_m " + number_text(x[r]) + " but " +
                                 number_text(x[first]) + " on line " + std::to_string(csv.line_numbers[first]) +
                                 " (one station per node)");
      }
    }
    CsvTable sub;
    sub.source = csv.source + " node " + std::to_string(id);
    sub.header_line = csv.header_line;
    sub.columns = {angle, "SC_N_m2", "SC_S_m2", "SC_A_m2", "SC_r_m2"};
    sub.data.assign(5, {});
    for (std::size_t r : rows) {
      const double row[5] = {angles[r], sc_n[r], sc_s[r], sc_a[r], sc_r[r]};
      for (std::size_t c = 0; c < 5; ++c) sub.data[c].push_back(row[c]);
      sub.line_numbers.push_back(csv.line_numbers[r]);
    }
    LiftoffNode n;
    n.x_body_m = x[first];
    n.SC_N_m2 = long_table(sub, {angle}, "SC_N_m2");
    n.SC_S_m2 = long_table(sub, {angle}, "SC_S_m2");
    n.SC_A_m2 = long_table(sub, {angle}, "SC_A_m2");
    if (has_roll) n.SC_r_m2 = long_table(sub, {angle}, "SC_r_m2");
    nodes.push_back(std::move(n));
  }
  return nodes;
}

}  // namespace

AscentAeroConfig parse_ascent_aero(const ConfigNode& n, const std::string& base_directory) {
  n.expect_only({"reference_area_m2", "reference_length_m", "roll_moment_coefficient", "small_alpha_table",
                 "liftoff", "uncertainty"});
  AscentAeroConfig c;
  AscentAeroParameters& s = c.small_alpha;
  s.uncertainty = ascent_uncertainty(n);
  s.reference_area_m2 = n.positive("reference_area_m2", s.reference_area_m2);
  s.reference_length_m = n.positive("reference_length_m", s.reference_length_m);
  s.roll_moment_coefficient = n.number("roll_moment_coefficient", s.roll_moment_coefficient);
  const std::string small_file = resolve(base_directory, n.string("small_alpha_table"));
  s = with_path<AscentAeroParameters>(n.path() + "/small_alpha_table", [&] { return read_small_alpha(small_file, s); });

  const ConfigNode l = n.object("liftoff");
  l.expect_only({"nodes_table", "switch"});
  LiftoffNodalAeroParameters& lp = c.liftoff;
  lp.reference_length_m = s.reference_length_m;
  lp.reference_area_m2 = s.reference_area_m2;
  lp.uncertainty = s.uncertainty;
  const std::string nodes_file = resolve(base_directory, l.string("nodes_table"));
  lp.nodes = with_path<std::vector<LiftoffNode>>(l.path() + "/nodes_table", [&] { return read_nodes(nodes_file); });
  const ConfigNode sw = l.object("switch");
  sw.expect_only({"height_above_pad_m", "time_since_liftoff_s"});
  if (sw.has("height_above_pad_m") == sw.has("time_since_liftoff_s")) {
    throw ConfigError(sw.path(), "give exactly one of height_above_pad_m, time_since_liftoff_s");
  }
  if (sw.has("height_above_pad_m")) {
    lp.switch_criterion = LiftoffSwitchCriterion::kHeightAbovePad;
    lp.switch_value = sw.positive("height_above_pad_m");
  } else {
    lp.switch_criterion = LiftoffSwitchCriterion::kTimeSinceLiftoff;
    lp.switch_value = sw.positive("time_since_liftoff_s");
  }
  try {
    const AscentAero check_small(c.small_alpha);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(n.path() + "/small_alpha_table", e.what());
  }
  try {
    const LiftoffNodalAero check_liftoff(c.liftoff);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(l.path() + "/nodes_table", e.what());
  }
  return c;
}

}  // namespace rlvsim
