// imra-validate: runs one validation case and compares its results with the
// reference tables; writes a markdown report fragment.
//   imra-validate CASE_DIR --reference DIR [--report FILE] [--results FILE]
// --results writes the results JSON of the case's deck (for the report figures); the results of
// the second decks of `same` checks go beside it, named by their deck stems.
// Exit 0 when every check passes, 1 when any fails, 2 on a malformed case.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "quantity_path.hpp"
#include "validation/reference_table.hpp"
#include "report/results_json.hpp"
#include "app/run_case.hpp"
#include "validation/validation_case.hpp"

namespace {

using namespace imra;
using namespace imra::validation;

std::string g(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.8g", v);
  return b;
}

struct Row {
  std::string check, computed, reference, difference, tolerance, verdict, source;
};

nlohmann::json solve_deck(const std::string& deck, int n_elements_override = 0) {
  std::ostringstream err;
  auto loaded = app::load_case(deck, err);
  if (!loaded) throw std::runtime_error("deck " + deck + " has errors:\n" + err.str());
  if (n_elements_override > 0) loaded->second.n_elements = n_elements_override;
  return report::results_json(app::solve_case(std::move(loaded->first), std::move(loaded->second)));
}

bool within(double computed, double ref, const Tolerance& t) {
  if (!std::isfinite(computed)) return false;  // NaN always fails
  const double d = std::abs(computed - ref);
  return t.relative ? d <= t.value * std::abs(ref) : d <= t.value;
}

std::string diff_text(double c, double r) {
  const double d = c - r;
  return g(d) + (r != 0 ? " (" + g(100.0 * d / std::abs(r)) + " %)" : "");
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir, ref_dir, report_path, results_path;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--reference" && i + 1 < argc) ref_dir = argv[++i];
    else if (a == "--report" && i + 1 < argc) report_path = argv[++i];
    else if (a == "--results" && i + 1 < argc) results_path = argv[++i];
    else if (dir.empty()) dir = a;
    else {
      std::cerr << "usage: imra-validate CASE_DIR --reference DIR [--report FILE] [--results FILE]\n";
      return 2;
    }
  }
  if (dir.empty() || ref_dir.empty()) {
    std::cerr << "usage: imra-validate CASE_DIR --reference DIR [--report FILE] [--results FILE]\n";
    return 2;
  }
  ValidationCase vc;
  std::vector<Row> rows;
  std::map<std::string, ReferenceTable> tables;
  bool all_pass = true;
  try {
    vc = read_validation_case(dir);
    const std::string deck = dir + "/" + vc.deck;
    const nlohmann::json main = solve_deck(deck);
    if (!results_path.empty()) {
      const std::filesystem::path rp(results_path);
      if (rp.has_parent_path()) std::filesystem::create_directories(rp.parent_path());
      std::ofstream out(results_path);
      out << main.dump(2) << "\n";
      if (!out) throw std::runtime_error("cannot write results file " + results_path);
    }
    std::map<std::string, nlohmann::json> others;
    auto table = [&](const std::string& name) -> const ReferenceTable& {
      // "./name": a table beside the case (a regression baseline), else reference/name.csv.
      if (!tables.count(name))
        tables.emplace(name, name.rfind("./", 0) == 0 ? read_reference_table(dir, name.substr(2))
                                                      : read_reference_table(ref_dir, name));
      return tables.at(name);
    };
    auto reference = [&](const Check& k) -> const ReferenceValue& {
      const ReferenceTable& t = table(k.table);
      auto it = t.values.find(k.id);
      if (it == t.values.end())
        throw std::runtime_error(dir + "/case.txt:" + std::to_string(k.line) + ": no id '" + k.id + "' in table " + k.table);
      return it->second;
    };
    for (const Check& k : vc.checks) {
      std::string why;
      Row row;
      row.check = "`" + k.quantity + "`";
      row.tolerance = k.tolerance.text;
      if (k.kind == Check::Kind::Reference) {
        const ReferenceValue& rv = reference(k);
        auto c = lookup_quantity(main, k.quantity, why);
        row.computed = c ? g(*c) : "missing: " + why;
        row.reference = g(rv.value);
        row.difference = c ? diff_text(*c, rv.value) : "-";
        row.source = k.table + ":" + k.id + (rv.note.empty() ? "" : " (" + rv.note + ")");
        row.verdict = c && within(*c, rv.value, k.tolerance) ? "PASS" : "FAIL";
      } else if (k.kind == Check::Kind::Same) {
        if (!others.count(k.other_deck)) {
          others[k.other_deck] = solve_deck(dir + "/" + k.other_deck);
          // The second decks' results are kept beside the main one's, by their own stems (figures overlay them).
          if (!results_path.empty()) {
            const std::filesystem::path op = std::filesystem::path(results_path).parent_path() /
                                             (std::filesystem::path(k.other_deck).stem().string() + ".json");
            std::ofstream out(op);
            out << others[k.other_deck].dump(2) << "\n";
            if (!out) throw std::runtime_error("cannot write results file " + op.string());
          }
        }
        auto c = lookup_quantity(main, k.quantity, why);
        std::string why2;
        auto r = lookup_quantity(others[k.other_deck], k.other_quantity.empty() ? k.quantity : k.other_quantity, why2);
        row.computed = c ? g(*c) : "missing: " + why;
        row.reference = r ? g(*r) : "missing: " + why2;
        row.difference = c && r ? diff_text(*c, *r) : "-";
        row.source = "second deck " + k.other_deck + (k.other_quantity.empty() ? "" : ", " + k.other_quantity);
        row.verdict = c && r && within(*c, *r, k.tolerance) ? "PASS" : "FAIL";
      } else if (k.kind == Check::Kind::RelChange) {
        // A published relative change against IMRA's, with the verdict IMRA is known to give.
        const ReferenceValue& rv = reference(k);
        std::string why2;
        auto a = lookup_quantity(main, k.quantity, why);
        auto b = lookup_quantity(main, k.other_quantity, why2);
        row.check = "relative change (" + k.direction + ") `" + k.quantity + "` -> `" + k.other_quantity + "`";
        if (a && b && *a != 0.0) {
          const double rc = k.direction == "decrease" ? 100.0 * (std::abs(*a) - std::abs(*b)) / std::abs(*a)
                                                      : 100.0 * (std::abs(*b) - std::abs(*a)) / std::abs(*a);
          const bool agree = std::isfinite(rc) && std::abs(rc - rv.value) <= k.tolerance.value * (k.tolerance.relative ? std::abs(rv.value) : 1.0);
          row.computed = g(rc) + " % (" + g(*a) + " -> " + g(*b) + ")";
          row.difference = g(rc - rv.value) + " points";
          row.verdict = std::string(agree ? "AGREE" : "DISAGREE") + (agree == (k.expect == "AGREE") ? " (as expected)" : " (UNEXPECTED: FAIL)");
        } else {
          row.computed = "missing: " + (a ? why2 : why);
          row.difference = "-";
          row.verdict = "FAIL";
        }
        row.reference = g(rv.value) + " %";
        row.source = k.table + ":" + k.id + (rv.note.empty() ? "" : " (" + rv.note + ")");
      } else if (k.kind == Check::Kind::Claim) {
        // A qualitative statement: the sign of a (or b - a) over the points a `[*]` runs over.
        const ReferenceValue& rv = reference(k);
        std::string why2;
        const std::vector<std::string> as = expand_wildcard(main, k.quantity, why);
        const std::vector<std::string> bs =
            k.other_quantity.empty() ? std::vector<std::string>{} : expand_wildcard(main, k.other_quantity, why2);
        const int want = rv.value > 0 ? 1 : rv.value < 0 ? -1 : 0;
        int n = 0, ok = 0, missing = 0;
        std::string values;
        for (size_t i = 0; i < as.size(); ++i) {
          auto a = lookup_quantity(main, as[i], why);
          std::optional<double> b;
          if (!k.other_quantity.empty()) {
            if (i >= bs.size()) { ++missing; continue; }
            b = lookup_quantity(main, bs[i], why2);
            if (!b) { ++missing; continue; }
          }
          if (!a) { ++missing; continue; }
          const double v = b ? *b - *a : *a;
          const double scale = k.tolerance.relative ? std::abs(*a) : 1.0;
          const bool holds = want == 0 ? std::abs(v) <= k.tolerance.value * scale
                                       : (want > 0 ? v > 0 : v < 0);
          ++n;
          ok += holds ? 1 : 0;
          values += (values.empty() ? "" : ", ") + g(v);
        }
        const bool holds = n > 0 && (k.quantifier == "ALL" ? ok == n : k.quantifier == "MOST" ? 2 * ok > n : ok > 0);
        row.check = "claim " + k.id + " (" + k.quantifier + "): sign of `" +
                    (k.other_quantity.empty() ? k.quantity : k.other_quantity + "` - `" + k.quantity) + "`";
        row.computed = (n ? values : "no points: " + why) + (missing ? " (" + std::to_string(missing) + " points missing)" : "");
        row.reference = want > 0 ? "> 0" : want < 0 ? "< 0" : "negligible";
        row.difference = std::to_string(ok) + " of " + std::to_string(n) + " points";
        row.verdict = n == 0 ? "FAIL" : std::string(holds ? "HOLDS" : "FAILS") +
                                            (holds == (k.expect == "HOLDS") ? " (as expected)" : " (UNEXPECTED: FAIL)");
        row.source = k.table + ":" + k.id + (rv.note.empty() ? "" : " (" + rv.note + ")");
      } else {
        const ReferenceValue& rv = reference(k);
        std::vector<double> err;
        std::string values;
        for (int n : k.meshes) {
          auto c = lookup_quantity(solve_deck(deck, n), k.quantity, why);
          if (!c) throw std::runtime_error(dir + ": " + why);
          err.push_back(std::abs(*c - rv.value));
          values += (values.empty() ? "" : ", ") + std::to_string(n) + ": " + g(*c);
        }
        std::string rates;
        double last = 0.0;
        bool decreasing = true;
        for (size_t i = 1; i < err.size(); ++i) {
          last = std::log(err[i - 1] / err[i]) / std::log(double(k.meshes[i]) / k.meshes[i - 1]);
          decreasing = decreasing && err[i] < err[i - 1];
          rates += (rates.empty() ? "" : ", ") + g(last);
        }
        row.check = "convergence rate of `" + k.quantity + "` (NELEM " + values + ")";
        row.computed = "rates " + rates;
        row.reference = g(k.expected_rate);
        row.difference = g(last - k.expected_rate) + " (finest pair)";
        row.source = k.table + ":" + k.id + " (exact value " + g(rv.value) + ")";
        row.verdict = decreasing && std::abs(last - k.expected_rate) <= k.tolerance.value ? "PASS" : "FAIL";
      }
      all_pass = all_pass && (row.verdict == "PASS" || row.verdict.find("(as expected)") != std::string::npos);
      rows.push_back(row);
    }
  } catch (const std::exception& e) {
    std::cerr << "imra-validate: " << e.what() << "\n";
    return 2;
  }

