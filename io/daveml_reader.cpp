#include "io/daveml_reader.h"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string_view>
#include <unordered_map>
#include <utility>

namespace rlvsim {
namespace {

/// What an element of the DAVE-ML 2.0 DTD may carry: its attributes, its
/// child elements, and whether it holds text.
struct Rule {
  std::vector<std::string_view> attributes;
  std::vector<std::string_view> children;
  bool text = false;
};

/// Every non-MathML element the reader accepts (DAVE-ML 2.0 DTD, less what
/// kUnsupported names). MathML below <math> is checked as it is compiled.
const std::unordered_map<std::string_view, Rule>& rules() {
  static const std::unordered_map<std::string_view, Rule> table = {
      {"DAVEfunc",
       {{}, {"fileHeader", "variableDef", "breakpointDef", "griddedTableDef", "function", "checkData"}}},
      {"fileHeader",
       {{"name"},
        {"author", "creationDate", "fileCreationDate", "fileVersion", "description", "reference",
         "modificationRecord", "provenance"}}},
      {"author", {{"name", "org", "xns", "email"}, {"address", "contactInfo"}}},
      {"address", {{}, {}, true}},
      {"contactInfo", {{"contactInfoType", "contactLocation"}, {}, true}},
      {"creationDate", {{"date"}, {}}},
      {"fileCreationDate", {{"date"}, {}}},
      {"fileVersion", {{}, {}, true}},
      {"description", {{}, {}, true}},
      {"reference",
       {{"refID", "author", "title", "classification", "accession", "date", "xlink:href", "xlink:type",
         "href"},
        {"description"}}},
      {"modificationRecord", {{"modID", "date", "refID"}, {"author", "description", "extraDocRef"}}},
      {"extraDocRef", {{"refID"}, {}}},
      {"provenance",
       {{"provID"}, {"author", "creationDate", "documentRef", "modificationRef", "description"}}},
      {"documentRef", {{"refID", "docID", "modID"}, {}}},
      {"modificationRef", {{"modID"}, {}}},
      {"variableDef",
       {{"name", "varID", "units", "axisSystem", "sign", "alias", "symbol", "initialValue", "minValue",
         "maxValue"},
        {"description", "calculation", "isInput", "isControl", "isDisturbance", "isState", "isStateDeriv",
         "isOutput", "isStdAIAA", "provenance"}}},
      {"calculation", {{}, {"math"}}},
      {"isInput", {}},
      {"isControl", {}},
      {"isDisturbance", {}},
      {"isState", {}},
      {"isStateDeriv", {}},
      {"isOutput", {}},
      {"isStdAIAA", {}},
      {"breakpointDef", {{"name", "bpID", "units"}, {"description", "bpVals"}}},
      {"bpVals", {{}, {}, true}},
      {"griddedTableDef",
       {{"name", "gtID", "units"}, {"description", "provenance", "breakpointRefs", "dataTable"}}},
      {"breakpointRefs", {{}, {"bpRef"}}},
      {"bpRef", {{"bpID"}, {}}},
      {"dataTable", {{}, {}, true}},
      {"function",
       {{"name"}, {"description", "provenance", "independentVarRef", "dependentVarRef", "functionDefn"}}},
      {"independentVarRef", {{"varID", "min", "max", "extrapolate", "interpolate"}, {}}},
      {"dependentVarRef", {{"varID"}, {}}},
      {"functionDefn", {{"name"}, {"griddedTableRef", "griddedTableDef"}}},
      {"griddedTableRef", {{"gtID"}, {}}},
      {"checkData", {{}, {"provenance", "staticShot"}}},
      {"staticShot", {{"name", "refID"}, {"description", "checkInputs", "internalValues", "checkOutputs"}}},
      {"checkInputs", {{}, {"signal"}}},
      {"internalValues", {{}, {"signal"}}},
      {"checkOutputs", {{}, {"signal"}}},
      {"signal", {{}, {"signalName", "signalUnits", "signalValue", "tol", "varID"}}},
      {"signalName", {{}, {}, true}},
      {"signalUnits", {{}, {}, true}},
      {"signalValue", {{}, {}, true}},
      {"tol", {{}, {}, true}},
      {"varID", {{}, {}, true}},
  };
  return table;
}

/// DAVE-ML elements the reader knows and does not evaluate.
constexpr std::array<std::string_view, 5> kUnsupported = {
    "ungriddedTableDef", "ungriddedTableRef", "independentVarPts", "dependentVarPts", "uncertainty"};

/// MathML operator elements (empty, the first child of an apply).
const std::unordered_map<std::string_view, MathOp>& math_operators() {
  static const std::unordered_map<std::string_view, MathOp> table = {
      {"plus", MathOp::kPlus},     {"minus", MathOp::kMinus},   {"times", MathOp::kTimes},
      {"divide", MathOp::kDivide}, {"power", MathOp::kPower},   {"abs", MathOp::kAbs},
      {"root", MathOp::kSqrt},     {"exp", MathOp::kExp},       {"ln", MathOp::kLn},
      {"log", MathOp::kLog10},     {"floor", MathOp::kFloor},   {"ceiling", MathOp::kCeiling},
      {"sin", MathOp::kSin},       {"cos", MathOp::kCos},       {"tan", MathOp::kTan},
      {"arcsin", MathOp::kArcsin}, {"arccos", MathOp::kArccos}, {"arctan", MathOp::kArctan},
      {"min", MathOp::kMin},       {"max", MathOp::kMax},       {"eq", MathOp::kEq},
      {"neq", MathOp::kNeq},       {"lt", MathOp::kLt},         {"leq", MathOp::kLeq},
      {"gt", MathOp::kGt},         {"geq", MathOp::kGeq},       {"and", MathOp::kAnd},
      {"or", MathOp::kOr},         {"xor", MathOp::kXor},       {"not", MathOp::kNot},
  };
  return table;
}

/// MathML constants: their values.
const std::unordered_map<std::string_view, double>& math_constants() {
  static const std::unordered_map<std::string_view, double> table = {
      {"pi", std::numbers::pi}, {"exponentiale", std::numbers::e}, {"true", 1.0}, {"false", 0.0}};
  return table;
}

std::string_view name_of(const xmlNode* n) { return reinterpret_cast<const char*>(n->name); }

std::string attribute_name(const xmlAttr* a) {
  std::string name = reinterpret_cast<const char*>(a->name);
  if (a->ns != nullptr && a->ns->prefix != nullptr)
    name = reinterpret_cast<const char*>(a->ns->prefix) + (":" + name);
  return name;
}

std::vector<const xmlNode*> element_children(const xmlNode* n) {
  std::vector<const xmlNode*> out;
  for (const xmlNode* c = n->children; c != nullptr; c = c->next) {
    if (c->type == XML_ELEMENT_NODE) out.push_back(c);
  }
  return out;
}

std::vector<const xmlNode*> children_named(const xmlNode* n, std::string_view name) {
  std::vector<const xmlNode*> out = element_children(n);
  std::erase_if(out, [name](const xmlNode* c) { return name_of(c) != name; });
  return out;
}

std::string join(const std::vector<std::string_view>& words) {
  std::string out;
  for (const std::string_view w : words) out += (out.empty() ? "" : ", ") + std::string(w);
  return out.empty() ? "none" : out;
}

bool blank(std::string_view s) {
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; });
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return "";
  return std::string(s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1));
}

