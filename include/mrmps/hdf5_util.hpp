#pragma once
/// @file hdf5_util.hpp
/// Small helpers for the parallel HDF5 files (fields, checkpoints); defined in io.cpp.
#include <hdf5.h>

#include <vector>

#include "mrmps/particles.hpp"

namespace mrmps {

/// Throw RunError naming `what` when an HDF5 call failed (e < 0).
void h5check(herr_t e, const char* what);
/// The first m vectors of v as m x 3 doubles (row-major) in buf; returns buf.data().
const double* pack_rows(const std::vector<Vec3>& v, std::size_t m, std::vector<double>& buf);
/// Select rows [start[0], start[0] + count[0]) of the file space (the memory space is the
/// whole of `mspace`); with no rows, select nothing in both.
void select_rows(hid_t fspace, hid_t mspace, const hsize_t* start, const hsize_t* count);
/// Write a dataset of `cols` columns (collective): global rows [offset, offset + n) from this
/// rank, `total` rows in all.
void write_dataset(hid_t file, const char* name, hid_t type, hsize_t total, hsize_t offset, hsize_t n,
                   hsize_t cols, const void* data);
/// The particle rows that field files and checkpoints both hold, pressure first: pressure,
/// position, velocity, kind, size, id of the owned particles (collective; this rank's rows are
/// [offset, offset + P.n_owned) of `total`).
void write_particle_rows(hid_t file, hsize_t total, hsize_t offset, const Particles& P);
/// Write a scalar attribute of `loc`.
void write_attribute(hid_t loc, const char* name, hid_t type, const void* v);

}  // namespace mrmps
