// Clipping, dashing, stroking and marker tessellation in pixel space.
#include "plot/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace imra::plot {
namespace {

void tri(Triangles& out, Vec2 a, Vec2 b, Vec2 c) {
  out.insert(out.end(), {static_cast<float>(a.x), static_cast<float>(a.y), static_cast<float>(b.x),
                         static_cast<float>(b.y), static_cast<float>(c.x), static_cast<float>(c.y)});
}

int circle_segments(double radius) {
  return std::clamp(static_cast<int>(std::ceil(2 * std::numbers::pi * radius / 1.5)), 12, 96);
}

// Fan of the arc from angle a0 to a1 (radians, a1 > a0) around c.
void fill_arc(Vec2 c, double radius, double a0, double a1, Triangles& out) {
  const int n = std::max(2, static_cast<int>(std::ceil(circle_segments(radius) * (a1 - a0) / (2 * std::numbers::pi))));
  Vec2 prev{c.x + radius * std::cos(a0), c.y + radius * std::sin(a0)};
  for (int i = 1; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    const Vec2 p{c.x + radius * std::cos(a), c.y + radius * std::sin(a)};
    tri(out, c, prev, p);
    prev = p;
  }
}

// Liang-Barsky: clips segment p->q to r; returns false when nothing is inside.
bool clip_segment(Vec2& p, Vec2& q, const Rect& r) {
  const double dx = q.x - p.x, dy = q.y - p.y;
  double t0 = 0, t1 = 1;
  const double pk[4] = {-dx, dx, -dy, dy};
  const double qk[4] = {p.x - r.x0, r.x1 - p.x, p.y - r.y0, r.y1 - p.y};
  for (int k = 0; k < 4; ++k) {
    if (pk[k] == 0) {
      if (qk[k] < 0) return false;
      continue;
    }
    const double t = qk[k] / pk[k];
    if (pk[k] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  const Vec2 a{p.x + t0 * dx, p.y + t0 * dy}, b{p.x + t1 * dx, p.y + t1 * dy};
  p = a;
  q = b;
  return true;
}

}  // namespace

std::vector<std::vector<Vec2>> clip_polyline(const std::vector<Vec2>& line, const Rect& r) {
  std::vector<std::vector<Vec2>> parts;
  if (line.size() == 1) {
    const Vec2 p = line[0];
    if (p.x >= r.x0 && p.x <= r.x1 && p.y >= r.y0 && p.y <= r.y1) parts.push_back({p});
    return parts;
  }
  bool open = false;  // last part ends at the previous segment's (unclipped) end point
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    Vec2 a = line[i], b = line[i + 1];
    const bool b_inside = b.x >= r.x0 && b.x <= r.x1 && b.y >= r.y0 && b.y <= r.y1;
    if (!clip_segment(a, b, r)) {
      open = false;
      continue;
    }
    if (!open) parts.push_back({a});
    parts.back().push_back(b);
    open = b_inside;
  }
  return parts;
}

std::vector<Vec2> clip_polygon(const std::vector<Vec2>& poly, const Rect& r) {
  std::vector<Vec2> cur = poly;
  for (int edge = 0; edge < 4 && !cur.empty(); ++edge) {
    auto inside = [&](Vec2 p) {
      switch (edge) {
        case 0: return p.x >= r.x0;
        case 1: return p.x <= r.x1;
        case 2: return p.y >= r.y0;
        default: return p.y <= r.y1;
      }
    };
    auto cross = [&](Vec2 p, Vec2 q) {
      double t;
      switch (edge) {
        case 0: t = (r.x0 - p.x) / (q.x - p.x); break;
        case 1: t = (r.x1 - p.x) / (q.x - p.x); break;
        case 2: t = (r.y0 - p.y) / (q.y - p.y); break;
        default: t = (r.y1 - p.y) / (q.y - p.y); break;
      }
      return Vec2{p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)};
    };
    std::vector<Vec2> next;
    for (std::size_t i = 0; i < cur.size(); ++i) {
      const Vec2 p = cur[i], q = cur[(i + 1) % cur.size()];
      const bool pin = inside(p), qin = inside(q);
      if (pin) next.push_back(p);
      if (pin != qin) next.push_back(cross(p, q));
    }
    cur = std::move(next);
  }
  return cur;
}

