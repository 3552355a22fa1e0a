#include "model/table.h"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace rlvsim {
namespace {

/// Shortest decimal text that reads back as the same double.
std::string format_number(double value) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

std::string describe_axis(const std::vector<TableAxis>& axes, std::size_t d) {
  return "axis " + std::to_string(d) + " '" + axes[d].name + "'";
}

std::string table_prefix(const std::string& name) { return "table '" + name + "': "; }

}  // namespace

EdgePolicy parse_edge_policy(const std::string& word) {
  if (word == "clamp") return EdgePolicy::kClamp;
  if (word == "error") return EdgePolicy::kError;
  if (word == "extrapolate") return EdgePolicy::kExtrapolate;
  throw std::invalid_argument("edge policy: expected one of clamp, error, extrapolate, got \"" +
                              word + "\"");
}

std::string to_string(EdgePolicy policy) {
  switch (policy) {
    case EdgePolicy::kClamp: return "clamp";
    case EdgePolicy::kError: return "error";
    case EdgePolicy::kExtrapolate: return "extrapolate";
  }
  return "unknown";
}

TableInterpolation parse_table_interpolation(const std::string& word) {
  if (word == "linear") return TableInterpolation::kLinear;
  if (word == "cubic") return TableInterpolation::kCubic;
  throw std::invalid_argument("interpolation: expected one of linear, cubic, got \"" + word + "\"");
}

std::string to_string(TableInterpolation interpolation) {
  switch (interpolation) {
    case TableInterpolation::kLinear: return "linear";
    case TableInterpolation::kCubic: return "cubic";
  }
  return "unknown";
}

namespace {

/// Every axis has finite, strictly increasing breakpoints; a single
/// breakpoint only with the clamp policy.
void check_axes(const std::string& prefix, const std::vector<TableAxis>& axes) {
  for (std::size_t d = 0; d < axes.size(); ++d) {
    const TableAxis& axis = axes[d];
    const std::vector<double>& b = axis.breakpoints;
    const std::string where = prefix + describe_axis(axes, d);
    if (b.empty()) throw std::invalid_argument(where + " has no breakpoints");
    if (b.size() == 1 && axis.edge != EdgePolicy::kClamp) {
      throw std::invalid_argument(where +
                                  " has a single breakpoint, which is allowed only with edge "
                                  "policy clamp (got " + to_string(axis.edge) + ")");
    }
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (!std::isfinite(b[i])) {
        throw std::invalid_argument(where + ": breakpoint " + std::to_string(i) + " is " +
                                    format_number(b[i]) + " (must be finite)");
      }
      if (i > 0 && !(b[i] > b[i - 1])) {
        throw std::invalid_argument(where + " is not strictly increasing at index " +
                                    std::to_string(i) + " (" + format_number(b[i]) +
                                    " after " + format_number(b[i - 1]) + ")");
      }
    }
  }
}

/// As many values as the grid has nodes (expected), every one finite.
void check_values(const std::string& prefix, const std::vector<TableAxis>& axes,
                  const std::vector<double>& values, std::size_t expected, std::span<const std::size_t> stride) {
  if (values.size() != expected) {
    std::ostringstream shape;
    for (std::size_t d = 0; d < axes.size(); ++d) {
      shape << (d > 0 ? " x " : "") << axes[d].name << " (" << axes[d].breakpoints.size() << ")";
    }
    if (axes.empty()) shape << "no axes";
    throw std::invalid_argument(prefix + std::to_string(values.size()) + " values given, but " + shape.str() +
                                " need " + std::to_string(expected));
  }
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (std::isfinite(values[k])) continue;
    std::ostringstream index;
    for (std::size_t d = 0; d < axes.size(); ++d) {
      const std::size_t i = (k / stride[d]) % axes[d].breakpoints.size();
      index << (d > 0 ? ", " : "") << axes[d].name << " index " << i << " = "
            << format_number(axes[d].breakpoints[i]);
    }
    throw std::invalid_argument(prefix + "value " + std::to_string(k) + " (" + index.str() + ") is " +
                                format_number(values[k]) + " (must be finite)");
  }
}

