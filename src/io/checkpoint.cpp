/// @file checkpoint.cpp
/// Checkpoint files: write (collective, .tmp + rename), inspect (before any work), read.
#include "mrmps/io/checkpoint.hpp"

#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "mrmps/io/checksum.hpp"
#include "mrmps/io/files.hpp"
#include "mrmps/io/hdf5_util.hpp"
#include "mrmps/parallel/collective.hpp"

namespace mrmps {
namespace {

const char* const kFormat = "mrmps checkpoint";
const int kVersion = 2;  // 2: with the attributes `checksum` and `parameters`

/// Global rows read at a time when a checkpoint is verified on one rank.
const std::size_t kChunkRows = 1 << 20;

void write_string_attribute(hid_t loc, const char* name, const std::string& s) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, std::max<std::size_t>(1, s.size()));
  write_attribute(loc, name, type, s.c_str());
  H5Tclose(type);
}

void write_array_attribute(hid_t loc, const char* name, hid_t type, hsize_t n, const void* v) {
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t a = H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  h5check(H5Awrite(a, type, v), name);
  H5Aclose(a);
  H5Sclose(space);
}

/// Read attribute `name` (scalar or array) into v; false when it is missing.
bool read_attribute(hid_t loc, const char* name, hid_t type, void* v) {
  if (H5Aexists(loc, name) <= 0) return false;
  const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  const herr_t e = H5Aread(a, type, v);
  H5Aclose(a);
  return e >= 0;
}

/// A 1-D float64 attribute of any length (empty when missing).
std::vector<double> read_doubles_attribute(hid_t loc, const char* name) {
  std::vector<double> v;
  if (H5Aexists(loc, name) <= 0) return v;
  const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  const hid_t space = H5Aget_space(a);
  v.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  if (H5Aread(a, H5T_NATIVE_DOUBLE, v.data()) < 0) v.clear();
  H5Sclose(space);
  H5Aclose(a);
  return v;
}

std::string read_string_attribute(hid_t loc, const char* name) {
  if (H5Aexists(loc, name) <= 0) return "";
  const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  const hid_t type = H5Aget_type(a);
  std::string s;
  if (H5Tget_class(type) == H5T_STRING && !H5Tis_variable_str(type)) {
    s.assign(H5Tget_size(type), '\0');
    H5Aread(a, type, s.data());
    s.resize(s.find('\0') == std::string::npos ? s.size() : s.find('\0'));
  }
  H5Tclose(type);
  H5Aclose(a);
  return s;
}

/// Rows of a dataset (-1 when it is missing).
long long dataset_rows(hid_t file, const char* name) {
  if (H5Lexists(file, name, H5P_DEFAULT) <= 0) return -1;
  const hid_t d = H5Dopen2(file, name, H5P_DEFAULT);
  const hid_t s = H5Dget_space(d);
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(s, dims, nullptr);
  H5Sclose(s);
  H5Dclose(d);
  return static_cast<long long>(dims[0]);
}

std::string checkpoint_name(long step) {
  char s[32];
  std::snprintf(s, sizeof s, "%06ld.h5", step);
  return s;
}

/// The checksum of the small datasets and the run-state attributes (the same on every rank).
void add_header_checksum(Checksum& c, const RunState& run, const std::vector<int64_t>& counts,
                         const std::vector<int>& cell_owners, const std::vector<double>& field_time,
                         const std::vector<int64_t>& field_count) {
  c.add("rank_count", counts, counts.size(), 0);
  c.add("cell_owner", cell_owners, cell_owners.size(), 0);
  c.add("field_time", field_time, field_time.size(), 0);
  c.add("field_count", field_count, field_count.size(), 0);
  c.add_value("step", run.step);
  c.add_value("time", run.time);
  c.add_value("dt", run.dt);
  c.add_value("next_output", run.next_output);
  c.add_value("p_ref", run.p_ref);
  c.add_value("dt_start", run.dt_start);
  c.add_value("ppe_iterations", run.ppe_iterations);
  c.add_value("last_output_step", run.last_output_step);
  c.add("body_state", run.bodies, run.bodies.size(), 0);
  c.add("balance_state", run.balance, run.balance.size(), 0);
  if (run.next_id >= 0) c.add_value("next_id", run.next_id);  // runs with refinement regions only
}

