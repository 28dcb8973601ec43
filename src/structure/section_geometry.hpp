// section_geometry.hpp -- a blade cross section as a list of material-tagged
// patches (Celi 1992, Eqs. 59-61: the section is the union of portions A_j,
// each with its own stress-strain law).
//
// Section coordinates (y0, z0) are measured from the elastic axis along the
// principal axes (eta chordwise toward the leading edge, zeta normal to it,
// i.e. along e'_y, e'_z of the principal triad).  A patch is either an
// axis-aligned rectangle or a simple polygon (any orientation, not closed:
// the last vertex is joined to the first).  Patches must not overlap; the
// section integrals are sums over patches.
// See doc/theory/structure-section-integrals.md.
#pragma once

#include <string>
#include <variant>
#include <vector>

namespace imra::structure {

struct Point2 {
  double y = 0.0;  ///< y0 (chordwise, + toward the leading edge)
  double z = 0.0;  ///< z0 (normal, + up)
};

struct RectanglePatch {
  double y_min = 0.0, y_max = 0.0, z_min = 0.0, z_max = 0.0;
};

struct PolygonPatch {
  std::vector<Point2> vertices;  ///< simple polygon, CW or CCW, not closed
};

struct SectionPatch {
  std::variant<RectanglePatch, PolygonPatch> shape;
  int material = 0;  ///< index into the section's table of stress-strain laws
  std::string name;  ///< e.g. "top flange", "LE wall inner half"
};

class CrossSection {
 public:
  /// Adds a rectangle; throws std::invalid_argument unless y_min < y_max, z_min < z_max.
  void add_rectangle(const RectanglePatch& r, int material, std::string name = {});
  /// Adds a polygon; throws unless it has >= 3 vertices and nonzero area.
  void add_polygon(PolygonPatch p, int material, std::string name = {});
  void append(const CrossSection& other);

  const std::vector<SectionPatch>& patches() const { return patches_; }
  /// The distinct material indices, ascending.
  std::vector<int> materials() const;

 private:
  std::vector<SectionPatch> patches_;
};

/// Solid rectangle of width c (along y0) and height h (along z0) centred at `centre`.
CrossSection solid_rectangle(double c, double h, int material, Point2 centre = {});

/// Thin-walled rectangular box (Celi 1992 Fig. 4, which is missing from the
/// transcription; this is the project's definition):
///   c  = outer width along y0 (chordwise),  h = outer height along z0,
///   t1 = thickness of the horizontal flanges (top and bottom walls, full width c),
///   t2 = thickness of the vertical flanges (leading- and trailing-edge walls,
///        between the horizontal flanges, height h - 2 t1).
/// Each vertical flange is split at mid-thickness into an outer half (the
/// t2/2 farther from the box centre) and an inner half, as separate patches.
/// Wall mid-line dimensions (used by thin-walled theory): c - t2 by h - t1.
struct BoxDimensions {
  double c = 0.0, h = 0.0, t1 = 0.0, t2 = 0.0;
  double midline_width() const { return c - t2; }
  double midline_height() const { return h - t1; }
};

/// Material index of each of the six box patches.  LE = leading-edge wall (y0 > 0).
struct BoxMaterials {
  int top = 0, bottom = 0;
  int le_outer = 0, le_inner = 0;
  int te_outer = 0, te_inner = 0;
  static BoxMaterials uniform(int m) { return {m, m, m, m, m, m}; }
  /// Celi 1992 Example III layup: horizontal flanges and outer halves of the
  /// vertical flanges of one material (0 deg plies), inner halves of the
  /// vertical flanges of another (ply angle Lambda).
  static BoxMaterials flanges_and_inner_sides(int flanges_and_outer, int inner) {
    return {flanges_and_outer, flanges_and_outer, flanges_and_outer, inner, flanges_and_outer, inner};
  }
};

/// Six patches, named "top flange", "bottom flange", "LE wall outer half",
/// "LE wall inner half", "TE wall outer half", "TE wall inner half".
/// Throws std::invalid_argument unless 0 < 2 t1 < h and 0 < 2 t2 < c.
CrossSection thin_walled_box(const BoxDimensions& box, const BoxMaterials& materials, Point2 centre = {});

/// Ellipse polygon with semi-axes a (along y0) and b (along z0), n >= 3 vertices.
CrossSection ellipse(double a, double b, int n_vertices, int material, Point2 centre = {});

/// NACA 00xx symmetric airfoil as one polygon: chord along y0 with the leading
/// edge at y0 = +x_ea * chord and the trailing edge at y0 = -(1 - x_ea) * chord
/// (x_ea = elastic-axis position aft of the leading edge as a fraction of
/// chord).  Half-thickness z_t = 5 t chord (0.2969 sqrt(s) - 0.1260 s - 0.3516 s^2
/// + 0.2843 s^3 - a4 s^4), s = chordwise fraction from the LE, a4 = 0.1036 for
/// a closed trailing edge (default) or 0.1015 (original, open).  n_per_side
/// stations with cosine spacing.
CrossSection naca_00xx(double chord, double thickness_ratio, double x_ea, int n_per_side, int material,
                       bool closed_trailing_edge = true);

}  // namespace imra::structure
