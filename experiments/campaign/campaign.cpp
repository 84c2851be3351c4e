#include "experiments/campaign/campaign.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <utility>
#include <variant>

#include "core/input_error.hpp"
#include "experiments/campaign/checks.hpp"
#include "experiments/scenario/json_reader.hpp"
#include "experiments/scenario/scenario.hpp"

namespace rescue::experiments {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

std::string keyed(const char* section, const std::string& key) {
  return std::string(section) + "[\"" + key + "\"]";
}

JsonPath read_path(const std::string& file, const char* section, const std::string& key) {
  JsonPath path;
  try {
    path = JsonPath::parse(key);
  } catch (const std::invalid_argument& e) {
    throw core::InputError(file, keyed(section, key), e.what());
  }
  if (path.steps().size() == 1 && path.text() == "seed")
    throw core::InputError(file, keyed(section, key),
                           "the run's seed is derived from the campaign seed, point and "
                           "repetition; it cannot be set, swept or randomized");
  return path;
}

void require_path(const ordered_json& scenario, const JsonPath& path, const std::string& file,
                  const char* section) {
  try {
    path.find(scenario);
  } catch (const std::invalid_argument& e) {
    const bool missing_key = std::string(e.what()).find("has no key") != std::string::npos;
    throw core::InputError(
        file, keyed(section, path.text()),
        std::string("unknown path in the scenario: ") + e.what() +
            (missing_key ? "; add it with \"set\" if the scenario lacks it" : ""));
  }
}

// `r` reads the distribution strictly; `ordered` is the same value in the file's key order.
Distribution read_distribution(const JsonReader& r, const ordered_json& ordered) {
  r.expect_object();
  if (r.json().size() != 1)
    r.fail(
        "expected exactly one of {\"uniform\": [a, b]}, {\"normal\": [mu, sigma]}, "
        "{\"choice\": [v, ...]}");
  r.allow_only({"uniform", "normal", "choice"});
  Distribution d;
  if (auto u = r.find("uniform")) {
    u->size(2, 2);
    d.a = (*u)[0].number(-kMaxMagnitude, kMaxMagnitude);
    d.b = (*u)[1].number(-kMaxMagnitude, kMaxMagnitude);
    if (d.a > d.b) u->fail("expected uniform [a, b] with a <= b");
  } else if (auto n = r.find("normal")) {
    d.kind = Distribution::Kind::normal;
    n->size(2, 2);
    d.a = (*n)[0].number(-kMaxMagnitude, kMaxMagnitude);
    d.b = (*n)[1].number(-kMaxMagnitude, kMaxMagnitude);
    if (d.b < 0) (*n)[1].fail("expected normal [mu, sigma] with sigma >= 0");
  } else {
    d.kind = Distribution::Kind::choice;
    const JsonReader c = r.at("choice");
    if (c.size() == 0) c.fail("expected a non-empty list of choices");
    d.choices.assign(ordered["choice"].begin(), ordered["choice"].end());
  }
  return d;
}

Placement read_placement(const JsonReader& r) {
  Placement p;
  const std::string kind = r.at("kind").one_of({"random_f_total", "max_degree", "random_f_local"});
  p.kind = kind == "max_degree"       ? Placement::Kind::max_degree
           : kind == "random_f_local" ? Placement::Kind::random_f_local
                                      : Placement::Kind::random_f_total;
  if (p.kind == Placement::Kind::random_f_local) {
    r.allow_only({"kind", "F", "count", "window", "delta"});
    p.count = static_cast<int>(r.at("count").integer(0, kMaxAgents));
    if (auto w = r.find("window")) p.window = w->positive(1e6);
    if (auto d = r.find("delta")) p.delta = d->positive(1.0);
  } else {
    r.allow_only({"kind", "F"});
  }
  p.F = static_cast<int>(r.at("F").integer(0, kMaxAgents));
  return p;
}

// The base scenario as an ordered object (key order kept for `campaign show`), with its
// file's name and folder, and the text that enters the campaign's identity.
struct BaseScenario {
  ordered_json json;
  std::string file, text;
  std::filesystem::path dir;
};

BaseScenario read_base(const JsonReader& r, const ordered_json& ordered,
                       const std::filesystem::path& campaign_dir) {
  BaseScenario base;
  if (r.json().is_object()) {
    base.json = ordered;
    base.file = r.file() + " (inline scenario)";
    base.dir = campaign_dir;
    return base;
  }
  const std::filesystem::path name = r.string();
  const std::filesystem::path path = name.is_absolute() ? name : campaign_dir / name;
  base.file = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    r.fail("expected a readable scenario file, and " + base.file + " is not one");
  read_json_file(base.file, &base.text);  // strict: duplicate keys, depth, size
  base.json = ordered_json::parse(base.text);
  if (!base.json.is_object()) r.fail("expected the scenario file to hold a JSON object");
  base.dir = path.parent_path();
  return base;
}

// "set": {path: value}, applied to the base scenario in the file's order.
std::vector<JsonPath> apply_set(const json& j, const ordered_json& ordered, const std::string& file,
                                ordered_json& base) {
  JsonReader(j.at("set"), file, "set").expect_object();
  std::vector<JsonPath> paths;
  for (const auto& [key, value] : ordered["set"].items()) {
    const JsonPath& p = paths.emplace_back(read_path(file, "set", key));
    try {
      p.set(base, value);
    } catch (const std::invalid_argument& e) {
      throw core::InputError(file, keyed("set", key),
                             std::string("unknown path in the scenario: ") + e.what());
    }
  }
  return paths;
}

// A sweep of placement.KEY: the key must be one the placement's kind reads, and every
// value must make a placement it accepts (refused at the sweep's key).
void check_placement_axis(const JsonReader& list, const SweepAxis& axis,
                          const ordered_json& placement) {
  if (placement.is_null())
    list.fail("expected a \"placement\" in the campaign to sweep a path inside it");
  ordered_json doc = {{"placement", placement}};
  try {
    axis.path.find(doc);
  } catch (const std::invalid_argument& e) {
    list.fail(std::string("unknown path in the placement: ") + e.what());
  }
  for (std::size_t k = 0; k < axis.values.size(); ++k) {
    axis.path.find(doc) = axis.values[k];
    try {
      read_placement(JsonReader(json(doc["placement"]), list.file(), "placement"));
    } catch (const core::InputError& e) {
      list[k].fail(e.expected());
    }
  }
}

std::vector<SweepAxis> read_sweep(const json& j, const ordered_json& ordered,
                                  const std::string& file, const ordered_json& base,
                                  const ordered_json& placement) {
  JsonReader(j.at("sweep"), file, "sweep").expect_object();
  std::vector<SweepAxis> sweep;
  for (const auto& [key, values] : ordered["sweep"].items()) {
    const JsonReader list(j.at("sweep").at(key), file, keyed("sweep", key));
    if (list.size() == 0) list.fail("expected a non-empty list of values");
    SweepAxis axis{read_path(file, "sweep", key), {values.begin(), values.end()}};
    axis.placement = axis.path.steps().front() == JsonPath::Step(std::string("placement"));
    if (axis.placement)
      check_placement_axis(list, axis, placement);
    else
      require_path(base, axis.path, file, "sweep");
    sweep.push_back(std::move(axis));
  }
  return sweep;
}

// Each entry a sweep path, once.
std::vector<std::string> read_common_random_numbers(const JsonReader& r,
                                                    const std::vector<SweepAxis>& sweep) {
  if (r.size() == 0) r.fail("expected a non-empty list of sweep paths");
  std::vector<std::string> paths;
  std::string swept;
  for (const auto& axis : sweep) swept += (swept.empty() ? "" : ", ") + axis.path.text();
  for (std::size_t k = 0; k < r.size(); ++k) {
    const std::string path = r[k].string();
    const bool listed = std::any_of(sweep.begin(), sweep.end(),
                                    [&](const SweepAxis& a) { return a.path.text() == path; });
    if (!listed)
      r[k].fail("expected a path of \"sweep\" (" + (swept.empty() ? "none" : swept) + "), got \"" +
                path + "\"");
    if (std::find(paths.begin(), paths.end(), path) != paths.end())
      r[k].fail("\"" + path + "\" is listed twice");
    paths.push_back(path);
  }
  return paths;
}

std::vector<Randomization> read_randomize(const json& j, const ordered_json& ordered,
                                          const std::string& file, const ordered_json& base) {
  JsonReader(j.at("randomize"), file, "randomize").expect_object();
  std::vector<Randomization> randomize;
  for (const auto& [key, spec] : ordered["randomize"].items()) {
    const JsonReader r(j.at("randomize").at(key), file, keyed("randomize", key));
    Randomization rnd{read_path(file, "randomize", key), read_distribution(r, spec)};
    require_path(base, rnd.path, file, "randomize");
    randomize.push_back(std::move(rnd));
  }
  return randomize;
}

// One write into every run's scenario, in the order a run applies them ("set" in the
// file's order, the sweep, the draws; docs/campaign.md, "Runs and seeds").
struct Write {
  const char* section;
  const JsonPath* path;
};

// Placement writes the "agent" of every attack (docs/campaign.md, "placement").
bool under_an_attacks_agent(const JsonPath& p) {
  const auto& s = p.steps();
  return s.size() >= 3 && s[0] == JsonPath::Step(std::string("attacks")) &&
         std::holds_alternative<std::size_t>(s[1]) && s[2] == JsonPath::Step(std::string("agent"));
}

// Two writes whose paths overlap (one at or inside the other) would overwrite each other in
// every run, while results.csv reports the swept value: refused, naming both. The one
// exception is a later write inside a "set" value: that is how a section is replaced and
// then swept (set network.dos, sweep network.dos.bernoulli.p). The paths go into a trie
// of their steps, so that each write meets the writes at or above it in one walk.
void refuse_overlaps(const Campaign& c, const std::vector<JsonPath>& set) {
  std::vector<Write> writes;
  for (const auto& p : set) writes.push_back({"set", &p});
  for (const auto& a : c.sweep)
    if (!a.placement) writes.push_back({"sweep", &a.path});
  for (const auto& r : c.randomize) writes.push_back({"randomize", &r.path});
  std::vector<std::map<JsonPath::Step, std::size_t>> children(1);  // node 0: the root
  std::vector<std::vector<std::size_t>> ending(1);                 // the writes a node ends
  std::vector<std::vector<std::size_t>> nodes(writes.size());      // each write's path, walked
  for (std::size_t k = 0; k < writes.size(); ++k) {
    std::size_t node = 0;
    for (const auto& step : writes[k].path->steps()) {
      const auto [it, fresh] = children[node].emplace(step, children.size());
      if (fresh) {
        children.emplace_back();
        ending.emplace_back();
      }
      node = it->second;
      nodes[k].push_back(node);
    }
    ending[node].push_back(k);
  }
  // The conflict reported is the one whose later write comes first.
  std::optional<std::pair<std::size_t, std::size_t>> first;  // (later, earlier)
  for (std::size_t inner = 0; inner < writes.size(); ++inner)
    for (std::size_t depth = 0; depth < nodes[inner].size(); ++depth)
      for (const std::size_t outer : ending[nodes[inner][depth]]) {
        if (outer == inner) continue;
        const bool refines_a_set = outer < inner && depth + 1 < nodes[inner].size() &&
                                   std::string(writes[outer].section) == "set";
        const auto pair = std::make_pair(std::max(outer, inner), std::min(outer, inner));
        if (!refines_a_set && (!first || pair < *first)) first = pair;
      }
  if (first) {
    const Write& later = writes[first->first];
    const Write& earlier = writes[first->second];
    throw core::InputError(
        c.file, keyed(later.section, later.path->text()),
        "overlaps " + keyed(earlier.section, earlier.path->text()) +
            ": one path is the other or lies inside it, so one value would overwrite the other "
            "in every run; give each value one path (only a \"set\" value may be changed "
            "inside by a later entry)");
  }
  if (c.placement)
    for (const Write& w : writes)
      if (under_an_attacks_agent(*w.path))
        throw core::InputError(c.file, keyed(w.section, w.path->text()),
                               "overlaps placement, which chooses the agent of every attack, so "
                               "this value would be overwritten in every run; drop it or drop "
                               "the placement");
}

std::size_t count_points(const std::vector<SweepAxis>& sweep, const std::string& file,
                         int repetitions) {
  std::size_t points = 1;
  for (const auto& axis : sweep) {
    points *= axis.values.size();
    if (points > kMaxPoints)
      throw core::InputError(file, "sweep",
                             "more than " + std::to_string(kMaxPoints) + " sweep points");
  }
  if (points * static_cast<std::size_t>(repetitions) > kMaxRuns)
    throw core::InputError(file, "repetitions",
                           "more than " + std::to_string(kMaxRuns) + " runs in all");
  return points;
}

}  // namespace

