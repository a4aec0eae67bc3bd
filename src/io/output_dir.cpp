/// @file output_dir.cpp
/// Creating the output directory and removing an earlier run's files.
#include "mrmps/io/output_dir.hpp"

#include <filesystem>
#include <map>

#include "mrmps/errors.hpp"
#include "mrmps/io/files.hpp"

namespace mrmps {
namespace {

namespace fs = std::filesystem;

/// The files directly in OUTDIR that mrmps writes (and their .tmp while they are written).
const char* const kRunFiles[] = {"fields.xmf", "series.h5", "crash.h5", "balance.csv", "balance.csv.prev",
                                 "status",     "summary.json"};

bool numbered(const fs::path& p, long* number = nullptr) {
  const std::string stem = p.stem().string();
  if (stem.empty() || stem.size() > 12 || stem.find_first_not_of("0123456789") != std::string::npos) return false;
  if (number) *number = std::stol(stem);
  return true;
}

/// Remove `p`; count it under `label` in `removed`. Throws RunError when it cannot be removed.
void remove_file(const fs::path& p, const std::string& label, std::map<std::string, int>& removed) {
  std::error_code ec;
  fs::remove(p, ec);
  if (ec) throw RunError("cannot remove " + p.string() + " of an earlier run: " + ec.message());
  ++removed[label];
}

}  // namespace

std::vector<std::string> prepare_output_dir(const CaseParams& p, std::size_t keep_fields, long restart_step) {
  const fs::path dir(p.output.dir);
  std::error_code ec;
  fs::create_directories(dir / "fields", ec);
  if (ec) p.fail("output.dir", "cannot create output directory '" + p.output.dir + "': " + ec.message());
  // A restart continues its run in place, or in another directory: there the earlier files
  // are another run's, removed as for a fresh run, and the series continue from copies.
  const fs::path from = p.restart.empty() ? fs::path() : fs::path(p.restart).parent_path().parent_path();
  const bool moved = !p.restart.empty() && !fs::equivalent(from, dir, ec);
  const bool fresh = p.restart.empty() || moved;
  std::map<std::string, int> removed;  // label -> files
  for (const char* name : kRunFiles) {
    const bool stale = fresh || std::string(name) == "crash.h5" || std::string(name) == "summary.json";
    for (const fs::path& f : {dir / name, dir / (std::string(name) + ".tmp")})
      if (fs::exists(f, ec) && (stale || f.extension() == ".tmp")) remove_file(f, f.filename().string(), removed);
  }
  for (const auto& e : fs::directory_iterator(dir / "fields", ec)) {
    long k = -1;
    const fs::path f = e.path();
    const bool field = f.extension() == ".h5" && numbered(f, &k);
    if (f.extension() == ".tmp" || (field && (fresh || k >= static_cast<long>(keep_fields))))
      remove_file(f, "fields/", removed);
  }
  bool later_removed = false;  // a restart drops the checkpoints after its own, and `latest` with them
  for (const auto& e : fs::directory_iterator(dir / "checkpoints", ec)) {
    long step = -1;
    const fs::path f = e.path();
    const bool later = numbered(f, &step) && f.extension() == ".h5" && step > restart_step;
    later_removed = later_removed || (!fresh && later);
    if (f.extension() == ".tmp" || (fresh && (f.extension() == ".h5" || f.filename() == "latest")) || (!fresh && later))
      remove_file(f, "checkpoints/", removed);
  }
  if (later_removed && fs::exists(dir / "checkpoints" / "latest", ec))
    remove_file(dir / "checkpoints" / "latest", "checkpoints/", removed);
  for (const char* name : {"series.h5", "balance.csv"})
    if (moved && fs::exists(from / name, ec)) {
      fs::copy_file(from / name, dir / name, fs::copy_options::overwrite_existing, ec);
      if (ec) throw RunError("cannot copy " + (from / name).string() + " to " + p.output.dir + ": " + ec.message());
    }
  try {
    write_text_file((dir / "case.yaml").string(), p.case_text);
    write_text_file((dir / "resolved.yaml").string(), p.resolved_yaml);
  } catch (const RunError& e) {
    p.fail("output.dir", "output directory '" + p.output.dir + "' is not writable: " + e.what());
  }
  std::vector<std::string> out;
  for (const auto& [label, n] : removed)
    out.push_back(label.back() == '/' ? label + " (" + std::to_string(n) + (n == 1 ? " file)" : " files)") : label);
  return out;
}

}  // namespace mrmps
