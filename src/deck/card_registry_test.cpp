#include "deck/card_registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "deck/units.hpp"

namespace imra::deck {

// Everything a deck writes in a field must fit in 8 columns: card names (7 for
// the large-field NAME*), choice values; field names are unique per card.
TEST(CardRegistry, NamesFitTheCardImage) {
  std::set<std::string> cards;
  for (const auto& c : card_registry()) {
    EXPECT_LE(c.name.size(), 7u) << c.name;
    EXPECT_TRUE(cards.insert(c.name).second) << "duplicate card " << c.name;
    EXPECT_FALSE(c.help.empty()) << c.name;
    std::set<std::string> fields;
    for (const auto& f : c.fields) {
      EXPECT_TRUE(fields.insert(f.name).second) << c.name << " " << f.name;
      EXPECT_FALSE(f.help.empty()) << c.name << " " << f.name;
      for (const auto& ch : f.choices) EXPECT_LE(ch.size(), 8u) << c.name << " " << ch;
      EXPECT_FALSE(f.required && f.default_text) << c.name << " " << f.name << " is required and has a default";
      // A dimensional default must not depend on the unit system.
      if (f.default_text && f.dim != Dimension::None && f.dim != Dimension::Angle)
        EXPECT_EQ(std::stod(*f.default_text), 0.0) << c.name << " " << f.name;
    }
  }
}

TEST(CardRegistry, SuggestionsFindNearNames) {
  EXPECT_EQ(suggest_cards("BLSTAT").front(), "BLSTA");
  EXPECT_EQ(suggest_cards("MODSE").front(), "MODES");
  EXPECT_TRUE(suggest_cards("QQQQQQQ").empty());
}

// suggest_cards computes its distances only as far as 2; the same suggestions from the
// full Levenshtein distance written out here, for near and far misspellings of every card.
TEST(CardRegistry, SuggestionsMatchTheFullEditDistance) {
  auto full = [](const std::string& a, const std::string& b) {
    std::vector<std::vector<int>> d(a.size() + 1, std::vector<int>(b.size() + 1));
    for (size_t i = 0; i <= a.size(); ++i) d[i][0] = static_cast<int>(i);
    for (size_t j = 0; j <= b.size(); ++j) d[0][j] = static_cast<int>(j);
    for (size_t i = 1; i <= a.size(); ++i)
      for (size_t j = 1; j <= b.size(); ++j)
        d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    return d[a.size()][b.size()];
  };
  auto expected = [&](const std::string& name) {
    std::vector<std::pair<int, std::string>> scored;
    for (const auto& c : card_registry()) {
      const int d = full(name, c.name);
      const bool prefix = name.size() >= 3 && c.name.rfind(name.substr(0, 3), 0) == 0;
      if (d <= 2 || prefix) scored.emplace_back(prefix && d > 2 ? 3 : d, c.name);
    }
    std::sort(scored.begin(), scored.end());
    std::vector<std::string> out;
    for (auto& p : scored) out.push_back(p.second);
    return out;
  };
  std::mt19937 rng(7);
  int checked = 0;
  for (const auto& c : card_registry())
    for (int k = 0; k < 12; ++k) {
      std::string w = c.name;
      for (int e = 0; e <= k % 5; ++e) {  // 1 to 5 random edits
        const size_t at = w.empty() ? 0 : rng() % (w.size() + 1);
        const char ch = static_cast<char>('A' + rng() % 26);
        switch (rng() % 3) {
          case 0: w.insert(at, 1, ch); break;
          case 1: if (at < w.size()) w.erase(at, 1); break;
          default: if (at < w.size()) w[at] = ch;
        }
      }
      if (k == 11) w += std::string(40, 'Q');
      EXPECT_EQ(suggest_cards(w), expected(w)) << w;
      ++checked;
    }
  EXPECT_GT(checked, 300);
}

TEST(CardRegistry, RangeDescriptions) {
  Range r;
  r.lo = 0;
  r.lo_open = true;
  EXPECT_EQ(r.describe("CHORD"), "CHORD > 0");
  EXPECT_FALSE(r.contains(0.0));
  EXPECT_TRUE(r.contains(1e-9));
  r.hi = 1;
  EXPECT_EQ(r.describe("MU"), "0 < MU <= 1");
}

// Conversion factors of the English engineering units (exact definitions).
TEST(Units, EnglishToSi) {
  EXPECT_DOUBLE_EQ(to_si_factor(UnitSystem::English, Dimension::Length), 0.3048);
  EXPECT_NEAR(to_si_factor(UnitSystem::English, Dimension::Mass), 14.593902937206, 1e-11);
  EXPECT_NEAR(to_si_factor(UnitSystem::English, Dimension::BendingStiffness), 4.4482216152605 * 0.3048 * 0.3048, 1e-15);
  EXPECT_NEAR(to_si_factor(UnitSystem::English, Dimension::Density), 515.378818, 1e-6);
  EXPECT_DOUBLE_EQ(to_si_factor(UnitSystem::SI, Dimension::BendingStiffness), 1.0);
  EXPECT_DOUBLE_EQ(to_si_factor(UnitSystem::Nondim, Dimension::Angle), 3.14159265358979323846 / 180.0);
}

}  // namespace imra::deck
