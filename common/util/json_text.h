#ifndef CGNP_UTIL_JSON_TEXT_H_
#define CGNP_UTIL_JSON_TEXT_H_

#include <string>

#include <nlohmann/json.hpp>

namespace cgnp {

// `value` as indented JSON text with every floating-point number printed as %.17g, so that
// two files agree exactly when their doubles do (nlohmann's own output picks the shortest
// form). Non-finite numbers become null.
std::string JsonText(const nlohmann::json& value, int indent = 2);

}  // namespace cgnp

#endif  // CGNP_UTIL_JSON_TEXT_H_
