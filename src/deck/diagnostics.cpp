#include "deck/diagnostics.hpp"

#include <algorithm>
#include <memory>
#include <vector>

namespace imra::deck {

void Diagnostics::error(const SourceLocation& at, std::string message, int width, std::string hint) {
  items_.push_back({Severity::Error, at, width, std::move(message), std::move(hint)});
  ++errors_;
}

void Diagnostics::warning(const SourceLocation& at, std::string message, int width, std::string hint) {
  items_.push_back({Severity::Warning, at, width, std::move(message), std::move(hint)});
  ++warnings_;
}

void Diagnostics::error(std::string file, std::string message) {
  SourceLocation at;
  at.file = std::make_shared<const std::string>(std::move(file));
  error(at, std::move(message));
}

namespace {

// The echoed source line: bytes outside printable ASCII as \xNN (a tab as a blank),
// at most kEchoColumns shown around the caret, "..." where cut. Returns the text and
// the caret's displayed column (0-based) and underline width.
struct Echo {
  std::string text;
  size_t caret = 0, width = 1;
};

constexpr size_t kEchoColumns = 160;

Echo echo_line(const std::string& line, int column, int width) {
  const size_t c0 = column > 0 ? static_cast<size_t>(column - 1) : 0;
  const size_t c1 = c0 + static_cast<size_t>(std::max(1, width));
  // Displayed form and the displayed column of each byte.
  std::string shown;
  std::vector<size_t> at(line.size() + 1, 0);
  static const char* hex = "0123456789abcdef";
  for (size_t i = 0; i < line.size(); ++i) {
    at[i] = shown.size();
    const unsigned char ch = static_cast<unsigned char>(line[i]);
    if (ch == '\t') shown += ' ';
    else if (ch >= 0x20 && ch < 0x7f) shown += static_cast<char>(ch);
    else shown += std::string("\\x") + hex[ch >> 4] + hex[ch & 15];
  }
  at[line.size()] = shown.size();
  Echo e;
  const size_t caret = at[std::min(c0, line.size())];
  const size_t end = c0 < line.size() ? at[std::min(c1, line.size())] : caret + (c1 - c0);
  size_t from = 0;
  if (shown.size() > kEchoColumns && caret > kEchoColumns / 3) from = caret - kEchoColumns / 3;
  const size_t to = std::min(shown.size(), from + kEchoColumns);
  e.text = (from > 0 ? "..." : "") + shown.substr(from, to - from) + (to < shown.size() ? "..." : "");
  e.caret = caret - from + (from > 0 ? 3 : 0);
  e.width = std::max<size_t>(1, std::min(end, to + 1) - std::min(caret, end));
  return e;
}

// Control bytes in a message (deck text quoted in it) as \xNN; line ends kept.
std::string escape_controls(const std::string& m) {
  static const char* hex = "0123456789abcdef";
  auto plain = [](unsigned char ch) { return !((ch < 0x20 && ch != '\n') || ch == 0x7f); };
  if (std::all_of(m.begin(), m.end(), [&](char c) { return plain(static_cast<unsigned char>(c)); })) return m;
  std::string r;
  r.reserve(m.size() + 16);
  for (char c : m) {
    const unsigned char ch = static_cast<unsigned char>(c);
    if (!plain(ch)) {
      const char esc[4] = {'\\', 'x', hex[ch >> 4], hex[ch & 15]};
      r.append(esc, 4);
    } else {
      r += c;
    }
  }
  return r;
}

}  // namespace

std::string format_diagnostic(const Diagnostic& d) {
  const char* kind = d.severity == Severity::Error ? "error" : d.severity == Severity::Warning ? "warning" : "note";
  std::string out = escape_controls(d.where.str()) + ": " + kind + ": " + escape_controls(d.message) + "\n";
  if (d.where.text && d.where.line > 0) {
    const Echo e = echo_line(*d.where.text, d.where.column, d.width);
    out += "    " + e.text + "\n";
    if (d.where.column > 0) {
      out += "    " + std::string(e.caret, ' ') + "^";
      out += std::string(e.width - 1, '~') + "\n";
    }
  }
  if (!d.hint.empty()) out += escape_controls(d.where.str()) + ": note: " + escape_controls(d.hint) + "\n";
  return out;
}

void Diagnostics::print(std::ostream& os) const {
  for (const auto& d : items_) os << format_diagnostic(d);
  if (errors_ || warnings_)
    os << errors_ << (errors_ == 1 ? " error" : " errors") << ", " << warnings_
       << (warnings_ == 1 ? " warning" : " warnings") << "\n";
}

}  // namespace imra::deck
