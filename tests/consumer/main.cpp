// Runs a short scenario and prints the RMS of one channel: usage `consumer SCENARIO.yaml`.
#include <cmath>
#include <cstdio>
#include <exception>
#include <span>
#include <string>
#include <vector>

#include <hstdyn/io/scenario_io.hpp>
#include <hstdyn/io/simulation_inputs.hpp>
#include <hstdyn/sim/simulation.hpp>

namespace {

// Sums the squares of one channel.
class RmsSink final : public hstdyn::SampleSink {
 public:
  explicit RmsSink(std::string name) : name_(std::move(name)) {}
  void begin(const std::vector<hstdyn::Channel>& channels) override {
    for (std::size_t i = 0; i < channels.size(); ++i)
      if (channels[i].name == name_) index_ = static_cast<long>(i);
  }
  void sample(double, std::span<const double> values) override {
    if (index_ < 0) return;
    const double x = values[static_cast<std::size_t>(index_)];
    sum2_ += x * x;
    ++n_;
  }
  double rms() const { return n_ > 0 ? std::sqrt(sum2_ / static_cast<double>(n_)) : 0.0; }
  long count() const { return n_; }

 private:
  std::string name_;
  long index_ = -1;
  double sum2_ = 0;
  long n_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SCENARIO.yaml\n", argv[0]);
    return 2;
  }
  try {
    const hstdyn::Scenario scenario =
        hstdyn::load_scenario(argv[1], {"duration_s=0.05", "track.runin_m=10"});
    const hstdyn::Simulation sim = hstdyn::make_simulation(scenario);
    RmsSink sink("axlebox1_az");
    const hstdyn::RunResult result = sim.run(sink);
    const double rms = sink.rms();
    std::printf("axlebox1_az rms %.6g m/s^2 over %ld samples (%ld solver steps)\n", rms,
                sink.count(), result.stats.steps);
    if (sink.count() != result.samples || !std::isfinite(rms) || !(rms > 0)) {
      std::fprintf(stderr, "consumer: expected a finite, positive RMS over every sample\n");
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
  return 0;
}
