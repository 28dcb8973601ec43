#include "deck/model_builder.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "testing/unique_temp_dir.hpp"

namespace imra::deck {

namespace {
std::optional<model::AnalysisCase> build(const std::string& text, Diagnostics& diag) {
  const imra::testing::UniqueTempDir tmp("imra_model_builder");
  const auto path = tmp / "m.deck";
  std::ofstream(path) << text;
  const Deck deck = read_deck(path.string(), diag);
  if (diag.has_errors()) return std::nullopt;
  return build_analysis_case(deck, diag);
}
const std::string kVacuum =
    "UNITS, NONDIM\nROTOR, 4, 1.0, 1.0, 0.0, 0.0\n"
    "BLSTA, 0.0, 1.0, 0.01, 0.03, 0.0023, , 0.0, 0.025\n"
    "BLSTA, 1.0, 1.0, 0.01, 0.03, 0.0023, , 0.0, 0.025\nMESH, 4\n";
}  // namespace

// Vacuum modes need no air (RHO, LOCK) and no chord.
TEST(ModelBuilder, VacuumModesNeedNoAirNorChord) {
  Diagnostics diag;
  const auto ac = build(kVacuum + "ENDDATA\n", diag);
  ASSERT_TRUE(ac.has_value()) << (diag.all().empty() ? "" : diag.all().front().message);
  EXPECT_EQ(diag.error_count(), 0);
  EXPECT_EQ(ac->rotor.air_density, 0.0);
  EXPECT_EQ(ac->rotor.blade.at(0.5).chord, 0.0);
  EXPECT_DOUBLE_EQ(ac->rotor.blade.at(0.5).km2, 0.025);
}

// ... but the forward-flight analysis does, and says which.
TEST(ModelBuilder, ForwardFlightNeedsAirAndChord) {
  Diagnostics diag;
  const auto ac = build(kVacuum + "TRIM, PRESCR, , NONE\nCONTROL, 8.0\nENDDATA\n", diag);
  EXPECT_FALSE(ac.has_value());
  int air = 0, chord = 0;
  for (const auto& d : diag.all()) {
    air += d.message.find("needs air: ROTOR RHO or AERO LOCK") != std::string::npos;
    chord += d.message.find("needs the chord at every station (CHORD > 0)") != std::string::npos;
  }
  EXPECT_EQ(air, 1);
  EXPECT_EQ(chord, 2);
}

// The physical section rule KM1^2 + KM2^2 > EG^2 at the rule's edge.
TEST(ModelBuilder, TorsionInertiaMustExceedTheMassOffset) {
  for (const auto& [eg, ok] : std::vector<std::pair<std::string, bool>>{{"0.0249", true}, {"0.025", false}, {"-0.03", false}}) {
    Diagnostics diag;
    const std::string deck = "UNITS, NONDIM\nROTOR, 4, 1.0, 1.0, 0.0, 0.0\n"
                             "BLSTA, 0.0, 1.0, 0.01, 0.03, 0.0023, , 0.0, 0.025\n+, " + eg + ", 0.0, 0.05, 0.0\n"
                             "BLSTA, 1.0, 1.0, 0.01, 0.03, 0.0023, , 0.0, 0.025\nENDDATA\n";
    const auto ac = build(deck, diag);
    EXPECT_EQ(ac.has_value(), ok) << "EG = " << eg;
  }
}

}  // namespace imra::deck
