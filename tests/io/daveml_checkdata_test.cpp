// Validates the DAVE-ML reader and evaluator (io/daveml_reader.h,
// model/daveml_model.h) against the check cases NASA publishes inside its
// own model files: every checkData staticShot of every .dml file under
// ../shared/validation/nesc/All_models/ (the NESC F-16 aero, engine,
// inertia, control and guidance models, the two-stage rocket, the brick,
// cannonball and orbital bodies).
//
// Truth: each shot's checkOutputs, each within its own <tol> (S-119: the
// allowed absolute difference). The shots' internalValues are checked too,
// though the files give them no tolerance: to the precision they are printed
// with, half a unit of their last decimal digit (kPrintedHalfDigit), which
// is the most the printed value can differ from what its author computed.
// Every file must read and compile, save orbital_sphere_inertia.dml, whose
// initialValue="(2/5)&#960;" (line 39) is not a number: the reader must say so.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "io/daveml_reader.h"
#include "tests/shared_data.h"

namespace rlvsim {
namespace {

const std::string kModels = std::string(RLVSIM_SHARED_DIR) + "/validation/nesc/All_models";

/// Counted in the files: `grep -c '<staticShot' $(find All_models -name '*.dml')`
/// gives 16 (F16_aero.dml) and 9 (F16_prop.dml), 0 elsewhere; 15 .dml files.
constexpr int kExpectedShots = 25;
constexpr int kExpectedFiles = 15;

/// Half a unit in the last printed decimal of `text`, e.g. "-0.0040" -> 5e-5,
/// "300.0" -> 0.05, "5057.0" -> 0.05, "-179.37848750000015" -> 5e-15.
double printed_half_digit(const std::string& text) {
  const auto dot = text.find('.');
  const auto e = text.find_first_of("eE");
  const std::size_t end = e == std::string::npos ? text.size() : e;
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(end - dot - 1);
  const int exponent = e == std::string::npos ? 0 : std::stoi(text.substr(e + 1));
  return 0.5 * std::pow(10.0, exponent - decimals);
}

std::vector<std::filesystem::path> dml_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kModels)) {
    if (entry.is_regular_file() && entry.path().extension() == ".dml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::size_t index_of(const DavemlModel& model, const DavemlSignal& s) {
  const std::optional<std::size_t> i = s.name.empty() ? model.find(s.var_id) : model.find_by_name(s.name);
  REQUIRE_MESSAGE(i.has_value(), "line " << s.line << ": no variable named '" << s.name << s.var_id << "'");
  return *i;
}

/// An internal value printed to all 17 digits carries the reference's own
/// rounding: the same sums and products done in another order round
/// differently. The most seen is 16 to 24 ulps of the value (cnp, a table
/// blend, F16_aero.dml line 4005: it fails with 16 and passes with 24);
/// 32 bounds it.
constexpr double kRoundoffUlps = 32.0;
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

struct Tally {
  int files = 0, shots = 0, outputs = 0, internal_values = 0;
};

void run_shot(const DavemlModel& model, const DavemlStaticShot& shot, Tally& tally) {
  INFO("staticShot '" << shot.name << "' at line " << shot.line);
  std::vector<double> values = model.initial_values();
  for (const DavemlSignal& in : shot.inputs) {
    const std::size_t i = index_of(model, in);
    CHECK_MESSAGE(model.variable(i).is_input,
                  "line " << in.line << ": '" << in.name << "' is not an isInput variable");
    CHECK_MESSAGE(in.units == model.variable(i).units, "line " << in.line << ": units");
    values[i] = in.value;
  }
  model.evaluate(values);
  for (const DavemlSignal& out : shot.outputs) {
    const std::size_t i = index_of(model, out);
    REQUIRE(out.tolerance.has_value());
    INFO("output '" << out.name << "' at line " << out.line << ": " << values[i] << " vs " << out.value);
    CHECK(out.units == model.variable(i).units);
    CHECK(std::fabs(values[i] - out.value) <= *out.tolerance);
    ++tally.outputs;
  }
  for (const DavemlSignal& internal : shot.internal_values) {
    const std::size_t i = index_of(model, internal);
    const double tolerance =
        std::max(printed_half_digit(internal.text), kRoundoffUlps * kEpsilon * std::fabs(internal.value));
    INFO("internal value '" << internal.var_id << "' at line " << internal.line << ": " << values[i] << " vs "
                            << internal.text);
    CHECK(std::fabs(values[i] - internal.value) <= tolerance);
    ++tally.internal_values;
  }
  ++tally.shots;
}

TEST_CASE("every checkData static shot of the NESC DAVE-ML files matches to its stated tolerance") {
  RLVSIM_SKIP_WITHOUT_SHARED(kModels);
  Tally tally;
  for (const std::filesystem::path& path : dml_files()) {
    INFO("file " << path.string());
    ++tally.files;
    if (path.filename() == "orbital_sphere_inertia.dml") {
      CHECK_THROWS_WITH_AS(
          read_daveml_file(path.string()),
          doctest::Contains(":39: <variableDef>: initialValue: expected a finite number, got '(2/5)"),
          DavemlError);
      continue;
    }
    const DavemlFile file = read_daveml_file(path.string());
    const DavemlModel model(file.description);
    for (const DavemlStaticShot& shot : file.check_shots) run_shot(model, shot, tally);
  }
  MESSAGE("DAVE-ML checkData: " << tally.shots << " static shots in " << tally.files << " files, "
                                << tally.outputs << " outputs and " << tally.internal_values
                                << " internal values checked");
  CHECK(tally.files == kExpectedFiles);
  CHECK(tally.shots == kExpectedShots);
}

}  // namespace
}  // namespace rlvsim
