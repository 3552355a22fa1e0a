// Validates Table, the shared multilinear interpolator.
//
// Truth: multilinear interpolation is exact for any function that is linear in
// each variable separately (a + b x + c y + d x y in 2-D and the 3-D/4-D
// analogues with every product of distinct variables), so tables sampled from
// such functions on non-uniform grids must reproduce them at arbitrary points;
// at breakpoints the weights are exactly 0 and 1, so stored values must come
// back bit for bit; outside the grid the edge policies have closed-form
// answers (end value, exception, continued linear law). The error messages are
// checked for the names a user needs to find the bad entry.
//
// Tolerance: the only error is floating-point rounding of the 2^D - 1 blends
// and of the local coordinates, a few ulps of the largest magnitude involved;
// kRoundoff allows 64 ulps of the function's magnitude.

#include "model/table.h"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace rlvsim {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
/// [-] relative; rounding of at most 2^4 - 1 blends plus the local coordinates
/// is a few ulps, 64 ulps leaves margin without hiding a wrong cell or weight.
constexpr double kRoundoff = 64.0 * kEps;

// Non-uniform, partly negative grids (arbitrary test choices).
const std::vector<double> kGridX = {-2.0, -0.5, 0.0, 0.3, 1.7, 4.0};
const std::vector<double> kGridY = {0.0, 0.25, 1.0, 3.5};
const std::vector<double> kGridZ = {-1.0, 2.0, 2.5};
const std::vector<double> kGridW = {10.0, 11.0, 15.0, 16.5, 30.0};

// Multilinear test functions: every monomial is a product of distinct
// variables, each to the first power (coefficients are arbitrary).
double f1(double x) { return 1.5 - 2.25 * x; }
double f2(double x, double y) { return 1.0 + 2.0 * x - 3.0 * y + 0.5 * x * y; }
double f3(double x, double y, double z) {
  return 0.5 + x - 2.0 * y + 3.0 * z + 0.25 * x * y - 1.5 * x * z + 0.75 * y * z -
         0.125 * x * y * z;
}
double f4(double x, double y, double z, double w) {
  return f3(x, y, z) + w * (0.1 - 0.2 * x + 0.3 * y - 0.4 * z + 0.05 * x * y + 0.06 * x * z -
                            0.07 * y * z + 0.01 * x * y * z);
}

std::vector<double> sample1() {
  std::vector<double> v;
  for (double x : kGridX) v.push_back(f1(x));
  return v;
}
std::vector<double> sample2() {
  std::vector<double> v;
  for (double x : kGridX)
    for (double y : kGridY) v.push_back(f2(x, y));
  return v;
}
std::vector<double> sample3() {
  std::vector<double> v;
  for (double x : kGridX)
    for (double y : kGridY)
      for (double z : kGridZ) v.push_back(f3(x, y, z));
  return v;
}
std::vector<double> sample4() {
  std::vector<double> v;
  for (double x : kGridX)
    for (double y : kGridY)
      for (double z : kGridZ)
        for (double w : kGridW) v.push_back(f4(x, y, z, w));
  return v;
}

TableAxis axis(std::string name, std::vector<double> b, EdgePolicy edge = EdgePolicy::kClamp) {
  return TableAxis{std::move(name), std::move(b), edge};
}

/// Uniform draw inside [grid.front(), grid.back()].
double draw(std::mt19937_64& rng, const std::vector<double>& grid) {
  return std::uniform_real_distribution<double>(grid.front(), grid.back())(rng);
}

