#include "core/communicator.hpp"

#include <cmath>
#include <stdexcept>

#ifdef HYWAVE_HAVE_MPI
#include <mpi.h>
#endif

namespace hywave {

#ifdef HYWAVE_HAVE_MPI
namespace {
// an in-place MPI_Allreduce over the world, timed as a wait
void all_reduce(void* v, int n, MPI_Datatype type, MPI_Op op, Stopwatch& wait) {
  ScopedTimer T(wait);
  MPI_Allreduce(MPI_IN_PLACE, v, n, type, op, MPI_COMM_WORLD);
}
}  // namespace
#endif

Communicator Communicator::world() {
  Communicator c;
#ifdef HYWAVE_HAVE_MPI
  int up = 0, down = 0;
  MPI_Initialized(&up);
  MPI_Finalized(&down);
  if (up && !down) {
    c.mpi_ = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &c.rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &c.size_);
  }
#endif
  return c;
}

void Communicator::max(double* v, int n) const {
#ifdef HYWAVE_HAVE_MPI
  if (mpi_ && size_ > 1) all_reduce(v, n, MPI_DOUBLE, MPI_MAX, wait_);
#else
  (void)v, (void)n;
#endif
}

void Communicator::sum(double* v, int n) const {
#ifdef HYWAVE_HAVE_MPI
  if (mpi_ && size_ > 1) all_reduce(v, n, MPI_DOUBLE, MPI_SUM, wait_);
#else
  (void)v, (void)n;
#endif
}

void Communicator::sum(std::int64_t* v, int n) const {
#ifdef HYWAVE_HAVE_MPI
  if (mpi_ && size_ > 1) all_reduce(v, n, MPI_INT64_T, MPI_SUM, wait_);
#endif
  (void)v, (void)n;
}

std::int64_t Communicator::sum(std::int64_t v) const {
#ifdef HYWAVE_HAVE_MPI
  if (mpi_ && size_ > 1) all_reduce(&v, 1, MPI_INT64_T, MPI_SUM, wait_);
#endif
  return v;
}

void Communicator::from_owners(std::vector<double>& v, const std::vector<std::uint8_t>& mine) const {
  if (!mpi_ || size_ == 1) return;
  // the owners' values beside 1 where they are NaN, zeros from the others: one sum
  const std::size_t n = v.size();
  std::vector<double> b(2 * n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    if (!mine[k]) continue;
    if (std::isnan(v[k]))
      b[n + k] = 1.0;
    else
      b[k] = v[k];
  }
  sum(b.data(), static_cast<int>(2 * n));
  for (std::size_t k = 0; k < n; ++k) v[k] = b[n + k] > 0 ? std::nan("") : b[k];
}

std::vector<double> Communicator::gather(double v) const {
  std::vector<double> all(static_cast<std::size_t>(size_), v);
#ifdef HYWAVE_HAVE_MPI
  if (mpi_ && size_ > 1) {
    ScopedTimer T(wait_);
    MPI_Allgather(&v, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, MPI_COMM_WORLD);
  }
#endif
  return all;
}

std::vector<double> Communicator::gather(const std::vector<double>& v) const {
  if (!mpi_ || size_ == 1) return v;
  std::vector<double> all(v.size() * static_cast<std::size_t>(size_));
#ifdef HYWAVE_HAVE_MPI
  ScopedTimer T(wait_);
  MPI_Allgather(v.data(), static_cast<int>(v.size()), MPI_DOUBLE, all.data(), static_cast<int>(v.size()),
                MPI_DOUBLE, MPI_COMM_WORLD);
#endif
  return all;
}

void Communicator::all_to_all(const std::vector<std::vector<double>>& send,
                              std::vector<std::vector<double>>& recv) const {
  const auto n = static_cast<std::size_t>(size_);
  if (send.size() != n) throw std::invalid_argument("Communicator::all_to_all: one block per rank");
  recv.resize(n);
  if (!mpi_ || size_ == 1) {
    recv[0] = send[0];
    return;
  }
#ifdef HYWAVE_HAVE_MPI
  std::vector<std::int64_t> count_out(n), count_in(n);
  for (std::size_t q = 0; q < n; ++q) count_out[q] = static_cast<std::int64_t>(send[q].size());
  {
    ScopedTimer T(wait_);
    MPI_Alltoall(count_out.data(), 1, MPI_INT64_T, count_in.data(), 1, MPI_INT64_T, MPI_COMM_WORLD);
  }
  for (std::size_t q = 0; q < n; ++q) recv[q].resize(static_cast<std::size_t>(count_in[q]));
  exchange(send, recv);
#endif
}

int Communicator::exchange(const std::vector<std::vector<double>>& send,
                           std::vector<std::vector<double>>& recv) const {
  const auto n = static_cast<std::size_t>(size_);
  if (!mpi_ || size_ == 1) {
    if (!send.empty() && !recv.empty()) recv[0] = send[0];
    return 0;
  }
  int messages = 0;
#ifdef HYWAVE_HAVE_MPI
  ScopedTimer T(wait_);
  std::vector<MPI_Request> req;
  req.reserve(2 * n);
  const int tag = 17;
  for (std::size_t q = 0; q < n; ++q) {
    if (static_cast<int>(q) == rank_ || recv[q].empty()) continue;
    req.emplace_back();
    MPI_Irecv(recv[q].data(), static_cast<int>(recv[q].size()), MPI_DOUBLE, static_cast<int>(q), tag,
              MPI_COMM_WORLD, &req.back());
  }
  for (std::size_t q = 0; q < n; ++q) {
    if (static_cast<int>(q) == rank_ || send[q].empty()) continue;
    req.emplace_back();
    MPI_Isend(send[q].data(), static_cast<int>(send[q].size()), MPI_DOUBLE, static_cast<int>(q), tag,
              MPI_COMM_WORLD, &req.back());
    ++messages;
  }
  MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
  if (static_cast<std::size_t>(rank_) < send.size()) recv[rank_] = send[rank_];
#endif
  return messages;
}

void Communicator::barrier() const {
#ifdef HYWAVE_HAVE_MPI
  if (!mpi_ || size_ == 1) return;
  ScopedTimer T(wait_);
  MPI_Barrier(MPI_COMM_WORLD);
#endif
}

}  // namespace hywave
