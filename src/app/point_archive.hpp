#pragma once
// The solved points of a sweep as bytes, and back (a distributed run sends each rank's
// block to rank 0 this way; app/distributed_sweep.hpp). Every field of FlightPoint is
// kept; doubles travel as their bytes, so rank 0 writes exactly the numbers each rank
// computed. Both ranks run the same executable (same layout, same endianness).
#include <string>
#include <vector>

#include "solve/forward_flight.hpp"

namespace imra::app {

std::string pack_points(const std::vector<solve::FlightPoint>& points);
// Throws std::runtime_error if the bytes are not a whole archive.
std::vector<solve::FlightPoint> unpack_points(const std::string& bytes);

}  // namespace imra::app
