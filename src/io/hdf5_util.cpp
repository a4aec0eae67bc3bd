/// @file hdf5_util.cpp
/// Collective datasets of rows and attributes in the parallel HDF5 files.
#include "mrmps/io/hdf5_util.hpp"

#include <mpi.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "mrmps/errors.hpp"
#include "mrmps/io/files.hpp"
#include "mrmps/parallel/collective.hpp"

namespace mrmps {

namespace {

/// H5Ewalk2 callback (walking upward, from the innermost entry): keep the first description.
herr_t keep_description(unsigned, const H5E_error2_t* err, void* out) {
  auto* s = static_cast<std::string*>(out);
  if (s->empty() && err->desc && *err->desc) *s = err->desc;
  return 0;
}

}  // namespace

std::string hdf5_error_detail() {
  std::string innermost;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_description, &innermost);
  H5Eclear2(H5E_DEFAULT);
  return innermost;
}

void quiet_hdf5_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

namespace {
bool g_unclosed_file = false;  ///< a file close failed (close_file)
}  // namespace

bool close_file(hid_t file) {
  const bool ok = H5Fclose(file) >= 0;
  g_unclosed_file = g_unclosed_file || !ok;
  return ok;
}

bool close_hdf5() {
  if (g_unclosed_file) return false;
  H5close();
  return true;
}

void h5check(herr_t e, const char* what) {
  if (e >= 0) return;
  const std::string detail = hdf5_error_detail();
  throw RunError(std::string("HDF5 error in ") + what + (detail.empty() ? "" : ": " + detail));
}

void select_rows(hid_t fspace, hid_t mspace, const hsize_t* start, const hsize_t* count) {
  if (count[0] > 0)
    h5check(H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start, nullptr, count, nullptr), "select");
  else {  // a rank with no rows still takes part in the collective call
    H5Sselect_none(fspace);
    H5Sselect_none(mspace);
  }
}

namespace {

/// True on every rank when the call failed on some rank of the file's communicator: a write
/// that fails on one rank (a full disk) must stop all of them before the next collective call.
bool failed_anywhere(hid_t file, bool failed_here) {
  const hid_t fapl = H5Fget_access_plist(file);
  MPI_Comm comm = MPI_COMM_NULL;
  MPI_Info info = MPI_INFO_NULL;
  const bool parallel = fapl >= 0 && H5Pget_driver(fapl) == H5FD_MPIO && H5Pget_fapl_mpio(fapl, &comm, &info) >= 0;
  if (fapl >= 0) H5Pclose(fapl);
  if (!parallel) return failed_here;
  int mine = failed_here ? 1 : 0, any = 0;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, comm);
  MPI_Comm_free(&comm);
  if (info != MPI_INFO_NULL) MPI_Info_free(&info);
  return any != 0;
}

}  // namespace

