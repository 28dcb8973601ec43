#include "deck/deck_reader.hpp"
#include "deck/letter_case.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "deck/card_registry.hpp"
#include "deck/content_hash.hpp"
#include "deck/regular_file.hpp"

namespace imra::deck {

namespace {

namespace fs = std::filesystem;


std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(' ');
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(' ') - b + 1);
}

// The first word of a line (up to blank, comma or '$'), upper case.
std::string first_word(const std::string& s) {
  size_t b = s.find_first_not_of(' ');
  if (b == std::string::npos) return {};
  size_t e = s.find_first_of(" ,$'\t", b);
  return upper(s.substr(b, e == std::string::npos ? std::string::npos : e - b));
}

struct Reader {
  Diagnostics& diag;
  DeckText out;
  Sha256 hash;
  std::vector<std::string> stack;  // canonical paths being read (INCLUDE cycle detection)
  CardRecord* open = nullptr;      // card that continuation lines extend
  std::string open_marker;         // its field-10 marker
  int open_lines = 0;              // physical lines in the open card so far
  bool ended = false;
  std::shared_ptr<const std::string> folder;  // of the file being read (SourceLocation::folder)

  void close_card() {
    open = nullptr;
    open_marker.clear();
    open_lines = 0;
  }

  void read_file(const std::string& shown_name, const fs::path& path, int depth, const SourceLocation* from) {
    auto refuse = [&](const std::string& why) {
      if (from)
        diag.error(*from, "cannot read INCLUDE file '" + shown_name + "' (" +
                              fs::absolute(path).lexically_normal().string() + "): " + why,
                   static_cast<int>(shown_name.size()) + 2);
      else
        diag.error(shown_name, "cannot read deck file '" + shown_name + "': " + why);
    };
    // Only regular files, at most kMaxDeckFileBytes each (doc/user-guide.md, "Deck limits").
    const FileBytes f = read_regular_file(path.string(), kMaxDeckFileBytes);
    if (!f.ok) return refuse(f.why + (f.why.rfind("larger", 0) == 0 ? " for one deck file" : ""));
    const std::string& bytes = f.bytes;
    read_bytes(shown_name, path, bytes, depth, from);
  }

  void read_bytes(const std::string& shown_name, const fs::path& path, const std::string& bytes, int depth,
                  const SourceLocation* from) {
    const std::shared_ptr<const std::string> parent_folder = folder;
    std::error_code ec;
    fs::path canon = fs::weakly_canonical(path, ec);
    std::string key = ec ? path.string() : canon.string();
    if (std::find(stack.begin(), stack.end(), key) != stack.end()) {
      diag.error(*from, "INCLUDE cycle: '" + shown_name + "' is already being read", 1);
      return;
    }
    if (depth > kMaxIncludeDepth) {
      diag.error(*from, "INCLUDE nested deeper than " + std::to_string(kMaxIncludeDepth) + " levels", 1);
      return;
    }
    hash.update(bytes);
    out.files_read.push_back(path.string());
    stack.push_back(key);
    auto file = std::make_shared<const std::string>(shown_name);
    folder = std::make_shared<const std::string>(fs::absolute(path).parent_path().lexically_normal().string());

    bool crlf_warned = false;
    int line_no = 0;
    size_t pos = 0;
    while (pos < bytes.size() && !ended) {
      size_t nl = bytes.find('\n', pos);
      std::string line = bytes.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
      pos = nl == std::string::npos ? bytes.size() : nl + 1;
      ++line_no;
      if (!line.empty() && line.back() == '\r') {
        line.pop_back();
        if (!crlf_warned) {
          SourceLocation w;
          w.file = file;
          w.line = line_no;
          diag.warning(w, "CRLF (DOS) line ends: accepted, the carriage returns are ignored");
          crlf_warned = true;
        }
      }
      if (line.size() > kMaxLineLength) {
        SourceLocation w;
        w.file = file;
        w.line = line_no;
        w.text = std::make_shared<const std::string>(line);
        w.column = static_cast<int>(kMaxLineLength) + 1;
        diag.error(w, "line of " + std::to_string(line.size()) + " characters: a deck line may have at most " +
                          std::to_string(kMaxLineLength) + " (free-field cards continue on further lines)");
        out.echo.push_back({shown_name, line_no, depth, line.substr(0, kMaxLineLength)});
        continue;
      }
      auto text = std::make_shared<const std::string>(line);
      out.echo.push_back({shown_name, line_no, depth, line});
      process_line(file, line_no, text, path, depth);
    }
    stack.pop_back();
    folder = parent_folder;
  }

