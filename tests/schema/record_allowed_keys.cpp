// Test helper of schema_test.py: loads input files through the real loaders with a
// KeyRecording alive and prints, as JSON on stdout, every object's (path, allowed keys).
//
//   record_allowed_keys [--base DIR] scenario FILE  [--base DIR] campaign FILE  ...
//
// --base DIR: relative graph and sample files of the next file resolve against DIR
// instead of the file's folder (the fuzz seeds resolve against fuzz/data, as the fuzzer
// does). A campaign's inline scenario is read by the scenario loader too (the campaign
// loader copies it; the runs read it), its paths prefixed with "scenario". The campaign
// is then validated as `rescue campaign run` does (every sweep point resolved and
// parsed), so a file that loads but cannot run counts as an error.
//
// Output: {"files": [{"file", "kind", "error" (null or the loader's message),
//                     "records": [{"path", "keys"}]}]}
// Exit status 0 even when a file fails (the Python side decides), 2 on bad arguments.
#include <nlohmann/json.hpp>

#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "experiments/campaign/campaign.hpp"
#include "experiments/campaign/resolve.hpp"
#include "experiments/scenario/json_reader.hpp"
#include "experiments/scenario/scenario.hpp"

namespace {

using nlohmann::ordered_json;
namespace ex = rescue::experiments;

void append(ordered_json& out, const ex::KeyRecording& recording, const std::string& prefix) {
  for (const auto& r : recording.records()) {
    std::string path = prefix;
    if (!r.path.empty()) path += (path.empty() ? "" : ".") + r.path;
    out.push_back({{"path", path}, {"keys", r.keys}});
  }
}

// A scenario file, with its relative references resolved against `base` when given.
void record_scenario(const std::string& file, const std::optional<std::string>& base,
                     ordered_json& records) {
  ex::KeyRecording recording;
  try {
    if (base)
      ex::parse_scenario(ex::read_json_file(file), file, *base);
    else
      ex::load_scenario(file);
  } catch (...) {
    append(records, recording, "");
    throw;
  }
  append(records, recording, "");
}

void record_campaign(const std::string& file, ordered_json& records) {
  std::optional<ex::Campaign> campaign;
  {
    ex::KeyRecording recording;
    try {
      campaign = ex::load_campaign(file);
    } catch (...) {
      append(records, recording, "");
      throw;
    }
    append(records, recording, "");
  }
  const nlohmann::json raw = ex::parse_json_text(campaign->text, file);
  if (raw.at("scenario").is_object()) {  // the file's own object, before "set"
    ex::KeyRecording recording;
    try {
      ex::parse_scenario(raw.at("scenario"), campaign->scenario_file, campaign->scenario_dir);
    } catch (...) {
      append(records, recording, "scenario");
      throw;
    }
    append(records, recording, "scenario");
  }
  const ex::KeyRecording discarded;  // the resolved runs are not the file's objects
  ex::validate_campaign(*campaign);
}

}  // namespace

int main(int argc, char** argv) {
  ordered_json files = ordered_json::array();
  std::optional<std::string> base;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "--base" && k + 1 < argc) {
      base = argv[++k];
      continue;
    }
    if ((arg != "scenario" && arg != "campaign") || k + 1 >= argc) {
      std::cerr << "usage: record_allowed_keys [--base DIR] scenario|campaign FILE ...\n";
      return 2;
    }
    const std::string file = argv[++k];
    ordered_json entry = {{"file", file}, {"kind", arg}, {"error", nullptr}};
    ordered_json records = ordered_json::array();
    try {
      if (arg == "scenario")
        record_scenario(file, base, records);
      else
        record_campaign(file, records);
    } catch (const std::exception& e) {
      entry["error"] = e.what();
    }
    entry["records"] = std::move(records);
    files.push_back(std::move(entry));
    base.reset();
  }
  std::cout << ordered_json{{"files", files}}.dump() << "\n";
  return 0;
}
