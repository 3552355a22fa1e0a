// Validates model states of the DAVE-ML vehicle: a state block declared by
// name feeds a model input and integrates a model variable as its
// derivative. Truth: a first-order lag x' = (u - x) / tau written in
// DAVE-ML (u = 1, tau = 2 s, x(0) = 0), whose solution is
// x(t) = 1 - exp(-t / tau). The vehicle around it is the case 11 F-16
// (validation/nesc/atmos_11_f16.json); the lag feeds nothing back, so the
// flight cannot disturb it. Tolerance 1e-7: CVODE runs at rtol 1e-10 with
// the state's absolute tolerance 1e-12, so the global error of an O(1)
// state over 2 s stays orders of magnitude below it.

#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "io/config_reader.h"
#include "sim/daveml/daveml_vehicle_system.h"
#include "solvers/integrator.h"
#include "tests/shared_data.h"
#include "tests/test_temp_dir.h"

namespace {

const std::string kDir = std::string(RLVSIM_SOURCE_DIR) + "/validation/nesc";
constexpr double kTau_s = 2.0;
constexpr double kTolerance = 1e-7;

const char* const kLagModel = R"(<?xml version="1.0"?>
<DAVEfunc xmlns="http://daveml.org/2010/DAVEML">
  <fileHeader name="first-order lag"><author name="rlvsim test"/></fileHeader>
  <variableDef name="command" varID="u" units="nd"><isInput/></variableDef>
  <variableDef name="lagged" varID="x" units="nd"><isInput/></variableDef>
  <variableDef name="timeConstant" varID="tau" units="s" initialValue="2.0"/>
  <variableDef name="laggedRate" varID="xdot" units="nd">
    <calculation><math xmlns="http://www.w3.org/1998/Math/MathML">
      <apply><divide/><apply><minus/><ci>u</ci><ci>x</ci></apply><ci>tau</ci></apply>
    </math></calculation>
    <isOutput/>
  </variableDef>
</DAVEfunc>
)";

nlohmann::json lag_config() {
  const auto path = rlvsim::test::temp_dir() / "rlvsim_first_order_lag.dml";
  std::ofstream(path, std::ios::binary) << kLagModel;
  nlohmann::json j = rlvsim::read_json_file(kDir + "/atmos_11_f16.json");
  j["sim"]["stop"]["time_s"] = 2.0;
  j["daveml_vehicle"]["models"].push_back(
      {{"name", "lag"}, {"file", path.string()}, {"inputs", {{"u", {{"value", 1.0}}}}}});
  j["daveml_vehicle"]["states"] = {
      {{"name", "lag_state"}, {"input", "lag.x"}, {"derivative", "lag.xdot"}, {"absolute_tolerance", 1e-12}}};
  return j;
}

class LastRow : public rlvsim::OutputSink {
 public:
  void on_output(double t, std::span<const double> y) override {
    t_ = t;
    y_.assign(y.begin(), y.end());
  }
  void on_event(const std::string&, double, std::span<const double>) override {}
  double t_ = 0.0;
  std::vector<double> y_;
};

}  // namespace

TEST_CASE("a model state integrates its DAVE-ML derivative: a first-order lag reaches 1 - exp(-t/tau)") {
  RLVSIM_SKIP_WITHOUT_SHARED(std::string(RLVSIM_SHARED_DIR) + "/validation/nesc/All_models/F16_package");
  const auto config = rlvsim::parse_daveml_vehicle(lag_config(), kDir);
  rlvsim::DavemlVehicleSystem system(config);
  const rlvsim::StateBlock lag = system.layout().block("lag_state");
  std::vector<double> y = system.initial_state();
  CHECK(lag.scalar(std::span<const double>(y)) == 0.0);
  LastRow sink;
  const rlvsim::RunResult r =
      rlvsim::make_integrator(config.sim.solver)->integrate(system, 0.0, y, 2.0, sink);
  REQUIRE_MESSAGE(r.success, r.message);
  REQUIRE(sink.t_ == doctest::Approx(2.0));
  const double x = lag.scalar(std::span<const double>(sink.y_));
  CHECK(std::abs(x - (1.0 - std::exp(-sink.t_ / kTau_s))) < kTolerance);
}

TEST_CASE("a state input that is also wired under inputs is refused with its JSON path") {
  RLVSIM_SKIP_WITHOUT_SHARED(std::string(RLVSIM_SHARED_DIR) + "/validation/nesc/All_models/F16_package");
  nlohmann::json j = lag_config();
  j["daveml_vehicle"]["models"].back()["inputs"]["x"] = {{"value", 0.0}};
  try {
    rlvsim::DavemlVehicleSystem system(rlvsim::parse_daveml_vehicle(j, kDir));
    FAIL("no error");
  } catch (const rlvsim::ConfigError& e) {
    CHECK(std::string(e.what()) ==
          "config error: /daveml_vehicle/states/0/input: already wired under "
          "/daveml_vehicle/models: a state input is the state's only");
  }
}
