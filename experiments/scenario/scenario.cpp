#include "experiments/scenario/scenario.hpp"

#include "experiments/scenario/agents_form.hpp"

#include <openssl/evp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <variant>

#include "core/input_error.hpp"
#include "core/random.hpp"
#include "detectors/kinds.hpp"
#include "experiments/scenario/defences_json.hpp"
#include "experiments/scenario/initial_set_json.hpp"
#include "experiments/scenario/parts.hpp"

namespace rescue::experiments {
namespace {

using detectors::DetectorSpec;

// n entries, each a number (d = 1) or a list of d numbers ([x, y] in the plane; [x] is
// the number x), stored axis by axis (events::SimulationSpec::coordinate).
// {"generate": "unit_cube", "seed": k}: n points uniform in [0, 1)^d (the unit interval,
// square or cube), axis by axis as read_points stores them; without "seed", from the
// scenario's seed.
std::vector<double> generated_points(const JsonReader& r, int n, int d, std::uint64_t seed) {
  r.allow_only({"generate", "seed"});
  r.at("generate").one_of({"unit_cube"});
  if (auto s = r.find("seed")) seed = s->seed();
  core::RandomStream rng(seed, {static_cast<std::uint64_t>(core::Stream::placement)});
  std::vector<double> v(static_cast<std::size_t>(n) * d);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < d; ++a) v[static_cast<std::size_t>(a) * n + i] = rng.uniform();
  return v;
}

double estimated_events(const events::SimulationSpec& s, const DetectorSpec& d) {
  const double h = static_cast<double>(s.horizon);
  double n = 0;
  for (const events::Time period : d.parameters->periods()) n += h / static_cast<double>(period);
  if (s.packet_loss.kind != events::PacketLossSpec::Kind::none)
    n += h / static_cast<double>(s.packet_loss.slot);
  if (s.topology.kind == events::TopologySpec::Kind::periodic && s.topology.modes.size() > 1) {
    events::Time cycle = 0;
    for (auto dw : s.topology.dwell) cycle += dw;
    n += h / static_cast<double>(cycle) * static_cast<double>(s.topology.modes.size());
  }
  return n;
}

// Proximity: the crossing search takes steps of about 1.6 / omega seconds, omega the
// fastest rate of the dynamics (an attack exosystem's, bounded by ||S||_inf, or the
// consensus' own, sqrt(2 alpha (N - 1)) + gamma), so its steps over the horizon are
// about horizon * omega.
double estimated_crossing_steps(const events::SimulationSpec& s) {
  if (s.topology.kind != events::TopologySpec::Kind::proximity) return 0;
  double omega = std::sqrt(2 * s.protocol.alpha * std::max(0, s.agents() - 1)) + s.protocol.gamma;
  auto fastest = [&](const core::Signal& sig) {
    const Eigen::MatrixXd S = core::exosystem_at(sig, 0).S;
    if (S.size() > 0) omega = std::max(omega, S.cwiseAbs().rowwise().sum().maxCoeff());
  };
  for (const auto& a : s.attacks)
    for (const auto& law : a.laws) {
      if (const auto* sig = std::get_if<core::Signal>(&law)) {
        fastest(*sig);
      } else {
        const auto& f = std::get<events::Feedback>(law);
        for (const auto* sig : {&f.position, &f.velocity, &f.feedforward}) fastest(*sig);
        omega = std::max(omega, std::abs(f.kp) + std::abs(f.kv));
      }
    }
  return events::to_seconds(s.horizon) * omega;
}

}  // namespace

std::vector<int> Scenario::adversaries() const {
  std::vector<int> out;
  for (int i = 0; i < simulation->agents(); ++i)
    if (simulation->malicious(i)) out.push_back(i);
  return out;
}

