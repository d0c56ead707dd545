#pragma once
// JSON documents through nlohmann-json (Debian's nlohmann-json3-dev): strings are escaped by
// the library, keys keep the order they are written in. Used by the studies' renderers only.
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

namespace caliber {

using JsonObject = nlohmann::ordered_json;

/// A number, or null where it does not exist (NaN) or is infinite (JSON has neither).
inline JsonObject json_number(double x) {
  return std::isfinite(x) ? JsonObject(x) : JsonObject(nullptr);
}

/// The document as text, indented by two, with a final newline. Text that is not valid UTF-8
/// (a name from a file in another encoding) is written with U+FFFD in place of the bad bytes
/// rather than failing.
inline std::string json_text(const JsonObject& document) {
  return document.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace caliber