  void process_line(const std::shared_ptr<const std::string>& file, int line_no,
                    const std::shared_ptr<const std::string>& text, const fs::path& path, int depth) {
    const std::string& s = *text;
    const std::string word = first_word(s);
    SourceLocation loc;
    loc.file = file;
    loc.line = line_no;
    loc.text = text;
    loc.folder = folder;

    if (word == "INCLUDE") {
      close_card();
      size_t q1 = s.find('\'');
      size_t q2 = q1 == std::string::npos ? q1 : s.find('\'', q1 + 1);
      loc.column = static_cast<int>(s.find_first_not_of(' ') + 1);
      if (q1 == std::string::npos || q2 == std::string::npos || q2 == q1 + 1) {
        diag.error(loc, "INCLUDE needs a quoted file name: INCLUDE 'file'", 7);
        return;
      }
      std::string name = s.substr(q1 + 1, q2 - q1 - 1);
      loc.column = static_cast<int>(q1) + 1;
      fs::path target = fs::path(name).is_absolute() ? fs::path(name) : path.parent_path() / name;
      read_file(name, target, depth + 1, &loc);
      close_card();
      return;
    }
    if (word == "ENDDATA") {
      close_card();
      if (depth > 0) {
        loc.column = static_cast<int>(s.find_first_not_of(' ') + 1);
        diag.error(loc, "ENDDATA belongs at the end of the main deck, not in an included file", 7);
        return;
      }
      ended = true;
      return;
    }
    if (word == "TITLE") {
      close_card();
      CardRecord rec;
      rec.name = "TITLE";
      loc.column = static_cast<int>(s.find_first_not_of(' ') + 1);
      rec.where = loc;
      rec.name_width = 5;
      std::string body = s.substr(std::min(s.size(), s.find_first_not_of(' ') + 5));
      if (size_t c = body.find('$'); c != std::string::npos) body.erase(c);
      if (!body.empty() && body[0] == ',') body.erase(0, 1);
      rec.free_text = trim(body);
      out.cards.push_back(rec);
      return;
    }

    LineImage img = split_card_image(file, line_no, text, diag);
    img.name_at.folder = folder;
    for (RawField& f : img.fields) f.where.folder = folder;
    if (img.kind == LineImage::Kind::Blank) return;
    if (img.kind == LineImage::Kind::Card) {
      close_card();
      CardRecord rec;
      rec.name = img.name;
      rec.where = img.name_at;
      rec.name_width = std::max<int>(1, static_cast<int>(img.name.size()));
      rec.format = img.format;
      append(rec, img, 0);
      out.cards.push_back(std::move(rec));
      open = &out.cards.back();
      open_marker = img.next_marker;
      open_lines = 1;
      return;
    }
    // Continuation line.
    SourceLocation at = img.fields.empty() ? loc : img.fields.front().where;
    at.column = 1;
    if (!open) {
      diag.error(at, "continuation line with no card before it to continue", 8);
      return;
    }
    auto body = [](const std::string& m) { return m.size() > 1 ? m.substr(1) : std::string(); };
    if (!open_marker.empty() && !img.own_marker.empty() && body(open_marker) != body(img.own_marker)) {
      diag.error(at, "continuation marker '" + img.own_marker + "' does not match '" + open_marker + "' of card " +
                         open->name + " on line " + std::to_string(open->where.line),
                 static_cast<int>(img.own_marker.size()));
    }
    const size_t group = img.format == CardFormat::Large ? 4 : 8;
    while (open->fields.size() % group != 0) {
      RawField pad;
      pad.where = open->fields.empty() ? open->where : open->fields.back().where;
      open->fields.push_back(pad);
    }
    append(*open, img, open_lines);
    open_marker = img.next_marker;
    ++open_lines;
  }

  // Appends a line's data fields, numbering them physically; free-field lines with
  // more than eight entries flow into continuation positions ('+' markers dropped).
  void append(CardRecord& rec, const LineImage& img, int line_index) {
    // k counts the entries of the line; idx the data fields (a '+' marker in the tenth
    // position is not a data field, so only then do the two differ).
    int k = 0, idx = 0;
    for (const RawField& f0 : img.fields) {
      RawField f = f0;
      if (img.format == CardFormat::Free && k == 8 && !f.text.empty() && f.text[0] == '+') {
        ++k;
        continue;
      }
      const int per = img.format == CardFormat::Large ? 4 : 8;
      f.field_no = idx % per + 2;
      f.continuation = line_index + idx / per;
      rec.fields.push_back(f);
      ++k;
      ++idx;
    }
  }
};

}  // namespace

namespace {
DeckText finish(Reader& r, const std::string& path, Diagnostics& diag, DeckFileKind kind) {
  if (kind == DeckFileKind::Deck && !r.ended && !r.out.files_read.empty()) {
    SourceLocation at;
    at.file = std::make_shared<const std::string>(path);
    at.line = r.out.echo.empty() ? 1 : r.out.echo.back().line;
    for (auto it = r.out.echo.rbegin(); it != r.out.echo.rend(); ++it)
      if (it->depth == 0) {
        at.line = it->line;
        break;
      }
    diag.error(at, "missing ENDDATA: the main deck must end with an ENDDATA card");
  }
  r.out.sha256 = r.hash.hex_digest();
  return r.out;
}
}  // namespace

DeckText read_deck_text(const std::string& path, Diagnostics& diag, DeckFileKind kind) {
  Reader r{diag, {}, {}, {}, nullptr, {}, 0, false, {}};
  r.out.main_file = path;
  r.read_file(path, fs::path(path), 0, nullptr);
  return finish(r, path, diag, kind);
}

DeckText read_deck_string(const std::string& path, const std::string& bytes, Diagnostics& diag) {
  Reader r{diag, {}, {}, {}, nullptr, {}, 0, false, {}};
  r.out.main_file = path;
  if (bytes.size() > kMaxDeckFileBytes) {
    diag.error(path, "cannot read deck file '" + path + "': larger than the limit for one deck file");
    return finish(r, path, diag, DeckFileKind::Deck);
  }
  r.read_bytes(path, fs::path(path), bytes, 0, nullptr);
  return finish(r, path, diag, DeckFileKind::Deck);
}

}  // namespace imra::deck