/// The resolved parameters as the attribute `parameters` holds them: "key: value" lines.
std::string parameters_text(const std::map<std::string, std::string>& resolved) {
  std::string s;
  for (const auto& [key, value] : resolved) s += key + ": " + value + "\n";
  return s;
}

std::map<std::string, std::string> parse_parameters(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const std::size_t colon = line.find(": ");
    if (colon != std::string::npos) out[line.substr(0, colon)] = line.substr(colon + 2);
  }
  return out;
}

/// Keys a restart may change: how long it runs, what it writes, how it is parallelised and
/// solved (docs/output.md, "Restart").
bool may_change(const std::string& key, const std::vector<std::string>& allowed) {
  static const char* const kFree[] = {"time.end", "time.max_steps", "output.", "checkpoint.", "balance.",
                                      "petsc.",   "restart",        "restart_allow"};
  auto matches = [&](const std::string& k) {
    return key == k || (!k.empty() && k.back() == '.' && key.rfind(k, 0) == 0) ||
           key.rfind(k + ".", 0) == 0;
  };
  for (const char* k : kFree)
    if (matches(k)) return true;
  for (const auto& k : allowed)
    if (matches(k)) return true;
  return false;
}

/// The keys whose values differ between the checkpoint's run and this case (and may not).
std::string changed_physics(const std::map<std::string, std::string>& before, const CaseParams& p) {
  std::string list;
  auto value = [](const std::map<std::string, std::string>& m, const std::string& k) {
    const auto it = m.find(k);
    return it == m.end() ? std::string("(not set)") : it->second;
  };
  std::set<std::string> keys;
  for (const auto& [k, v] : before) keys.insert(k);
  for (const auto& [k, v] : p.resolved) keys.insert(k);
  int n = 0;
  for (const auto& k : keys) {
    const std::string a = value(before, k), b = value(p.resolved, k);
    if (a == b || may_change(k, p.restart_allow)) continue;
    if (n++ < 8) list += (list.empty() ? "" : ", ") + k + " (" + a + " there, " + b + " here)";
  }
  if (n > 8) list += " and " + std::to_string(n - 8) + " more";
  return list;
}

/// Recompute the checksum of an open checkpoint from its datasets (serially, on one rank).
uint64_t file_checksum(hid_t file, const RunState& run, const std::vector<FieldSeries::Entry>& fields) {
  Checksum c;
  const long long total = dataset_rows(file, "id");
  if (total < 0) throw RunError("dataset id");
  Particles P;
  for (long long first = 0; first < total; first += kChunkRows) {
    const std::size_t n = static_cast<std::size_t>(std::min<long long>(kChunkRows, total - first));
    P.resize(n);
    Particles::fields(P, FieldRole::kState, [&](const char* name, auto& v) {
      read_field(file, name, first, n, v, false);
      c.add(name, v, n, first);
    });
  }
  const long long nr = dataset_rows(file, "rank_count"), nc = dataset_rows(file, "cell_owner");
  if (nr < 0 || nc < 0) throw RunError("datasets rank_count, cell_owner");
  std::vector<int64_t> counts(nr), fn;
  std::vector<int> owners(nc);
  std::vector<double> ft;
  read_dataset(file, "rank_count", H5T_NATIVE_INT64, 0, nr, 1, counts.data(), false);
  read_dataset(file, "cell_owner", H5T_NATIVE_INT32, 0, nc, 1, owners.data(), false);
  for (const auto& e : fields) {
    ft.push_back(e.time);
    fn.push_back(e.n);
  }
  add_header_checksum(c, run, counts, owners, ft, fn);
  return c.value();
}

