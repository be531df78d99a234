#pragma once
/// JSON as the project writes it, with nlohmann_json: objects keep their keys in the order they
/// were set (ordered_json) and are dumped on one line. Only nlohmann's forward declarations are
/// included here; a .cc that builds values includes <nlohmann/json.hpp>.

#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>

namespace seekbench {

using Json = nlohmann::ordered_json;

/// `value` on one line (`{"a":1,"b":[0.5,null]}`). Numbers that are not finite are written
/// null; bytes that are not UTF-8 become U+FFFD instead of throwing.
std::string DumpJson(const Json& value);

/// The number, or null for none.
Json JsonOrNull(const std::optional<double>& value);

}  // namespace seekbench
