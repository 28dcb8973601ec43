// Tiny TeX-like text markup used by every string in a Figure.
//
//   \alpha ... \omega, \Gamma ... \Omega   Greek letters (lower case italic, upper upright)
//   \deg \circ \times \cdot \pm \approx \leq \geq \infty \partial \prime \,   symbols
//   _x  _{...}   subscript        ^x  ^{...}   superscript (one after the other stack)
//   $...$        math: Latin letters inside become italic
//   \\ \_ \^ \{ \} \$                literal characters
// Text is UTF-8. A space after a command is kept ("\psi (deg)" reads "psi (deg)").
// Unknown commands are shown literally.
#pragma once

#include <string>
#include <vector>

namespace imra::plot {

// One parsed element: a glyph, or a script attachment holding sub/superscript runs.
struct MarkupItem {
  char32_t cp = 0;       // glyph code point (when !is_script)
  bool italic = false;   // use the oblique face
  bool is_script = false;
  std::vector<MarkupItem> sub, sup;  // script runs (when is_script)
};

std::vector<MarkupItem> parse_markup(const std::string& text);

// Code points of a run with scripts flattened in reading order (for tests, fallbacks).
std::u32string markup_plain_text(const std::vector<MarkupItem>& items);

}  // namespace imra::plot
