#include "hstdyn/sweep/sweep_export.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <utility>
#include <sstream>
#include <stdexcept>

#include <hdf5.h>
#include <nlohmann/json.hpp>

#include "hstdyn/sweep/durable_write.hpp"
#include "hstdyn/core/input_error.hpp"
#include "hstdyn/io/timeseries_file.hpp"
#include "hstdyn/sweep/output_file.hpp"
#include "hstdyn/sweep/output_marker.hpp"
#include "hstdyn/sweep/output_path.hpp"
#include "hstdyn/sweep/stop_signals.hpp"
#include "hstdyn/sweep/sweep_plan.hpp"
#include "hstdyn/sweep/sweep_schema.hpp"

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace hstdyn::sweep {

namespace {

constexpr int kLayoutVersion = 1;
constexpr const char* kFaultTypes[] = {"none", "outer", "inner", "roller"};
constexpr std::size_t kIdLength = 16;

// Every HDF5 call is checked: a failure names the file, what was being written and why (the system's
// error, from the deepest entry of HDF5's error stack that has one).
herr_t errno_of(unsigned, const H5E_error2_t* e, void* out) {
  const char* at = e->desc != nullptr ? std::strstr(e->desc, "errno = ") : nullptr;
  if (at != nullptr) *static_cast<int*>(out) = std::atoi(at + 8);
  return 0;
}
[[noreturn]] void fail(const char* what, const fs::path& file) {
  int e = 0;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, errno_of, &e);
  throw std::runtime_error("HDF5: cannot " + std::string(what) + " in " + file.string() +
                           (e > 0 ? std::string(": ") + std::strerror(e) : std::string()));
}
hid_t made(hid_t id, const char* what, const fs::path& file) {
  if (id < 0) fail(what, file);
  return id;
}
void done(herr_t rc, const char* what, const fs::path& file) {
  if (rc < 0) fail(what, file);
}

// Owns one HDF5 identifier. On the way to publication every one is closed by close(), which checks;
// the destructor closes what a failure left open, when nothing will be published.
class Handle {
 public:
  Handle(hid_t id, herr_t (*closer)(hid_t)) : id_(id), close_(closer) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id_; }
  void close(const fs::path& file, const char* what = "close an object") {
    done(close_(std::exchange(id_, -1)), what, file);
  }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

struct Label {  // one row of y
  std::int8_t fault_type;
  double fault_width_mm;
  std::int32_t fault_bearing;
  double fault_angle_deg;
  double speed_kmh;
  double axle_load_kg;
};

struct RunRow {  // one row of runs
  char id[kIdLength];
  std::int64_t index;
  std::int8_t ok;
  std::int64_t first_window, windows;
  double shaft, cage, bpfo, bpfi, bsf, two_bsf;
};

double number_or_nan(const ordered_json& v) { return v.is_number() ? v.get<double>() : std::nan(""); }

std::int8_t fault_code(const std::string& t) {
  for (std::int8_t i = 0; i < 4; ++i)
    if (t == kFaultTypes[i]) return i;
  return -1;
}

// An extendible dataset of `rank` dimensions (the first unlimited), chunked by one row.
class Appendable {
 public:
  Appendable(hid_t file, const char* name, hid_t type, std::vector<hsize_t> row_shape, const fs::path& path)
      : type_(type), row_(std::move(row_shape)), path_(path) {
    std::vector<hsize_t> dims{0}, max{H5S_UNLIMITED}, chunk{chunk_rows()};
    for (hsize_t d : row_) dims.push_back(d), max.push_back(d), chunk.push_back(d);
    Handle space(made(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max.data()), "create a dataspace", path_), H5Sclose);
    Handle dcpl(made(H5Pcreate(H5P_DATASET_CREATE), "create a property list", path_), H5Pclose);
    done(H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data()), "set a chunk", path_);
    done(H5Pset_obj_track_times(dcpl, 0), "turn off object times", path_);  // byte-identical files
    set_ = made(H5Dcreate2(file, name, type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), "create a dataset", path_);
    dcpl.close(path_);
    space.close(path_);
  }
  ~Appendable() {
    if (set_ >= 0) H5Dclose(set_);
  }
  Appendable(const Appendable&) = delete;
  Appendable& operator=(const Appendable&) = delete;

  /// Appends `rows` rows from `data` (row-major).
  void append(const void* data, hsize_t rows) {
    if (rows == 0) return;
    std::vector<hsize_t> dims{size_ + rows}, start{size_}, count{rows};
    for (hsize_t d : row_) dims.push_back(d), start.push_back(0), count.push_back(d);
    done(H5Dset_extent(set_, dims.data()), "extend a dataset", path_);
    Handle file_space(made(H5Dget_space(set_), "get a dataspace", path_), H5Sclose);
    done(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
       "select rows", path_);
    Handle mem(made(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), "create a dataspace", path_),
               H5Sclose);
    done(H5Dwrite(set_, type_, mem, file_space, H5P_DEFAULT, data), "write rows", path_);
    mem.close(path_);
    file_space.close(path_);
    size_ += rows;
  }

  /// Closes the dataset, writing what HDF5 holds of it.
  void close() { done(H5Dclose(std::exchange(set_, -1)), "write and close a dataset", path_); }

 private:
  hsize_t chunk_rows() const {
    hsize_t per_row = 1;
    for (hsize_t d : row_) per_row *= d;
    return per_row >= 4096 ? 1 : 4096 / per_row;  // chunks of a few kB at least
  }
  hid_t type_, set_ = -1;
  std::vector<hsize_t> row_;
  const fs::path& path_;
  hsize_t size_ = 0;
};

