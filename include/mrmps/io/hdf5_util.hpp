#pragma once
/// @file hdf5_util.hpp
/// Helpers for the parallel HDF5 files (fields, checkpoints): datasets of rows written and read
/// collectively, and the particle fields of Particles::fields as datasets of their own names.
#include <hdf5.h>
#include <mpi.h>

#include <functional>

#include <string>
#include <vector>

#include "mrmps/numerics/particles.hpp"

namespace mrmps {

/// Throw RunError naming `what` when an HDF5 call failed (e < 0), with HDF5's innermost
/// description of the failure (e.g. the system's reason of a failed write).
void h5check(herr_t e, const char* what);
/// HDF5's innermost description of the last failure ("" when none); clears the error stack.
std::string hdf5_error_detail();
/// Stop HDF5 from printing its error stack: mrmps reports the failure itself (h5check).
void quiet_hdf5_errors();
/// Close a file; false when HDF5 could not (the disk filled during the write). Such a file
/// stays open inside HDF5, which crashes when it later tries again (close_hdf5).
bool close_file(hid_t file);
/// Close HDF5 while MPI still runs. Returns false when a file could not be closed before
/// (close_file): then HDF5 is left as it is, since closing it would crash, and the caller ends
/// the job with MPI_Abort instead of MPI_Finalize. Call before PetscFinalize.
bool close_hdf5();
/// Select rows [start[0], start[0] + count[0]) of the file space (the memory space is the
/// whole of `mspace`); with no rows, select nothing in both.
void select_rows(hid_t fspace, hid_t mspace, const hsize_t* start, const hsize_t* count);
/// Write a dataset of `cols` columns (collective): global rows [offset, offset + n) from this
/// rank, `total` rows in all. When the write fails on any rank every rank throws RunError
/// (with an empty message where it did not fail), so that none waits in the next call.
void write_dataset(hid_t file, const char* name, hid_t type, hsize_t total, hsize_t offset, hsize_t n,
                   hsize_t cols, const void* data);
/// Read rows [offset, offset + n) of a dataset of `cols` columns; collective when `parallel`.
void read_dataset(hid_t file, const char* name, hid_t type, hsize_t offset, hsize_t n, hsize_t cols, void* data,
                  bool parallel);
/// Write a scalar attribute of `loc`.
void write_attribute(hid_t loc, const char* name, hid_t type, const void* v);

/// This rank's first row and the rows of all ranks when each holds n rows, in rank order.
struct GlobalRows {
  long long offset, total;
};
GlobalRows global_rows(MPI_Comm comm, long long n);

/// Write a parallel HDF5 file as a whole (collective): rank 0 checks that the file system has
/// `bytes` free, every rank creates `path`.tmp with the MPI-IO driver and `contents(file)`
/// writes it; the file is closed and, when every rank succeeded, flushed and renamed to `path`
/// by rank 0 (else removed). On any failure every rank throws RunError "writing PATH: reason";
/// an earlier file at `path` stays as it was.
void write_whole_file(MPI_Comm comm, const std::string& path, double bytes,
                      const std::function<void(hid_t)>& contents);

/// The file type of a particle field: its HDF5 type and columns; the element type in the file
/// (a flag of one byte is written as a 32-bit integer, as the field files always held).
template <class T>
struct FileType;
template <>
struct FileType<double> {
  using Elem = double;
  static constexpr int cols = 1;
  static hid_t h5() { return H5T_NATIVE_DOUBLE; }
  static const char* xdmf() { return "Float"; }
};
template <>
struct FileType<Vec3> {
  using Elem = double;
  static constexpr int cols = 3;
  static hid_t h5() { return H5T_NATIVE_DOUBLE; }
  static const char* xdmf() { return "Float"; }
};
template <>
struct FileType<int32_t> {
  using Elem = int32_t;
  static constexpr int cols = 1;
  static hid_t h5() { return H5T_NATIVE_INT32; }
  static const char* xdmf() { return "Int"; }
};
template <>
struct FileType<int64_t> {
  using Elem = int64_t;
  static constexpr int cols = 1;
  static hid_t h5() { return H5T_NATIVE_INT64; }
  static const char* xdmf() { return "Int"; }
};
template <>
struct FileType<uint8_t> {
  using Elem = int32_t;
  static constexpr int cols = 1;
  static hid_t h5() { return H5T_NATIVE_INT32; }
  static const char* xdmf() { return "Int"; }
};

/// Write entries [0, n) of a particle field as the rows [offset, offset + n) of `total`
/// (collective).
template <class T>
void write_field(hid_t file, const char* name, hsize_t total, hsize_t offset, std::size_t n, const std::vector<T>& v) {
  using F = FileType<T>;
  std::vector<typename F::Elem> buf(n * F::cols);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < F::cols; ++d) {
      if constexpr (F::cols == 1) buf[i] = static_cast<typename F::Elem>(v[i]);
      else buf[F::cols * i + d] = v[i][d];
    }
  write_dataset(file, name, F::h5(), total, offset, n, F::cols, buf.data());
}

/// Read rows [offset, offset + n) of a particle field into entries [0, n) of v (v has n entries).
template <class T>
void read_field(hid_t file, const char* name, hsize_t offset, std::size_t n, std::vector<T>& v, bool parallel) {
  using F = FileType<T>;
  std::vector<typename F::Elem> buf(n * F::cols);
  read_dataset(file, name, F::h5(), offset, n, F::cols, buf.data(), parallel);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < F::cols; ++d) {
      if constexpr (F::cols == 1) v[i] = static_cast<T>(buf[i]);
      else v[i][d] = buf[F::cols * i + d];
    }
}

/// The owned particles' fields of a role (kState: checkpoints; kState and kDerived: field
/// files) as datasets named as the fields (collective; this rank's rows are
/// [offset, offset + P.n_owned) of `total`).
void write_particle_fields(hid_t file, hsize_t total, hsize_t offset, const Particles& P, bool with_derived);

}  // namespace mrmps
