#pragma once
// The report layer writes its files with the one atomic writer (io/atomic_file.hpp).
#include "io/atomic_file.hpp"

namespace imra::report {
using io::write_file_atomically;
}  // namespace imra::report
