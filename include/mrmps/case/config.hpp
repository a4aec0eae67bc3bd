#pragma once
/// @file config.hpp
/// Case files (YAML) with `key=value` overrides: typed look-ups that record every key read.
#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "mrmps/errors.hpp"
#include "mrmps/numerics/box.hpp"
#include "mrmps/numerics/particles.hpp"

namespace mrmps {

/// A YAML tree with typed look-ups. Every key read is recorded, so keys never read are
/// reported as unknown (check_unknown) and the resolved tree can be written back.
class Config {
 public:
  /// Load `file` and apply `overrides` ("a.b.c=value", value parsed as YAML).
  Config(const std::string& file, const std::vector<std::string>& overrides);

  bool has(const std::string& path) const;
  double get_double(const std::string& path, double def);
  double require_double(const std::string& path);
  int get_int(const std::string& path, int def);
  bool get_bool(const std::string& path, bool def);
  std::string get_string(const std::string& path, const std::string& def);
  /// A vector of `dim` numbers; missing components are an error.
  Vec3 require_vec(const std::string& path, int dim);
  Vec3 get_vec(const std::string& path, int dim, const Vec3& def);
  /// Number of entries of a sequence (0 when absent).
  std::size_t count(const std::string& path);
  /// A map of scalars (the `petsc:` block); all its keys count as known.
  std::vector<std::pair<std::string, std::string>> get_map(const std::string& path);

  /// Throw CaseError for the first key present in the file that nothing read.
  void check_unknown() const;
  /// "file F, line L" or "command line override".
  std::string where(const std::string& path) const;
  /// The tree with every key that was read, defaults included.
  std::string resolved_yaml() const;
  /// Every key that was read with its value as YAML text (list entries by index: probes.0.name).
  const std::map<std::string, std::string>& resolved() const { return resolved_; }
  /// Where every key that was read came from (where()); a default: the case file.
  const std::map<std::string, std::string>& sources() const { return sources_; }
  const std::string& file() const { return file_; }
  const std::string& text() const { return text_; }

  [[noreturn]] void fail(const std::string& path, const std::string& msg) const;

 private:
  YAML::Node lookup(const std::string& path) const;
  YAML::Node scalar(const std::string& path) const;
  template <class T>
  T convert(const std::string& path, const char* type_name) const;
  void record(const std::string& path, const std::string& value);
  void walk_unknown(const YAML::Node& n, const std::string& path) const;

  std::string file_, text_;
  YAML::Node root_;
  std::set<std::string> overridden_;
  std::set<std::string> used_;
  std::map<std::string, std::string> resolved_;
  std::map<std::string, std::string> sources_;
};

/// The value of a key that must be one of the names of `names` (in the order the error lists
/// them); the default is the name of `def`.
template <class T>
T get_enum(Config& c, const std::string& key, T def, const std::vector<std::pair<std::string, T>>& names) {
  std::string def_name;
  for (const auto& [n, v] : names)
    if (v == def) def_name = n;
  const std::string s = c.get_string(key, def_name);
  for (const auto& [n, v] : names)
    if (n == s) return v;
  std::string msg = "must be ";
  for (std::size_t k = 0; k < names.size(); ++k)
    msg += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + ("'" + names[k].first + "'");
  c.fail(key, msg + ", got '" + s + "'");
}

/// A box {min, max} at `path` with max > min in every component.
Box read_box(Config& c, const std::string& path, int dim);
/// Fail naming `path` unless v > 0 (NaN fails too).
void require_positive(Config& c, const std::string& path, double v);
/// A number as the messages and resolved.yaml print it (12 significant digits).
std::string format_number(double v);

}  // namespace mrmps
