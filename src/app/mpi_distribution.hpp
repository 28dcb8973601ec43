#pragma once
// The MPI side of a distributed run (doc/parallel.md, "Sweeps on MPI"): built only when
// CMake finds MPI (IMRA_HAVE_MPI). `mpirun -np K imra run deck`: every rank reads the
// deck and solves its block of the sweep; the blocks are gathered on rank 0 (MPI_Gatherv
// of app/point_archive.hpp's bytes, in rank order), which writes the output set.
#include "app/run_case.hpp"

namespace imra::app {

// The world communicator's rank and size, and the gather; MPI must be initialized.
Distribution mpi_distribution();

}  // namespace imra::app
