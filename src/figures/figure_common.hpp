#pragma once
// Shared pieces of the figure builders (results JSON -> plot::Figure): the
// error type, mode names, checked access to the results file, provenance
// (PNG tEXt metadata) and the axis overrides of a figure specification.
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "plot/figure.hpp"

namespace imra::figures {

// A figure that cannot be made (missing or malformed data). The message names
// what is missing; the caller prefixes the figure's name.
class FigureError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Kind { Fan, Modes, Valid, Stress, Section, TipResponse, Damping, RootLocus, HubLoads, Stall };

// "FAN", "MODES", "VALID", "STRESS", "SECTION", "TIPRESP", "DAMPING", "ROOTLOC" (the card choices).
std::string kind_name(Kind k);
std::optional<Kind> parse_kind(std::string_view s);
// Default image size of a kind (width, height), pixels.
std::pair<int, int> default_size(Kind k);

// 1 -> "1st", 2 -> "2nd", 11 -> "11th", 23 -> "23rd".
std::string ordinal(int n);
// "FLAP1" -> "1st flap", "LAG2" -> "2nd lag", "TORS1" -> "1st torsion", "AXIAL1" -> "1st axial"; other
// labels unchanged.
std::string mode_display_name(const std::string& label);

// Plain text (a deck title, a file name) made safe for the plot markup: \ _ ^ { } $ escaped.
std::string escape_markup(const std::string& s);

// Number formatting for labels in plot markup: {:.4g} ("0.73"), with a power of ten for very large or small values: "1.25\times10^{\minus6}".
std::string fmt_markup(double v, int digits = 4);

// Checked access to a results file (what names the file, for messages).
const nlohmann::json& member(const nlohmann::json& j, const std::string& key, const std::string& what);
// An array of numbers; JSON null (a non-finite value) becomes NaN.
std::vector<double> numbers(const nlohmann::json& j, const std::string& key, const std::string& what);

// Where a figure came from: written into the PNG as tEXt chunks.
struct Provenance {
  std::string deck, deck_sha256, imra_version;
  std::vector<std::pair<std::string, std::string>> extra;  // e.g. {"figure-spec", path}
};
// deck.path, deck.sha256 and imra_version of a results file.
Provenance provenance_of(const nlohmann::json& results, const std::string& what);
// Keys in this order: Title, Software, deck, deck-sha256, imra-version, figure-kind, then `extra`.
plot::PngMetadata png_metadata(const Provenance& p, Kind kind, const std::string& title);

// AXES card of a figure specification: blank fields keep the automatic choice.
struct AxesOverride {
  std::optional<std::string> xlabel, ylabel;
  std::optional<double> xmin, xmax, ymin, ymax;
};
// The x label and limits go to every panel, the y label and limits to the first panel; a single
// limit keeps the automatic other one. Throws FigureError on limits that are not increasing.
void apply_axes_override(plot::Figure& fig, const AxesOverride& o);

// Options common to the builders.
// Published points drawn over a DAMPING figure (REFPTS cards): unconnected open markers.
struct ReferencePoints {
  std::string label;          // legend text (plot markup)
  std::vector<double> x, y;
};

struct FigureOptions {
  int width = 0, height = 0;  // 0 = the kind's default
  bool all_modes = false;     // FAN, MODES: every mode instead of the modal basis
  std::string mode;           // DAMPING: the mode drawn (blank: LAG1); ROOTLOC: only this mode (blank: all)
  AxesOverride axes;          // applied by the builder (before anything that depends on the limits)
  std::vector<ReferencePoints> reference_points;  // DAMPING: REFPTS cards
};
void apply_size(plot::Figure& fig, Kind kind, const FigureOptions& o);

// Rough width in pixels of a label in plot markup (commands count as one
// character, scripts at 70 %), for placing free texts beside other elements.
double text_width_estimate_px(const std::string& markup, double pt);

// Distinct markers for curves drawn in black and white.
plot::Marker marker_cycle(std::size_t i);

}  // namespace imra::figures
