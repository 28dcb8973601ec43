#pragma once
// The listing file <case>.out: the deck echoed, every card as resolved (defaults
// marked), units and reference scales, the nondimensional groups, tuning,
// rotating modes, modal basis and fan plot table (doc/listing.md).
#include <string>

#include "deck/diagnostics.hpp"
#include "report/case_results.hpp"

namespace imra::report {

std::string listing_text(const CaseResults& r, const deck::Diagnostics& diag);

// The short summary printed on standard output by `imra run`.
std::string run_summary(const CaseResults& r);

}  // namespace imra::report
