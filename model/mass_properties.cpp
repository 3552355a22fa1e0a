#include "model/mass_properties.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <span>
#include <stdexcept>
#include <utility>

#include <Eigen/Eigenvalues>

#include "model/table_source.h"

namespace rlvsim {
namespace {

std::string where(const MassPropertiesTable& t, std::size_t row) {
  return table_row_location(t.source, t.line_numbers, row);
}

/// The columns in the order of MassProperties' quantities (after the key).
struct NamedColumn {
  const char* name;
  const std::vector<double>* values;
};

std::array<NamedColumn, 11> columns_of(const MassPropertiesTable& t) {
  return {{{"time_s", &t.time_s},
           {"mass_kg", &t.mass_kg},
           {"x_cg_m", &t.x_cg_m},
           {"y_cg_m", &t.y_cg_m},
           {"z_cg_m", &t.z_cg_m},
           {"Ixx_kg_m2", &t.Ixx_kg_m2},
           {"Iyy_kg_m2", &t.Iyy_kg_m2},
           {"Izz_kg_m2", &t.Izz_kg_m2},
           {"Ixy_kg_m2", &t.Ixy_kg_m2},
           {"Ixz_kg_m2", &t.Ixz_kg_m2},
           {"Iyz_kg_m2", &t.Iyz_kg_m2}}};
}

void validate(const MassPropertiesParameters& p) {
  const MassPropertiesTable& t = p.table;
  const std::size_t n = t.mass_kg.size();
  if (n == 0) throw std::invalid_argument(t.source + ": a mass-properties table needs at least 1 row");
  if (!t.line_numbers.empty() && t.line_numbers.size() != n) {
    throw std::invalid_argument(t.source + ": " + std::to_string(t.line_numbers.size()) +
                                " line numbers for " + std::to_string(n) + " rows");
  }
  if (!p.cg_offset_body_m.allFinite()) throw std::invalid_argument(t.source + ": cg_offset_body_m must be finite");
  for (const auto& [name, value] : {std::pair{"inertia_scale", p.inertia_scale}, std::pair{"time_scale", p.time_scale}}) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw std::invalid_argument(t.source + ": " + name + " must be a finite number > 0, got " + format_number(value));
    }
  }
  if (p.edge == EdgePolicy::kExtrapolate) {
    throw std::invalid_argument(t.source +
                                ": edge policy extrapolate is not allowed for mass properties "
                                "(it could leave the physical region); use clamp or error");
  }
  for (const NamedColumn& c : columns_of(t)) {
    if (c.values->size() != n) {
      throw std::invalid_argument(t.source + ": column " + c.name + " has " +
                                  std::to_string(c.values->size()) + " rows, mass_kg has " +
                                  std::to_string(n));
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite((*c.values)[i])) {
        throw std::invalid_argument(where(t, i) + c.name + " is " + format_number((*c.values)[i]) +
                                    " (expected a finite number)");
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!(t.mass_kg[i] > 0.0)) {
      throw std::invalid_argument(where(t, i) + "mass_kg = " + format_number(t.mass_kg[i]) +
                                  " (expected > 0)");
    }
    const Eigen::Matrix3d I = inertia_tensor(t.Ixx_kg_m2[i], t.Iyy_kg_m2[i], t.Izz_kg_m2[i],
                                             t.Ixy_kg_m2[i], t.Ixz_kg_m2[i], t.Iyz_kg_m2[i]);
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    const std::string moments = format_number(ev[0]) + ", " + format_number(ev[1]) + ", " +
                                format_number(ev[2]) + " kg m^2";
    if (!(ev[0] > 0.0)) {
      throw std::invalid_argument(where(t, i) +
                                  "inertia tensor is not positive definite (principal moments " +
                                  moments + ")");
    }
    // Triangle inequality: the largest principal moment at most the sum of the
    // other two; the slack covers the rounding of a flat plate (equality).
    if (ev[2] > ev[0] + ev[1] + 1e-9 * ev.sum()) {
      throw std::invalid_argument(where(t, i) + "principal moments " + moments +
                                  " break the triangle inequality (largest > sum of the others)");
    }
  }
  if (n > 1) {
    const std::vector<double>& k = p.key == MassPropertiesKey::kTime ? t.time_s : t.mass_kg;
    const char* name = p.key == MassPropertiesKey::kTime ? "time_s" : "mass_kg";
    const bool increasing = k[1] > k[0];
    if (p.key == MassPropertiesKey::kTime && !increasing) {
      throw std::invalid_argument(where(t, 1) + "time_s = " + format_number(k[1]) + " after " +
                                  format_number(k[0]) + " (expected strictly increasing)");
    }
    for (std::size_t i = 1; i < n; ++i) {
      if (!(increasing ? k[i] > k[i - 1] : k[i] < k[i - 1])) {
        throw std::invalid_argument(where(t, i) + name + " = " + format_number(k[i]) + " after " +
                                    format_number(k[i - 1]) + " (the key column must be strictly " +
                                    (increasing ? "increasing" : "decreasing") +
                                    " throughout)");
      }
    }
  }
}

}  // namespace

