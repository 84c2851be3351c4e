#pragma once
// A scenario file (docs/scenario.md) loaded into an immutable, validated
// Scenario. Any mistake is a core::InputError naming the file and JSON path.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/initial_set.hpp"
#include "core/input_error.hpp"
#include "core/parameters.hpp"
#include "detectors/spec.hpp"
#include "events/spec.hpp"
#include "experiments/scenario/input_files.hpp"

namespace rescue::experiments {

// Documented input limits (docs/scenario.md, "Input limits").
inline constexpr int kMaxAgents = 100'000;
inline constexpr std::size_t kMaxEdges = 10'000'000;
inline constexpr std::size_t kMaxTotalLinks = 20'000'000;     // over all modes of a topology
inline constexpr double kMaxHorizon = 1e6;                    // seconds
inline constexpr double kMaxMagnitude = core::kMaxMagnitude;  // positions, velocities, parameters
inline constexpr double kMaxScheduledEvents = 2e8;  // samples, slots, switches over the horizon
inline constexpr double kMaxSampleRows = 1e7;       // rows of a --samples file

struct Scenario {
  std::string name;
  std::string file;       // where it came from ("" for an inline scenario)
  std::string sha256;     // of the file's bytes (or of the inline JSON text)
  nlohmann::json source;  // as parsed
  std::shared_ptr<const events::SimulationSpec> simulation;
  detectors::DetectorSpec detector;
  // The files it names (graph files of modes, samples of attacks), absolute and
  // normalised, in order of appearance: a campaign's identity covers their contents.
  std::vector<std::string> input_files;
  // Valid but suspicious values (docs/scenario.md, "Warnings"), for the front end to show.
  std::vector<core::InputWarning> warnings;
  // The key `initial_set`: the initial states `rescue reach` and a campaign's runs take
  // at once (experiments/scenario/initial_set_json.hpp); `rescue run` runs x̄(0) alone.
  std::optional<core::InitialSet> initial_set;

  std::vector<int> adversaries() const;  // ascending agent ids with an attack
};

Scenario load_scenario(const std::string& path);
// The same from the text of a scenario (the Python package's Scenario.from_dict):
// `file` names it in errors, relative paths inside resolve against `base_dir`.
Scenario scenario_from_text(const std::string& text, const std::string& file,
                            const std::filesystem::path& base_dir);

// `file` names the source in errors; relative paths inside resolve against `base_dir`.
// The files it names are parsed from `pinned`'s bytes where it holds them (a campaign's
// runs), else read from disk.
Scenario parse_scenario(const nlohmann::json& j, const std::string& file,
                        const std::filesystem::path& base_dir, const PinnedFiles* pinned = nullptr);

std::string sha256_hex(const std::string& bytes);

// Scenario::input_files of a scenario's JSON, without loading it: every string under a
// "file" key (the format uses the key for files and nothing else).
std::vector<std::string> input_files_of(const nlohmann::json& scenario,
                                        const std::filesystem::path& base_dir);

// The text of a samples CSV (docs/scenario.md, "Samples file"); `file` names it in errors.
core::Samples parse_samples_csv(const std::string& text, const std::string& file);

}  // namespace rescue::experiments
