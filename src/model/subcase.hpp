#pragma once
// A subcase (SUBCASE card): one configuration of the structural model solved by the
// whole forward-flight analysis of the deck; the deck's STRUCT and SECTION cards with
// the subcase's fields put over them (doc/deck-reference.md, SUBCASE).
#include <string>

#include "model/structural_options.hpp"

namespace imra::model {

struct Subcase {
  int id = 0;
  std::string label;
  StructuralOptions structure;  // the deck's, with the subcase's fields set
};

}  // namespace imra::model
