// The one doctest main shared by every test executable. It exits with
// kSkippedForMissingShared when every test case that ran passed but some
// skipped for a missing ../shared file (tests/shared_data.h).
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include "tests/shared_data.h"

namespace rlvsim::test {
bool& skipped_for_missing_shared() {
  static bool skipped = false;
  return skipped;
}
}  // namespace rlvsim::test

int main(int argc, char** argv) {
  doctest::Context context(argc, argv);
  const int result = context.run();
  if (context.shouldExit() || result != 0) return result;
  return rlvsim::test::skipped_for_missing_shared() ? rlvsim::test::kSkippedForMissingShared : 0;
}
