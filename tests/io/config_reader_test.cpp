// Validates ConfigNode and read_json_file, the one config reader.
//
// Truth: the contract of io/config_reader.h. Every class of config mistake
// (unknown key, missing required key, wrong type, out of range, not one of the
// allowed words, wrong array size, non-finite number, duplicate key, file not
// there, syntax error) must fail with ConfigError whose message is exactly
// "config error: <JSON pointer>: <what>", so these tests compare whole
// messages. Values read back are compared exactly: they pass through no
// arithmetic, so no tolerance is needed.

#include "io/config_reader.h"

#include <doctest/doctest.h>

#include "tests/config_error_of.h"

#include "tests/test_temp_dir.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

namespace rlvsim {
namespace {

using nlohmann::json;

using rlvsim::test::config_error_of;

/// Writes text to a fresh file under the system temp directory.
std::string write_temp_file(const std::string& name, const std::string& text) {
  const auto path = rlvsim::test::temp_dir() / ("rlvsim_config_test_" + name);
  std::ofstream(path) << text;
  return path.string();
}

const json kDocument = json::parse(R"({
  "vehicle": {"mass_kg": 1750.0, "length_m": 6.5, "stages": 2, "name": "hex",
              "cg_body_m": [3.1, 0.0, -0.02], "tumbling": false},
  "solver": {"kind": "bdf", "rtol": 1e-10, "max_steps": 1e6},
  "events": [{"time_s": 91.1, "action": "burnout"}, {"time_s": 770}],
  "grid": [[1, 2, 3], [4, 5, 6]],
  "channels": ["mach", "alpha"]
})");

}  // namespace

TEST_CASE("values of every kind are read back with their paths") {
  const ConfigNode root(kDocument);
  CHECK(root.path().empty());
  const ConfigNode vehicle = root.object("vehicle");
  CHECK(vehicle.path() == "/vehicle");
  CHECK(vehicle.positive("mass_kg") == 1750.0);
  CHECK(vehicle.number("length_m") == 6.5);
  CHECK(vehicle.integer("stages") == 2);
  CHECK(vehicle.string("name") == "hex");
  CHECK(vehicle.boolean("tumbling") == false);
  CHECK(vehicle.vector3("cg_body_m") == Eigen::Vector3d(3.1, 0.0, -0.02));
  const ConfigNode solver = root.child("solver");
  CHECK(solver.one_of("kind", {"bdf", "adams", "rk4", "euler"}) == "bdf");
  CHECK(solver.in_range("rtol", 0.0, 1.0) == 1e-10);
  CHECK(solver.integer("max_steps") == 1000000);  // 1e6 is a JSON float
  CHECK(root.number_matrix("grid", 2, 3) == std::vector<std::vector<double>>{{1, 2, 3}, {4, 5, 6}});
  CHECK(root.string_array("channels") == std::vector<std::string>{"mach", "alpha"});
  CHECK(root.has("solver"));
  CHECK_FALSE(root.has("wind"));
  CHECK_FALSE(root.optional_child("wind").has_value());
  CHECK(root.optional_child("solver")->path() == "/solver");
}

TEST_CASE("defaults are used only when the key is absent") {
  const ConfigNode vehicle = ConfigNode(kDocument).object("vehicle");
  CHECK(vehicle.number("span_m", 4.2) == 4.2);
  CHECK(vehicle.positive("span_m", 4.2) == 4.2);
  CHECK(vehicle.non_negative("span_m", 0.0) == 0.0);
  CHECK(vehicle.in_range("span_m", 0.0, 10.0, 4.2) == 4.2);
  CHECK(vehicle.integer("count", 7) == 7);
  CHECK(vehicle.boolean("flag", true) == true);
  CHECK(vehicle.string("label", "x") == "x");
  CHECK(vehicle.one_of("mode", {"a", "b"}, "b") == "b");
  CHECK(vehicle.vector3("offset_m", Eigen::Vector3d(1, 2, 3)) == Eigen::Vector3d(1, 2, 3));
  // Present: the file's value wins over the default, and is still validated.
  CHECK(vehicle.number("mass_kg", 1.0) == 1750.0);
  CHECK(config_error_of([&] { vehicle.string("mass_kg", "x"); }) ==
        "config error: /vehicle/mass_kg: expected a string, got 1750.0");
}

