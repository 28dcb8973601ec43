#include "app/thread_count.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <stdexcept>

namespace imra::app {

ThreadCount resolve_threads(const char* env, int card, int hardware, int ranks) {
  if (env && *env) {
    errno = 0;
    char* end = nullptr;
    const long v = std::strtol(env, &end, 10);
    if (errno != 0 || end == env || *end != '\0' || v < 1 || v > 256)
      throw std::invalid_argument(std::string("environment variable IMRA_THREADS = '") + env +
                                  "': expected a whole number of threads from 1 to 256");
    return {static_cast<int>(v), "IMRA_THREADS"};
  }
  if (card > 0) return {card, "THREADS card"};
  hardware = std::max(1, hardware);
  ranks = std::max(1, ranks);
  return {std::max(1, hardware / ranks), "hardware threads (" + std::to_string(hardware) + ") / ranks on the node (" +
                                             std::to_string(ranks) + ")"};
}

int ranks_on_node() {
  for (const char* name : {"OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS"})
    if (const char* v = std::getenv(name)) {
      const int n = std::atoi(v);
      if (n >= 1) return n;
    }
  return 1;
}

}  // namespace imra::app
