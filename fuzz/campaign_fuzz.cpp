// The campaign loader: bytes -> load_campaign_text -> validation of the sweep points
// (what `rescue campaign run` does before any run). The file is placed in
// experiments/campaigns/, so the project's campaigns resolve their base scenarios.
#include "experiments/campaign/campaign.hpp"
#include "experiments/campaign/resolve.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string file =
      std::string(RESCUE_SOURCE_DIR) + "/experiments/campaigns/fuzz.json";
  return rescue::fuzz::accept_or_input_error([&] {
    using namespace rescue::experiments;
    Campaign c = load_campaign_text(rescue::fuzz::text(data, size), file);
    // Every point costs a scenario validation: past a few dozen, check the two ends only
    // (the whole sweep is the CLI's job; the fuzzer must not time out on a large one).
    if (c.points() <= 32) {
      validate_campaign(c);
    } else {
      parse_resolved(c, resolve_run(c, 0));
      parse_resolved(c, resolve_run(c, c.runs() - 1));
    }
  });
}
