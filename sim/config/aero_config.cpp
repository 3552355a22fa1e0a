#include "sim/config/aero_config.h"

#include "io/verified_cache.h"
#include "sim/config/config_fields.h"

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

const Fields<CoefficientUncertainty> kCoefficientUncertaintyFields{
    "/mission/*_aero/uncertainty/<coefficient>",
    {{"scale", [](auto& n, auto& k, auto& c) { c.scale = n.in_range(k, 0.1, 10.0, 1.0); }},
     {"offset", [](auto& n, auto& k, auto& c) { c.offset = n.in_range(k, -1.0, 1.0, 0.0); }}}};

/// Field `key`: the optional {scale, offset} of one coefficient (sim/config/aero_config.h).
template <class T>
Field<T> coefficient_field(std::string key, CoefficientUncertainty T::*member) {
  return {std::move(key), [member](const ConfigNode& n, const std::string& k, T& target) {
            if (n.has(k)) kCoefficientUncertaintyFields.read(n.object(k), target.*member);
          }};
}

const Fields<WingedBodyAeroUncertainty> kWingedBodyUncertaintyFields{
    "/mission/winged_body_aero/uncertainty",
    {coefficient_field("CL", &WingedBodyAeroUncertainty::CL), coefficient_field("CD", &WingedBodyAeroUncertainty::CD),
     coefficient_field("CS", &WingedBodyAeroUncertainty::CS), coefficient_field("Cl", &WingedBodyAeroUncertainty::Cl),
     coefficient_field("Cm", &WingedBodyAeroUncertainty::Cm), coefficient_field("Cn", &WingedBodyAeroUncertainty::Cn),
     text_field<WingedBodyAeroUncertainty>("description")}};

const Fields<AscentAeroUncertainty> kAscentUncertaintyFields{
    "/mission/stack_aero/uncertainty",
    {coefficient_field("CA", &AscentAeroUncertainty::CA), coefficient_field("CN", &AscentAeroUncertainty::CN),
     coefficient_field("CS", &AscentAeroUncertainty::CS), coefficient_field("Cm", &AscentAeroUncertainty::Cm),
     coefficient_field("Cl", &AscentAeroUncertainty::Cl),
     {"cp_shift_m", [](auto& n, auto& k, auto& a) { a.cp_shift_m = n.in_range(k, -5.0, 5.0, 0.0); }},
     text_field<AscentAeroUncertainty>("description")}};

}  // namespace

