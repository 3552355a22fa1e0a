#include "model/daveml_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace rlvsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

/// The n-ary operators and piecewise (DavemlModel::eval_many).
bool is_many(MathOp op) {
  switch (op) {
    case MathOp::kPlus:
    case MathOp::kTimes:
    case MathOp::kMin:
    case MathOp::kMax:
    case MathOp::kAnd:
    case MathOp::kOr:
    case MathOp::kXor:
    case MathOp::kPiecewise:
      return true;
    default:
      return false;
  }
}

/// The operand counts an operator accepts: [min, max].
std::pair<std::size_t, std::size_t> arity(MathOp op) {
  constexpr std::size_t kMany = std::numeric_limits<std::size_t>::max();
  if (is_many(op)) return {1, kMany};
  switch (op) {
    case MathOp::kNumber:
    case MathOp::kVariable:
      return {0, 0};
    case MathOp::kMinus:
      return {1, 2};
    case MathOp::kDivide:
    case MathOp::kPower:
    case MathOp::kAtan2:
    case MathOp::kEq:
    case MathOp::kNeq:
    case MathOp::kLt:
    case MathOp::kLeq:
    case MathOp::kGt:
    case MathOp::kGeq:
      return {2, 2};
    default:
      return {1, 1};  // the unary functions and not
  }
}

std::string describe_arity(std::pair<std::size_t, std::size_t> a) {
  if (a.first == a.second) return std::to_string(a.first);
  if (a.second == std::numeric_limits<std::size_t>::max()) return "at least " + std::to_string(a.first);
  return std::to_string(a.first) + " or " + std::to_string(a.second);
}

}  // namespace

DavemlError::DavemlError(std::string source, int line, std::string element, std::string problem)
    : std::runtime_error(one_line(source + ":" + std::to_string(line) + ": <" + element + ">: " + problem)),
      source_(std::move(source)),
      line_(line),
      element_(std::move(element)),
      problem_(std::move(problem)) {}

std::string_view math_op_name(MathOp op) {
  // Indexed by the enumerator, in MathOp's declaration order.
  static constexpr std::string_view kNames[] = {
      "cn",     "ci",     "plus",  "minus", "times",   "divide", "power",    "abs", "root",
      "exp",    "ln",     "log",   "floor", "ceiling", "sin",    "cos",      "tan", "arcsin",
      "arccos", "arctan", "atan2", "min",   "max",     "eq",     "neq",      "lt",  "leq",
      "gt",     "geq",    "and",   "or",    "xor",     "not",    "piecewise"};
  static_assert(std::size(kNames) == static_cast<std::size_t>(MathOp::kPiecewise) + 1);
  const auto i = static_cast<std::size_t>(op);
  return i < std::size(kNames) ? kNames[i] : std::string_view("unknown");
}

// ---- Compilation ----------------------------------------------------------------

/// Builds a DavemlModel from its description: definitions, then the
/// dependency order, then the compiled steps.
class DavemlModel::Compiler {
 public:
  Compiler(DavemlModel& model, const DavemlDescription& d) : m_(model), d_(d) {}

  void run() {
    index_variables();
    index_functions();
    order_variables();
    for (const std::size_t v : order_) m_.steps_.push_back(compile_step(v));
  }

 private:
  [[noreturn]] void fail(int line, std::string_view element, const std::string& problem) const {
    throw DavemlError(d_.source, line, std::string(element), problem);
  }

  void index_variables() {
    for (std::size_t i = 0; i < d_.variables.size(); ++i) {
      const DavemlVariable& v = d_.variables[i];
      const auto [it, fresh] = m_.by_id_.emplace(v.var_id, i);
      if (!fresh) {
        fail(v.line, "variableDef",
             "varID '" + v.var_id + "' is defined twice (first at line " +
                 std::to_string(d_.variables[it->second].line) + ")");
      }
      if (v.is_input && v.calculation) {
        fail(v.line, "variableDef",
             "'" + v.var_id + "' is an input (isInput) and has a calculation; expected one");
      }
      m_.variables_.push_back({v.var_id, v.name, v.units, v.is_input, v.is_output});
      m_.defaults_.push_back(v.initial_value.value_or(0.0));
    }
    std::unordered_map<std::string, std::size_t> name_count;
    for (const DavemlVariable& v : d_.variables) ++name_count[v.name];
    for (std::size_t i = 0; i < d_.variables.size(); ++i) {
      if (!d_.variables[i].name.empty() && name_count[d_.variables[i].name] == 1) {
        m_.by_name_.emplace(d_.variables[i].name, i);
      }
    }
  }

