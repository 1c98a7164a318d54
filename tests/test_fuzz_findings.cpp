// Inputs found mishandled while fuzzing the readers (fuzz/, docs/reliability.md), each now refused
// with an InputError naming the file, the line and what is wrong. The same inputs are in fuzz/corpus/, replayed by the fuzz_* tests
// of the sanitized build; here they are checked in every build, with the error they must give.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "hstdyn/core/input_error.hpp"
#include "hstdyn/io/scenario_io.hpp"
#include "hstdyn/io/sinks.hpp"
#include "hstdyn/io/timeseries_file.hpp"
#include "hstdyn/io/measured_track.hpp"
#include "hstdyn/track/irregularity.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using hstdyn::InputError;

namespace {

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = hstdyn::test::temp_file(name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

/// The InputError `read` throws on a file holding `text`; fails the test if it throws none.
template <class Read>
InputError error_of(const std::string& text, Read read) {
  const fs::path p = write("finding.csv", text);
  try {
    read(p);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), p);
    fs::remove(p);
    return e;
  }
  fs::remove(p);
  ADD_FAILURE() << "accepted:\n" << text;
  return InputError({}, 0, "", "");
}

const std::string kProfileHeader = "distance_m,left_vertical_m,right_vertical_m\n";

InputError profile_error(const std::string& rows) {
  return error_of(kProfileHeader + rows, [](const fs::path& p) { hstdyn::track::read_measured_csv(p); });
}

bool mentions(const InputError& e, const std::string& what) {
  return std::string(e.what()).find(what) != std::string::npos;
}

}  // namespace

