// Parser for the label markup: UTF-8 decoding, command table, scripts, math italics.
#include "plot/markup.hpp"

#include <cstdint>
#include <string_view>

namespace imra::plot {
namespace {

struct Symbol {
  std::string_view name;
  char32_t cp;
  bool italic;
};

// Named symbols. Lower-case Greek is italic as in TeX math, upper case upright.
constexpr Symbol kSymbols[] = {
    {"alpha", U'\u03B1', true},   {"beta", U'\u03B2', true},    {"gamma", U'\u03B3', true},
    {"delta", U'\u03B4', true},   {"epsilon", U'\u03B5', true}, {"varepsilon", U'\u03B5', true},
    {"zeta", U'\u03B6', true},    {"eta", U'\u03B7', true},     {"theta", U'\u03B8', true},
    {"iota", U'\u03B9', true},    {"kappa", U'\u03BA', true},   {"lambda", U'\u03BB', true},
    {"mu", U'\u03BC', true},      {"nu", U'\u03BD', true},      {"xi", U'\u03BE', true},
    {"pi", U'\u03C0', true},      {"rho", U'\u03C1', true},     {"sigma", U'\u03C3', true},
    {"tau", U'\u03C4', true},     {"upsilon", U'\u03C5', true}, {"phi", U'\u03C6', true},
    {"chi", U'\u03C7', true},     {"psi", U'\u03C8', true},     {"omega", U'\u03C9', true},
    {"Gamma", U'\u0393', false},  {"Delta", U'\u0394', false},  {"Theta", U'\u0398', false},
    {"Lambda", U'\u039B', false}, {"Xi", U'\u039E', false},     {"Pi", U'\u03A0', false},
    {"Sigma", U'\u03A3', false},  {"Upsilon", U'\u03A5', false}, {"Phi", U'\u03A6', false},
    {"Psi", U'\u03A8', false},    {"Omega", U'\u03A9', false},
    {"deg", U'\u00B0', false},    {"circ", U'\u00B0', false},   {"times", U'\u00D7', false},
    {"cdot", U'\u00B7', false},   {"pm", U'\u00B1', false},     {"approx", U'\u2248', false},
    {"leq", U'\u2264', false},    {"geq", U'\u2265', false},    {"infty", U'\u221E', false},
    {"partial", U'\u2202', true}, {"prime", U'\u2032', false},  {"minus", U'\u2212', false},
};

bool is_ascii_letter(char32_t c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

// Decodes UTF-8; invalid bytes become U+FFFD.
std::u32string decode_utf8(const std::string& s) {
  std::u32string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    int extra = 0;
    char32_t cp = 0;
    if (b < 0x80) { cp = b; }
    else if ((b >> 5) == 0x6) { cp = b & 0x1F; extra = 1; }
    else if ((b >> 4) == 0xE) { cp = b & 0x0F; extra = 2; }
    else if ((b >> 3) == 0x1E) { cp = b & 0x07; extra = 3; }
    else { out.push_back(U'\uFFFD'); ++i; continue; }
    if (i + extra >= s.size()) {  // truncated sequence at the end
      out.push_back(U'\uFFFD');
      break;
    }
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const auto c = static_cast<unsigned char>(s[i + k]);
      if ((c >> 6) != 0x2) { ok = false; break; }
      cp = (cp << 6) | (c & 0x3F);
    }
    if (!ok) { out.push_back(U'\uFFFD'); ++i; continue; }
    out.push_back(cp);
    i += 1 + extra;
  }
  return out;
}

class Parser {
 public:
  explicit Parser(std::u32string text) : s_(std::move(text)) {}

  std::vector<MarkupItem> run() {
    std::vector<MarkupItem> out;
    parse_until(out, false);
    return out;
  }

 private:
  std::u32string s_;
  std::size_t i_ = 0;
  bool math_ = false;

  // Parses items into `out` until end of text, or a closing brace when `in_group`.
  void parse_until(std::vector<MarkupItem>& out, bool in_group) {
    while (i_ < s_.size()) {
      const char32_t c = s_[i_];
      if (c == U'}' && in_group) { ++i_; return; }
      if (c == U'_' || c == U'^') {
        ++i_;
        std::vector<MarkupItem> arg;
        if (!parse_argument(arg)) { out.push_back(glyph(c)); continue; }
        attach_script(out, c == U'_', std::move(arg));
        continue;
      }
      parse_atom(out);
    }
  }

  // One atom: group, command, math toggle or plain character.
  void parse_atom(std::vector<MarkupItem>& out) {
    const char32_t c = s_[i_];
    if (c == U'{') {
      ++i_;
      parse_until(out, true);
    } else if (c == U'$') {
      ++i_;
      math_ = !math_;
    } else if (c == U'\\') {
      ++i_;
      parse_command(out);
    } else {
      ++i_;
      out.push_back(glyph(c));
    }
  }

  // Script argument: a {group} or a single atom. False when nothing follows.
  bool parse_argument(std::vector<MarkupItem>& arg) {
    while (i_ < s_.size() && s_[i_] == U'$') { math_ = !math_; ++i_; }
    if (i_ >= s_.size() || s_[i_] == U'}') return false;
    parse_atom(arg);
    return true;
  }

  void parse_command(std::vector<MarkupItem>& out) {
    if (i_ >= s_.size()) { out.push_back(glyph(U'\\')); return; }
    const char32_t c = s_[i_];
    if (!is_ascii_letter(c)) {
      ++i_;
      if (c == U',') { out.push_back(glyph(U'\u2009')); return; }
      out.push_back(glyph(c));  // \\ \_ \^ \{ \} \$ and anything else: literal
      return;
    }
    std::string name;
    while (i_ < s_.size() && is_ascii_letter(s_[i_])) name.push_back(static_cast<char>(s_[i_++]));
    for (const auto& sym : kSymbols) {
      if (sym.name == name) {
        MarkupItem item;
        item.cp = sym.cp;
        item.italic = sym.italic;
        out.push_back(item);
        return;
      }
    }
    out.push_back(glyph(U'\\'));
    for (char ch : name) out.push_back(glyph(static_cast<char32_t>(ch)));
  }

  void attach_script(std::vector<MarkupItem>& out, bool is_sub, std::vector<MarkupItem> arg) {
    if (!out.empty() && out.back().is_script) {
      auto& slot = is_sub ? out.back().sub : out.back().sup;
      if (slot.empty()) { slot = std::move(arg); return; }
    }
    MarkupItem item;
    item.is_script = true;
    (is_sub ? item.sub : item.sup) = std::move(arg);
    out.push_back(std::move(item));
  }

  MarkupItem glyph(char32_t c) const {
    MarkupItem item;
    item.cp = c;
    item.italic = math_ && is_ascii_letter(c);
    return item;
  }
};

void flatten(const std::vector<MarkupItem>& items, std::u32string& out) {
  for (const auto& it : items) {
    if (it.is_script) {
      flatten(it.sub, out);
      flatten(it.sup, out);
    } else {
      out.push_back(it.cp);
    }
  }
}

}  // namespace

std::vector<MarkupItem> parse_markup(const std::string& text) { return Parser(decode_utf8(text)).run(); }

std::u32string markup_plain_text(const std::vector<MarkupItem>& items) {
  std::u32string out;
  flatten(items, out);
  return out;
}

}  // namespace imra::plot
