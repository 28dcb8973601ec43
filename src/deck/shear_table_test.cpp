// SHEARTB tables read by the deck reader as data files: the values, and errors
// that name the file, line, column, card and field.
#include "deck/shear_table.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "testing/unique_temp_dir.hpp"

namespace imra::deck {
namespace {

std::string errors_of(const Diagnostics& d) {
  std::string s;
  for (const auto& x : d.all()) s += format_diagnostic(x) + "\n";
  return s;
}

struct TableFile {
  testing::UniqueTempDir dir{"imra_shear_table"};
  std::string path;
  explicit TableFile(const std::string& text) : path((dir / "law.dat").string()) { std::ofstream(path) << text; }
};

TEST(ShearTableFile, ReadsFreeFieldCardsAndComments) {
  TableFile f("$ a comment\nSHEARTB, 0.0, 0.0\n  sheartb, 0.1 ,  5.0\nSHEARTB,0.2,7.5 $ trailing comment\n");
  Diagnostics d;
  const ShearTableFile t = read_shear_table_file(f.path, d);
  ASSERT_FALSE(d.has_errors()) << errors_of(d);
  ASSERT_EQ(t.points.size(), 3u);
  EXPECT_EQ(t.points[1], (std::pair<double, double>{0.1, 5.0}));
  EXPECT_EQ(t.points[2], (std::pair<double, double>{0.2, 7.5}));
  EXPECT_EQ(t.sha256.size(), 64u);
}

TEST(ShearTableFile, CommittedTableHasItsGeneratedPoints) {
  Diagnostics d;
  const ShearTableFile t = read_shear_table_file(std::string(IMRA_SOURCE_DIR) + "/decks/shear_law_table.dat", d);
  ASSERT_FALSE(d.has_errors()) << errors_of(d);
  ASSERT_EQ(t.points.size(), 101u);  // "$ number of points: 101" in its header
  EXPECT_EQ(t.points.front(), (std::pair<double, double>{0.0, 0.0}));
  EXPECT_DOUBLE_EQ(t.points[1].first, 0.0002);
  EXPECT_DOUBLE_EQ(t.points[1].second, 159.94991202955686);
}

TEST(ShearTableFile, ErrorsNameFileLineColumnCardAndField) {
  TableFile f("$ header\nSHEARTB, 0.0, 0.0\nSHEARTB, 0.1\nSHEARTB, 0.05, x1\nSHEARTB, 0.04, 3.0\nROTOR, 1\n");
  Diagnostics d;
  (void)read_shear_table_file(f.path, d);
  const std::string e = errors_of(d);
  EXPECT_NE(e.find(f.path + ":3:"), std::string::npos) << e;
  EXPECT_NE(e.find("SHEARTB field 3 (STRESS) is required but missing"), std::string::npos) << e;
  EXPECT_NE(e.find(f.path + ":4:16: error: SHEARTB field 3 (STRESS)"), std::string::npos) << e;
  EXPECT_NE(e.find(f.path + ":5:10: error: SHEARTB field 2 (STRAIN) = 0.04 is not greater than the previous"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find(f.path + ":6:1: error: card 'ROTOR' in a SHEARTB data file"), std::string::npos) << e;
  EXPECT_EQ(e.find("ENDDATA"), std::string::npos) << "a data file needs no ENDDATA: " << e;
}

TEST(ShearTableFile, StressAtZeroStrainMustBeZero) {
  TableFile f("SHEARTB, 0.0, 2.0\nSHEARTB, 0.1, 5.0\n");
  Diagnostics d;
  (void)read_shear_table_file(f.path, d);
  EXPECT_NE(errors_of(d).find(":1:15: error: SHEARTB field 3 (STRESS) = 2.0 at zero strain"), std::string::npos)
      << errors_of(d);
}

}  // namespace
}  // namespace imra::deck
