#pragma once
// DavemlModel: a DAVE-ML (ANSI/AIAA S-119-2011, DAVE-ML 2.0) function model
// compiled for evaluation: variables, breakpoint sets, gridded tables and
// MathML calculations, evaluated in dependency order. It knows no file
// format: io/daveml_reader.h fills a DavemlDescription from a .dml file.
//
// Semantics (S-119 sections on variableDef, function and MathML):
//   - A variable is an input (the caller sets it), a calculation (its
//     MathML), the dependent variable of one function (a gridded table
//     lookup), or a constant (its initialValue). Inputs are the variables
//     flagged isInput and those that nothing computes and that have no
//     initialValue (the NESC two-stage files flag none). An input's
//     initialValue is its default (initial_values()); an input without one
//     defaults to NaN, so that an input left unset shows in every output
//     that depends on it.
//   - minValue / maxValue limit the variable's value, inputs included.
//   - A function's table is linear in each independent variable. Each input
//     is first limited to the independentVarRef's [min, max], then, on each
//     end where extrapolate does not allow it ("neither": no end; "min",
//     "max": only that end; "both"), held at the end breakpoint; on an end
//     where it is allowed the end cell's linear law continues.
//   - Table data are row-major with the last breakpoint set varying fastest,
//     which is model/table.h's layout; Table does the lookup. Its per-axis
//     edge policy cannot say "extrapolate below, hold above", so an axis that
//     extrapolates on either end is a kExtrapolate axis and the held end is
//     clamped here before the lookup.
//   - MathML (content markup): see MathOp. Relations and logic give 1 or 0;
//     a condition is true when not 0. piecewise returns the value of its
//     first piece whose condition holds, else its otherwise, else NaN
//     (MathML leaves it undefined). atan2(a, b) is std::atan2(a, b), the
//     first argument the ordinate (DAVE-ML function space "atan2").
// Units are the file's (ft, slug, deg as given); variable(i).units records
// them. Conversion happens at the vehicle's boundary, not here.
//
// Errors: construction checks what needs the whole model and throws
// DavemlError naming the source, the line and the element: an undefined
// variable or breakpoint set, a variable defined twice, a cycle, a table
// whose value count differs from the product of its breakpoint counts.
//
// Cost: evaluate() walks the precomputed order once, allocates nothing and
// keeps no state (const, shareable across threads). Per call for the F-16
// aero model: docs/daveml.md (bench/bench_daveml.cpp).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "model/table.h"

namespace rlvsim {

/// A mistake in a DAVE-ML model: what() is "SOURCE:LINE: <element>: problem",
/// one line.
class DavemlError : public std::runtime_error {
 public:
  DavemlError(std::string source, int line, std::string element, std::string problem);
  const std::string& source() const { return source_; }
  int line() const { return line_; }
  const std::string& element() const { return element_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string source_;
  int line_ = 0;
  std::string element_;
  std::string problem_;
};

/// MathML content operators and leaves the model evaluates.
enum class MathOp : std::uint8_t {
  kNumber,    ///< <cn>
  kVariable,  ///< <ci>
  kPlus,      ///< n-ary sum
  kMinus,     ///< unary negation or binary difference
  kTimes,     ///< n-ary product
  kDivide,    ///< binary
  kPower,     ///< binary, std::pow
  // Unary; <root/> is the square root, <log/> base 10, angles in radians.
  kAbs,
  kSqrt,
  kExp,
  kLn,
  kLog10,
  kFloor,
  kCeiling,
  kSin,
  kCos,
  kTan,
  kArcsin,
  kArccos,
  kArctan,
  kAtan2,  ///< <csymbol> atan2(a, b), binary
  // n-ary, at least one operand.
  kMin,
  kMax,
  // Binary relations: 1 or 0.
  kEq,
  kNeq,
  kLt,
  kLeq,
  kGt,
  kGeq,
  // Logic on "not 0": 1 or 0; and, or, xor n-ary, not unary.
  kAnd,
  kOr,
  kXor,
  kNot,
  kPiecewise,  ///< args: value0, condition0, value1, condition1, ... [, otherwise]
};

/// The MathML name of an operator ("plus", "atan2", "piecewise", ...).
std::string_view math_op_name(MathOp op);

/// One node of a MathML expression.
struct DavemlMath {
  MathOp op = MathOp::kNumber;
  double number = 0.0;           ///< kNumber: the value
  std::string variable;          ///< kVariable: the varID
  std::vector<DavemlMath> args;  ///< operands, in document order
  bool has_otherwise = false;    ///< kPiecewise: the last argument is the otherwise value
  int line = 0;                  ///< source line of the element
};

struct DavemlVariable {
  std::string var_id;
  std::string name;
  std::string units;  ///< the file's unit string ("ft_s", "deg", "nd", ...)
  std::optional<double> initial_value;
  std::optional<double> min_value, max_value;  ///< limits on the value
  bool is_input = false;
  bool is_output = false;
  std::optional<DavemlMath> calculation;
  int line = 0;
};

struct DavemlBreakpointSet {
  std::string bp_id;
  std::string name;
  std::string units;
  std::vector<double> values;  ///< strictly increasing
  int line = 0;
};

struct DavemlGriddedTable {
  std::string gt_id;  ///< "" for a table defined inside its function
  std::string name;
  std::vector<std::string> bp_ids;  ///< one per dimension, first varies slowest
  std::vector<int> bp_lines;        ///< source line of each bpRef
  std::vector<double> values;       ///< row-major, last breakpoint set fastest
  int line = 0;                     ///< of the griddedTableDef
  int data_line = 0;                ///< of the dataTable
};

/// Which ends of its breakpoint range a function input may extrapolate beyond.
enum class DavemlExtrapolate : std::uint8_t { kNeither, kMin, kMax, kBoth };

struct DavemlIndependentVar {
  std::string var_id;
  std::optional<double> min, max;  ///< limits applied before the lookup
  DavemlExtrapolate extrapolate = DavemlExtrapolate::kNeither;
  int line = 0;
};

struct DavemlFunction {
  std::string name;
  std::vector<DavemlIndependentVar> inputs;  ///< in the table's breakpoint order
  std::string output_var_id;
  int output_line = 0;
  std::optional<DavemlGriddedTable> table;  ///< the table defined inside the function, or
  std::string table_ref;                    ///< the gtID of a top-level griddedTableDef
  int line = 0;
};

/// A whole DAVE-ML model as read, before compilation.
struct DavemlDescription {
  std::string source;  ///< name used in error messages (the file path)
  std::string name;    ///< the fileHeader's name
  std::vector<DavemlVariable> variables;
  std::vector<DavemlBreakpointSet> breakpoint_sets;
  std::vector<DavemlGriddedTable> tables;  ///< top-level griddedTableDefs
  std::vector<DavemlFunction> functions;
};

class DavemlModel {
 public:
  /// Compiles and checks the description (DavemlError, see the file comment).
  explicit DavemlModel(const DavemlDescription& description);

