/// @file json.cpp
/// JSON text of the run record.
#include "mrmps/io/json.hpp"

#include <cmath>
#include <cstdio>

namespace mrmps {

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

}  // namespace

JsonObject& JsonObject::raw(const std::string& key, std::string json) {
  members_.emplace_back(key, std::move(json));
  return *this;
}

JsonObject& JsonObject::add(const std::string& key, const std::string& value) { return raw(key, json_string(value)); }

JsonObject& JsonObject::add(const std::string& key, double value) { return raw(key, number(value)); }

JsonObject& JsonObject::add(const std::string& key, const std::vector<double>& values) {
  std::string s = "[";
  for (std::size_t k = 0; k < values.size(); ++k) s += (k ? ", " : "") + number(values[k]);
  return raw(key, s + "]");
}

std::string JsonObject::str(int indent) const {
  if (members_.empty()) return "{}";
  const std::string pad(indent + 2, ' ');
  std::string s = "{\n";
  for (std::size_t k = 0; k < members_.size(); ++k) {
    std::string value = members_[k].second;
    // Re-indent a nested object's lines by this level.
    for (std::size_t at = value.find('\n'); at != std::string::npos; at = value.find('\n', at + 1))
      value.insert(at + 1, pad);
    s += pad + json_string(members_[k].first) + ": " + value + (k + 1 < members_.size() ? ",\n" : "\n");
  }
  return s + std::string(indent, ' ') + "}";
}

}  // namespace mrmps
