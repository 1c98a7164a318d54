#include "hstdyn/io/sinks.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <system_error>

#include "hstdyn/io/npy.hpp"

namespace hstdyn {

void append_number(std::string& out, double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

CsvSink::CsvSink(const std::filesystem::path& file) : file_(file) {
  f_ = std::fopen(file.c_str(), "wb");
  if (!f_) throw std::runtime_error("cannot write " + file.string());
  buf_.reserve(1 << 20);
}

CsvSink::~CsvSink() {
  if (f_) std::fclose(f_);
}

void CsvSink::flush() {
  if (!buf_.empty() && std::fwrite(buf_.data(), 1, buf_.size(), f_) != buf_.size())
    throw std::runtime_error("write failed: " + file_.string());
  buf_.clear();
}

void CsvSink::begin(const std::vector<Channel>& channels) {
  buf_ += "time_s";
  for (const auto& c : channels) buf_.append(",").append(c.name);
  buf_ += '\n';
}

void CsvSink::sample(double t, std::span<const double> values) {
  // Room for the whole row first, then the numbers straight into it: a shortest double takes at
  // most 24 characters, plus its separator.
  const std::size_t used = buf_.size();
  buf_.resize(used + 25 * (values.size() + 1));
  char* p = buf_.data() + used;
  char* const end = buf_.data() + buf_.size();
  p = std::to_chars(p, end, t).ptr;
  for (double v : values) {
    *p++ = ',';
    p = std::to_chars(p, end, v).ptr;
  }
  *p++ = '\n';
  buf_.resize(static_cast<std::size_t>(p - buf_.data()));
  if (buf_.size() > (1u << 20) - 4096) flush();
}

void CsvSink::end() {
  flush();
  if (std::fclose(f_) != 0) {
    f_ = nullptr;
    throw std::runtime_error("write failed: " + file_.string());
  }
  f_ = nullptr;
}

NpySink::NpySink(const std::filesystem::path& file) : file_(file) {
  f_ = std::fopen(file.c_str(), "wb");
  if (!f_) throw std::runtime_error("cannot write " + file.string());
  buf_.reserve(1 << 17);
}

NpySink::~NpySink() {
  if (f_) std::fclose(f_);
}

void NpySink::flush() {
  if (!buf_.empty() && std::fwrite(buf_.data(), sizeof(double), buf_.size(), f_) != buf_.size())
    throw std::runtime_error("write failed: " + file_.string());
  buf_.clear();
}

void NpySink::begin(const std::vector<Channel>& channels) {
  fields_ = {"time_s"};
  for (const auto& c : channels) fields_.push_back(c.name);
  // The row count is not known yet: a placeholder preamble of the final length, rewritten at end().
  const std::string pre = npy_preamble(fields_, 0);
  preamble_size_ = pre.size();
  if (std::fwrite(pre.data(), 1, pre.size(), f_) != pre.size())
    throw std::runtime_error("write failed: " + file_.string());
  rows_ = 0;
}

void NpySink::sample(double t, std::span<const double> values) {
  buf_.push_back(t);
  buf_.insert(buf_.end(), values.begin(), values.end());
  ++rows_;
  if (buf_.size() >= (1u << 17) - 256) flush();
}

void NpySink::end() {
  flush();
  const std::string pre = npy_preamble(fields_, rows_);
  const bool ok = pre.size() == preamble_size_ && std::fseek(f_, 0, SEEK_SET) == 0 &&
                  std::fwrite(pre.data(), 1, pre.size(), f_) == pre.size();
  const bool closed = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!ok || !closed) throw std::runtime_error("write failed: " + file_.string());
}

void StatsSink::begin(const std::vector<Channel>& channels) {
  channels_ = channels;
  const auto n = channels.size();
  min_.assign(n, std::numeric_limits<double>::infinity());
  max_.assign(n, -std::numeric_limits<double>::infinity());
  sum_.assign(n, 0.0);
  sum2_.assign(n, 0.0);
  n_ = 0;
}

void StatsSink::sample(double, std::span<const double> v) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    min_[i] = std::min(min_[i], v[i]);
    max_[i] = std::max(max_[i], v[i]);
    sum_[i] += v[i];
    sum2_[i] += v[i] * v[i];
  }
  ++n_;
}

std::vector<ChannelStats> StatsSink::stats() const {
  std::vector<ChannelStats> out;
  const double n = static_cast<double>(std::max(n_, 1L));
  for (std::size_t i = 0; i < channels_.size(); ++i)
    out.push_back({channels_[i].name, channels_[i].unit, min_[i], max_[i], sum_[i] / n,
                   std::sqrt(sum2_[i] / n)});
  return out;
}

}  // namespace hstdyn