  std::size_t variable_index(const std::string& var_id, int line, std::string_view element) const {
    const auto it = m_.by_id_.find(var_id);
    if (it == m_.by_id_.end())
      fail(line, element, "variable '" + var_id + "' is not defined (no variableDef with that varID)");
    return it->second;
  }

  void index_functions() {
    function_of_.assign(d_.variables.size(), kNone);
    for (std::size_t f = 0; f < d_.functions.size(); ++f) {
      const DavemlFunction& fn = d_.functions[f];
      const std::size_t out = variable_index(fn.output_var_id, fn.output_line, "dependentVarRef");
      const DavemlVariable& v = d_.variables[out];
      if (v.is_input || v.calculation || function_of_[out] != kNone) {
        const std::string other =
            v.is_input      ? "it is an input (isInput)"
            : v.calculation ? "it has a calculation (line " + std::to_string(v.line) + ")"
                            : "function '" + d_.functions[function_of_[out]].name + "' also defines it";
        fail(fn.output_line, "dependentVarRef", "variable '" + v.var_id + "' is defined twice: " + other);
      }
      function_of_[out] = f;
    }
    // A variable that nothing computes and that has no initialValue is an
    // input, flagged or not (the two-stage rocket's inputs carry no isInput).
    for (std::size_t i = 0; i < d_.variables.size(); ++i) {
      const DavemlVariable& v = d_.variables[i];
      const bool computed = v.calculation || function_of_[i] != kNone;
      VariableInfo& info = m_.variables_[i];
      info.is_input = v.is_input || (!computed && !v.initial_value);
      if (info.is_input && !v.initial_value) m_.defaults_[i] = std::numeric_limits<double>::quiet_NaN();
      if (info.is_input) m_.inputs_.push_back(i);
      if (v.is_output) m_.outputs_.push_back(i);
    }
  }

  void collect_references(const DavemlMath& math, std::vector<std::size_t>& out) const {
    if (math.op == MathOp::kVariable) out.push_back(variable_index(math.variable, math.line, "ci"));
    for (const DavemlMath& arg : math.args) collect_references(arg, out);
  }

  std::vector<std::size_t> dependencies(std::size_t v) const {
    std::vector<std::size_t> deps;
    if (d_.variables[v].calculation) collect_references(*d_.variables[v].calculation, deps);
    if (function_of_[v] != kNone) {
      for (const DavemlIndependentVar& in : d_.functions[function_of_[v]].inputs) {
        deps.push_back(variable_index(in.var_id, in.line, "independentVarRef"));
      }
    }
    return deps;
  }

  /// Depth-first post-order over the dependencies; a variable met again
  /// while on the path closes a cycle.
  void order_variables() {
    state_.assign(d_.variables.size(), Mark::kNew);
    for (std::size_t v = 0; v < d_.variables.size(); ++v) visit(v);
  }

  void visit(std::size_t v) {
    if (state_[v] == Mark::kDone) return;
    if (state_[v] == Mark::kOnPath) {
      std::string cycle;
      const auto start = std::find(path_.begin(), path_.end(), v);
      for (auto it = start; it != path_.end(); ++it) cycle += d_.variables[*it].var_id + " -> ";
      cycle += d_.variables[v].var_id;
      fail(d_.variables[v].line, "variableDef",
           "'" + d_.variables[v].var_id + "' depends on itself: " + cycle);
    }
    state_[v] = Mark::kOnPath;
    path_.push_back(v);
    for (const std::size_t dep : dependencies(v)) visit(dep);
    path_.pop_back();
    state_[v] = Mark::kDone;
    order_.push_back(v);
  }