std::string message_of_invalid(const std::string& name, std::vector<TableAxis> axes,
                               std::vector<double> values) {
  try {
    Table table(name, std::move(axes), std::move(values));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

constexpr int kSamples = 2000;  // random points per dimension; fixed seed

}  // namespace

TEST_CASE("a 1-D table reproduces a linear function anywhere inside its grid") {
  const Table table("f1", {axis("x", kGridX)}, sample1());
  CHECK(table.dimensions() == 1);
  std::mt19937_64 rng(1);
  for (int k = 0; k < kSamples; ++k) {
    const double x = draw(rng, kGridX);
    CHECK(table.at(x) == doctest::Approx(f1(x)).epsilon(kRoundoff).scale(10.0));
  }
}

TEST_CASE("a 2-D table reproduces a bilinear function anywhere inside its grid") {
  const Table table("f2", {axis("x", kGridX), axis("y", kGridY)}, sample2());
  std::mt19937_64 rng(2);
  for (int k = 0; k < kSamples; ++k) {
    const double x = draw(rng, kGridX);
    const double y = draw(rng, kGridY);
    const std::vector<double> point = {x, y};
    CHECK(table.at(x, y) == doctest::Approx(f2(x, y)).epsilon(kRoundoff).scale(20.0));
    CHECK(table(point) == table.at(x, y));
  }
}

TEST_CASE("a 3-D table reproduces a trilinear function anywhere inside its grid") {
  const Table table("f3", {axis("x", kGridX), axis("y", kGridY), axis("z", kGridZ)},
                    sample3());
  std::mt19937_64 rng(3);
  for (int k = 0; k < kSamples; ++k) {
    const double x = draw(rng, kGridX);
    const double y = draw(rng, kGridY);
    const double z = draw(rng, kGridZ);
    CHECK(table.at(x, y, z) == doctest::Approx(f3(x, y, z)).epsilon(kRoundoff).scale(50.0));
  }
}

TEST_CASE("a 4-D table reproduces a quadrilinear function anywhere inside its grid") {
  const Table table(
      "f4", {axis("x", kGridX), axis("y", kGridY), axis("z", kGridZ), axis("w", kGridW)},
      sample4());
  CHECK(table.dimensions() == 4);
  std::mt19937_64 rng(4);
  for (int k = 0; k < kSamples; ++k) {
    const double x = draw(rng, kGridX);
    const double y = draw(rng, kGridY);
    const double z = draw(rng, kGridZ);
    const double w = draw(rng, kGridW);
    CHECK(table.at(x, y, z, w) ==
          doctest::Approx(f4(x, y, z, w)).epsilon(kRoundoff).scale(200.0));
  }
}

TEST_CASE("every stored value comes back bit for bit at its breakpoints") {
  // Values that are not multilinear, so only exact weights 0 and 1 can return
  // them unchanged; includes the last breakpoint of every axis (t = 1).
  std::vector<double> values;
  for (std::size_t k = 0; k < kGridX.size() * kGridY.size() * kGridZ.size(); ++k) {
    values.push_back(std::sin(0.7 * static_cast<double>(k)) * 1e3 + 0.1);
  }
  for (EdgePolicy edge : {EdgePolicy::kClamp, EdgePolicy::kError, EdgePolicy::kExtrapolate}) {
    const Table table("exact",
                      {axis("x", kGridX, edge), axis("y", kGridY, edge), axis("z", kGridZ, edge)},
                      values);
    std::size_t k = 0;
    for (double x : kGridX)
      for (double y : kGridY)
        for (double z : kGridZ) CHECK(table.at(x, y, z) == values[k++]);
  }
}

TEST_CASE("equal neighbouring values give that value exactly between them") {
  // A constant 2-D table (e.g. an isothermal layer, a flat thrust plateau):
  // every blend of equal values must return the value, not one ulp off.
  const double value = 216.65;  // arbitrary, not exactly representable
  const Table table("flat", {axis("x", kGridX), axis("y", kGridY)},
                    std::vector<double>(kGridX.size() * kGridY.size(), value));
  std::mt19937_64 rng(5);
  for (int k = 0; k < kSamples; ++k) {
    CHECK(table.at(draw(rng, kGridX), draw(rng, kGridY)) == value);
  }
}

TEST_CASE("a clamped axis holds the end value outside the grid") {
  const Table table("f2", {axis("x", kGridX, EdgePolicy::kClamp), axis("y", kGridY)}, sample2());
  // Below x = -2 and above x = 4 (grid ends) the value is that at the end.
  CHECK(table.at(-100.0, 0.5) == doctest::Approx(f2(-2.0, 0.5)).epsilon(kRoundoff).scale(20.0));
  CHECK(table.at(100.0, 0.5) == doctest::Approx(f2(4.0, 0.5)).epsilon(kRoundoff).scale(20.0));
  // Both axes out: the corner value, exactly (it is a stored value).
  CHECK(table.at(100.0, 100.0) == f2(4.0, 3.5));
  CHECK(table.at(-100.0, -100.0) == f2(-2.0, 0.0));
}

TEST_CASE("an error axis throws out_of_range naming the table, the axis and the value") {
  const Table table("CL_basic",
                    {axis("mach", kGridX, EdgePolicy::kClamp),
                     axis("alpha_deg", kGridY, EdgePolicy::kError)},
                    sample2());
  // The ends themselves are inside.
  CHECK_NOTHROW(table.at(0.0, 0.0));
  CHECK_NOTHROW(table.at(0.0, 3.5));
  CHECK_THROWS_AS(table.at(0.0, -0.001), std::out_of_range);
  CHECK_THROWS_AS(table.at(0.0, std::numeric_limits<double>::quiet_NaN()), std::out_of_range);
  try {
    table.at(0.0, 4.25);
    FAIL("expected std::out_of_range");
  } catch (const std::out_of_range& e) {
    const std::string what = e.what();
    CHECK(contains(what, "CL_basic"));
    CHECK(contains(what, "alpha_deg"));
    CHECK(contains(what, "4.25"));
    CHECK(contains(what, "[0, 3.5]"));
  }
  // The clamped axis still clamps.
  CHECK_NOTHROW(table.at(-50.0, 1.0));
}

TEST_CASE("an extrapolating axis continues the end cell's linear law") {
  const Table table("f2",
                    {axis("x", kGridX, EdgePolicy::kExtrapolate),
                     axis("y", kGridY, EdgePolicy::kExtrapolate)},
                    sample2());
  // f2 is bilinear everywhere, so the continued end-cell law is f2 itself.
  for (double x : {-7.0, -2.5, 4.5, 12.0}) {
    for (double y : {-3.0, 0.5, 9.0}) {
      CHECK(table.at(x, y) == doctest::Approx(f2(x, y)).epsilon(kRoundoff).scale(100.0));
    }
  }
}

TEST_CASE("a NaN query returns NaN on clamped and extrapolating axes") {
  const Table clamp("f1", {axis("x", kGridX, EdgePolicy::kClamp)}, sample1());
  const Table extrapolate("f1", {axis("x", kGridX, EdgePolicy::kExtrapolate)}, sample1());
  CHECK(std::isnan(clamp.at(std::numeric_limits<double>::quiet_NaN())));
  CHECK(std::isnan(extrapolate.at(std::numeric_limits<double>::quiet_NaN())));
}

TEST_CASE("a single-breakpoint clamped axis makes the table constant along it") {
  // Like the one-value "dummy" axis of the Shuttle aero tables.
  std::vector<double> values;
  for (double x : kGridX) values.push_back(f1(x));
  const Table table("dummy", {axis("x", kGridX), axis("dummy", {1.0})}, values);
  for (double d : {-5.0, 1.0, 7.0}) {
    CHECK(table.at(0.3, d) == f1(0.3));  // 0.3 is a breakpoint: exact
    CHECK(table.at(1.0, d) == doctest::Approx(f1(1.0)).epsilon(kRoundoff).scale(10.0));
  }
  const std::string what =
      message_of_invalid("dummy", {axis("x", kGridX), axis("dummy", {1.0}, EdgePolicy::kError)},
                         values);
  CHECK(contains(what, "dummy"));
  CHECK(contains(what, "single breakpoint"));
}

TEST_CASE("a constant table has no axes and returns its value") {
  const Table table = Table::constant(42.5);
  CHECK(table.dimensions() == 0);
  CHECK(table.at() == 42.5);
  CHECK(table(std::span<const double>{}) == 42.5);
  CHECK_THROWS_AS(table.at(1.0), std::invalid_argument);
}

TEST_CASE("calling with the wrong number of coordinates is an error naming the axes") {
  const Table table("f2", {axis("x", kGridX), axis("y", kGridY)}, sample2());
  CHECK_THROWS_AS(table.at(1.0), std::invalid_argument);
  CHECK_THROWS_AS(table.at(1.0, 2.0, 3.0), std::invalid_argument);
  try {
    table.at(1.0);
  } catch (const std::invalid_argument& e) {
    CHECK(contains(e.what(), "f2"));
    CHECK(contains(e.what(), "x, y"));
  }
}

TEST_CASE("non-monotonic breakpoints are rejected with the table, axis and index") {
  const std::string what = message_of_invalid(
      "thrust", {axis("t_s", {0.0, 1.0, 3.0, 2.0, 5.0})}, {1.0, 2.0, 3.0, 4.0, 5.0});
  CHECK(contains(what, "thrust"));
  CHECK(contains(what, "t_s"));
  CHECK(contains(what, "index 3"));
  // A repeated breakpoint is not strictly increasing either.
  const std::string repeated =
      message_of_invalid("thrust", {axis("t_s", {0.0, 1.0, 1.0})}, {1.0, 2.0, 3.0});
  CHECK(contains(repeated, "index 2"));
  // On the second axis of a 2-D table.
  const std::string second = message_of_invalid(
      "CL", {axis("mach", {0.0, 1.0}), axis("alpha", {5.0, 4.0})}, {1.0, 2.0, 3.0, 4.0});
  CHECK(contains(second, "axis 1 'alpha'"));
  CHECK(contains(second, "index 1"));
}

TEST_CASE("NaN or infinite breakpoints and values are rejected with their position") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::string bad_breakpoint =
      message_of_invalid("t", {axis("x", {0.0, nan, 2.0})}, {1.0, 2.0, 3.0});
  CHECK(contains(bad_breakpoint, "axis 0 'x'"));
  CHECK(contains(bad_breakpoint, "breakpoint 1"));
  CHECK(contains(bad_breakpoint, "nan"));
  const std::string bad_value = message_of_invalid(
      "CD", {axis("mach", {0.0, 1.0}), axis("alpha", {0.0, 1.0, 2.0})},
      {1.0, 2.0, 3.0, 4.0, inf, 6.0});
  CHECK(contains(bad_value, "CD"));
  CHECK(contains(bad_value, "mach index 1"));
  CHECK(contains(bad_value, "alpha index 1"));
  CHECK(contains(bad_value, "inf"));
}

