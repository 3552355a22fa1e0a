#pragma once
// A temporary folder of this test process (…/rlvsim_test_<pid>), so that test
// runs going on at the same time (two builds, ctest -j) never write the same
// file: HDF5 locks a file while it is open for writing. The shared doctest
// main (tests/doctest_main.cpp) removes it when every test case passed (or
// skipped), and keeps it, naming it, when one failed: its files are the
// evidence.

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace rlvsim::test {

/// The folder temp_dir() created in this process, or empty before the first call.
inline std::filesystem::path& created_temp_dir() {
  static std::filesystem::path dir;
  return dir;
}

inline std::filesystem::path temp_dir() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("rlvsim_test_" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    created_temp_dir() = d;
    return d;
  }();
  return dir;
}

/// Removes the folder temp_dir() created, if any; false when it could not be removed.
inline bool remove_temp_dir() {
  const std::filesystem::path& dir = created_temp_dir();
  if (dir.empty()) return true;
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  return !ec;
}

}  // namespace rlvsim::test
