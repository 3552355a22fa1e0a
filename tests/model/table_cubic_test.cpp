// Validates Table's cubic interpolation (TableInterpolation::kCubic): a
// cubic Hermite per cell with Bessel's three-point node slopes (de Boor, A
// Practical Guide to Splines, ch. IV).
//
// Truth, all closed-form:
//   - Bessel's slope at a node is the derivative of the parabola through the
//     node and its two neighbours (and at an end through the end node and the
//     next two), so for data sampled from a quadratic every node slope is the
//     quadratic's exact derivative; a cubic Hermite with exact values and
//     slopes of a quadratic is that quadratic. The interpolant therefore
//     reproduces any quadratic everywhere on the grid, on non-uniform grids
//     too, and its derivative (the slope API) is the quadratic's derivative.
//   - The tensor product reproduces products of such functions (a quadratic
//     in x times a quadratic in y), and a cubic axis next to a linear axis
//     reproduces q(x) (a + b y).
//   - At breakpoints the Hermite basis is (1, 0, 0, 0): stored values come back.
//   - C1: the one-sided derivatives at an interior breakpoint agree, for any
//     data (checked with random data and central differences on either side).
//   - Extrapolation continues linearly with the end node's value and slope.
// Tolerance: rounding only. The weights sum to 1 in exact arithmetic; a few
// tens of ulps of the largest magnitude involved (kRoundoff).
//
// Table::at_same_axes on tables with a cubic axis is a faster route to each
// table's own look-up, so the truth there is that look-up, bit for bit (no
// tolerance), also its NaN and its std::out_of_range message.

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/table.h"
#include "tests/model/random_table.h"
#include "tests/same_bits.h"