/// One DAVE-ML file being read: its path (for messages) and the helpers
/// that turn elements into the description.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const xmlNode* n, const std::string& problem) const {
    throw DavemlError(path_, line(n), std::string(name_of(n)), problem);
  }
  static int line(const xmlNode* n) { return static_cast<int>(xmlGetLineNo(n)); }

  /// Checks n and its subtree against rules() (MathML left to math()).
  void check_structure(const xmlNode* n) const {
    const auto rule = rules().find(name_of(n));
    if (rule == rules().end()) fail(n, "unknown element");
    for (const xmlAttr* a = n->properties; a != nullptr; a = a->next) {
      const std::string name = attribute_name(a);
      if (std::find(rule->second.attributes.begin(), rule->second.attributes.end(), name) ==
          rule->second.attributes.end()) {
        fail(n, "unknown attribute '" + name + "' (expected one of: " + join(rule->second.attributes) + ")");
      }
    }
    for (const xmlNode* c = n->children; c != nullptr; c = c->next) {
      if (c->type == XML_TEXT_NODE || c->type == XML_CDATA_SECTION_NODE) {
        if (!rule->second.text && !blank(reinterpret_cast<const char*>(c->content))) {
          fail(n, "unexpected text '" + trim(reinterpret_cast<const char*>(c->content)).substr(0, 40) + "'");
        }
        continue;
      }
      if (c->type != XML_ELEMENT_NODE) continue;
      const auto& allowed = rule->second.children;
      if (std::find(allowed.begin(), allowed.end(), name_of(c)) == allowed.end()) {
        const bool unsupported =
            std::find(kUnsupported.begin(), kUnsupported.end(), name_of(c)) != kUnsupported.end();
        fail(c, unsupported ? "not supported by this reader (docs/daveml.md)"
                            : "unknown element inside <" + std::string(name_of(n)) +
                                  "> (expected one of: " + join(allowed) + ")");
      }
      if (name_of(c) != "math") check_structure(c);
    }
  }

  std::optional<std::string> attribute(const xmlNode* n, const char* name) const {
    xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
    if (v == nullptr) return std::nullopt;
    std::string s = reinterpret_cast<const char*>(v);
    xmlFree(v);
    return s;
  }

  std::string required_attribute(const xmlNode* n, const char* name) const {
    std::optional<std::string> v = attribute(n, name);
    if (!v || trim(*v).empty()) fail(n, std::string("expected attribute ") + name);
    return *v;
  }

  double number(const xmlNode* n, std::string_view what, std::string_view text, int at_line) const {
    std::string_view s = text;
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double x = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(x)) {
      throw DavemlError(path_, at_line, std::string(name_of(n)),
                        std::string(what) + ": expected a finite number, got '" + std::string(text) + "'");
    }
    return x;
  }

  std::optional<double> number_attribute(const xmlNode* n, const char* name) const {
    const std::optional<std::string> v = attribute(n, name);
    if (!v) return std::nullopt;
    return number(n, name, trim(*v), line(n));
  }

  /// The element's text (its text children, comments left out), trimmed.
  std::string text(const xmlNode* n) const {
    std::string out;
    for (const xmlNode* c = n->children; c != nullptr; c = c->next) {
      if (c->type == XML_TEXT_NODE || c->type == XML_CDATA_SECTION_NODE)
        out += reinterpret_cast<const char*>(c->content);
    }
    return trim(out);
  }

  /// Numbers separated by commas and/or white space; each error names the
  /// line of its token, counted from the element's start tag through the
  /// text and comments inside (libxml2 dates a text node by its end).
  std::vector<double> numbers(const xmlNode* n) const {
    std::vector<double> out;
    int at = line(n);
    for (const xmlNode* c = n->children; c != nullptr; c = c->next) {
      const std::string_view s = c->content != nullptr ? reinterpret_cast<const char*>(c->content) : "";
      if (c->type != XML_TEXT_NODE && c->type != XML_CDATA_SECTION_NODE) {
        at += static_cast<int>(std::count(s.begin(), s.end(), '\n'));
        continue;
      }
      std::size_t i = 0;
      while (i < s.size()) {
        if (s[i] == '\n') ++at;
        if (s[i] == ',' || s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r') {
          ++i;
          continue;
        }
        const std::size_t j = s.find_first_of(", \t\r\n", i);
        const std::string_view token =
            s.substr(i, j == std::string_view::npos ? std::string_view::npos : j - i);
        out.push_back(number(n, "value " + std::to_string(out.size()), token, at));
        i += token.size();
      }
    }
    return out;
  }

  const xmlNode* child(const xmlNode* n, std::string_view name) const {
    for (const xmlNode* c : element_children(n)) {
      if (name_of(c) == name) return c;
    }
    return nullptr;
  }

  const xmlNode* required_child(const xmlNode* n, std::string_view name) const {
    const xmlNode* c = child(n, name);
    if (c == nullptr) fail(n, "expected a <" + std::string(name) + "> element");
    return c;
  }

  /// An item of type T with the element's name attribute ("" if absent) and line.
  template <class T>
  T named(const xmlNode* n) const {
    T item;
    item.name = attribute(n, "name").value_or("");
    item.line = line(n);
    return item;
  }

  DavemlVariable variable(const xmlNode* n) const {
    DavemlVariable v = named<DavemlVariable>(n);
    v.var_id = required_attribute(n, "varID");
    v.units = required_attribute(n, "units");
    v.initial_value = number_attribute(n, "initialValue");
    v.min_value = number_attribute(n, "minValue");
    v.max_value = number_attribute(n, "maxValue");
    v.is_input = child(n, "isInput") != nullptr;
    v.is_output = child(n, "isOutput") != nullptr;
    if (const xmlNode* calc = child(n, "calculation")) v.calculation = math(required_child(calc, "math"));
    return v;
  }

  DavemlBreakpointSet breakpoint_set(const xmlNode* n) const {
    return {required_attribute(n, "bpID"), attribute(n, "name").value_or(""),
            attribute(n, "units").value_or(""), numbers(required_child(n, "bpVals")), line(n)};
  }

  DavemlGriddedTable gridded_table(const xmlNode* n) const {
    DavemlGriddedTable t = named<DavemlGriddedTable>(n);
    t.gt_id = attribute(n, "gtID").value_or("");
    for (const xmlNode* bp : element_children(required_child(n, "breakpointRefs"))) {
      t.bp_ids.push_back(required_attribute(bp, "bpID"));
      t.bp_lines.push_back(line(bp));
    }
    if (t.bp_ids.empty()) fail(child(n, "breakpointRefs"), "expected at least one <bpRef>");
    const xmlNode* data = required_child(n, "dataTable");
    t.values = numbers(data);
    t.data_line = line(data);
    return t;
  }

  DavemlIndependentVar independent_var(const xmlNode* n) const {
    DavemlIndependentVar in;
    in.var_id = required_attribute(n, "varID");
    in.min = number_attribute(n, "min");
    in.max = number_attribute(n, "max");
    const std::string extrapolate = attribute(n, "extrapolate").value_or("neither");
    static const std::unordered_map<std::string, DavemlExtrapolate> kWords = {
        {"neither", DavemlExtrapolate::kNeither},
        {"min", DavemlExtrapolate::kMin},
        {"max", DavemlExtrapolate::kMax},
        {"both", DavemlExtrapolate::kBoth}};
    const auto it = kWords.find(extrapolate);
    if (it == kWords.end())
      fail(n, "extrapolate: expected neither, min, max or both, got '" + extrapolate + "'");
    in.extrapolate = it->second;
    const std::string interpolate = attribute(n, "interpolate").value_or("linear");
    if (interpolate != "linear") {
      fail(n, "interpolate: only 'linear' is supported, got '" + interpolate + "' (docs/daveml.md)");
    }
    in.line = line(n);
    return in;
  }

  DavemlFunction function(const xmlNode* n) const {
    DavemlFunction f = named<DavemlFunction>(n);
    for (const xmlNode* c : children_named(n, "independentVarRef")) f.inputs.push_back(independent_var(c));
    if (f.inputs.empty()) fail(n, "expected at least one <independentVarRef>");
    const xmlNode* out = required_child(n, "dependentVarRef");
    f.output_var_id = required_attribute(out, "varID");
    f.output_line = line(out);
    const xmlNode* defn = required_child(n, "functionDefn");
    if (const xmlNode* t = child(defn, "griddedTableDef")) {
      f.table = gridded_table(t);
    } else {
      f.table_ref = required_attribute(required_child(defn, "griddedTableRef"), "gtID");
    }
    return f;
  }

  DavemlSignal signal(const xmlNode* n) const {
    DavemlSignal s;
    if (const xmlNode* c = child(n, "signalName")) s.name = text(c);
    if (const xmlNode* c = child(n, "varID")) s.var_id = text(c);
    if (s.name.empty() && s.var_id.empty()) fail(n, "expected a <signalName> or a <varID>");
    if (const xmlNode* c = child(n, "signalUnits")) s.units = text(c);
    const xmlNode* value = required_child(n, "signalValue");
    s.text = text(value);
    s.value = number(value, "signalValue", s.text, line(value));
    if (const xmlNode* c = child(n, "tol")) s.tolerance = number(c, "tol", text(c), line(c));
    s.line = line(n);
    return s;
  }

  DavemlStaticShot static_shot(const xmlNode* n) const {
    DavemlStaticShot shot = named<DavemlStaticShot>(n);
    const auto signals = [&](const char* part, std::vector<DavemlSignal>& out) {
      if (const xmlNode* c = child(n, part)) {
        for (const xmlNode* s : children_named(c, "signal")) out.push_back(signal(s));
      }
    };
    signals("checkInputs", shot.inputs);
    signals("internalValues", shot.internal_values);
    signals("checkOutputs", shot.outputs);
    if (shot.outputs.empty()) fail(n, "expected <checkOutputs> with at least one <signal>");
    return shot;
  }

  // ---- MathML ------------------------------------------------------------------

  /// The expression of a <math> element.
  DavemlMath math(const xmlNode* n) const {
    reject_attributes(n);
    const std::vector<const xmlNode*> kids = element_children(n);
    if (kids.size() != 1) fail(n, "expected one MathML expression, got " + std::to_string(kids.size()));
    return expression(kids[0]);
  }

  void reject_attributes(const xmlNode* n, std::initializer_list<std::string_view> allowed = {}) const {
    for (const xmlAttr* a = n->properties; a != nullptr; a = a->next) {
      const std::string name = attribute_name(a);
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        fail(n, "unknown attribute '" + name + "'");
      }
    }
  }

  DavemlMath leaf(const xmlNode* n, MathOp op) const {
    DavemlMath m;
    m.op = op;
    m.line = line(n);
    if (!element_children(n).empty()) fail(n, "expected text only");
    return m;
  }

  DavemlMath expression(const xmlNode* n) const {
    const std::string_view name = name_of(n);
    if (name == "cn") {
      reject_attributes(n, {"type"});
      const std::string type = attribute(n, "type").value_or("real");
      if (type != "real" && type != "integer") fail(n, "type: expected real or integer, got '" + type + "'");
      DavemlMath m = leaf(n, MathOp::kNumber);
      m.number = number(n, "value", text(n), line(n));
      return m;
    }
    if (name == "ci") {
      reject_attributes(n);
      DavemlMath m = leaf(n, MathOp::kVariable);
      m.variable = text(n);
      if (m.variable.empty()) fail(n, "expected a varID");
      return m;
    }
    if (const auto c = math_constants().find(name); c != math_constants().end()) {
      reject_attributes(n);
      DavemlMath m = leaf(n, MathOp::kNumber);
      m.number = c->second;
      return m;
    }
    if (name == "piecewise") return piecewise(n);
    if (name == "apply") return apply(n);
    fail(n, "unknown MathML element (expected apply, ci, cn, piecewise or a constant)");
  }

  DavemlMath piecewise(const xmlNode* n) const {
    reject_attributes(n);
    DavemlMath m;
    m.op = MathOp::kPiecewise;
    m.line = line(n);
    for (const xmlNode* c : element_children(n)) {
      reject_attributes(c);
      const std::vector<const xmlNode*> parts = element_children(c);
      if (name_of(c) == "piece") {
        if (m.has_otherwise) fail(c, "expected no <piece> after <otherwise>");
        if (parts.size() != 2)
          fail(c, "expected a value and a condition, got " + std::to_string(parts.size()) + " elements");
        m.args.push_back(expression(parts[0]));
        m.args.push_back(expression(parts[1]));
      } else if (name_of(c) == "otherwise") {
        if (m.has_otherwise) fail(c, "expected one <otherwise>");
        if (parts.size() != 1)
          fail(c, "expected one value, got " + std::to_string(parts.size()) + " elements");
        m.args.push_back(expression(parts[0]));
        m.has_otherwise = true;
      } else {
        fail(c, "unknown element inside <piecewise> (expected piece or otherwise)");
      }
    }
    if (m.args.empty()) fail(n, "expected at least one <piece> or <otherwise>");
    return m;
  }

  DavemlMath apply(const xmlNode* n) const {
    reject_attributes(n);
    const std::vector<const xmlNode*> kids = element_children(n);
    if (kids.empty()) fail(n, "expected an operator and its operands");
    const xmlNode* head = kids.front();
    if (name_of(head) == "piecewise" && kids.size() == 1) return piecewise(head);
    DavemlMath m;
    m.line = line(head);
    if (name_of(head) == "csymbol") {
      reject_attributes(head, {"definitionURL", "encoding"});
      const std::string url = attribute(head, "definitionURL").value_or("");
      const std::string symbol = text(head);
      if (symbol != "atan2" && !url.ends_with("#atan2")) {
        fail(head, "unknown function '" + symbol + "' (expected atan2, DAVE-ML function space)");
      }
      m.op = MathOp::kAtan2;
    } else if (const auto op = math_operators().find(name_of(head)); op != math_operators().end()) {
      reject_attributes(head);
      if (!text(head).empty() || !element_children(head).empty())
        fail(head, "expected an empty operator element");
      m.op = op->second;
    } else {
      fail(head, "unknown MathML operator (expected one of the operators in docs/daveml.md)");
    }
    for (std::size_t k = 1; k < kids.size(); ++k) m.args.push_back(expression(kids[k]));
    return m;
  }

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

