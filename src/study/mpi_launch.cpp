#include "study/mpi_launch.hpp"

#include <cstdlib>

namespace demdfn {

bool MpiLaunch::several_processes() const {
  return variable == "PMIX_RANK" ? value != "0" : value != "1";
}

std::optional<MpiLaunch> mpi_launch() {
  // OpenMPI's mpirun, MPICH's and Intel's Hydra (PMI), and PMIx launchers such as srun.
  // Not SLURM_* alone: a batch script's own shell has those without any launcher.
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (const char* value = std::getenv(name)) return MpiLaunch{name, value};
  return std::nullopt;
}

}  // namespace demdfn
