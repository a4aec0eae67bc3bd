#pragma once
/// @file hdf5_util.hpp
/// Small helpers for the parallel HDF5 files (fields, checkpoints); defined in io.cpp.
#include <hdf5.h>

namespace mrmps {

/// Throw RunError naming `what` when an HDF5 call failed (e < 0).
void h5check(herr_t e, const char* what);
/// Write a dataset of `cols` columns (collective): global rows [offset, offset + n) from this
/// rank, `total` rows in all.
void write_dataset(hid_t file, const char* name, hid_t type, hsize_t total, hsize_t offset, hsize_t n,
                   hsize_t cols, const void* data);
/// Write a scalar attribute of `loc`.
void write_attribute(hid_t loc, const char* name, hid_t type, const void* v);

}  // namespace mrmps
