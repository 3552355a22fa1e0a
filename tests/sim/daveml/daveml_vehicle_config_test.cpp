// Validates the DAVE-ML vehicle's config and wiring errors: each mistake is
// one line naming the JSON path (the project's error contract), raised when
// the system is built, before any run. The base config is the case 11 file
// (validation/nesc/atmos_11_f16.json), one key changed per check. The unit
// factors are checked against their exact definitions (1 ft = 0.3048 m,
// 1 kt = 1852/3600 m/s, 1 lbf = 4.4482216152605 N).

#include <doctest/doctest.h>

#include <numbers>
#include <string>

#include "io/config_reader.h"
#include "sim/daveml/daveml_vehicle_system.h"
#include "tests/shared_data.h"

namespace {

const std::string kDir = std::string(RLVSIM_SOURCE_DIR) + "/validation/nesc";

nlohmann::json base_config() { return rlvsim::read_json_file(kDir + "/atmos_11_f16.json"); }

/// The ConfigError message of building the system from j ("" if none).
std::string error_of(const nlohmann::json& j) {
  try {
    rlvsim::DavemlVehicleSystem system(rlvsim::parse_daveml_vehicle(j, kDir));
  } catch (const rlvsim::ConfigError& e) {
    return e.what();
  }
  return "";
}

nlohmann::json& model(nlohmann::json& j, std::size_t k) { return j["daveml_vehicle"]["models"][k]; }

}  // namespace

TEST_CASE("the unit table converts the F-16 files' units exactly") {
  CHECK(*rlvsim::daveml_unit_factor("ft") == 0.3048);
  CHECK(*rlvsim::daveml_unit_factor("nmi_h") == 1852.0 / 3600.0);
  CHECK(*rlvsim::daveml_unit_factor("ftlbf") == 4.4482216152605 * 0.3048);
  CHECK(*rlvsim::daveml_unit_factor("deg") == std::numbers::pi / 180.0);
  CHECK_FALSE(rlvsim::daveml_unit_factor("furlong").has_value());
}

TEST_CASE("every wiring mistake of a DAVE-ML vehicle names its JSON path") {
  RLVSIM_SKIP_WITHOUT_SHARED(std::string(RLVSIM_SHARED_DIR) +
                             "/validation/nesc/All_models/F16_package/F16_S119_source/F16_aero.dml");
  CHECK(error_of(base_config()).empty());
  SUBCASE("an unknown simulation signal") {
    auto j = base_config();
    model(j, 1)["inputs"]["vt"] = {{"signal", "airspeed"}};
    CHECK(error_of(j) ==
          "config error: /daveml_vehicle/models/1/inputs/vt/signal: unknown simulation signal \"airspeed\"");
  }
  SUBCASE("a variable that is not an input of the model") {
    auto j = base_config();
    model(j, 1)["inputs"]["cx"] = {{"value", 0.0}};
    CHECK(error_of(j).starts_with("config error: /daveml_vehicle/models/1/inputs/cx: model \"aero\""));
  }
  SUBCASE("an input left unwired that has no initialValue") {
    auto j = base_config();
    model(j, 1)["inputs"].erase("vt");
    CHECK(error_of(j) ==
          "config error: /daveml_vehicle/models/1/inputs: input \"vt\" has no initialValue in the file: wire "
          "it");
  }
  SUBCASE("a model output read before its model is evaluated") {
    auto j = base_config();
    model(j, 0)["inputs"]["alpha"] = {{"model", "aero"}, {"var", "cx"}};
    CHECK(error_of(j) ==
          "config error: /daveml_vehicle/models/0/inputs/alpha: no model \"aero\" listed before this point");
  }
  SUBCASE("a load component that the model does not have") {
    auto j = base_config();
    j["daveml_vehicle"]["aero_coefficients"]["force"][0] = "CX";
    CHECK(error_of(j) ==
          "config error: /daveml_vehicle/aero_coefficients/force/0: model \"aero\" has no variable \"CX\"");
  }
  SUBCASE("a trim control wired to a signal") {
    auto j = base_config();
    j["daveml_vehicle"]["trim"]["controls"][0] = "aero.vt";
    CHECK(error_of(j) == "config error: /daveml_vehicle/trim/controls/0: not an input wired to a \"value\"");
  }
  SUBCASE("a vehicle section in the run config") {
    auto j = base_config();
    j["sim"]["vehicle"] = nlohmann::json::object();
    CHECK(error_of(j) == "config error: /sim/vehicle: the vehicle is /daveml_vehicle: remove this key");
  }
  SUBCASE("a schedule whose times do not increase") {
    auto j = base_config();
    model(j, 0)["inputs"]["altCmd"] = {{"schedule", {{5.0, 1.0}, {5.0, 2.0}}}};
    CHECK(error_of(j) ==
          "config error: /daveml_vehicle/models/0/inputs/altCmd/schedule/1: times must increase");
  }
}
