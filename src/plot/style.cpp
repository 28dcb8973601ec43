// Colour cycle of the house style.
#include "plot/style.hpp"

namespace imra::plot::style {

Color cycle_color(std::size_t index) {
  static constexpr Color kCycle[] = {
      {0.000f, 0.447f, 0.698f},  // blue
      {0.835f, 0.369f, 0.000f},  // vermillion
      {0.000f, 0.620f, 0.451f},  // bluish green
      {0.800f, 0.475f, 0.655f},  // reddish purple
      {0.902f, 0.624f, 0.000f},  // orange
      {0.337f, 0.706f, 0.914f},  // sky blue
      {0.000f, 0.000f, 0.000f},  // black
      {0.941f, 0.894f, 0.259f},  // yellow
  };
  return kCycle[index % (sizeof kCycle / sizeof kCycle[0])];
}

}  // namespace imra::plot::style