/// The header attributes and the field-series entries (every rank reads all of them).
void read_info(hid_t file, CheckpointInfo& c, bool parallel) {
  int64_t i64 = 0;
  auto get_long = [&](const char* name, long& v) {
    if (!read_attribute(file, name, H5T_NATIVE_INT64, &i64)) throw RunError(std::string("attribute ") + name);
    v = static_cast<long>(i64);
  };
  auto get_double = [&](const char* name, double& v) {
    if (!read_attribute(file, name, H5T_NATIVE_DOUBLE, &v)) throw RunError(std::string("attribute ") + name);
  };
  long dim = 0, nranks = 0, iters = 0;
  get_long("dimension", dim);
  get_long("nranks", nranks);
  c.dim = static_cast<int>(dim);
  c.nranks = static_cast<int>(nranks);
  RunState& r = c.run;
  get_long("step", r.step);
  get_double("time", r.time);
  get_double("dt", r.dt);
  get_double("next_output", r.next_output);
  get_double("p_ref", r.p_ref);
  get_double("dt_start", r.dt_start);
  get_long("ppe_iterations", iters);
  r.ppe_iterations = iters;
  get_long("last_output_step", r.last_output_step);
  r.bodies = read_doubles_attribute(file, "body_state");
  r.balance = read_doubles_attribute(file, "balance_state");  // absent in the oldest checkpoints
  int64_t next_id = -1;
  if (read_attribute(file, "next_id", H5T_NATIVE_INT64, &next_id)) r.next_id = next_id;  // refinement only
  const long long k = dataset_rows(file, "field_time");
  if (k < 0 || dataset_rows(file, "field_count") != k) throw RunError("datasets field_time, field_count");
  std::vector<double> t(k);
  std::vector<int64_t> n(k);
  read_dataset(file, "field_time", H5T_NATIVE_DOUBLE, 0, k, 1, t.data(), parallel);
  read_dataset(file, "field_count", H5T_NATIVE_INT64, 0, k, 1, n.data(), parallel);
  c.fields.clear();
  for (long long j = 0; j < k; ++j) c.fields.push_back({t[j], static_cast<long long>(n[j])});
}

/// Why this case cannot continue from the open checkpoint `file` ("" when it can).
std::string incompatibility(hid_t file, const CheckpointInfo& c, const CaseParams& p, const CellGrid& grid) {
  if (c.run.bodies.size() != 9 * p.bodies.list.size())
    return "it holds the state of " + std::to_string(c.run.bodies.size() / 9) + " bodies, this case has " +
           std::to_string(p.bodies.list.size());
  if (c.dim != p.dim)
    return "it is a checkpoint of a " + std::to_string(c.dim) + "D case, this case is " + std::to_string(p.dim) + "D";
  double origin[3] = {0, 0, 0}, h = 0;
  int64_t n[3] = {0, 0, 0};
  const bool ok = read_attribute(file, "grid_origin", H5T_NATIVE_DOUBLE, origin) &&
                  read_attribute(file, "grid_h", H5T_NATIVE_DOUBLE, &h) &&
                  read_attribute(file, "grid_n", H5T_NATIVE_INT64, n);
  bool same = ok && std::abs(h - grid.h) <= 1e-12 * grid.h;
  for (int d = 0; d < 3 && same; ++d)
    same = n[d] == grid.n[d] && std::abs(origin[d] - grid.origin[d]) <= 1e-12 * std::max(1.0, std::abs(grid.origin[d]));
  if (!same)
    return "its cell grid differs from this case's (particles.spacing, resolution.zones, kernel.re_lap, "
           "geometry.tank or geometry.tank.layers changed since it was written)";
  if (read_doubles_attribute(file, "levels") != p.levels())
    return "its particle sizes (resolution levels) differ from this case's (particles.spacing or "
           "resolution.zones changed since it was written)";
  if (c.nranks < 1 || dataset_rows(file, "rank_count") != c.nranks ||
      dataset_rows(file, "cell_owner") != grid.count())
    return "its partition datasets (rank_count, cell_owner) are missing or of the wrong size";
  return "";
}

}  // namespace

