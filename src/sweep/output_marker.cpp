#include "hstdyn/sweep/output_marker.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <string_view>

#include "hstdyn/sweep/durable_write.hpp"
#include "hstdyn/sweep/safe_remove.hpp"

namespace fs = std::filesystem;

namespace hstdyn::sweep {

namespace {

constexpr const char* kHeader = "hstdyn-output 1";

// The marker, or the new one a killed process was writing.
bool is_marker(const fs::path& dir, const fs::path& p) {
  return p == dir / kMarkerName || p == dir / kMarkerPartial;
}

const MarkerEntry* find(const Marker& m, const std::string& rel) {
  for (const MarkerEntry& e : m.entries)
    if (e.path == rel) return &e;
  return nullptr;
}

// The hidden name a listed file is written under before its rename (sweep_dir.hpp).
fs::path partial_name(const std::string& rel) {
  const fs::path p(rel);
  return p.parent_path() / ("." + p.filename().string() + ".hstdyn-partial");
}

bool partial_of_listed(const Marker& m, const std::string& rel) {
  for (const MarkerEntry& e : m.entries)
    if (!e.outputs && partial_name(e.path) == fs::path(rel)) return true;
  return false;
}

bool is_hidden_name(const std::string& name, std::string_view suffix) {
  return name.size() > suffix.size() + 1 && name[0] == '.' &&
         name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A staging directory a run killed between its creation and its marker's rename left: hidden, named
// as hstdyn stages, and holding nothing but, perhaps, the marker it was writing. Nothing in it is
// anyone else's, and the run that stages there next clears it (OutputDir::begin).
bool unmarked_staging(const fs::directory_entry& e) {
  if (!fs::is_directory(e.symlink_status()) || !is_hidden_name(e.path().filename().string(), ".hstdyn-partial"))
    return false;
  std::error_code ec;
  for (const auto& x : fs::directory_iterator(e.path(), ec))
    if (x.path().filename() != kMarkerPartial || !fs::is_regular_file(x.symlink_status())) return false;
  return !ec;
}

}  // namespace

std::vector<std::string> unlisted_outputs(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const auto st = e.symlink_status();
    if (fs::is_regular_file(st) && is_hidden_name(name, ".hstdyn-lock") && fs::file_size(e.path(), ec) == 0)
      continue;  // a lock a killed run left: hstdyn's, and empty
    if (unmarked_staging(e)) continue;
    if (!fs::is_directory(st)) {
      out.push_back(name + (fs::is_symlink(st) ? kLinkNote : " (hstdyn did not write it)"));
      continue;
    }
    const std::optional<Marker> inner = read_marker(e.path());
    if (!inner) {
      out.push_back(name + "/ (no " + std::string(kMarkerName) + " marker)");
      continue;
    }
    // A staging directory's marker plans its files without sizes: it may hold any of them.
    for (const std::string& x : unlisted_entries(e.path(), *inner)) out.push_back(name + "/" + x);
  }
  if (ec) out.push_back("(cannot list '" + dir.string() + "': " + ec.message() + ")");
  return out;
}

std::string first_entries(const std::vector<std::string>& entries) {
  std::string s;
  const std::size_t shown = std::min<std::size_t>(entries.size(), 8);
  for (std::size_t i = 0; i < shown; ++i) s += (i ? ", " : "") + entries[i];
  if (entries.size() > shown) s += " and " + std::to_string(entries.size() - shown) + " more";
  return s;
}

void write_marker(const fs::path& dir, const Marker& m) {
  std::string text = std::string(kHeader) + "\ncommand " + m.command + "\n";
  for (const MarkerEntry& e : m.entries)
    text += (e.outputs ? std::string("d") : e.bytes ? std::to_string(*e.bytes) : std::string("-")) + " " + e.path + "\n";
  // Replaced by a rename, so that a directory is never left with half a marker.
  const fs::path tmp = dir / kMarkerPartial;
  try {
    write_synced(tmp, text);
  } catch (...) {
    remove_file_at(tmp);  // a full disk leaves no half marker
    throw;
  }
  fs::rename(tmp, dir / kMarkerName);
}

std::vector<MarkerEntry> list_files(const fs::path& dir) {
  std::vector<MarkerEntry> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file() || e.is_symlink() || is_marker(dir, e.path())) continue;
    out.push_back({e.path().lexically_relative(dir).string(), e.file_size()});
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.path < b.path; });
  return out;
}

