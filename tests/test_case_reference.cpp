/// docs/case-reference.md against the case reader: every key the reader accepts is documented,
/// every documented key is accepted, and every documented default that is not derived (written
/// in italics) is the one the reader applies.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "mrmps/case/read_case.hpp"

using namespace mrmps;

namespace {

/// The rows of the reference's key tables: key -> default text (the second column).
std::map<std::string, std::string> documented_keys() {
  std::ifstream in(std::string(MRMPS_DOCS) + "/case-reference.md");
  EXPECT_TRUE(in) << "cannot read docs/case-reference.md";
  std::map<std::string, std::string> rows;
  std::string line;
  const std::regex token("`([^`]+)`");
  while (std::getline(in, line)) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::size_t c1 = line.find(" | ", 2), c2 = line.find(" | ", c1 + 3);
    if (c1 == std::string::npos || c2 == std::string::npos) continue;
    const std::string keys = line.substr(2, c1 - 2), def = line.substr(c1 + 3, c2 - c1 - 3);
    std::string last;
    for (std::sregex_iterator it(keys.begin(), keys.end(), token), end; it != end; ++it) {
      std::string k = (*it)[1];
      if (k[0] == '.') k = last.substr(0, last.rfind('.')) + k;  // `geometry.tank.min`, `.max`
      rows[k] = def;
      last = k;
    }
  }
  return rows;
}

/// The documented key of a key the reader read: list entries by [] (probes.0.name ->
/// probes[].name), a list documented as a whole by its own key (geometry.fluid.0.min ->
/// geometry.fluid), and any PETSc option as `petsc`.
std::string documented_as(const std::string& key, const std::map<std::string, std::string>& doc) {
  if (key.rfind("petsc.", 0) == 0) return "petsc";
  const std::string k = std::regex_replace(key, std::regex("\\.[0-9]+(\\.|$)"), "[]$1");
  if (doc.count(k)) return k;
  const std::size_t list = k.find("[]");
  if (list != std::string::npos) return k.substr(0, list);
  return k;
}

std::string write_case(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

/// A case with only the required keys (and dimension: 3 in 3D).
CaseParams minimal_case(int dim) {
  const std::string text = dim == 2 ? "particles: {spacing: 0.01}\n"
                                      "geometry:\n  tank: {min: [0, 0], max: [0.4, 0.4]}\n"
                                      "  fluid: [{min: [0, 0], max: [0.2, 0.2]}]\ntime: {end: 0.1}\n"
                                    : "dimension: 3\nparticles: {spacing: 0.02}\n"
                                      "geometry:\n  tank: {min: [0, 0, 0], max: [0.4, 0.2, 0.4]}\n"
                                      "  fluid: [{min: [0, 0, 0], max: [0.2, 0.2, 0.2]}]\ntime: {end: 0.1}\n";
  return read_case(write_case("mrmps_reference_minimal_" + std::to_string(dim) + "d.yaml", text), {});
}

/// A 2D case that uses every key: zones, obstacles, a periodic axis, probes, gauges, a box
/// body (optional keys left at their defaults) and a cylinder, refinement regions (a box and
/// one that follows the cylinder), checkpoints, PETSc options.
CaseParams full_case() {
  const std::vector<std::string> o = {
      "geometry.obstacles=[{min: [0.1, 0.0], max: [0.15, 0.05]}]",
      "geometry.periodic=[x]",
      "probes=[{name: a, position: [0.2, 0.1]}, {name: b, position: [0.2, 0.2], interval: 0.01}]",
      "gauges=[{name: g, position: [0.3]}]",
      "bodies=[{name: box, min: [0.25, 0.3], max: [0.3, 0.35], density: 500}, "
      "{name: cyl, shape: cylinder, centre: [0.3, 0.2], radius: 0.03, mass: 2, velocity: -1, motion: vertical}]",
      "resolution.refinement=[{min: [0.0, 0.2], max: [0.2, 0.3], spacing: 0.005}, {body: cyl, spacing: 0.0025}]",
      "petsc.pressure_ksp_rtol=1e-9",
      "restart_allow=[ppe.gamma]",
  };
  return read_case(std::string(MRMPS_CASES) + "/hydrostatic_multires_2d.yaml", o);
}

bool is_number(const std::string& s, double& v) {
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0';
}

/// The reader's value (YAML text) agrees with the documented literal default.
bool same_value(const std::string& resolved, std::string documented) {
  documented = std::regex_replace(documented, std::regex("`"), "");
  double a = 0, b = 0;
  if (is_number(resolved, a) && is_number(documented, b)) return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b));
  std::string r = resolved;
  if (r.size() >= 2 && r.front() == '"' && r.back() == '"' && documented != "\"\"") r = r.substr(1, r.size() - 2);
  if (r.front() == '[') {  // vectors: compare component by component
    std::vector<double> x, y;
    std::istringstream sr(std::regex_replace(r, std::regex("[\\[\\],]"), " ")),
        sd(std::regex_replace(documented, std::regex("[\\[\\],]"), " "));
    for (double v; sr >> v;) x.push_back(v);
    for (double v; sd >> v;) y.push_back(v);
    return x == y;
  }
  return r == documented;
}