  Step compile_step(std::size_t v) {
    const DavemlVariable& var = d_.variables[v];
    Step step;
    step.variable = v;
    step.min_value = var.min_value.value_or(-kInf);
    step.max_value = var.max_value.value_or(kInf);
    if (m_.variables_[v].is_input) {
      step.kind = StepKind::kInput;
    } else if (var.calculation) {
      step.kind = StepKind::kCalculation;
      step.index = m_.nodes_.size();
      m_.nodes_.emplace_back();
      current_variable_ = v;
      compile_node(*var.calculation, step.index);
    } else if (function_of_[v] != kNone) {
      step.kind = StepKind::kLookup;
      step.index = m_.lookups_.size();
      m_.lookups_.push_back(compile_lookup(d_.functions[function_of_[v]]));
    } else {
      step.kind = StepKind::kConstant;
      step.constant = *var.initial_value;  // set: a variable without one is an input (index_functions)
    }
    return step;
  }

  /// Fills nodes_[at] from math; its operands go to a new contiguous block.
  void compile_node(const DavemlMath& math, std::size_t at) {
    const auto [lo, hi] = arity(math.op);
    const std::string_view name = math_op_name(math.op);
    if (math.args.size() < lo || math.args.size() > hi) {
      fail(math.line, name,
           "expected " + describe_arity({lo, hi}) + " operands, got " + std::to_string(math.args.size()));
    }
    Node node;
    node.op = math.op;
    node.has_otherwise = math.has_otherwise;
    node.number = math.number;
    if (math.op == MathOp::kVariable) node.variable = variable_index(math.variable, math.line, "ci");
    if (math.op == MathOp::kLt || math.op == MathOp::kLeq || math.op == MathOp::kGt ||
        math.op == MathOp::kGeq) {
      m_.relations_.push_back(Relation{current_variable_, math.line});
      m_.relation_nodes_.push_back(at);
    }
    if (math.op == MathOp::kPiecewise && !math.has_otherwise && math.args.size() % 2 != 0) {
      fail(math.line, name, "expected value and condition pairs");
    }
    node.first = static_cast<std::uint32_t>(m_.nodes_.size());
    node.count = static_cast<std::uint32_t>(math.args.size());
    m_.nodes_[at] = node;
    m_.nodes_.resize(m_.nodes_.size() + math.args.size());
    for (std::size_t k = 0; k < math.args.size(); ++k) compile_node(math.args[k], node.first + k);
  }

  const DavemlGriddedTable& table_of(const DavemlFunction& fn) const {
    if (fn.table) return *fn.table;
    for (const DavemlGriddedTable& t : d_.tables) {
      if (t.gt_id == fn.table_ref) return t;
    }
    fail(fn.line, "griddedTableRef",
         "table '" + fn.table_ref + "' is not defined (no griddedTableDef with that gtID)");
  }

  const DavemlBreakpointSet& breakpoint_set(const std::string& bp_id, int line) const {
    for (const DavemlBreakpointSet& b : d_.breakpoint_sets) {
      if (b.bp_id == bp_id) return b;
    }
    fail(line, "bpRef", "breakpoint set '" + bp_id + "' is not defined (no breakpointDef with that bpID)");
  }

