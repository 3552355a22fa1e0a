// Validates read_daveml_file and DavemlModel on small DAVE-ML files written
// by the test.
//
// Truth: analytic. The 2-D table holds f(x, y) = 1 + 2x + 0.3y + 0.05xy at
// its grid points; linear interpolation in each variable reproduces such a
// bilinear function exactly (model/table.h), also when it extrapolates, so
// the value anywhere is f itself (to kRoundoff) and a held end is f at the
// end breakpoint. The MathML answers are the C++ expressions they spell.
// Each malformed file must give one line `FILE:LINE: <element>: problem`,
// the line being where the offending text sits in the file (found by
// searching the text the test wrote, so it cannot drift from it).

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "io/daveml_reader.h"
#include "tests/test_temp_dir.h"

namespace rlvsim {
namespace {

/// [-] relative; a bilinear blend rounds a handful of times, 16 ulps is ample.
constexpr double kRoundoff = 16.0 * std::numeric_limits<double>::epsilon();

const std::string kHead =
    "<?xml version=\"1.0\"?>\n"
    "<DAVEfunc xmlns=\"http://daveml.org/2010/DAVEML\">\n"
    "  <fileHeader name=\"test model\"><author name=\"rlvsim test\"/></fileHeader>\n";
const std::string kTail = "</DAVEfunc>\n";
const std::string kMathOpen = "<calculation><math xmlns=\"http://www.w3.org/1998/Math/MathML\">";
const std::string kMathClose = "</math></calculation>";

std::string write_dml(const std::string& name, const std::string& text) {
  const auto path = test::temp_dir() / ("rlvsim_daveml_" + name + ".dml");
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

/// 1-based line of the first occurrence of needle in text.
int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  REQUIRE_MESSAGE(at != std::string::npos, "test text lacks " << needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

/// Reads and compiles `body` (inside a DAVEfunc) and checks the DavemlError:
/// one line, starting with FILE:LINE of `needle`, and holding `problem`.
void check_error(const std::string& name, const std::string& body, const std::string& needle,
                 const std::string& problem) {
  const std::string text = kHead + body + kTail;
  const std::string path = write_dml(name, text);
  try {
    const DavemlFile file = read_daveml_file(path);
    const DavemlModel model(file.description);
    FAIL("no DavemlError for " << name);
  } catch (const DavemlError& e) {
    const std::string what = e.what();
    INFO("error: " << what);
    CHECK(what.find('\n') == std::string::npos);
    CHECK(what.rfind(path + ":" + std::to_string(line_of(text, needle)) + ": ", 0) == 0);
    CHECK(what.find(problem) != std::string::npos);
  }
}

double bilinear(double x, double y) { return 1.0 + 2.0 * x + 0.3 * y + 0.05 * x * y; }

std::string table_text(const std::string& extrapolate_x, const std::string& limits_y) {
  std::string data;
  for (const double x : {0.0, 1.0, 2.0}) {
    for (const double y : {0.0, 10.0}) data += std::to_string(bilinear(x, y)) + ", ";
  }
  return "  <variableDef name=\"xIn\" varID=\"x\" units=\"deg\"><isInput/></variableDef>\n"
         "  <variableDef name=\"yIn\" varID=\"y\" units=\"ft_s\" "
         "initialValue=\"5\"><isInput/></variableDef>\n"
         "  <variableDef name=\"fOut\" varID=\"f\" units=\"nd\"><isOutput/></variableDef>\n"
         "  <breakpointDef bpID=\"X\" units=\"deg\"><bpVals>0, 1, 2</bpVals></breakpointDef>\n"
         "  <breakpointDef bpID=\"Y\" units=\"ft_s\"><bpVals>0 10</bpVals></breakpointDef>\n"
         "  <function name=\"f of x and y\">\n"
         "    <independentVarRef varID=\"x\" extrapolate=\"" +
         extrapolate_x +
         "\"/>\n"
         "    <independentVarRef varID=\"y\" " +
         limits_y +
         "/>\n"
         "    <dependentVarRef varID=\"f\"/>\n"
         "    <functionDefn><griddedTableDef><breakpointRefs><bpRef bpID=\"X\"/><bpRef "
         "bpID=\"Y\"/></breakpointRefs>\n"
         "      <dataTable>" +
         data +
         "</dataTable></griddedTableDef></functionDefn>\n"
         "  </function>\n";
}

/// f evaluated by a model of table_text at (x, y).
double table_at(const DavemlModel& model, double x, double y) {
  std::vector<double> v = model.initial_values();
  v[*model.find("x")] = x;
  v[*model.find("y")] = y;
  model.evaluate(v);
  return v[*model.find("f")];
}

TEST_CASE("a 2-D gridded table is exact at a grid point and midway, and holds or extrapolates at its ends") {
  const std::string text = kHead + table_text("neither", "min=\"0\" max=\"8\"") + kTail;
  const DavemlModel held(read_daveml_file(write_dml("table_held", text)).description);
  // std::to_string keeps 6 decimals: the stored values are f to 5e-7.
  constexpr double kPrinted = 5e-7;
  CHECK(table_at(held, 1.0, 0.0) == doctest::Approx(bilinear(1.0, 0.0)).epsilon(kRoundoff));
  CHECK(std::fabs(table_at(held, 0.5, 5.0) - bilinear(0.5, 5.0)) <= kPrinted);
  CHECK(std::fabs(table_at(held, 1.5, 2.5) - bilinear(1.5, 2.5)) <= kPrinted);
  // x beyond its breakpoints is held at 2 (extrapolate="neither"); y is limited to max="8".
  CHECK(std::fabs(table_at(held, 3.0, 9.0) - bilinear(2.0, 8.0)) <= kPrinted);
  CHECK(std::fabs(table_at(held, -1.0, 5.0) - bilinear(0.0, 5.0)) <= kPrinted);

  const std::string both = kHead + table_text("both", "") + kTail;
  const DavemlModel extrapolated(read_daveml_file(write_dml("table_both", both)).description);
  CHECK(std::fabs(table_at(extrapolated, 3.0, 5.0) - bilinear(3.0, 5.0)) <= 4 * kPrinted);
  CHECK(std::fabs(table_at(extrapolated, -1.0, 5.0) - bilinear(-1.0, 5.0)) <= 4 * kPrinted);
  CHECK(std::fabs(table_at(extrapolated, 1.0, 20.0) - bilinear(1.0, 10.0)) <= kPrinted);  // y holds

  const std::string lower = kHead + table_text("min", "") + kTail;
  const DavemlModel below(read_daveml_file(write_dml("table_min", lower)).description);
  CHECK(std::fabs(table_at(below, -1.0, 5.0) - bilinear(-1.0, 5.0)) <= 4 * kPrinted);
  CHECK(std::fabs(table_at(below, 3.0, 5.0) - bilinear(2.0, 5.0)) <= kPrinted);
}

TEST_CASE("variables keep their units, flags and defaults; an input without initialValue defaults to NaN") {
  const std::string text = kHead + table_text("neither", "") + kTail;
  const DavemlModel model(read_daveml_file(write_dml("flags", text)).description);
  const std::size_t y = *model.find("y");
  CHECK(model.variable(y).units == "ft_s");
  CHECK(model.variable(y).is_input);
  CHECK(*model.find_by_name("fOut") == *model.find("f"));
  CHECK(model.variable(*model.find("f")).is_output);
  CHECK(model.inputs().size() == 2);
  CHECK(model.initial_values()[y] == 5.0);
  CHECK(std::isnan(model.initial_values()[*model.find("x")]));
  std::vector<double> v = model.initial_values();
  model.evaluate(v);
  CHECK(std::isnan(v[*model.find("f")]));
}

std::string calc(const std::string& id, const std::string& math, const std::string& extra = "") {
  return "  <variableDef varID=\"" + id + "\" units=\"nd\"" + extra + ">" + kMathOpen + math + kMathClose +
         "</variableDef>\n";
}

TEST_CASE("MathML: arithmetic, functions, relations, logic and piecewise give their analytic values") {
  const std::string x = "<ci>x</ci>", y = "<ci>y</ci>";
  const auto ap = [](const std::string& op, const std::string& args) {
    return "<apply><" + op + "/>" + args + "</apply>";
  };
  const std::string pw = "<piecewise><piece><apply><minus/>" + x + "</apply>" + ap("lt", x + "<cn>0</cn>") +
                         "</piece>"
                         "<piece>" +
                         ap("power", x + "<cn>2</cn>") +
                         ap("and", ap("geq", x + "<cn>0</cn>") + ap("lt", x + "<cn>1</cn>")) +
                         "</piece><otherwise><cn>1</cn></otherwise></piecewise>";
  // Defined before what they use: the order is the model's, not the file's.
  const std::string body =
      calc("sum", ap("plus", x + y + "<cn>+1.5</cn>")) + calc("neg", ap("minus", x)) +
      calc("quot", ap("divide", x + y)) +
      calc("trig", ap("plus", ap("sin", x) + ap("cos", y) + ap("tan", x))) +
      calc("inv", ap("plus", ap("arcsin", "<cn>0.5</cn>") + ap("arccos", "<cn>0.5</cn>") + ap("arctan", y))) +
      calc("at2",
           "<apply><csymbol definitionURL=\"http://daveml.org/function_spaces.html#atan2\" "
           "encoding=\"text\">atan2</csymbol>" +
               x + y + "</apply>") +
      calc("ext", ap("min", x + y + "<cn>-7</cn>")) + calc("big", ap("max", x + y)) +
      calc("fn", ap("plus",
                    ap("abs", ap("minus", y)) + ap("root", y) + ap("exp", x) + ap("ln", y) + ap("log", y))) +
      calc("rounding", ap("plus", ap("floor", "<cn>-1.5</cn>") + ap("ceiling", "<cn>1.2</cn>"))) +
      calc("logic", ap("plus", ap("or", ap("eq", x + y) + ap("neq", x + y)) + ap("not", ap("gt", x + y)) +
                                   ap("xor", ap("leq", x + y) + "<true/>"))) +
      calc("consts", ap("times", "<pi/><exponentiale/>")) + calc("pw", "<apply>" + pw + "</apply>") +
      calc("pw_bare", pw) +
      calc("limited", ap("times", "<cn>10</cn>" + y), " minValue=\"-1\" maxValue=\"5\"") +
      "  <variableDef varID=\"x\" units=\"nd\"><isInput/></variableDef>\n"
      "  <variableDef varID=\"y\" units=\"nd\"><isInput/></variableDef>\n";
  const DavemlModel model(read_daveml_file(write_dml("mathml", kHead + body + kTail)).description);
  const auto at = [&](double xv, double yv) {
    std::vector<double> v = model.initial_values();
    v[*model.find("x")] = xv;
    v[*model.find("y")] = yv;
    model.evaluate(v);
    return [v, &model](const char* id) { return v[*model.find(id)]; };
  };
  const double xv = 0.25, yv = 3.0;
  const auto r = at(xv, yv);
  CHECK(r("sum") == xv + yv + 1.5);
  CHECK(r("neg") == -xv);
  CHECK(r("quot") == xv / yv);
  CHECK(r("trig") == std::sin(xv) + std::cos(yv) + std::tan(xv));
  CHECK(r("inv") == std::asin(0.5) + std::acos(0.5) + std::atan(yv));
  CHECK(r("at2") == std::atan2(xv, yv));
  CHECK(r("ext") == -7.0);
  CHECK(r("big") == yv);
  CHECK(r("fn") == std::fabs(-yv) + std::sqrt(yv) + std::exp(xv) + std::log(yv) + std::log10(yv));
  CHECK(r("rounding") == -2.0 + 2.0);
  CHECK(r("logic") == 1.0 + 1.0 + 0.0);  // or(eq, neq) = 1; not(x > y) = 1; xor(x <= y, true) = 0
  CHECK(r("consts") == std::numbers::pi * std::numbers::e);
  CHECK(r("pw") == xv * xv);
  CHECK(r("limited") == 5.0);  // 10 y = 30, limited by maxValue
  CHECK(at(-2.0, 1.0)("pw") == 2.0);
  CHECK(at(-2.0, 1.0)("pw_bare") == 2.0);
  CHECK(at(3.0, 1.0)("pw") == 1.0);
  CHECK(at(3.0, -1.0)("limited") == -1.0);
}

TEST_CASE("a piecewise with no otherwise and no true condition is NaN") {
  const std::string body =
      "  <variableDef varID=\"x\" units=\"nd\"><isInput/></variableDef>\n" +
      calc("p", "<piecewise><piece><cn>1</cn><apply><gt/><ci>x</ci><cn>0</cn></apply></piece></piecewise>");
  const DavemlModel model(read_daveml_file(write_dml("piecewise_nan", kHead + body + kTail)).description);
  std::vector<double> v = model.initial_values();
  v[*model.find("x")] = -1.0;
  model.evaluate(v);
  CHECK(std::isnan(v[*model.find("p")]));
}

/// A malformed file: its body, the text on the line the error must name, and the problem.
struct BadFile {
  const char* name;
  std::string body;
  const char* needle;
  const char* problem;
};

std::string wrong_point_count() {
  std::string body = table_text("neither", "");
  const std::size_t first = body.find("<dataTable>") + std::string("<dataTable>").size();
  body.erase(first, body.find(',', first) - first + 1);  // the first value and its comma
  return body;
}

std::string missing_breakpoint_set() {
  std::string body = table_text("neither", "");
  const std::string y = "<bpRef bpID=\"Y\"/>";
  return body.replace(body.find(y), y.size(), "\n<bpRef bpID=\"NOPE\"/>");
}

TEST_CASE("each malformed file gives one line naming the file, the line and the problem") {
  // libxml2 gives an element the line of its start tag's end; MathML
  // qualifiers (degree, logbase) are not supported (<root/> is the square root).
  const std::vector<BadFile> cases = {
      {"wrong_points", wrong_point_count(), "<dataTable>",
       "<dataTable>: table 'of function f of x and y' has 5 values; expected 6 = X (3) x Y (2)"},
      {"unknown_mathml", calc("s", "<apply>\n<sinh/><cn>1</cn></apply>"), "<sinh/>",
       "<sinh>: unknown MathML operator"},
      {"unknown_leaf", calc("t", "<apply><plus/>\n<mi>x</mi><cn>1</cn></apply>"), "<mi>",
       "<mi>: unknown MathML element"},
      {"qualifier", calc("u", "<apply><root/>\n<degree><cn>3</cn></degree><cn>8</cn></apply>"), "<degree>",
       "<degree>: unknown MathML element"},
      {"unknown_attribute", "  <variableDef varID=\"x\"\n units=\"nd\" colour=\"red\"/>\n", "colour",
       "<variableDef>: unknown attribute 'colour' (expected one of: name, varID"},
      {"unknown_element", "  <variableDef varID=\"x\" units=\"nd\">\n<isFoo/></variableDef>\n", "<isFoo/>",
       "<isFoo>: unknown element inside <variableDef>"},
      {"ungridded", "\n  <ungriddedTableDef/>\n", "<ungriddedTableDef", "<ungriddedTableDef>: not supported"},
      {"self", calc("a", "<apply><plus/><ci>a</ci><cn>1</cn></apply>"), "varID=\"a\"",
       "<variableDef>: 'a' depends on itself: a -> a"},
      {"loop", calc("b", "<ci>c</ci>") + calc("c", "<apply><abs/><ci>b</ci></apply>"), "varID=\"b\"",
       "'b' depends on itself: b -> c -> b"},
      {"missing_bp", missing_breakpoint_set(), "bpID=\"NOPE\"",
       "<bpRef>: breakpoint set 'NOPE' is not defined (no breakpointDef with that bpID)"},
      {"missing_var", calc("g", "<apply><plus/>\n<ci>ghost</ci><cn>1</cn></apply>"), "<ci>ghost",
       "<ci>: variable 'ghost' is not defined"},
      {"nan_token", "  <breakpointDef bpID=\"B\"><bpVals>1, 2,\n 3, x4, 5</bpVals></breakpointDef>\n", "x4",
       "<bpVals>: value 3: expected a finite number, got 'x4'"},
      {"init", "  <variableDef varID=\"v\" units=\"nd\"\n initialValue=\"(2/5)pi\"/>\n", "(2/5)pi",
       "<variableDef>: initialValue: expected a finite number, got '(2/5)pi'"},
      {"broken_xml", "  <variableDef varID=\"v\" units=\"nd\">\n</variable>\n", "</variable>", "<xml>:"},
  };
  for (const BadFile& c : cases) {
    INFO("case " << c.name);
    check_error(c.name, c.body, c.needle, c.problem);
  }
}

TEST_CASE("a file that does not exist is one line naming it") {
  const std::string path = (test::temp_dir() / "rlvsim_daveml_absent.dml").string();
  CHECK_THROWS_WITH_AS(read_daveml_file(path), (path + ":0: <file>: cannot be read (no such file)").c_str(),
                       DavemlError);
}

}  // namespace
}  // namespace rlvsim
