#pragma once
// The modal-basis convergence check in the listing and the results file
// (MODES CHECK YES; doc/theory/modal-basis-convergence.md, doc/results-schema.md).
#include <nlohmann/json.hpp>
#include <sstream>

#include "solve/basis_convergence.hpp"

namespace imra::report {

// Section n of the listing; returns the next section number.
int basis_convergence_listing(std::ostringstream& o, const solve::BasisConvergence& c, int n);
nlohmann::json basis_convergence_json(const solve::BasisConvergence& c);

}  // namespace imra::report
