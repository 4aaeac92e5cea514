#include "src/mpi/mpi_session.h"

#include <mpi.h>

#include "src/mpi/mpi_calls.h"

namespace swarmsense {

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  // errors come back as return codes, checked by CheckMpi
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  CheckMpi(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
  CheckMpi(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
}

MpiSession::~MpiSession() { MPI_Finalize(); }

std::vector<int> MpiSession::AllStatuses(bool ok) const {
  std::vector<int> statuses(size_);
  const int mine = ok ? 1 : 0;
  CheckMpi(MPI_Allgather(&mine, 1, MPI_INT, statuses.data(), 1, MPI_INT, MPI_COMM_WORLD),
           "MPI_Allgather (statuses)");
  return statuses;
}

bool MpiSession::SameAsRankZero(const std::string& text) const {
  // rank 0's text to everyone, then whether everyone matched it
  long long size = static_cast<long long>(text.size());
  CheckMpi(MPI_Bcast(&size, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD), "MPI_Bcast (text size)");
  std::string zero = rank_ == 0 ? text : std::string(size, '\0');
  CheckMpi(MPI_Bcast(zero.data(), static_cast<int>(size), MPI_CHAR, 0, MPI_COMM_WORLD),
           "MPI_Bcast (text)");
  const int same = zero == text ? 1 : 0;
  int all_same = 0;
  CheckMpi(MPI_Allreduce(&same, &all_same, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD),
           "MPI_Allreduce (agreement)");
  return all_same == 1;
}

}  // namespace swarmsense
