#pragma once
// Table: multilinear interpolation on a rectilinear grid of 0 to 4 axes, the
// one interpolator behind every tabulated model (aerodynamic coefficients,
// thrust and mass histories, atmosphere, wind; paper sections 3.4 to 3.7).
//
// Equations. On axis d with breakpoints b_0 < b_1 < ... < b_{n-1}, a query x_d
// falls in cell i_d (b_i <= x_d < b_{i+1}) with the local coordinate
//     t_d = (x_d - b_i) / (b_{i+1} - b_i).
// The result is the tensor-product linear blend of the 2^D cell corners,
// applied one axis at a time from the last axis to the first:
//     f = (1 - t_d) f_lower + t_d f_upper,
// computed as f_lower + t_d (f_upper - f_lower) for t_d < 1/2 and as
// f_upper - (1 - t_d) (f_upper - f_lower) otherwise (exact at t_d = 0 and 1,
// and equal to f_lower when f_lower == f_upper).
// It reproduces, to rounding, any function that is linear in each variable
// separately within a cell (a + b x + c y + d x y in 2-D, and so on). It
// returns the stored values exactly at breakpoints (t = 0 and t = 1 are exact
// in the blend) and a constant exactly wherever neighbouring values are equal.
//
// Edge policy, per axis, for a query outside [b_0, b_{n-1}]:
//   kClamp       the query is moved to the nearest end (value held constant);
//   kError       std::out_of_range naming the table, the axis and the value;
//   kExtrapolate the end cell's linear law is continued (t < 0 or t > 1).
// A NaN query throws under kError and returns NaN under the other policies.
//
// Inputs: one coordinate per axis, in the axis's own unit (the table does not
// know units; its axis names should carry them, e.g. "altitude_m").
// Output: the interpolated value, in the unit of the stored values.
//
// Construction validates everything, with messages naming the table, the axis
// and the index: 0 to 4 axes; at least 2 breakpoints per axis, except that a
// single breakpoint is allowed with kClamp (the table is then constant along
// that axis, as the one-value "dummy" axes of the Shuttle aero tables);
// strictly increasing, finite breakpoints; finite values; values.size() equal
// to the product of the axis sizes. Values are row-major, last axis fastest:
// value(i_0, ..., i_{D-1}) = values[((i_0 n_1 + i_1) n_2 + i_2) ...].
//
// Interpolation, per axis (TableAxis::interpolation):
//   kLinear  the blend above (the default; DAVE-ML's "linear").
//   kCubic   a cubic Hermite in the cell, C1 across breakpoints, with the
//            node slopes of the parabola through each node and its two
//            neighbours (Bessel's three-point slope, de Boor, A Practical
//            Guide to Splines, 1978, ch. IV, eq. (7)):
//              m_i = (h_i d_{i-1} + h_{i-1} d_i) / (h_{i-1} + h_i),
//              h_k = b_{k+1} - b_k, d_k = (f_{k+1} - f_k) / h_k,
//            and at the two ends the slope of the parabola through the end
//            node and its two neighbours, m_0 = ((2 h_0 + h_1) d_0 - h_0 d_1)
//            / (h_0 + h_1) (the mirror image at the upper end); on a
//            2-breakpoint axis the cell's slope. In the cell,
//              f = H00(t) f_i + H10(t) h_i m_i + H01(t) f_{i+1} + H11(t) h_i m_{i+1},
//            H00 = 2t^3 - 3t^2 + 1, H10 = t^3 - 2t^2 + t, H01 = 3t^2 - 2t^3,
//            H11 = t^3 - t^2. The slopes are linear in the values, so a
//            table with several cubic axes is the tensor product of these 1-D
//            rules (each a weighted sum of four neighbours, 4^D values in
//            all), C1 in every variable. It passes through the stored values,
//            reproduces quadratics along the axis (a local third-order rule),
//            and may overshoot between breakpoints where the data bend
//            sharply (it is not monotone). Under kExtrapolate it continues
//            linearly with the end node's value and slope (C1 at the end).
//   Why: a right-hand side built of linear tables has a kink at every
//   breakpoint the trajectory crosses; an adaptive integrator of order q
//   fails an error test and restarts its order at each (docs/performance.md,
//   C1 tables).
//   With C1 cubics the first derivative of f is continuous.
//
// Lookup is const, allocation-free and keeps no cache (no "last index"), so a
// Table may be shared by many threads and called from a pure right-hand side.
// Cost: one search per axis (a branchless count of the breakpoints below the
// query on axes of up to 32 breakpoints, a binary search on longer ones) plus
// 2^D - 1 linear blends; with a cubic axis, per axis the search and the
// weights of up to four nodes (the Hermite basis and the slope stencils),
// then a weighted sum of up to 4^D values. Several tables with the same axes
// share the searches and the weights (Table::at_same_axes): each further
// table costs only its blend or its weighted sum.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace rlvsim {

