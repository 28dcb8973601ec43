#include "deck/deck_reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <vector>

#include "deck/content_hash.hpp"
#include "deck/deck_checker.hpp"
#include "testing/unique_temp_dir.hpp"

namespace imra::deck {

namespace {
namespace fs = std::filesystem;

// A unique folder per test (kept until the test program ends).
fs::path scratch() {
  static std::vector<std::unique_ptr<imra::testing::UniqueTempDir>> dirs;
  dirs.push_back(std::make_unique<imra::testing::UniqueTempDir>(
      std::string("imra_deck_test_") + ::testing::UnitTest::GetInstance()->current_test_info()->name()));
  return dirs.back()->path();
}

std::string write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

const std::string kTail =
    "UNITS   SI\n"
    "ROTOR   4       5.0     40.0    0.0     0.0     1.225\n"
    "MESH    10\n"
    "ENDDATA\n";

Deck checked(const std::string& path, Diagnostics& diag) { return read_deck(path, diag); }
}  // namespace

// The same BLSTA card written in small, large and free field reads identically.
TEST(DeckReader, ThreeFormsNormaliseToTheSameCard) {
  const fs::path d = scratch();
  const std::string small =
      "BLSTA   0.5     5.77    5.77+4  1.71+5  1.32+4          0.0     0.125\n"
      "+       0.01    -0.02   0.275   -8.0\n";
  const std::string large =
      "BLSTA*  0.5             5.77            5.77+4          1.71+5\n"
      "*       1.32+4                          0.0             0.125\n"
      "*       0.01            -0.02           0.275           -8.0\n";
  const std::string free_field =
      "BLSTA, 0.5, 5.77, 5.77+4, 1.71+5, 1.32+4, , 0.0, 0.125\n"
      "+, 0.01, -0.02, 0.275, -8.0\n";
  const std::string free_flow = "BLSTA, 0.5, 5.77, 5.77+4, 1.71+5, 1.32+4, , 0.0, 0.125, 0.01, -0.02, 0.275, -8.0\n";
  std::vector<std::vector<double>> values;
  for (const std::string* body : {&small, &large, &free_field, &free_flow}) {
    Diagnostics diag;
    Deck deck = checked(write(d / "f.deck", *body + *body + kTail), diag);
    ASSERT_FALSE(diag.has_errors()) << *body;
    const Card* c = deck.first("BLSTA");
    ASSERT_NE(c, nullptr);
    std::vector<double> v;
    for (const auto& fv : c->values) v.push_back(fv.number);
    values.push_back(v);
    EXPECT_FALSE((*c)["EA"].has_value());
    EXPECT_TRUE((*c)["EG"].given);
  }
  for (size_t k = 1; k < values.size(); ++k) EXPECT_EQ(values[k], values[0]) << "form " << k;
  EXPECT_DOUBLE_EQ(values[0][0], 0.5);
  EXPECT_DOUBLE_EQ(values[0][11], -8.0 * 3.14159265358979323846 / 180.0);  // TWIST in radians
}

TEST(DeckReader, ContinuationFieldsKeepTheirPhysicalPosition) {
  const fs::path d = scratch();
  Diagnostics diag;
  write(d / "c.deck",
        "BLSTA   0.0     5.77    5.77+4  1.71+5  1.32+4          0.0     0.125\n"
        "+       0.0     0.0     -0.30   0.0\n" +
            kTail);
  check_deck(read_deck_text((d / "c.deck").string(), diag), diag);
  ASSERT_TRUE(diag.has_errors());
  bool found = false;
  for (const auto& e : diag.all())
    if (e.message.find("BLSTA continuation 1 field 4 (CHORD) = -0.30 m violates CHORD >= 0") != std::string::npos) {
      found = true;
      EXPECT_EQ(e.where.line, 2);
      EXPECT_EQ(e.where.column, 25);
    }
  EXPECT_TRUE(found);
}

// A free-field line that flows past its eighth data field, with or without the '+'
// marker in the tenth position, numbers the overflow as the continuation's fields.
TEST(DeckReader, FreeFieldOverflowIsNumberedAsTheContinuation) {
  const fs::path d = scratch();
  for (const std::string marker : {"", "+, "}) {
    Diagnostics diag;
    write(d / "o.deck", "BLSTA, 0.0, 5.77, 5.77+4, 1.71+5, 1.32+4, , 0.0, 0.125, " + marker + "0.0, 0.0, -0.30, 0.0\n" +
                            "BLSTA   5.0     5.77    5.77+4  1.71+5  1.32+4          0.0     0.125\n"
                            "+       0.0     0.0     0.275   0.0\n" + kTail);
    check_deck(read_deck_text((d / "o.deck").string(), diag), diag);
    bool found = false;
    for (const auto& e : diag.all())
      if (e.message.find("BLSTA continuation 1 field 4 (CHORD) = -0.30 m violates CHORD >= 0") != std::string::npos)
        found = true;
    EXPECT_TRUE(found) << "marker '" << marker << "'";
  }
}

TEST(DeckReader, IncludeIsRelativeToTheIncludingFileAndEchoed) {
  const fs::path d = scratch();
  fs::create_directories(d / "blade");
  write(d / "blade" / "stations.inc",
        "$ shared blade data\n"
        "BLSTA   0.0     5.77    5.77+4  1.71+5  1.32+4          0.0     0.125\n"
        "+       0.0     0.0     0.275   0.0\n"
        "BLSTA   5.0     5.77    5.77+4  1.71+5  1.32+4          0.0     0.125\n"
        "+       0.0     0.0     0.275   0.0\n");
  write(d / "main.deck", "INCLUDE 'blade/stations.inc'\n" + kTail);
  Diagnostics diag;
  Deck deck = read_deck((d / "main.deck").string(), diag);
  EXPECT_FALSE(diag.has_errors());
  EXPECT_EQ(deck.all("BLSTA").size(), 2u);
  EXPECT_EQ(deck.files_read.size(), 2u);
  bool echoed = false;
  for (const auto& e : deck.echo) echoed = echoed || (e.depth == 1 && e.text == "$ shared blade data");
  EXPECT_TRUE(echoed);
}

TEST(DeckReader, IncludeCycleIsAnError) {
  const fs::path d = scratch();
  write(d / "a.inc", "INCLUDE 'b.inc'\n");
  write(d / "b.inc", "INCLUDE 'a.inc'\n");
  write(d / "main.deck", "INCLUDE 'a.inc'\n" + kTail);
  Diagnostics diag;
  read_deck_text((d / "main.deck").string(), diag);
  ASSERT_TRUE(diag.has_errors());
  EXPECT_NE(diag.all().front().message.find("INCLUDE cycle"), std::string::npos);
}

TEST(DeckReader, ErrorsAreAllCollected) {
  const fs::path d = scratch();
  write(d / "e.deck",
        "UNITS   SI\n"
        "ROTOR   4.0     5       40.0\n"
        "MESH    10.0\n"
        "MODSE   2\n"
        "ENDDATA\n");
  Diagnostics diag;
  read_deck((d / "e.deck").string(), diag);
  // NBLADE real, RADIUS integer, NELEM real, unknown MODSE, missing BLSTA cards
  EXPECT_EQ(diag.error_count(), 5);
}

TEST(DeckReader, FreeFieldAcceptsTabs) {
  const fs::path d = scratch();
  Diagnostics diag;
  Deck deck = read_deck(write(d / "t.deck", "MESH,\t12\n" + std::string("UNITS   SI\nENDDATA\n")), diag);
  EXPECT_EQ(deck.first("MESH")->integer("NELEM"), 12);
}

// FIPS 180-2 test vectors.
TEST(ContentHash, Sha256Vectors) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

}  // namespace imra::deck

