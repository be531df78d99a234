#include "core/json.h"

#include <nlohmann/json.hpp>

namespace seekbench {

std::string DumpJson(const Json& value) {
  return value.dump(-1, ' ', false, Json::error_handler_t::replace);
}

Json JsonOrNull(const std::optional<double>& value) { return value ? Json(*value) : Json(nullptr); }

}  // namespace seekbench
