#include "core/mpi_environment.hpp"

#include <cstdlib>

#ifdef HYWAVE_HAVE_MPI
#include <mpi.h>
#endif

namespace hywave {

namespace {

// the launcher's world size and rank from its environment (OpenMPI's mpirun; PMIx launchers)
bool launched(int& size, int& rank) {
  const auto get = [](const char* name) -> const char* { return std::getenv(name); };
  for (const auto& [s, r] : {std::pair{"OMPI_COMM_WORLD_SIZE", "OMPI_COMM_WORLD_RANK"},
                             std::pair{"PMIX_SIZE", "PMIX_RANK"}}) {
    if (get(s) || get(r)) {
      size = get(s) ? std::atoi(get(s)) : 1;
      rank = get(r) ? std::atoi(get(r)) : 0;
      if (size < 1) size = 1;
      return true;
    }
  }
  return false;
}

}  // namespace

MpiEnvironment::MpiEnvironment(int& argc, char**& argv) {
  if (!launched(size_, rank_)) return;
#ifdef HYWAVE_HAVE_MPI
  int provided = 0;
  // one thread at a time calls MPI: the SPH's halo exchange runs in an `omp single` of the
  // sub-steps' parallel region, on whichever thread takes it
  MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#else
  (void)argc, (void)argv;
#endif
}

MpiEnvironment::~MpiEnvironment() {
#ifdef HYWAVE_HAVE_MPI
  if (initialised_) MPI_Finalize();
#endif
}

std::string MpiEnvironment::library() {
#ifdef HYWAVE_HAVE_MPI
  char v[MPI_MAX_LIBRARY_VERSION_STRING];
  int n = 0;
  MPI_Get_library_version(v, &n);
  std::string s(v, static_cast<std::size_t>(n));
  if (const auto cut = s.find_first_of(",\n"); cut != std::string::npos) s.resize(cut);
  return s;
#else
  return "none";
#endif
}

}  // namespace hywave