MassProperties::MassProperties(MassPropertiesParameters parameters)
    : parameters_(std::move(parameters)) {
  validate(parameters_);
  const MassPropertiesTable& t = parameters_.table;
  const std::size_t n = t.mass_kg.size();
  const bool by_time = parameters_.key == MassPropertiesKey::kTime;
  const std::vector<double>& key_column = by_time ? t.time_s : t.mass_kg;
  const bool reverse = n > 1 && key_column[1] < key_column[0];
  auto ordered = [&](const std::vector<double>& v) {
    std::vector<double> out(v);
    if (reverse) std::reverse(out.begin(), out.end());
    return out;
  };
  keys_ = ordered(key_column);
  const auto columns = columns_of(t);
  // Quantity 0 is the non-key of time and mass; 1..9 are x, y, z and the six inertias.
  const std::vector<const NamedColumn*> quantity = {
      &columns[by_time ? 1 : 0], &columns[2], &columns[3], &columns[4], &columns[5],
      &columns[6], &columns[7], &columns[8], &columns[9], &columns[10]};
  const char* key_name = by_time ? "time_s" : "mass_kg";
  // A one-row table is constant: a single clamped breakpoint.
  const EdgePolicy edge = n == 1 ? EdgePolicy::kClamp : parameters_.edge;
  tables_.reserve(kQuantities);
  for (const NamedColumn* c : quantity) {
    tables_.emplace_back(std::string(c->name) + "(" + key_name + ") from " + t.source,
                         std::vector<TableAxis>{TableAxis{key_name, keys_, edge, parameters_.interpolation}}, ordered(*c->values));
  }
}

double MassProperties::key_value(double time_s, double mass_kg) const {
  return parameters_.key == MassPropertiesKey::kTime ? parameters_.time_scale * time_s : mass_kg;
}

MassPropertiesState MassProperties::evaluate(double time_s, double mass_kg) const {
  const double k = key_value(time_s, mass_kg);
  // Every quantity's table has the same key axis (constructor): one location
  // and one set of weights serve all, the numbers of tables_[q].at(k) bit for
  // bit (Table::at_same_axes). Key mass: quantity 0 (the time) is not needed,
  // the mass is the query itself.
  const std::size_t first = parameters_.key == MassPropertiesKey::kTime ? 0 : 1;
  std::array<const Table*, kQuantities> tables{};
  for (std::size_t q = 0; q < kQuantities; ++q) tables[q] = &tables_[q];
  // Under kError out of range this throws naming tables_[first], the first one-by-one look-up.
  const AxisLocation where = tables_[first].locate(0, k);
  std::array<double, kQuantities> v{};
  Table::at_same_axes(std::span<const Table* const>(tables).subspan(first), std::span<const AxisLocation>(&where, 1),
                      std::span<double>(v).subspan(first));
  MassPropertiesState s;
  s.mass_kg = first == 0 ? v[0] : mass_kg;
  s.cm_body_m = {v[1], v[2], v[3]};
  if (!parameters_.cg_offset_body_m.isZero(0.0)) s.cm_body_m += parameters_.cg_offset_body_m;
  s.inertia.inertia_kg_m2 = inertia_tensor(v[4], v[5], v[6], v[7], v[8], v[9]);
  if (parameters_.inertia_scale != 1.0) s.inertia.inertia_kg_m2 *= parameters_.inertia_scale;
  s.inertia.inverse_inertia_1_kg_m2 = s.inertia.inertia_kg_m2.inverse();
  return s;
}

MassPropertiesRates MassProperties::rates(double time_s, double mass_kg,
                                          double mass_rate_kg_s) const {
  const bool by_time = parameters_.key == MassPropertiesKey::kTime;
  const double k = key_value(time_s, mass_kg);
  MassPropertiesRates r;
  if (!by_time) r.mass_rate_kg_s = mass_rate_kg_s;
  const std::size_t n = keys_.size();
  const bool outside = !(k >= keys_.front() && k <= keys_.back());  // NaN counts as outside
  if (outside && parameters_.edge == EdgePolicy::kError && n > 1) {
    tables_[1].at(k);  // throws std::out_of_range naming the table, the axis and the value
  }
  if (n == 1 || outside) return r;
  // Cell i with keys_[i] <= k < keys_[i+1]; the last breakpoint uses the last cell.
  std::size_t i = static_cast<std::size_t>(std::upper_bound(keys_.begin(), keys_.end(), k) - keys_.begin());
  i = std::min(i, n - 1) - 1;
  const double dkey_dt = by_time ? parameters_.time_scale : mass_rate_kg_s;
  const double scale = dkey_dt / (keys_[i + 1] - keys_[i]);
  std::array<double, kQuantities> rate{};
  for (std::size_t q = 0; q < kQuantities; ++q) {
    const std::vector<double>& v = tables_[q].values();
    rate[q] = (v[i + 1] - v[i]) * scale;
  }
  if (by_time) r.mass_rate_kg_s = rate[0];
  r.cm_rate_body_m_s = {rate[1], rate[2], rate[3]};
  r.inertia_rate_kg_m2_s =
      parameters_.inertia_scale * inertia_tensor(rate[4], rate[5], rate[6], rate[7], rate[8], rate[9]);
  return r;
}

}  // namespace rlvsim
