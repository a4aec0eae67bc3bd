/// @file checkpoint.cpp
/// Checkpoint files: write (collective, .tmp + rename), inspect (before any work), read.
#include "mrmps/io/checkpoint.hpp"

#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "mrmps/io/files.hpp"
#include "mrmps/io/hdf5_util.hpp"
#include "mrmps/parallel/collective.hpp"

namespace mrmps {
namespace {

const char* const kFormat = "mrmps checkpoint";
const int kVersion = 1;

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
  const std::string tmp = path + ".tmp";
  std::string err;
  if (rank == 0) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) err = "cannot create " + dir + ": " + ec.message();
  }
  collective_error(comm, err);

  const long long n = static_cast<long long>(P.n_owned);
  long long offset = 0, total = 0;
  MPI_Exscan(&n, &offset, 1, MPI_LONG_LONG, MPI_SUM, comm);
  if (rank == 0) offset = 0;
  MPI_Allreduce(&n, &total, 1, MPI_LONG_LONG, MPI_SUM, comm);
  std::vector<int64_t> counts(size, 0);
  const int64_t n64 = n;
  MPI_Gather(&n64, 1, MPI_INT64_T, counts.data(), 1, MPI_INT64_T, 0, comm);

  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL);
  const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (file < 0) throw RunError("cannot create checkpoint " + tmp);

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

  // Particles: each rank's owned block, in its local order (rank order in the file).
  write_particle_fields(file, total, offset, P, false);

  // Partition and field series: rank 0 writes them whole.
  const bool r0 = rank == 0;
  write_dataset(file, "rank_count", H5T_NATIVE_INT64, size, 0, r0 ? size : 0, 1, counts.data());
  write_dataset(file, "cell_owner", H5T_NATIVE_INT32, cell_owners.size(), 0, r0 ? cell_owners.size() : 0, 1,
                cell_owners.data());
  const hsize_t k = fields.size();
  std::vector<double> ft(k);
  std::vector<int64_t> fn(k);
  for (hsize_t j = 0; j < k; ++j) {
    ft[j] = fields[j].time;
    fn[j] = fields[j].n;
  }
  write_dataset(file, "field_time", H5T_NATIVE_DOUBLE, k, 0, r0 ? k : 0, 1, ft.data());
  write_dataset(file, "field_count", H5T_NATIVE_INT64, k, 0, r0 ? k : 0, 1, fn.data());
  h5check(H5Fclose(file), "H5Fclose");
  MPI_Barrier(comm);
  if (r0) {
    commit_file(tmp, path);
    const std::string latest = dir + "/latest";
    write_text_file(latest, fs::absolute(path).lexically_normal().string() + "\n");
  }
  MPI_Barrier(comm);
  return path;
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
          const std::string why = incompatibility(file, c, p, grid);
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
