// Validates TableSlice and Table::last_axis_slice (a table with its last axis
// held at one coordinate) and the layout key of Table::at_same_axes. Both are
// faster routes to numbers the table already gives, so the truth is the
// table's own located lookup (tests/model/table_located_test.cpp checks that
// against the plain one), bit for bit: the slice must do the same
// floating-point operations in the same order. No tolerance (NaN == NaN).
//
// Random all-linear tables of 1 to 4 axes (some with one breakpoint, clamp
// and extrapolate, linear and 2-breakpoint "cubic" axes, which are linear),
// held inside a cell, exactly at breakpoints (where the one-sided slopes
// differ), at and beyond the ends; the other axes queried the same way and
// with NaN.

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

#include "model/table.h"
#include "tests/model/random_table.h"
#include "tests/same_bits.h"

namespace rlvsim {
namespace {

using test::random_coordinate;
using test::random_table;
using test::RandomCubicAxes;
using test::same_bits_or_both_nan;

}  // namespace

TEST_CASE("a slice's value and slopes equal the full table's located ones bit for bit") {
  std::mt19937_64 rng(20261213);
  int checked = 0;
  for (std::size_t dims = 1; dims <= 4; ++dims) {
    for (int k = 0; k < 60; ++k) {
      const Table t = random_table(rng, dims, RandomCubicAxes::kTwoBreakpoints, 0.1);
      const std::size_t last = dims - 1;
      for (int h = 0; h < 6; ++h) {
        const double x_last = random_coordinate(rng, t.axis(last).breakpoints, 0.0);
        const TableSlice slice(t, x_last);
        CHECK(slice.x_last() == x_last);
        CHECK(slice.values().dimensions() == dims - 1);
        for (int q = 0; q < 15; ++q) {
          std::vector<AxisLocation> where;
          for (std::size_t d = 0; d < last; ++d) where.push_back(t.locate(d, random_coordinate(rng, t.axis(d).breakpoints, 0.05)));
          std::vector<AxisLocation> full = where;
          full.push_back(t.locate(last, x_last));
          INFO("dims " << dims << " x_last " << x_last);
          CHECK(same_bits_or_both_nan(slice.at(where), t.at(full)));
          CHECK(same_bits_or_both_nan(slice.right_slope(where), t.right_slope(full, last)));
          CHECK(same_bits_or_both_nan(slice.central_slope(where), t.central_slope(full, last)));
          ++checked;
        }
      }
    }
  }
  CHECK(checked == 4 * 60 * 6 * 15);
}

TEST_CASE("last_axis_slice at a slope face gives the blend at t = 0 and t = 1 of that cell") {
  // 2 x 3 table, last axis {0, 1, 3}: the face t = 1 of cell 1 is the column at 3.
  const Table t("t", {TableAxis{"a", {0.0, 1.0}}, TableAxis{"b", {0.0, 1.0, 3.0}}}, {1.0, 2.0, 4.0, -1.0, 0.5, 7.0});
  AxisLocation face;
  face.cell = 1;
  face.t = 1.0;
  const Table upper = t.last_axis_slice(face);
  REQUIRE(upper.dimensions() == 1);
  CHECK(upper.values() == std::vector<double>{4.0, 7.0});
  CHECK(upper.axis(0).breakpoints == t.axis(0).breakpoints);
  face.t = 0.0;
  CHECK(t.last_axis_slice(face).values() == std::vector<double>{2.0, 0.5});
}

TEST_CASE("a slice needs an all-linear table with an axis and a coordinate it can locate") {
  const Table cubic("cubic", {TableAxis{"a", {0.0, 1.0, 2.0}, EdgePolicy::kClamp, TableInterpolation::kCubic}},
                    {0.0, 1.0, 4.0});
  CHECK_THROWS_AS(TableSlice(cubic, 0.5), std::invalid_argument);
  CHECK_THROWS_AS(TableSlice(Table::constant(1.0), 0.0), std::invalid_argument);
  const Table strict("strict", {TableAxis{"a", {0.0, 1.0}, EdgePolicy::kError}}, {0.0, 1.0});
  CHECK_THROWS_AS(TableSlice(strict, std::nan("")), std::invalid_argument);
  CHECK_THROWS_AS(TableSlice(strict, 1.5), std::out_of_range);
  // A 1-D table's slice is the 0-D table of its value there.
  const TableSlice s(strict, 0.25);
  CHECK(s.values().dimensions() == 0);
  CHECK(same_bits_or_both_nan(s.at({}), strict.at(0.25)));
  CHECK(same_bits_or_both_nan(s.central_slope({}), 1.0));  // (1 - 0) / (1 - 0) inside the cell
}

TEST_CASE("at_same_axes tells layouts apart by the breakpoint counts, also beyond the packed key") {
  // Same number of axes and of values (2 x 3 and 3 x 2): different layouts,
  // looked up one by one; and a 1-D table of 2^15 breakpoints, whose layout
  // does not fit the packed key (15 bits a count), compared in full.
  const Table a("a", {TableAxis{"x", {0.0, 1.0}}, TableAxis{"y", {0.0, 1.0, 2.0}}}, {0.0, 1.0, 2.0, 3.0, 4.0, 5.0});
  const Table b("b", {TableAxis{"x", {0.0, 1.0, 2.0}}, TableAxis{"y", {0.0, 1.0}}}, {5.0, 4.0, 3.0, 2.0, 1.0, 0.0});
  const std::array<AxisLocation, 2> where{a.locate(0, 0.3), a.locate(1, 1.6)};
  const std::array<const Table*, 2> pair{&a, &b};
  std::array<double, 2> out{};
  Table::at_same_axes(pair, where, out);
  CHECK(same_bits_or_both_nan(out[0], a.at(where)));
  CHECK(same_bits_or_both_nan(out[1], b.at(where)));

  const std::size_t n = std::size_t{1} << 15;
  std::vector<double> bp(n), v1(n), v2(n);
  for (std::size_t i = 0; i < n; ++i) {
    bp[i] = static_cast<double>(i);
    v1[i] = std::sin(0.01 * static_cast<double>(i));
    v2[i] = std::cos(0.01 * static_cast<double>(i));
  }
  const Table long1("long1", {TableAxis{"x", bp}}, v1), long2("long2", {TableAxis{"x", bp}}, v2);
  const std::array<AxisLocation, 1> at{long1.locate(0, 12345.6)};
  const std::array<const Table*, 2> longs{&long1, &long2};
  Table::at_same_axes(longs, at, out);
  CHECK(same_bits_or_both_nan(out[0], long1.at(12345.6)));
  CHECK(same_bits_or_both_nan(out[1], long2.at(12345.6)));
}

}  // namespace rlvsim