/// What a lookup does outside an axis's breakpoint range (see Table).
enum class EdgePolicy { kClamp, kError, kExtrapolate };

/// Parses "clamp", "error", "extrapolate"; throws std::invalid_argument
/// naming the accepted words otherwise.
EdgePolicy parse_edge_policy(const std::string& word);
/// "clamp", "error" or "extrapolate".
std::string to_string(EdgePolicy policy);

/// How a Table interpolates along one axis (see the file comment).
enum class TableInterpolation { kLinear, kCubic };

/// Parses "linear", "cubic"; throws std::invalid_argument naming the accepted words otherwise.
TableInterpolation parse_table_interpolation(const std::string& word);
/// "linear" or "cubic".
std::string to_string(TableInterpolation interpolation);

/// One axis of a Table.
struct TableAxis {
  std::string name;                 ///< axis name with its unit, e.g. "mach" or "alpha_rad"
  std::vector<double> breakpoints;  ///< [axis unit] strictly increasing
  EdgePolicy edge = EdgePolicy::kClamp;
  TableInterpolation interpolation = TableInterpolation::kLinear;
};

/// Where a query falls along one axis of a Table (Table::locate): what a
/// lookup needs of that coordinate. Tables with the same axis (Table::same_axis:
/// same breakpoints, edge policy and interpolation) can share one location, so
/// that a model looking up several tables at one point searches each axis once.
struct AxisLocation {
  double x = 0.0;        ///< [axis unit] the query as given
  double x_edge = 0.0;   ///< [axis unit] after the edge policy (clamped under kClamp)
  std::size_t cell = 0;  ///< i with b_i <= x_edge < b_{i+1} (the end cells beyond the ends); 0 on a 1-point axis
  double t = 0.0;        ///< [-] (x_edge - b_i) / (b_{i+1} - b_i); 0 on a 1-point axis
  bool nan = false;      ///< the query is NaN: a lookup through this location is NaN
};

namespace table_detail {
/// One axis's interpolant as weights on its nodes (defined in table.cpp).
struct AxisWeights;
}  // namespace table_detail

class Table {
 public:
  static constexpr std::size_t kMaxDimensions = 4;

  /// Builds and validates a table (rules in the file comment); throws
  /// std::invalid_argument with a message naming `name`, the axis and index.
  Table(std::string name, std::vector<TableAxis> axes, std::vector<double> values);

  /// A 0-D table that returns `value` for the empty coordinate list.
  static Table constant(double value, std::string name = "constant");

  /// Interpolated value at x (x.size() == dimensions(), else
  /// std::invalid_argument); std::out_of_range on a kError axis.
  double operator()(std::span<const double> x) const;

  /// Convenience lookups; the number of arguments must equal dimensions().
  double at() const;
  double at(double x0) const;
  double at(double x0, double x1) const;
  double at(double x0, double x1, double x2) const;
  double at(double x0, double x1, double x2, double x3) const;

  /// Derivative of the interpolant along `axis` at x, from the right: the
  /// slope of the cell b_i <= x_axis < b_{i+1} (exact: the interpolant is
  /// linear along each axis within a cell). On a kCubic axis the derivative
  /// is continuous and left, right and central slopes are all the analytic
  /// derivative of the cubic (0 beyond a clamped end). At or beyond the upper end it is
  /// 0 under kClamp, the end cell's slope under kExtrapolate; below the lower
  /// end 0 (kClamp) or the first cell's slope (kExtrapolate). 0 on a
  /// 1-point axis. Other axes are interpolated as by operator(). NaN for a
  /// NaN coordinate (std::out_of_range under kError as operator() does).
  double right_slope(std::span<const double> x, std::size_t axis) const;
  /// The same from the left: the cell b_i < x_axis <= b_{i+1}.
  double left_slope(std::span<const double> x, std::size_t axis) const;
  /// (left_slope + right_slope) / 2: the limit of a central difference with a
  /// vanishing step. Inside a cell the cell's slope; at an interior
  /// breakpoint the mean of the two cells' slopes; at a clamped end half
  /// the end cell's slope.
  double central_slope(std::span<const double> x, std::size_t axis) const;

