#include "yaml_tree.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <optional>
#include <sstream>
#include <system_error>

#include "hstdyn/core/input_error.hpp"
#include "io/input_file.hpp"
#include "core/utf8.hpp"

namespace hstdyn::io_detail {

const YamlNode* YamlNode::find(std::string_view key) const {
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (keys[i].value == key) return &items[i];
  return nullptr;
}

YamlNode scalar_at(const YamlNode& at, const std::string& text) {
  YamlNode n;
  n.kind = YamlNode::Kind::scalar;
  n.value = text;
  n.line = at.line;
  n.origin = at.origin;
  return n;
}

YamlNode* YamlNode::find(std::string_view key) {
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (keys[i].value == key) return &items[i];
  return nullptr;
}

namespace {

class TreeBuilder : public YAML::EventHandler {
 public:
  explicit TreeBuilder(std::shared_ptr<const std::filesystem::path> origin)
      : origin_(std::move(origin)), command_line_(origin_->empty()) {}

  std::optional<YamlNode>& root() { return root_; }

  /// Dotted key of the node being read, for messages.
  std::string current_key() const {
    std::string key;
    for (const Frame& f : stack_) {
      if (f.node.kind != YamlNode::Kind::map || f.node.keys.size() == f.node.items.size()) continue;
      if (!key.empty()) key += '.';
      key += f.node.keys.back().value;
    }
    return key;
  }

  [[noreturn]] void fail(int line0, const std::string& what, std::string key) const {
    throw InputError(*origin_, line_of(line0), std::move(key), what);
  }
  [[noreturn]] void fail(int line0, const std::string& what) const { fail(line0, what, current_key()); }

  int line_of(int line0) const { return command_line_ || line0 < 0 ? 0 : line0 + 1; }

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) fail(mark.line, "more than one YAML document; a file holds exactly one", "");
  }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    check_anchor(mark, anchor);
    add(make(YamlNode::Kind::null, mark));
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { refuse_anchor(mark); }
  void OnAnchor(const YAML::Mark& mark, const std::string&) override { refuse_anchor(mark); }

  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    check_anchor(mark, anchor);
    check_tag(mark, tag);
    // The text was UTF-8; what yaml-cpp made of it must be too, as every output that quotes it is.
    if (hstdyn::text::first_invalid_utf8(value) != std::string::npos)
      fail(mark.line, "a scalar decodes to bytes that are not UTF-8 (" + shown(value) + ")");
    YamlNode n = make(YamlNode::Kind::scalar, mark);
    n.quoted = tag == "!";
    n.value = value;
    add(std::move(n));
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, tag, anchor, YamlNode::Kind::sequence);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, tag, anchor, YamlNode::Kind::map);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    YamlNode node;
  };

  YamlNode make(YamlNode::Kind kind, const YAML::Mark& mark) const {
    YamlNode n;
    n.kind = kind;
    n.line = line_of(mark.line);
    n.origin = origin_;
    return n;
  }

  [[noreturn]] void refuse_anchor(const YAML::Mark& mark) const {
    fail(mark.line, "anchors and aliases are not allowed");
  }
  void check_anchor(const YAML::Mark& mark, YAML::anchor_t anchor) const {
    if (anchor != YAML::NullAnchor) refuse_anchor(mark);
  }
  // "?" marks an untagged plain node and "!" an untagged quoted one; explicit tags could change a
  // value's type behind the schema's back.
  void check_tag(const YAML::Mark& mark, const std::string& tag) const {
    if (!tag.empty() && tag != "?" && tag != "!") fail(mark.line, "tags (" + tag + ") are not allowed");
  }

  void open(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor, YamlNode::Kind kind) {
    check_anchor(mark, anchor);
    check_tag(mark, tag);
    if (stack_.size() >= static_cast<std::size_t>(kMaxDepth))
      fail(mark.line, "nesting deeper than " + std::to_string(kMaxDepth) + " levels");
    stack_.push_back(Frame{make(kind, mark)});
  }

  void close() {
    YamlNode n = std::move(stack_.back().node);
    stack_.pop_back();
    add(std::move(n));
  }

  void add(YamlNode n) {
    if (stack_.empty()) {
      root_ = std::move(n);
      return;
    }
    YamlNode& parent = stack_.back().node;
    if (parent.kind == YamlNode::Kind::sequence) {
      parent.items.push_back(std::move(n));
      return;
    }
    if (parent.keys.size() == parent.items.size()) {  // n is a key
      // Checked once the key is complete, so that a syntax error inside it is reported as such.
      if (n.kind != YamlNode::Kind::scalar)
        throw InputError(*origin_, n.line, current_key(), "a mapping key must be a plain string");
      if (parent.find(n.value) != nullptr) {
        std::string key = current_key();
        key += (key.empty() ? "" : ".") + n.value;
        throw InputError(*origin_, n.line, key, "duplicate key '" + n.value + "'");
      }
      parent.keys.push_back(std::move(n));
      return;
    }
    // An empty value's mark points past the key (often at the next line): report the key's line.
    if (n.kind == YamlNode::Kind::null) n.line = parent.keys.back().line;
    parent.items.push_back(std::move(n));
  }

  std::shared_ptr<const std::filesystem::path> origin_;
  bool command_line_;
  std::vector<Frame> stack_;
  std::optional<YamlNode> root_;
  int documents_ = 0;
};

