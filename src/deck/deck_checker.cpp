#include "deck/deck_checker.hpp"
#include "deck/letter_case.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <stdexcept>

#include "deck/field_value.hpp"

namespace imra::deck {

std::string describe_field(const CardSpec& card, const FieldSpec& f, int field_no, int continuation) {
  std::string s = card.name;
  if (continuation > 0) s += " continuation " + std::to_string(continuation);
  return s + " field " + std::to_string(field_no) + " (" + f.name + ")";
}

const FieldValue& Card::operator[](std::string_view field) const {
  int i = spec->field_index(field);
  if (i < 0) throw std::logic_error("card " + spec->name + " has no field " + std::string(field));
  return values[static_cast<size_t>(i)];
}

std::string Card::describe(std::string_view field) const {
  const FieldValue& v = (*this)[field];
  int i = spec->field_index(field);
  int fno = v.field_no ? v.field_no : field_number(i);
  int cont = v.field_no ? v.continuation : continuation_number(i);
  return describe_field(*spec, *v.spec, fno, cont);
}

std::vector<const Card*> Deck::all(std::string_view name) const {
  std::vector<const Card*> out;
  for (const auto& c : cards)
    if (c.spec->name == name) out.push_back(&c);
  return out;
}

const Card* Deck::first(std::string_view name) const {
  for (const auto& c : cards)
    if (c.spec->name == name) return &c;
  return nullptr;
}

namespace {


// Parses one field's text according to its declaration; reports problems.
bool parse_value(const CardSpec& card, const FieldSpec& f, const std::string& raw, UnitSystem units,
                 FieldValue& v, Diagnostics& diag, bool from_default) {
  const std::string where_name = describe_field(card, f, v.field_no, v.continuation);
  // `msg` continues the field's name: ": expected ..." or " = -0.3 m violates ...".
  auto fail = [&](const std::string& msg, std::string hint = {}) {
    if (from_default) throw std::logic_error("registry default of " + where_name + " is invalid" + msg);
    diag.error(v.where, where_name + msg, v.width, std::move(hint));
    return false;
  };
  switch (f.type) {
    case FieldType::Integer: {
      ParsedNumber p = parse_integer_field(raw);
      if (!p.ok) return fail(": " + p.problem);
      v.number = p.value;
      v.text = raw;
      break;
    }
    case FieldType::Real: {
      ParsedNumber p = parse_real_field(raw);
      if (!p.ok) return fail(": " + p.problem);
      v.number = p.value;
      v.text = raw;
      break;
    }
    case FieldType::Choice: {
      std::string u = upper(raw);
      if (std::find(f.choices.begin(), f.choices.end(), u) == f.choices.end()) {
        std::string list;
        for (const auto& c : f.choices) list += (list.empty() ? "" : ", ") + c;
        return fail(": '" + raw + "' is not one of " + list);
      }
      v.text = u;
      return true;
    }
    case FieldType::Text:
      v.text = raw;
      return true;
  }
  if (!f.range.empty() && !f.range.contains(v.number)) {
    std::string unit = unit_label(units, f.dim);
    return fail(" = " + raw + (unit == "-" ? "" : " " + unit) + " violates " + f.range.describe(f.name),
                f.range_note);
  }
  v.number *= to_si_factor(units, f.dim);
  if (!std::isfinite(v.number))
    return fail(" = " + raw + " " + unit_label(units, f.dim) + " overflows when converted to SI units");
  return true;
}

}  // namespace

namespace {
Deck check_cards(const DeckText& text, Diagnostics& diag, CardContext context, bool required_cards) {
  Deck deck;
  deck.main_file = text.main_file;
  deck.sha256 = text.sha256;
  deck.echo = text.echo;
  deck.files_read = text.files_read;

  // The unit system first: every other field is converted with it.
  for (const auto& rec : text.cards) {
    if (rec.name != "UNITS") continue;
    if (!rec.fields.empty()) {
      if (auto u = parse_unit_system(upper(rec.fields[0].text))) deck.units = *u;
    }
    break;
  }

  std::map<std::string, const CardRecord*> seen_once;
  for (const auto& rec : text.cards) {
    const CardSpec* spec = find_card(rec.name);
    if (!spec || spec->kind == CardKind::Directive) {
      auto s = suggest_cards(rec.name);
      std::string hint = s.empty() ? std::string() : "did you mean " + s.front() + "?";
      diag.error(rec.where, "unknown card '" + rec.name + "'", rec.name_width, hint);
      continue;
    }
    if (!spec->allowed_in(context)) {
      diag.error(rec.where,
                 "card " + spec->name + " belongs in " +
                     (spec->context == CardContext::Deck ? "an analysis deck" : "a figure specification (plots/*.spec)") +
                     ", not here",
                 rec.name_width);
      continue;
    }
    if (!spec->repeatable) {
      auto [it, fresh] = seen_once.emplace(spec->name, &rec);
      if (!fresh) {
        diag.error(rec.where, "duplicate " + spec->name + " card: only one is allowed (the first is at " +
                                  it->second->where.str() + ")",
                   rec.name_width);
        continue;
      }
    }
    Card card;
    card.spec = spec;
    card.where = rec.where;
    card.free_text = rec.free_text;
    card.values.resize(spec->fields.size());
    if (spec->kind == CardKind::FreeText) {
      card.values[0].spec = &spec->fields[0];
      card.values[0].text = rec.free_text;
      card.values[0].given = !rec.free_text.empty();
      card.values[0].where = rec.where;
      deck.cards.push_back(std::move(card));
      continue;
    }
    // Fields past the declared ones must be blank.
    for (size_t i = spec->fields.size(); i < rec.fields.size(); ++i) {
      const RawField& f = rec.fields[i];
      if (f.text.empty()) continue;
      diag.error(f.where,
                 spec->name + (f.continuation ? " continuation " + std::to_string(f.continuation) : std::string()) +
                     " field " + std::to_string(f.field_no) + ": unexpected value '" + f.text + "' (" + spec->name +
                     " has " + std::to_string(spec->fields.size()) + " data fields)",
                 f.width);
    }
    bool ok = true;
    for (size_t i = 0; i < spec->fields.size(); ++i) {
      const FieldSpec& fs = spec->fields[i];
      FieldValue& v = card.values[i];
      v.spec = &fs;
      v.field_no = field_number(static_cast<int>(i));
      v.continuation = continuation_number(static_cast<int>(i));
      v.where = rec.where;
      const RawField* raw = i < rec.fields.size() ? &rec.fields[i] : nullptr;
      if (raw) {
        v.where = raw->where;
        v.width = raw->width;
        v.field_no = raw->field_no;
        v.continuation = raw->continuation;
      } else {
        v.where.column = 0;  // the field is not on any line
      }
      if (raw && !raw->text.empty()) {
        v.given = parse_value(*spec, fs, raw->text, deck.units, v, diag, false);
        ok = ok && v.given;
      } else if (fs.default_text) {
        v.defaulted = parse_value(*spec, fs, *fs.default_text, deck.units, v, diag, true);
      } else if (fs.required) {
        diag.error(v.where, describe_field(*spec, fs, v.field_no, v.continuation) + " is required but " +
                                (raw ? "blank" : "missing"),
                   raw ? raw->width : 1);
        ok = false;
      }
    }
    (void)ok;
    deck.cards.push_back(std::move(card));
  }

  // Required cards and minimum counts.
  for (const auto& spec : card_registry()) {
    if (!required_cards) break;
    if (spec.min_count == 0 || spec.kind == CardKind::Directive || !spec.allowed_in(context)) continue;
    int n = 0;
    for (const auto& rec : text.cards)
      if (rec.name == spec.name) ++n;
    if (n < spec.min_count) {
      std::string msg = spec.min_count == 1 ? "missing required card " + spec.name + " (" + spec.summary + ")"
                                            : "deck has " + std::to_string(n) + " " + spec.name + " card" +
                                                  (n == 1 ? "" : "s") + "; at least " +
                                                  std::to_string(spec.min_count) + " are required";
      diag.error(text.main_file, msg);
    }
  }
  return deck;
}

}  // namespace

Deck check_deck(const DeckText& text, Diagnostics& diag, CardContext context) {
  return check_cards(text, diag, context, true);
}

Deck check_data_file(const DeckText& text, Diagnostics& diag, std::string_view card) {
  DeckText only = text;
  only.cards.clear();
  for (const auto& rec : text.cards) {
    if (rec.name == card) {
      only.cards.push_back(rec);
      continue;
    }
    diag.error(rec.where,
               "card '" + rec.name + "' in a " + std::string(card) + " data file: it may hold only " +
                   std::string(card) + " cards (and comments)",
               rec.name_width);
  }
  return check_cards(only, diag, CardContext::Deck, false);
}

Deck read_deck(const std::string& path, Diagnostics& diag, CardContext context) {
  DeckText t = read_deck_text(path, diag);
  return check_deck(t, diag, context);
}

}  // namespace imra::deck