/// Bessel slope coefficients of every node of a cubic axis (file comment):
/// m_k = c[0] f_first + c[1] f_first+1 + c[2] f_first+2, first = slope_stencil_first(k, n).
std::vector<std::array<double, 3>> bessel_slope_coefficients(const std::vector<double>& b) {
  const std::size_t n = b.size();
  std::vector<std::array<double, 3>> c(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (k == 0) {
      const double h0 = b[1] - b[0], h1 = b[2] - b[1], H = h0 + h1;
      c[k] = {-(2.0 * h0 + h1) / (h0 * H), (2.0 * h0 + h1) / (h0 * H) + h0 / (h1 * H), -h0 / (h1 * H)};
    } else if (k == n - 1) {
      const double a = b[n - 1] - b[n - 2], e = b[n - 2] - b[n - 3], H = a + e;
      c[k] = {a / (e * H), -(2.0 * a + e) / (a * H) - a / (e * H), (2.0 * a + e) / (a * H)};
    } else {
      const double hm = b[k] - b[k - 1], hp = b[k + 1] - b[k], H = hm + hp;
      c[k] = {-hp / (hm * H), hp / (hm * H) - hm / (hp * H), hm / (hp * H)};
    }
  }
  return c;
}

}  // namespace

Table::Table(std::string name, std::vector<TableAxis> axes, std::vector<double> values)
    : name_(std::move(name)), axes_(std::move(axes)), values_(std::move(values)) {
  const std::string prefix = table_prefix(name_);
  for (const TableAxis& axis : axes_) {
    // A cubic on fewer than three breakpoints is the linear blend (Bessel's slopes are the cell's).
    if (axis.interpolation == TableInterpolation::kCubic && axis.breakpoints.size() >= 3) all_linear_ = false;
  }
  if (axes_.size() > kMaxDimensions) {
    throw std::invalid_argument(prefix + "has " + std::to_string(axes_.size()) +
                                " axes; at most " + std::to_string(kMaxDimensions) +
                                " are supported");
  }
  check_axes(prefix, axes_);
  // Row-major strides, last axis fastest.
  std::size_t expected = 1;
  for (std::size_t d = axes_.size(); d-- > 0;) {
    stride_[d] = expected;
    corner_step_[d] = axes_[d].breakpoints.size() > 1 ? expected : 0;
    expected *= axes_[d].breakpoints.size();
  }
  check_values(prefix, axes_, values_, expected, stride_);
  // Layout key: 15 bits of breakpoint count per axis (0: no such axis; a
  // count is >= 1), all_linear_ in bit 60.
  layout_key_ = all_linear_ ? std::uint64_t{1} << 60 : 0;
  for (std::size_t d = 0; d < axes_.size(); ++d) {
    const std::size_t n = axes_[d].breakpoints.size();
    if (n >= (std::size_t{1} << 15)) {
      layout_key_ = kNoLayoutKey;
      break;
    }
    layout_key_ |= static_cast<std::uint64_t>(n) << (15 * d);
  }
  for (std::size_t d = 0; d < axes_.size(); ++d) {
    if (axes_[d].interpolation != TableInterpolation::kCubic || axes_[d].breakpoints.size() < 3) continue;
    slope_coefficients_[d] = bessel_slope_coefficients(axes_[d].breakpoints);
  }
}

Table Table::constant(double value, std::string name) {
  return Table(std::move(name), {}, {value});
}

double Table::operator()(std::span<const double> x) const {
  return interpolate(x.data(), x.size());
}

double Table::at() const { return interpolate(nullptr, 0); }

double Table::at(double x0) const { return interpolate(&x0, 1); }

double Table::at(double x0, double x1) const {
  const std::array<double, 2> x{x0, x1};
  return interpolate(x.data(), x.size());
}

double Table::at(double x0, double x1, double x2) const {
  const std::array<double, 3> x{x0, x1, x2};
  return interpolate(x.data(), x.size());
}

double Table::at(double x0, double x1, double x2, double x3) const {
  const std::array<double, 4> x{x0, x1, x2, x3};
  return interpolate(x.data(), x.size());
}

namespace {

/// Cell index i in [0, n-2] of xd on breakpoints b (n >= 2): the number of
/// interior breakpoints b_1 .. b_{n-2} at or below xd, so the end cells also
/// serve queries beyond the ends (extrapolation).
inline std::size_t cell_of(const double* b, std::size_t n, double xd) {
  if (n <= 32) {
    std::size_t i = 0;
    for (std::size_t k = 1; k + 1 < n; ++k) i += static_cast<std::size_t>(xd >= b[k]);
    return i;
  }
  return static_cast<std::size_t>(std::upper_bound(b + 1, b + n - 1, xd) - b) - 1;
}

/// Linear blend exact at t = 0 and t = 1 and for a == b (see the file comment).
inline double blend(double a, double b, double t) {
  const double d = b - a;
  const double from_a = a + t * d;
  const double from_b = b - (1.0 - t) * d;
  return t < 0.5 ? from_a : from_b;
}

}  // namespace