/// The documented default for dimension `dim`: "A (2D), B (3D)" gives A or B.
std::string for_dimension(const std::string& def, int dim) {
  std::smatch m;
  if (std::regex_match(def, m, std::regex("(.*) \\(2D\\), (.*) \\(3D\\)"))) return dim == 2 ? m[1] : m[2];
  return def;
}

bool is_derived(const std::string& def) { return def.size() > 1 && def.front() == '*' && def.back() == '*'; }

}  // namespace

TEST(CaseReference, EveryKeyReadIsDocumented) {
  const auto doc = documented_keys();
  ASSERT_GT(doc.size(), 60u);
  for (const CaseParams& p : {minimal_case(2), minimal_case(3), full_case()})
    for (const auto& [key, value] : p.resolved)
      EXPECT_TRUE(doc.count(documented_as(key, doc))) << "key '" << key << "' is read but not in docs/case-reference.md";
}

TEST(CaseReference, EveryDocumentedKeyIsRead) {
  std::set<std::string> read;
  const auto doc = documented_keys();
  for (const CaseParams& p : {minimal_case(2), minimal_case(3), full_case()})
    for (const auto& [key, value] : p.resolved) {
      const std::string k = documented_as(key, doc);
      read.insert(k);
      for (std::size_t dot = k.find('.'); dot != std::string::npos; dot = k.find('.', dot + 1))
        read.insert(k.substr(0, dot));  // `probes[].name` read: `probes` is too
      if (k.find("[]") != std::string::npos) read.insert(k.substr(0, k.find("[]")));
    }
  for (const auto& [key, def] : doc)
    EXPECT_TRUE(read.count(key)) << "docs/case-reference.md lists '" << key << "', which the reader does not read";
}

TEST(CaseReference, LiteralDefaultsAreTheReadersDefaults) {
  const auto doc = documented_keys();
  const CaseParams full = full_case();
  int checked = 0;
  for (const int dim : {2, 3}) {
    const CaseParams p = minimal_case(dim);
    for (const auto& [key, def_text] : doc) {
      const std::string def = for_dimension(def_text, dim);
      if (def == "required" || def.rfind("required (", 0) == 0 || is_derived(def)) continue;
      if (dim == 3 && key == "dimension") continue;  // set by the 3D case
      if (def == "none") {  // a list: absent unless given
        for (const auto& [k, v] : p.resolved)
          EXPECT_NE(documented_as(k, doc), key) << key << " is documented as none but the minimal case has " << k;
        continue;
      }
      // List entries' keys: the full case's first entry leaves its optional keys unset.
      const bool entry = key.find("[]") != std::string::npos;
      const CaseParams& from = entry ? full : p;
      const std::string k = entry ? std::regex_replace(key, std::regex("\\[\\]"), ".0") : key;
      const auto it = from.resolved.find(k);
      ASSERT_NE(it, from.resolved.end()) << "no value read for '" << k << "'";
      EXPECT_TRUE(same_value(it->second, def))
          << key << ": docs/case-reference.md says " << def << ", the reader applies " << it->second << " in "
          << dim << "D";
      ++checked;
    }
  }
  EXPECT_GE(checked, 95);  // 48 literal defaults in 2D, 47 more in 3D
}
