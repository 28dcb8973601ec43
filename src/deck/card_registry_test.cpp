#include "deck/card_registry.hpp"

#include <gtest/gtest.h>

#include <set>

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