  struct VariableInfo {
    std::string var_id, name, units;
    bool is_input = false, is_output = false;
  };

  std::size_t size() const { return variables_.size(); }
  const VariableInfo& variable(std::size_t i) const { return variables_.at(i); }
  /// Index of the variable with this varID.
  std::optional<std::size_t> find(std::string_view var_id) const;
  /// Index of the variable with this name (the checkData signalName); none
  /// also when two variables share the name.
  std::optional<std::size_t> find_by_name(std::string_view name) const;
  const std::vector<std::size_t>& inputs() const { return inputs_; }
  const std::vector<std::size_t>& outputs() const { return outputs_; }

  /// One value per variable: inputs at their defaults (NaN without an
  /// initialValue), the others at their initialValue or 0.
  std::vector<double> initial_values() const;

  /// Reads the inputs from values (at their indices), writes every other
  /// variable; values.size() == size() (std::invalid_argument otherwise).
  void evaluate(std::span<double> values) const;

  /// An order relation (lt, leq, gt, geq) of the MathML: a place where a
  /// piecewise condition, and with it the model's output, may switch, so a
  /// simulation locates its crossings as events.
  struct Relation {
    std::size_t variable = 0;  ///< the variable whose calculation holds it
    int line = 0;              ///< source line of the relation
  };
  const std::vector<Relation>& relations() const { return relations_; }
  /// a - b for every relation "a op b", in relations() order, at values that
  /// evaluate() filled: it changes sign where the relation switches.
  /// out.size() == relations().size().
  void relation_margins(std::span<const double> values, std::span<double> out) const;

 private:
  /// A compiled MathML node; the operands of a node are contiguous in nodes_.
  struct Node {
    MathOp op = MathOp::kNumber;
    bool has_otherwise = false;
    std::uint32_t first = 0;   ///< index of the first operand in nodes_
    std::uint32_t count = 0;   ///< number of operands
    double number = 0.0;       ///< kNumber
    std::size_t variable = 0;  ///< kVariable: index into the values
  };
  struct Lookup {
    Table table;
    std::vector<std::size_t> inputs;   ///< variable indices, one per axis
    std::vector<double> lower, upper;  ///< per axis: the input is limited to [lower, upper]
  };
  enum class StepKind : std::uint8_t { kConstant, kInput, kCalculation, kLookup };
  struct Step {
    StepKind kind = StepKind::kConstant;
    std::size_t variable = 0;
    std::size_t index = 0;                    ///< kCalculation: root node; kLookup: lookups_ index
    double constant = 0.0;                    ///< kConstant
    double min_value = 0.0, max_value = 0.0;  ///< the variable's limits (-inf, +inf if none)
  };
  class Compiler;

  double eval(const Node& node, const double* values) const;
  /// eval of the n-ary operators and piecewise.
  double eval_many(const Node& node, const double* values) const;

  std::vector<VariableInfo> variables_;
  std::vector<double> defaults_;
  std::unordered_map<std::string, std::size_t> by_id_;
  std::unordered_map<std::string, std::size_t> by_name_;  ///< unique names only
  std::vector<std::size_t> inputs_, outputs_;
  std::vector<Node> nodes_;
  std::vector<Lookup> lookups_;
  std::vector<Step> steps_;  ///< in dependency order, one per variable
  std::vector<Relation> relations_;
  std::vector<std::size_t> relation_nodes_;  ///< nodes_ index of each relation
};

}  // namespace rlvsim