  std::ostringstream md;
  md << "### " << vc.name << ": " << vc.title << "\n\n";
  // validation/cases/<case> or validation/regression/<case>
  std::filesystem::path case_path = std::filesystem::path(vc.dir).lexically_normal();
  if (!case_path.has_filename()) case_path = case_path.parent_path();  // a trailing '/'
  const std::string kind = case_path.parent_path().filename().string();
  md << "Deck `validation/" << (kind.empty() ? std::string("cases") : kind) << "/" << vc.name << "/" << vc.deck << "`. Verdict: **" << (all_pass ? "PASS" : "FAIL")
     << "**\n\n";
  md << "| check | computed | reference | difference | tolerance | result | reference source |\n";
  md << "|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows)
    md << "| " << r.check << " | " << r.computed << " | " << r.reference << " | " << r.difference << " | " << r.tolerance
       << " | " << r.verdict << " | " << r.source << " |\n";
  if (!tables.empty()) {
    md << "\nSources:\n\n";
    for (const auto& [name, t] : tables)
      md << "- `reference/" << name << ".csv` (" << t.kind << "): " << t.title << ". " << t.source << "\n";
  }
  md << "\n";
  std::cout << md.str();
  if (!report_path.empty()) {
    std::filesystem::create_directories(std::filesystem::path(report_path).parent_path());
    std::ofstream(report_path) << md.str();
  }
  return all_pass ? 0 : 1;
}