  /// Located lookups: the same numbers as operator(), right_slope and
  /// central_slope bit for bit, from locations of every axis (where[d] =
  /// locate(d, x_d), or the location of an axis for which same_axis holds).
  /// Cheaper when several tables share the locations: the lookup is then the
  /// corner blend alone (on a table with a cubic axis it is the full lookup;
  /// at_same_axes shares its weights among tables).
  /// locate() applies the axis's edge policy (std::out_of_range under kError);
  /// where.size() must equal dimensions() (std::invalid_argument otherwise).
  AxisLocation locate(std::size_t axis, double x) const;
  double at(std::span<const AxisLocation> where) const;
  double right_slope(std::span<const AxisLocation> where, std::size_t axis) const;
  double central_slope(std::span<const AxisLocation> where, std::size_t axis) const;
  /// Several tables with the same axes (same_axis on every axis, as the
  /// coefficients of one data file: the caller's part, checked only in
  /// debug builds) at one located point: out[k] = tables[k]->at(where), bit
  /// for bit, also its NaN and its std::out_of_range (naming tables[0]).
  /// All linear: the cell's corner offsets found once, then each table's
  /// corner blend. With a cubic axis: the weights of every axis (edge policy,
  /// search, cubic weights) computed once, from tables[0] at where[d].x, then
  /// each table's weighted sum, the arithmetic of its own at(). Tables whose
  /// axes differ from tables[0]'s in size or in all_linear() are looked up
  /// one by one.
  static void at_same_axes(std::span<const Table* const> tables, std::span<const AxisLocation> where,
                           std::span<double> out);
  /// Whether axis d of this table and axis other_d of `other` are the same
  /// (name, breakpoints, edge policy, interpolation), so a location on one
  /// serves the other.
  bool same_axis(std::size_t d, const Table& other, std::size_t other_d) const;
  /// The (D-1)-axis table of this one with its last axis held at `where`
  /// (where = locate(D-1, x), not NaN): the corner blend does the last axis
  /// first, so its first stage, done here once, leaves a table whose located
  /// lookup at the other axes is at(where of every axis), bit for bit (also
  /// with a cell and t of one-sided slope faces, t = 0 or 1). Axes 0..D-2 are
  /// this table's, so their locations serve both. Every axis linear
  /// (all_linear()) and D >= 1, else std::invalid_argument.
  Table last_axis_slice(const AxisLocation& where) const;
  /// Every axis interpolates linearly (kLinear, or kCubic on fewer than
  /// three breakpoints, which is the same blend): the fast corner blend.
  bool all_linear() const { return all_linear_; }

  const std::string& name() const { return name_; }
  std::size_t dimensions() const { return axes_.size(); }
  const TableAxis& axis(std::size_t i) const { return axes_.at(i); }
  const std::vector<TableAxis>& axes() const { return axes_; }
  /// Stored values, row-major, last axis fastest.
  const std::vector<double>& values() const { return values_; }

 private:
  double interpolate(const double* x, std::size_t n) const;
  /// The multilinear blend on D axes (every axis linear).
  template <std::size_t D>
  double interpolate_linear(const double* x) const;
  /// The corner blend of the cell with lower corner `base` (offset in values_)
  /// and local coordinates t (every axis linear).
  template <std::size_t D>
  double blend_cell(std::size_t base, const double* t) const;
  /// blend_cell on several tables of this table's shape.
  template <std::size_t D>
  void blend_cells(std::size_t base, const double* t, std::span<const Table* const> tables, double* out) const;
  /// blend_cell at located coordinates, axis `face` (if < D) at t = face_t instead.
  double blend_located(std::span<const AxisLocation> where, std::size_t face, double face_t) const;
  /// The cell of a one-sided slope along a linear axis at xa; none: the slope is 0.
  std::optional<std::size_t> slope_cell(std::size_t axis, double xa, bool right) const;
  /// Slope along a linear axis from located coordinates (right = true: from the right).
  double one_sided_slope_located(std::span<const AxisLocation> where, std::size_t axis, bool right) const;
  void check_located(std::span<const AxisLocation> where, std::size_t axis) const;
  /// The general tensor-product path (some axis cubic); derivative_axis <
  /// dimensions() differentiates along that axis instead. It is
  /// axis_weights, then contract_values.
  double interpolate_weighted(const double* x, std::size_t derivative_axis) const;
  /// The weights of every axis at the queries x (weights[0..D-1]), after the
  /// edge policy (std::out_of_range under kError); false when the look-up
  /// needs no sum, with its value in `decided` (NaN for a NaN query; for the
  /// derivative 0 beyond a clamped end and along a 1-point axis).
  bool axis_weights(const double* x, std::size_t derivative_axis, table_detail::AxisWeights* weights,
                    double& decided) const;
  /// The stored values summed with the weights of every axis.
  double contract_values(const table_detail::AxisWeights* weights) const;
  /// at_same_axes for tables of this table's layout with a cubic axis.
  void at_same_axes_weighted(std::span<const Table* const> tables, std::span<const AxisLocation> where,
                             std::span<double> out) const;
  /// The edge policy of axis d on the query xd (clamped in place under
  /// kClamp); false for a NaN query (the lookup is NaN), std::out_of_range
  /// outside the range under kError.
  bool apply_edge_policy(std::size_t d, double& xd) const;
  /// One-sided slope along `axis` (right = true: from the right).
  double one_sided_slope(std::span<const double> x, std::size_t axis, bool right) const;
  [[noreturn]] void throw_out_of_range(std::size_t axis, double x) const;
  friend class TableSlice;  // slope_cell: the faces of the held axis's slopes
  [[noreturn]] void throw_wrong_arity(std::size_t n) const;