void string_attribute(hid_t at, const char* name, const std::string& value, const fs::path& path) {
  Handle type(made(H5Tcopy(H5T_C_S1), "copy a type", path), H5Tclose);
  done(H5Tset_size(type, std::max<std::size_t>(value.size(), 1)), "size a string", path);
  Handle space(made(H5Screate(H5S_SCALAR), "create a dataspace", path), H5Sclose);
  Handle a(made(H5Acreate2(at, name, type, space, H5P_DEFAULT, H5P_DEFAULT), "create an attribute", path), H5Aclose);
  done(H5Awrite(a, type, value.empty() ? " " : value.data()), "write an attribute", path);
  a.close(path);
  space.close(path);
  type.close(path);
}

void number_attribute(hid_t at, const char* name, double value, const fs::path& path) {
  Handle space(made(H5Screate(H5S_SCALAR), "create a dataspace", path), H5Sclose);
  Handle a(made(H5Acreate2(at, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT), "create an attribute", path), H5Aclose);
  done(H5Awrite(a, H5T_NATIVE_DOUBLE, &value), "write an attribute", path);
  a.close(path);
  space.close(path);
}

// A fixed-length string dataset (h5py reads it as an array of bytes).
void strings_dataset(hid_t file, const char* name, const std::vector<std::string>& values, const fs::path& path) {
  std::size_t width = 1;
  for (const std::string& v : values) width = std::max(width, v.size());
  std::vector<char> buf(width * values.size(), '\0');
  for (std::size_t i = 0; i < values.size(); ++i) std::memcpy(&buf[i * width], values[i].data(), values[i].size());
  Handle type(made(H5Tcopy(H5T_C_S1), "copy a type", path), H5Tclose);
  done(H5Tset_size(type, width), "size a string", path);
  const hsize_t n = values.size();
  Handle space(made(H5Screate_simple(1, &n, nullptr), "create a dataspace", path), H5Sclose);
  Handle dcpl(made(H5Pcreate(H5P_DATASET_CREATE), "create a property list", path), H5Pclose);
  done(H5Pset_obj_track_times(dcpl, 0), "turn off object times", path);
  Handle set(made(H5Dcreate2(file, name, type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), "create a dataset", path), H5Dclose);
  if (n > 0) done(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()), "write strings", path);
  set.close(path);
  dcpl.close(path);
  space.close(path);
  type.close(path);
}

// A field of a compound type.
void insert(hid_t type, const char* name, std::size_t offset, hid_t field, const fs::path& path) {
  done(H5Tinsert(type, name, offset, field), "define a compound type", path);
}

bool is_hstdyn_h5(const fs::path& p) {
  if (H5Fis_hdf5(p.c_str()) <= 0) return false;
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return false;
  const bool ours = H5Aexists(f, "hstdyn_layout") > 0;
  H5Fclose(f);
  return ours;
}

