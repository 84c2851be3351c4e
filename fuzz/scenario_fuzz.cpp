// The scenario loader: bytes -> parse_json_text -> parse_scenario. Relative graph
// and sample files resolve against fuzz/data (seeds there: g4.*, attack.csv).
#include "experiments/scenario/json_reader.hpp"
#include "experiments/scenario/scenario.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string dir = std::string(RESCUE_SOURCE_DIR) + "/fuzz/data";
  return rescue::fuzz::accept_or_input_error([&] {
    const auto j =
        rescue::experiments::parse_json_text(rescue::fuzz::text(data, size), "fuzz.json");
    rescue::experiments::parse_scenario(j, "fuzz.json", dir);
  });
}