ordered_json Distribution::draw(core::RandomStream& random) const {
  switch (kind) {
    case Kind::uniform:
      return a + (b - a) * random.uniform();
    case Kind::normal:
      return a + b * random.normal();
    case Kind::choice:
      break;
  }
  return choices[random.below(choices.size())];
}

std::size_t Campaign::points() const {
  std::size_t n = 1;
  for (const auto& axis : sweep) n *= axis.values.size();
  return n;
}

std::vector<std::string> Campaign::sweep_paths() const {
  std::vector<std::string> paths;
  for (const auto& axis : sweep) paths.push_back(axis.path.text());
  return paths;
}

std::vector<std::size_t> Campaign::sweep_sizes() const {
  std::vector<std::size_t> sizes;
  for (const auto& axis : sweep) sizes.push_back(axis.values.size());
  return sizes;
}

std::vector<bool> Campaign::paired_axes() const {
  std::vector<bool> paired;
  for (const auto& axis : sweep)
    paired.push_back(std::find(common_random_numbers.begin(), common_random_numbers.end(),
                               axis.path.text()) != common_random_numbers.end());
  return paired;
}

std::size_t unpaired_index(const std::vector<std::size_t>& sizes, const std::vector<bool>& paired,
                           std::size_t point) {
  std::size_t index = 0, scale = 1;
  for (std::size_t k = sizes.size(); k-- > 0;) {  // the last axis varies fastest
    const std::size_t at = point % sizes[k];
    point /= sizes[k];
    if (k < paired.size() && paired[k]) continue;
    index += at * scale;
    scale *= sizes[k];
  }
  return index;
}

