// Checks the named state layout: blocks are laid out in declaration order,
// looked up by name, unknown names and duplicates fail at start-up with a
// message naming the block, and non-finite components are reported by name.
// Truth: the definition of the layout (offsets are running sums of sizes).

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "model/state_layout.h"

using rlvsim::StateLayout;

TEST_CASE("blocks are laid out in declaration order and found by name") {
  StateLayout layout;
  const auto r = layout.add_block("position_eci", 3, "m", 1e-4);
  const auto q = layout.add_block("q_eci_to_body", 4, "1", 1e-10);
  const auto m = layout.add_block("mass", 1, "kg", 1e-6);
  CHECK(layout.size() == 8);
  CHECK(r.offset == 0);
  CHECK(q.offset == 3);
  CHECK(m.offset == 7);
  CHECK(layout.block("mass").offset == 7);
  const auto tol = layout.absolute_tolerances();
  CHECK(tol[2] == 1e-4);
  CHECK(tol[5] == 1e-10);
  CHECK(layout.component_names()[4] == "q_eci_to_body[1]");
  CHECK(layout.component_names()[7] == "mass");
  std::vector<double> y(8, 0.0);
  q.vec<4>(std::span<double>(y)) << 1, 2, 3, 4;
  CHECK(y[3] == 1);
  CHECK(y[6] == 4);
}

TEST_CASE("an unknown block name fails and names the blocks that exist") {
  StateLayout layout;
  layout.add_block("mass", 1, "kg", 1e-6);
  try {
    layout.block("masss");
    FAIL("expected an exception");
  } catch (const std::out_of_range& e) {
    CHECK(std::string(e.what()).find("masss") != std::string::npos);
    CHECK(std::string(e.what()).find("mass)") != std::string::npos);
  }
}

TEST_CASE("a duplicate block, an empty block or a bad tolerance is rejected") {
  StateLayout layout;
  layout.add_block("mass", 1, "kg", 1e-6);
  CHECK_THROWS_AS(layout.add_block("mass", 1, "kg", 1e-6), std::invalid_argument);
  CHECK_THROWS_AS(layout.add_block("x", 0, "kg", 1e-6), std::invalid_argument);
  CHECK_THROWS_AS(layout.add_block("y", 1, "kg", 0.0), std::invalid_argument);
}

TEST_CASE("the first non-finite component is reported by block and index") {
  StateLayout layout;
  layout.add_block("position_eci", 3, "m", 1e-4);
  layout.add_block("omega_body", 3, "rad/s", 1e-10);
  std::vector<double> y(6, 1.0);
  CHECK(layout.first_non_finite(y).empty());
  y[5] = std::numeric_limits<double>::quiet_NaN();
  CHECK(layout.first_non_finite(y) == "omega_body[2] is nan");
}

TEST_CASE("absolute tolerances are set by block name or by a prefix with a star") {
  StateLayout layout;
  layout.add_block("position_eci", 3, "m", 1e-4);
  layout.add_block("actuator_fin_1", 2, "rad, rad/s", 1e-9);
  layout.add_block("actuator_fin_2", 2, "rad, rad/s", 1e-9);
  CHECK(layout.set_absolute_tolerance("actuator_*", 1e-6) == 2);
  CHECK(layout.set_absolute_tolerance("position_eci", 1e-3) == 1);
  CHECK(layout.set_absolute_tolerance("gyro_rate", 1e-3) == 0);
  const auto tol = layout.absolute_tolerances();
  CHECK(tol[0] == 1e-3);
  CHECK(tol[3] == 1e-6);
  CHECK(tol[6] == 1e-6);
  CHECK_THROWS_AS(layout.set_absolute_tolerance("actuator_*", 0.0), std::invalid_argument);
}