namespace table_detail {

/// Up to four (node, weight) pairs: the interpolant along one axis as a
/// weighted sum of the values at its nodes (see the file comment).
struct AxisWeights {
  std::size_t first = 0;  ///< node index of w[0]
  std::size_t count = 1;  ///< nodes used: 1 (a 1-point axis), 2 (linear) or 4 (cubic)
  std::size_t last_step = 1;  ///< node of w[3] = first + 2 + last_step (0 on a 3-node axis)
  std::array<double, 4> w{1.0, 0.0, 0.0, 0.0};
};

}  // namespace table_detail

namespace {

using table_detail::AxisWeights;

/// First node of the three-node stencil of node k's slope on an n-node axis.
inline std::size_t slope_stencil_first(std::size_t k, std::size_t n) {
  return k == 0 ? 0 : (k == n - 1 ? n - 3 : k - 1);
}

/// Adds scale x (the Bessel slope at node k) to the weights in `out`.
inline void add_node_slope(const std::array<double, 3>& c, std::size_t k, std::size_t n, double scale,
                           AxisWeights& out) {
  double* w = out.w.data() + (slope_stencil_first(k, n) - out.first);
  w[0] += scale * c[0];
  w[1] += scale * c[1];
  w[2] += scale * c[2];
}

/// Weights of a cubic axis (n >= 3) at xd in cell i (xd may lie beyond the
/// ends only under extrapolation); derivative: the weights of d/dx instead.
/// c[k] holds the slope coefficients of node k (Table::slope_coefficients_).
AxisWeights cubic_weights(const double* b, const std::array<double, 3>* c, std::size_t n, std::size_t i, double xd,
                          bool derivative) {
  AxisWeights a;
  // Four nodes from `first`; on a 3-node axis the fourth weight stays 0 and
  // `last_step` points it back at node 2, so every cubic axis has four terms.
  a.first = n == 3 ? 0 : std::min(i == 0 ? 0 : i - 1, n - 4);
  a.count = 4;
  a.last_step = n == 3 ? 0 : 1;
  a.w = {0.0, 0.0, 0.0, 0.0};
  if (xd < b[0] || xd > b[n - 1]) {  // linear continuation with the end node's value and slope
    const std::size_t k = xd < b[0] ? 0 : n - 1;
    if (!derivative) a.w[k - a.first] += 1.0;
    add_node_slope(c[k], k, n, derivative ? 1.0 : xd - b[k], a);
    return a;
  }
  const double h = b[i + 1] - b[i];
  const double t = (xd - b[i]) / h;
  const double t2 = t * t, t3 = t2 * t;
  double h00, h10, h01, h11;
  if (derivative) {
    h00 = (6.0 * t2 - 6.0 * t) / h;
    h10 = 3.0 * t2 - 4.0 * t + 1.0;
    h01 = (6.0 * t - 6.0 * t2) / h;
    h11 = 3.0 * t2 - 2.0 * t;
  } else {
    h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
    h10 = (t3 - 2.0 * t2 + t) * h;
    h01 = 3.0 * t2 - 2.0 * t3;
    h11 = (t3 - t2) * h;
  }
  a.w[i - a.first] += h00;
  a.w[i + 1 - a.first] += h01;
  add_node_slope(c[i], i, n, h10, a);
  add_node_slope(c[i + 1], i + 1, n, h11, a);
  return a;
}

/// Sum factorisation of the tensor-product weights: contracts the first of
/// the D remaining axes last, so each inner sum is weighted once.
template <int D>
inline double contract(const double* v, const AxisWeights* w, const std::size_t* stride, std::size_t offset) {
  if constexpr (D == 0) {
    return v[offset];
  } else {
    const std::size_t s = stride[0];
    const std::size_t o = offset + w->first * s;
    switch (w->count) {
      case 1:
        return contract<D - 1>(v, w + 1, stride + 1, o);
      case 2:
        return w->w[0] * contract<D - 1>(v, w + 1, stride + 1, o) +
               w->w[1] * contract<D - 1>(v, w + 1, stride + 1, o + s);
      default:
        return w->w[0] * contract<D - 1>(v, w + 1, stride + 1, o) +
               w->w[1] * contract<D - 1>(v, w + 1, stride + 1, o + s) +
               w->w[2] * contract<D - 1>(v, w + 1, stride + 1, o + 2 * s) +
               w->w[3] * contract<D - 1>(v, w + 1, stride + 1, o + (2 + w->last_step) * s);
    }
  }
}

}  // namespace

double Table::interpolate_weighted(const double* x, std::size_t derivative_axis) const {
  std::array<AxisWeights, kMaxDimensions> weights{};
  double decided = 0.0;
  if (!axis_weights(x, derivative_axis, weights.data(), decided)) return decided;
  return contract_values(weights.data());
}