std::string write_checkpoint(MPI_Comm comm, const CaseParams& p, const CellGrid& grid, const RunState& run,
                             const std::vector<FieldSeries::Entry>& fields, const std::vector<int>& cell_owners,
                             const Particles& P) {
  namespace fs = std::filesystem;
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const std::string dir = p.output.dir + "/checkpoints", path = dir + "/" + checkpoint_name(run.step);
  std::string err;
  if (rank == 0) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) err = "cannot create " + dir + ": " + ec.message();
  }
  collective_error(comm, err);

  const long long n = static_cast<long long>(P.n_owned);
  const GlobalRows rows = global_rows(comm, n);
  const long long offset = rows.offset, total = rows.total;
  std::vector<int64_t> counts(size, 0);
  const int64_t n64 = n;
  MPI_Allgather(&n64, 1, MPI_INT64_T, counts.data(), 1, MPI_INT64_T, comm);
  const hsize_t k = fields.size();
  std::vector<double> ft(k);
  std::vector<int64_t> fn(k);
  for (hsize_t j = 0; j < k; ++j) {
    ft[j] = fields[j].time;
    fn[j] = fields[j].n;
  }
  // The checksum: the particles' rows of every rank, then the header (the same on all ranks).
  Checksum sum;
  Particles::fields(P, FieldRole::kState,
                    [&](const char* name, const auto& v) { sum.add(name, v, P.n_owned, static_cast<uint64_t>(offset)); });
  uint64_t particles_sum = sum.value(), all_sum = 0;
  MPI_Allreduce(&particles_sum, &all_sum, 1, MPI_UINT64_T, MPI_SUM, comm);
  Checksum header;
  add_header_checksum(header, run, counts, cell_owners, ft, fn);
  header.combine(all_sum);
  const uint64_t checksum = header.value();

  const bool r0 = rank == 0;
  auto contents = [&](hid_t file) {
    // Header: format, case, run state, cell grid.
    write_string_attribute(file, "format", kFormat);
    write_string_attribute(file, "case_file", p.case_file);
    const int64_t ints[] = {kVersion, p.dim, size, run.step, run.ppe_iterations, run.last_output_step};
    const char* int_names[] = {"version", "dimension", "nranks", "step", "ppe_iterations", "last_output_step"};
    for (int k = 0; k < 6; ++k) write_attribute(file, int_names[k], H5T_NATIVE_INT64, &ints[k]);
    const double reals[] = {run.time, run.dt, run.next_output, run.p_ref, run.dt_start, grid.h};
    const char* real_names[] = {"time", "dt", "next_output", "p_ref", "dt_start", "grid_h"};
    for (int k = 0; k < 6; ++k) write_attribute(file, real_names[k], H5T_NATIVE_DOUBLE, &reals[k]);
    const int64_t gn[3] = {grid.n[0], grid.n[1], grid.n[2]};
    write_array_attribute(file, "grid_n", H5T_NATIVE_INT64, 3, gn);
    write_array_attribute(file, "grid_origin", H5T_NATIVE_DOUBLE, 3, grid.origin.data());
    const std::vector<double> levels = p.levels();
    write_array_attribute(file, "levels", H5T_NATIVE_DOUBLE, levels.size(), levels.data());
    if (!run.bodies.empty())
      write_array_attribute(file, "body_state", H5T_NATIVE_DOUBLE, run.bodies.size(), run.bodies.data());
    if (!run.balance.empty())
      write_array_attribute(file, "balance_state", H5T_NATIVE_DOUBLE, run.balance.size(), run.balance.data());
    if (run.next_id >= 0) {
      const int64_t next_id = run.next_id;
      write_attribute(file, "next_id", H5T_NATIVE_INT64, &next_id);
    }

    // Particles: each rank's owned block, in its local order (rank order in the file).
    write_particle_fields(file, total, offset, P, false);

    // Partition and field series: rank 0 writes them whole.
    write_dataset(file, "rank_count", H5T_NATIVE_INT64, size, 0, r0 ? size : 0, 1, counts.data());
    write_dataset(file, "cell_owner", H5T_NATIVE_INT32, cell_owners.size(), 0, r0 ? cell_owners.size() : 0, 1,
                  cell_owners.data());
    write_dataset(file, "field_time", H5T_NATIVE_DOUBLE, k, 0, r0 ? k : 0, 1, ft.data());
    write_dataset(file, "field_count", H5T_NATIVE_INT64, k, 0, r0 ? k : 0, 1, fn.data());
    write_attribute(file, "checksum", H5T_NATIVE_UINT64, &checksum);
    write_string_attribute(file, "parameters", parameters_text(p.resolved));
  };
  // The particles' state and the partition, and room for HDF5's own data.
  const double bytes = 1.05 * (double(total) * double(Particles::state_bytes()) + 4.0 * cell_owners.size()) + 2.5e5;
  write_whole_file(comm, path, bytes, contents);
  std::string error;
  if (r0) try {  // `latest` only once the checkpoint has its name
      write_text_file(dir + "/latest", fs::absolute(path).lexically_normal().string() + "\n");
    } catch (const RunError& e) {
      error = e.what();
    }
  collective_error(comm, error);
  return path;
}

