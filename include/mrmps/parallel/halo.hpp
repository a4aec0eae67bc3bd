#pragma once
/// @file halo.hpp
/// Ghost particles (Cabana's Halo): copies of owned particles that a neighbour rank needs,
/// and the periodic images of particles near a periodic face. The plan is built once after
/// each migration (build) and reused by every gather of a field during the step.
#include <mpi.h>

#include <cstring>
#include <vector>

#include "mrmps/numerics/cell_grid.hpp"
#include "mrmps/numerics/particles.hpp"
#include "mrmps/parallel/partition.hpp"

namespace mrmps {

class HaloPlan {
 public:
  /// Ghosts within a pair radius only: with k > 0 (the Laplacian radius factor, the largest
  /// radius of any operator), particle i goes to rank r only when it lies closer than
  /// k (L_i + L_max(c))/2 to a cell c of r, L_max(c) the largest particle in c (Eqs 16-17).
  /// With k = 0 every particle of a cell next to r goes (one whole cell of ghosts).
  void set_radius_factor(double k) { radius_factor_ = k; }
  /// Periodic axes: build() adds image ghosts, copies shifted by the period of every owned or
  /// ghost particle within `radius` (the largest pair radius) of a periodic face; gather()
  /// refreshes them from their sources. The period must be at least `radius`; the partition
  /// gives whole columns along the periodic axes to one rank, so every image a rank needs is
  /// of a particle it holds.
  void set_periodic(const Periodicity& periodic, double radius);

  /// Drop the old ghosts and create the new ones: the state of the owned particles of cells
  /// next to other ranks' cells (collective), then the periodic images.
  void build(const Partition& part, Particles& P);

  /// Refresh the ghost entries of one field from their owners (after build). An image takes
  /// its source's value unchanged: gather is for fields other than the position.
  template <class T>
  void gather(std::vector<T>& field) const {
    gather_bytes(reinterpret_cast<char*>(field.data()), sizeof(T));
  }

  /// Ghost particles sent in the last build (summed over neighbours).
  std::size_t sent() const;
  /// Image ghosts of the last build (the last ghosts of P).
  std::size_t image_count() const { return image_source_.size(); }

 private:
  void gather_bytes(char* data, std::size_t elem) const;
  void exchange_ghosts(char* data, std::size_t elem) const;  ///< the MPI part of gather_bytes
  /// Largest particle size of every owned cell next to another rank, sent to that rank;
  /// fills foreign_lmax_ for the cells of other ranks next to this one.
  void exchange_cell_sizes(const Partition& part, const Particles& P);
  /// True when owned particle i is within a pair radius of a cell of the rank of `slot`
  /// among `stencil`, the 3^D cells around i's cell (see set_radius_factor).
  bool needed_by(const Partition& part, const Particles& P, std::size_t i, int slot,
                 const std::vector<long>& stencil) const;
  void add_images(Particles& P);

  double radius_factor_ = 0;
  Periodicity periodic_;
  double image_radius_ = 0;
  MPI_Comm comm_ = MPI_COMM_NULL;
  std::vector<int> ranks_;                     ///< neighbour ranks of the last build
  std::vector<std::vector<int32_t>> send_index_;  ///< per neighbour: local indices sent
  std::vector<int> recv_count_;                ///< per neighbour: ghosts received
  std::size_t ghost_begin_ = 0;
  std::vector<int32_t> image_source_;          ///< per image ghost (after the MPI ghosts): local index copied
  std::vector<double> foreign_lmax_;           ///< per cell: largest size in a neighbour rank's cell (0: none)
  std::vector<long> foreign_cells_;            ///< cells set in foreign_lmax_ (to reset them)
};

}  // namespace mrmps
