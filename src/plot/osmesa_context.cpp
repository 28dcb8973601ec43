// OSMesa context creation and binding. One context with an 8-bit stencil buffer
// is created per process and reused, so Mesa compiles its pipeline once.
#include "plot/osmesa_context.hpp"

#include <GL/osmesa.h>

#include <string>

#include "plot/error.hpp"

namespace imra::plot {
namespace {

std::mutex g_gl_mutex;

struct Shared {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;
  ~Shared() {
    if (ctx != nullptr) OSMesaDestroyContext(ctx);
  }
};

Shared& shared() {
  static Shared s;
  return s;
}

}  // namespace

OsmesaContext::OsmesaContext(int width, int height) : lock_(g_gl_mutex), width_(width), height_(height) {
  Shared& s = shared();
  if (s.ctx == nullptr) {
    s.ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 8, 0, nullptr);
    if (s.ctx == nullptr)
      throw Error("plot: OSMesa could not create an off-screen GL context (OSMesaCreateContextExt failed; "
                  "is libosmesa6 with a working Mesa driver installed?)");
  }
  s.buffer.assign(static_cast<std::size_t>(width) * height * 4, 0);
  if (!OSMesaMakeCurrent(s.ctx, s.buffer.data(), GL_UNSIGNED_BYTE, width, height))
    throw Error("plot: OSMesa could not bind a " + std::to_string(width) + "x" + std::to_string(height) +
                " colour buffer (OSMesaMakeCurrent failed)");
}

OsmesaContext::~OsmesaContext() {
  // Unbind and drop the (large, supersampled) buffer; the context itself stays for reuse.
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  std::vector<unsigned char>().swap(shared().buffer);
}

const unsigned char* OsmesaContext::pixels() const { return shared().buffer.data(); }

int OsmesaContext::max_size() {
  // OSMesa's documented limit; querying needs a current context.
  return 16384;
}

}  // namespace imra::plot
