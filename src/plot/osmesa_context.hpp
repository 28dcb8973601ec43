// The process-wide OSMesa (Mesa software GL) context and its colour buffer.
// GL is used from one thread at a time: hold the lock while drawing.
#pragma once

#include <mutex>
#include <vector>

namespace imra::plot {

class OsmesaContext {
 public:
  // Locks the GL mutex, creates the context on first use (throws Error on failure)
  // and makes it current on a width x height RGBA buffer (bottom row first).
  OsmesaContext(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  const unsigned char* pixels() const;

  // Largest buffer side OSMesa accepts.
  static int max_size();

 private:
  std::unique_lock<std::mutex> lock_;
  int width_, height_;
};

}  // namespace imra::plot