bool Table::axis_weights(const double* x, std::size_t derivative_axis, AxisWeights* weights, double& decided) const {
  const std::size_t dims = axes_.size();
  for (std::size_t d = 0; d < dims; ++d) {
    const TableAxis& axis = axes_[d];
    const double* b = axis.breakpoints.data();
    const std::size_t nb = axis.breakpoints.size();
    const bool derivative = d == derivative_axis;
    double xd = x[d];
    if (derivative && axis.edge == EdgePolicy::kClamp && (xd < b[0] || xd > b[nb - 1])) {
      decided = 0.0;  // flat beyond a clamped end
      return false;
    }
    if (!apply_edge_policy(d, xd)) {
      decided = std::numeric_limits<double>::quiet_NaN();
      return false;
    }
    AxisWeights& a = weights[d];
    if (nb == 1) {
      if (derivative) {
        decided = 0.0;
        return false;
      }
      a = AxisWeights{};  // one node, weight 1
      continue;
    }
    const std::size_t i = cell_of(b, nb, xd);
    if (!slope_coefficients_[d].empty()) {
      a = cubic_weights(b, slope_coefficients_[d].data(), nb, i, xd, derivative);
    } else {
      const double h = b[i + 1] - b[i];
      const double t = (xd - b[i]) / h;
      a.first = i;
      a.count = 2;
      a.w = derivative ? std::array<double, 4>{-1.0 / h, 1.0 / h, 0.0, 0.0}
                       : std::array<double, 4>{1.0 - t, t, 0.0, 0.0};
    }
  }
  return true;
}

double Table::contract_values(const AxisWeights* weights) const {
  const double* v = values_.data();
  switch (axes_.size()) {
    case 1: return contract<1>(v, weights, stride_.data(), 0);
    case 2: return contract<2>(v, weights, stride_.data(), 0);
    case 3: return contract<3>(v, weights, stride_.data(), 0);
    case 4: return contract<4>(v, weights, stride_.data(), 0);
    default: return v[0];
  }
}

bool Table::apply_edge_policy(std::size_t d, double& xd) const {
  const std::vector<double>& b = axes_[d].breakpoints;
  switch (axes_[d].edge) {
    case EdgePolicy::kError:
      if (!(xd >= b.front() && xd <= b.back())) throw_out_of_range(d, xd);
      return true;
    case EdgePolicy::kClamp:
      if (std::isnan(xd)) return false;
      xd = std::clamp(xd, b.front(), b.back());
      return true;
    case EdgePolicy::kExtrapolate:
      return !std::isnan(xd);
  }
  return true;
}

double Table::interpolate(const double* x, std::size_t n) const {
  const std::size_t dims = axes_.size();
  if (n != dims) throw_wrong_arity(n);
  if (!all_linear_) return interpolate_weighted(x, kMaxDimensions);
  switch (dims) {
    case 0: return values_[0];
    case 1: return interpolate_linear<1>(x);
    case 2: return interpolate_linear<2>(x);
    case 3: return interpolate_linear<3>(x);
    default: return interpolate_linear<4>(x);
  }
}

template <std::size_t D>
double Table::interpolate_linear(const double* x) const {
  // Cell and local coordinate on each axis (D is a constant: the loops unroll).
  std::array<double, D> t{};
  std::size_t base = 0;
  for (std::size_t d = 0; d < D; ++d) {
    const std::vector<double>& axis = axes_[d].breakpoints;
    const double* b = axis.data();
    const std::size_t nb = axis.size();
    double xd = x[d];
    if (!apply_edge_policy(d, xd)) return std::numeric_limits<double>::quiet_NaN();
    if (nb == 1) continue;  // t = 0, cell 0: constant along this axis
    const std::size_t i = cell_of(b, nb, xd);
    t[d] = (xd - b[i]) / (b[i + 1] - b[i]);
    base += i * stride_[d];
  }
  return blend_cell<D>(base, t.data());
}

template <std::size_t D>
double Table::blend_cell(std::size_t base, const double* t) const {
  // Cell corners: bit (D - 1 - d) of k selects the upper side of axis d.
  constexpr std::size_t kCorners = std::size_t{1} << D;
  std::array<double, kCorners> corner{};
  const double* v = values_.data();
  for (std::size_t k = 0; k < kCorners; ++k) {
    std::size_t offset = base;
    for (std::size_t d = 0; d < D; ++d) {
      if ((k >> (D - 1 - d)) & 1U) offset += corner_step_[d];
    }
    corner[k] = v[offset];
  }
  // Blend the last axis first: pairs (2j, 2j+1) differ only in axis d.
  for (std::size_t d = D; d-- > 0;) {
    const std::size_t half = std::size_t{1} << d;
    const double td = t[d];
    for (std::size_t j = 0; j < half; ++j) {
      corner[j] = blend(corner[2 * j], corner[2 * j + 1], td);
    }
  }
  return corner[0];
}

