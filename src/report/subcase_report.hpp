#pragma once
// The subcases (SUBCASE cards) in the listing and the results file: per subcase its
// configuration, the section the fully implicit path calibrates at the blade root
// station (box dimensions, moduli scaling, warping constant, the stiffness the section
// integrals actually give), the CPU time per quasilinearization iteration and per
// point, then the forward-flight sections of forward_flight_report for that subcase.
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "report/case_results.hpp"

namespace imra::report {

// Listing sections, numbered from `first`; returns the next free number.
int subcase_listing(std::ostringstream& o, const CaseResults& r, int first);
// The run summary's lines of every subcase.
std::string subcase_summary(const CaseResults& r);
// Adds "subcases" (doc/results-schema.md) to j.
void subcase_json(nlohmann::json& j, const CaseResults& r);
// The calibrated section of `structure` at the station x (nondimensional) of the rotor, as a
// JSON object (kind, dimensions / chord, moduli scale factors, warping beta, stiffnesses integrated
// against the station's); empty for the paths that integrate no section.
nlohmann::json calibrated_section_json(const model::RotorModel& rotor, const model::StructuralOptions& structure,
                                       double x);
// That object as listing lines, each starting with `indent` (the main listing's section 4, and
// every subcase).
void calibrated_section_listing(std::ostringstream& o, const nlohmann::json& section,
                                const model::StructuralOptions& structure, const std::string& indent);

}  // namespace imra::report