std::string resolve_restart(const std::string& given) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p(given);
  if (fs::is_directory(p, ec)) {
    if (fs::is_regular_file(p / "checkpoints" / "latest", ec)) p = p / "checkpoints" / "latest";
    else if (fs::is_regular_file(p / "latest", ec)) p = p / "latest";
    else return given;
  }
  if (!fs::is_regular_file(p, ec) || fs::file_size(p, ec) > 4096 || H5Fis_hdf5(p.c_str()) > 0)
    return p == fs::path(given) ? given : p.string();
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return !line.empty() && fs::is_regular_file(line, ec) ? line : given;
}

CheckpointInfo inspect_checkpoint(MPI_Comm comm, const std::string& path, const CaseParams& p,
                                  const CellGrid& grid) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  CheckpointInfo c;
  std::string err;
  if (rank == 0) {
    const std::string what = "key 'restart': checkpoint '" + path + "' ";
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      err = what + "does not exist (or is not a file)";
    } else {
      H5E_auto2_t func;
      void* data;
      H5Eget_auto2(H5E_DEFAULT, &func, &data);
      H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // our message instead of HDF5's stack
      const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
      if (file < 0) {
        err = what + "cannot be opened as an HDF5 file";
      } else if (read_string_attribute(file, "format") != kFormat) {
        err = what + "is not an mrmps checkpoint (no attribute format = \"" + kFormat + "\")";
      } else {
        int64_t version = 0;
        read_attribute(file, "version", H5T_NATIVE_INT64, &version);
        try {
          if (version != kVersion) throw RunError("version " + std::to_string(version));
          read_info(file, c, false);
          uint64_t stored = 0;
          if (!read_attribute(file, "checksum", H5T_NATIVE_UINT64, &stored)) throw RunError("attribute checksum");
          std::string why = incompatibility(file, c, p, grid);
          if (why.empty() && file_checksum(file, c.run, c.fields) != stored)
            err = what + "is damaged: its data do not match the checksum written with it (a block changed or "
                  "was lost after it was written); restart from an earlier checkpoint";
          const std::string changed = changed_physics(parse_parameters(read_string_attribute(file, "parameters")), p);
          if (err.empty() && why.empty() && !changed.empty())
            why = "the case changed since it was written: " + changed +
                  "; a restart continues the same run: give those values, or list the keys in restart_allow to "
                  "change them deliberately";
          if (!why.empty()) err = what + "cannot continue this case: " + why;
        } catch (const RunError& e) {
          err = what + "is incomplete or of another format version (" + e.what() + ")";
        }
      }
      if (file >= 0) H5Fclose(file);
      H5Eset_auto2(H5E_DEFAULT, func, data);
    }
  }
  try {
    collective_error(comm, err);
  } catch (const RunError& e) {
    throw CaseError(e.what());
  }
  return c;
}

CheckpointData read_checkpoint(MPI_Comm comm, const std::string& path) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl);
  H5Pclose(fapl);
  if (file < 0) throw RunError("cannot open checkpoint " + path);
  CheckpointData d;
  try {
    read_info(file, d.info, true);
    const long long total = dataset_rows(file, "id");
    d.own_block = d.info.nranks == size;
    hsize_t offset = 0, n = total;
    if (d.own_block) {
      // Same rank count: this rank's saved block and the saved partition.
      std::vector<int64_t> counts(size);
      read_dataset(file, "rank_count", H5T_NATIVE_INT64, 0, size, 1, counts.data(), true);
      for (int r = 0; r < rank; ++r) offset += counts[r];
      n = counts[rank];
      d.cell_owners.resize(dataset_rows(file, "cell_owner"));
      read_dataset(file, "cell_owner", H5T_NATIVE_INT32, 0, d.cell_owners.size(), 1, d.cell_owners.data(), true);
    }
    Particles& P = d.particles;
    P.resize(n);
    Particles::fields(P, FieldRole::kState,
                      [&](const char* name, auto& v) { read_field(file, name, offset, n, v, true); });
    P.n_owned = P.size_all();
  } catch (const RunError& e) {
    H5Fclose(file);
    throw RunError("reading checkpoint " + path + ": " + e.what());
  }
  H5Fclose(file);
  return d;
}

}  // namespace mrmps
