/// @file config.cpp
/// Case files: the YAML tree, overrides, typed look-ups that record every key read.
#include "mrmps/case/config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <filesystem>
#include <set>
#include <fstream>
#include <sstream>

namespace mrmps {
namespace {

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream ss(path);
  std::string s;
  while (std::getline(ss, s, '.')) parts.push_back(s);
  return parts;
}

bool is_index(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

/// The list index a path segment names (is_index); one too long to be any list's index is
/// SIZE_MAX, which every range check rejects (std::stoul would throw out_of_range).
std::size_t index_of(const std::string& s) { return s.size() > 9 ? SIZE_MAX : std::stoul(s); }

/// Throw CaseError naming both lines when a map of the tree under `n` gives a key twice
/// (yaml-cpp keeps the first silently). `where` names the source ("case file 'F'").
void check_duplicates(const YAML::Node& n, const std::string& path, const std::string& where) {
  if (n.IsMap()) {
    std::map<std::string, int> line_of;
    for (const auto& kv : n) {
      const std::string key = kv.first.as<std::string>("?"), sub = path.empty() ? key : path + "." + key;
      const int line = kv.first.Mark().line + 1;
      const auto [it, fresh] = line_of.emplace(key, line);
      if (!fresh)
        throw CaseError(where + ": key '" + sub + "' is given twice, on line " + std::to_string(it->second) +
                        " and on line " + std::to_string(line));
      check_duplicates(kv.second, sub, where);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) check_duplicates(n[i], path + "." + std::to_string(i), where);
  }
}

std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }

}  // namespace

Config::Config(const std::string& file, const std::vector<std::string>& overrides) : file_(file) {
  std::ifstream in(file);
  if (!in) throw CaseError("case file '" + file + "': cannot be opened (missing or unreadable)");
  std::stringstream buf;
  buf << in.rdbuf();
  text_ = buf.str();
  try {
    root_ = YAML::Load(text_);
  } catch (const YAML::Exception& e) {
    throw CaseError("case file '" + file + "', line " + std::to_string(e.mark.line + 1) +
                    ", column " + std::to_string(e.mark.column + 1) +
                    ": malformed YAML: " + e.msg);
  }
  if (!root_.IsMap()) throw CaseError("case file '" + file + "': the top level must be a map of keys");
  check_duplicates(root_, "", "case file '" + file + "'");
  for (const auto& ov : overrides) {
    const auto eq = ov.find('=');
    if (eq == std::string::npos || eq == 0)
      throw CaseError("command line override '" + ov + "': expected key=value");
    const std::string key = ov.substr(0, eq), value = ov.substr(eq + 1);
    YAML::Node v;
    try {
      v = YAML::Load(value);
    } catch (const YAML::Exception& e) {
      throw CaseError("command line override of key '" + key + "': value '" + value +
                      "' is not valid YAML: " + e.msg);
    }
    check_duplicates(v, key, "command line override of key '" + key + "'");
    // Walk down, creating maps as needed; numeric segments index sequences.
    const auto parts = split_path(key);
    YAML::Node parent;
    parent.reset(root_);
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
      YAML::Node next;
      if (is_index(parts[k]) && parent.IsSequence()) {
        if (index_of(parts[k]) >= parent.size())
          throw CaseError("command line override of key '" + key + "': list index " + parts[k] +
                          " is out of range (the list has " + std::to_string(parent.size()) + " entries)");
        next.reset(parent[index_of(parts[k])]);
      } else {
        YAML::Node child = parent[parts[k]];
        if (!child.IsDefined() || child.IsNull()) parent[parts[k]] = YAML::Node(YAML::NodeType::Map);
        else if (child.IsScalar())
          throw CaseError("command line override of key '" + key + "': '" + parts[k] + "' is a value, not a map");
        next.reset(parent[parts[k]]);
      }
      parent.reset(next);
    }
    if (is_index(parts.back()) && parent.IsSequence()) {
      if (index_of(parts.back()) >= parent.size())
        throw CaseError("command line override of key '" + key + "': list index " + parts.back() +
                        " is out of range (the list has " + std::to_string(parent.size()) + " entries)");
      parent[index_of(parts.back())] = v;
    } else
      parent[parts.back()] = v;
    overridden_.insert(key);
  }
}

