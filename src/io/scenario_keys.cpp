#include "io/scenario_keys.hpp"

#include <algorithm>
#include <charconv>
#include <optional>
#include <string>
#include <utility>

#include "hstdyn/analysis/comfort_parameters.hpp"
#include "hstdyn/bearing/fault_parameters.hpp"
#include "hstdyn/bearing/registry.hpp"
#include "hstdyn/contact/wheel_shape.hpp"
#include "hstdyn/io/scenario_io.hpp"
#include "hstdyn/track/layout.hpp"
#include "hstdyn/track/track_parameters.hpp"
#include "hstdyn/track/track_structure.hpp"
#include "hstdyn/util/shortest_number.hpp"
#include "yaml_values.hpp"

namespace hstdyn::io_detail {

namespace {

// The table's accessors take a mutable scenario; the writers only read through them.
Scenario& mut(const Scenario& s) { return const_cast<Scenario&>(s); }

std::string code(std::string_view s) { return "`" + std::string(s) + "`"; }

std::string code_list(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + code(n);
  return out;
}

std::string with_note(std::string allowed, const std::string& note) {
  return note.empty() ? allowed : allowed + "; " + note;
}

// "in [1, 500]" → "[1, 500]"
std::string range_text(const Range& r) {
  std::string t = r.text();
  if (t.rfind("in ", 0) == 0) t.erase(0, 3);
  return t;
}

ScenarioKey real(std::string key, std::string unit, double scale, Range r, std::function<double&(Scenario&)> f,
                 std::string note = {}) {
  ScenarioKey k{std::move(key), std::move(unit), with_note(range_text(r), note), {}, {}, {}};
  k.read = [=](const YamlNode& n, const std::string& name, Scenario& s) { f(s) = to_si(n, name, r, scale); };
  k.write = [=](const Scenario& s) { return fmt_yaml(in_key_unit(f(mut(s)), scale)); };
  return k;
}

ScenarioKey unsigned64(std::string key, std::function<std::uint64_t&(Scenario&)> f, std::string note = {}) {
  ScenarioKey k{std::move(key), "–", with_note("an integer in [0, 2^64)", note), {}, {}, {}};
  k.read = [=](const YamlNode& n, const std::string& name, Scenario& s) { f(s) = to_uint64(n, name); };
  k.write = [=](const Scenario& s) { return std::to_string(f(mut(s))); };
  return k;
}

/// One of a list of names; `get` and `set` map the scenario's field to and from its name.
ScenarioKey choice(std::string key, std::function<std::vector<std::string>()> names,
                   std::function<std::string(const Scenario&)> get, std::function<void(Scenario&, const std::string&)> set,
                   std::string note = {}) {
  ScenarioKey k{std::move(key), "–", with_note(code_list(names()), note), {}, {}, {}};
  k.read = [=](const YamlNode& n, const std::string& name, Scenario& s) {
    const std::vector<std::string> all = names();
    const std::vector<std::string_view> views(all.begin(), all.end());
    set(s, to_choice(n, name, views));
  };
  k.write = std::move(get);
  return k;
}

/// A choice over a fixed list of (value, name) pairs.
template <class T, std::size_t N>
ScenarioKey named(std::string key, const std::pair<T, const char*> (&values)[N], std::function<T&(Scenario&)> f,
                  std::string note = {}) {
  std::vector<std::pair<T, std::string>> v(std::begin(values), std::end(values));
  return choice(
      std::move(key),
      [v] {
        std::vector<std::string> n;
        for (const auto& [value, name] : v) n.push_back(name);
        return n;
      },
      [v, f](const Scenario& s) {
        for (const auto& [value, name] : v)
          if (value == f(mut(s))) return name;
        return std::string("?");
      },
      [v, f](Scenario& s, const std::string& chosen) {
        for (const auto& [value, name] : v)
          if (name == chosen) f(s) = value;
      },
      std::move(note));
}

/// A number, or `none`: `get` gives the value or nullopt, `set` stores one.
ScenarioKey optional_real(std::string key, std::string unit, double scale, Range r,
                          std::function<std::optional<double>(const Scenario&)> get,
                          std::function<void(Scenario&, std::optional<double>)> set, std::string none_means,
                          std::string note = {}) {
  ScenarioKey k{std::move(key), std::move(unit), with_note("`none` (" + none_means + "), or " + range_text(r), note),
                {}, {}, {}};
  k.read = [=](const YamlNode& n, const std::string& name, Scenario& s) {
    if (n.kind == YamlNode::Kind::scalar && !n.quoted && n.value == "none") return set(s, std::nullopt);
    set(s, to_si(n, name, r, scale));
  };
  k.write = [=](const Scenario& s) {
    const std::optional<double> v = get(s);
    return v ? fmt_yaml(in_key_unit(*v, scale)) : std::string("none");
  };
  return k;
}

ScenarioKey path(std::string key, std::function<std::filesystem::path&(Scenario&)> f, std::string shown_default,
                 std::string note) {
  ScenarioKey k{std::move(key), "path", std::move(note), std::move(shown_default), {}, {}};
  k.read = [=](const YamlNode& n, const std::string& name, Scenario& s) { f(s) = resolve_path(to_string(n, name), n); };
  k.write = [=](const Scenario& s) { return quote(f(mut(s)).string()); };
  return k;
}

/// A parameter a component declares (core/parameters.hpp), as the key `prefix` + its key: read by
/// its spec's kind and range through `set`, written from `get`. `components`: those that read it,
/// named before its description (none: the description says it).
ScenarioKey component_key(const std::string& prefix, const ParameterSpec& spec, const std::vector<std::string>& components,
                          std::function<ParameterValue(const Scenario&)> get,
                          std::function<void(Scenario&, ParameterValue)> set) {
  using Kind = ParameterSpec::Kind;
  std::string allowed;
  const Range r{spec.lo, spec.hi, spec.lo_open, spec.hi_open};
  switch (spec.kind) {
    case Kind::real: allowed = range_text(r); break;
    case Kind::integer:
      allowed = "an integer in [" + std::to_string(static_cast<long long>(spec.lo)) + ", " +
                std::to_string(static_cast<long long>(spec.hi)) + "]";
      break;
    case Kind::unsigned64: allowed = "an integer in [0, 2^64)"; break;
    case Kind::boolean: allowed = "`true`, `false`"; break;
    case Kind::choice: allowed = code_list(spec.choices); break;
    case Kind::path: break;
    case Kind::real_list: allowed = "a list of numbers, each in " + range_text(r); break;
  }
  const std::string users = code_list(components);
  const std::string note = users.empty() || spec.description.empty() ? spec.description : users + ": " + spec.description;
  ScenarioKey k{prefix + spec.key, spec.unit, allowed.empty() ? note : with_note(allowed, note), spec.shown_default,
                {}, {}};
  k.read = [=](const YamlNode& n, const std::string& name, Scenario& s) { set(s, to_parameter(n, name, spec)); };
  k.write = [=](const Scenario& s) { return parameter_yaml(get(s), spec); };
  return k;
}

/// A parameter shared by a family of components held as given values (the bearing models'): a key
/// not given writes its default.
ScenarioKey component_key(const std::string& prefix, const SharedParameter& p,
                          std::function<ParameterValues&(Scenario&)> f) {
  const std::string key = p.spec.key;
  const ParameterValue fallback = p.spec.default_value;
  return component_key(
      prefix, p.spec, p.components,
      [=](const Scenario& s) {
        const ParameterValue* given = f(mut(s)).find(key);
        return given ? *given : fallback;
      },
      [=](Scenario& s, ParameterValue v) { f(s).set(key, std::move(v)); });
}

/// The parameters of a component held as its struct (the first defect's FaultSettings), under `prefix`.
template <class P>
void add_struct_keys(std::vector<ScenarioKey>& t, const std::string& prefix, const ParameterTable<P>& table,
                     std::function<P&(Scenario&)> f) {
  for (std::size_t i = 0; i < table.specs().size(); ++i)
    t.push_back(component_key(
        prefix, table.specs()[i], {}, [&table, f, i](const Scenario& s) { return table.get(f(mut(s)), i); },
        [&table, f, i](Scenario& s, ParameterValue v) { table.set(f(s), i, v); }));
}

constexpr std::pair<TimeseriesFormat, const char*> kFormats[] = {{TimeseriesFormat::csv, "csv"},
                                                                 {TimeseriesFormat::npy, "npy"}};

// bearing.per_bearing: a mapping "1".."8" → model name.
ScenarioKey per_bearing() {
  ScenarioKey k{"bearing.per_bearing", "–",
                "a mapping `\"1\"`..`\"8\"` → model name, overriding `bearing.model` for that bearing",
                "`{}`", {}, {}};
  k.read = [](const YamlNode& per, const std::string& name, Scenario& s) {
    static constexpr std::string_view numbers[] = {"1", "2", "3", "4", "5", "6", "7", "8"};
    const std::vector<std::string> registered = bearing_model_names();
    const std::vector<std::string_view> models(registered.begin(), registered.end());
    require_map(per, name);
    check_keys(per, name, numbers);
    for (std::size_t i = 0; i < per.keys.size(); ++i) {
      const auto index = static_cast<std::size_t>(per.keys[i].value[0] - '1');
      s.bearing.per_bearing[index] = to_choice(per.items[i], name + "." + per.keys[i].value, models);
    }
  };
  k.write = [](const Scenario& s) {
    std::string out;
    for (std::size_t i = 0; i < s.bearing.per_bearing.size() && i < 8; ++i)
      if (!s.bearing.per_bearing[i].empty())
        out += (out.empty() ? "" : ", ") + quote(std::to_string(i + 1)) + ": " + s.bearing.per_bearing[i];
    return "{" + out + "}";
  };
  return k;
}

// output.channels: `default`, `all` or a sequence of names.
ScenarioKey channels() {
  ScenarioKey k{"output.channels", "–",
                "`default`, `all`, or a sequence of channel names (checked by the engine; docs/channels.md)", {}, {}, {}};
  k.read = [](const YamlNode& n, const std::string& key, Scenario& s) {
    std::vector<std::string>& out = s.output.channels;
    out.clear();
    if (n.kind == YamlNode::Kind::scalar) {
      const std::string v = to_string(n, key);
      if (v != "default" && v != "all")
        fail(n, key, "expected a sequence of channel names, or 'default' or 'all', got '" + shown(v) + "'");
      out.push_back(v);
    } else if (n.kind == YamlNode::Kind::sequence) {
      out = to_names(n, key, "channel");
    } else {
      fail(n, key, "expected a sequence of channel names, or 'default' or 'all', got " + describe(n));
    }
  };
  k.write = [](const Scenario& s) {
    const auto& ch = s.output.channels;
    if (ch.size() == 1 && (ch[0] == "default" || ch[0] == "all")) return ch[0];
    std::string out;
    for (const std::string& c : ch) out += (out.empty() ? "" : ", ") + quote(c);
    return "[" + out + "]";
  };
  return k;
}

// The wheel–rail contact on real profiles (docs/contact.md); the checks across its keys and the
// built-in profiles' paths are the reader's (scenario_io.cpp, check_contact).
constexpr std::pair<ContactSettings::Wheel, const char*> kWheelProfiles[] = {
    {ContactSettings::Wheel::s1002, "s1002"}, {ContactSettings::Wheel::conical, "conical"},
    {ContactSettings::Wheel::measured, "measured"}};
constexpr std::pair<ContactSettings::Rail, const char*> kRailProfiles[] = {{ContactSettings::Rail::rail_60e1, "60e1"},
                                                                          {ContactSettings::Rail::measured, "measured"}};
constexpr auto creep_law(contact::CreepLaw law) { return std::pair{law, contact::creep_law_name(law)}; }
constexpr std::pair<contact::CreepLaw, const char*> kCreepLaws[] = {
    creep_law(contact::CreepLaw::shen_hedrick_elkins), creep_law(contact::CreepLaw::fastsim),
    creep_law(contact::CreepLaw::polach), creep_law(contact::CreepLaw::linear), creep_law(contact::CreepLaw::none)};
constexpr std::pair<ContactSettings::Points, const char*> kContactPoints[] = {
    {ContactSettings::Points::automatic, "auto"}, {ContactSettings::Points::two, "two"},
    {ContactSettings::Points::multi, "multi"}};
constexpr std::pair<ContactSettings::NormalLaw, const char*> kNormalLaws[] = {
    {ContactSettings::NormalLaw::hertz, "hertz"}, {ContactSettings::NormalLaw::constant, "constant"}};
constexpr std::pair<bool, const char*> kCurveDirections[] = {{true, "left"}, {false, "right"}};
constexpr std::pair<CoordinateLock, const char*> kLocks[] = {{CoordinateLock::none, "none"},
                                                             {CoordinateLock::lateral, "lateral"}};

void add_contact_keys(std::vector<ScenarioKey>& t) {
  using C = ContactSettings;
  const auto field = [](double C::*m) { return [m](Scenario& s) -> double& { return s.contact.*m; }; };
  t.push_back(named<C::Wheel>("contact.wheel_profile", kWheelProfiles,
                              [](Scenario& s) -> C::Wheel& { return s.contact.wheel_profile; },
                              "`s1002`: EN 13715, `data/profiles/s1002.yaml`; `conical`: a cone of `wheel_conicity`; "
                              "`measured`: the points of `wheel_file`"));
  t.push_back(path("contact.wheel_file", [](Scenario& s) -> std::filesystem::path& { return s.contact.wheel_file; },
                   "the built-in definition",
                   "a profile definition (YAML, as in `data/profiles/`) or, for `measured`, a CSV `y_m,z_m`; relative "
                   "to the scenario's directory; not with `conical`"));
  t.push_back(real("contact.wheel_conicity", "–", 1, Range{0, 0.5, true, false}, field(&C::wheel_conicity),
                   "tan of the `conical` wheel's cone angle"));
  ScenarioKey rail = named<C::Rail>("contact.rail_profile", kRailProfiles,
                                    [](Scenario& s) -> C::Rail& { return s.contact.rail_profile; },
                                    "`60e1`: EN 13674-1, `data/profiles/60e1.yaml`; `measured`: the points of `rail_file`");
  rail.write = [w = rail.write](const Scenario& s) { return quote(w(s)); };  // `60e1` would read as a number
  t.push_back(std::move(rail));
  t.push_back(path("contact.rail_file", [](Scenario& s) -> std::filesystem::path& { return s.contact.rail_file; },
                   "the built-in definition",
                   "as `wheel_file`, for the rail (a measured rail as measured upright: it is inclined by "
                   "`rail_inclination`)"));
  t.push_back(real("contact.rail_inclination", "–", 1, Range{0, 0.1}, field(&C::rail_inclination),
                   "tan of the rail's cant toward the track centre (1:40)"));
  t.push_back(real("contact.gauge_mm", "mm", kMm, Range{1000, 2000}, field(&C::gauge),
                   "between the rails' gauge points; the wheelset must sit in it with flanges that touch within the "
                   "tables (docs/contact.md)"));
  t.push_back(real("contact.gauge_depth_mm", "mm", kMm, Range{0, 30, true, false}, field(&C::gauge_depth),
                   "how far below the running surface the gauge is measured"));
  t.push_back(real("contact.back_to_back_mm", "mm", kMm, Range{900, 1900}, field(&C::back_to_back),
                   "between the wheels' inner faces"));
  t.push_back(real("contact.friction", "–", 1, Range{0, 1, true, false}, field(&C::friction),
                   "wheel–rail friction coefficient μ"));
  t.push_back(named<contact::CreepLaw>("contact.creep_law", kCreepLaws,
                                       [](Scenario& s) -> contact::CreepLaw& { return s.contact.creep_law; },
                                       "Kalker's linear law saturated by Shen, Hedrick and Elkins, Kalker's FASTSIM, "
                                       "Polach's closed form (1999), Kalker's linear law unbounded, or `none` (no "
                                       "tangential force: checks only)"));
  t.push_back(named<C::NormalLaw>("contact.normal_law", kNormalLaws,
                                  [](Scenario& s) -> C::NormalLaw& { return s.contact.normal_law; },
                                  "full3d's normal contact: `hertz` from each contact point's curvatures, or "
                                  "`constant`: the vehicle's Hertz constant on the vertical interference (vertical2d's law)"));
  t.push_back(named<C::Points>("contact.points", kContactPoints,
                               [](Scenario& s) -> C::Points& { return s.contact.points; },
                               "the contact points of a wheel: `two` (the flange's and the tread's, one each), "
                               "`multi`: the tread split between the minima of the gap that the contact jumps between, "
                               "each minimum with its own ellipse, so that the load passes between them as they exchange depth "
                               "(docs/contact.md; needs `normal_law: hertz`), or `auto`: `multi` in a curve (`curve.radius_m`), "
                               "where the steadily curving wheelset sits on the contact's jumps, with the Hertz law, `two` "
                               "elsewhere (the faster); the summary names the one used"));
  t.push_back(real("contact.young_modulus_gpa", "GPa", 1e-9, Range{0, 1000, true, false}, field(&C::young_modulus),
                   "E of wheel and rail"));
  t.push_back(real("contact.poisson_ratio", "–", 1, Range{0, 0.5}, field(&C::poisson), "ν of wheel and rail"));
  t.push_back(real("contact.lateral_range_mm", "mm", kMm, Range{0, 30, true, false}, field(&C::lateral_range),
                   "the tables span −range … +range of lateral displacement"));
  t.push_back(real("contact.lateral_step_mm", "mm", kMm, Range{0.01, 2}, field(&C::lateral_step),
                   "at most 2 × `lateral_range_mm`"));
  t.push_back(real("contact.roll_range_mrad", "mrad", 1e3, Range{0, 100, true, false}, field(&C::roll_range),
                   "the tables span −range … +range of roll"));
  t.push_back(real("contact.roll_step_mrad", "mrad", 1e3, Range{0.01, 10}, field(&C::roll_step),
                   "at most 2 × `roll_range_mrad`"));
}

void add_curve_keys(std::vector<ScenarioKey>& t) {
  t.push_back(optional_real(
      "curve.radius_m", "m", 1, Range{track::kMinCurveRadius, 5e4},
      [](const Scenario& s) { return s.curve.radius > 0 ? std::optional<double>(s.curve.radius) : std::nullopt; },
      [](Scenario& s, std::optional<double> v) { s.curve.radius = v.value_or(0.0); }, "straight track",
      "R of the curve's arc; the cant deficiency follows from it, the cant and the speed (docs/track.md)"));
  t.push_back(named<bool>("curve.direction", kCurveDirections, [](Scenario& s) -> bool& { return s.curve.left; },
                          "the side of the curve's centre, seen in the direction of travel"));
  t.push_back(real("curve.cant_mm", "mm", kMm, Range{0, track::kMaxCantHeight * kMm},
                   [](Scenario& s) -> double& { return s.curve.cant_height; },
                   "D, the outer rail's raise over the inner one's, referred to 1500 mm (EN 13803)"));
  t.push_back(optional_real(
      "curve.entry_m", "m", 1, Range{-1e5, 1e5},
      [](const Scenario& s) { return s.curve.from_start ? std::nullopt : std::optional<double>(s.curve.entry); },
      [](Scenario& s, std::optional<double> v) {
        s.curve.from_start = !v;
        s.curve.entry = v.value_or(0.0);
      },
      "the whole track is the arc: steady curving",
      "where the entry transition begins, along the track from the car body's centre at the record's start"));
  t.push_back(real("curve.transition_m", "m", 1, Range{1, 5000}, [](Scenario& s) -> double& { return s.curve.transition; },
                   "length of the entry and of the exit transition (clothoid, linear cant ramp), with `entry_m`"));
  t.push_back(real("curve.arc_m", "m", 1, kNonNegative, [](Scenario& s) -> double& { return s.curve.arc; },
                   "length of the arc between the transitions, with `entry_m`"));
}

std::vector<ScenarioKey> make_table() {
  std::vector<ScenarioKey> t;
  // A train (docs/scenario.md, "Trains"): its cars' lists; a single car's dump has neither.
  t.push_back({"cars", "–",
               "a list of the train's cars, front first, each a mapping of `vehicle` (its `file` required), `bearing`, "
               "and `fault` or `faults`, with the keys the top level gives them for one car (`cars.N.KEY`); with it "
               "the top level gives none of these; the cars stand one behind another by `vehicle.car_ends.length_m`",
               "none: one car, the top-level sections", {}, {}});
  t.push_back({"couplers", "–",
               "with `cars:`, a list of couplers, each a mapping of the `coupler.*` keys below (`couplers.N.KEY`); "
               "without it a coupler joins every two neighbouring cars",
               "one between every two neighbours, by the front car's vehicle file", {}, {}});
  {
    ScenarioKey k{"coupler.between", "–", "the two neighbouring cars it joins, `[N, N+1]` (front first or not)",
                  "required", {}, {}};
    k.read = [](const YamlNode& n, const std::string& name, Scenario& s) {
      if (n.kind != YamlNode::Kind::sequence || n.items.size() != 2)
        fail(n, name, "expected the two neighbouring cars it joins, [N, N+1], got " + describe(n));
      const long long a = to_integer(n.items[0], name + ".1", 1, 10000), b = to_integer(n.items[1], name + ".2", 1, 10000);
      if (a - b != 1 && b - a != 1)
        fail(n, name, "cars " + std::to_string(a) + " and " + std::to_string(b) +
                          " are not neighbours: a coupler joins two neighbouring cars, [N, N+1]");
      s.couplers.front().front = static_cast<int>(std::min(a, b));
    };
    k.write = [](const Scenario& s) {
      const int f = s.couplers.front().front;
      return "[" + std::to_string(f) + ", " + std::to_string(f + 1) + "]";
    };
    t.push_back(std::move(k));
  }
  const auto coupler_key = [&t](std::string key, std::string unit, double scale, double SpringDamperParams::*field,
                                std::string note) {
    ScenarioKey k = real(std::move(key), std::move(unit), scale, kNonNegative,
                         [field](Scenario& s) -> double& { return s.couplers.front().law.*field; }, std::move(note));
    k.shown_default = "the front car's `vehicle.coupler`";
    t.push_back(std::move(k));
  };
  coupler_key("coupler.kx_mn_per_m", "MN/m", 1e-6, &SpringDamperParams::kx, "longitudinal stiffness");
  coupler_key("coupler.ky_mn_per_m", "MN/m", 1e-6, &SpringDamperParams::ky, "lateral stiffness");
  coupler_key("coupler.kz_mn_per_m", "MN/m", 1e-6, &SpringDamperParams::kz, "vertical stiffness");
  coupler_key("coupler.cx_kn_s_per_m", "kN·s/m", 1e-3, &SpringDamperParams::cx, "longitudinal damping");
  coupler_key("coupler.cy_kn_s_per_m", "kN·s/m", 1e-3, &SpringDamperParams::cy, "lateral damping");
  coupler_key("coupler.cz_kn_s_per_m", "kN·s/m", 1e-3, &SpringDamperParams::cz, "vertical damping");
  // The vehicle: read first (the sample rate's bound needs it), by the vehicle's own key table.
  t.push_back({"vehicle.file", "path", "an existing vehicle file, relative to the scenario's directory",
               "`../vehicles/paper_hst.yaml`", {}, [](const Scenario& s) { return quote(s.vehicle_file.string()); }});
  t.push_back({"vehicle.layout_sha256", "–",
               "the SHA-256 of the vehicle file's layout; the dump writes it, and a scenario that gives it is "
               "refused against a vehicle file whose layout differs",
               "none", {}, {}});
  t.push_back({"vehicle.<group>.<key>", "as the key says", "as in the vehicle file (see below)",
               "from the vehicle file", {}, {}});
  t.push_back(choice(
      "model",
      [] {
        std::vector<std::string> n;
        for (const auto& [kind, name] : kModelKinds) n.emplace_back(name);
        return n;
      },
      [](const Scenario& s) { return std::string(model_kind_name(s.model)); },
      [](Scenario& s, const std::string& chosen) {
        for (const auto& [kind, name] : kModelKinds)
          if (name == chosen) s.model = kind;
      }));
  t.push_back(named<CoordinateLock>("lock", kLocks, [](Scenario& s) -> CoordinateLock& { return s.lock; },
                                    "`lateral`: y, roll and yaw of every body and the wheelsets' spin perturbation "
                                    "held at zero (full3d with the coordinates of vertical2d)"));
  t.push_back(real("speed_kmh", "km/h", kKmh, Range{1, 500}, [](Scenario& s) -> double& { return s.speed; }));
  t.push_back(real("duration_s", "s", 1, Range{0, 600, true, false}, [](Scenario& s) -> double& { return s.duration; },
                   "recorded after the run-in"));

  // The track model's parameters and ride comfort's, as their tables declare them.
  add_struct_keys<TrackSettings>(t, "track.", track::track_parameters(),
                                 [](Scenario& s) -> TrackSettings& { return s.track; });
  add_struct_keys<TrackStructureSettings>(t, "track_structure.", track::track_structure_parameters(),
                                          [](Scenario& s) -> TrackStructureSettings& { return s.track_structure; });
  add_struct_keys<RoughnessSettings>(t, "roughness.", track::roughness_parameters(),
                                     [](Scenario& s) -> RoughnessSettings& { return s.roughness; });
  add_curve_keys(t);
  add_struct_keys<ComfortSettings>(t, "comfort.", analysis::comfort_parameters(),
                                   [](Scenario& s) -> ComfortSettings& { return s.comfort; });

  t.push_back(choice(
      "bearing.model", [] { return bearing_model_names(); }, [](const Scenario& s) { return s.bearing.model; },
      [](Scenario& s, const std::string& v) { s.bearing.model = v; }, "a registered bearing model (docs/bearing-faults.md)"));
  t.push_back(per_bearing());
  // The bearing models' own parameters, as their tables declare them (bearing/registry.hpp).
  for (const SharedParameter& p : bearing_parameters())
    t.push_back(component_key("bearing.", p, [](Scenario& s) -> ParameterValues& { return s.bearing.parameters; }));

  // A defect's parameters, as the fault's table declares them (bearing/fault_parameters.hpp).
  add_struct_keys<FaultSettings>(t, "fault.", fault_parameters(),
                                 [](Scenario& s) -> FaultSettings& { return s.faults.front(); });

  // The out-of-round wheels: a list of items, each of the `wheel_defect.*` keys (contact/wheel_shape.hpp).
  t.push_back({"wheel_defects", "–",
               "a list of wheel defects, each a mapping of the `wheel_defect.*` keys below (`wheel_defects.N.KEY`); "
               "a wheel may carry several (docs/wheels.md); with `cars:`, each car gives its own",
               "none: round wheels", {}, {}});
  {
    const std::size_t first = t.size();
    add_struct_keys<WheelDefectSettings>(t, "wheel_defect.", contact::wheel_defect_parameters(),
                                         [](Scenario& s) -> WheelDefectSettings& { return s.wheel_defects.front(); });
    Scenario one;
    one.wheel_defects.emplace_back();
    for (std::size_t i = first; i < t.size(); ++i) t[i].shown_default = "`" + t[i].write(one) + "`";
    t[first].shown_default = "required";
  }

  t.push_back(choice(
      "solver.method", [] { return std::vector<std::string>{"adams", "bdf"}; },
      [](const Scenario& s) { return s.solver.method; }, [](Scenario& s, const std::string& v) { s.solver.method = v; },
      "`adams`: fixed-point iteration; `bdf`: dense Newton (docs/solver.md)"));
  t.push_back(real("solver.rtol", "–", 1, Range{1e-12, 1e-2}, [](Scenario& s) -> double& { return s.solver.rtol; }));
  // Tolerances below 1e-14 ask for more than double precision resolves on the vehicle's motion.
  t.push_back(real("solver.atol_position_m", "m (rad)", 1, Range{1e-14, 1e-2},
                   [](Scenario& s) -> double& { return s.solver.atol_position; }));
  t.push_back(real("solver.atol_velocity_m_s", "m/s (rad/s)", 1, Range{1e-14, 1e-2},
                   [](Scenario& s) -> double& { return s.solver.atol_velocity; }));
  t.push_back(real("solver.max_step_s", "s", 1, Range{0, 1}, [](Scenario& s) -> double& { return s.solver.max_step; },
                   "0 = no limit; with the run's span it must allow at most `limits.max_steps` steps"));

  t.push_back(real("output.sample_rate_hz", "Hz", 1, Range{0, 1e6, true, false},
                   [](Scenario& s) -> double& { return s.output.sample_rate; },
                   "and ≥ " + shortest(kSampleRatePerBpfi) + " × BPFI at the scenario's speed (below)"));
  t.push_back(named<TimeseriesFormat>("output.format", kFormats,
                                      [](Scenario& s) -> TimeseriesFormat& { return s.output.format; },
                                      "`csv`: `timeseries.csv`, numbers in their shortest exact form; `npy`: "
                                      "`timeseries.npy`, a NumPy structured array of float64 fields named as the "
                                      "CSV's columns (docs/outputs.md)"));
  t.push_back(channels());

  t.push_back(real("limits.max_simulated_s", "s", 1, kPositive, [](Scenario& s) -> double& { return s.limits.max_simulated; },
                   "the simulated span, run-in included (below)"));
  t.push_back(unsigned64("limits.max_steps", [](Scenario& s) -> std::uint64_t& { return s.limits.max_steps; },
                         "integrator steps, checked before the run (from `solver.max_step_s`) and at every step"));
  t.push_back(real("limits.max_output_gb", "GB (10^9 B)", 1e-9, kPositive,
                   [](Scenario& s) -> double& { return s.limits.max_output_bytes; },
                   "the time series' predicted size: samples × (channels + 1) × " +
                       std::to_string(kShortestNumberMax + 1) + " B for CSV, 8 B for `.npy`"));
  add_contact_keys(t);
  return t;
}

std::string_view head(std::string_view key) { return key.substr(0, key.find('.')); }

}  // namespace

const std::vector<ScenarioKey>& scenario_keys() {
  static const std::vector<ScenarioKey> table = make_table();
  return table;
}

std::vector<std::string_view> scenario_sections() {
  std::vector<std::string_view> out;
  for (const ScenarioKey& k : scenario_keys())
    if (std::find(out.begin(), out.end(), head(k.key)) == out.end()) out.push_back(head(k.key));
  return out;
}

std::vector<std::string_view> scenario_section_keys(std::string_view section) {
  std::vector<std::string_view> out;
  for (const ScenarioKey& k : scenario_keys()) {
    const std::string_view key = k.key;
    if (head(key) == section && key.size() > section.size() && key.find('<') == std::string_view::npos)
      out.push_back(key.substr(section.size() + 1));
  }
  return out;
}

const YamlNode* find_key(const YamlNode& root, std::string_view dotted) {
  const YamlNode* n = &root;
  while (n != nullptr) {
    const auto dot = dotted.find('.');
    if (!n->is_map()) return nullptr;
    n = n->find(dotted.substr(0, dot));
    if (dot == std::string_view::npos) return n;
    dotted.remove_prefix(dot + 1);
  }
  return nullptr;
}

}  // namespace hstdyn::io_detail

namespace hstdyn {

std::string scenario_keys_markdown() {
  const Scenario defaults;
  std::string out = "| key | unit | default | allowed |\n| --- | --- | --- | --- |\n";
  for (const io_detail::ScenarioKey& k : io_detail::scenario_keys()) {
    const std::string shown = !k.shown_default.empty() ? k.shown_default : "`" + k.write(defaults) + "`";
    out += "| `" + k.key + "` | " + k.unit + " | " + shown + " | " + k.allowed + " |\n";
  }
  return out;
}

}  // namespace hstdyn