TEST_CASE("a value count that does not match the grid is rejected with both sizes") {
  const std::string what =
      message_of_invalid("CM", {axis("mach", {0.0, 1.0, 2.0}), axis("alpha", {0.0, 1.0})},
                         {1.0, 2.0, 3.0, 4.0, 5.0});
  CHECK(contains(what, "CM"));
  CHECK(contains(what, "5 values"));
  CHECK(contains(what, "mach (3) x alpha (2)"));
  CHECK(contains(what, "need 6"));
}

TEST_CASE("empty axes and more than four axes are rejected") {
  CHECK(contains(message_of_invalid("e", {axis("x", {})}, {}), "no breakpoints"));
  std::vector<TableAxis> five(5, axis("x", {0.0, 1.0}));
  CHECK(contains(message_of_invalid("big", five, std::vector<double>(32, 1.0)), "at most 4"));
}

TEST_CASE("edge policy words parse and print both ways") {
  for (EdgePolicy edge : {EdgePolicy::kClamp, EdgePolicy::kError, EdgePolicy::kExtrapolate}) {
    CHECK(parse_edge_policy(to_string(edge)) == edge);
  }
  CHECK_THROWS_WITH_AS(parse_edge_policy("hold"),
                       "edge policy: expected one of clamp, error, extrapolate, got \"hold\"",
                       std::invalid_argument);
}

}  // namespace rlvsim