TEST_CASE("array elements are objects at indexed paths") {
  const auto events = ConfigNode(kDocument).array_of_objects("events");
  REQUIRE(events.size() == 2);
  CHECK(events[0].path() == "/events/0");
  CHECK(events[1].path() == "/events/1");
  CHECK(events[1].number("time_s") == 770.0);
  CHECK(config_error_of([&] { events[1].string("action"); }) ==
        "config error: /events/1/action: missing required key");
}

TEST_CASE("an unknown key is reported with the keys that are allowed") {
  const json j = json::parse(R"({"vehicle": {"mas": 3, "length_m": 6.5}})");
  const ConfigNode vehicle = ConfigNode(j).object("vehicle");
  CHECK(config_error_of([&] { vehicle.expect_only({"mass_kg", "length_m"}); }) ==
        "config error: /vehicle/mas: unknown key (expected one of mass_kg, length_m)");
  CHECK_NOTHROW(vehicle.expect_only({"mas", "length_m", "other"}));
}

TEST_CASE("a missing required key names its full path") {
  const ConfigNode root(kDocument);
  CHECK(config_error_of([&] { root.object("vehicle").number("span_m"); }) ==
        "config error: /vehicle/span_m: missing required key");
  CHECK(config_error_of([&] { root.child("wind"); }) == "config error: /wind: missing required key");
}

TEST_CASE("a value of the wrong type is reported with what was found") {
  const json j = json::parse(R"({"a": "abc", "b": 1.5, "c": 1, "d": null, "e": {"x": 1}})");
  const ConfigNode root(j);
  CHECK(config_error_of([&] { root.number("a"); }) ==
        "config error: /a: expected a number, got \"abc\"");
  CHECK(config_error_of([&] { root.integer("b"); }) ==
        "config error: /b: expected an integer, got 1.5");
  CHECK(config_error_of([&] { root.boolean("c"); }) ==
        "config error: /c: expected true or false, got 1");
  CHECK(config_error_of([&] { root.string("d"); }) ==
        "config error: /d: expected a string, got null");
  CHECK(config_error_of([&] { root.number("e"); }) ==
        "config error: /e: expected a number, got {\"x\":1}");
  CHECK(config_error_of([&] { root.object("b"); }) ==
        "config error: /b: expected an object, got 1.5");
  CHECK(config_error_of([&] { root.child("a").number("x"); }) ==
        "config error: /a: expected an object, got \"abc\"");
}

TEST_CASE("a number outside its allowed range is reported with the range") {
  const json j = json::parse(R"({"vehicle": {"mass_kg": -3, "gain": 2, "zero": 0, "neg": -0.5}})");
  const ConfigNode vehicle = ConfigNode(j).object("vehicle");
  CHECK(config_error_of([&] { vehicle.positive("mass_kg"); }) ==
        "config error: /vehicle/mass_kg: expected a positive number, got -3");
  CHECK(config_error_of([&] { vehicle.positive("zero"); }) ==
        "config error: /vehicle/zero: expected a positive number, got 0");
  CHECK(vehicle.non_negative("zero") == 0.0);
  CHECK(config_error_of([&] { vehicle.non_negative("neg"); }) ==
        "config error: /vehicle/neg: expected a non-negative number, got -0.5");
  CHECK(config_error_of([&] { vehicle.in_range("gain", 0.0, 1.5); }) ==
        "config error: /vehicle/gain: expected a number in [0, 1.5], got 2");
  CHECK(vehicle.in_range("gain", 0.0, 2.0) == 2.0);  // closed interval
}

TEST_CASE("a word outside the allowed set lists the allowed words") {
  const json j = json::parse(R"({"solver": {"kind": "x"}})");
  CHECK(config_error_of([&] {
          ConfigNode(j).object("solver").one_of("kind", {"bdf", "adams", "rk4", "euler"});
        }) == "config error: /solver/kind: expected one of bdf, adams, rk4, euler, got \"x\"");
}

