// Benchmarks: the right-hand side's cost, and whole runs (real-time factor = simulated seconds per
// wall second, with the time series written as CSV, as .npy, or not at all). Run: build/bench/hstdyn_bench [--benchmark_filter=...]
// scripts/bench.sh adds the SciPy reference's time on the same work.

#include <chrono>
#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>

#include "hstdyn/io/simulation_inputs.hpp"
#include "hstdyn/io/scenario_io.hpp"
#include "hstdyn/io/sinks.hpp"
#include "hstdyn/model/data.hpp"
#include "hstdyn/model/dynamics.hpp"
#include "hstdyn/sim/simulation.hpp"
#include "hstdyn/util/shortest_number.hpp"

namespace {

using namespace hstdyn;

Scenario scenario(const std::vector<std::string>& sets) {
  return load_scenario(std::string(HSTDYN_SOURCE_DIR) + "/data/scenarios/default.yaml", sets);
}

class NullSink final : public SampleSink {
 public:
  void begin(const std::vector<Channel>&) override {}
  void sample(double, std::span<const double> v) override { benchmark::DoNotOptimize(v.data()); }
};

void BM_RightHandSide(benchmark::State& state) {
  Simulation sim = make_simulation(scenario({"bearing.model=linear", "fault.type=none"}));
  const Model& m = sim.model();
  Data d = make_data(m);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(2 * m.nq), ydot(2 * m.nq);
  y.head(m.nq) = sim.statics().q;
  double t = 0;
  for (auto _ : state) {
    rhs(m, t, y.data(), ydot.data(), d);
    benchmark::DoNotOptimize(ydot.data());
    t += 1e-5;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RightHandSide);

// Cost of one right-hand-side evaluation of the simulation's model, s, timed at the static state.
double rhs_seconds(const Simulation& sim) {
  const Model& m = sim.model();
  Data d = make_data(m);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(2 * m.nq), ydot(2 * m.nq);
  y.head(m.nq) = sim.statics().q;
  const int n = 200000;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    rhs(m, sim.t_start() + 1e-6 * i, y.data(), ydot.data(), d);
    benchmark::DoNotOptimize(ydot.data());
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / n;
}

// A whole run; reports the real-time factor (simulated seconds, run-in included, per wall second)
// and the share of the wall time spent in the right-hand side (its evaluations, by the integrator and
// for the outputs, times its cost).
enum class Output { none, csv, npy };

void run_case(benchmark::State& state, const std::vector<std::string>& sets, Output out) {
  const Scenario sc = scenario(sets);
  const Simulation sim = make_simulation(sc);
  const double t_rhs = rhs_seconds(sim);
  const auto file = std::filesystem::temp_directory_path() /
                    (out == Output::npy ? "hstdyn_bench_timeseries.npy" : "hstdyn_bench_timeseries.csv");
  double simulated = 0, wall = 0;
  long rhs = 0, steps = 0;
  for (auto _ : state) {
    RunResult r;
    if (out == Output::csv) {
      CsvSink sink(file);
      r = sim.run(sink);
    } else if (out == Output::npy) {
      NpySink sink(file);
      r = sim.run(sink);
    } else {
      NullSink sink;
      r = sim.run(sink);
    }
    simulated += r.t_end - r.t_start;
    wall += r.wall_seconds;
    rhs = r.stats.rhs_evals + r.samples;
    steps = r.stats.steps;
  }
  std::filesystem::remove(file);
  state.counters["real_time_factor"] = simulated / wall;
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["rhs_evals"] = static_cast<double>(rhs);
  state.counters["rhs_ns"] = t_rhs * 1e9;
  state.counters["rhs_share"] = static_cast<double>(rhs) * t_rhs * static_cast<double>(state.iterations()) / wall;
}

// Healthy: the default scenario with linear bearings. Faulty: the default scenario itself (the paper's
// 5 mm outer race fault on bearing 1). 10 s at 350 km/h, converged default tolerances.
const std::vector<std::string> kHealthy = {"duration_s=10", "bearing.model=linear", "fault.type=none"};
const std::vector<std::string> kFaulty = {"duration_s=10"};
std::vector<std::string> with(std::vector<std::string> v, const std::string& s) { v.push_back(s); return v; }

void BM_HealthyRun10s_Csv(benchmark::State& s) { run_case(s, kHealthy, Output::csv); }
void BM_HealthyRun10s_NoOutput(benchmark::State& s) { run_case(s, kHealthy, Output::none); }
void BM_HealthyRun10s_OneChannelCsv(benchmark::State& s) {
  run_case(s, with(kHealthy, "output.channels=[axlebox1_az]"), Output::csv);
}
void BM_HealthyRun10s_Npy(benchmark::State& s) { run_case(s, kHealthy, Output::npy); }
void BM_FaultyRun10s_Csv(benchmark::State& s) { run_case(s, kFaulty, Output::csv); }
void BM_FaultyRun10s_Npy(benchmark::State& s) { run_case(s, kFaulty, Output::npy); }
void BM_FaultyRun10s_NoOutput(benchmark::State& s) { run_case(s, kFaulty, Output::none); }
void BM_FaultyRun10s_OneChannelCsv(benchmark::State& s) {
  run_case(s, with(kFaulty, "output.channels=[axlebox1_az]"), Output::csv);
}
BENCHMARK(BM_HealthyRun10s_Csv)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_HealthyRun10s_Npy)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_HealthyRun10s_NoOutput)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_HealthyRun10s_OneChannelCsv)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_FaultyRun10s_Csv)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_FaultyRun10s_Npy)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_FaultyRun10s_NoOutput)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_FaultyRun10s_OneChannelCsv)->Unit(benchmark::kMillisecond)->Iterations(3);

// The roller-by-roller model: in the faulty bearing only, and in all eight (the default fault).
void BM_RollerFaultyBearingOnly10s_Csv(benchmark::State& s) {
  run_case(s, with(with(kFaulty, "bearing.model=linear"), "bearing.per_bearing.1=hertz-roller"), Output::csv);
}
void BM_RollerAllEight10s_Csv(benchmark::State& s) {
  run_case(s, with(kFaulty, "bearing.model=hertz-roller"), Output::csv);
}
BENCHMARK(BM_RollerFaultyBearingOnly10s_Csv)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_RollerAllEight10s_Csv)->Unit(benchmark::kMillisecond)->Iterations(1);

// Formatting one number in its shortest exact form, the CSV writer's inner cost.
void BM_ShortestNumberFormat(benchmark::State& state) {
  std::string out;
  double x = 0.123456789012345;
  for (auto _ : state) {
    out.clear();
    append_shortest(out, x);
    x = x * 1.0000001 + 1e-7;
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_ShortestNumberFormat);

}  // namespace

BENCHMARK_MAIN();
