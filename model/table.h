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
// Lookup is const, allocation-free and keeps no cache (no "last index"), so a
// Table may be shared by many threads and called from a pure right-hand side.
// Cost: one search per axis (a branchless count of the breakpoints below the
// query on axes of up to 32 breakpoints, a binary search on longer ones) plus
// 2^D - 1 linear blends.

#include <array>
#include <cstddef>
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

/// One axis of a Table.
struct TableAxis {
  std::string name;                 ///< axis name with its unit, e.g. "mach" or "alpha_rad"
  std::vector<double> breakpoints;  ///< [axis unit] strictly increasing
  EdgePolicy edge = EdgePolicy::kClamp;
};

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
  /// linear along each axis within a cell). At or beyond the upper end it is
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

  const std::string& name() const { return name_; }
  std::size_t dimensions() const { return axes_.size(); }
  const TableAxis& axis(std::size_t i) const { return axes_.at(i); }
  const std::vector<TableAxis>& axes() const { return axes_; }
  /// Stored values, row-major, last axis fastest.
  const std::vector<double>& values() const { return values_; }

 private:
  double interpolate(const double* x, std::size_t n) const;
  /// One-sided slope along `axis` (right = true: from the right).
  double one_sided_slope(std::span<const double> x, std::size_t axis, bool right) const;
  [[noreturn]] void throw_out_of_range(std::size_t axis, double x) const;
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
};

}  // namespace rlvsim