AxisLocation Table::locate(std::size_t axis, double x) const {
  if (axis >= axes_.size()) {
    throw std::invalid_argument(table_prefix(name_) + "locate on axis " + std::to_string(axis) + " of a " +
                                std::to_string(axes_.size()) + "-axis table");
  }
  // The steps of interpolate_linear for one axis.
  AxisLocation where;
  where.x = x;
  where.x_edge = x;
  if (!apply_edge_policy(axis, where.x_edge)) {
    where.nan = true;
    return where;
  }
  const std::vector<double>& b = axes_[axis].breakpoints;
  if (b.size() == 1) return where;  // cell 0, t = 0
  where.cell = cell_of(b.data(), b.size(), where.x_edge);
  where.t = (where.x_edge - b[where.cell]) / (b[where.cell + 1] - b[where.cell]);
  return where;
}

bool Table::same_axis(std::size_t d, const Table& other, std::size_t other_d) const {
  if (d >= axes_.size() || other_d >= other.axes_.size()) return false;
  const TableAxis& a = axes_[d];
  const TableAxis& o = other.axes_[other_d];
  return a.name == o.name && a.breakpoints == o.breakpoints && a.edge == o.edge && a.interpolation == o.interpolation;
}

Table Table::last_axis_slice(const AxisLocation& where) const {
  if (axes_.empty() || !all_linear_ || where.nan) {
    throw std::invalid_argument(table_prefix(name_) + "last_axis_slice needs a table of linear axes and a location "
                                "that is not NaN");
  }
  // The first stage of blend_cell: corner pairs (2j, 2j+1) differ in the
  // last axis alone, whose stride is 1, and blend with its t.
  const std::size_t last = axes_.size() - 1;
  const std::size_t n_last = axes_[last].breakpoints.size();
  const std::size_t lower = where.cell, upper = where.cell + corner_step_[last];
  std::vector<double> sliced(values_.size() / n_last);
  for (std::size_t r = 0; r < sliced.size(); ++r) {
    sliced[r] = blend(values_[r * n_last + lower], values_[r * n_last + upper], where.t);
  }
  std::vector<TableAxis> axes(axes_.begin(), axes_.begin() + static_cast<std::ptrdiff_t>(last));
  return Table(name_ + " at " + axes_[last].name + " " + format_number(where.x), std::move(axes), std::move(sliced));
}

void Table::check_located(std::span<const AxisLocation> where, std::size_t axis) const {
  if (where.size() != axes_.size()) throw_wrong_arity(where.size());
  if (axis != kMaxDimensions && axis >= axes_.size()) {
    throw std::invalid_argument(table_prefix(name_) + "slope along axis " + std::to_string(axis) + " of a " +
                                std::to_string(axes_.size()) + "-axis table");
  }
}

double Table::blend_located(std::span<const AxisLocation> where, std::size_t face, double face_t) const {
  std::array<double, kMaxDimensions> t{};
  std::size_t base = 0;
  for (std::size_t d = 0; d < where.size(); ++d) {
    if (where[d].nan) return std::numeric_limits<double>::quiet_NaN();
    base += where[d].cell * stride_[d];
    t[d] = d == face ? face_t : where[d].t;
  }
  switch (where.size()) {
    case 0: return values_[0];
    case 1: return blend_cell<1>(base, t.data());
    case 2: return blend_cell<2>(base, t.data());
    case 3: return blend_cell<3>(base, t.data());
    default: return blend_cell<4>(base, t.data());
  }
}

template <std::size_t D>
void Table::blend_cells(std::size_t base, const double* t, std::span<const Table* const> tables, double* out) const {
  // The corner offsets of blend_cell, once for every table.
  constexpr std::size_t kCorners = std::size_t{1} << D;
  std::array<std::size_t, kCorners> offset{};
  for (std::size_t k = 0; k < kCorners; ++k) {
    std::size_t o = base;
    for (std::size_t d = 0; d < D; ++d) {
      if ((k >> (D - 1 - d)) & 1U) o += corner_step_[d];
    }
    offset[k] = o;
  }
  for (std::size_t m = 0; m < tables.size(); ++m) {
    const double* v = tables[m]->values_.data();
    std::array<double, kCorners> corner{};
    for (std::size_t k = 0; k < kCorners; ++k) corner[k] = v[offset[k]];
    for (std::size_t d = D; d-- > 0;) {
      const std::size_t half = std::size_t{1} << d;
      const double td = t[d];
      for (std::size_t j = 0; j < half; ++j) corner[j] = blend(corner[2 * j], corner[2 * j + 1], td);
    }
    out[m] = corner[0];
  }
}

