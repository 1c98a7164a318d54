#include "hstdyn/io/simulation_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "hstdyn/core/input_error.hpp"
#include "hstdyn/io/contact_io.hpp"
#include "hstdyn/io/measured_track.hpp"
#include "hstdyn/io/npy.hpp"

namespace hstdyn {

std::shared_ptr<const track::Irregularity> measured_irregularity(const Scenario& sc) {
  if (!sc.track.enabled || sc.track.spectrum != "measured") return nullptr;
  return std::make_shared<const track::Irregularity>(track::read_measured_csv(sc.track.file));
}

SimulationInputs load_inputs(const Scenario& sc, std::shared_ptr<const track::Track> track) {
  SimulationInputs in;
  in.track = std::move(track);
  if (!in.track) in.measured_track = measured_irregularity(sc);
  if (sc.model != ModelKind::vertical2d) {
    ContactSetup setup = build_contact_setup(sc);
    in.contact_pairs = std::move(setup.pairs);
    in.contact_table = std::move(setup.table);
  }
  return in;
}

void check_output(const Simulation& sim) {
  const Scenario& sc = sim.scenario();
  const std::vector<Channel>& channels = sim.channels();
  // The CSV's widest number (a shortest double and its separator) is 25 bytes; .npy writes 8.
  const double per_value = sc.output.format == TimeseriesFormat::npy ? 8.0 : 25.0;
  const double samples = std::max(1.0, std::round(sc.duration * sc.output.sample_rate));
  const double bytes = samples * static_cast<double>(channels.size() + 1) * per_value;
  if (bytes > sc.limits.max_output_bytes) {
    const auto gb = [](double b) { return std::to_string(b * 1e-9); };
    throw InputError({}, 0, "limits.max_output_gb",
                     "the time series would take up to " + gb(bytes) + " GB (" +
                         std::to_string(static_cast<long long>(samples)) + " samples of " +
                         std::to_string(channels.size()) + " channels), more than limits.max_output_gb = " +
                         gb(sc.limits.max_output_bytes) +
                         " GB; lower the sample rate, the duration or the channels, or raise the limit");
  }
  if (sc.output.format == TimeseriesFormat::npy) {
    std::vector<std::string> fields{"time_s"};
    for (const Channel& c : channels) fields.push_back(c.name);
    const std::size_t header = npy_header_size(fields);
    if (header > kNumpyMaxHeaderSize)
      throw InputError({}, 0, "output.channels",
                       "these " + std::to_string(channels.size()) + " channels need a .npy header of " +
                           std::to_string(header) + " bytes, more than the " + std::to_string(kNumpyMaxHeaderSize) +
                           " that numpy.load reads without max_header_size; record fewer channels, or "
                           "output.format csv");
  }
}

Simulation make_simulation(const Scenario& sc, std::shared_ptr<const track::Track> track) {
  Simulation sim(sc, load_inputs(sc, std::move(track)));
  try {
    check_output(sim);
  } catch (const InputError& e) {
    throw located(sc, e);
  }
  return sim;
}

}  // namespace hstdyn
