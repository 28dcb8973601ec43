#pragma once
// The forward-flight results in the listing (trim, periodic response, hub
// loads, Floquet exponents, sweep), in the results file (doc/results-schema.md:
// "trim", "response", "stability", "sweep") and as tip-response CSV files.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "model/analysis_case.hpp"
#include "solve/forward_flight.hpp"

namespace imra::report {

// Listing sections, numbered from `first`; returns the next free number.
int forward_flight_listing(std::ostringstream& o, const model::AnalysisCase& ac, const solve::ForwardFlightResults& r,
                           int first);
// The short tables of the run summary (trim controls and exponents).
std::string forward_flight_summary(const solve::ForwardFlightResults& r);
// Adds "trim", "response", "stability" (first point) and "sweep" (sweeps) to j.
// `response_point` (default: the first converged point) is the point whose periodic response is "response".
void forward_flight_json(nlohmann::json& j, const model::AnalysisCase& ac, const solve::ForwardFlightResults& r,
                         const solve::FlightPoint* response_point = nullptr);
// The timing of one point (CPU and wall seconds of the response, per iteration, of the stability
// and of the whole point), as a JSON object.
nlohmann::json timing_json(const solve::FlightPoint& p);
// (file name, contents) of the tip-response CSV of every converged point:
// <case>_tip.csv, or <case>_tip_<k>.csv for the points of a sweep.
std::vector<std::pair<std::string, std::string>> tip_response_csv(const std::string& case_name,
                                                                  const solve::ForwardFlightResults& r);

// (file name, contents) of the root- and hub-load CSV of every converged point with hub loads
// (HUBLOAD card): <case>_hub.csv, or <case>_hub_<k>.csv for the points of a sweep.
std::vector<std::pair<std::string, std::string>> hub_loads_csv(const std::string& case_name,
                                                               const solve::ForwardFlightResults& r);

}  // namespace imra::report