YamlNode parse(std::istream& in, const std::filesystem::path& file) {
  auto origin = std::make_shared<const std::filesystem::path>(file);
  TreeBuilder builder(origin);
  try {
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(builder)) {
    }
  } catch (const YAML::Exception& e) {
    // yaml-cpp resolves aliases while parsing: an alias to an unknown anchor fails here.
    const bool alias = e.msg == YAML::ErrorMsg::UNKNOWN_ANCHOR;
    throw InputError(file, builder.line_of(e.mark.line), builder.current_key(),
                     alias ? std::string("anchors and aliases are not allowed")
                           : "YAML syntax error: " + e.msg);
  }
  if (!builder.root()) {  // empty stream: an empty mapping
    YamlNode n;
    n.origin = origin;
    n.line = file.empty() ? 0 : 1;
    return n;
  }
  return std::move(*builder.root());
}

}  // namespace

namespace {

// YAML is Unicode: a byte that is not UTF-8 is refused with its line, before yaml-cpp sees it; so is
// a control character other than tab and line ends, which YAML allows only escaped (YAML 1.2,
// 5.1) and which yaml-cpp mishandles (a NUL in a plain scalar came out as a lone byte 0xa0).
void require_utf8(std::string_view text, const std::filesystem::path& file) {
  const std::size_t invalid = hstdyn::text::first_invalid_utf8(text);
  const auto control = std::find_if(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(
                                                     std::min(invalid, text.size())), [](char c) {
    return (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f;
  });
  const std::size_t bad = static_cast<std::size_t>(control - text.begin());
  if (bad >= text.size()) return;
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(bad), '\n');
  const std::string byte = hstdyn::text::escape_bytes(text.substr(bad, 1));
  throw InputError(file, file.empty() ? 0 : static_cast<int>(line), "",
                   bad == invalid ? "not valid UTF-8 (byte " + byte + "); YAML text must be UTF-8"
                                  : "a control character (byte " + byte + "); YAML allows it only "
                                    "escaped in a double-quoted string (\"" + byte + "\")");
}

// yaml-cpp accepts a quoted scalar left open at the end of the text when a line break follows it
// (it reads `"abc` then a newline as the string "abc "), and refuses it without one: the trailing
// line breaks go, so that an unclosed quote is always a syntax error. Only a block scalar that keeps
// its final line breaks (`|+`) could tell; no key takes one.
std::string_view without_final_breaks(std::string_view text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.remove_suffix(1);
  return text;
}

}  // namespace

YamlNode parse_yaml_file(const std::filesystem::path& file) {
  InputFile in(file, kMaxInputBytes, "cannot read the YAML file");
  const std::string text = in.read_all();
  require_utf8(text, file);
  std::istringstream stream{std::string(without_final_breaks(text))};
  return parse(stream, file);
}

YamlNode parse_yaml_text(std::string_view text, const std::filesystem::path& file) {
  if (text.size() > kMaxInputBytes)
    throw InputError(file, 0, "",
                     "input is " + std::to_string(text.size()) + " bytes; at most " +
                         std::to_string(kMaxInputBytes) + " (1 MiB) are accepted");
  require_utf8(text, file);
  std::istringstream in{std::string(without_final_breaks(text))};
  return parse(in, file);
}

}  // namespace hstdyn::io_detail
