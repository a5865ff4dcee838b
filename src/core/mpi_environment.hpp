#pragma once
// The MPI environment of a process (OpenMPI from Debian: libopenmpi-dev, openmpi-bin).
// MPI is initialised only when an MPI launcher started the process (mpirun / mpiexec set
// OMPI_COMM_WORLD_SIZE or PMIX_RANK): a plain `hywave run` does not touch MPI, so
// the same binary runs serially without mpirun and without the launcher's start-up cost.
// In a build without MPI (cmake -DHYWAVE_MPI=OFF) the launcher's world size is still read,
// so that `mpirun -np N` with N > 1 is refused rather than run N times over.
#include <string>

namespace hywave {

class MpiEnvironment {
 public:
  MpiEnvironment(int& argc, char**& argv);
  ~MpiEnvironment();  // MPI_Finalize where it was initialised
  MpiEnvironment(const MpiEnvironment&) = delete;
  MpiEnvironment& operator=(const MpiEnvironment&) = delete;

  bool initialised() const { return initialised_; }
  int rank() const { return rank_; }
  int size() const { return size_; }  // ranks in the launch (1 without a launcher)
  // "Open MPI v4.1.4, ..." as the library reports it; "none" in a build without MPI
  static std::string library();

 private:
  bool initialised_ = false;
  int rank_ = 0, size_ = 1;
};

}  // namespace hywave
