#pragma once
// Addresses one number in a results file: `modes[FLAP1].frequency_per_rev`,
// `fan_plot.curves[LAG1].frequency_per_rev[3]`, `groups.lock_number`. A bracket
// holds an array index or the `label` of an array element.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace imra::validation {

// The number at `path`, or nullopt with `why` saying which segment failed.
std::optional<double> lookup_quantity(const nlohmann::json& results, const std::string& path, std::string& why);
// The element at `path` (any JSON type), or nullptr with `why`.
const nlohmann::json* find_node(const nlohmann::json& results, const std::string& path, std::string& why);
// `points[*].x`: one path per element of the array before each `[*]` (in order); a path without
// `[*]` is itself; empty, with `why`, when the array is missing.
std::vector<std::string> expand_wildcard(const nlohmann::json& results, const std::string& path, std::string& why);

}  // namespace imra::validation
