// The paper's faults in 3D: the CRH-like car of data/scenarios/crh380a_full3d.yaml (full3d, Chinese
// high-speed track) carries the faulty bearing's impulses to its axle box as the vertical model does,
// so that the envelope of the box's vertical acceleration shows the fault at its characteristic
// frequency (the estimator of tests/test_fault_regression.cpp) — and, the impulse acting along the
// faulty contact's normal, so does the envelope of its lateral acceleration, on straight track and in
// a canted curve. That normal is checked in the bearing's force itself, sample by sample: the
// defect's axial share F_T sin α against its radial one F_T cos α is tan α of the race the defect
// meets (α_o = 10° outer, α_i = 7.75° inner; a roller's defect meets both in turn).
//
// The expected lines come from the kinematic formulas (spectral_lines.hpp), not from the library.

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hstdyn/io/simulation_inputs.hpp"
#include "hstdyn/sim/simulation.hpp"
#include "spectral_lines.hpp"
#include "test_support.hpp"

namespace hstdyn {
namespace {

constexpr double kBandLo = 400, kBandHi = 2000;

// The scenario's faulty case with `fault`: its lines and the faulty box's envelope spectra, vertical
// and lateral.
struct FaultCase {
  test::Lines lines;
  test::LineSpectrum vertical, lateral;
  std::vector<double> fx, fy, fz;  ///< the defect's force on the faulty box, N
};
FaultCase fault_case(const std::string& fault, std::vector<std::string> sets = {}) {
  sets.insert(sets.begin(), {"fault.type=" + fault, "duration_s=8",
                             "output.channels=[axlebox1_az,axlebox1_ay,bearing1_defect_fx,bearing1_defect_fy,"
                             "bearing1_defect_fz]"});
  const Scenario sc = load_scenario(test::source_path("data/scenarios/crh380a_full3d.yaml"), sets);
  test::MemorySink sink;
  make_simulation(sc).run(sink);
  const double rate = sc.output.sample_rate;
  const auto column = [&](const char* name) {
    const auto v = sink[name];
    return std::vector<double>(v.begin(), v.end());
  };
  return {test::kinematic_lines(sc), test::averaged_envelope(sink["axlebox1_az"], rate, kBandLo, kBandHi),
          test::averaged_envelope(sink["axlebox1_ay"], rate, kBandLo, kBandHi), column("bearing1_defect_fx"),
          column("bearing1_defect_fy"), column("bearing1_defect_fz")};
}

// A 7000 m curve to the left with 150 mm of cant at the scenario's 350 km/h: 56 mm of cant
// deficiency, the wheelsets off the centre and the bearings' rows loaded unequally.
const std::vector<std::string> kCurve = {"curve.radius_m=7000", "curve.cant_mm=150"};
// The preset's contact angles (seed paper, Table 1).
const double kOuter = 10 * std::numbers::pi / 180, kInner = 7.75 * std::numbers::pi / 180;

// The samples of the defect's force, sorted by the race whose normal it lies along: its axial share
// fy (row 0's: along +y) is tan α_o or tan α_i of its radial share √(fx² + fz²), to rounding. A force
// along neither is a failure.
struct Normals {
  int outer = 0, inner = 0;
};
Normals defect_normals(const FaultCase& c, const char* what) {
  Normals n;
  int other = 0;
  for (std::size_t i = 0; i < c.fy.size(); ++i) {
    const double radial = std::hypot(c.fx[i], c.fz[i]);
    if (radial == 0 && c.fy[i] == 0) continue;  // no impulse, or one outside the load zone (F_S = 0)
    const double ratio = c.fy[i] / radial;
    if (std::abs(ratio - std::tan(kOuter)) <= 1e-12) {
      ++n.outer;
    } else if (std::abs(ratio - std::tan(kInner)) <= 1e-12) {
      ++n.inner;
    } else if (++other <= 5) {
      ADD_FAILURE() << what << ": sample " << i << ": axial/radial " << ratio << ", neither tan α_o = "
                    << std::tan(kOuter) << " nor tan α_i = " << std::tan(kInner);
    }
  }
  EXPECT_EQ(other, 0) << what;
  std::printf("%s: the defect's force along the outer race's normal at %d samples, the inner race's at %d\n", what,
              n.outer, n.inner);
  return n;
}

// The line's frequency within 0.5% in the vertical envelope; the line and `others` stand out in both.
void expect_line(const FaultCase& c, double line, const std::vector<double>& others, double search,
                 const char* what) {
  const auto [f, amp] = c.vertical.peak(line, search * line);
  EXPECT_NEAR(f, line, 0.005 * line) << what;
  for (const test::LineSpectrum* e : {&c.vertical, &c.lateral}) {
    const char* dir = e == &c.vertical ? "vertical" : "lateral";
    EXPECT_TRUE(e->stands_out(line)) << what << " " << dir << ": " << e->prominence_db(line) << " dB";
    for (double o : others) EXPECT_TRUE(e->stands_out(o)) << what << " " << dir << " at " << o << " Hz";
  }
  const double fl = c.lateral.peak(line, search * line).first;
  EXPECT_NEAR(fl, line, 0.005 * line) << what << " lateral";
  std::printf("%s: line %.2f Hz, vertical %.2f Hz (%.1f dB), lateral %.2f Hz (%.1f dB)\n", what, line, f,
              c.vertical.prominence_db(line), fl, c.lateral.prominence_db(line));
}

// Only the outer race's normal, only the inner race's, or both in turn (a roller: as many impulses
// on each, each of the same duration).
void expect_outer(const FaultCase& c, const char* what) {
  const Normals n = defect_normals(c, what);
  EXPECT_GT(n.outer, 0) << what;
  EXPECT_EQ(n.inner, 0) << what;
}
void expect_inner(const FaultCase& c, const char* what) {
  const Normals n = defect_normals(c, what);
  EXPECT_GT(n.inner, 0) << what;
  EXPECT_EQ(n.outer, 0) << what;
}
void expect_both(const FaultCase& c, const char* what) {
  const Normals n = defect_normals(c, what);
  EXPECT_GT(n.outer, 0) << what;
  EXPECT_GT(n.inner, 0) << what;
  EXPECT_LT(std::abs(n.outer - n.inner), (n.outer + n.inner) / 5) << what;
}

TEST(Full3dFaults, OuterRaceAtBpfo) {
  const FaultCase c = fault_case("outer");
  expect_line(c, c.lines.bpfo, {2 * c.lines.bpfo}, 0.15, "outer race, straight");
  expect_outer(c, "outer race, straight");
}

TEST(Full3dFaults, InnerRaceAtBpfiWithShaftSideband) {
  // The ±fs sidebands may be higher than the carrier: look for the carrier within ±2% (fs is 8.4%).
  const FaultCase c = fault_case("inner");
  expect_line(c, c.lines.bpfi, {c.lines.bpfi + c.lines.fs}, 0.02, "inner race, straight");
  expect_inner(c, "inner race, straight");
}

TEST(Full3dFaults, RollerAtTwiceBsf) {
  const FaultCase c = fault_case("roller");
  expect_line(c, 2 * c.lines.bsf, {}, 0.02, "roller, straight");
  expect_both(c, "roller, straight");
}

TEST(Full3dFaults, InACantedCurveEveryFaultShowsInBothDirections) {
  const FaultCase o = fault_case("outer", kCurve), i = fault_case("inner", kCurve), r = fault_case("roller", kCurve);
  expect_line(o, o.lines.bpfo, {}, 0.15, "outer race, curve");
  expect_line(i, i.lines.bpfi, {}, 0.02, "inner race, curve");
  expect_line(r, 2 * r.lines.bsf, {}, 0.02, "roller, curve");
  expect_outer(o, "outer race, curve");
  expect_inner(i, "inner race, curve");
  expect_both(r, "roller, curve");
}

}  // namespace
}  // namespace hstdyn