YAML::Node Config::lookup(const std::string& path) const {
  const YAML::Node undefined(YAML::NodeType::Undefined);
  YAML::Node cur;
  cur.reset(root_);
  for (const auto& part : split_path(path)) {
    const YAML::Node& c = cur;  // const access never creates entries
    if (!c.IsDefined() || !(c.IsMap() || c.IsSequence())) return undefined;
    if (c.IsSequence() && (!is_index(part) || index_of(part) >= c.size())) return undefined;
    const YAML::Node next = c.IsSequence() ? c[index_of(part)] : c[part];
    if (!next.IsDefined()) return undefined;  // also false for an invalid (missing) node
    cur.reset(next);
  }
  return cur;
}

bool Config::has(const std::string& path) const {
  const YAML::Node n = lookup(path);
  return n.IsDefined() && !n.IsNull();
}

std::string Config::where(const std::string& path) const {
  for (const auto& o : overridden_)
    if (path == o || path.rfind(o + ".", 0) == 0) return "command line override";
  // A key of the file whose part an override set (geometry.fluid.0 with geometry.fluid.0.max=...).
  for (const auto& o : overridden_)
    if (!path.empty() && o.rfind(path + ".", 0) == 0) return "command line override of '" + o + "'";
  const YAML::Node n = lookup(path);
  std::string s = "case file '" + file_ + "'";
  if (n.IsDefined() && n.Mark().line >= 0) s += ", line " + std::to_string(n.Mark().line + 1);
  return s;
}

void Config::fail(const std::string& path, const std::string& msg) const {
  throw CaseError(where(path) + ": key '" + path + "': " + msg);
}

void Config::record(const std::string& path, const std::string& value) {
  used_.insert(path);
  resolved_[path] = value;
  sources_[path] = where(path);
}

YAML::Node Config::scalar(const std::string& path) const {
  const YAML::Node n = lookup(path);
  if (!n.IsScalar()) fail(path, "expected a single value");
  return n;
}

template <class T>
T Config::convert(const std::string& path, const char* type_name) const {
  const YAML::Node n = scalar(path);
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    fail(path, std::string("expected ") + type_name + ", got '" + n.Scalar() + "'");
  }
}

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

double Config::get_double(const std::string& path, double def) {
  const double v = has(path) ? convert<double>(path, "a number") : def;
  if (!std::isfinite(v)) fail(path, "must be a finite number, got '" + scalar(path).Scalar() + "'");
  record(path, format_number(v));
  return v;
}

double Config::require_double(const std::string& path) {
  if (!has(path)) fail(path, "missing required key");
  return get_double(path, 0);
}

int Config::get_int(const std::string& path, int def) {
  const int v = has(path) ? convert<int>(path, "an integer") : def;
  record(path, std::to_string(v));
  return v;
}

bool Config::get_bool(const std::string& path, bool def) {
  const bool v = has(path) ? convert<bool>(path, "true or false") : def;
  record(path, v ? "true" : "false");
  return v;
}

std::string Config::get_string(const std::string& path, const std::string& def) {
  const std::string v = has(path) ? convert<std::string>(path, "a string") : def;
  record(path, "\"" + v + "\"");
  return v;
}

Vec3 Config::require_vec(const std::string& path, int dim) {
  const YAML::Node n = lookup(path);
  if (!n.IsDefined() || n.IsNull()) fail(path, "missing required key");
  if (!n.IsSequence() || static_cast<int>(n.size()) != dim)
    fail(path, "expected a list of " + std::to_string(dim) + " numbers");
  Vec3 v = Vec3::Zero();
  std::string s = "[";
  for (int d = 0; d < dim; ++d) {
    try {
      v[d] = n[d].as<double>();
    } catch (const YAML::Exception&) {
      fail(path, "expected numbers, got '" + n[d].as<std::string>("?") + "'");
    }
    if (!std::isfinite(v[d])) fail(path, "expected finite numbers, got '" + n[d].as<std::string>("?") + "'");
    s += (d ? ", " : "") + format_number(v[d]);
  }
  record(path, s + "]");
  return v;
}