namespace imra::deck {

// A free-field line is not an 80-column card image: a long one reads whole.
TEST(DeckReader, FreeFieldLinesAreNotCutAtColumn80) {
  const fs::path d = scratch();
  const std::string blsta =
      "BLSTA, 0.000000000000, 5.770000000000, 5.77+4, 1.71+5, 1.32+4, , 0.000000000000, 0.125000000000, "
      "0.0, 0.0, 0.275000000000, 0.0\n";
  ASSERT_GT(blsta.size(), 81u);
  Diagnostics diag;
  write(d / "f.deck", blsta + "BLSTA, 5.0, 5.77, 5.77+4, 1.71+5, 1.32+4, , 0.0, 0.125, 0.0, 0.0, 0.275, 0.0\n" + kTail);
  Deck deck = read_deck((d / "f.deck").string(), diag);
  EXPECT_FALSE(diag.has_errors());
  ASSERT_NE(deck.first("BLSTA"), nullptr);
  EXPECT_DOUBLE_EQ(deck.first("BLSTA")->real("CHORD"), 0.275);
}

// The echoed source line of a diagnostic: cut to 160 columns around the caret, control
// and non-ASCII bytes escaped, the caret still under the field.
TEST(Diagnostics, EchoedLineIsCutAndEscaped) {
  std::string line = std::string(3000, 'x') + "\x01\xff" + "BAD" + std::string(3000, 'y');
  Diagnostic dg;
  dg.where.file = std::make_shared<const std::string>("f.deck");
  dg.where.line = 1;
  dg.where.column = 3003;  // the 'B' of BAD
  dg.where.text = std::make_shared<const std::string>(line);
  dg.width = 3;
  dg.message = "a message with a \x02 byte";
  const std::string text = format_diagnostic(dg);
  std::istringstream in(text);
  std::string head, echo, caret;
  std::getline(in, head);
  std::getline(in, echo);
  std::getline(in, caret);
  EXPECT_NE(head.find("\\x02"), std::string::npos);
  EXPECT_LE(echo.size(), 4u + 160u + 6u);
  EXPECT_NE(echo.find("\\x01\\xffBAD"), std::string::npos);
  EXPECT_EQ(echo.find('\x01'), std::string::npos);
  EXPECT_EQ(caret.find('^'), echo.find("BAD"));
  EXPECT_EQ(caret.substr(caret.find('^')), "^~~");
}

}  // namespace imra::deck
