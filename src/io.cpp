/// @file io.cpp
/// Parallel HDF5 field files and the XDMF index.
#include "mrmps/io.hpp"

#include <hdf5.h>

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "mrmps/domain.hpp"
#include "mrmps/hdf5_util.hpp"

namespace mrmps {

void h5check(herr_t e, const char* what) {
  if (e < 0) throw RunError(std::string("HDF5 error in ") + what);
}

const double* pack_rows(const std::vector<Vec3>& v, std::size_t m, std::vector<double>& buf) {
  buf.resize(3 * m);
  for (std::size_t i = 0; i < m; ++i)
    for (int d = 0; d < 3; ++d) buf[3 * i + d] = v[i][d];
  return buf.data();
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
  h5check(H5Dwrite(dset, type, mspace, fspace, xfer, data), name);
  H5Pclose(xfer);
  H5Sclose(mspace);
  H5Sclose(fspace);
  H5Dclose(dset);
}

void write_particle_rows(hid_t file, hsize_t total, hsize_t offset, const Particles& P) {
  const std::size_t m = P.n_owned;
  std::vector<double> buf3;
  auto vec3 = [&](const std::vector<Vec3>& v) { return pack_rows(v, m, buf3); };
  const hsize_t T = total, O = offset, N = m;
  // Pressure first: it is what users look at.
  write_dataset(file, "pressure", H5T_NATIVE_DOUBLE, T, O, N, 1, P.pressure.data());
  write_dataset(file, "position", H5T_NATIVE_DOUBLE, T, O, N, 3, vec3(P.position));
  write_dataset(file, "velocity", H5T_NATIVE_DOUBLE, T, O, N, 3, vec3(P.velocity));
  write_dataset(file, "kind", H5T_NATIVE_INT32, T, O, N, 1, P.kind.data());
  write_dataset(file, "size", H5T_NATIVE_DOUBLE, T, O, N, 1, P.size.data());
  write_dataset(file, "id", H5T_NATIVE_INT64, T, O, N, 1, P.id.data());
}

void write_attribute(hid_t loc, const char* name, hid_t type, const void* v) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  h5check(H5Awrite(a, type, v), name);
  H5Aclose(a);
  H5Sclose(space);
}

void commit_file(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw RunError("cannot rename " + tmp + " to " + path);
}

void write_fields(MPI_Comm comm, const std::string& path, double time, long step, const Particles& P) {
  int rank;
  MPI_Comm_rank(comm, &rank);
  const long long n = static_cast<long long>(P.n_owned);
  long long offset = 0, total = 0;
  MPI_Exscan(&n, &offset, 1, MPI_LONG_LONG, MPI_SUM, comm);
  if (rank == 0) offset = 0;
  MPI_Allreduce(&n, &total, 1, MPI_LONG_LONG, MPI_SUM, comm);

  const std::string tmp = path + ".tmp";
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL);
  const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (file < 0) throw RunError("cannot create " + tmp);
  const int64_t step64 = step;
  write_attribute(file, "time", H5T_NATIVE_DOUBLE, &time);
  write_attribute(file, "step", H5T_NATIVE_INT64, &step64);

  write_particle_rows(file, total, offset, P);  // pressure first
  const std::size_t m = P.n_owned;
  const hsize_t T = total, O = offset, N = m;
  write_dataset(file, "number_density", H5T_NATIVE_DOUBLE, T, O, N, 1, P.number_density.data());
  std::vector<int32_t> surf(P.free_surface.begin(), P.free_surface.begin() + m);
  write_dataset(file, "free_surface", H5T_NATIVE_INT32, T, O, N, 1, surf.data());
  h5check(H5Fclose(file), "H5Fclose");
  MPI_Barrier(comm);
  if (rank == 0) commit_file(tmp, path);
  MPI_Barrier(comm);
}

std::string FieldSeries::file_name(std::size_t k) const {
  std::ostringstream s;
  s << "fields/" << std::setw(6) << std::setfill('0') << k << ".h5";
  return s.str();
}

void FieldSeries::write(MPI_Comm comm, double time, long step, const Particles& P) {
  long long n = static_cast<long long>(P.n_owned), total = 0;
  MPI_Allreduce(&n, &total, 1, MPI_LONG_LONG, MPI_SUM, comm);
  write_fields(comm, dir_ + "/" + file_name(entries_.size()), time, step, P);
  entries_.push_back({time, total});
  int rank;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0) write_xdmf();
}

void FieldSeries::resume(MPI_Comm comm, std::vector<Entry> kept) {
  entries_ = std::move(kept);
  int rank;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0 && !entries_.empty()) write_xdmf();
}

void FieldSeries::write_xdmf() const {
  const std::string path = dir_ + "/fields.xmf", tmp = path + ".tmp";
  {
    std::ofstream x(tmp);
    x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t k = 0; k < entries_.size(); ++k) {
      const auto& e = entries_[k];
      const std::string f = file_name(k);
      auto item = [&](const char* name, const char* type, int prec, bool vec) {
        x << "     <DataItem Dimensions=\"" << e.n << (vec ? " 3" : "") << "\" NumberType=\"" << type
          << "\" Precision=\"" << prec << "\" Format=\"HDF\">" << f << ":/" << name << "</DataItem>\n";
      };
      x << "   <Grid Name=\"t" << k << "\" GridType=\"Uniform\">\n    <Time Value=\"" << std::setprecision(12)
        << e.time << "\"/>\n    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << e.n << "\"/>\n"
        << "    <Geometry GeometryType=\"XYZ\">\n";
      item("position", "Float", 8, true);
      x << "    </Geometry>\n";
      const struct {
        const char *name, *type, *center;
        int prec;
        bool vec;
      } attrs[] = {{"pressure", "Float", "Scalar", 8, false},     {"velocity", "Float", "Vector", 8, true},
                   {"number_density", "Float", "Scalar", 8, false}, {"kind", "Int", "Scalar", 4, false},
                   {"size", "Float", "Scalar", 8, false},         {"id", "Int", "Scalar", 8, false},
                   {"free_surface", "Int", "Scalar", 4, false}};
      for (const auto& a : attrs) {
        x << "    <Attribute Name=\"" << a.name << "\" AttributeType=\"" << a.center << "\" Center=\"Node\">\n";
        item(a.name, a.type, a.prec, a.vec);
        x << "    </Attribute>\n";
      }
      x << "   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  }
  commit_file(tmp, path);
}

}  // namespace mrmps
