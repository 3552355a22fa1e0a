#pragma once
// Test data from ../shared (the read-only NESC and vehicle-data inputs beside
// the clone). A test case that reads such a file starts with
//   RLVSIM_SKIP_WITHOUT_SHARED(path);
// When the file is absent it prints a loud banner naming the file, the test
// case returns, and the test program exits with kSkippedForMissingShared
// (77) instead of 0: CTest reports it as "Skipped" (SKIP_RETURN_CODE,
// CMakeLists.txt), never as passed. A failure elsewhere in the program still
// makes it fail (exit code 1).

#include <cstdio>
#include <filesystem>
#include <string>

#include <doctest/doctest.h>

namespace rlvsim::test {

inline constexpr int kSkippedForMissingShared = 77;

/// Set when a test case skipped for a missing ../shared file (tests/doctest_main.cpp reads it).
bool& skipped_for_missing_shared();

/// Whether `path` exists; if not, the loud banner and the skip flag.
inline bool shared_file_present(const std::string& path) {
  if (std::filesystem::exists(path)) return true;
  skipped_for_missing_shared() = true;
  std::fprintf(stderr,
               "\n*** ../shared is ABSENT: %s not found.\n"
               "*** Test case SKIPPED, not passed: clone rlvsim beside the shared folder to run it. ***\n\n",
               path.c_str());
  MESSAGE("SKIPPED: " << path << " not found (../shared absent)");
  return false;
}

}  // namespace rlvsim::test

#define RLVSIM_SKIP_WITHOUT_SHARED(path)                      \
  do {                                                        \
    if (!::rlvsim::test::shared_file_present(path)) return; \
  } while (false)