std::vector<Vec2> reduce_dense(const std::vector<Vec2>& line, double column_width) {
  if (line.size() < 8) return line;
  std::vector<Vec2> out;
  out.reserve(line.size());
  std::size_t i = 0;
  while (i < line.size()) {
    const double col = std::floor(line[i].x / column_width);
    std::size_t j = i + 1;
    std::size_t lo = i, hi = i;
    while (j < line.size() && std::floor(line[j].x / column_width) == col) {
      if (line[j].y < line[lo].y) lo = j;
      if (line[j].y > line[hi].y) hi = j;
      ++j;
    }
    // Run [i, j): keep first, extremes in order, last.
    std::size_t keep[4] = {i, std::min(lo, hi), std::max(lo, hi), j - 1};
    for (int k = 0; k < 4; ++k)
      if (k == 0 || keep[k] != keep[k - 1]) out.push_back(line[keep[k]]);
    i = j;
  }
  return out;
}

std::vector<double> dash_pattern(LineStyle style, double lw) {
  switch (style) {
    case LineStyle::Dashed: return {std::max(5.0, 4.0 * lw), std::max(3.0, 2.5 * lw)};
    case LineStyle::Dotted: return {0.0, std::max(2.5, 2.2 * lw)};
    case LineStyle::DashDot:
      return {std::max(5.0, 4.5 * lw), std::max(2.5, 2.0 * lw), 0.0, std::max(2.5, 2.0 * lw)};
    default: return {};
  }
}

std::vector<std::vector<Vec2>> apply_dashes(const std::vector<Vec2>& line, const std::vector<double>& pattern) {
  if (pattern.empty() || line.size() < 2) return {line};
  std::vector<std::vector<Vec2>> pieces;
  std::size_t k = 0;          // current pattern entry
  double left = pattern[0];   // length left in it
  bool on = true;
  pieces.push_back({line[0]});
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    Vec2 a = line[i];
    const Vec2 b = line[i + 1];
    double seg = std::hypot(b.x - a.x, b.y - a.y);
    while (seg > 0) {
      if (left >= seg) {
        left -= seg;
        if (on) pieces.back().push_back(b);
        seg = 0;
        break;
      }
      const double t = left / seg;
      const Vec2 p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
      if (on) pieces.back().push_back(p);
      seg -= left;
      a = p;
      k = (k + 1) % pattern.size();
      left = pattern[k];
      on = !on;
      if (on) pieces.push_back({p});
    }
  }
  // A dot piece has one point (or repeated points); drop empty tails.
  std::vector<std::vector<Vec2>> out;
  for (auto& piece : pieces)
    if (!piece.empty()) out.push_back(std::move(piece));
  return out;
}

void fill_disc(Vec2 c, double radius, Triangles& out) { fill_arc(c, radius, 0, 2 * std::numbers::pi, out); }

void fill_convex(const std::vector<Vec2>& poly, Triangles& out) {
  for (std::size_t i = 1; i + 1 < poly.size(); ++i) tri(out, poly[0], poly[i], poly[i + 1]);
}

