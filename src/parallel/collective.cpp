/// @file collective.cpp
/// Collective error handling.
#include "mrmps/parallel/collective.hpp"

namespace mrmps {

void collective_error(MPI_Comm comm, const std::string& local_error) {
  int rank, size;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  int mine = local_error.empty() ? size : rank, first = size;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == size) return;
  int len = static_cast<int>(local_error.size());
  MPI_Bcast(&len, 1, MPI_INT, first, comm);
  std::string msg = rank == first ? local_error : std::string(len, ' ');
  MPI_Bcast(msg.data(), len, MPI_CHAR, first, comm);
  throw RunError(msg);
}

}  // namespace mrmps
