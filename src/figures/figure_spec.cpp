#include "figures/figure_spec.hpp"
#include "deck/letter_case.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "deck/content_hash.hpp"
#include "deck/deck_checker.hpp"
#include "deck/plot_request_builder.hpp"
#include "deck/shear_table.hpp"
#include "figures/box_section.hpp"
#include "figures/damping_sweep.hpp"
#include "figures/dynamic_stall_loop.hpp"
#include "figures/fan_diagram.hpp"
#include "figures/mode_shapes.hpp"
#include "figures/root_locus.hpp"
#include "figures/stress_strain.hpp"
#include "figures/tip_response.hpp"
#include "figures/hub_loads.hpp"
#include "figures/validation_overlay.hpp"
#include "imra_config.hpp"
#include "report/results_json.hpp"
#include "structure/stress_strain_law.hpp"
#include "validation/reference_table.hpp"

namespace imra::figures {

using deck::lower;
using deck::upper;

namespace {

namespace fs = std::filesystem;
using deck::Card;
using deck::Diagnostics;
using deck::FieldValue;


std::string unquote(const std::string& s) {
  if (s.size() >= 2 && s.front() == '\'' && s.back() == '\'') return s.substr(1, s.size() - 2);
  return s;
}

std::string shown(const fs::path& p) {
  return p.lexically_normal().string();
}

// Why a file cannot be read, or "" when it can.
std::string unreadable(const fs::path& p) {
  std::error_code ec;
  if (!fs::exists(p, ec)) return "no such file";
  if (fs::is_directory(p, ec)) return "is a directory";
  std::ifstream in(p, std::ios::binary);
  if (!in) return "permission denied";
  return {};
}

bool read_bytes(const fs::path& p, std::string& bytes) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  bytes = ss.str();
  return true;
}

void field_error(Diagnostics& diag, const Card& c, const char* field, const std::string& msg) {
  const FieldValue& v = c[field];
  diag.error(v.where, c.describe(field) + msg, v.width);
}

bool needs_results(Kind k) {
  return k == Kind::Fan || k == Kind::Modes || k == Kind::Valid || k == Kind::TipResponse || k == Kind::Damping ||
         k == Kind::RootLocus || k == Kind::HubLoads;
}
// Kinds that overlay several results files (one RESULTS card each, with a LABEL).
bool overlays_results(Kind k) {
  return k == Kind::TipResponse || k == Kind::Damping;
}
bool uses_mode(Kind k) {
  return k == Kind::Damping || k == Kind::RootLocus;
}

}  // namespace

