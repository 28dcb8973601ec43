#include "deck/plot_request_builder.hpp"
#include "deck/letter_case.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <regex>

namespace imra::deck {

namespace {

// Default image size of each kind (doc/figures.md; the same as figures::default_size).
std::pair<int, int> default_size(const std::string& kind) {
  if (kind == "MODES") return {1000, 950};
  if (kind == "TIPRESP" || kind == "HUBLOAD") return {1000, 900};
  if (kind == "ROOTLOC") return {1000, 750};
  return {1000, 700};
}

bool uses_sweep(const std::string& kind) {
  return kind == "DAMPING" || kind == "ROOTLOC";
}

}  // namespace

bool is_mode_label_text(const std::string& s) {
  static const std::regex re("^(LAG|FLAP|TORS|AXIAL)[1-9][0-9]*$");
  return std::regex_match(s, re);
}

void build_plot_requests(const Deck& deck, model::AnalysisCase& analysis, Diagnostics& diag) {
  std::map<std::string, const Card*> files;  // lower-case file name -> first PLOT card writing it
  for (const Card* c : deck.all("PLOT")) {
    model::PlotRequest p;
    p.kind = c->text("KIND");
    p.where = c->where.str();
    const auto [w, h] = default_size(p.kind);
    p.width = c->has("WIDTH") ? static_cast<int>(c->integer("WIDTH")) : w;
    p.height = c->has("HEIGHT") ? static_cast<int>(c->integer("HEIGHT")) : h;
    p.all_modes = c->text("SELECT") == "ALL";
    const FieldValue& kind = (*c)["KIND"];
    if (p.kind == "FAN" && !deck.first("FANPLOT"))
      diag.error(kind.where, c->describe("KIND") + " = FAN needs fan-plot data: add a FANPLOT card", kind.width);
    // DAMPING and ROOTLOC draw the run's own sweep (results member "sweep").
    // ROOTLOC of a run without a sweep draws its one stability point.
    if (p.kind == "HUBLOAD" && !deck.first("HUBLOAD"))
      diag.error(kind.where, c->describe("KIND") + " = HUBLOAD needs the vibratory hub loads: add a HUBLOAD card",
                 kind.width);
    if (p.kind == "DAMPING" && !deck.first("SWEEP"))
      diag.error(kind.where, c->describe("KIND") + " = " + p.kind + " needs a SWEEP card", kind.width);
    if (p.kind == "ROOTLOC" && !deck.first("SWEEP") && !deck.first("FLOQUET"))
      diag.error(kind.where, c->describe("KIND") + " = " + p.kind + " needs a SWEEP or a FLOQUET card", kind.width);

    const FieldValue& mode = (*c)["MODE"];
    if (mode.given) {
      p.mode = upper(mode.text);
      if (!uses_sweep(p.kind))
        diag.warning(mode.where, c->describe("MODE") + " is not used by a " + p.kind + " figure", mode.width);
      else if (!is_mode_label_text(p.mode))
        diag.error(mode.where,
                   c->describe("MODE") + " = '" + mode.text + "' is not a mode label (LAG1, FLAP2, TORS1, AXIAL1, ...)",
                   mode.width);
    }
    const FieldValue& select = (*c)["SELECT"];
    if (select.given && p.kind != "FAN" && p.kind != "MODES")
      diag.warning(select.where, c->describe("SELECT") + " is not used by a " + p.kind + " figure", select.width);

    const FieldValue& f = (*c)["FILE"];
    if (f.given) {
      p.file = f.text;
      const bool png = p.file.size() > 4 && lower(p.file.substr(p.file.size() - 4)) == ".png";
      if (p.file.find_first_of("/\\") != std::string::npos)
        diag.error(f.where,
                   c->describe("FILE") + " = '" + f.text +
                       "' must be a plain file name: figures are written in the output folder (-o)",
                   f.width);
      else if (!png)
        diag.error(f.where, c->describe("FILE") + " = '" + f.text + "' must end in .png", f.width);
    } else {
      p.file = analysis.name + "_" + lower(p.kind) + ".png";
    }
    const std::string key = lower(p.file);
    if (auto [it, fresh] = files.emplace(key, c); !fresh)
      diag.error(f.given ? f.where : c->where,
                 "PLOT " + p.kind + " would write '" + p.file + "', which the PLOT card at " + it->second->where.str() +
                     " already writes",
                 f.given ? f.width : 4, f.given ? std::string() : "give each PLOT card its own FILE");
    analysis.plots.push_back(std::move(p));
  }
}

}  // namespace imra::deck
