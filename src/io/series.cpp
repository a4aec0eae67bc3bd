/// @file series.cpp
/// Probe and body time series in series.h5 (serial HDF5, one rank).
#include "mrmps/io/series.hpp"

#include <algorithm>
#include <cmath>

#include "mrmps/errors.hpp"
#include "mrmps/io/files.hpp"
#include "mrmps/io/hdf5_util.hpp"

namespace mrmps {
namespace {

const hsize_t kChunkRows = 256;
const char* const kGroups[] = {"/probes", "/gauges", "/bodies"};

void h5check(herr_t e, const std::string& what) {
  if (e >= 0) return;
  const std::string detail = hdf5_error_detail();
  throw RunError("HDF5 error in series.h5: " + what + (detail.empty() ? "" : ": " + detail));
}

/// The file, opened for writing, closed by the destructor.
struct File {
  hid_t id;
  std::string path;
  explicit File(const std::string& p) : id(H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT)), path(p) {
    if (id < 0) throw RunError("cannot open " + path + " for writing: " + hdf5_error_detail());
  }
  /// Close, reporting a failure (the destructor closes silently after an error).
  void close() {
    const hid_t f = id;
    id = -1;
    if (H5Fclose(f) < 0) throw RunError("cannot write " + path + ": " + hdf5_error_detail());
  }
  ~File() {
    if (id >= 0) H5Fclose(id);
  }
};

/// Rows of a dataset (its first dimension).
hsize_t dataset_rows(hid_t dset) {
  const hid_t space = H5Dget_space(dset);
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  H5Sclose(space);
  return dims[0];
}

void create_dataset(hid_t group, const std::string& name, hsize_t width) {
  const int rank = width > 1 ? 2 : 1;
  hsize_t dims[2] = {0, width}, maxdims[2] = {H5S_UNLIMITED, width}, chunk[2] = {kChunkRows, width};
  const hid_t space = H5Screate_simple(rank, dims, maxdims);
  const hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(plist, rank, chunk);
  const hid_t d = H5Dcreate2(group, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, plist, H5P_DEFAULT);
  H5Pclose(plist);
  H5Sclose(space);
  h5check(d < 0 ? -1 : H5Dclose(d), "create dataset " + name);
}

void write_attribute(hid_t loc, const std::string& name, const std::vector<double>& v) {
  if (H5Aexists(loc, name.c_str()) > 0) H5Adelete(loc, name.c_str());
  const hsize_t n = v.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t a = H5Acreate2(loc, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  h5check(a < 0 ? -1 : H5Awrite(a, H5T_NATIVE_DOUBLE, v.data()), "attribute " + name);
  H5Aclose(a);
  H5Sclose(space);
}

/// Set the first dimension of every dataset of a group to `rows`.
void truncate_group(hid_t group, hsize_t rows) {
  H5G_info_t info;
  h5check(H5Gget_info(group, &info), "group info");
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    char name[256];
    H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT);
    const hid_t d = H5Dopen2(group, name, H5P_DEFAULT);
    if (d < 0) continue;
    hsize_t dims[2] = {0, 0};
    const hid_t space = H5Dget_space(d);
    H5Sget_simple_extent_dims(space, dims, nullptr);
    H5Sclose(space);
    dims[0] = std::min(dims[0], rows);
    h5check(H5Dset_extent(d, dims), std::string("truncate ") + name);
    H5Dclose(d);
  }
}

/// Rows of /.../time with time <= t (the rows are in time order).
hsize_t rows_until(hid_t group, double t) {
  const hid_t d = H5Dopen2(group, "time", H5P_DEFAULT);
  if (d < 0) return 0;
  std::vector<double> time(dataset_rows(d));
  if (!time.empty()) h5check(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, time.data()), "read time");
  H5Dclose(d);
  return static_cast<hsize_t>(std::upper_bound(time.begin(), time.end(), t) - time.begin());
}

}  // namespace

std::vector<std::size_t> SampleSchedule::due(double t) {
  const double eps = 1e-12 * std::max(1.0, std::abs(t));
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < interval_.size(); ++k) {
    if (interval_[k] > 0 && t < next_[k] - eps) continue;
    out.push_back(k);
    while (interval_[k] > 0 && next_[k] <= t + eps) next_[k] += interval_[k];
  }
  return out;
}

void SampleSchedule::resume(double t) {
  for (std::size_t k = 0; k < interval_.size(); ++k) {
    const double dt = interval_[k];
    next_[k] = dt > 0 ? dt * (std::floor(t / dt + 1e-9) + 1) : 0;
  }
}

void SeriesWriter::create() {
  const std::string tmp = path_ + ".tmp";
  const hid_t f = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) throw RunError("cannot create " + tmp);
  for (const char* g : kGroups) {
    const hid_t id = H5Gcreate2(f, g, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    h5check(id < 0 ? -1 : H5Gclose(id), std::string("create group ") + g);
  }
  h5check(H5Fclose(f), "close " + tmp);
  sync_file(tmp);
  commit_file(tmp, path_);
  series_.clear();
}