std::vector<std::string> split_channels(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string c; std::getline(in, c, ',');)
    if (!c.empty()) out.push_back(c);
  return out;
}

// Seconds as a count of samples at `rate`, rounded half away from zero; capped far above any run.
double in_samples(double s, double rate) { return std::min(std::round(s * rate), 0x1p53); }

std::string seconds(double s) {
  std::ostringstream o;
  o << s;
  return o.str();
}

}  // namespace

int cmd_sweep_export(const ExportOptions& o) {
  // A failed H5Fclose leaves its identifier half released (libhdf5 1.10), and the library's own
  // clean-up at exit would close it again and crash: every success closes what it opened, and on a
  // failure the process's exit releases the rest.
  H5dont_atexit();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by the checks, once
  std::error_code ec;
  const fs::path dir = fs::weakly_canonical(fs::absolute(o.dir), ec);
  if (ec || !fs::is_directory(dir)) throw InputError(o.dir, 0, "", "is not a directory");
  const std::optional<Marker> marker = read_marker(dir);
  if (!marker) throw InputError(dir, 0, "", "is not hstdyn's output (no marker)");
  shard_of_command(marker->command, dir);
  if (!fs::is_regular_file(dir / "manifest.jsonl"))
    throw InputError(dir, 0, "", "is a sweep that has not finished (no manifest.jsonl): complete it with --resume");
  const Plan plan = checked_plan(read_bytes(dir / "plan.jsonl"), dir / "plan.jsonl");
  std::vector<std::string> channels = o.channels.empty()
                                          ? plan.settings["summary"]["channels"].get<std::vector<std::string>>()
                                          : split_channels(o.channels);
  if (channels.empty()) throw InputError({}, 0, "--channels", "expected at least one channel name");
  if (!(o.window_s > 0) || !(o.hop_s > 0) || !std::isfinite(o.window_s) || !std::isfinite(o.hop_s))
    throw InputError({}, 0, "--window-s", "the window and the hop must be positive numbers of seconds");
  const std::vector<ordered_json> runs = checked_manifest(dir / "manifest.jsonl", plan);
  // A data set labels one defect a run (its fault_* columns): a run with several is refused until
  // the labels hold a list (their `faults`, as plan.jsonl has them).
  for (const ordered_json& r : runs)
    if (r["labels"]["fault_type"] == "several")
      throw InputError(dir / "manifest.jsonl", 0, "labels.fault_type",
                       "run " + r["index"].dump() + " (" + r["id"].get<std::string>() + ") has several defects (a "
                       "faults: list): a data set labels one defect a run, so this sweep cannot be exported yet; "
                       "export a sweep of single-defect runs");

  // What can be known before the file is begun is checked first: each successful run's summary (its
  // channels, rate and length), and that the windows fit in at least one run.
  std::vector<RunSummary> summaries(runs.size());
  std::optional<std::size_t> first, longest;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    throw_if_stopped();
    if (runs[i]["status"] != "ok") continue;
    const fs::path file = dir / runs[i]["outputs"]["summary"].get<std::string>();
    summaries[i] = checked_run_summary(file, channels, o.channels.empty() ? "" : "--channels");
    if (!first) first = i;
    const double rate = summaries[*first].sample_rate;
    if (std::abs(summaries[i].sample_rate - rate) > 1e-9 * rate)
      throw InputError(file, 0, "sample_rate_hz", "is " + seconds(summaries[i].sample_rate) + " Hz, the first run's " +
                                                      seconds(rate) + " Hz: one data set needs one rate");
    if (!longest || summaries[i].samples > summaries[*longest].samples) longest = i;
  }
  if (!first) throw InputError(dir, 0, "", "has no successful run to export");
  {
    const double rate = summaries[*first].sample_rate;
    if (in_samples(o.window_s, rate) < 1)
      throw InputError({}, 0, "--window-s", "a window of under one sample at " + seconds(rate) + " Hz");
    if (in_samples(o.hop_s, rate) < 1) throw InputError({}, 0, "--hop-s", "a hop of under one sample at " + seconds(rate) + " Hz");
    const RunSummary& l = summaries[*longest];
    if (in_samples(o.window_s, rate) > static_cast<double>(l.samples))
      throw InputError({}, 0, "--window-s", seconds(o.window_s) + " s is longer than every run, so the data set would be "
                       "empty: the longest, run " + runs[*longest]["index"].dump() + " (" +
                       runs[*longest]["id"].get<std::string>() + "), holds " + std::to_string(l.samples) +
                       " samples (" + seconds(static_cast<double>(l.samples) / rate) + " s)");
  }

  const OutputPath out = resolve_output_path(o.out, OutputKind::file);
  OutputFile target(out, o.force, is_hstdyn_h5, "a data set written by hstdyn sweep export");
  const fs::path& staging = target.begin();
  const fs::path& path = out.target;  // named in messages: the staging file goes with a failure

  Handle fcpl(made(H5Pcreate(H5P_FILE_CREATE), "create a property list", path), H5Pclose);
  done(H5Pset_obj_track_times(fcpl, 0), "turn off object times", path);
  // Closing the file fails while anything in it is still open, so that its check covers everything.
  Handle fapl(made(H5Pcreate(H5P_FILE_ACCESS), "create a property list", path), H5Pclose);
  done(H5Pset_fclose_degree(fapl, H5F_CLOSE_SEMI), "set the close degree", path);
  std::int64_t windows_total = 0;
  hsize_t window = 0;
  {
    Handle file(made(H5Fcreate(staging.c_str(), H5F_ACC_TRUNC, fcpl, fapl), "create the file", path), H5Fclose);

    double rate = 0;
    hsize_t hop = 0;
    std::unique_ptr<Appendable> X, y, group, start, run_rows;

    Handle label_type(made(H5Tcreate(H5T_COMPOUND, sizeof(Label)), "create a type", path), H5Tclose);
    insert(label_type, "fault_type", HOFFSET(Label, fault_type), H5T_NATIVE_INT8, path);
    insert(label_type, "fault_width_mm", HOFFSET(Label, fault_width_mm), H5T_NATIVE_DOUBLE, path);
    insert(label_type, "fault_bearing", HOFFSET(Label, fault_bearing), H5T_NATIVE_INT32, path);
    insert(label_type, "fault_angle_deg", HOFFSET(Label, fault_angle_deg), H5T_NATIVE_DOUBLE, path);
    insert(label_type, "speed_kmh", HOFFSET(Label, speed_kmh), H5T_NATIVE_DOUBLE, path);
    insert(label_type, "axle_load_kg", HOFFSET(Label, axle_load_kg), H5T_NATIVE_DOUBLE, path);
    Handle id_type(made(H5Tcopy(H5T_C_S1), "copy a type", path), H5Tclose);
    done(H5Tset_size(id_type, kIdLength), "size a string", path);
    Handle run_type(made(H5Tcreate(H5T_COMPOUND, sizeof(RunRow)), "create a type", path), H5Tclose);
    insert(run_type, "id", HOFFSET(RunRow, id), id_type, path);
    insert(run_type, "index", HOFFSET(RunRow, index), H5T_NATIVE_INT64, path);
    insert(run_type, "ok", HOFFSET(RunRow, ok), H5T_NATIVE_INT8, path);
    insert(run_type, "first_window", HOFFSET(RunRow, first_window), H5T_NATIVE_INT64, path);
    insert(run_type, "windows", HOFFSET(RunRow, windows), H5T_NATIVE_INT64, path);
    for (const auto& [name, off] : {std::pair{"shaft_hz", HOFFSET(RunRow, shaft)}, {"cage_hz", HOFFSET(RunRow, cage)},
                                   {"bpfo_hz", HOFFSET(RunRow, bpfo)}, {"bpfi_hz", HOFFSET(RunRow, bpfi)},
                                   {"bsf_hz", HOFFSET(RunRow, bsf)}, {"two_bsf_hz", HOFFSET(RunRow, two_bsf)}})
      insert(run_type, name, off, H5T_NATIVE_DOUBLE, path);
    run_rows = std::make_unique<Appendable>(file, "runs", run_type, std::vector<hsize_t>{}, path);
    group = std::make_unique<Appendable>(file, "group", id_type, std::vector<hsize_t>{}, path);
    y = std::make_unique<Appendable>(file, "y", label_type, std::vector<hsize_t>{}, path);
    start = std::make_unique<Appendable>(file, "window_start_s", H5T_IEEE_F64LE, std::vector<hsize_t>{}, path);

    for (std::size_t i = 0; i < runs.size(); ++i) {
      throw_if_stopped();
      const ordered_json& r = runs[i];
      RunRow row{};
      const std::string id = r["id"].get<std::string>();
      std::memcpy(row.id, id.data(), std::min(id.size(), kIdLength));
      row.index = r["index"].get<std::int64_t>();
      row.ok = r["status"] == "ok";
      const ordered_json& lines = r["labels"]["lines_hz"];
      row.shaft = lines["shaft"].get<double>(), row.cage = lines["cage"].get<double>();
      row.bpfo = lines["bpfo"].get<double>(), row.bpfi = lines["bpfi"].get<double>();
      row.bsf = lines["bsf"].get<double>(), row.two_bsf = lines["two_bsf"].get<double>();
      row.first_window = windows_total;
      if (row.ok) {
        const fs::path series = dir / r["outputs"]["timeseries"].get<std::string>();
        const TimeSeriesTable t = read_timeseries_table(series, channels);
        const RunSummary& s = summaries[i];
        if (t.time.size() != s.samples || std::abs(t.sample_rate - s.sample_rate) > 1e-6 * s.sample_rate)
          throw InputError(series, 0, "", "holds " + std::to_string(t.time.size()) + " samples at " +
                                              seconds(t.sample_rate) + " Hz, its run's summary.json " +
                                              std::to_string(s.samples) + " at " + seconds(s.sample_rate) +
                                              " Hz: the run is damaged");
        if (X == nullptr) {
          rate = t.sample_rate;
          window = static_cast<hsize_t>(in_samples(o.window_s, rate));
          hop = static_cast<hsize_t>(in_samples(o.hop_s, rate));
          X = std::make_unique<Appendable>(file, "X", H5T_IEEE_F32LE,
                                           std::vector<hsize_t>{channels.size(), window}, path);
        }
        const ordered_json& l = r["labels"];
        const Label label{fault_code(l["fault_type"].get<std::string>()), l["fault_width_mm"].get<double>(),
                          l["fault_bearing"].get<std::int32_t>(), number_or_nan(l["fault_angle_deg"]),
                          l["speed_kmh"].get<double>(), l["axle_load_kg"].get<double>()};
        std::vector<float> w(channels.size() * window);
        for (hsize_t s0 = 0; s0 + window <= t.time.size(); s0 += hop) {
          throw_if_stopped();
          for (std::size_t c = 0; c < channels.size(); ++c)
            for (hsize_t k = 0; k < window; ++k) w[c * window + k] = static_cast<float>(t.columns[c][s0 + k]);
          X->append(w.data(), 1);
          y->append(&label, 1);
          group->append(row.id, 1);
          const double t0 = t.time[s0];
          start->append(&t0, 1);
          ++row.windows;
        }
        windows_total += row.windows;
      }
      run_rows->append(&row, 1);
    }

    string_attribute(file, "hstdyn_engine", std::string("hstdyn ") + HSTDYN_VERSION, path);
    number_attribute(file, "hstdyn_layout", kLayoutVersion, path);
    number_attribute(file, "sample_rate_hz", rate, path);
    number_attribute(file, "window_s", static_cast<double>(window) / rate, path);
    number_attribute(file, "hop_s", static_cast<double>(hop) / rate, path);
    string_attribute(file, "sweep_file", read_bytes(dir / "sweep.yaml"), path);
    strings_dataset(file, "channels", channels, path);
    strings_dataset(file, "units", summaries[*first].units, path);
    strings_dataset(file, "fault_types", {std::begin(kFaultTypes), std::end(kFaultTypes)}, path);
    X->close();
    y->close();
    group->close();
    start->close();
    run_rows->close();
    run_type.close(path);
    id_type.close(path);
    label_type.close(path);
    file.close(path, "write and close the file");  // what HDF5 still holds is written here
  }
  fapl.close(path);
  fcpl.close(path);
  throw_if_stopped();
  target.publish_staged();
  std::printf("hstdyn: wrote %s: %lld windows of %zu channels x %llu samples from %zu runs\n", out.target.c_str(),
              static_cast<long long>(windows_total), channels.size(), static_cast<unsigned long long>(window),
              runs.size());
  return 0;
}

}  // namespace hstdyn::sweep