void Table::at_same_axes(std::span<const Table* const> tables, std::span<const AxisLocation> where,
                         std::span<double> out) {
  if (tables.empty()) return;
  if (out.size() != tables.size()) throw std::invalid_argument("Table::at_same_axes: one output per table expected");
  const Table& first = *tables[0];
  bool together = where.size() == first.axes_.size();
  for (const Table* t : tables) {
    // Equal keys: equal numbers of axes and of breakpoints on each, so equal
    // strides, corner steps and sizes, and equal all_linear_ (the layout is
    // all the blend and the contraction need; same_axis the caller's part).
    if (first.layout_key_ != kNoLayoutKey && t->layout_key_ == first.layout_key_) continue;
    together = together && t->all_linear_ == first.all_linear_ && t->axes_.size() == first.axes_.size() &&
               t->stride_ == first.stride_ && t->corner_step_ == first.corner_step_ &&
               t->values_.size() == first.values_.size();
  }
  if (together && !first.all_linear_) {
    first.at_same_axes_weighted(tables, where, out);
    return;
  }
  bool nan = false;
  for (const AxisLocation& w : where) nan = nan || w.nan;
  if (!together || nan || where.empty()) {
    for (std::size_t k = 0; k < tables.size(); ++k) out[k] = tables[k]->at(where);
    return;
  }
  std::array<double, kMaxDimensions> t{};
  std::size_t base = 0;
  for (std::size_t d = 0; d < where.size(); ++d) {
    base += where[d].cell * first.stride_[d];
    t[d] = where[d].t;
  }
  switch (where.size()) {
    case 1: first.blend_cells<1>(base, t.data(), tables, out.data()); break;
    case 2: first.blend_cells<2>(base, t.data(), tables, out.data()); break;
    case 3: first.blend_cells<3>(base, t.data(), tables, out.data()); break;
    default: first.blend_cells<4>(base, t.data(), tables, out.data()); break;
  }
}

void Table::at_same_axes_weighted(std::span<const Table* const> tables, std::span<const AxisLocation> where,
                                  std::span<double> out) const {
  // What at(where) does on a table with a cubic axis, interpolate_weighted at
  // the queries as given, with its two halves apart: the weights of each axis
  // (edge policy, search, Hermite basis and slope stencils) from this table,
  // then each table's own contraction with them. The weights depend on the
  // axis alone: breakpoints, edge policy and interpolation, and the slope
  // coefficients, which the constructor computes from the breakpoints only
  // (Bessel's slopes are linear in the values, so their stencil weights do
  // not depend on the values). Tables with the same axes (same_axis)
  // therefore have the same weights, and tables[k]'s contraction is the one
  // of its own interpolate_weighted.
  assert(std::all_of(tables.begin(), tables.end(), [&](const Table* t) {
    for (std::size_t d = 0; d < axes_.size(); ++d) {
      if (!t->same_axis(d, *this, d)) return false;
    }
    return true;
  }));  // the caller's part (table.h): comparing every breakpoint on every call would cost what sharing saves
  std::array<double, kMaxDimensions> x{};
  for (std::size_t d = 0; d < where.size(); ++d) x[d] = where[d].x;
  std::array<AxisWeights, kMaxDimensions> weights{};
  double decided = 0.0;
  // std::out_of_range under kError names this table, tables[0], the first the
  // one-by-one look-ups would ask.
  if (!axis_weights(x.data(), kMaxDimensions, weights.data(), decided)) {
    std::fill(out.begin(), out.end(), decided);  // NaN for every table
    return;
  }
  for (std::size_t k = 0; k < tables.size(); ++k) out[k] = tables[k]->contract_values(weights.data());
}

double Table::at(std::span<const AxisLocation> where) const {
  check_located(where, kMaxDimensions);
  if (!all_linear_) {
    std::array<double, kMaxDimensions> x{};
    for (std::size_t d = 0; d < where.size(); ++d) x[d] = where[d].x;
    return interpolate(x.data(), where.size());
  }
  return blend_located(where, kMaxDimensions, 0.0);
}

