// A domain as JSON, shared by demdfn's fracture JSON and the statistics report:
// {"shape": "rectangle", "x0", "y0", "x1", "y1"}, {"shape": "circle", "centre", "radius"} or
// {"shape": "polygon", "rings": [[[x, y], ...], ...]} (rings without the closing point).
#pragma once
#include <nlohmann/json.hpp>

#include "dfn/fracture.hpp"

namespace demdfn {

nlohmann::json domain_to_json(const Domain& domain);

}  // namespace demdfn