std::size_t Campaign::cell(std::size_t point) const {
  if (common_random_numbers.empty()) return point;
  return unpaired_index(sweep_sizes(), paired_axes(), point);
}

Placement Campaign::placement_at(std::size_t point) const {
  if (!placement) throw std::logic_error("placement_at: the campaign has no placement");
  if (std::none_of(sweep.begin(), sweep.end(), [](const SweepAxis& a) { return a.placement; }))
    return *placement;
  ordered_json doc = {{"placement", placement_json}};
  const ordered_json values = point_values(point);
  for (const auto& axis : sweep)
    if (axis.placement) axis.path.find(doc) = values[axis.path.text()];
  return read_placement(JsonReader(json(doc["placement"]), file, "placement"));
}

ordered_json Campaign::point_values(std::size_t point) const {
  ordered_json values = ordered_json::object();
  std::vector<std::size_t> index(sweep.size());
  for (std::size_t k = sweep.size(); k-- > 0;) {  // the last axis varies fastest
    index[k] = point % sweep[k].values.size();
    point /= sweep[k].values.size();
  }
  for (std::size_t k = 0; k < sweep.size(); ++k)
    values[sweep[k].path.text()] = sweep[k].values[index[k]];
  return values;
}

Campaign load_campaign(const std::string& path) {
  std::string text;
  read_json_file(path, &text);  // strict, with the size limit checked before reading
  return load_campaign_text(text, path);
}

