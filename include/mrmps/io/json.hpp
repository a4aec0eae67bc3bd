#pragma once
/// @file json.hpp
/// A small JSON object writer for the machine-readable run record (OUTDIR/summary.json).
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace mrmps {

/// A JSON object whose members keep the order they were added in.
class JsonObject {
 public:
  JsonObject& add(const std::string& key, const std::string& value);
  JsonObject& add(const std::string& key, const char* value) { return add(key, std::string(value)); }
  JsonObject& add(const std::string& key, bool value) { return raw(key, value ? "true" : "false"); }
  JsonObject& add(const std::string& key, double value);  ///< null when not finite
  template <class T, class = std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>>>
  JsonObject& add(const std::string& key, T value) {
    return raw(key, std::to_string(value));
  }
  JsonObject& add(const std::string& key, const JsonObject& value) { return raw(key, value.str()); }
  JsonObject& add(const std::string& key, const std::vector<double>& values);
  JsonObject& add_null(const std::string& key) { return raw(key, "null"); }
  /// The object as JSON text (members on lines of their own, nested objects indented).
  std::string str(int indent = 0) const;

 private:
  JsonObject& raw(const std::string& key, std::string json);
  std::vector<std::pair<std::string, std::string>> members_;
};

/// `s` as a JSON string literal (quoted and escaped).
std::string json_string(const std::string& s);

}  // namespace mrmps