namespace {

/// The input of a long table: its columns (axes, then values) and line numbers.
struct LongTableInput {
  std::vector<std::vector<double>> columns;
  std::vector<std::size_t> lines;
};

/// The long tables built so far, by file, columns and name, each with the
/// columns it was built from (io/verified_cache.h). A Monte Carlo campaign
/// parses every run's config again, and building a grid from long CSV
/// columns (sorting, locating every row) costs far more than comparing the
/// columns. A table is reused only when its input columns are bitwise those
/// it was built from. At most 8 M input values (64 MB) are kept.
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

namespace {

/// One file of /mission/winged_body_aero/tables and how its tables are read.
struct WingedBodyTable {
  const char* key;
  void (*read)(const std::string& path, WingedBodyAeroParameters& p);
};

// In reading order; every key is required (a CSV file name, or "none").
const WingedBodyTable kWingedBodyTables[] = {
    {"basic", [](const std::string& f, WingedBodyAeroParameters& p) {
       p.basic = longitudinal(three_tables(f, "", {"CL", "CD", "Cm"}, false));
     }},
    {"elevon", [](const std::string& f, WingedBodyAeroParameters& p) {
       p.elevon = longitudinal(three_tables(f, "elevon", {"dCL", "dCD", "dCm"}, false));
     }},
    {"body_flap", [](const std::string& f, WingedBodyAeroParameters& p) {
       p.body_flap = longitudinal(three_tables(f, "bodyflap", {"dCL", "dCD", "dCm"}, false));
     }},
    {"speed_brake", [](const std::string& f, WingedBodyAeroParameters& p) {
       p.speed_brake = longitudinal(three_tables(f, "speedbrake", {"dCL", "dCD", "dCm"}, false));
     }},
    {"lateral_basic", [](const std::string& f, WingedBodyAeroParameters& p) {
       p.lateral_basic = lateral(three_tables(f, "beta", {"CY", "Cn", "Cl"}, false));
     }},
    {"lateral_elevon", [](const std::string& f, WingedBodyAeroParameters& p) {
       p.lateral_elevon_per_rad_beta = lateral(three_tables(f, "elevon", {"dCY_beta", "dCn_beta", "dCl_beta"}, true));
     }},
    {"lateral_speed_brake", [](const std::string& f, WingedBodyAeroParameters& p) {
       p.lateral_speed_brake_per_rad_beta =
           lateral(three_tables(f, "speedbrake", {"dCY_beta", "dCn_beta", "dCl_beta"}, true));
     }},
    {"aileron", [](const std::string& f, WingedBodyAeroParameters& p) {
       p.aileron_per_rad = lateral(three_tables(f, "elevon", {"CY_da", "Cn_da", "Cl_da"}, true));
     }},
    {"rudder", [](const std::string& f, WingedBodyAeroParameters& p) {
       p.rudder_per_rad = lateral(three_tables(f, "speedbrake", {"CY_dr", "Cn_dr", "Cl_dr"}, true));
     }},
    {"damping_lateral", [](const std::string& f, WingedBodyAeroParameters& p) {
       const CsvTable csv = read_csv_table(f);
       p.Clp = long_table(csv, {"mach"}, "Clp");
       p.Clr = long_table(csv, {"mach"}, "Clr");
       p.Cnp = long_table(csv, {"mach"}, "Cnp");
       p.Cnr = long_table(csv, {"mach"}, "Cnr");
     }},
    {"pitch_damping", [](const std::string& f, WingedBodyAeroParameters& p) {
       CsvTable csv = read_csv_table(f);
       p.Cmq = long_table(csv, wb_axes(csv, ""), "Cmq");
     }},
};

/// The file names of /mission/winged_body_aero/tables, by key.
using TableFiles = std::map<std::string, std::string>;

std::vector<Field<TableFiles>> winged_body_table_fields() {
  std::vector<Field<TableFiles>> fields;
  for (const WingedBodyTable& t : kWingedBodyTables) {
    fields.push_back({t.key, [](const ConfigNode& n, const std::string& k, TableFiles& files) {
                        files[k] = n.string(k);
                        if (files[k].empty()) throw ConfigError(n.path() + "/" + k, "expected a CSV file name or \"none\"");
                      }});
  }
  return fields;
}

const Fields<TableFiles> kWingedBodyTableFields{"/mission/winged_body_aero/tables", winged_body_table_fields()};

/// /mission/winged_body_aero while it is read: the files after every key.
struct WingedBodyReading {
  WingedBodyAeroParameters p;
  TableFiles files;
  std::string tables_path;  ///< JSON path of "tables"
};

/// Field `key`: a share in (0, 1] (0 would remove the surface's authority).
Field<WingedBodyReading> share_field(std::string key, double WingedBodyAeroParameters::*member) {
  return {std::move(key), [member](const ConfigNode& n, const std::string& k, WingedBodyReading& r) {
            r.p.*member = n.in_range(k, 0.0, 1.0, r.p.*member);
            if (r.p.*member == 0.0) throw ConfigError(n.path() + "/" + k, "expected a number in (0, 1], got 0");
          }};
}

const Fields<WingedBodyReading> kWingedBodyFields{
    "/mission/winged_body_aero",
    {{"reference_area_m2", [](auto& n, auto& k, auto& r) { r.p.reference_area_m2 = n.positive(k, r.p.reference_area_m2); }},
     {"reference_span_m", [](auto& n, auto& k, auto& r) { r.p.reference_span_m = n.positive(k, r.p.reference_span_m); }},
     {"reference_chord_m",
      [](auto& n, auto& k, auto& r) { r.p.reference_chord_m = n.positive(k, r.p.reference_chord_m); }},
     {"mrc_body_m", [](auto& n, auto& k, auto& r) { r.p.mrc_body_m = n.vector3(k, r.p.mrc_body_m); }},
     share_field("elevon_panel_share", &WingedBodyAeroParameters::elevon_panel_share),
     {"aileron_weight_outer",
      [](auto& n, auto& k, auto& r) { r.p.aileron_weight_outer = n.in_range(k, 0.0, 1.0, r.p.aileron_weight_outer); }},
     {"aileron_weight_inner",
      [](auto& n, auto& k, auto& r) { r.p.aileron_weight_inner = n.in_range(k, 0.0, 1.0, r.p.aileron_weight_inner); }},
     share_field("rudder_share", &WingedBodyAeroParameters::rudder_share),
     {"min_airspeed_m_s", [](auto& n, auto& k, auto& r) { r.p.min_airspeed_m_s = n.positive(k, r.p.min_airspeed_m_s); }},
     {"tables",
      [](auto& n, auto& k, auto& r) {
        const ConfigNode t = n.object(k);
        r.tables_path = t.path();
        kWingedBodyTableFields.read(t, r.files);
      }},
     {"uncertainty",
      [](auto& n, auto& k, auto& r) {
        if (n.has(k)) kWingedBodyUncertaintyFields.read(n.object(k), r.p.uncertainty);
      }}}};

}  // namespace

WingedBodyAeroParameters parse_winged_body_aero(const ConfigNode& n, const std::string& base_directory) {
  WingedBodyReading r;
  kWingedBodyFields.read(n, r);
  for (const WingedBodyTable& t : kWingedBodyTables) {
    const std::string& file = r.files.at(t.key);
    if (file == "none") continue;
    const std::string path = resolve_data_file(base_directory, file);
    with_path<int>(r.tables_path + "/" + t.key, [&] {
      t.read(path, r.p);
      return 0;
    });
  }
  // Validate the whole model now, so that a table inconsistent with the model
  // (e.g. a nonzero side force at beta 0) fails at start-up with the path.
  try {
    const WingedBodyAero check(r.p);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(r.tables_path, e.what());
  }
  return std::move(r.p);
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

namespace {

/// /mission/stack_aero while it is read: the two files after every key.
struct AscentReading {
  AscentAeroConfig c;
  std::string small_alpha_file, nodes_file;  ///< as written
  std::string liftoff_path;                  ///< JSON path of "liftoff"
};

const Fields<LiftoffNodalAeroParameters> kLiftoffSwitchFields{
    "/mission/stack_aero/liftoff/switch",
    {{"height_above_pad_m",
      [](auto& n, auto& k, auto& lp) {
        if (n.has(k) == n.has("time_since_liftoff_s")) {
          throw ConfigError(n.path(), "give exactly one of height_above_pad_m, time_since_liftoff_s");
        }
        if (!n.has(k)) return;
        lp.switch_criterion = LiftoffSwitchCriterion::kHeightAbovePad;
        lp.switch_value = n.positive(k);
      }},
     {"time_since_liftoff_s",
      [](auto& n, auto& k, auto& lp) {
        if (!n.has(k)) return;
        lp.switch_criterion = LiftoffSwitchCriterion::kTimeSinceLiftoff;
        lp.switch_value = n.positive(k);
      }}}};

const Fields<AscentReading> kLiftoffFields{
    "/mission/stack_aero/liftoff",
    {{"nodes_table", [](auto& n, auto& k, auto& r) { r.nodes_file = n.string(k); }},
     {"switch", [](auto& n, auto& k, auto& r) { kLiftoffSwitchFields.read(n.object(k), r.c.liftoff); }}}};

const Fields<AscentReading> kAscentFields{
    "/mission/stack_aero",
    {{"reference_area_m2",
      [](auto& n, auto& k, auto& r) { r.c.small_alpha.reference_area_m2 = n.positive(k, r.c.small_alpha.reference_area_m2); }},
     {"reference_length_m",
      [](auto& n, auto& k, auto& r) {
        r.c.small_alpha.reference_length_m = n.positive(k, r.c.small_alpha.reference_length_m);
      }},
     {"roll_moment_coefficient",
      [](auto& n, auto& k, auto& r) {
        r.c.small_alpha.roll_moment_coefficient = n.number(k, r.c.small_alpha.roll_moment_coefficient);
      }},
     {"small_alpha_table", [](auto& n, auto& k, auto& r) { r.small_alpha_file = n.string(k); }},
     {"liftoff",
      [](auto& n, auto& k, auto& r) {
        const ConfigNode l = n.object(k);
        r.liftoff_path = l.path();
        kLiftoffFields.read(l, r);
      }},
     {"uncertainty",
      [](auto& n, auto& k, auto& r) {
        if (n.has(k)) kAscentUncertaintyFields.read(n.object(k), r.c.small_alpha.uncertainty);
      }}}};

}  // namespace

AscentAeroConfig parse_ascent_aero(const ConfigNode& n, const std::string& base_directory) {
  AscentReading r;
  kAscentFields.read(n, r);
  AscentAeroConfig& c = r.c;
  AscentAeroParameters& s = c.small_alpha;
  const std::string small_file = resolve_data_file(base_directory, r.small_alpha_file);
  s = with_path<AscentAeroParameters>(n.path() + "/small_alpha_table", [&] { return read_small_alpha(small_file, s); });
  LiftoffNodalAeroParameters& lp = c.liftoff;
  lp.reference_length_m = s.reference_length_m;
  lp.reference_area_m2 = s.reference_area_m2;
  lp.uncertainty = s.uncertainty;
  const std::string nodes_file = resolve_data_file(base_directory, r.nodes_file);
  lp.nodes = with_path<std::vector<LiftoffNode>>(r.liftoff_path + "/nodes_table", [&] { return read_nodes(nodes_file); });
  try {
    const AscentAero check_small(c.small_alpha);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(n.path() + "/small_alpha_table", e.what());
  }
  try {
    const LiftoffNodalAero check_liftoff(c.liftoff);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(r.liftoff_path + "/nodes_table", e.what());
  }
  return c;
}

}  // namespace rlvsim
