#include "deck/card_image.hpp"
#include "deck/letter_case.hpp"

#include <algorithm>
#include <cctype>

namespace imra::deck {

namespace {

constexpr int kColumns = 80;


// Position of the '$' that starts a comment, ignoring '$' inside quotes.
size_t comment_start(const std::string& s) {
  bool quoted = false;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\'') quoted = !quoted;
    if (s[i] == '$' && !quoted) return i;
  }
  return std::string::npos;
}

SourceLocation at(const std::shared_ptr<const std::string>& file, int line,
                  const std::shared_ptr<const std::string>& text, int column) {
  SourceLocation loc;
  loc.file = file;
  loc.line = line;
  loc.column = column;
  loc.text = text;
  return loc;
}

// A fixed field occupying columns [c0, c0+w) (0-based), trimmed, with its location.
RawField fixed_field(const std::string& s, int c0, int w, const std::shared_ptr<const std::string>& file,
                     int line, const std::shared_ptr<const std::string>& text) {
  RawField f;
  std::string raw = c0 < static_cast<int>(s.size()) ? s.substr(c0, w) : std::string();
  size_t b = raw.find_first_not_of(' ');
  if (b == std::string::npos) {
    f.where = at(file, line, text, c0 + 1);
    f.width = w;
    return f;
  }
  size_t e = raw.find_last_not_of(' ');
  f.text = raw.substr(b, e - b + 1);
  f.where = at(file, line, text, c0 + static_cast<int>(b) + 1);
  f.width = static_cast<int>(f.text.size());
  return f;
}

bool is_continuation_name(const std::string& n) { return n.empty() || n[0] == '+' || n[0] == '*'; }

}  // namespace

LineImage split_card_image(const std::shared_ptr<const std::string>& file, int line_no,
                           const std::shared_ptr<const std::string>& text, Diagnostics& diag) {
  LineImage img;
  std::string s = *text;
  if (size_t c = comment_start(s); c != std::string::npos) s.erase(c);
  if (s.find_first_not_of(" \t") == std::string::npos) return img;  // blank or comment only

  const bool free = s.find(',') != std::string::npos;
  if (size_t tab = s.find('\t'); tab != std::string::npos) {
    if (!free) {
      diag.error(at(file, line_no, text, static_cast<int>(tab) + 1),
                 "tab character in a fixed-format card: fields are counted in columns, so a tab would be "
                 "misread; expand tabs to spaces (tabs are accepted only in free-field cards)");
      return img;
    }
    std::replace(s.begin(), s.end(), '\t', ' ');
  }
  if (static_cast<int>(s.size()) > kColumns) {
    size_t past = s.find_first_not_of(' ', kColumns);
    if (past != std::string::npos) {
      diag.error(at(file, line_no, text, static_cast<int>(past) + 1),
                 "text past column 80: a card image has 80 columns (this line has " +
                     std::to_string(s.find_last_not_of(' ') + 1) + ")",
                 static_cast<int>(s.find_last_not_of(' ') - past + 1));
    }
    s.resize(kColumns);
  }

  if (free) {
    // Free field: NAME, f2, f3, ... ; a line whose first entry is blank or starts
    // with '+' or '*' continues the previous card. Entries past the eighth flow into
    // continuation positions.
    img.format = CardFormat::Free;
    size_t pos = 0;
    int index = 0;
    while (true) {
      size_t comma = s.find(',', pos);
      std::string raw = s.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
      size_t b = raw.find_first_not_of(' ');
      RawField f;
      if (b != std::string::npos) {
        size_t e = raw.find_last_not_of(' ');
        f.text = raw.substr(b, e - b + 1);
        f.where = at(file, line_no, text, static_cast<int>(pos + b) + 1);
        f.width = static_cast<int>(f.text.size());
      } else {
        f.where = at(file, line_no, text, static_cast<int>(pos) + 1);
      }
      if (index == 0) {
        std::string n = upper(f.text);
        if (is_continuation_name(n)) {
          img.kind = LineImage::Kind::Continuation;
          img.own_marker = n;
        } else {
          img.kind = LineImage::Kind::Card;
          img.name = n;
          img.name_at = f.where;
        }
      } else {
        img.fields.push_back(f);
      }
      ++index;
      if (comma == std::string::npos) break;
      pos = comma + 1;
    }
    img.rest = s.size() > 8 ? s.substr(8) : std::string();
    return img;
  }

  // Fixed format: field 1 = columns 1-8.
  RawField head = fixed_field(s, 0, 8, file, line_no, text);
  std::string n = upper(head.text);
  const bool large = !n.empty() && n.back() == '*' && n.size() > 1 && n[0] != '*';
  const bool cont = is_continuation_name(n);
  if (cont) {
    img.kind = LineImage::Kind::Continuation;
    img.own_marker = n;
    img.format = !n.empty() && n[0] == '*' ? CardFormat::Large : CardFormat::Small;
  } else {
    img.kind = LineImage::Kind::Card;
    img.format = large ? CardFormat::Large : CardFormat::Small;
    img.name = large ? n.substr(0, n.size() - 1) : n;
    img.name_at = head.where;
    img.name_at.column = head.where.column;
  }
  const int width = img.format == CardFormat::Large ? 16 : 8;
  const int count = img.format == CardFormat::Large ? 4 : 8;
  for (int k = 0; k < count; ++k) img.fields.push_back(fixed_field(s, 8 + k * width, width, file, line_no, text));
  RawField tail = fixed_field(s, 72, 8, file, line_no, text);
  img.next_marker = upper(tail.text);
  img.rest = s.size() > 8 ? s.substr(8) : std::string();
  return img;
}

}  // namespace imra::deck
