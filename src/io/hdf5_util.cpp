/// @file hdf5_util.cpp
/// Collective datasets of rows and attributes in the parallel HDF5 files.
#include "mrmps/io/hdf5_util.hpp"

#include <string>

#include "mrmps/errors.hpp"

namespace mrmps {

void h5check(herr_t e, const char* what) {
  if (e < 0) throw RunError(std::string("HDF5 error in ") + what);
}

void select_rows(hid_t fspace, hid_t mspace, const hsize_t* start, const hsize_t* count) {
  if (count[0] > 0)
    h5check(H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start, nullptr, count, nullptr), "select");
  else {  // a rank with no rows still takes part in the collective call
    H5Sselect_none(fspace);
    H5Sselect_none(mspace);
  }
}

void write_dataset(hid_t file, const char* name, hid_t type, hsize_t total, hsize_t offset, hsize_t n,
                   hsize_t cols, const void* data) {
  const int rank = cols > 1 ? 2 : 1;
  hsize_t dims[2] = {total, cols}, start[2] = {offset, 0}, count[2] = {n, cols};
  const hid_t fspace = H5Screate_simple(rank, dims, nullptr);
  const hid_t dset = H5Dcreate2(file, name, type, fspace, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (dset < 0) throw RunError(std::string("HDF5: cannot create dataset ") + name);
  const hid_t mspace = H5Screate_simple(rank, count, nullptr);
  select_rows(fspace, mspace, start, count);
  const hid_t xfer = H5Pcreate(H5P_DATASET_XFER);
  H5Pset_dxpl_mpio(xfer, H5FD_MPIO_COLLECTIVE);
  const herr_t e = H5Dwrite(dset, type, mspace, fspace, xfer, data);
  H5Pclose(xfer);
  H5Sclose(mspace);
  H5Sclose(fspace);
  H5Dclose(dset);
  h5check(e, name);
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

void write_particle_fields(hid_t file, hsize_t total, hsize_t offset, const Particles& P, bool with_derived) {
  Particles::fields(P, [&](const char* name, const auto& v, FieldRole role, const auto&) {
    if (role == FieldRole::kState || (with_derived && role == FieldRole::kDerived))
      write_field(file, name, total, offset, P.n_owned, v);
  });
}

}  // namespace mrmps