struct DocFree {
  void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};
struct ContextFree {
  void operator()(xmlParserCtxt* c) const { xmlFreeParserCtxt(c); }
};

std::unique_ptr<xmlDoc, DocFree> parse_xml(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw DavemlError(path, 0, "file", "cannot be read (no such file)");
  xmlInitParser();
  std::unique_ptr<xmlParserCtxt, ContextFree> context(xmlNewParserCtxt());
  if (!context) throw DavemlError(path, 0, "file", "libxml2 could not make a parser context");
  // No network, no external DTD; lines beyond 65535 kept; errors reported here, not on stderr.
  const int options = XML_PARSE_NONET | XML_PARSE_BIG_LINES | XML_PARSE_NOERROR | XML_PARSE_NOWARNING;
  std::unique_ptr<xmlDoc, DocFree> doc(xmlCtxtReadFile(context.get(), path.c_str(), nullptr, options));
  if (!doc) {
    const xmlError* e = xmlCtxtGetLastError(context.get());
    throw DavemlError(path, e != nullptr ? e->line : 0, "xml",
                      e != nullptr && e->message != nullptr ? trim(e->message) : "not well-formed XML");
  }
  return doc;
}

}  // namespace

DavemlFile read_daveml_file(const std::string& path) {
  const auto doc = parse_xml(path);
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  const Reader r(path);
  if (root == nullptr || name_of(root) != "DAVEfunc") {
    throw DavemlError(path, root != nullptr ? Reader::line(root) : 0,
                      root != nullptr ? std::string(name_of(root)) : "xml",
                      "expected the root element <DAVEfunc>");
  }
  r.check_structure(root);
  DavemlFile file;
  DavemlDescription& d = file.description;
  d.source = path;
  for (const xmlNode* c : element_children(root)) {
    const std::string_view name = name_of(c);
    if (name == "fileHeader") d.name = r.attribute(c, "name").value_or("");
    if (name == "variableDef") d.variables.push_back(r.variable(c));
    if (name == "breakpointDef") d.breakpoint_sets.push_back(r.breakpoint_set(c));
    if (name == "griddedTableDef") d.tables.push_back(r.gridded_table(c));
    if (name == "function") d.functions.push_back(r.function(c));
    if (name == "checkData") {
      for (const xmlNode* s : children_named(c, "staticShot")) file.check_shots.push_back(r.static_shot(s));
    }
  }
  return file;
}

}  // namespace rlvsim
