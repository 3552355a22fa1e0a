#pragma once
// read_daveml_file: parses a DAVE-ML 2.0 (ANSI/AIAA S-119-2011) .dml file
// with libxml2 into a DavemlDescription (model/daveml_model.h) and its
// checkData static shots.
//
// Accepted: every element and attribute of the DAVE-ML 2.0 DTD that the
// reader either uses or knows to be documentation (fileHeader, author,
// provenance, reference, description, ...); variableDef with initialValue,
// minValue, maxValue, units, isInput, isOutput (isControl, isDisturbance,
// isState, isStateDeriv, isStdAIAA are accepted as labels); breakpointDef;
// griddedTableDef (top level or inside a functionDefn) and griddedTableRef;
// function with independentVarRef (min, max, extrapolate, interpolate =
// "linear") and dependentVarRef; MathML content markup in calculation: cn,
// ci, apply, csymbol atan2, pi, exponentiale, true, false, and the operators
// of MathOp (a piecewise may stand alone or be the single child of an apply,
// as the NESC F-16 files write it); checkData with staticShot, checkInputs,
// internalValues and checkOutputs.
// Not supported, each an error naming it: ungriddedTableDef and its Ref,
// the simple function form (independentVarPts), uncertainty, interpolation
// other than linear, MathML qualifiers (degree, logbase).
//
// Every error is one line, `FILE:LINE: <element>: what was expected`
// (DavemlError): malformed XML, an unknown element or attribute, a missing
// required attribute, a number that is not one; and everything DavemlModel's
// construction checks once the description is compiled (DavemlModel(file.
// description); its source is the path, so those errors name the file too).
// The numbers of a list (bpVals, dataTable) are separated by commas and/or
// white space; an error in one names its own line.

#include <optional>
#include <string>
#include <vector>

#include "model/daveml_model.h"

namespace rlvsim {

/// One signal of a static shot: by signalName (the variable's name) or by
/// varID (internalValues name variables by varID).
struct DavemlSignal {
  std::string name;    ///< signalName, "" if given by varID
  std::string var_id;  ///< varID, "" if given by signalName
  std::string units;   ///< signalUnits, "" if absent
  double value = 0.0;
  std::string text;                 ///< signalValue as written (its printed precision)
  std::optional<double> tolerance;  ///< tol: the allowed |computed - value|
  int line = 0;
};

/// A checkData staticShot: inputs, the expected internal values and outputs.
struct DavemlStaticShot {
  std::string name;
  std::vector<DavemlSignal> inputs, internal_values, outputs;
  int line = 0;
};

struct DavemlFile {
  DavemlDescription description;
  std::vector<DavemlStaticShot> check_shots;
};

/// Reads and checks a .dml file (the file comment lists what it accepts);
/// DavemlError on any mistake, naming path and line.
DavemlFile read_daveml_file(const std::string& path);

}  // namespace rlvsim
