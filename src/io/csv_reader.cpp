#include "io/csv_reader.hpp"

#include <charconv>
#include <cmath>

#include "hstdyn/core/input_error.hpp"
#include "core/utf8.hpp"

namespace hstdyn::io_detail {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// A field quoted in a message: escaped, so that control bytes cannot garble it, and cut short.
std::string quoted_field(std::string_view f) { return "'" + shown(f) + "'"; }

}  // namespace

CsvReader::CsvReader(InputFile& in, bool comments) : in_(in), comments_(comments) {
  if (!next_line()) return;
  header_line_ = line_;
  for (std::size_t a = 0;;) {
    const std::size_t b = line_text_.find(',', a);
    header_.emplace_back(trim(line_text_.substr(a, b == std::string_view::npos ? std::string_view::npos : b - a)));
    if (b == std::string_view::npos) break;
    a = b + 1;
  }
}

bool CsvReader::next_line() {
  while (in_.read_line(text_)) {
    line_ = in_.line_number();
    if (line_ == 1) {
      // A UTF-8 byte order mark, as spreadsheets write, is not part of the first name; UTF-16 text
      // is not read.
      if (text_.starts_with("\xef\xbb\xbf")) text_.erase(0, 3);
      if (text_.starts_with("\xff\xfe") || text_.starts_with("\xfe\xff"))
        throw InputError(in_.path(), line_, "", "the file is UTF-16 text (it starts with a UTF-16 byte order mark); "
                                                "expected a CSV file in ASCII or UTF-8");
    }
    line_text_ = trim(text_);
    if (line_text_.find('\r') != std::string_view::npos)
      throw InputError(in_.path(), line_, "",
                       "a carriage return inside a line: the file has CR line ends (or a stray CR); expected LF "
                       "or CRLF line ends");
    if (!line_text_.empty() && !(comments_ && line_text_.front() == '#')) return true;
  }
  return false;
}

bool CsvReader::next(std::vector<double>& row, std::size_t n, bool exact) {
  if (!next_line()) return false;
  const auto fail = [&](const std::string& key, const std::string& what) {
    throw InputError(in_.path(), line_, key, what);
  };
  const std::size_t width = header_.size();
  row.resize(n);
  std::size_t col = 0, start = 0;
  while (true) {
    const std::size_t comma = line_text_.find(',', start);
    if (col >= width) fail("", "expected " + std::to_string(width) + " columns, found more");
    if (col < n) {
      const std::string_view field =
          trim(line_text_.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
      double v = 0;
      const auto r = std::from_chars(field.data(), field.data() + field.size(), v);
      if (r.ec == std::errc::result_out_of_range)
        fail(hstdyn::text::escape_bytes(header_[col]), "column " + std::to_string(col + 1) + ": " + quoted_field(field) +
                                             " is out of the range of a double");
      if (field.empty() || r.ec != std::errc() || r.ptr != field.data() + field.size())
        fail(hstdyn::text::escape_bytes(header_[col]),
             "column " + std::to_string(col + 1) + ": " + quoted_field(field) + " is not a number");
      if (!std::isfinite(v)) fail(hstdyn::text::escape_bytes(header_[col]), "column " + std::to_string(col + 1) + " is not finite");
      row[col] = v;
    }
    ++col;
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (col < n || (exact && col != width))
    fail("", "expected " + std::to_string(exact ? width : n) + (exact ? "" : " or more") + " columns, found " +
                 std::to_string(col));
  return true;
}

}  // namespace hstdyn::io_detail
