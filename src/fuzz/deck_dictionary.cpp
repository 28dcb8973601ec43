// Prints a libFuzzer dictionary for decks from the card registry: every card
// name, every choice word, and the syntax tokens of the three card forms.
#include <iostream>
#include <set>
#include <string>

#include "deck/card_registry.hpp"

int main() {
  std::set<std::string> words = {"INCLUDE '",  "ENDDATA", "'", ",", "+", "*", "$", "\n", "+A", "*A",
                                 "1.0+4", "1.0-4", "1.0E+4", "1.0D-3", "-0.0", "1e308", "1.0-300"};
  for (const auto& c : imra::deck::card_registry()) {
    words.insert(c.name);
    words.insert(c.name + "*");
    for (const auto& f : c.fields)
      for (const auto& ch : f.choices) words.insert(ch);
  }
  for (const auto& w : words) {
    std::string esc;
    for (char ch : w) {
      if (ch == '\n') esc += "\\x0A";
      else if (ch == '"' || ch == '\\') esc += std::string("\\") + ch;
      else esc += ch;
    }
    std::cout << '"' << esc << "\"\n";
  }
}