namespace rlvsim {
namespace {

constexpr double kRoundoff = 1e-13;

TableAxis cubic_axis(std::string name, std::vector<double> b, EdgePolicy edge = EdgePolicy::kClamp) {
  return TableAxis{std::move(name), std::move(b), edge, TableInterpolation::kCubic};
}

double quad_x(double x) { return 2.0 - 0.7 * x + 0.31 * x * x; }
double dquad_x(double x) { return -0.7 + 0.62 * x; }
double quad_y(double y) { return -1.0 + 0.2 * y - 0.045 * y * y; }

const std::vector<double> kX = {-1.0, 0.0, 0.5, 2.0, 2.3, 4.0, 7.5};  // non-uniform
const std::vector<double> kY = {0.0, 1.0, 3.0, 3.5, 6.0};

TEST_CASE("a cubic axis reproduces a quadratic everywhere on a non-uniform grid, with its derivative") {
  std::vector<double> values;
  for (double x : kX) values.push_back(quad_x(x));
  const Table table("q", {cubic_axis("x", kX)}, values);
  for (double x = -1.0; x <= 7.5; x += 0.0625) {
    CHECK(table.at(x) == doctest::Approx(quad_x(x)).epsilon(kRoundoff).scale(10.0));
    const std::vector<double> at{x};
    CHECK(table.central_slope(at, 0) == doctest::Approx(dquad_x(x)).epsilon(1e-12).scale(10.0));
    CHECK(table.left_slope(at, 0) == table.right_slope(at, 0));
  }
}

TEST_CASE("stored values come back at every breakpoint of a cubic axis") {
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::vector<double> values;
  for (std::size_t i = 0; i < kX.size(); ++i) values.push_back(u(engine));
  const Table table("random", {cubic_axis("x", kX)}, values);
  for (std::size_t i = 0; i < kX.size(); ++i) CHECK(table.at(kX[i]) == doctest::Approx(values[i]).epsilon(kRoundoff));
}

TEST_CASE("a cubic axis is C1 at interior breakpoints for arbitrary data") {
  std::mt19937_64 engine(11);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::vector<double> values;
  for (std::size_t i = 0; i < kX.size(); ++i) values.push_back(u(engine));
  const Table table("random", {cubic_axis("x", kX)}, values);
  const double h = 1e-6;
  for (std::size_t i = 1; i + 1 < kX.size(); ++i) {
    const double b = kX[i];
    // One-sided central differences just below and just above the breakpoint.
    const double below = (table.at(b - h) - table.at(b - 3.0 * h)) / (2.0 * h);
    const double above = (table.at(b + 3.0 * h) - table.at(b + h)) / (2.0 * h);
    CHECK(below == doctest::Approx(above).epsilon(1e-4).scale(1.0));
    const std::vector<double> at{b};
    CHECK(table.central_slope(at, 0) == doctest::Approx(0.5 * (below + above)).epsilon(1e-4).scale(1.0));
  }
  // Linear interpolation of the same data has a kink there: the check above can fail.
  const Table linear("random linear", {TableAxis{"x", kX, EdgePolicy::kClamp}}, values);
  const double b = kX[3];
  const double below = (linear.at(b - h) - linear.at(b - 3.0 * h)) / (2.0 * h);
  const double above = (linear.at(b + 3.0 * h) - linear.at(b + h)) / (2.0 * h);
  CHECK(std::abs(below - above) > 1e-3);
}

TEST_CASE("a 2-D cubic table reproduces a product of quadratics; a cubic-linear table q(x) (a + b y)") {
  std::vector<double> values, mixed;
  for (double x : kX) {
    for (double y : kY) {
      values.push_back(quad_x(x) * quad_y(y));
      mixed.push_back(quad_x(x) * (0.5 + 0.25 * y));
    }
  }
  const Table table("qq", {cubic_axis("x", kX), cubic_axis("y", kY)}, values);
  const Table half("ql", {cubic_axis("x", kX), TableAxis{"y", kY, EdgePolicy::kClamp}}, mixed);
  for (double x = -1.0; x <= 7.5; x += 0.37) {
    for (double y = 0.0; y <= 6.0; y += 0.29) {
      CHECK(table.at(x, y) == doctest::Approx(quad_x(x) * quad_y(y)).epsilon(kRoundoff).scale(10.0));
      CHECK(half.at(x, y) == doctest::Approx(quad_x(x) * (0.5 + 0.25 * y)).epsilon(kRoundoff).scale(10.0));
      const std::vector<double> at{x, y};
      CHECK(table.central_slope(at, 0) == doctest::Approx(dquad_x(x) * quad_y(y)).epsilon(1e-12).scale(10.0));
      // The linear axis keeps its cell slope, exact for a linear law (inside the
      // range: at a clamped end the linear central slope is half the cell's, table.h).
      if (y > 0.0) CHECK(half.central_slope(at, 1) == doctest::Approx(quad_x(x) * 0.25).epsilon(1e-12).scale(10.0));
    }
  }
}

TEST_CASE("a 3-D table with a 3-breakpoint cubic axis reproduces a product of quadratics") {
  const std::vector<double> z = {0.0, 0.4, 1.0};
  auto qz = [](double v) { return 1.0 + v - 2.0 * v * v; };
  std::vector<double> values;
  for (double x : kX)
    for (double y : kY)
      for (double w : z) values.push_back(quad_x(x) * quad_y(y) * qz(w));
  const Table table("qqq", {cubic_axis("x", kX), cubic_axis("y", kY), cubic_axis("z", z)}, values);
  for (double x = -1.0; x <= 7.5; x += 1.13)
    for (double y = 0.0; y <= 6.0; y += 0.71)
      for (double w = 0.0; w <= 1.0; w += 0.123)
        CHECK(table.at(x, y, w) == doctest::Approx(quad_x(x) * quad_y(y) * qz(w)).epsilon(kRoundoff).scale(10.0));
}

TEST_CASE("a 2-breakpoint cubic axis is the linear blend") {
  const Table cubic("c", {cubic_axis("x", {0.0, 2.0})}, {1.0, 5.0});
  for (double x = 0.0; x <= 2.0; x += 0.125) CHECK(cubic.at(x) == doctest::Approx(1.0 + 2.0 * x));
}

TEST_CASE("beyond the ends: clamp holds the end value with zero slope, extrapolate continues linearly") {
  std::vector<double> values;
  for (double x : kX) values.push_back(quad_x(x));
  const Table clamped("c", {cubic_axis("x", kX)}, values);
  const Table extrapolated("e", {cubic_axis("x", kX, EdgePolicy::kExtrapolate)}, values);
  CHECK(clamped.at(-3.0) == doctest::Approx(quad_x(-1.0)));
  CHECK(clamped.at(9.0) == doctest::Approx(quad_x(7.5)));
  CHECK(clamped.central_slope(std::vector<double>{9.0}, 0) == 0.0);
  // The end slopes are exact for a quadratic, so the continuation is its tangent.
  CHECK(extrapolated.at(-3.0) == doctest::Approx(quad_x(-1.0) - 2.0 * dquad_x(-1.0)));
  CHECK(extrapolated.at(9.0) == doctest::Approx(quad_x(7.5) + 1.5 * dquad_x(7.5)));
  CHECK(extrapolated.central_slope(std::vector<double>{9.0}, 0) == doctest::Approx(dquad_x(7.5)));
  const Table errors("err", {cubic_axis("x", kX, EdgePolicy::kError)}, values);
  CHECK_THROWS_AS(errors.at(8.0), std::out_of_range);
  CHECK(std::isnan(clamped.at(std::nan(""))));
}

/// The axes with an edge policy drawn from all three on each (a 1-point axis stays clamped, table.h).
std::vector<TableAxis> with_any_edge(std::vector<TableAxis> axes, std::mt19937_64& rng) {
  constexpr std::array<EdgePolicy, 3> kEdges = {EdgePolicy::kClamp, EdgePolicy::kError, EdgePolicy::kExtrapolate};
  for (TableAxis& a : axes) {
    if (a.breakpoints.size() > 1) a.edge = kEdges[rng() % kEdges.size()];
  }
  return axes;
}

/// The what() of the std::out_of_range that f throws, "" if it returns.
template <class F>
std::string out_of_range_of(F&& f) {
  try {
    f();
  } catch (const std::out_of_range& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("at_same_axes on tables with cubic axes gives each table's own look-up bit for bit") {
  std::mt19937_64 rng(20260214);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  int compared = 0, thrown = 0, nan = 0, mixed = 0;
  for (std::size_t dims = 1; dims <= 4; ++dims) {
    for (int k = 0; k < 60; ++k) {
      // Each axis of 3 or more breakpoints cubic with chance 1/2: cubic and mixed cubic-linear tables.
      const Table shape = test::random_table(rng, dims, test::RandomCubicAxes::kThreeOrMoreBreakpoints);
      if (shape.all_linear()) continue;  // the corner blend: table_located_test
      bool has_linear = false;
      for (const TableAxis& a : shape.axes()) has_linear = has_linear || a.interpolation == TableInterpolation::kLinear;
      mixed += has_linear ? 1 : 0;
      const std::vector<TableAxis> axes = with_any_edge(shape.axes(), rng);
      std::vector<Table> tables;
      const std::size_t count = 1 + rng() % 5;
      for (std::size_t m = 0; m < count; ++m) {
        std::vector<double> values(shape.values().size());
        for (double& v : values) v = u(rng);
        tables.emplace_back("t" + std::to_string(m), axes, values);
      }
      std::vector<const Table*> pointers;
      for (const Table& t : tables) pointers.push_back(&t);
      for (int q = 0; q < 40; ++q) {
        std::vector<double> x;
        for (const TableAxis& a : axes) x.push_back(test::random_coordinate(rng, a.breakpoints, 0.05));
        // Truth: each table's own look-up (the first to throw is t0's).
        std::vector<double> own(count);
        const std::string own_error = out_of_range_of([&] {
          for (std::size_t m = 0; m < count; ++m) own[m] = tables[m](x);
        });
        // From bare coordinates (a location with x alone): at_same_axes applies
        // the edge policy itself, axis by axis as at(x) does.
        std::vector<double> bare(count, 7.0);
        const std::string bare_error = out_of_range_of([&] {
          std::vector<AxisLocation> where(dims);
          for (std::size_t d = 0; d < dims; ++d) where[d].x = x[d];
          Table::at_same_axes(pointers, where, bare);
        });
        CHECK(bare_error == own_error);
        // Located as a caller does: locate() applies each axis's edge policy by
        // itself, so it throws also where an earlier NaN axis makes at(x) NaN.
        std::vector<AxisLocation> where;
        const std::string locate_error = out_of_range_of([&] {
          for (std::size_t d = 0; d < dims; ++d) where.push_back(tables[0].locate(d, x[d]));
        });
        std::vector<double> located(count, 7.0);
        if (locate_error.empty()) {
          CHECK(own_error.empty());
          Table::at_same_axes(pointers, where, located);
        } else {
          CHECK((locate_error == own_error || (own_error.empty() && std::isnan(own[0]))));
        }
        if (!own_error.empty()) {
          CHECK(own_error.find("table 't0'") == 0);
          ++thrown;
          continue;
        }
        nan += std::isnan(own[0]) ? 1 : 0;
        for (std::size_t m = 0; m < count; ++m) {
          INFO("dims " << dims << " table " << m << ": own " << own[m] << " located " << located[m] << " bare "
                       << bare[m]);
          CHECK(test::same_bits(bare[m], own[m]));
          if (locate_error.empty()) CHECK(test::same_bits(located[m], own[m]));
          ++compared;
        }
      }
    }
  }
  // The random draws reach every case (counts of this seed; a failure here means the draws changed).
  CHECK(compared > 5000);
  CHECK(thrown > 100);
  CHECK(nan > 50);
  CHECK(mixed > 20);
}

TEST_CASE("at_same_axes with cubic axes throws std::out_of_range naming the first table under edge policy error") {
  std::vector<double> a, b;
  for (double x : kX) {
    a.push_back(quad_x(x));
    b.push_back(-quad_x(x));
  }
  const Table first("first", {cubic_axis("x", kX, EdgePolicy::kError)}, a);
  const Table second("second", {cubic_axis("x", kX, EdgePolicy::kError)}, b);
  const std::array<const Table*, 2> both{&first, &second};
  std::array<double, 2> out{};
  for (const double x : {-1.5, 8.0, std::nan("")}) {
    std::array<AxisLocation, 1> where{};
    where[0].x = x;
    CHECK_THROWS_WITH_AS(Table::at_same_axes(both, where, out), doctest::Contains("table 'first'"), std::out_of_range);
    CHECK_THROWS_AS(first.locate(0, x), std::out_of_range);
  }
  // At the ends and inside: the values, each table's own.
  for (const double x : {-1.0, 0.7, 7.5}) {
    const std::array<AxisLocation, 1> where{first.locate(0, x)};
    Table::at_same_axes(both, where, out);
    CHECK(test::same_bits(out[0], first.at(x)));
    CHECK(test::same_bits(out[1], second.at(x)));
  }
}

TEST_CASE("interpolation words parse and print both ways") {
  CHECK(parse_table_interpolation("linear") == TableInterpolation::kLinear);
  CHECK(parse_table_interpolation("cubic") == TableInterpolation::kCubic);
  CHECK(to_string(TableInterpolation::kCubic) == "cubic");
  CHECK_THROWS_WITH_AS(parse_table_interpolation("spline"), doctest::Contains("linear, cubic"), std::invalid_argument);
}

}  // namespace
}  // namespace rlvsim