std::optional<std::size_t> Table::slope_cell(std::size_t axis, double xa, bool right) const {
  // The cell of a one-sided slope along a linear axis: from the right
  // b_i <= xa < b_{i+1}, from the left b_i < xa <= b_{i+1}; beyond an end the
  // end cell under kExtrapolate, no cell (slope 0) otherwise. NaN and kError
  // are handled by the caller.
  const std::vector<double>& b = axes_[axis].breakpoints;
  const std::size_t nb = b.size();
  const EdgePolicy edge = axes_[axis].edge;
  if (right ? (xa >= b.back() || xa < b.front()) : (xa <= b.front() || xa > b.back())) {
    if (edge != EdgePolicy::kExtrapolate) return std::nullopt;  // flat beyond a clamped end
    return (right ? xa < b.front() : xa <= b.front()) ? 0 : nb - 2;
  }
  std::size_t i = cell_of(b.data(), nb, xa);
  if (!right && xa == b[i] && i > 0) --i;
  return i;
}

double Table::one_sided_slope_located(std::span<const AxisLocation> where, std::size_t axis, bool right) const {
  // one_sided_slope() for an all-linear table, with the other axes located:
  // the interpolant on the two faces of the slope's cell, b_i and b_{i+1},
  // is the blend at t = 0 and t = 1 of that cell (exact there).
  const std::vector<double>& b = axes_[axis].breakpoints;
  const double xa = where[axis].x;
  const EdgePolicy edge = axes_[axis].edge;
  if (std::isnan(xa)) {
    if (edge == EdgePolicy::kError) throw_out_of_range(axis, xa);
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (edge == EdgePolicy::kError && !(xa >= b.front() && xa <= b.back())) throw_out_of_range(axis, xa);
  if (b.size() == 1) return 0.0;
  const std::optional<std::size_t> cell = slope_cell(axis, xa, right);
  if (!cell) return 0.0;
  const std::size_t i = *cell;
  std::array<AxisLocation, kMaxDimensions> face{};
  std::copy(where.begin(), where.end(), face.begin());
  face[axis].cell = i;
  face[axis].nan = false;
  const std::span<const AxisLocation> f(face.data(), where.size());
  const double upper = blend_located(f, axis, 1.0);
  const double lower = blend_located(f, axis, 0.0);
  return (upper - lower) / (b[i + 1] - b[i]);
}

double Table::right_slope(std::span<const AxisLocation> where, std::size_t axis) const {
  check_located(where, axis);
  if (!all_linear_) {
    std::array<double, kMaxDimensions> x{};
    for (std::size_t d = 0; d < where.size(); ++d) x[d] = where[d].x;
    return right_slope(std::span<const double>(x.data(), where.size()), axis);
  }
  return one_sided_slope_located(where, axis, true);
}

double Table::central_slope(std::span<const AxisLocation> where, std::size_t axis) const {
  check_located(where, axis);
  if (!all_linear_) {
    std::array<double, kMaxDimensions> x{};
    for (std::size_t d = 0; d < where.size(); ++d) x[d] = where[d].x;
    return central_slope(std::span<const double>(x.data(), where.size()), axis);
  }
  // As central_slope(x, axis): strictly inside a cell one side suffices.
  if (axes_[axis].interpolation == TableInterpolation::kLinear) {
    const std::vector<double>& b = axes_[axis].breakpoints;
    const double xa = where[axis].x;
    if (b.size() > 1 && xa > b.front() && xa < b.back()) {
      const std::size_t i = where[axis].cell;
      if (xa > b[i] && xa < b[i + 1]) return one_sided_slope_located(where, axis, true);
    }
  }
  return 0.5 * (one_sided_slope_located(where, axis, false) + one_sided_slope_located(where, axis, true));
}

double Table::one_sided_slope(std::span<const double> x, std::size_t axis, bool right) const {
  if (x.size() != axes_.size()) throw_wrong_arity(x.size());
  if (axis >= axes_.size()) {
    throw std::invalid_argument(table_prefix(name_) + "slope along axis " + std::to_string(axis) + " of a " +
                                std::to_string(axes_.size()) + "-axis table");
  }
  const std::vector<double>& b = axes_[axis].breakpoints;
  const std::size_t nb = b.size();
  const double xa = x[axis];
  const EdgePolicy edge = axes_[axis].edge;
  if (std::isnan(xa)) {
    if (edge == EdgePolicy::kError) throw_out_of_range(axis, xa);
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (edge == EdgePolicy::kError && !(xa >= b.front() && xa <= b.back())) throw_out_of_range(axis, xa);
  if (nb == 1) return 0.0;
  if (axes_[axis].interpolation == TableInterpolation::kCubic && nb >= 3) return interpolate_weighted(x.data(), axis);
  const std::optional<std::size_t> cell = slope_cell(axis, xa, right);
  if (!cell) return 0.0;
  const std::size_t i = *cell;
  // The interpolant at the two breakpoints of the cell (exact there), the other axes as given.
  std::array<double, kMaxDimensions> at{};
  std::copy(x.begin(), x.end(), at.begin());
  at[axis] = b[i + 1];
  const double upper = interpolate(at.data(), x.size());
  at[axis] = b[i];
  const double lower = interpolate(at.data(), x.size());
  return (upper - lower) / (b[i + 1] - b[i]);
}

double Table::right_slope(std::span<const double> x, std::size_t axis) const {
  return one_sided_slope(x, axis, true);
}

double Table::left_slope(std::span<const double> x, std::size_t axis) const {
  return one_sided_slope(x, axis, false);
}

double Table::central_slope(std::span<const double> x, std::size_t axis) const {
  // Strictly inside a cell of a linear axis both one-sided slopes are the
  // cell's, the same number: one suffices (0.5 (a + a) == a exactly).
  if (axis < axes_.size() && x.size() == axes_.size() && axes_[axis].interpolation == TableInterpolation::kLinear) {
    const std::vector<double>& b = axes_[axis].breakpoints;
    const double xa = x[axis];
    if (b.size() > 1 && xa > b.front() && xa < b.back()) {
      const std::size_t i = cell_of(b.data(), b.size(), xa);
      if (xa > b[i] && xa < b[i + 1]) return one_sided_slope(x, axis, true);
    }
  }
  return 0.5 * (one_sided_slope(x, axis, false) + one_sided_slope(x, axis, true));
}

TableSlice::TableSlice(const Table& table, double x_last)
    : x_last_(x_last),
      value_([&] {
        if (table.dimensions() == 0 || std::isnan(x_last)) {
          throw std::invalid_argument(table_prefix(table.name()) + "a slice needs an axis and a coordinate that is "
                                      "not NaN");
        }
        return table.last_axis_slice(table.locate(table.dimensions() - 1, x_last));
      }()),
      right_(slope_faces(table, x_last, true)),
      left_(slope_faces(table, x_last, false)) {
  // Table::central_slope(where, axis): strictly inside a cell of a kLinear axis one side suffices.
  const TableAxis& axis = table.axis(table.dimensions() - 1);
  const std::vector<double>& b = axis.breakpoints;
  if (axis.interpolation == TableInterpolation::kLinear && b.size() > 1 && x_last > b.front() && x_last < b.back()) {
    const std::size_t i = table.locate(table.dimensions() - 1, x_last).cell;
    central_is_right_ = x_last > b[i] && x_last < b[i + 1];
  }
}

std::optional<TableSlice::SlopeFaces> TableSlice::slope_faces(const Table& table, double x_last, bool right) {
  // Table::one_sided_slope_located on the held axis: the blend at t = 0 and
  // t = 1 of the slope's cell, or no cell (slope 0). x_last is not NaN and
  // within a kError axis (the value slice's locate() has checked both).
  const std::size_t axis = table.dimensions() - 1;
  const std::vector<double>& b = table.axis(axis).breakpoints;
  if (b.size() == 1) return std::nullopt;
  const std::optional<std::size_t> cell = table.slope_cell(axis, x_last, right);
  if (!cell) return std::nullopt;
  AxisLocation face;
  face.x = x_last;
  face.cell = *cell;
  face.t = 0.0;
  Table lower = table.last_axis_slice(face);
  face.t = 1.0;
  Table upper = table.last_axis_slice(face);
  return SlopeFaces{std::move(lower), std::move(upper), b[*cell + 1] - b[*cell]};
}

double TableSlice::slope(const std::optional<SlopeFaces>& faces, std::span<const AxisLocation> where) {
  if (!faces) return 0.0;
  const double upper = faces->upper.at(where);
  const double lower = faces->lower.at(where);
  return (upper - lower) / faces->width;
}

double TableSlice::right_slope(std::span<const AxisLocation> where) const { return slope(right_, where); }

double TableSlice::central_slope(std::span<const AxisLocation> where) const {
  if (central_is_right_) return slope(right_, where);
  return 0.5 * (slope(left_, where) + slope(right_, where));
}

void Table::throw_out_of_range(std::size_t d, double x) const {
  const std::vector<double>& b = axes_[d].breakpoints;
  throw std::out_of_range(table_prefix(name_) + describe_axis(axes_, d) + " value " +
                          format_number(x) + " is outside the breakpoint range [" +
                          format_number(b.front()) + ", " + format_number(b.back()) +
                          "] (edge policy error)");
}

void Table::throw_wrong_arity(std::size_t n) const {
  std::string names;
  for (std::size_t d = 0; d < axes_.size(); ++d) names += (d > 0 ? ", " : "") + axes_[d].name;
  throw std::invalid_argument(table_prefix(name_) + "has " + std::to_string(axes_.size()) +
                              " axes (" + names + ") but was called with " +
                              std::to_string(n) + " coordinates");
}

}  // namespace rlvsim
