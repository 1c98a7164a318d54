#include "hstdyn/sweep/output_path.hpp"

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <set>

#include <pwd.h>
#include <unistd.h>

#include "hstdyn/core/input_error.hpp"

namespace fs = std::filesystem;

namespace hstdyn::sweep {

namespace {

// The longest suffix hstdyn adds to a target's name for the files it keeps beside it.
constexpr std::size_t kBesideSuffix = std::string_view(".hstdyn-partial").size() + 1;

// True when `p` is `dir` or lies below it; both absolute and normal.
bool same_or_below(const fs::path& dir, const fs::path& p) {
  const std::string& d = dir.native();
  const std::string& s = p.native();
  if (s.size() < d.size() || s.compare(0, d.size(), d) != 0) return false;
  return s.size() == d.size() || d.back() == '/' || s[d.size()] == '/';
}

fs::path strip_trailing_separators(fs::path p) {
  std::string s = p.native();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

// $HOME and the home directory of every user the system knows, resolved.
std::set<fs::path> home_directories() {
  std::set<std::string> raw;
  if (const char* h = std::getenv("HOME"); h != nullptr && *h != '\0') raw.insert(h);
  ::setpwent();
  while (const passwd* pw = ::getpwent())
    if (pw->pw_dir != nullptr && *pw->pw_dir != '\0') raw.insert(pw->pw_dir);
  ::endpwent();
  std::set<fs::path> homes;
  for (const std::string& h : raw) {
    std::error_code ec;
    fs::path p = fs::weakly_canonical(fs::absolute(h, ec), ec);
    if (!ec && p != "/") homes.insert(strip_trailing_separators(p));
  }
  return homes;
}

}  // namespace

fs::path OutputPath::beside(std::string_view what) const {
  return parent / ("." + name + ".hstdyn-" + std::string(what));
}

OutputPath resolve_output_path(const std::string& raw, OutputKind kind, const std::string& option) {
  const auto refuse = [&](const std::string& what) {
    return InputError({}, 0, option, "'" + shown(raw, kShownPathChars) + "' " + what);
  };
  if (raw.empty()) throw InputError({}, 0, option, "is empty: expected a path");
  if (raw.size() >= PATH_MAX) throw refuse("is longer than the system allows (" + std::to_string(PATH_MAX) + " bytes)");

  std::error_code ec;
  const fs::path absolute = fs::absolute(raw, ec);
  if (ec) throw refuse("cannot be made absolute: " + ec.message());
  // A name too long for any directory fails resolution with the system's bare "File name too long":
  // said here with the limit instead.
  for (const fs::path& part : absolute)
    if (part.native().size() > NAME_MAX)
      throw refuse("has a name of " + std::to_string(part.native().size()) + " bytes ('" +
                   part.native().substr(0, 20) + "...'); at most " + std::to_string(NAME_MAX) + " are allowed");
  fs::path target = fs::weakly_canonical(strip_trailing_separators(absolute), ec);
  if (ec) throw refuse("cannot be resolved: " + ec.message());
  target = strip_trailing_separators(target.lexically_normal());

  if (target == "/") throw refuse("is the root directory");
  const fs::path cwd = fs::current_path(ec);
  if (!ec && same_or_below(target, cwd))
    throw refuse(target == cwd ? "is the working directory: hstdyn never writes its outputs over it"
                               : "is an ancestor of the working directory ('" + target.string() +
                                     "'): hstdyn never writes its outputs over it");
  for (const fs::path& home : home_directories())
    if (same_or_below(target, home))
      throw refuse(target == home ? "is a home directory ('" + home.string() + "')"
                                  : "contains the home directory '" + home.string() + "'");

  OutputPath out{option, target, target.parent_path(), target.filename().string()};
  long name_max = ::pathconf(out.parent.c_str(), _PC_NAME_MAX);
  if (name_max <= 0) name_max = NAME_MAX;
  if (out.name.size() + kBesideSuffix > static_cast<std::size_t>(name_max))
    throw refuse("has a name of " + std::to_string(out.name.size()) + " bytes; at most " +
                 std::to_string(name_max - static_cast<long>(kBesideSuffix)) + " are allowed here");
  if (target.native().size() + kBesideSuffix >= PATH_MAX)
    throw refuse("is longer than the system allows once resolved (" + std::to_string(PATH_MAX) + " bytes)");

  const fs::file_status parent = fs::status(out.parent, ec);
  if (!fs::exists(parent)) throw refuse("cannot be written: the directory '" + out.parent.string() + "' does not exist; create it first");
  if (!fs::is_directory(parent)) throw refuse("cannot be written: '" + out.parent.string() + "' is not a directory");
  if (::access(out.parent.c_str(), W_OK | X_OK) != 0)
    throw refuse("cannot be written: no write access to '" + out.parent.string() + "' (" + std::strerror(errno) + ")");

  const fs::file_status link = fs::symlink_status(target, ec);
  if (fs::is_symlink(link)) throw refuse("is a symbolic link to a missing target");
  const fs::file_status st = fs::status(target, ec);
  if (fs::exists(st)) {
    if (kind == OutputKind::directory && !fs::is_directory(st))
      throw refuse("exists and is not a directory");
    if (kind == OutputKind::file && fs::is_directory(st)) throw refuse("is a directory; expected a file name");
    if (kind == OutputKind::file && !fs::is_regular_file(st)) throw refuse("exists and is not a regular file");
  }
  return out;
}

}  // namespace hstdyn::sweep
