#include "app/mpi_distribution.hpp"

#include <mpi.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/point_archive.hpp"

namespace imra::app {

Distribution mpi_distribution() {
  Distribution d;
  MPI_Comm_rank(MPI_COMM_WORLD, &d.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &d.ranks);
  const int rank = d.rank, ranks = d.ranks;
  d.gather = [rank, ranks](const std::vector<solve::FlightPoint>& mine) {
    const std::string bytes = pack_points(mine);
    if (bytes.size() > static_cast<size_t>(std::numeric_limits<int>::max()))
      throw std::runtime_error("MPI gather: a rank's block exceeds 2 GiB");
    int size = static_cast<int>(bytes.size());
    std::vector<int> sizes(static_cast<size_t>(ranks)), offsets(static_cast<size_t>(ranks));
    MPI_Gather(&size, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::string all;
    if (rank == 0) {
      long total = 0;
      for (int r = 0; r < ranks; ++r) offsets[static_cast<size_t>(r)] = static_cast<int>(total), total += sizes[static_cast<size_t>(r)];
      all.resize(static_cast<size_t>(total));
    }
    MPI_Gatherv(bytes.data(), size, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
    std::vector<solve::FlightPoint> points;
    if (rank != 0) return points;
    for (int r = 0; r < ranks; ++r) {
      std::vector<solve::FlightPoint> block =
          unpack_points(all.substr(static_cast<size_t>(offsets[static_cast<size_t>(r)]),
                                   static_cast<size_t>(sizes[static_cast<size_t>(r)])));
      for (auto& p : block) points.push_back(std::move(p));
    }
    return points;
  };
  return d;
}

}  // namespace imra::app
