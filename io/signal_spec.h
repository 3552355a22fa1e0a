#pragma once
// SignalSpec: what one output signal is (name, units, width, description),
// apart from how a file stores it, so a system can declare its signals
// without the HDF5 headers (io/hdf5_writer.h writes them).

#include <cstddef>
#include <string>

namespace rlvsim {

/// One trajectory signal: a named block of columns of the output row.
struct SignalSpec {
  std::string name;         ///< dataset name under /trajectory, e.g. "position_eci"
  std::string units;        ///< e.g. "m"; written as the "units" attribute ("" allowed)
  std::size_t columns = 1;  ///< [-] number of columns (3 for a vector, 4 for a quaternion)
  std::string description;  ///< optional; written as the "description" attribute
};

}  // namespace rlvsim
