// `hstdyn info` and summary.json name the SUNDIALS the build uses, as CMake found it: its version
// and whether it is CVODE built here from Debian's source, the system's or the user's.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hstdyn/io/simulation_inputs.hpp"
#include "hstdyn/io/report.hpp"
#include "hstdyn/io/sinks.hpp"
#include "test_support.hpp"

namespace hstdyn {
namespace {

TEST(SundialsBuild, InfoAndSummaryNameTheSundialsCMakeFound) {
  const Simulation sim = make_simulation(test::default_scenario({"duration_s=0.01", "track.runin_m=10"}));
  const nlohmann::json expected = {{"version", HSTDYN_EXPECTED_SUNDIALS_VERSION},
                                   {"build", HSTDYN_EXPECTED_SUNDIALS_BUILD}};
  EXPECT_EQ(nlohmann::json::parse(info_json(sim))["sundials"], expected);
  StatsSink stats;
  const RunResult r = sim.run(stats);
  EXPECT_EQ(nlohmann::json::parse(run_summary_json(sim, r, stats.stats()))["sundials"], expected);
}

}  // namespace
}  // namespace hstdyn
