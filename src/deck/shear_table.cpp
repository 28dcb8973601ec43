#include "deck/shear_table.hpp"

#include "deck/deck_reader.hpp"

namespace imra::deck {

std::vector<std::pair<double, double>> shear_table_points(const std::vector<const Card*>& points, Diagnostics& diag) {
  std::vector<std::pair<double, double>> t;
  for (size_t i = 0; i < points.size(); ++i) {
    const Card& k = *points[i];
    if (i > 0 && !(k.real("STRAIN") > points[i - 1]->real("STRAIN")))
      diag.error(k["STRAIN"].where,
                 k.describe("STRAIN") + " = " + k.text("STRAIN") +
                     " is not greater than the previous point's: strains must increase",
                 k["STRAIN"].width);
    if (k.real("STRAIN") == 0.0 && k.real("STRESS") != 0.0)
      diag.error(k["STRESS"].where,
                 k.describe("STRESS") + " = " + k.text("STRESS") +
                     " at zero strain: the law passes through the origin (stress 0 at strain 0)",
                 k["STRESS"].width);
    t.emplace_back(k.real("STRAIN"), k.real("STRESS"));
  }
  return t;
}

ShearTableFile read_shear_table_file(const std::string& path, Diagnostics& diag) {
  const DeckText text = read_deck_text(path, diag, DeckFileKind::DataFile);
  const Deck d = check_data_file(text, diag, "SHEARTB");
  ShearTableFile f;
  f.points = shear_table_points(d.all("SHEARTB"), diag);
  f.sha256 = text.sha256;
  return f;
}

}  // namespace imra::deck