void stroke_polyline(const std::vector<Vec2>& in, double width, bool closed, Cap cap, Triangles& out) {
  // Drop repeated points so every segment has a direction.
  std::vector<Vec2> line;
  for (const auto& p : in)
    if (line.empty() || std::hypot(p.x - line.back().x, p.y - line.back().y) > 1e-6) line.push_back(p);
  if (closed && line.size() > 2 && std::hypot(line.front().x - line.back().x, line.front().y - line.back().y) <= 1e-6)
    line.pop_back();
  const double h = width / 2;
  if (line.size() == 1) {  // a dot (zero-length dash), whatever the cap
    fill_disc(line[0], h, out);
    return;
  }
  if (line.empty()) return;
  const std::size_t nseg = closed ? line.size() : line.size() - 1;
  for (std::size_t i = 0; i < nseg; ++i) {
    const Vec2 a = line[i], b = line[(i + 1) % line.size()];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const double nx = -(b.y - a.y) / len * h, ny = (b.x - a.x) / len * h;
    const Vec2 a1{a.x + nx, a.y + ny}, a2{a.x - nx, a.y - ny}, b1{b.x + nx, b.y + ny}, b2{b.x - nx, b.y - ny};
    tri(out, a1, b1, b2);
    tri(out, a1, b2, a2);
  }
  // Round joins where the direction turns noticeably.
  const std::size_t first = closed ? 0 : 1, last = closed ? line.size() : line.size() - 1;
  for (std::size_t i = first; i < last; ++i) {
    const Vec2 p = line[(i + line.size() - 1) % line.size()], c = line[i], n = line[(i + 1) % line.size()];
    const double a_in = std::atan2(c.y - p.y, c.x - p.x), a_out = std::atan2(n.y - c.y, n.x - c.x);
    double turn = a_out - a_in;
    while (turn > std::numbers::pi) turn -= 2 * std::numbers::pi;
    while (turn < -std::numbers::pi) turn += 2 * std::numbers::pi;
    if (std::abs(turn) < 0.02) continue;
    // The gap is on the outer side: between the two segment normals.
    const double n_in = a_in + (turn > 0 ? -std::numbers::pi / 2 : std::numbers::pi / 2);
    double a0 = n_in, a1 = n_in + turn;
    if (a1 < a0) std::swap(a0, a1);
    fill_arc(c, h, a0, a1, out);
  }
  if (!closed && cap == Cap::Round) {
    const Vec2 a = line[0], b = line[1];
    const double ang = std::atan2(b.y - a.y, b.x - a.x);
    fill_arc(a, h, ang + std::numbers::pi / 2, ang + 3 * std::numbers::pi / 2, out);
    const Vec2 y = line[line.size() - 2], z = line.back();
    const double ang2 = std::atan2(z.y - y.y, z.x - y.x);
    fill_arc(z, h, ang2 - std::numbers::pi / 2, ang2 + std::numbers::pi / 2, out);
  }
}

void marker_triangles(Marker m, Vec2 c, double size, double lw, Triangles& out) {
  const double r = size / 2;
  switch (m) {
    case Marker::None: return;
    case Marker::Circle: fill_disc(c, r, out); return;
    case Marker::Square: {
      const double s = r * 0.88;
      fill_convex({{c.x - s, c.y - s}, {c.x + s, c.y - s}, {c.x + s, c.y + s}, {c.x - s, c.y + s}}, out);
      return;
    }
    case Marker::Triangle: {
      const double s = r * 1.1;
      fill_convex({{c.x, c.y - s}, {c.x + s * 0.866, c.y + s * 0.5}, {c.x - s * 0.866, c.y + s * 0.5}}, out);
      return;
    }
    case Marker::Diamond: {
      const double s = r * 1.1;
      fill_convex({{c.x, c.y - s}, {c.x + s * 0.75, c.y}, {c.x, c.y + s}, {c.x - s * 0.75, c.y}}, out);
      return;
    }
    case Marker::Cross: {
      const double s = r * 0.8;
      stroke_polyline({{c.x - s, c.y - s}, {c.x + s, c.y + s}}, lw, false, Cap::Butt, out);
      stroke_polyline({{c.x - s, c.y + s}, {c.x + s, c.y - s}}, lw, false, Cap::Butt, out);
      return;
    }
    case Marker::Plus:
      stroke_polyline({{c.x - r, c.y}, {c.x + r, c.y}}, lw, false, Cap::Butt, out);
      stroke_polyline({{c.x, c.y - r}, {c.x, c.y + r}}, lw, false, Cap::Butt, out);
      return;
  }
}

}  // namespace imra::plot
