#pragma once
// Shared helpers of the tests: the preset scenario, loaded from the project's data.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <unistd.h>

#include "hstdyn/io/scenario_io.hpp"

namespace hstdyn::test {

/// A path in the temporary directory, private to this test process.
inline std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("hstdyn_test_" + std::to_string(::getpid()) + "_" + name);
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

inline std::string source_path(const std::string& rel) { return std::string(HSTDYN_SOURCE_DIR) + "/" + rel; }

/// The default scenario (the paper's validation case: a 5 mm outer race fault in bearing 1), with
/// optional --set style overrides.
inline Scenario default_scenario(const std::vector<std::string>& sets = {}) {
  return load_scenario(source_path("data/scenarios/default.yaml"), sets);
}

// data/scenarios/default.yaml without its `fault:` section, then `extra`, read as if it lay there.
inline Scenario with_faults(const std::string& extra, const std::vector<std::string>& sets = {}) {
  std::ifstream in(test::source_path("data/scenarios/default.yaml"));
  std::string line, text;
  bool in_fault = false;
  while (std::getline(in, line)) {
    if (line.rfind("fault:", 0) == 0) in_fault = true;
    else if (!line.empty() && line[0] != ' ' && line[0] != '#') in_fault = false;
    if (!in_fault) text += line + "\n";
  }
  return load_scenario_from_string(text + extra, test::source_path("data/scenarios/faults.yaml"), sets);
}

/// The vehicle without its dampers (the suspension's and the bearings'): an energy balance's.
/// A vehicle's element group as its law's struct: the suspensions' spring-dampers.
inline SpringDamperParams& primary(VehicleParams& v) { return v.element<SpringDamperParams>("primary"); }
inline SpringDamperParams& secondary(VehicleParams& v) { return v.element<SpringDamperParams>("secondary"); }
inline const SpringDamperParams& primary(const VehicleParams& v) { return v.element<SpringDamperParams>("primary"); }
inline const SpringDamperParams& secondary(const VehicleParams& v) { return v.element<SpringDamperParams>("secondary"); }

inline void undamped(VehicleParams& p) {
  test::primary(p).cx = test::primary(p).cy = test::primary(p).cz = 0;
  test::secondary(p).cx = test::secondary(p).cy = test::secondary(p).cz = 0;
  p.bearing.cb = p.bearing.cb_axial = 0;
}

/// The default scenario with healthy linear bearings.
inline Scenario healthy_scenario(std::vector<std::string> sets = {}) {
  sets.insert(sets.begin(), {"bearing.model=linear", "fault.type=none"});
  return default_scenario(sets);
}

}  // namespace hstdyn::test

#include <algorithm>
#include <cmath>
#include <map>

#include "hstdyn/model/data.hpp"
#include "hstdyn/model/dynamics.hpp"
#include "hstdyn/sim/simulation.hpp"

namespace hstdyn::test {

/// The static equilibrium with a velocity along every coordinate (0.01 × (i mod 3 − 1) m/s or
/// rad/s): the start of an energy balance.
inline Eigen::VectorXd kicked(const Simulation& sim) {
  const int n = sim.model().nq;
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(2 * n);
  y0.head(n) = sim.statics().q;
  for (int i = 0; i < n; ++i) y0[n + i] = 0.01 * ((i % 3) - 1.0);
  return y0;
}

/// The energy check of an undamped run from y0 = [q; v] to t_end: the largest |E(t) − E(0)| at 2 kHz,
/// E the kinetic energy plus the elements' and gravity's potential, and the kinetic energy put in at
/// the start (the scale to judge it by: the total holds an arbitrary gravity datum).
struct EnergyDrift {
  double worst = 0, kinetic0 = 0;
};
inline EnergyDrift energy_drift(const Simulation& sim, const Eigen::VectorXd& y0, double t_end) {
  const Model& m = sim.model();
  const int n = m.nq;
  Data d = make_data(m);
  const auto energy = [&](double t, const Eigen::VectorXd& y) {
    set_state(m, d, y.data(), y.data() + n);
    return kinetic_energy(m, t, d) + potential_energy(m, t, d);
  };
  const double E0 = energy(0, y0);
  set_state(m, d, y0.data(), y0.data() + n);
  EnergyDrift r;
  r.kinetic0 = kinetic_energy(m, 0, d);
  sim.integrate(y0, t_end, 2000, [&](double t, const Eigen::VectorXd& y) {
    r.worst = std::max(r.worst, std::abs(energy(t, y) - E0));
  });
  return r;
}

/// Keeps every sample of the run in memory, by channel name.
class MemorySink final : public SampleSink {
 public:
  void begin(const std::vector<Channel>& channels) override {
    names_.clear();
    for (const auto& c : channels) names_.push_back(c.name), data_[c.name];
  }
  void sample(double t, std::span<const double> v) override {
    time.push_back(t);
    for (std::size_t i = 0; i < v.size(); ++i) data_[names_[i]].push_back(v[i]);
  }
  const std::vector<double>& operator[](const std::string& name) const { return data_.at(name); }
  bool has(const std::string& name) const { return data_.count(name) > 0; }
  /// RMS about the mean.
  double rms(const std::string& name) const {
    const auto& x = data_.at(name);
    double m = 0, s = 0;
    for (double v : x) m += v;
    m /= static_cast<double>(x.size());
    for (double v : x) s += (v - m) * (v - m);
    return std::sqrt(s / static_cast<double>(x.size()));
  }
  std::vector<double> time;

 private:
  std::vector<std::string> names_;
  std::map<std::string, std::vector<double>> data_;
};

}  // namespace hstdyn::test