  Lookup compile_lookup(const DavemlFunction& fn) {
    const DavemlGriddedTable& t = table_of(fn);
    if (fn.inputs.size() != t.bp_ids.size()) {
      fail(fn.line, "function",
           "'" + fn.name + "' has " + std::to_string(fn.inputs.size()) +
               " independentVarRef for a table of " + std::to_string(t.bp_ids.size()) +
               " breakpoint sets; expected one per bpRef, in order");
    }
    std::vector<TableAxis> axes;
    std::size_t expected = 1;
    std::string shape;
    Lookup lookup{Table::constant(0.0), {}, {}, {}};
    for (std::size_t k = 0; k < t.bp_ids.size(); ++k) {
      const DavemlBreakpointSet& bp = breakpoint_set(t.bp_ids[k], t.bp_lines[k]);
      const DavemlIndependentVar& in = fn.inputs[k];
      const bool extrapolate_lower =
          in.extrapolate == DavemlExtrapolate::kMin || in.extrapolate == DavemlExtrapolate::kBoth;
      const bool extrapolate_upper =
          in.extrapolate == DavemlExtrapolate::kMax || in.extrapolate == DavemlExtrapolate::kBoth;
      const EdgePolicy edge =
          (extrapolate_lower || extrapolate_upper) ? EdgePolicy::kExtrapolate : EdgePolicy::kClamp;
      axes.push_back({bp.bp_id, bp.values, edge, TableInterpolation::kLinear});
      double lower = in.min.value_or(-kInf), upper = in.max.value_or(kInf);
      if (!extrapolate_lower && !bp.values.empty()) lower = std::max(lower, bp.values.front());
      if (!extrapolate_upper && !bp.values.empty()) upper = std::min(upper, bp.values.back());
      lookup.inputs.push_back(variable_index(in.var_id, in.line, "independentVarRef"));
      lookup.lower.push_back(lower);
      lookup.upper.push_back(upper);
      expected *= bp.values.size();
      shape += (k > 0 ? " x " : "") + bp.bp_id + " (" + std::to_string(bp.values.size()) + ")";
    }
    const std::string label = !t.gt_id.empty()  ? t.gt_id
                              : !t.name.empty() ? t.name
                                                : "of function " + fn.name;
    if (t.values.size() != expected) {
      fail(t.data_line, "dataTable",
           "table '" + label + "' has " + std::to_string(t.values.size()) + " values; expected " +
               std::to_string(expected) + " = " + shape);
    }
    try {
      lookup.table = Table(label, std::move(axes), t.values);
    } catch (const std::invalid_argument& e) {
      fail(t.line, "griddedTableDef", e.what());
    }
    return lookup;
  }

  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  enum class Mark : std::uint8_t { kNew, kOnPath, kDone };

  DavemlModel& m_;
  const DavemlDescription& d_;
  std::size_t current_variable_ = 0;      ///< the variable whose calculation compile_node() is compiling
  std::vector<std::size_t> function_of_;  ///< per variable: the function defining it, or kNone
  std::vector<Mark> state_;
  std::vector<std::size_t> path_;
  std::vector<std::size_t> order_;
};

DavemlModel::DavemlModel(const DavemlDescription& description) { Compiler(*this, description).run(); }