void SeriesWriter::resume(double t) {
  File f(path_);
  for (const char* top : kGroups) {
    if (H5Lexists(f.id, top, H5P_DEFAULT) <= 0) {
      const hid_t id = H5Gcreate2(f.id, top, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      h5check(id < 0 ? -1 : H5Gclose(id), std::string("create group ") + top);
      continue;
    }
    const hid_t g = H5Gopen2(f.id, top, H5P_DEFAULT);
    H5G_info_t info;
    h5check(H5Gget_info(g, &info), top);
    for (hsize_t k = 0; k < info.nlinks; ++k) {
      char name[256];
      H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT);
      const hid_t s = H5Gopen2(g, name, H5P_DEFAULT);
      if (s < 0) continue;
      truncate_group(s, rows_until(s, t));
      H5Gclose(s);
    }
    H5Gclose(g);
  }
  series_.clear();
}

std::size_t SeriesWriter::declare(const std::string& group, std::vector<Column> columns,
                                  const std::vector<std::pair<std::string, std::vector<double>>>& attributes) {
  File f(path_);
  Series s;
  s.group = group;
  s.columns = std::move(columns);
  hid_t g;
  if (H5Lexists(f.id, group.c_str(), H5P_DEFAULT) > 0) {
    g = H5Gopen2(f.id, group.c_str(), H5P_DEFAULT);
    s.on_disk = rows_until(g, 1e300);
  } else {
    g = H5Gcreate2(f.id, group.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0) throw RunError("HDF5 error in series.h5: create group " + group);
    for (const auto& c : s.columns) create_dataset(g, c.name, c.width);
  }
  for (const auto& [name, value] : attributes) write_attribute(g, name, value);
  H5Gclose(g);
  series_.push_back(std::move(s));
  return series_.size() - 1;
}

std::size_t SeriesWriter::add_probe(const std::string& name, const Vec3& x, double p_ref, double H) {
  return declare("/probes/" + name, {{"time", 1}, {"pressure", 1}},
                 {{"position", {x[0], x[1], x[2]}}, {"reference_pressure", {p_ref}}, {"reference_height", {H}}});
}

std::size_t SeriesWriter::add_gauge(const std::string& name, const Vec3& x) {
  return declare("/gauges/" + name, {{"time", 1}, {"height", 1}}, {{"position", {x[0], x[1], x[2]}}});
}

std::size_t SeriesWriter::add_body(const std::string& name, double mass) {
  return declare("/bodies/" + name, {{"time", 1}, {"position", 3}, {"velocity", 3}, {"force", 3}},
                 {{"mass", {mass}}});
}

void SeriesWriter::append(std::size_t k, double time, const std::vector<double>& values) {
  Series& s = series_.at(k);
  s.buffer.push_back(time);
  s.buffer.insert(s.buffer.end(), values.begin(), values.end());
}

std::size_t SeriesWriter::rows(std::size_t k) const {
  const Series& s = series_.at(k);
  hsize_t width = 0;
  for (const auto& c : s.columns) width += c.width;
  return s.on_disk + s.buffer.size() / width;
}

void SeriesWriter::flush() {
  bool pending = false;
  for (const auto& s : series_) pending = pending || !s.buffer.empty();
  if (!pending) return;
  File f(path_);
  std::vector<double> column;
  for (auto& s : series_) {
    if (s.buffer.empty()) continue;
    hsize_t width = 0;
    for (const auto& c : s.columns) width += c.width;
    const hsize_t n = s.buffer.size() / width;
    hsize_t first = 0;  // offset of the column within a row
    for (const auto& c : s.columns) {
      column.resize(n * c.width);
      for (hsize_t r = 0; r < n; ++r)
        for (hsize_t q = 0; q < c.width; ++q) column[r * c.width + q] = s.buffer[r * width + first + q];
      const std::string path = s.group + "/" + c.name;
      const hid_t d = H5Dopen2(f.id, path.c_str(), H5P_DEFAULT);
      if (d < 0) throw RunError("HDF5 error in series.h5: open " + path);
      const int rank = c.width > 1 ? 2 : 1;
      hsize_t dims[2] = {s.on_disk + n, c.width}, start[2] = {s.on_disk, 0}, count[2] = {n, c.width};
      h5check(H5Dset_extent(d, dims), "extend " + path);
      const hid_t fspace = H5Dget_space(d);
      H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start, nullptr, count, nullptr);
      const hid_t mspace = H5Screate_simple(rank, count, nullptr);
      const herr_t e = H5Dwrite(d, H5T_NATIVE_DOUBLE, mspace, fspace, H5P_DEFAULT, column.data());
      H5Sclose(mspace);
      H5Sclose(fspace);
      H5Dclose(d);
      h5check(e, "write " + path);
      first += c.width;
    }
    s.on_disk += n;
    s.buffer.clear();
  }
  h5check(H5Fflush(f.id, H5F_SCOPE_GLOBAL), "flush");
  f.close();
  sync_file(path_);
}

}  // namespace mrmps
