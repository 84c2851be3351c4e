#include <string>

#include "experiments/reach/reach.hpp"
#include "experiments/scenario/initial_set_json.hpp"
#include "experiments/scenario/json_reader.hpp"
#include "experiments/scenario/scenario.hpp"

namespace rescue::experiments::reach {

InitialSet read_box(const std::string& path, int agents, int dimension, bool positions_only) {
  return read_box(read_json_file(path), path, agents, dimension, positions_only);
}

InitialSet read_box(const nlohmann::json& j, const std::string& source, int agents, int dimension,
                    bool positions_only) {
  return read_box_half_widths(JsonReader(j, source), agents, dimension, positions_only);
}

}  // namespace rescue::experiments::reach