Vec3 Config::get_vec(const std::string& path, int dim, const Vec3& def) {
  if (has(path)) return require_vec(path, dim);
  std::string s = "[";
  for (int d = 0; d < dim; ++d) s += (d ? ", " : "") + format_number(def[d]);
  record(path, s + "]");
  return def;
}

std::size_t Config::count(const std::string& path) {
  const YAML::Node n = lookup(path);
  if (!n.IsDefined() || n.IsNull()) return 0;
  if (!n.IsSequence()) fail(path, "expected a list");
  used_.insert(path);
  return n.size();
}

std::vector<std::pair<std::string, std::string>> Config::get_map(const std::string& path) {
  std::vector<std::pair<std::string, std::string>> out;
  const YAML::Node n = lookup(path);
  if (!n.IsDefined() || n.IsNull()) return out;
  if (!n.IsMap()) fail(path, "expected a map of key: value");
  for (const auto& kv : n) {
    const std::string key = kv.first.as<std::string>();
    const std::string sub = join(path, key);
    if (!kv.second.IsScalar() && !kv.second.IsNull()) fail(sub, "expected a single value");
    const std::string value = kv.second.IsNull() ? "" : kv.second.as<std::string>();
    out.emplace_back(key, value);
    record(sub, value.empty() ? "\"\"" : value);
  }
  used_.insert(path);
  return out;
}

void Config::walk_unknown(const YAML::Node& n, const std::string& path) const {
  if (!path.empty() && used_.count(path) && (n.IsScalar() || n.IsNull())) return;
  if (n.IsMap()) {
    for (const auto& kv : n) walk_unknown(kv.second, join(path, kv.first.as<std::string>()));
  } else if (n.IsSequence()) {
    if (used_.count(path) && n.size() > 0 && !n[0].IsMap()) return;  // a vector value
    if (!used_.count(path)) fail(path, "unknown key (not a parameter of mrmps; see docs/case-reference.md)");
    for (std::size_t i = 0; i < n.size(); ++i) walk_unknown(n[i], join(path, std::to_string(i)));
  } else if (!used_.count(path)) {
    fail(path, "unknown key (not a parameter of mrmps; see docs/case-reference.md)");
  }
}

void Config::check_unknown() const { walk_unknown(root_, ""); }

std::string Config::resolved_yaml() const {
  // Emit "a.b.c: value" entries as nested YAML; list entries keep their index as a key.
  YAML::Emitter out;
  YAML::Node tree(YAML::NodeType::Map);
  for (const auto& [path, value] : resolved_) {
    const auto parts = split_path(path);
    YAML::Node cur;
    cur.reset(tree);
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
      if (!cur[parts[k]].IsMap()) cur[parts[k]] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next;
      next.reset(cur[parts[k]]);
      cur.reset(next);
    }
    cur[parts.back()] = YAML::Load(value);
  }
  out << tree;
  return std::string("# resolved parameters (case file + overrides + defaults)\n") + out.c_str() + "\n";
}

Box read_box(Config& c, const std::string& path, int dim) {
  Box b;
  b.min = c.require_vec(path + ".min", dim);
  b.max = c.require_vec(path + ".max", dim);
  for (int d = 0; d < dim; ++d)
    if (!(b.max[d] > b.min[d])) c.fail(path + ".max", "every component of max must exceed min");
  return b;
}

void require_positive(Config& c, const std::string& path, double v) {
  if (!(v > 0)) c.fail(path, "must be positive, got " + format_number(v));
}

}  // namespace mrmps