Campaign load_campaign_text(const std::string& text, const std::string& path) {
  Campaign c;
  c.file = path;
  c.text = text;
  const json j = parse_json_text(c.text, path);
  const ordered_json ordered = ordered_json::parse(c.text);  // the file's key order
  const JsonReader r(j, path);
  r.allow_only({"name", "description", "scenario", "repetitions", "seed", "set", "sweep",
                "common_random_numbers", "randomize", "placement", "checks"});
  c.name = r.at("name").string();
  if (auto d = r.find("description")) d->string();
  c.repetitions = static_cast<int>(r.at("repetitions").integer(1, kMaxRepetitions));
  c.seed = r.at("seed").seed();

  const JsonReader scenario = r.at("scenario");
  if (!scenario.json().is_object() && !scenario.json().is_string())
    scenario.fail("expected a scenario file name or an inline scenario object");
  BaseScenario base =
      read_base(scenario, ordered["scenario"], std::filesystem::path(path).parent_path());
  c.base = std::move(base.json);
  c.scenario_file = base.file;
  c.scenario_dir = base.dir;
  c.sha256 = sha256_hex(c.text + "\n--scenario--\n" + base.text);

  std::vector<JsonPath> set;
  if (j.contains("set")) set = apply_set(j, ordered, path, c.base);
  if (auto p = r.find("placement")) {
    c.placement = read_placement(*p);
    c.placement_json = ordered["placement"];
    if (!c.base.contains("attacks") || !c.base["attacks"].is_array() || c.base["attacks"].empty())
      p->fail(
          "expected the scenario to hold attack templates in \"attacks\" (placement assigns "
          "them to the chosen agents)");
  }
  if (j.contains("sweep")) c.sweep = read_sweep(j, ordered, path, c.base, c.placement_json);
  if (auto crn = r.find("common_random_numbers"))
    c.common_random_numbers = read_common_random_numbers(*crn, c.sweep);
  if (j.contains("randomize")) c.randomize = read_randomize(j, ordered, path, c.base);
  if (auto k = r.find("checks")) c.checks = read_campaign_checks(*k);
  refuse_overlaps(c, set);
  count_points(c.sweep, path, c.repetitions);
  return c;
}

}  // namespace rescue::experiments