std::optional<std::size_t> DavemlModel::find(std::string_view var_id) const {
  const auto it = by_id_.find(std::string(var_id));
  if (it == by_id_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::size_t> DavemlModel::find_by_name(std::string_view name) const {
  const auto it = by_name_.find(std::string(name));
  if (it == by_name_.end()) return std::nullopt;
  return it->second;
}

std::vector<double> DavemlModel::initial_values() const { return defaults_; }

// ---- Evaluation -----------------------------------------------------------------

namespace {

inline double truth(bool b) { return b ? 1.0 : 0.0; }

/// x limited to [lower, upper]; NaN stays NaN.
inline double limit(double x, double lower, double upper) {
  if (x < lower) return lower;
  if (x > upper) return upper;
  return x;
}

/// The unary functions and not, at x.
double unary(MathOp op, double x) {
  switch (op) {
    case MathOp::kAbs:
      return std::fabs(x);
    case MathOp::kSqrt:
      return std::sqrt(x);
    case MathOp::kExp:
      return std::exp(x);
    case MathOp::kLn:
      return std::log(x);
    case MathOp::kLog10:
      return std::log10(x);
    case MathOp::kFloor:
      return std::floor(x);
    case MathOp::kCeiling:
      return std::ceil(x);
    case MathOp::kSin:
      return std::sin(x);
    case MathOp::kCos:
      return std::cos(x);
    case MathOp::kTan:
      return std::tan(x);
    case MathOp::kArcsin:
      return std::asin(x);
    case MathOp::kArccos:
      return std::acos(x);
    case MathOp::kArctan:
      return std::atan(x);
    case MathOp::kNot:
      return truth(x == 0.0);
    default:
      return std::numeric_limits<double>::quiet_NaN();  // not unary: arity() keeps it out
  }
}

}  // namespace

double DavemlModel::eval(const Node& node, const double* values) const {
  const Node* a = nodes_.data() + node.first;
  const auto arg = [&](std::size_t k) { return eval(a[k], values); };
  switch (node.op) {
    case MathOp::kNumber:
      return node.number;
    case MathOp::kVariable:
      return values[node.variable];
    case MathOp::kMinus:
      return node.count == 1 ? -arg(0) : arg(0) - arg(1);
    case MathOp::kDivide:
      return arg(0) / arg(1);
    case MathOp::kPower:
      return std::pow(arg(0), arg(1));
    case MathOp::kAtan2:
      return std::atan2(arg(0), arg(1));
    case MathOp::kEq:
      return truth(arg(0) == arg(1));
    case MathOp::kNeq:
      return truth(arg(0) != arg(1));
    case MathOp::kLt:
      return truth(arg(0) < arg(1));
    case MathOp::kLeq:
      return truth(arg(0) <= arg(1));
    case MathOp::kGt:
      return truth(arg(0) > arg(1));
    case MathOp::kGeq:
      return truth(arg(0) >= arg(1));
    default:
      return is_many(node.op) ? eval_many(node, values) : unary(node.op, arg(0));
  }
}

// Operands are evaluated only as the operator needs them: and, or and
// piecewise stop at the first operand that decides the result.
double DavemlModel::eval_many(const Node& node, const double* values) const {
  const Node* a = nodes_.data() + node.first;
  const auto arg = [&](std::size_t k) { return eval(a[k], values); };
  double r = arg(0);
  switch (node.op) {
    case MathOp::kPlus:
      for (std::uint32_t k = 1; k < node.count; ++k) r += arg(k);
      return r;
    case MathOp::kTimes:
      for (std::uint32_t k = 1; k < node.count; ++k) r *= arg(k);
      return r;
    case MathOp::kMin:
      for (std::uint32_t k = 1; k < node.count; ++k) r = std::fmin(r, arg(k));
      return r;
    case MathOp::kMax:
      for (std::uint32_t k = 1; k < node.count; ++k) r = std::fmax(r, arg(k));
      return r;
    case MathOp::kAnd:
      for (std::uint32_t k = 1; k < node.count && r != 0.0; ++k) r = arg(k);
      return truth(r != 0.0);
    case MathOp::kOr:
      for (std::uint32_t k = 1; k < node.count && r == 0.0; ++k) r = arg(k);
      return truth(r != 0.0);
    case MathOp::kXor: {
      bool odd = r != 0.0;
      for (std::uint32_t k = 1; k < node.count; ++k) odd ^= (arg(k) != 0.0);
      return truth(odd);
    }
    default: {  // kPiecewise: value, condition pairs, then the otherwise value if any
      if (node.has_otherwise && node.count == 1) return r;
      const std::uint32_t pairs_end = node.has_otherwise ? node.count - 1 : node.count;
      for (std::uint32_t k = 0; k < pairs_end; k += 2) {
        if (arg(k + 1) != 0.0) return arg(k);
      }
      return node.has_otherwise ? arg(node.count - 1) : std::numeric_limits<double>::quiet_NaN();
    }
  }
}

void DavemlModel::evaluate(std::span<double> values) const {
  if (values.size() != variables_.size()) {
    throw std::invalid_argument("DavemlModel::evaluate: expected " + std::to_string(variables_.size()) +
                                " values (one per variable), got " + std::to_string(values.size()));
  }
  double* v = values.data();
  for (const Step& step : steps_) {
    double x = 0.0;
    switch (step.kind) {
      case StepKind::kConstant:
        x = step.constant;
        break;
      case StepKind::kInput:
        x = v[step.variable];
        break;
      case StepKind::kCalculation:
        x = eval(nodes_[step.index], v);
        break;
      case StepKind::kLookup: {
        const Lookup& l = lookups_[step.index];
        std::array<double, Table::kMaxDimensions> q{};
        for (std::size_t k = 0; k < l.inputs.size(); ++k)
          q[k] = limit(v[l.inputs[k]], l.lower[k], l.upper[k]);
        x = l.table(std::span<const double>(q.data(), l.inputs.size()));
        break;
      }
    }
    v[step.variable] = limit(x, step.min_value, step.max_value);
  }
}

void DavemlModel::relation_margins(std::span<const double> values, std::span<double> out) const {
  for (std::size_t k = 0; k < relation_nodes_.size(); ++k) {
    const Node& r = nodes_[relation_nodes_[k]];
    out[k] = eval(nodes_[r.first], values.data()) - eval(nodes_[r.first + 1], values.data());
  }
}

}  // namespace rlvsim
