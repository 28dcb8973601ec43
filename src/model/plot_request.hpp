#pragma once
// A figure the deck asks the run to produce (PLOT card).
#include <string>
#include <vector>

namespace imra::model {

struct PlotRequest {
  std::string kind;  // "FAN", "MODES", "TIPRESP", "DAMPING", "ROOTLOC", "HUBLOAD"
  std::string file;  // output file name (in the output folder); empty = <case>_<kind>.png
  int width = 1000, height = 700;
  bool all_modes = false;  // SELECT ALL: every mode of the results, not only the modal basis
  std::string mode;        // MODE: DAMPING the mode drawn (empty = LAG1); ROOTLOC only this mode (empty = all)
  std::string where;       // "deck:line:col" of the PLOT card, for messages
};

}  // namespace imra::model
