#pragma once
// The number of threads inside a case (doc/parallel.md): the environment variable
// IMRA_THREADS when set (the machine's say: a job script knows its cores), else the
// deck's THREADS card, else the hardware threads divided by the MPI ranks sharing the
// node (at least 1). The results do not depend on it.
#include <optional>
#include <string>

namespace imra::app {

struct ThreadCount {
  int threads = 1;
  std::string source;  // "IMRA_THREADS", "THREADS card", "hardware threads (4) / ranks on the node (2)"
};

// `env`: the value of IMRA_THREADS (null: unset); `card`: the THREADS card's N (0: none).
// Throws std::invalid_argument naming IMRA_THREADS for a value that is not a whole
// number from 1 to 256.
ThreadCount resolve_threads(const char* env, int card, int hardware_threads, int ranks_on_node);

// The MPI ranks on this node, from the launcher's environment (OpenMPI's
// OMPI_COMM_WORLD_LOCAL_SIZE, MPICH's MPI_LOCALNRANKS); 1 outside mpirun.
int ranks_on_node();

}  // namespace imra::app
