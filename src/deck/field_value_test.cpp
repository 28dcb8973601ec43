#include "deck/field_value.hpp"

#include <gtest/gtest.h>

namespace imra::deck {

TEST(FieldValue, RealForms) {
  struct Case { const char* text; double value; };
  for (Case c : {Case{"1.5", 1.5}, Case{"2.", 2.0}, Case{".5", 0.5}, Case{"-0.30", -0.30}, Case{"1.5E-3", 1.5e-3},
                 Case{"1.5e+3", 1.5e3}, Case{"1.5D2", 150.0}, Case{"1.5-3", 1.5e-3}, Case{"5.77+4", 5.77e4},
                 Case{"+3.25", 3.25}}) {
    ParsedNumber p = parse_real_field(c.text);
    ASSERT_TRUE(p.ok) << c.text << ": " << p.problem;
    EXPECT_DOUBLE_EQ(p.value, c.value) << c.text;
  }
}

TEST(FieldValue, RealNeedsDecimalPoint) {
  ParsedNumber p = parse_real_field("5");
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.problem.find("decimal point"), std::string::npos);
  EXPECT_NE(p.problem.find("write 5.0"), std::string::npos);
  EXPECT_FALSE(parse_real_field("1E3").ok);
  EXPECT_FALSE(parse_real_field("abc").ok);
  EXPECT_FALSE(parse_real_field("1.5E").ok);
  EXPECT_FALSE(parse_real_field("1.5x").ok);
  EXPECT_FALSE(parse_real_field("1.0E999").ok);
}

TEST(FieldValue, Integers) {
  EXPECT_EQ(parse_integer_field("10").value, 10);
  EXPECT_EQ(parse_integer_field("+3").value, 3);
  EXPECT_EQ(parse_integer_field("-2").value, -2);
  ParsedNumber p = parse_integer_field("10.0");
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.problem.find("no decimal point"), std::string::npos);
  EXPECT_FALSE(parse_integer_field("1e3").ok);
  EXPECT_FALSE(parse_integer_field("").ok);
}

}  // namespace imra::deck
