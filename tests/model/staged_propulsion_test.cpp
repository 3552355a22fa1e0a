// Validates StagedPropulsion and the shipped NESC case 17 stage tables
// validation/nesc/atmos_17/stage1_mass_properties.csv and stage2_mass_properties.csv.
//
// Truth: the formulas and constants of the DAVE-ML models
// (../shared/validation/nesc/All_models/two-stage_package), evaluated by hand:
//  - twostage_prop.dml: thrust 17 MN / 5 MN along body x, Isp 360 s / 390 s,
//    massDot = thrust / (isp * 9.8066);
//  - twostage_inertia.dml: mass, XCG (+aft from the nose) and Ixx, Iyy = Izz
//    linear in the fuel fraction between the Liftoff/S1Burnout and
//    S2Ignite/S2Burnout values; stage 1 fuel 314000 - 134000 = 180000 kg,
//    stage 2 fuel 99000 - 19000 = 80000 kg.
// Tolerance kRoundoff: one linear blend of values of magnitude 3e7 (a few ulps).

#include "model/staged_propulsion.h"

#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "io/config_reader.h"
#include "sim/config/propulsion_config.h"

namespace rlvsim {
namespace {

constexpr double kRoundoff = 1e-13;  ///< [-] relative
constexpr double kG0 = 9.8066;       ///< [m/s^2] twostage_prop.dml massDot
const std::string kDir = std::string(RLVSIM_SOURCE_DIR) + "/validation/nesc/atmos_17";

MassPropertiesParameters shipped(const std::string& file) {
  const nlohmann::json j = {{"file", file}, {"key", "mass"}};
  return parse_mass_properties(ConfigNode(j, "/test"), kDir);
}

StagedPropulsionParameters twostage() {
  StagedPropulsionParameters p;
  p.isp_reference_gravity_m_s2 = kG0;
  RocketStageParameters s1;
  s1.name = "stage1";
  s1.thrust_N = 17e6;
  s1.isp_s = 360.0;
  s1.mass_properties = shipped("stage1_mass_properties.csv");
  s1.mrc_body_m = Eigen::Vector3d(-16.918790, 0, 0);
  RocketStageParameters s2;
  s2.name = "stage2";
  s2.thrust_N = 5e6;
  s2.isp_s = 390.0;
  s2.mass_properties = shipped("stage2_mass_properties.csv");
  s2.mrc_body_m = Eigen::Vector3d(-4.797980, 0, 0);
  s2.ignition_delay_s = 96.79;
  p.stages = {s1, s2};
  return p;
}

}  // namespace

TEST_CASE("thrust, mass flow and burn times are those of twostage_prop.dml") {
  const StagedPropulsion p(twostage());
  REQUIRE(p.stages() == 2);
  CHECK(p.mass_flow_kg_s(0) == doctest::Approx(17e6 / (360.0 * kG0)).epsilon(kRoundoff));
  CHECK(p.mass_flow_kg_s(1) == doctest::Approx(5e6 / (390.0 * kG0)).epsilon(kRoundoff));
  CHECK(p.burn_time_s(0) == doctest::Approx(180000.0 * 360.0 * kG0 / 17e6).epsilon(kRoundoff));  // 37.3805 s
  CHECK(p.burn_time_s(1) == doctest::Approx(80000.0 * 390.0 * kG0 / 5e6).epsilon(kRoundoff));    // 61.1932 s
  CHECK(p.thrust_body_N(0, true) == Eigen::Vector3d(17e6, 0, 0));
  CHECK(p.thrust_body_N(1, true) == Eigen::Vector3d(5e6, 0, 0));
  CHECK(p.thrust_body_N(0, false).isZero(0.0));
  CHECK(p.mass_rate_kg_s(0, true) == -p.mass_flow_kg_s(0));
  CHECK(p.mass_rate_kg_s(1, false) == 0.0);
  CHECK(p.ignition_mass_kg(0) == 314000.0);
  CHECK(p.burnout_mass_kg(0) == 134000.0);
  CHECK(p.ignition_mass_kg(1) == 99000.0);
  CHECK(p.burnout_mass_kg(1) == 19000.0);
  CHECK(p.ignition_delay_s(1) == 96.79);
}

TEST_CASE("mass properties are twostage_inertia.dml's, linear in the fuel fraction") {
  const StagedPropulsion p(twostage());
  for (double frac : {1.0, 0.75, 0.5, 0.1, 0.0}) {
    INFO("stage 1 fuel fraction " << frac);
    const MassPropertiesState s = p.mass_properties(0, 134000.0 + 180000.0 * frac);
    CHECK(-s.cm_body_m.x() == doctest::Approx(9.421642 + (16.91879 - 9.421642) * frac).epsilon(kRoundoff));
    CHECK(s.inertia.inertia_kg_m2(0, 0) == doctest::Approx(150750.0 + (353250.0 - 150750.0) * frac).epsilon(kRoundoff));
    const double Iyy = 10886636.572139 + (33501637.473461 - 10886636.572139) * frac;
    CHECK(s.inertia.inertia_kg_m2(1, 1) == doctest::Approx(Iyy).epsilon(kRoundoff));
    CHECK(s.inertia.inertia_kg_m2(2, 2) == doctest::Approx(Iyy).epsilon(kRoundoff));
  }
  for (double frac : {1.0, 0.5, 0.0}) {
    INFO("stage 2 fuel fraction " << frac);
    const MassPropertiesState s = p.mass_properties(1, 19000.0 + 80000.0 * frac);
    CHECK(-s.cm_body_m.x() == doctest::Approx(3.947368 + (4.79798 - 3.947368) * frac).epsilon(kRoundoff));
    CHECK(s.inertia.inertia_kg_m2(1, 1) ==
          doctest::Approx(212384.868421 + (941063.762626 - 212384.868421) * frac).epsilon(kRoundoff));
  }
  // At ignition the CM is at the moment reference centre of each configuration.
  CHECK(p.mass_properties(0, 314000.0).cm_body_m.isApprox(p.mrc_body_m(0), kRoundoff));
  CHECK(p.mass_properties(1, 99000.0).cm_body_m.isApprox(p.mrc_body_m(1), kRoundoff));
}

TEST_CASE("the inertia rate is the table's slope times the mass flow") {
  const StagedPropulsion p(twostage());
  const MassPropertiesRates r = p.mass_properties_rates(1, 50000.0, true);
  const double dIyy_dt = -(941063.762626 - 212384.868421) / p.burn_time_s(1);
  CHECK(r.inertia_rate_kg_m2_s(1, 1) == doctest::Approx(dIyy_dt).epsilon(1e-12));
  CHECK(r.mass_rate_kg_s == -p.mass_flow_kg_s(1));
  CHECK(p.mass_properties_rates(1, 50000.0, false).inertia_rate_kg_m2_s.isZero(0.0));
}

TEST_CASE("inconsistent stage definitions are refused, naming the stage") {
  StagedPropulsionParameters bad = twostage();
  bad.stages[1].mass_properties = shipped("stage1_mass_properties.csv");  // 314 t on top of a 134 t burnout
  CHECK_THROWS_WITH_AS(StagedPropulsion{bad}, doctest::Contains("stage 1 (stage2)"), std::invalid_argument);
  bad = twostage();
  bad.stages[0].ignition_delay_s = 1.0;
  CHECK_THROWS_WITH_AS(StagedPropulsion{bad}, doctest::Contains("ignites at t = 0"), std::invalid_argument);
  bad = twostage();
  bad.stages[0].mass_properties.key = MassPropertiesKey::kTime;
  CHECK_THROWS_WITH_AS(StagedPropulsion{bad}, doctest::Contains("keyed on mass"), std::invalid_argument);
  bad = twostage();
  bad.stages[1].isp_s = 0.0;
  CHECK_THROWS_WITH_AS(StagedPropulsion{bad}, doctest::Contains("isp_s"), std::invalid_argument);
  bad.stages.clear();
  CHECK_THROWS_AS(StagedPropulsion{bad}, std::invalid_argument);
}

}  // namespace rlvsim
