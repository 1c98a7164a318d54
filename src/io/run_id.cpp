#include <stdexcept>
#include <string>

#include <openssl/evp.h>

#include "hstdyn/core/input_error.hpp"
#include "hstdyn/io/sweep.hpp"
#include "io/input_file.hpp"
#include "io/scenario_json.hpp"

namespace hstdyn {

std::string sha256_hex(std::string_view bytes) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), md, &len, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("SHA-256 failed");
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < len; ++i) {
    out += hex[md[i] >> 4];
    out += hex[md[i] & 15];
  }
  return out;
}

std::string canonical_json(const Scenario& scenario) {
  return io_detail::canonical_json(scenario, io_detail::scenario_json(scenario));
}

std::string io_detail::canonical_json(const Scenario& scenario, const nlohmann::ordered_json& resolved) {
  // nlohmann::json (not ordered_json) keeps object keys sorted, and writes doubles in their
  // shortest round-trip form.
  nlohmann::json j = resolved;
  j.erase("output");
  j.erase("limits");
  // The vehicle files count by the parameters read from them, not by their paths.
  if (j.contains("vehicle")) j["vehicle"].erase("file");
  if (j.contains("cars"))
    for (auto& car : j["cars"]) car["vehicle"].erase("file");
  auto& track = j["track"];
  track.erase("file");
  if (!scenario.track.file.empty()) {
    constexpr std::uint64_t kMax = 64ull << 20;  // as the measured-profile reader
    io_detail::InputFile in(scenario.track.file, kMax, "cannot read the measured profile");
    track["file_sha256"] = sha256_hex(in.read_all());
  }
  // A rigid track's structure says nothing, and the model key is new: both left out there, so that
  // rigid runs keep their ids.
  if (scenario.track.model == "rigid") {
    track.erase("model");
    j.erase("track_structure");
  }
  // A straight track's curve section says nothing: left out, so that straight runs keep their ids.
  if (!(scenario.curve.radius > 0)) j.erase("curve");
  // Smooth rails and wheels (no roughness) likewise: runs from before roughness keep their ids. A
  // measured spectrum counts by its file's content.
  if (!scenario.roughness.any()) {
    j.erase("roughness");
  } else {
    auto& roughness = j["roughness"];
    for (const char* key : {"rail_file", "wheel_file"}) {
      const std::string file = roughness[key].get<std::string>();
      roughness.erase(key);
      if (file.empty()) continue;
      io_detail::InputFile in(file, 1u << 20, "cannot read the roughness spectrum");
      roughness[std::string(key) + "_sha256"] = sha256_hex(in.read_all());
    }
  }
  // The contact section and the lock change nothing the vertical model computes: left out there, so
  // that they leave the ids of the runs they cannot change as they were. full3d reads them; its
  // profile files count by their content, as track.file's.
  if (scenario.model == ModelKind::vertical2d) {
    j.erase("contact");
    j.erase("lock");
  } else {
    auto& contact = j["contact"];
    // One point per zone is what every run had before `points` was a key: left out, so that such
    // runs keep their ids; `auto` as it resolves, the same run as the points it names.
    if (points_used(scenario) == ContactSettings::Points::two)
      contact.erase("points");
    else
      contact["points"] = "multi";
    for (const char* key : {"wheel_file", "rail_file"}) {
      if (!contact.contains(key)) continue;
      const std::string file = contact[key].get<std::string>();
      contact.erase(key);
      if (file.empty()) continue;
      io_detail::InputFile in(file, 64ull << 20, "cannot read the profile");
      contact[std::string(key) + "_sha256"] = sha256_hex(in.read_all());
    }
  }
  return j.dump();
}

std::string io_detail::run_id(const Scenario& scenario, const nlohmann::ordered_json& resolved) {
  return sha256_hex(canonical_json(scenario, resolved)).substr(0, 16);
}

std::string run_id(const Scenario& scenario) { return io_detail::run_id(scenario, io_detail::scenario_json(scenario)); }

}  // namespace hstdyn