std::optional<FigureJob> read_plot_spec(const std::string& spec_path, const PlotSpecOptions& opt, Diagnostics& diag) {
  deck::DeckText text = deck::read_deck_text(spec_path, diag);
  if (text.files_read.empty()) return std::nullopt;
  const deck::Deck d = deck::check_deck(text, diag, deck::CardContext::PlotSpec);
  if (diag.has_errors()) return std::nullopt;

  const Card* fc = d.first("FIGURE");
  if (!fc) return std::nullopt;  // reported by check_deck (required card)
  const Kind kind = *parse_kind(fc->text("KIND"));
  const fs::path base = fs::path(spec_path).parent_path();
  // A file a card names is relative to the file holding that card (an INCLUDEd file in a
  // subfolder names its files from there); names in the spec itself keep the spec's spelling.
  const std::string base_abs = fs::absolute(base).lexically_normal().string();
  auto resolve = [&](const Card& c, const std::string& name) {
    if (fs::path(name).is_absolute()) return fs::path(name);
    if (c.where.folder && fs::path(*c.where.folder) != fs::path(base_abs)) return fs::path(c.where.resolve(name));
    return base / name;
  };

  // The cards each kind needs, and those it ignores.
  struct Need {
    const char* card;
    bool needed, used;
  };
  const Need needs[] = {{"RESULTS", needs_results(kind), needs_results(kind)},
                        {"VALCASE", kind == Kind::Valid, kind == Kind::Valid},
                        {"REFLAB", false, kind == Kind::Valid},
                        {"REFPTS", false, kind == Kind::Damping},
                        {"SHEAR", kind == Kind::Stress, kind == Kind::Stress},
                        {"STALLPT", kind == Kind::Stall, kind == Kind::Stall},
                        {"BOXSEC", kind == Kind::Section, kind == Kind::Section}};
  for (const Need& n : needs) {
    const Card* c = d.first(n.card);
    if (n.needed && !c) field_error(diag, *fc, "KIND", " = " + kind_name(kind) + " needs a " + n.card + " card");
    if (!n.used && c)
      diag.warning(c->where, std::string(n.card) + " is not used by a " + kind_name(kind) + " figure",
                   static_cast<int>(std::string(n.card).size()));
  }

  const std::vector<const Card*> results_cards = d.all("RESULTS");
  if (needs_results(kind) && !overlays_results(kind) && results_cards.size() > 1)
    diag.error(results_cards[1]->where,
               "a " + kind_name(kind) + " figure takes one RESULTS card (the first is at " +
                   results_cards[0]->where.str() + "); TIPRESP and DAMPING overlay several",
               7);
  for (const Card* rc : results_cards)
    if (const FieldValue& l = (*rc)["LABEL"]; l.given && needs_results(kind) && !overlays_results(kind))
      diag.warning(l.where, rc->describe("LABEL") + " is not used by a " + kind_name(kind) + " figure", l.width);

  FigureJob job;
  job.kind = kind;
  job.source = "FIGURE " + kind_name(kind) + " at " + fc->where.str();
  const FieldValue& file = (*fc)["FILE"];
  if (file.given) {
    job.file = file.text;
    const bool png = job.file.size() > 4 && lower(job.file.substr(job.file.size() - 4)) == ".png";
    if (job.file.find_first_of("/\\") != std::string::npos)
      field_error(diag, *fc, "FILE",
                  " = '" + file.text + "' must be a plain file name: figures are written in the output folder (-o)");
    else if (!png)
      field_error(diag, *fc, "FILE", " = '" + file.text + "' must end in .png");
  } else {
    job.file = fs::path(spec_path).stem().string() + ".png";
  }

  FigureOptions o;
  if (fc->has("WIDTH")) o.width = static_cast<int>(fc->integer("WIDTH"));
  if (fc->has("HEIGHT")) o.height = static_cast<int>(fc->integer("HEIGHT"));
  o.all_modes = fc->text("SELECT") == "ALL";
  if (const FieldValue& sel = (*fc)["SELECT"]; sel.given && kind != Kind::Fan && kind != Kind::Modes)
    diag.warning(sel.where, fc->describe("SELECT") + " is not used by a " + kind_name(kind) + " figure", sel.width);
  if (const FieldValue& m = (*fc)["MODE"]; m.given) {
    o.mode = upper(m.text);
    if (!uses_mode(kind))
      diag.warning(m.where, fc->describe("MODE") + " is not used by a " + kind_name(kind) + " figure", m.width);
    else if (!deck::is_mode_label_text(o.mode))
      field_error(diag, *fc, "MODE", " = '" + m.text + "' is not a mode label (LAG1, FLAP2, TORS1, AXIAL1, ...)");
  }
  if (const Card* c = d.first("XLABEL")) o.axes.xlabel = unquote(c->text("TEXT"));
  if (const Card* c = d.first("YLABEL")) o.axes.ylabel = unquote(c->text("TEXT"));
  if (const Card* ac = d.first("AXES")) {
    if (ac->has("XMIN")) o.axes.xmin = ac->real("XMIN");
    if (ac->has("XMAX")) o.axes.xmax = ac->real("XMAX");
    if (ac->has("YMIN")) o.axes.ymin = ac->real("YMIN");
    if (ac->has("YMAX")) o.axes.ymax = ac->real("YMAX");
    if (o.axes.xmin && o.axes.xmax && !(*o.axes.xmax > *o.axes.xmin))
      field_error(diag, *ac, "XMAX", " = " + ac->text("XMAX") + " must exceed XMIN = " + ac->text("XMIN"));
    if (o.axes.ymin && o.axes.ymax && !(*o.axes.ymax > *o.axes.ymin))
      field_error(diag, *ac, "YMAX", " = " + ac->text("YMAX") + " must exceed YMIN = " + ac->text("YMIN"));
  }

  // Files named by the cards: every one is read now, so that all problems are reported together.
  std::vector<nlohmann::json> results_list;  // one per RESULTS card used, in card order
  std::vector<std::string> results_names, results_labels;
  for (const Card* rc : results_cards) {
    if (!needs_results(kind) || (!overlays_results(kind) && rc != results_cards.front())) break;
    const std::string& name = rc->text("FILE");
    const fs::path p = opt.results_dir.empty() ? resolve(*rc, name) : fs::path(opt.results_dir) / fs::path(name).filename();
    const std::string rname = shown(p);
    nlohmann::json results;
    std::string bytes;
    if (std::string why = unreadable(p); !why.empty()) {
      field_error(diag, *rc, "FILE",
                  ": cannot read results file '" + name + "' (" + shown(fs::absolute(p)) + "): " + why);
    } else if (!read_bytes(p, bytes)) {
      field_error(diag, *rc, "FILE", ": cannot read results file '" + name + "' (" + rname + ")");
    } else {
      try {
        results = nlohmann::json::parse(bytes);
        if (!results.is_object() || results.value("schema", std::string()) != report::kResultsSchema)
          field_error(diag, *rc, "FILE",
                      ": '" + rname + "' is not an IMRA results file (schema " + report::kResultsSchema + ")");
      } catch (const nlohmann::json::exception& e) {
        field_error(diag, *rc, "FILE", ": '" + rname + "' is not valid JSON (" + e.what() + ")");
      }
    }
    results_list.push_back(std::move(results));
    results_names.push_back(rname);
    results_labels.push_back(unquote(rc->text("LABEL")));
  }

  // Published points of a DAMPING figure: every REFPTS card's (X, table value of ID) pairs.
  for (const Card* rc : d.all("REFPTS")) {
    if (kind != Kind::Damping) break;
    const std::string& name = rc->text("TABLE");
    const fs::path p = resolve(*rc, name);
    if (p.extension() != ".csv") {
      field_error(diag, *rc, "TABLE", " = '" + name + "' must name a reference table (.csv)");
      continue;
    }
    if (std::string why = unreadable(p); !why.empty()) {
      field_error(diag, *rc, "TABLE",
                  ": cannot read reference table '" + name + "' (" + shown(fs::absolute(p)) + "): " + why);
      continue;
    }
    validation::ReferenceTable table;
    try {
      table = validation::read_reference_table(p.parent_path().string(), p.stem().string());
    } catch (const std::exception& e) {
      field_error(diag, *rc, "TABLE", ": " + std::string(e.what()));
      continue;
    }
    ReferencePoints pts;
    pts.label = rc->has("LABEL") ? unquote(rc->text("LABEL")) : "reference: " + escape_markup(table.title);
    for (int i = 1; i <= 6; ++i) {
      const std::string xf = "X" + std::to_string(i), idf = "ID" + std::to_string(i);
      if (rc->has(xf) != rc->has(idf)) {
        field_error(diag, *rc, rc->has(xf) ? idf.c_str() : xf.c_str(),
                    " is missing: point " + std::to_string(i) + " needs both " + xf + " and " + idf);
        continue;
      }
      if (!rc->has(xf)) continue;
      const auto it = table.values.find(rc->text(idf));
      if (it == table.values.end()) {
        field_error(diag, *rc, idf.c_str(), " = '" + rc->text(idf) + "' is not a row of '" + shown(p) + "'");
        continue;
      }
      pts.x.push_back(rc->real(xf));
      pts.y.push_back(it->second.value);
    }
    o.reference_points.push_back(std::move(pts));
  }

  ValidationOverlayData vdata;
  std::string case_dir_shown;
  if (const Card* vc = d.first("VALCASE"); vc && kind == Kind::Valid) {
    const fs::path cdir = resolve(*vc, vc->text("CASE")), rdir = resolve(*vc, vc->text("REFDIR"));
    case_dir_shown = shown(cdir);
    bool ok = true;
    std::error_code ec;
    if (std::string why = unreadable(cdir / "case.txt"); !why.empty()) {
      field_error(diag, *vc, "CASE",
                  ": cannot read validation case '" + vc->text("CASE") + "' (" +
                      shown(fs::absolute(cdir / "case.txt")) + "): " + why);
      ok = false;
    }
    if (!fs::is_directory(rdir, ec)) {
      field_error(
          diag, *vc, "REFDIR",
          ": reference folder '" + vc->text("REFDIR") + "' (" + shown(fs::absolute(rdir)) + ") is not a folder");
      ok = false;
    }
    if (ok) {
      try {
        vdata = read_validation_overlay(cdir.string(), rdir.string());
        if (const Card* rl = d.first("REFLAB")) vdata.reference_label = unquote(rl->text("TEXT"));
      } catch (const FigureError& e) {
        const std::string m = e.what();
        field_error(diag, *vc, m.rfind("reference table", 0) == 0 ? "REFDIR" : "CASE", ": " + m);
      }
    }
  }

  StallLoopData stall;
  std::string stall_shown, stall_sha;
  // The data file a card's field names, resolved as above; false, with the error on the field, when it
  // cannot be read.
  auto readable = [&](const Card& c, const char* field, const char* what, fs::path& p) {
    p = resolve(c, c.text(field));
    const std::string why = unreadable(p);
    if (!why.empty())
      field_error(diag, c, field,
                  ": cannot read " + std::string(what) + " table '" + c.text(field) + "' (" + shown(fs::absolute(p)) + "): " + why);
    return why.empty();
  };

  if (const Card* sc = d.first("STALLPT"); sc && kind == Kind::Stall) {
    fs::path p;
    const bool ok = readable(*sc, "TABLE", "C81", p);
    stall_shown = shown(p);
    if (ok) {
      try {
        stall.table = aero::AirfoilTable::read_c81(p.string());
        std::string bytes;
        if (read_bytes(p, bytes)) stall_sha = deck::sha256_hex(bytes);
      } catch (const std::exception& e) {
        field_error(diag, *sc, "TABLE", ": " + std::string(e.what()));
      }
    }
    stall.table_name = p.filename().string();
    stall.mach = sc->real("MACH");
    stall.mean_deg = sc->real("MEAN");
    stall.amplitude_deg = sc->real("AMP");
    stall.k = sc->real("K");
    stall.parameters.Tp = sc->real("TP");
    stall.parameters.Tf = sc->real("TF");
    stall.parameters.Tv = sc->real("TV");
    stall.parameters.Tvl = sc->real("TVL");
    stall.parameters.cn1 = sc->real("CN1");
  }

  ShearLawData sdata;
  std::string table_sha, table_shown;
  if (const Card* sc = d.first("SHEAR"); sc && kind == Kind::Stress) {
    fs::path p;
    const bool ok = readable(*sc, "FILE", "SHEARTB", p);
    table_shown = shown(p);
    if (ok) {
      // The deck reader reads the table (a data file): its problems are located in the table itself.
      const int errors_before = diag.error_count();
      deck::ShearTableFile t = deck::read_shear_table_file(p.string(), diag);
      if (diag.error_count() > errors_before)
        field_error(diag, *sc, "FILE", ": the SHEARTB table '" + table_shown + "' has errors (above)");
      else if (t.points.empty())
        field_error(diag, *sc, "FILE", ": '" + table_shown + "' has no SHEARTB cards");
      sdata.table = std::move(t.points);
      table_sha = t.sha256;
    }
    sdata.s1 = sc->real("S1");
    if (sc->has("GMAX")) sdata.gamma_max = sc->real("GMAX");
    sdata.table_name = p.filename().string();
  }

  BoxSectionData bdata;
  if (const Card* bc = d.first("BOXSEC"); bc && kind == Kind::Section) {
    bdata.box = {bc->real("C"), bc->real("H"), bc->real("T1"), bc->real("T2")};
    bdata.centre = {bc->real("YC"), bc->real("ZC")};
    if (bc->has("LAMBDA")) bdata.lambda_deg = bc->real("LAMBDA") * 180.0 / std::numbers::pi;
    bdata.unit = lower(bc->text("UNIT"));
    if (!(2 * bdata.box.t1 < bdata.box.h))
      field_error(diag, *bc, "T1", " = " + bc->text("T1") + " is too thick: the two horizontal flanges need 2 T1 < H");
    if (!(2 * bdata.box.t2 < bdata.box.c))
      field_error(diag, *bc, "T2", " = " + bc->text("T2") + " is too thick: the two vertical flanges need 2 T2 < C");
  }

  if (diag.has_errors()) return std::nullopt;

  // Build the figure: the data was read, but it may still not be drawable.
  try {
    Provenance prov;
    static const nlohmann::json no_results;
    const nlohmann::json& results = results_list.empty() ? no_results : results_list.front();
    const std::string results_name = results_names.empty() ? std::string() : results_names.front();
    std::vector<ResultsCase> cases;
    for (size_t i = 0; i < results_list.size(); ++i)
      for (const ResultsCase& c : subcase_cases(results_list[i], results_labels[i], results_names[i])) cases.push_back(c);
    if (needs_results(kind)) {
      prov = provenance_of(results, results_name);
      // The other results files of an overlay: deck-2, deck-2-sha256, ...
      for (size_t i = 1; i < results_list.size(); ++i) {
        const Provenance pi = provenance_of(results_list[i], results_names[i]);
        prov.extra.emplace_back("deck-" + std::to_string(i + 1), pi.deck);
        prov.extra.emplace_back("deck-" + std::to_string(i + 1) + "-sha256", pi.deck_sha256);
      }
    } else {
      prov.deck = spec_path;
      prov.deck_sha256 = d.sha256;
      prov.imra_version = config::version;
    }
    prov.extra.emplace_back("figure-spec", spec_path);
    prov.extra.emplace_back("figure-spec-sha256", d.sha256);
    switch (kind) {
      case Kind::Fan:
        job.figure = fan_diagram(results, o, results_name);
        break;
      case Kind::Modes:
        job.figure = mode_shapes(results, o, results_name);
        break;
      case Kind::Valid: {
        job.figure = validation_overlay(results, vdata, o, results_name);
        std::string tables;
        for (const auto& t : vdata.tables) tables += (tables.empty() ? "" : " ") + t;
        prov.extra.emplace_back("validation-case", case_dir_shown);
        prov.extra.emplace_back("reference-tables", tables);
        break;
      }
      case Kind::Stress:
        job.figure = stress_strain(sdata, o);
        prov.extra.emplace_back("data-file", table_shown);
        prov.extra.emplace_back("data-sha256", table_sha);
        break;
      case Kind::Section:
        job.figure = box_section(bdata, o);
        break;
      case Kind::TipResponse:
        job.figure = tip_response(cases, o);
        break;
      case Kind::Damping:
        job.figure = damping_sweep(cases, o, &job.notes);
        break;
      case Kind::RootLocus:
        job.figure = root_locus(results, o, results_name, &job.notes);
        break;
      case Kind::HubLoads:
        job.figure = hub_loads_figure(results, o, results_name);
        break;
      case Kind::Stall:
        job.figure = dynamic_stall_loop(stall, o);
        prov.extra.emplace_back("data-file", stall_shown);
        prov.extra.emplace_back("data-sha256", stall_sha);
        break;
    }
    job.metadata = png_metadata(prov, kind, job.figure.title);
    add_not_drawn_metadata(job);
  } catch (const std::exception& e) {
    throw FigureError(figure_failure((fs::path(opt.out_dir) / job.file).string(), job.source, e.what()));
  }
  return job;
}

FigureOutcome plot_spec(const std::string& spec_path, const PlotSpecOptions& opt, std::ostream& out, std::ostream& err) {
  Diagnostics diag;
  std::optional<FigureJob> job;
  try {
    job = read_plot_spec(spec_path, opt, diag);
  } catch (const std::exception& e) {
    diag.print(err);
    err << e.what() << "\n";
    return FigureOutcome::FigureFailed;
  }
  if (!job) {
    diag.print(err);
    err << "imra: " << spec_path << ": figure specification has errors; no figure was written\n";
    return FigureOutcome::InputError;
  }
  if (diag.warning_count()) diag.print(err);
  std::error_code ec;
  fs::create_directories(opt.out_dir, ec);
  if (ec) {
    err << "imra: cannot create output folder " << opt.out_dir << ": " << ec.message() << "\n";
    return FigureOutcome::OutputError;
  }
  return write_figure(*job, opt.out_dir, out, err);
}

}  // namespace imra::figures
