// The choice tables against the card registry, and every field a builder reads
// by name against the fields its card declares (issue: a typo in c->real("RADIUS")
// must fail a test, not a run with exit 70).
#include "deck/choice_tables.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "deck/card_registry.hpp"

namespace imra::deck {
namespace {

// Every table lists exactly the registry's choices of its field, in any order,
// and every registry choice field that a table covers is covered once.
TEST(ChoiceTables, MatchTheRegistry) {
  std::map<std::pair<std::string, std::string>, int> seen;
  for (const ChoiceTableTexts& t : all_choice_tables()) {
    const CardSpec* card = find_card(t.card);
    ASSERT_NE(card, nullptr) << t.card;
    const FieldSpec* f = card->field(t.field);
    ASSERT_NE(f, nullptr) << t.card << " " << t.field;
    ASSERT_EQ(f->type, FieldType::Choice) << t.card << " " << t.field;
    std::vector<std::string> table(t.texts.begin(), t.texts.end()), reg = f->choices;
    std::sort(table.begin(), table.end());
    std::sort(reg.begin(), reg.end());
    EXPECT_EQ(table, reg) << "choice table of " << t.card << " " << t.field << " and the registry differ";
    const int count = ++seen[std::make_pair(std::string(t.card), std::string(t.field))];
    EXPECT_EQ(count, 1) << t.card << " " << t.field << " has two tables";
  }
}

// A text outside the table is a bug in the tables, reported by name.
TEST(ChoiceTables, MissingEntryNamesTheTable) {
  const ChoiceTable<int> t{"STRUCT", "PATH", {{"EXPLICIT", 1}}};
  Card c;
  c.spec = find_card("STRUCT");
  c.values.resize(c.spec->fields.size());
  c.values[static_cast<size_t>(c.spec->field_index("PATH"))].text = "IMPLICIT";
  try {
    choose(c, t);
    FAIL();
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("STRUCT PATH has no entry for 'IMPLICIT'"), std::string::npos) << e.what();
  }
}

// Every field the builders read by name is declared on the card it is read from.
// The card of a variable is its latest binding above the access:
//   const Card* X = deck.first("CARD")   for (const Card* X : deck.all("CARD"))
//   auto L = deck.all("CARD") ... for (const Card* X : L)
//   const Card& X = *L[i]
// and the accesses are X->real/text/integer/has/describe("F") (or X.), (*X)["F"], X["F"], nd(*X, "F"),
// and the literal lists of `for (const char* f : {"F", ...})` read through (*X)[f], and
// the helper lambdas `auto L = [&](..., const char* P, ...) { ... (*X)[P] ... };` whose
// calls L(..., "F", ...) read field F of X (the first word literal of the call).
TEST(CardFieldNames, EveryBuilderReadsDeclaredFields) {
  const std::filesystem::path dir = std::filesystem::path(IMRA_SOURCE_DIR) / "src" / "deck";
  const std::regex bind_first(R"re(const Card\* (\w+) = deck\.first\("(\w+)"\))re");
  const std::regex bind_all(R"re(for \(const Card\* (\w+) : deck\.all\("(\w+)"\)\))re");
  const std::regex bind_list(R"re(auto (\w+) = deck\.all\("(\w+)"\))re");
  const std::regex bind_alias(R"re(for \(const Card\* (\w+) : (\w+)\))re");
  const std::regex bind_ref(R"re(const Card& (\w+) = \*(\w+)\[)re");
  const std::regex access(
      R"re((\w+)(?:->|\.)(?:real|text|integer|has|describe)\("(\w+)"\)|\(\*(\w+)\)\["(\w+)"\]|nd\(\*(\w+), "(\w+)"\)|\b(\w+)\["(\w+)"\])re");
  const std::regex field_list(R"re(for \(const char\* f : \{([^}]*)\}\))re");
  const std::regex list_use(R"re(\(\*(\w+)\)\[f\])re");
  const std::regex literal(R"re("(\w+)")re");
  const std::regex lambda_def(R"re(auto (\w+) = \[&\]\([^)]*const char\* (\w+)[^)]*\))re");
  int checked = 0, files = 0, lambda_reads = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find("builder.cpp") == std::string::npos) continue;
    ++files;
    std::ifstream in(e.path());
    std::map<std::string, std::string> card_of, list_card, lambda_card;
    std::map<std::string, std::string> lambda_param;  // a lambda being read: name -> its field parameter
    std::string line, pending_list, open_lambda;
    int line_no = 0;
    while (std::getline(in, line)) {
      ++line_no;
      std::smatch m;
      for (auto it = std::sregex_iterator(line.begin(), line.end(), bind_first); it != std::sregex_iterator(); ++it)
        card_of[(*it)[1]] = (*it)[2];
      if (std::regex_search(line, m, bind_all)) card_of[m[1]] = m[2];
      if (std::regex_search(line, m, bind_list)) list_card[m[1]] = m[2];
      if (std::regex_search(line, m, bind_alias) && list_card.count(m[2])) card_of[m[1]] = list_card[m[2]];
      for (auto it = std::sregex_iterator(line.begin(), line.end(), bind_ref); it != std::sregex_iterator(); ++it)
        if (list_card.count((*it)[2])) card_of[(*it)[1]] = list_card[(*it)[2]];
      auto check = [&](const std::string& var, const std::string& field) {
        if (!card_of.count(var)) return;  // not a card variable
        const CardSpec* card = find_card(card_of[var]);
        ASSERT_NE(card, nullptr) << name << ":" << line_no << ": card " << card_of[var] << " is not declared";
        EXPECT_NE(card->field(field), nullptr)
            << name << ":" << line_no << ": field " << field << " is not declared on card " << card->name;
        ++checked;
      };
      for (auto it = std::sregex_iterator(line.begin(), line.end(), access); it != std::sregex_iterator(); ++it) {
        const std::smatch& a = *it;
        if (a[1].matched) check(a[1], a[2]);
        else if (a[3].matched) check(a[3], a[4]);
        else if (a[5].matched) check(a[5], a[6]);
        else check(a[7], a[8]);
      }
      // A field-reading lambda: the card variable it indexes with its const char* parameter.
      if (std::regex_search(line, m, lambda_def)) {
        open_lambda = m[1];
        lambda_param[open_lambda] = m[2];
      }
      if (!open_lambda.empty()) {
        const std::regex use(R"re((?:\(\*(\w+)\)|\b(\w+))\[)re" + lambda_param[open_lambda] + R"re(\])re");
        if (std::regex_search(line, m, use)) {
          const std::string var = m[1].matched ? m[1].str() : m[2].str();
          if (card_of.count(var)) lambda_card[open_lambda] = card_of[var];
        }
        if (line.find("};") != std::string::npos) open_lambda.clear();
      } else {
        for (const auto& [fn, card] : lambda_card) {
          const size_t call = line.find(fn + "(");
          if (call == std::string::npos || (call > 0 && (std::isalnum(static_cast<unsigned char>(line[call - 1])) ||
                                                          line[call - 1] == '_')))
            continue;
          const std::string args = line.substr(call + fn.size());
          if (std::regex_search(args, m, literal)) {
            const std::string var = "lambda:" + fn;
            card_of[var] = card;
            check(var, m[1]);
            ++lambda_reads;
          }
        }
      }
      if (std::regex_search(line, m, field_list)) pending_list = m[1];
      if (!pending_list.empty() && std::regex_search(line, m, list_use)) {
        for (auto it = std::sregex_iterator(pending_list.begin(), pending_list.end(), literal);
             it != std::sregex_iterator(); ++it)
          check(m[1], (*it)[1]);
        pending_list.clear();
      }
    }
  }
  EXPECT_GE(files, 4);
  EXPECT_GE(lambda_reads, 5) << "the scan no longer sees the field reads of structure_builder.cpp's only(...)";
  EXPECT_GT(checked, 100) << "the scan found too few field reads: the patterns no longer match the builders";
}

}  // namespace
}  // namespace imra::deck
