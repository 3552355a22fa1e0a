#pragma once
// The message of the ConfigError a callable throws: what the config tests
// compare against the expected one-line error.

#include <string>

#include "io/config_reader.h"

namespace rlvsim::test {

/// The message of the ConfigError thrown by f, or "(no exception)".
template <class F>
std::string config_error_of(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace rlvsim::test
