#pragma once
// The machine-readable results file <case>.json (schema: doc/results-schema.md).
#include <nlohmann/json.hpp>

#include "report/case_results.hpp"

namespace imra::report {

inline constexpr const char* kResultsSchema = "imra-results/1";

nlohmann::json results_json(const CaseResults& r);

// Modes reported: the lowest NPRINT and every mode of the basis.
std::vector<int> reported_modes(const CaseResults& r);

}  // namespace imra::report