void write_dataset(hid_t file, const char* name, hid_t type, hsize_t total, hsize_t offset, hsize_t n,
                   hsize_t cols, const void* data) {
  const int rank = cols > 1 ? 2 : 1;
  hsize_t dims[2] = {total, cols}, start[2] = {offset, 0}, count[2] = {n, cols};
  const hid_t fspace = H5Screate_simple(rank, dims, nullptr);
  const hid_t dset = H5Dcreate2(file, name, type, fspace, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  herr_t e = dset < 0 ? -1 : 0;
  if (dset >= 0) {
    const hid_t mspace = H5Screate_simple(rank, count, nullptr);
    select_rows(fspace, mspace, start, count);
    const hid_t xfer = H5Pcreate(H5P_DATASET_XFER);
    H5Pset_dxpl_mpio(xfer, H5FD_MPIO_COLLECTIVE);
    errno = 0;
    e = H5Dwrite(dset, type, mspace, fspace, xfer, data);
    H5Pclose(xfer);
    H5Sclose(mspace);
    H5Dclose(dset);
  }
  H5Sclose(fspace);
  // The system's reason: HDF5's stack often has none for a failed MPI-IO write, errno does.
  const int sys = errno;
  std::string detail = e < 0 ? hdf5_error_detail() : "";
  if (e < 0 && sys != 0) detail += (detail.empty() ? "" : "; ") + std::string(std::strerror(sys));
  // The ranks where it failed name the reason; the others throw an empty message, so that
  // collective_error reports a rank that knows why.
  if (failed_anywhere(file, e < 0))
    throw RunError(e < 0 ? std::string("HDF5 error in ") + name + (detail.empty() ? "" : ": " + detail) : "");
}

void read_dataset(hid_t file, const char* name, hid_t type, hsize_t offset, hsize_t n, hsize_t cols, void* data,
                  bool parallel) {
  const hid_t dset = H5Dopen2(file, name, H5P_DEFAULT);
  if (dset < 0) throw RunError(std::string("dataset ") + name + " is missing");
  const int rank = cols > 1 ? 2 : 1;
  hsize_t start[2] = {offset, 0}, count[2] = {n, cols};
  const hid_t fspace = H5Dget_space(dset);
  const hid_t mspace = H5Screate_simple(rank, count, nullptr);
  select_rows(fspace, mspace, start, count);
  const hid_t xfer = H5Pcreate(H5P_DATASET_XFER);
  if (parallel) H5Pset_dxpl_mpio(xfer, H5FD_MPIO_COLLECTIVE);
  const herr_t e = H5Dread(dset, type, mspace, fspace, xfer, data);
  H5Pclose(xfer);
  H5Sclose(mspace);
  H5Sclose(fspace);
  H5Dclose(dset);
  h5check(e, name);
}

void write_attribute(hid_t loc, const char* name, hid_t type, const void* v) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t e = a < 0 ? -1 : H5Awrite(a, type, v);
  if (a >= 0) H5Aclose(a);
  H5Sclose(space);
  h5check(e, name);
}

GlobalRows global_rows(MPI_Comm comm, long long n) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  long long offset = 0, total = 0;
  MPI_Exscan(&n, &offset, 1, MPI_LONG_LONG, MPI_SUM, comm);
  if (rank == 0) offset = 0;
  MPI_Allreduce(&n, &total, 1, MPI_LONG_LONG, MPI_SUM, comm);
  return {offset, total};
}

void write_whole_file(MPI_Comm comm, const std::string& path, double bytes,
                      const std::function<void(hid_t)>& contents) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const std::string tmp = path + ".tmp";
  std::string error;
  if (rank == 0) try {
      require_space(path, bytes);
    } catch (const RunError& e) {
      error = e.what();
    }
  collective_error(comm, error);
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL);
  const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (file < 0) {
    error = "cannot create " + tmp + ": " + hdf5_error_detail();
  } else {
    try {
      contents(file);
    } catch (const RunError& e) {
      error = e.what();
    }
    if (!close_file(file) && error.empty()) error = "closing it: " + hdf5_error_detail();
  }
  // Every rank fails together: the partial file is removed; the finished one is flushed to
  // the disk before it takes its name.
  int failed = error.empty() ? 0 : 1, any = 0;
  MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, comm);
  if (rank == 0) {
    if (any) {
      std::remove(tmp.c_str());
    } else {
      try {
        sync_file(tmp);
        commit_file(tmp, path);
      } catch (const RunError& e) {
        error = e.what();
      }
    }
  }
  collective_error(comm, error.empty() ? "" : "writing " + path + ": " + error);
}

void write_particle_fields(hid_t file, hsize_t total, hsize_t offset, const Particles& P, bool with_derived) {
  Particles::fields(P, [&](const char* name, const auto& v, FieldRole role, const auto&) {
    if (role == FieldRole::kState || (with_derived && role == FieldRole::kDerived))
      write_field(file, name, total, offset, P.n_owned, v);
  });
}

}  // namespace mrmps
