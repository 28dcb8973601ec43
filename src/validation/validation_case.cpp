#include "validation/validation_case.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace imra::validation {

Tolerance parse_tolerance(const std::string& text) {
  Tolerance t;
  t.text = text;
  std::string s = text;
  if (!s.empty() && s.back() == '%') {
    t.relative = true;
    s.pop_back();
  }
  size_t used = 0;
  t.value = std::stod(s, &used);
  if (used != s.size() || !(t.value > 0)) throw std::invalid_argument("bad tolerance");
  if (t.relative) t.value /= 100.0;
  return t;
}

ValidationCase read_validation_case(const std::string& dir) {
  ValidationCase c;
  c.dir = dir;
  c.name = std::filesystem::path(dir).filename().string();
  const std::string path = dir + "/case.txt";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    auto fail = [&](const std::string& why) { throw std::runtime_error(path + ":" + std::to_string(n) + ": " + why); };
    if (auto h = line.find('#'); h != std::string::npos) line.erase(h);
    std::istringstream ss(line);
    std::string key;
    if (!(ss >> key)) continue;
    if (key == "title" || key == "labels" || key == "deck") {
      std::string rest;
      std::getline(ss, rest);
      rest.erase(0, rest.find_first_not_of(" \t"));
      (key == "title" ? c.title : key == "labels" ? c.labels : c.deck) = rest;
      continue;
    }
    Check k;
    k.line = n;
    std::string ref, tol;
    try {
      if (key == "check" || key == "rate") {
        k.kind = key == "check" ? Check::Kind::Reference : Check::Kind::Rate;
        if (!(ss >> k.quantity >> ref)) fail("expected: " + key + " <quantity> <table>:<id> ...");
        auto colon = ref.find(':');
        if (colon == std::string::npos) fail("reference '" + ref + "' is not <table>:<id>");
        k.table = ref.substr(0, colon);
        k.id = ref.substr(colon + 1);
        if (key == "rate") {
          std::string list;
          if (!(ss >> list >> k.expected_rate)) fail("expected: rate <quantity> <table>:<id> <n1,n2,..> <rate> <tol>");
          std::stringstream ls(list);
          std::string item;
          while (std::getline(ls, item, ',')) k.meshes.push_back(std::stoi(item));
          if (k.meshes.size() < 2) fail("a rate check needs at least two meshes");
        }
      } else if (key == "same") {
        k.kind = Check::Kind::Same;
        if (!(ss >> k.quantity >> k.other_deck)) fail("expected: same <quantity> <deck> <tolerance>");
      } else if (key == "relchange" || key == "claim") {
        const bool rel = key == "relchange";
        k.kind = rel ? Check::Kind::RelChange : Check::Kind::Claim;
        if (!(ss >> ref)) fail("expected: " + key + " <table>:<id> ...");
        auto colon = ref.find(':');
        if (colon == std::string::npos) fail("reference '" + ref + "' is not <table>:<id>");
        k.table = ref.substr(0, colon);
        k.id = ref.substr(colon + 1);
        if (!rel && !(ss >> k.quantifier)) fail("expected: claim <table>:<id> <ALL|MOST|ANY> ...");
        if (!rel && k.quantifier != "ALL" && k.quantifier != "MOST" && k.quantifier != "ANY")
          fail("quantifier '" + k.quantifier + "' is not ALL, MOST or ANY");
        if (!(ss >> tol)) fail("missing tolerance");
        k.tolerance = parse_tolerance(tol);
        if (rel && !(ss >> k.direction && (k.direction == "decrease" || k.direction == "increase")))
          fail("expected: relchange <table>:<id> <tolerance> <decrease|increase> expect ...");
        std::string word;
        if (!(ss >> word >> k.expect) || word != "expect") fail("expected: ... expect <verdict> <quantities>");
        if (rel ? (k.expect != "AGREE" && k.expect != "DISAGREE") : (k.expect != "HOLDS" && k.expect != "FAILS"))
          fail("expected verdict '" + k.expect + "' is not " + (rel ? "AGREE or DISAGREE" : "HOLDS or FAILS"));
        if (!(ss >> k.quantity)) fail("missing quantity");
        ss >> k.other_quantity;
        if (rel && k.other_quantity.empty()) fail("relchange needs two quantities");
        c.checks.push_back(k);
        continue;
      } else {
        fail("unknown keyword '" + key + "' (title, labels, deck, check, same, rate, relchange, claim)");
      }
      if (!(ss >> tol)) fail("missing tolerance");
      k.tolerance = parse_tolerance(tol);
      if (k.kind == Check::Kind::Same) ss >> k.other_quantity;
    } catch (const std::invalid_argument&) {
      fail("malformed number or tolerance");
    }
    c.checks.push_back(k);
  }
  if (c.deck.empty()) throw std::runtime_error(path + ": no 'deck' line");
  return c;
}

}  // namespace imra::validation