// Distances spaced by the smallest subnormal: the spline's 1/spacing overflowed to infinity and
// evaluating the profile converted a NaN to an index (undefined behaviour).
TEST(FuzzFindingsMeasuredProfile, SubnormalSpacingIsRefused) {
  const InputError e = profile_error("0,0,0\n5e-324,0,0\n1e-323,0,0\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_TRUE(mentions(e, "spaced by 5e-324 m")) << e.what();
}

// Distances whose span exceeds a double: the mean step was infinite and the profile threw
// std::invalid_argument, which the command reported as an internal error.
TEST(FuzzFindingsMeasuredProfile, DistancesBeyondTheRangeAreRefused) {
  const InputError e = profile_error("-1e308,0,0\n1e308,0,0\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_TRUE(mentions(e, "distance_m -1e+308 m is beyond")) << e.what();
}

// Irregularities near the largest double: the spline's second differences overflowed and the
// profile evaluated to NaN.
TEST(FuzzFindingsMeasuredProfile, HugeIrregularitiesAreRefused) {
  const InputError e = profile_error("0,0,0\n1,0,1e308\n2,0,0\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_TRUE(mentions(e, "column 3: 1e+308 m is beyond")) << e.what();
}

// The bounds themselves are accepted, and the profiles are finite there.
TEST(FuzzFindingsMeasuredProfile, ValuesAtTheBoundsAreAccepted) {
  const fs::path finest = write("finest.csv", kProfileHeader + "0,1,-1\n1e-6,-1,1\n2e-6,0,0\n");
  const auto a = hstdyn::track::read_measured_csv(finest);
  fs::remove(finest);
  EXPECT_EQ(a.left_vertical.spacing(), 1e-6);
  EXPECT_TRUE(std::isfinite(a.left_vertical(5e-7)) && std::isfinite(a.left_vertical.slope(5e-7)));
  const fs::path longest = write("longest.csv", kProfileHeader + "-1e7,0,0\n1e7,0,0\n");
  const auto b = hstdyn::track::read_measured_csv(longest);
  fs::remove(longest);
  EXPECT_EQ(b.right_vertical.s_end(), 1e7);
}

// A time column stepping by the smallest subnormal: the sample rate was infinite.
TEST(FuzzFindingsTimeseries, StepWithoutAFiniteRateIsRefused) {
  std::string csv = "time_s,a\n";
  for (int i = 0; i < 20; ++i) csv += std::to_string(i) + "e-323,0\n";
  const InputError e = error_of(csv, [](const fs::path& p) { hstdyn::read_timeseries_csv(p, "a"); });
  EXPECT_EQ(e.key(), "time_s");
  EXPECT_TRUE(mentions(e, "no finite sample rate")) << e.what();
}

// The same time column in a .npy file, which shares the check.
TEST(FuzzFindingsTimeseries, NpyStepWithoutAFiniteRateIsRefused) {
  const fs::path p = hstdyn::test::temp_file("finding.npy");
  {
    hstdyn::NpySink sink(p);
    sink.begin({hstdyn::Channel{"a", "m", hstdyn::Channel::Kind::displacement, 0}});
    for (int i = 0; i < 20; ++i) {
      const double v = 0;
      sink.sample(i * 5e-324, std::span<const double>(&v, 1));
    }
    sink.end();
  }
  try {
    hstdyn::read_timeseries_npy(p, "a");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "time_s");
    EXPECT_TRUE(mentions(e, "no finite sample rate")) << e.what();
  }
  fs::remove(p);
}

// Scenario values valid in the key's unit whose SI value overflowed to infinity or underflowed to
// zero: the run's scenario.yaml then held "inf" or a 0 that its own check refuses, so it could not
// be loaded again.
namespace {

const fs::path kPretend = hstdyn::test::source_path("data/scenarios/finding.yaml");

InputError scenario_error(const std::string& yaml) {
  try {
    hstdyn::load_scenario_from_string(yaml, kPretend);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), kPretend);
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << yaml;
  return InputError({}, 0, "", "");
}

}  // namespace

TEST(FuzzFindingsScenario, OverflowInSiUnitsIsRefused) {
  const InputError e = scenario_error("duration_s: 1\nlimits:\n  max_output_gb: 1.7976931348623157e308\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "limits.max_output_gb");
  EXPECT_TRUE(mentions(e, "too large once converted to SI units")) << e.what();
}

TEST(FuzzFindingsScenario, UnderflowInSiUnitsIsRefused) {
  const InputError e = scenario_error("vehicle:\n  bearing: {roller_diameter_mm: 5e-324}\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "vehicle.bearing.roller_diameter_mm");
  EXPECT_TRUE(mentions(e, "too small once converted to SI units")) << e.what();
}

// Large and small values that stay normal doubles in SI units load and round-trip exactly.
TEST(FuzzFindingsScenario, ExtremeValuesThatFitRoundTrip) {
  const auto s = hstdyn::load_scenario_from_string(
      "limits: {max_output_gb: 1e290}\nvehicle:\n  bearing: {roller_diameter_mm: 1e-300}\n", kPretend);
  EXPECT_EQ(s.limits.max_output_bytes, 1e290 / 1e-9);
  EXPECT_EQ(s.vehicle.bearing.roller_diameter, 1e-300 / 1000.0);
  const std::string dump = hstdyn::dump_scenario_yaml(s);
  EXPECT_EQ(hstdyn::dump_scenario_yaml(hstdyn::load_scenario_from_string(dump, kPretend)), dump);
}

// A raw NUL in a plain scalar, as the deterministic fuzz run found it in an --set value: yaml-cpp
// turned "a<NUL>_b" into "a", a lone byte 0xa0 and "b", so scenario.yaml was not UTF-8 and could not
// be loaded again. Control characters are refused before yaml-cpp sees them; escaped, they load.
TEST(FuzzFindingsScenario, RawControlCharactersAreRefused) {
  using namespace std::string_literals;  // the literals hold a NUL
  const std::string nul = "output: {channels: [a\0_b]}\n"s;
  const InputError in_file = scenario_error(nul);
  EXPECT_EQ(in_file.line(), 1);
  EXPECT_TRUE(mentions(in_file, "a control character (byte \\x00)")) << in_file.what();
  try {
    hstdyn::load_scenario_from_string("", kPretend, {"output.channels=[a\0_b]"s});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_TRUE(e.file().empty()) << e.what();
    EXPECT_EQ(e.key(), "output.channels");
    EXPECT_TRUE(mentions(e, "a control character")) << e.what();
  }
  EXPECT_EQ(scenario_error("duration_s: 1\x7f\n").line(), 1);
}

TEST(FuzzFindingsScenario, EscapedControlCharactersAndTabsLoadAndRoundTrip) {
  const auto s = hstdyn::load_scenario_from_string("output: {channels: [\"a\\x00_b\", \"c\td\"]}\n", kPretend);
  ASSERT_EQ(s.output.channels.size(), 2u);
  EXPECT_EQ(s.output.channels[0], std::string("a\0_b", 4));
  EXPECT_EQ(s.output.channels[1], "c\td");
  const std::string dump = hstdyn::dump_scenario_yaml(s);
  EXPECT_EQ(hstdyn::dump_scenario_yaml(hstdyn::load_scenario_from_string(dump, kPretend)), dump);
}