namespace rlvsim {
namespace {

// Slopes along one axis. Truth: for f = a + b x + c y + d x y sampled on the
// grid, the slope along x in any cell is b + d y exactly (the interpolant is
// f itself); for a function with a kink at a breakpoint, the one-sided slopes
// are those of the two cells and the central slope their mean; beyond a
// clamped end the function is flat.
TEST_CASE("right, left and central slopes are the cell slopes of the interpolant") {
  const auto f = [](double x, double y) { return 0.7 - 1.3 * x + 0.4 * y + 2.1 * x * y; };
  std::vector<double> v;
  for (double x : kGridX) {
    for (double y : kGridY) v.push_back(f(x, y));
  }
  const Table bilinear("bilinear", {{"x", kGridX}, {"y", kGridY}}, v);
  for (double x : {-1.7, -0.2, 0.0, 0.3, 1.0, 3.9}) {
    for (double y : {0.1, 0.6, 2.2}) {
      const std::array<double, 2> p{x, y};
      CHECK(bilinear.right_slope(p, 0) == doctest::Approx(-1.3 + 2.1 * y).epsilon(1e-12));
      CHECK(bilinear.left_slope(p, 0) == doctest::Approx(-1.3 + 2.1 * y).epsilon(1e-12));
      CHECK(bilinear.central_slope(p, 1) == doctest::Approx(0.4 + 2.1 * x).epsilon(1e-12));
    }
  }
  // |x| on {-1, 0, 2}: slopes -1 and +1, kink at 0; clamped outside.
  const Table kink("kink", {{"x", {-1.0, 0.0, 2.0}}}, {1.0, 0.0, 2.0});
  const std::array<double, 1> at0{0.0}, mid{1.0}, low{-1.0}, beyond{3.0};
  CHECK(kink.right_slope(at0, 0) == 1.0);
  CHECK(kink.left_slope(at0, 0) == -1.0);
  CHECK(kink.central_slope(at0, 0) == 0.0);
  CHECK(kink.central_slope(mid, 0) == 1.0);
  CHECK(kink.right_slope(low, 0) == -1.0);
  CHECK(kink.left_slope(low, 0) == 0.0);      // flat below the clamped end
  CHECK(kink.central_slope(low, 0) == -0.5);  // half the end cell's slope
  CHECK(kink.central_slope(beyond, 0) == 0.0);
  const Table extrapolated("kink", {{"x", {-1.0, 0.0, 2.0}, EdgePolicy::kExtrapolate}}, {1.0, 0.0, 2.0});
  CHECK(extrapolated.central_slope(beyond, 0) == 1.0);
  const std::array<double, 1> nan{std::numeric_limits<double>::quiet_NaN()};
  CHECK(std::isnan(kink.central_slope(nan, 0)));
}

}  // namespace
}  // namespace rlvsim
