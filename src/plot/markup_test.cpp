// Unit tests of the label markup parser.
#include "plot/markup.hpp"

#include <gtest/gtest.h>

namespace imra::plot {
namespace {

TEST(Markup, GreekCommandsBecomeGlyphs) {
  EXPECT_EQ(markup_plain_text(parse_markup("\\psi (deg)")), U"\u03C8 (deg)");
  EXPECT_EQ(markup_plain_text(parse_markup("\\mu \\Lambda \\Omega")), U"\u03BC \u039B \u03A9");
  const auto items = parse_markup("\\theta");
  ASSERT_EQ(items.size(), 1u);
  EXPECT_TRUE(items[0].italic);                      // lower-case Greek is italic
  EXPECT_FALSE(parse_markup("\\Omega")[0].italic);   // upper case upright
}

TEST(Markup, SubscriptsAndSuperscripts) {
  const auto items = parse_markup("\\theta_G");
  ASSERT_EQ(items.size(), 2u);
  ASSERT_TRUE(items[1].is_script);
  EXPECT_EQ(markup_plain_text(items[1].sub), U"G");
  EXPECT_TRUE(items[1].sup.empty());

  const auto both = parse_markup("x_{ab}^{2}");
  ASSERT_EQ(both.size(), 2u);  // one script item carries both
  EXPECT_EQ(markup_plain_text(both[1].sub), U"ab");
  EXPECT_EQ(markup_plain_text(both[1].sup), U"2");

  EXPECT_EQ(markup_plain_text(parse_markup("C_T/\\sigma")), U"CT/\u03C3");
  EXPECT_EQ(markup_plain_text(parse_markup("Re(\\eta_k)")), U"Re(\u03B7k)");
  EXPECT_EQ(markup_plain_text(parse_markup("10^{-3}")), U"10-3");
}

TEST(Markup, MathModeItalicisesLatinLetters) {
  const auto items = parse_markup("$x$ y");
  ASSERT_EQ(items.size(), 3u);
  EXPECT_TRUE(items[0].italic);
  EXPECT_FALSE(items[2].italic);
  EXPECT_FALSE(parse_markup("$2$")[0].italic);  // digits stay upright
}

TEST(Markup, EscapesUnknownCommandsAndUtf8) {
  EXPECT_EQ(markup_plain_text(parse_markup("a\\_b \\$5 \\{x\\}")), U"a_b $5 {x}");
  EXPECT_EQ(markup_plain_text(parse_markup("\\foo")), U"\\foo");
  EXPECT_EQ(markup_plain_text(parse_markup("90\xC2\xB0")), U"90\u00B0");
  EXPECT_EQ(markup_plain_text(parse_markup("trailing_")), U"trailing_");
  EXPECT_TRUE(parse_markup("").empty());
}

}  // namespace
}  // namespace imra::plot