namespace {

constexpr std::uintmax_t kMarkerLimit = 1u << 20;  // a marker lists a few files: anything larger is not one

std::optional<Marker> parse_marker(const std::string& text, bool* damaged) {
  const auto bad = [damaged]() -> std::optional<Marker> {
    if (damaged) *damaged = true;
    return std::nullopt;
  };
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kHeader) return bad();
  if (!std::getline(in, line) || line.rfind("command ", 0) != 0) return bad();
  Marker m;
  m.command = line.substr(8);
  while (std::getline(in, line)) {
    const auto sp = line.find(' ');
    if (sp == std::string::npos || sp + 1 == line.size()) return bad();
    MarkerEntry e;
    e.path = line.substr(sp + 1);
    const fs::path rel(e.path);
    if (rel.is_absolute() || std::any_of(rel.begin(), rel.end(), [](const fs::path& c) {
          return c == ".." || c == "." || c.empty();
        }))
      return bad();
    if (line.compare(0, sp, "d") == 0) {
      e.outputs = true;
    } else if (line.compare(0, sp, "-") != 0) {
      std::uintmax_t n = 0;
      const auto r = std::from_chars(line.data(), line.data() + sp, n);
      if (r.ec != std::errc() || r.ptr != line.data() + sp) return bad();
      e.bytes = n;
    }
    m.entries.push_back(std::move(e));
  }
  return m;
}

// The marker of the directory `d`, read through its descriptor; none if it has none or a damaged one.
std::optional<Marker> marker_in(const SafeDir& d) {
  const std::optional<std::string> text = d.read(kMarkerName, kMarkerLimit);
  return text ? parse_marker(*text, nullptr) : std::nullopt;
}

// A staging directory of a killed run that never got its marker (unmarked_staging), seen through `d`.
bool unmarked_staging_at(const SafeDir& d) {
  for (const std::string& n : d.names()) {
    const std::optional<struct stat> st = d.stat(n);
    if (n != kMarkerPartial || !st || !S_ISREG(st->st_mode)) return false;
  }
  return true;
}

void clear_outputs(const SafeDir& parent, const std::string& name);

// remove_listed of the directory `name` in `parent`: every step relative to a descriptor.
bool clear_listed(const SafeDir& parent, const std::string& name, const Marker& m) {
  const std::optional<SafeDir> d = parent.open_sub(name);
  if (!d) return false;  // a link, a file, or gone: nothing in it is removed
  std::set<fs::path> parents;
  for (const MarkerEntry& e : m.entries) {
    const fs::path rel(e.path);
    // A listed file under a link is not removed: the link's directory is not this one.
    const std::optional<SafeDir> holder = d->open_sub(rel.parent_path());
    if (!holder) continue;
    const std::string leaf = rel.filename().string();
    if (e.outputs) {
      clear_outputs(*holder, leaf);
    } else {
      holder->remove_file(partial_name(leaf).string());
      if (!holder->remove_file(leaf, e.bytes)) continue;
    }
    for (fs::path q = rel.parent_path(); !q.empty(); q = q.parent_path()) parents.insert(q);
  }
  // Deepest first: each is removed only when empty.
  for (auto it = parents.rbegin(); it != parents.rend(); ++it)
    if (const std::optional<SafeDir> up = d->open_sub(it->parent_path())) up->remove_dir(it->filename().string());
  d->remove_file(kMarkerName);
  d->remove_file(kMarkerPartial);
  return parent.remove_dir(name);
}

// remove_outputs of the directory `name` in `parent`.
void clear_outputs(const SafeDir& parent, const std::string& name) {
  const std::optional<SafeDir> d = parent.open_sub(name);
  if (!d) return;
  for (const std::string& n : d->names()) {
    const std::optional<struct stat> st = d->stat(n);
    if (!st) continue;
    if (S_ISREG(st->st_mode) && is_hidden_name(n, ".hstdyn-lock")) {
      d->remove_file(n, 0);  // a lock a killed run left: hstdyn's, and empty
    } else if (S_ISDIR(st->st_mode)) {
      const std::optional<SafeDir> child = d->open_sub(n);
      if (!child) continue;
      if (const std::optional<Marker> inner = marker_in(*child))
        clear_listed(*d, n, *inner);
      else if (is_hidden_name(n, ".hstdyn-partial") && unmarked_staging_at(*child))
        clear_listed(*d, n, Marker{});
    }
  }
  parent.remove_dir(name);
}

}  // namespace