TEST_CASE("an array of the wrong size or with a bad element is reported") {
  const json j = json::parse(R"({"r": [1, 2], "s": [1, "two", 3], "m": [[1, 2], [3]], "n": 5})");
  const ConfigNode root(j);
  CHECK(config_error_of([&] { root.vector3("r"); }) ==
        "config error: /r: expected an array of 3 numbers, got an array of 2: [1,2]");
  CHECK(config_error_of([&] { root.number_array("s"); }) ==
        "config error: /s/1: expected a number, got \"two\"");
  CHECK(config_error_of([&] { root.number_array("n"); }) ==
        "config error: /n: expected an array of numbers, got 5");
  CHECK(config_error_of([&] { root.number_matrix("m"); }) ==
        "config error: /m/1: expected an array of 2 numbers, got an array of 1: [3]");
  CHECK(config_error_of([&] { root.array_of_objects("r"); }) ==
        "config error: /r/0: expected an object, got 1");
  CHECK(root.number_array("r") == std::vector<double>{1.0, 2.0});
}

TEST_CASE("a non-finite number built in code is rejected with its path") {
  json j;
  j["drag"]["cd"] = std::numeric_limits<double>::infinity();
  CHECK(config_error_of([&] { ConfigNode(j).object("drag").number("cd"); }) ==
        "config error: /drag/cd: expected a finite number, got inf");
}

TEST_CASE("keys with slashes and tildes are escaped in paths as JSON pointers do") {
  const json j = json::parse(R"({"a/b": {"c~d": "x"}})");
  CHECK(config_error_of([&] { ConfigNode(j).child("a/b").number("c~d"); }) ==
        "config error: /a~1b/c~0d: expected a number, got \"x\"");
}

TEST_CASE("the root object is shown as a slash in messages") {
  const json j = json::parse(R"({"x": 1})");
  CHECK(config_error_of([&] { ConfigNode(j).expect_only({"y"}); }) ==
        "config error: /x: unknown key (expected one of y)");
  const ConfigError error("", "m");
  CHECK(error.path().empty());
  CHECK(error.message() == "m");
}

TEST_CASE("a file that is not there is reported with its name") {
  const std::string path = "/nonexistent/rlvsim/mission.json";
  CHECK(config_error_of([&] { read_json_file(path); }) ==
        "config error: /nonexistent/rlvsim/mission.json: cannot open file: no such file");
}

TEST_CASE("a syntax error is reported with the file name, line and column") {
  // Line 3 holds the stray comma before the closing brace (column 1 of line 4
  // is where the parser sees '}' instead of a key).
  const std::string path = write_temp_file("syntax.json", "{\n  \"a\": 1,\n  \"b\": 2,\n}\n");
  const std::string what = config_error_of([&] { read_json_file(path); });
  CHECK(what.rfind("config error: " + path + ": parse error at line 4, column 1:", 0) == 0);
  std::filesystem::remove(path);
}

TEST_CASE("a number too large for a double is reported with its line") {
  const std::string path = write_temp_file("overflow.json", "{\n  \"a\": 1,\n  \"b\": 1e999\n}\n");
  CHECK(config_error_of([&] { read_json_file(path); }) ==
        "config error: " + path +
            ": line 3, column 8: number 1e999 does not fit a double (finite numbers only)");
  std::filesystem::remove(path);
}

TEST_CASE("a key repeated in one object is reported with its path") {
  const std::string text = R"({"events": [{"t": 1}, {"t": 2, "a": {"k": 1, "k": 2}}]})";
  CHECK(config_error_of([&] { parse_json_text(text, "cfg.json"); }) ==
        "config error: /events/1/a/k: duplicate key \"k\" in cfg.json (each key may appear once)");
  // The same key in different objects is fine.
  CHECK_NOTHROW(parse_json_text(R"({"a": {"k": 1}, "b": {"k": 1}, "k": [1, {"k": 2}]})", "x"));
}

TEST_CASE("a valid file is read into the same document as its text") {
  const std::string text = R"({"vehicle": {"mass_kg": 1750}, "list": [1, [2, 3], {"x": 4}]})";
  const std::string path = write_temp_file("valid.json", text);
  CHECK(read_json_file(path) == json::parse(text));
  std::filesystem::remove(path);
}

}  // namespace rlvsim
