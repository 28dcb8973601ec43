// The one exception type thrown by the plotting layer.
#pragma once

#include <stdexcept>

namespace imra::plot {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace imra::plot