std::optional<Marker> read_marker(const fs::path& dir, bool* damaged) {
  if (damaged) *damaged = false;
  const fs::path file = dir / kMarkerName;
  std::error_code ec;
  const auto st = fs::symlink_status(file, ec);
  if (!fs::exists(st)) return std::nullopt;
  if (!fs::is_regular_file(st) || fs::file_size(file, ec) > kMarkerLimit || ec) {
    if (damaged) *damaged = true;
    return std::nullopt;
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return parse_marker(text.str(), damaged);
}

std::vector<std::string> unlisted_entries(const fs::path& dir, const Marker& m) {
  std::set<std::string> dirs_needed;
  for (const MarkerEntry& e : m.entries)
    for (fs::path p = fs::path(e.path).parent_path(); !p.empty(); p = p.parent_path())
      dirs_needed.insert(p.string());
  std::vector<std::string> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    const fs::path& p = it->path();
    if (is_marker(dir, p)) continue;
    const std::string rel = p.lexically_relative(dir).string();
    const auto st = it->symlink_status();
    if (fs::is_directory(st)) {
      const MarkerEntry* e = find(m, rel);
      if (e != nullptr && e->outputs) {
        for (const std::string& x : unlisted_outputs(p)) out.push_back(rel + "/" + x);
        it.disable_recursion_pending();
      } else if (!dirs_needed.count(rel)) {
        out.push_back(rel + "/ (a directory hstdyn did not write)");
        it.disable_recursion_pending();
      }
      continue;
    }
    if (fs::is_regular_file(st) && partial_of_listed(m, rel)) continue;  // a killed write of a listed file
    const MarkerEntry* e = find(m, rel);
    if (e == nullptr || !fs::is_regular_file(st)) {
      out.push_back(rel + (fs::is_regular_file(st) ? "" : fs::is_symlink(st) ? kLinkNote : " (not a regular file)"));
      continue;
    }
    if (e->bytes && fs::file_size(p, ec) != *e->bytes)
      out.push_back(rel + " (changed since hstdyn wrote it: " + std::to_string(fs::file_size(p, ec)) +
                    " bytes, not " + std::to_string(*e->bytes) + ")");
  }
  if (ec) out.push_back("(cannot list '" + dir.string() + "': " + ec.message() + ")");
  return out;
}

std::optional<std::string> clear_staging(const fs::path& dir, const Marker& planned) {
  std::error_code ec;
  const auto st = fs::symlink_status(dir, ec);
  if (!fs::exists(st)) return std::nullopt;
  if (!fs::is_directory(st))
    return std::string("is not a directory hstdyn made") + (fs::is_symlink(st) ? kLinkNote : " (not a directory)");
  const Marker m = read_marker(dir).value_or(planned);
  // Checked whole before anything goes: what is refused is left exactly as it was.
  const std::vector<std::string> foreign = unlisted_entries(dir, m);
  if (!foreign.empty()) return "holds what hstdyn did not write there (" + first_entries(foreign) + ")";
  const std::vector<std::string> left = remove_listed(dir, m);
  if (left.empty()) return std::nullopt;
  return "could not be cleared: it still holds " + first_entries(left);
}

std::vector<std::string> remove_listed(const fs::path& dir, const Marker& m) {
  const std::optional<SafeDir> parent = SafeDir::open(dir.parent_path());
  if (!parent) return {"(its directory '" + dir.parent_path().string() + "' cannot be reached without a symbolic link)"};
  const std::string name = dir.filename().string();
  const std::optional<struct stat> st = parent->stat(name);
  if (!st) return {};
  if (!S_ISDIR(st->st_mode)) return {"(it is not a directory" + entry_note(*st) + ")"};
  if (clear_listed(*parent, name, m)) return {};
  const int e = errno;
  const std::optional<SafeDir> d = parent->open_sub(name);
  std::vector<std::string> left = d ? d->remaining() : std::vector<std::string>{};
  if (left.empty()) left.push_back("(it cannot be removed: " + std::string(std::strerror(e)) + ")");
  return left;
}

}  // namespace hstdyn::sweep
