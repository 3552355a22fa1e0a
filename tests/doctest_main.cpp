// The one doctest main shared by every test executable. It exits with
// kSkippedForMissingShared when every test case that ran passed but some
// skipped for a missing ../shared file (tests/shared_data.h). The test's
// temporary folder (tests/test_temp_dir.h) is removed when no test case
// failed and kept, with its path printed, when one did.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <iostream>

#include "tests/shared_data.h"
#include "tests/test_temp_dir.h"

namespace rlvsim::test {
bool& skipped_for_missing_shared() {
  static bool skipped = false;
  return skipped;
}
}  // namespace rlvsim::test

int main(int argc, char** argv) {
  doctest::Context context(argc, argv);
  const int result = context.run();
  if (result != 0) {
    if (!rlvsim::test::created_temp_dir().empty()) {
      std::cerr << "test files kept in " << rlvsim::test::created_temp_dir().string() << '\n';
    }
    return result;
  }
  if (!rlvsim::test::remove_temp_dir()) {
    std::cerr << "could not remove " << rlvsim::test::created_temp_dir().string() << '\n';
  }
  if (context.shouldExit()) return result;
  return rlvsim::test::skipped_for_missing_shared() ? rlvsim::test::kSkippedForMissingShared : 0;
}