std::string sha256_hex(const std::string& bytes) {
  unsigned char out[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(bytes.data(), bytes.size(), out, &len, EVP_sha256(), nullptr);
  std::string hex;
  char buf[3];
  for (unsigned k = 0; k < len; ++k) {
    std::snprintf(buf, sizeof buf, "%02x", out[k]);
    hex += buf;
  }
  return hex;
}

namespace {
std::filesystem::path resolved(const std::string& name, const std::filesystem::path& base_dir) {
  const std::filesystem::path p(name);
  return p.is_absolute() ? p : base_dir / p;
}
}  // namespace

namespace detail {
std::filesystem::path input_path(const JsonReader& r, const std::filesystem::path& base_dir) {
  const std::string name = r.string();
  if (const auto nul = name.find('\0'); nul != std::string::npos)
    r.fail("expected a file name without a NUL character (one at character " + std::to_string(nul) +
           " would end the name there)");
  return resolved(name, base_dir);
}
}  // namespace detail

std::string input_file_key(const std::filesystem::path& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

std::filesystem::path InputFiles::path(const JsonReader& name) const {
  return detail::input_path(name, base_dir);
}

const std::string* InputFiles::pinned_bytes(const std::filesystem::path& path) const {
  if (!pinned) return nullptr;
  const auto it = pinned->find(input_file_key(path));
  return it == pinned->end() ? nullptr : &it->second;
}

std::string InputFiles::read(const std::filesystem::path& path, std::uintmax_t max_bytes) const {
  const std::string* bytes = pinned_bytes(path);
  if (!bytes) return read_text_file(path.string(), max_bytes);
  if (bytes->size() > max_bytes)  // as read_text_file says it
    throw core::InputError(path.string(), "",
                           "file of " + std::to_string(bytes->size()) +
                               " bytes exceeds the limit of " + std::to_string(max_bytes) +
                               " bytes");
  return *bytes;
}

namespace {
void collect_input_files(const nlohmann::json& j, const std::filesystem::path& base_dir,
                         std::vector<std::string>& out) {
  if (j.is_array())
    for (const auto& v : j) collect_input_files(v, base_dir, out);
  if (!j.is_object()) return;
  for (const auto& [key, v] : j.items()) {
    if (key == "file" && v.is_string()) {
      const std::string path = input_file_key(resolved(v.get<std::string>(), base_dir));
      if (std::find(out.begin(), out.end(), path) == out.end()) out.push_back(path);
    }
    collect_input_files(v, base_dir, out);
  }
}
}  // namespace

std::vector<std::string> input_files_of(const nlohmann::json& scenario,
                                        const std::filesystem::path& base_dir) {
  std::vector<std::string> out;
  collect_input_files(scenario, base_dir, out);
  return out;
}

Scenario parse_scenario(const nlohmann::json& j, const std::string& file,
                        const std::filesystem::path& base_dir, const PinnedFiles* pinned) {
  const InputFiles files{base_dir, pinned};
  const JsonReader r(j, file);
  r.allow_only({"name", "description", "horizon", "seed", "agents", "control", "network", "attacks",
                "detector", "initial_set"});
  Scenario sc;
  sc.file = file;
  sc.source = j;
  sc.name = r.at("name").string();
  if (auto d = r.find("description")) d->string();
  auto spec = std::make_shared<events::SimulationSpec>();
  const double horizon = r.at("horizon").positive(kMaxHorizon);
  spec->horizon = detail::grid_time(r.at("horizon"), horizon);
  if (auto s = r.find("seed")) spec->seed = s->seed();

  const JsonReader agents = r.at("agents");
  agents.allow_only({"count", "dimension", "position", "velocity", "formation"});
  const int n = static_cast<int>(agents.at("count").integer(1, kMaxAgents));
  const int d =
      agents.has("dimension") ? static_cast<int>(agents.at("dimension").integer(1, 3)) : 1;
  spec->protocol.agents = n;
  spec->dimension = d;
  spec->position = agents.at("position").json().is_object()
                       ? generated_points(agents.at("position"), n, d, spec->seed)
                       : read_agents_form(agents.at("position"), n, d);
  spec->velocity = read_agents_form(agents.at("velocity"), n, d);
  spec->formation = agents.has("formation") ? read_agents_form(agents.at("formation"), n, d)
                                            : std::vector<double>(static_cast<std::size_t>(n) * d);

  const JsonReader control = r.at("control");
  control.allow_only({"alpha", "gamma"});
  spec->protocol.alpha = control.at("alpha").positive(kMaxMagnitude);
  spec->protocol.gamma = control.at("gamma").positive(kMaxMagnitude);

  detail::read_network(r.at("network"), files, *spec);
  std::vector<ZdaUse> zda;
  double segments = 0;  // events of the attacks' samples signals
  if (auto a = r.find("attacks"))
    spec->attacks = detail::read_attacks(*a, files, *spec, &zda, &segments);
  if (auto d = r.find("detector")) sc.detector = read_defence(*d, *spec);
  build_zda(zda, sc.detector.measured(), *spec);
  if (auto set = r.find("initial_set")) sc.initial_set = read_initial_set(*set, n, d);
  sc.input_files = input_files_of(j, base_dir);
  if (!spec->attacks.empty()) {
    std::vector<char> attacked(n, 0);
    for (const auto& a : spec->attacks) attacked[a.agent] = 1;
    if (std::count(attacked.begin(), attacked.end(), 1) == n)
      r.at("attacks").fail("expected at least one cooperative agent, but every one of the " +
                           std::to_string(n) + " agents is attacked");
  }
  spec->protocol.sampled = sc.detector.sampled_protocol();

  const double scheduled = estimated_events(*spec, sc.detector);
  if (scheduled > kMaxScheduledEvents)
    r.fail(
        "the scenario schedules more than 2e8 events over its horizon (sample periods, slots and "
        "dwell times too small for the horizon); raise them or shorten the horizon");
  if (scheduled + segments > kMaxScheduledEvents)
    r.at("attacks").fail(
        "the attacks' samples files give " + std::to_string(static_cast<long long>(segments)) +
        " segment changes (each an event, attack_segment), which with the " +
        std::to_string(static_cast<long long>(scheduled)) +
        " other scheduled events exceed the limit of 2e8 events per run; use fewer sample rows "
        "or raise the periods");
  if (estimated_crossing_steps(*spec) > kMaxScheduledEvents)
    r.at("network")
        .at("schedule")
        .fail(
            "the proximity crossing search would take more than 2e8 steps: horizon times the "
            "fastest rate of the dynamics (attack signal frequencies, feedback gains, alpha) is "
            "too "
            "large; shorten the horizon or slow the signals");
  sc.warnings = detail::scenario_warnings(r, *spec, sc.detector);
  sc.simulation = std::move(spec);
  sc.sha256 = sha256_hex(j.dump());
  return sc;
}

Scenario load_scenario(const std::string& path) {
  std::string raw;
  const nlohmann::json j = read_json_file(path, &raw);
  Scenario sc = parse_scenario(j, path, std::filesystem::path(path).parent_path());
  sc.sha256 = sha256_hex(raw);
  return sc;
}

Scenario scenario_from_text(const std::string& text, const std::string& file,
                            const std::filesystem::path& base_dir) {
  Scenario sc = parse_scenario(parse_json_text(text, file), file, base_dir);
  sc.sha256 = sha256_hex(text);
  return sc;
}

}  // namespace rescue::experiments
