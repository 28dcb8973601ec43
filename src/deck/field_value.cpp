#include "deck/field_value.hpp"

#include <cctype>
#include <charconv>
#include <stdexcept>
#include <cmath>
#include <string>

namespace imra::deck {

namespace {
bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool looks_numeric(std::string_view t) {
  for (char c : t)
    if (!(digit(c) || c == '+' || c == '-' || c == '.' || c == 'E' || c == 'e' || c == 'D' || c == 'd'))
      return false;
  return true;
}
}  // namespace

ParsedNumber parse_integer_field(std::string_view t) {
  ParsedNumber r;
  size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  size_t digits = 0;
  while (i < t.size() && digit(t[i])) ++i, ++digits;
  if (digits > 0 && i == t.size()) {
    long long v = 0;
    std::string s(t);
    auto res = std::from_chars(s.data() + (s[0] == '+' ? 1 : 0), s.data() + s.size(), v);
    if (res.ec != std::errc()) {
      r.problem = "integer out of range";
      return r;
    }
    r.ok = true;
    r.value = static_cast<double>(v);
    return r;
  }
  if (looks_numeric(t) && t.find('.') != std::string_view::npos)
    r.problem = "expected an integer, got '" + std::string(t) + "' (an integer field takes no decimal point)";
  else
    r.problem = "expected an integer, got '" + std::string(t) + "'";
  return r;
}

ParsedNumber parse_real_field(std::string_view t) {
  ParsedNumber r;
  // mantissa: [sign] digits* '.' digits*  (at least one digit)
  size_t i = 0;
  std::string norm;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) norm += t[i++];
  size_t int_digits = 0, frac_digits = 0;
  while (i < t.size() && digit(t[i])) norm += t[i++], ++int_digits;
  bool point = false;
  if (i < t.size() && t[i] == '.') {
    point = true;
    norm += t[i++];
    while (i < t.size() && digit(t[i])) norm += t[i++], ++frac_digits;
  }
  if (int_digits + frac_digits == 0) {
    r.problem = "expected a real number, got '" + std::string(t) + "'";
    return r;
  }
  // exponent
  if (i < t.size()) {
    char c = t[i];
    size_t j = i;
    if (c == 'E' || c == 'e' || c == 'D' || c == 'd') ++j;
    std::string ex = "e";
    if (j < t.size() && (t[j] == '+' || t[j] == '-')) ex += t[j++];
    else if (j == i) {
      r.problem = "expected a real number, got '" + std::string(t) + "'";
      return r;
    }
    size_t ed = 0;
    while (j < t.size() && digit(t[j])) ex += t[j++], ++ed;
    if (ed == 0 || j != t.size()) {
      r.problem = "expected a real number, got '" + std::string(t) + "' (malformed exponent)";
      return r;
    }
    norm += ex;
    i = j;
  }
  if (!point) {
    r.problem = "expected a real number with a decimal point, got '" + std::string(t) + "' (write " +
                std::string(t.substr(0, t.find_first_of("eEdD+-", 1) == std::string_view::npos
                                            ? t.size()
                                            : t.find_first_of("eEdD+-", 1))) +
                ".0)";
    return r;
  }
  try {
    size_t used = 0;
    double v = std::stod(norm, &used);
    if (!std::isfinite(v)) throw std::out_of_range("inf");
    r.ok = true;
    r.value = v;
  } catch (const std::exception&) {
    r.problem = "real number '" + std::string(t) + "' is out of range";
  }
  return r;
}

}  // namespace imra::deck
