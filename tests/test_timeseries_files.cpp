// The two time-series files `hstdyn run` writes: the .npy preamble against NumPy's format
// specification, exact round trips, and the binary file against the CSV of the same run read by the
// text reader (two writers and two readers that share no code).

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "hstdyn/io/simulation_inputs.hpp"
#include "hstdyn/core/input_error.hpp"
#include "hstdyn/io/npy.hpp"
#include "hstdyn/io/sinks.hpp"
#include "hstdyn/io/timeseries_file.hpp"
#include "hstdyn/sim/simulation.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace hstdyn;

namespace {

fs::path temp(const std::string& name) { return test::temp_file(name); }

std::string read_all(const fs::path& p) { return test::read_file(p); }

void write_all(const fs::path& p, const std::string& s) {
  std::ofstream(p, std::ios::binary) << s;
}

Channel channel(const std::string& name) { return Channel{name, "m", Channel::Kind::displacement, 0}; }

// Values a text format gets wrong unless it is exact: a negative zero, the smallest subnormal, a
// repeating fraction, the largest finite double.
const std::vector<double> kAwkward = {-0.0, 5e-324, 1.0 / 3.0, std::numeric_limits<double>::max(),
                                      -std::numbers::pi};

// 32 rows at 1 kHz: time, then the awkward values scaled by the row.
void write_table(SampleSink& sink) {
  sink.begin({channel("a"), channel("b")});
  for (int k = 0; k < 32; ++k) {
    const double t = k / 1000.0;
    const double v[2] = {kAwkward[k % kAwkward.size()], -kAwkward[(k + 2) % kAwkward.size()] / (k + 1)};
    sink.sample(t, v);
  }
  sink.end();
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

}  // namespace

TEST(NpyFormat, PreambleFollowsTheSpecification) {
  const std::vector<std::string> fields = {"time_s", "axlebox1_az", "bearing1_fz"};
  const std::string p = npy_preamble(fields, 123456);
  ASSERT_GE(p.size(), 10u);
  EXPECT_EQ(p.substr(0, 6), "\x93NUMPY");
  EXPECT_EQ(p[6], '\x01');  // version 1.0
  EXPECT_EQ(p[7], '\x00');
  const std::size_t len = static_cast<unsigned char>(p[8]) | static_cast<unsigned char>(p[9]) << 8;
  EXPECT_EQ(len + 10, p.size());
  EXPECT_EQ(p.size() % 64, 0u) << "the data must start at a multiple of 64 bytes";
  EXPECT_EQ(p.back(), '\n');
  const std::string dict = p.substr(10);
  // NumPy's literal without spaces (so that every channel's header stays under numpy.load's limit).
  EXPECT_NE(dict.find("'descr':[('time_s','<f8'),('axlebox1_az','<f8'),('bearing1_fz','<f8')]"),
            std::string::npos) << dict;
  EXPECT_NE(dict.find("'fortran_order':False"), std::string::npos);
  EXPECT_NE(dict.find("'shape':(123456,)"), std::string::npos);
  EXPECT_EQ(npy_header_size(fields), len);
  // The padding is spaces only, between the dict and the newline.
  const std::size_t close = dict.rfind('}');
  EXPECT_EQ(dict.find_first_not_of(' ', close + 1), dict.size() - 1);
}

// The header numpy.load measures against its max_header_size: each field its name and the 10 bytes of
// ('','<f8'), commas between them, the rest of the dict with the widest (20-digit) shape, padded so
// that the data starts at a multiple of 64.
TEST(NpyFormat, HeaderSizeIsTheDictPadded) {
  for (std::size_t n : {1u, 10u, 414u, 900u}) {
    std::vector<std::string> fields;
    std::size_t names = 0;
    for (std::size_t i = 0; i < n; ++i) {
      fields.push_back("channel_" + std::to_string(i));
      names += fields.back().size();
    }
    const std::size_t dict = std::string("{'descr':[],'fortran_order':False,'shape':(,)}").size() + 20 +
                             names + 10 * n + (n - 1);
    const std::size_t padded = (10 + dict + 1 + 63) / 64 * 64 - 10;
    EXPECT_EQ(npy_header_size(fields), padded) << n;
    EXPECT_EQ(npy_preamble(fields, 5).size(), padded + 10) << n;
  }
}

TEST(NpyFormat, PlaceholderHasTheFinalLength) {
  const std::vector<std::string> fields = {"time_s", "x"};
  EXPECT_EQ(npy_preamble(fields, 0).size(), npy_preamble(fields, std::numeric_limits<std::uint64_t>::max()).size());
}

TEST(NpyFormat, LongHeaderUsesVersionTwo) {
  std::vector<std::string> fields;
  for (int i = 0; i < 3000; ++i) fields.push_back("a_rather_long_channel_name_" + std::to_string(i));
  const std::string p = npy_preamble(fields, 7);
  EXPECT_EQ(p[6], '\x02');
  std::uint32_t len = 0;
  for (int i = 0; i < 4; ++i) len |= static_cast<std::uint32_t>(static_cast<unsigned char>(p[8 + i])) << (8 * i);
  EXPECT_GT(len, 65535u);
  EXPECT_EQ(len + 12, p.size());
  EXPECT_EQ(p.size() % 64, 0u);

  const fs::path f = temp("v2.npy");
  write_all(f, p + std::string(7 * fields.size() * 8, '\0'));
  const NpyTable t = read_npy_preamble(f);
  EXPECT_EQ(t.fields, fields);
  EXPECT_EQ(t.rows, 7u);
  EXPECT_EQ(t.data_offset, p.size());
  fs::remove(f);
}

TEST(NpyFormat, SinkRoundTripIsBitExact) {
  const fs::path f = temp("round.npy");
  {
    NpySink sink(f);
    write_table(sink);
  }
  ASSERT_TRUE(is_npy_file(f));
  const NpyTable t = read_npy_preamble(f);
  EXPECT_EQ(t.fields, (std::vector<std::string>{"time_s", "a", "b"}));
  EXPECT_EQ(t.rows, 32u);
  const TimeSeries a = read_timeseries(f, "a"), b = read_timeseries(f, "b");
  ASSERT_EQ(a.values.size(), 32u);
  EXPECT_NEAR(a.sample_rate, 1000.0, 1e-9);
  for (int k = 0; k < 32; ++k) {
    EXPECT_EQ(bits(a.time[k]), bits(k / 1000.0));
    EXPECT_EQ(bits(a.values[k]), bits(kAwkward[k % kAwkward.size()])) << k;
    EXPECT_EQ(bits(b.values[k]), bits(-kAwkward[(k + 2) % kAwkward.size()] / (k + 1))) << k;
  }
  fs::remove(f);
}

TEST(NpyFormat, CsvAndNpyOfTheSameTableAgreeExactly) {
  const fs::path fc = temp("table.csv"), fn = temp("table.npy");
  {
    CsvSink c(fc);
    write_table(c);
    NpySink n(fn);
    write_table(n);
  }
  EXPECT_FALSE(is_npy_file(fc));
  for (const char* ch : {"a", "b"}) {
    const TimeSeries c = read_timeseries(fc, ch), n = read_timeseries(fn, ch);
    ASSERT_EQ(c.values.size(), n.values.size());
    for (std::size_t i = 0; i < c.values.size(); ++i) EXPECT_EQ(bits(c.values[i]), bits(n.values[i]));
  }
  fs::remove(fc);
  fs::remove(fn);
}

// The channels of either file, from its header, in order; a header without time_s is refused.
TEST(TimeseriesChannels, BothFormatsListTheirChannels) {
  const fs::path fc = temp("channels.csv"), fn = temp("channels.npy"), bad = temp("channels_bad.csv");
  {
    CsvSink c(fc);
    write_table(c);
    NpySink n(fn);
    write_table(n);
  }
  EXPECT_EQ(timeseries_channels(fc), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(timeseries_channels(fn), (std::vector<std::string>{"a", "b"}));
  write_all(bad, "t,a\n0,1\n");
  EXPECT_THROW(timeseries_channels(bad), InputError);
  fs::remove(fc);
  fs::remove(fn);
  fs::remove(bad);
}

// A short simulated run written both ways: every channel equal, bit for bit.
TEST(NpyFormat, SimulatedRunAgreesWithItsCsv) {
  const Simulation sim = make_simulation(test::default_scenario({"duration_s=0.01", "track.runin_m=10"}));
  const fs::path fc = temp("run.csv"), fn = temp("run.npy");
  {
    CsvSink c(fc);
    NpySink n(fn);
    TeeSink both(c, n);
    sim.run(both);
  }
  for (const char* ch : {"axlebox1_az", "bearing1_fz", "wheel8_fn", "carbody_az"}) {
    const TimeSeries c = read_timeseries_csv(fc, ch), n = read_timeseries_npy(fn, ch);
    ASSERT_EQ(c.values.size(), 100u) << ch;
    ASSERT_EQ(n.values.size(), 100u) << ch;
    for (std::size_t i = 0; i < c.values.size(); ++i) {
      EXPECT_EQ(bits(c.time[i]), bits(n.time[i]));
      EXPECT_EQ(bits(c.values[i]), bits(n.values[i])) << ch << " sample " << i;
    }
  }
  fs::remove(fc);
  fs::remove(fn);
}

TEST(NpyFormatBadInput, DamagedFilesAreRefusedWithTheReason) {
  const fs::path good = temp("good.npy");
  {
    NpySink sink(good);
    write_table(sink);
  }
  const std::string bytes = read_all(good);
  const std::size_t data = npy_preamble({"time_s", "a", "b"}, 32).size();
  auto expect_refused = [&](const std::string& name, const std::string& content, const std::string& what,
                            const std::string& channel = "a") {
    const fs::path f = temp(name);
    write_all(f, content);
    try {
      read_timeseries_npy(f, channel);
      ADD_FAILURE() << name << ": accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), f) << name;
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << name << ": " << e.what();
    }
    fs::remove(f);
  };
  expect_refused("truncated.npy", bytes.substr(0, bytes.size() - 8), "expected 32 rows of 3 float64");
  expect_refused("short_header.npy", bytes.substr(0, 40), "truncated in its header");
  expect_refused("magic.npy", "NUMPY" + bytes, "does not start with");
  std::string f4 = bytes;
  f4.replace(f4.find("'<f8'"), 5, "'<f4'");
  expect_refused("f4.npy", f4, "expected '<f8'");
  std::string big = bytes;
  big.replace(big.find("'<f8'"), 5, "'>f8'");
  expect_refused("big_endian.npy", big, "type '>f8'");
  std::string v3 = bytes;
  v3[6] = '\x03';
  expect_refused("v3.npy", v3, "version 3.0");
  std::string v15 = bytes;
  v15[7] = '\x05';
  expect_refused("v15.npy", v15, "version 1.5");
  expect_refused("seven_bytes.npy", bytes.substr(0, 7), "truncated in its preamble");
  std::string twice = bytes;
  twice.replace(twice.find("('b','<f8')"), 11, "('a','<f8')");
  expect_refused("twice.npy", twice, "field 'a' is given twice");
  std::string latin = bytes;
  latin.replace(latin.find("('b','<f8')"), 11, "('\xbd','<f8')");
  expect_refused("latin.npy", latin, "not printable ASCII");
  std::string not_tuple = bytes;
  not_tuple.replace(not_tuple.find("(32,)"), 5, "(32) ");
  expect_refused("not_tuple.npy", not_tuple, "not a tuple");
  std::string plain = npy_preamble({"time_s"}, 32);
  plain.replace(plain.find("[('time_s','<f8')]"), 18, "'<f8'             ");
  expect_refused("plain.npy", plain + std::string(32 * 8, '\0'), "structured array");
  std::string two_d = bytes;
  two_d.replace(two_d.find("(32,)"), 5, "(8,4)");
  expect_refused("two_d.npy", two_d, "more than one dimension");
  expect_refused("channel.npy", bytes, "no such channel", "nope");
  // A non-uniform time column names its row.
  std::string jump = bytes;
  const double late = 0.0205;
  std::memcpy(jump.data() + data + 20 * 3 * 8, &late, 8);
  expect_refused("jump.npy", jump, "row 20");
  std::string stuck = bytes;
  for (int r = 0; r < 32; ++r) std::memset(stuck.data() + data + r * 3 * 8, 0, 8);
  expect_refused("stuck.npy", stuck, "does not increase");

  // The header's dict: a key twice, a key missing, an unknown key (each padded back to its length,
  // so that only the dict is wrong).
  const auto with_header = [&](std::string from, std::string to) {
    std::string b = bytes;
    to.resize(from.size(), ' ');
    b.replace(b.find(from), from.size(), to);
    return b;
  };
  expect_refused("key_twice.npy", with_header("'fortran_order':False", "'shape':(32,)"), "'shape' is given twice");
  expect_refused("key_missing.npy", with_header("'fortran_order':False,", ""), "lacks one of");
  expect_refused("key_unknown.npy", with_header("'fortran_order'", "'fortran_orden'"), "unexpected key");
  // Data after the last row, and a header that claims more than 1 MiB (version 2.0's 4-byte length).
  expect_refused("trailing.npy", bytes + std::string(8, '\0'), "expected 32 rows of 3 float64");
  std::string huge = std::string("\x93NUMPY\x02\x00", 8) + std::string("\x00\x00\x20\x00", 4) + "{";
  expect_refused("huge_header.npy", huge, "longer than 1 MiB");

  // Through the format's detection: a damaged .npy is reported as one, not read as a CSV.
  const fs::path damaged = temp("damaged.npy");
  write_all(damaged, with_header("'fortran_order':False,", ""));
  try {
    read_timeseries(damaged, "a");
    ADD_FAILURE() << "a damaged .npy was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(".npy header"), std::string::npos) << e.what();
  }
  fs::remove(damaged);
  fs::remove(good);
}

namespace {

// 32 samples at 1 kHz of "time_s,a", lines joined by `eol`.
std::string csv_series(const std::string& eol, int bad_row = -1) {
  std::string t = "time_s,a" + eol;
  for (int k = 0; k < 32; ++k)
    t += std::to_string((k + (k == bad_row ? 0.5 : 0.0)) / 1000.0) + "," + std::to_string(k % 5) + eol;
  return t;
}

InputError csv_error(const std::string& name, const std::string& content) {
  const fs::path f = temp(name);
  write_all(f, content);
  try {
    read_timeseries(f, "a");
  } catch (const InputError& e) {
    fs::remove(f);
    return e;
  }
  fs::remove(f);
  ADD_FAILURE() << name << ": accepted";
  return InputError({}, -1, "", "none");
}

}  // namespace

TEST(TimeseriesCsv, CrlfAndAByteOrderMarkReadAsLf) {
  const fs::path lf = temp("lf.csv"), crlf = temp("crlf.csv"), bom = temp("bom.csv");
  write_all(lf, csv_series("\n"));
  write_all(crlf, csv_series("\r\n"));
  write_all(bom, "\xef\xbb\xbf" + csv_series("\r\n"));
  const TimeSeries a = read_timeseries(lf, "a"), b = read_timeseries(crlf, "a"), c = read_timeseries(bom, "a");
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.values, c.values);
  EXPECT_EQ(a.sample_rate, b.sample_rate);
  EXPECT_EQ(a.sample_rate, c.sample_rate);
  EXPECT_EQ(a.values.size(), 32u);
  for (const auto& p : {lf, crlf, bom}) fs::remove(p);
}

TEST(TimeseriesCsvBadInput, LineEndsEncodingsAndLines) {
  const InputError cr = csv_error("cr.csv", csv_series("\r"));
  EXPECT_EQ(cr.line(), 1);
  EXPECT_NE(cr.detail().find("CR line ends"), std::string::npos) << cr.what();
  const InputError utf16 = csv_error("utf16.csv", std::string("\xff\xfet\0i\0m\0e\0", 10));
  EXPECT_NE(utf16.detail().find("UTF-16"), std::string::npos) << utf16.what();
  // Row 20 is off the grid: line 22 (the header is line 1), or 24 with two blank lines before it.
  const InputError jump = csv_error("jump.csv", csv_series("\n", 20));
  EXPECT_EQ(jump.line(), 22) << jump.what();
  std::string blanks = csv_series("\n", 20);
  blanks.insert(blanks.find('\n') + 1, "\n\n");
  const InputError later = csv_error("blanks.csv", blanks);
  EXPECT_EQ(later.line(), 24) << later.what();
  EXPECT_EQ(later.key(), "time_s");
  // Time that goes back is named where it first does.
  std::string reversed = "time_s,a\n";
  for (int k = 31; k >= 0; --k) reversed += std::to_string(k / 1000.0) + ",0\n";
  const InputError down = csv_error("down.csv", reversed);
  EXPECT_EQ(down.line(), 3) << down.what();
  EXPECT_NE(down.detail().find("does not increase"), std::string::npos) << down.what();
  // A channel whose name two columns have is ambiguous.
  std::string twice = "time_s,a,a\n";
  for (int k = 0; k < 32; ++k) twice += std::to_string(k / 1000.0) + ",1,2\n";
  const InputError dup = csv_error("twice.csv", twice);
  EXPECT_EQ(dup.line(), 1);
  EXPECT_NE(dup.detail().find("columns 2 and 3"), std::string::npos) << dup.what();
  // A control byte in a field is quoted escaped.
  std::string nul = csv_series("\n");
  nul.insert(nul.find("\n", 20), std::string("\0x", 2));
  const InputError z = csv_error("nul.csv", nul);
  EXPECT_NE(z.detail().find("\\x00"), std::string::npos) << z.what();
}

TEST(NpyFormatBadInput, DamagedMagicIsADamagedNpyNotACsv) {
  std::string bytes = npy_preamble({"time_s", "a"}, 32) + std::string(32 * 16, '\0');
  bytes[5] = 'Z';  // "\x93NUMPZ": named .npy, or starting with 0x93, it is read as a .npy
  for (const char* name : {"magic.npy", "magic.csv"}) {
    const InputError e = csv_error(name, bytes);
    EXPECT_NE(e.detail().find("damaged"), std::string::npos) << name << ": " << e.what();
  }
  const InputError renamed = csv_error("text.npy", csv_series("\n"));
  EXPECT_NE(renamed.detail().find("not a .npy file"), std::string::npos) << renamed.what();
}
