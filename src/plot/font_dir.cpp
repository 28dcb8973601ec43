// Where the DejaVu fonts are looked for: setter, then $IMRA_FONT_DIR, then the Debian default.
#include <cstdlib>
#include <mutex>
#include <string>

#include "plot/figure.hpp"

namespace imra::plot {
namespace {

std::mutex g_font_dir_mutex;
std::string g_font_dir;  // empty = not set

}  // namespace

void set_font_dir(const std::string& dir) {
  std::lock_guard lock(g_font_dir_mutex);
  g_font_dir = dir;
}

std::string font_dir() {
  {
    std::lock_guard lock(g_font_dir_mutex);
    if (!g_font_dir.empty()) return g_font_dir;
  }
  if (const char* env = std::getenv("IMRA_FONT_DIR"); env != nullptr && *env != '\0') return env;
  return "/usr/share/fonts/truetype/dejavu";
}

}  // namespace imra::plot
