#pragma once
// Campaign-file comparison shared by the campaign tests: every /runs dataset
// of two campaign files equal bit for bit, but the wall times (which depend
// on the machine). Used to check that threads, ranks, resume and dealing do
// not change a campaign's results.

#include <doctest/doctest.h>

#include <cstring>
#include <string>
#include <vector>

#include "io/campaign_reader.h"
#include "tests/same_bits.h"

namespace rlvsim::test {

inline void check_same_runs(const std::string& a_path, const std::string& b_path) {
  const CampaignReader a(a_path), b(b_path);
  const std::vector<std::string> names = a.run_datasets();
  CHECK(names == b.run_datasets());
  for (const std::string& name : names) {
    INFO(name);
    if (name == "wall_time_s") continue;
    if (name == "status" || name == "error") {
      CHECK(a.strings(name) == b.strings(name));
      continue;
    }
    const std::vector<double> x = a.doubles(name), y = b.doubles(name);
    REQUIRE(x.size() == y.size());
    for (std::size_t i = 0; i < x.size(); ++i) CHECK(same_bits(x[i], y[i]));
  }
}

}  // namespace rlvsim::test