  std::string name_;
  std::vector<TableAxis> axes_;
  std::vector<double> values_;
  /// [-] offset in values_ of one step along each axis (row-major strides).
  std::array<std::size_t, kMaxDimensions> stride_{};
  /// [-] offset from a cell's lower corner to its upper corner along each
  /// axis: the stride, or 0 on a 1-point axis (whose "upper" corner is then
  /// the lower one, blended with weight 0).
  std::array<std::size_t, kMaxDimensions> corner_step_{};
  bool all_linear_ = true;  ///< every axis kLinear: the fast corner blend
  /// The layout (number of axes, breakpoints per axis, all_linear_) packed
  /// into one word when it fits (fewer than 2^15 breakpoints per axis), else
  /// kNoLayoutKey: at_same_axes compares keys instead of the stride arrays.
  std::uint64_t layout_key_ = 0;
  static constexpr std::uint64_t kNoLayoutKey = ~std::uint64_t{0};
  /// [1/axis unit] per cubic axis (empty otherwise): node k's slope as weights
  /// on its three-node stencil (see table.cpp). From the breakpoints alone,
  /// so tables with the same axis have the same ones (at_same_axes).
  std::array<std::vector<std::array<double, 3>>, kMaxDimensions> slope_coefficients_{};
};

/// A table's look-ups with its last axis held at one coordinate (a control
/// surface at zero deflection, say): at(), right_slope() and central_slope()
/// along that axis of the full table there, bit for bit, from the locations
/// of the other axes alone. Built once (Table::last_axis_slice): the value
/// and the two faces of each one-sided slope's cell, so a look-up is a
/// (D-1)-axis corner blend instead of a D-axis one. Every axis linear, D >= 1
/// (std::invalid_argument otherwise, and for a NaN x); std::out_of_range as
/// locate() for x outside a kError axis.
class TableSlice {
 public:
  TableSlice(const Table& table, double x_last);

  /// [axis unit] the held coordinate of the last axis.
  double x_last() const { return x_last_; }
  /// The (D-1)-axis table of the values at x_last (for Table::at_same_axes).
  const Table& values() const { return value_; }
  /// where: locations of axes 0..D-2 (of the full table or of values()).
  /// = table.at(where, locate(D-1, x_last)).
  double at(std::span<const AxisLocation> where) const { return value_.at(where); }
  /// = table.right_slope(where, locate(D-1, x_last), D-1).
  double right_slope(std::span<const AxisLocation> where) const;
  /// = table.central_slope(where, locate(D-1, x_last), D-1).
  double central_slope(std::span<const AxisLocation> where) const;

 private:
  /// The interpolant on the two faces of a one-sided slope's cell and its
  /// width; absent where the slope is 0 (beyond a clamped end, 1-point axis).
  struct SlopeFaces {
    Table lower, upper;
    double width = 0.0;  ///< [last axis unit] b_{i+1} - b_i
  };
  static std::optional<SlopeFaces> slope_faces(const Table& table, double x_last, bool right);
  static double slope(const std::optional<SlopeFaces>& faces, std::span<const AxisLocation> where);

  double x_last_ = 0.0;
  Table value_;
  std::optional<SlopeFaces> right_, left_;
  /// x_last strictly inside a cell of a kLinear axis: the central slope is the right one.
  bool central_is_right_ = false;
};

}  // namespace rlvsim
