#pragma once
// The forward-flight members of a results file, read for the figures TIPRESP,
// DAMPING and ROOTLOC (doc/figures.md, "Forward-flight figures"):
//   "response":  the periodic response (azimuth_deg, tip.lag/flap/torsion_deg, ...)
//   "stability": the Floquet exponents of the run's own flight condition
//   "sweep":     the exponents at every point of a parameter sweep
// Every reader throws FigureError naming the file (`what`) and the member that is
// missing or malformed.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <array>
#include <vector>

#include "figures/figure_common.hpp"

namespace imra::figures {

// Whether the results file has the member at all (a hover run has neither).
bool has_response(const nlohmann::json& results);
bool has_sweep(const nlohmann::json& results);

// "response": the tip deflections over one period, N uniform azimuths in [0, 360).
struct TipResponse {
  std::string method;  // "quasilinearization", "harmonic balance", "time integration"
  bool converged = false;
  double advance_ratio = 0;
  std::vector<double> psi_deg;                 // azimuth_deg
  std::vector<double> lag, flap, torsion_deg;  // tip.lag (v/R), tip.flap (w/R), tip.torsion_deg (phi, deg)
};
TipResponse read_tip_response(const nlohmann::json& results, const std::string& what);

// "hub_loads" (HUBLOAD card): one blade's root loads over the azimuth (FX, FY, FZ, MX, MY, MZ,
// rotating frame, per blade) and the amplitudes of the rotor's pN/rev hub loads (CH .. CMZ).
struct HubLoadsData {
  int blades = 0;
  std::vector<double> psi_deg;
  std::array<std::vector<double>, 6> root;
  struct Harmonic {
    int order = 0;
    std::array<double, 6> amplitude{};
  };
  std::vector<Harmonic> harmonics;
};
HubLoadsData read_hub_loads(const nlohmann::json& results, const std::string& what);

// One Floquet exponent eta = real + i imag (per rev) of a tracked mode.
struct Exponent {
  std::string mode;  // "LAG1"
  double real = 0, imag = 0;
  // Of a real pair (locked frequency), Re of the lower member ("lower.real"); of a
  // complex pair both members have `real`.
  std::optional<double> lower_real;
  double lower() const { return lower_real ? *lower_real : real; }
};

struct SweepPoint {
  double value = 0;
  std::string status;  // "converged", "trim failed", "response failed", "stability failed"
  std::vector<Exponent> exponents;
  bool converged() const { return status == "converged"; }
};

// "sweep": the parameter (card-style name, "MU"), its label ("advance ratio") and the points in sweep order.
struct Sweep {
  std::string parameter, label;
  std::vector<SweepPoint> points;
  // The mode labels of the sweep, in order (those of the first point that has exponents).
  std::vector<std::string> modes() const;
};
// single_point: without a "sweep", the run's own "stability" as a sweep of one point (ROOTLOC of a
// single stability point: the exponents in the complex plane).
Sweep read_sweep(const nlohmann::json& results, const std::string& what, bool single_point = false);

// The exponent of `mode` at a point; nullptr when the point has none of that mode.
const Exponent* find_exponent(const SweepPoint& p, const std::string& mode);

// The symbol of a sweep parameter in plot markup: MU -> "\mu", CT -> "C_T", PLY -> "\Lambda"; "" when unknown.
std::string parameter_symbol(const std::string& parameter);
// The axis label of a sweep: "Advance ratio \mu" (the label with its first letter capitalised, then the
// symbol); the parameter name when the label is empty.
std::string sweep_axis_label(const Sweep& s);
// fmt_markup with a true minus sign ("\minus30").
std::string signed_markup(double v);
// "\mu = 0.35" (or "PATH = 2" for a parameter without a symbol).
std::string sweep_value_text(const Sweep& s, double value);

// Sets the x limits of a panel to its series' extent (and 0 with include_zero)
// widened by `fraction` of the range on each side, so that the markers at the
// ends are not cut by the frame. A range of zero width gets +-0.05 (or 5 %).
void pad_x_limits(plot::Axes& ax, double fraction, bool include_zero);

// One results file of a figure that overlays several (TIPRESP, DAMPING): the
// parsed file, its legend label in plot markup (empty: the default) and its
// name for messages.
struct ResultsCase {
  const nlohmann::json* results = nullptr;
  std::string label;
  std::string what = "results";
};

// One results file as the cases of an overlay: a run with SUBCASE cards gives one case per member
// of "subcases" (its label: `label` then the subcase's LABEL, or the LABEL alone), any other run
// itself. The cases point into `results`.
std::vector<ResultsCase> subcase_cases(const nlohmann::json& results, const std::string& label, const std::string& what);

// The legend labels: the LABEL given, else the results' case name (the file
// stem when two cases have the same name), escaped for the markup.
std::vector<std::string> case_labels(const std::vector<ResultsCase>& cases);

// The line above the plot that lists the sweep points not drawn:
// "not drawn (not converged): \mu = 0.45 (trim failed); ..." (at most 4, then "and k more").
std::string not_drawn_line(const std::vector<std::string>& notes);

}  // namespace imra::figures
