/// @file fields.cpp
/// Parallel HDF5 field files and the XDMF index.
#include "mrmps/io/fields.hpp"

#include <hdf5.h>

#include <cstdio>
#include <iomanip>
#include <sstream>

#include "mrmps/errors.hpp"
#include "mrmps/io/files.hpp"
#include "mrmps/io/hdf5_util.hpp"
#include "mrmps/parallel/collective.hpp"

namespace mrmps {

void write_fields(MPI_Comm comm, const std::string& path, double time, long step, const Particles& P) {
  const GlobalRows rows = global_rows(comm, static_cast<long long>(P.n_owned));
  const long long offset = rows.offset, total = rows.total;
  // Every field's bytes per particle, and room for HDF5's own data.
  std::size_t per_particle = 0;
  Particles::fields(P, [&](const char*, const auto& v, FieldRole role, const auto&) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    if (role != FieldRole::kScratch) per_particle += sizeof(typename FileType<T>::Elem) * FileType<T>::cols;
  });
  write_whole_file(comm, path, 1.05 * double(total) * double(per_particle) + 2.5e5, [&](hid_t file) {
    const int64_t step64 = step;
    write_attribute(file, "time", H5T_NATIVE_DOUBLE, &time);
    write_attribute(file, "step", H5T_NATIVE_INT64, &step64);
    write_particle_fields(file, total, offset, P, true);
  });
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

namespace {

/// One <DataItem> of an XDMF grid: `name` of field file `f` with n rows.
template <class T>
void xdmf_item(std::ostream& x, const std::string& f, const char* name, long long n) {
  using F = FileType<T>;
  x << "     <DataItem Dimensions=\"" << n << (F::cols == 3 ? " 3" : "") << "\" NumberType=\"" << F::xdmf()
    << "\" Precision=\"" << sizeof(typename F::Elem) << "\" Format=\"HDF\">" << f << ":/" << name << "</DataItem>\n";
}

}  // namespace

void FieldSeries::write_xdmf() const {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  const Particles none;
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    const auto& e = entries_[k];
    const std::string f = file_name(k);
    x << "   <Grid Name=\"t" << k << "\" GridType=\"Uniform\">\n    <Time Value=\"" << std::setprecision(12)
      << e.time << "\"/>\n    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << e.n << "\"/>\n"
      << "    <Geometry GeometryType=\"XYZ\">\n";
    xdmf_item<Vec3>(x, f, "position", e.n);
    x << "    </Geometry>\n";
    Particles::fields(none, [&](const char* name, const auto& v, FieldRole role, const auto&) {
      using T = typename std::decay_t<decltype(v)>::value_type;
      if (role == FieldRole::kScratch || std::string(name) == "position") return;
      x << "    <Attribute Name=\"" << name << "\" AttributeType=\"" << (FileType<T>::cols == 3 ? "Vector" : "Scalar")
        << "\" Center=\"Node\">\n";
      xdmf_item<T>(x, f, name, e.n);
      x << "    </Attribute>\n";
    });
    x << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  write_text_file(dir_ + "/fields.xmf", x.str());
}

}  // namespace mrmps
