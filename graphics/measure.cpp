#include "graphics/measure.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "graphics/flatten.h"

namespace sinew::graphics {

namespace {

struct Edge {
  Point a, b;  // a.y < b.y
  int winding;
};

struct Crossing {
  double x;
  int winding;
  bool operator<(const Crossing& other) const { return x < other.x; }
};

std::vector<Edge> collectEdges(const std::vector<std::vector<Point>>& contours) {
  std::vector<Edge> edges;
  for (const auto& contour : contours)
    for (size_t i = 0; i < contour.size(); ++i) {
      Point a = contour[i], b = contour[(i + 1) % contour.size()];
      if (a.y < b.y) edges.push_back({a, b, 1});
      else if (b.y < a.y) edges.push_back({b, a, -1});
    }
  return edges;
}

// The y of every vertex and of every point where two edges cross.
std::vector<double> bandBoundaries(const std::vector<Edge>& edges) {
  std::vector<double> ys;
  for (const Edge& e : edges) {
    ys.push_back(e.a.y);
    ys.push_back(e.b.y);
  }
  for (size_t i = 0; i < edges.size(); ++i)
    for (size_t j = i + 1; j < edges.size(); ++j) {
      const Edge& e = edges[i];
      const Edge& f = edges[j];
      if (e.b.y <= f.a.y || f.b.y <= e.a.y) continue;
      Point r = e.b - e.a, s = f.b - f.a;
      double denominator = cross(r, s);
      if (denominator == 0) continue;
      double t = cross(f.a - e.a, s) / denominator;
      double u = cross(f.a - e.a, r) / denominator;
      if (t > 0 && t < 1 && u > 0 && u < 1) ys.push_back(e.a.y + t * r.y);
    }
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  return ys;
}

double coveredWidth(const std::vector<Edge>& edges, double y, FillRule rule,
                    std::vector<Crossing>& crossings) {
  crossings.clear();
  for (const Edge& e : edges) {
    if (y < e.a.y || y >= e.b.y) continue;
    crossings.push_back({e.a.x + (y - e.a.y) / (e.b.y - e.a.y) * (e.b.x - e.a.x), e.winding});
  }
  std::sort(crossings.begin(), crossings.end());
  double covered = 0;
  int winding = 0;
  for (size_t i = 0; i + 1 < crossings.size(); ++i) {
    winding += crossings[i].winding;
    bool inside = rule == FillRule::NonZero ? winding != 0 : (winding & 1) != 0;
    if (inside) covered += crossings[i + 1].x - crossings[i].x;
  }
  return covered;
}

}  // namespace

double filledArea(const Path& path, FillRule rule, double tolerance) {
  for (Point p : path.points())
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return 0;
  std::vector<std::vector<Point>> contours;
  flattenToContours(path, tolerance, contours);
  std::vector<Edge> edges = collectEdges(contours);
  std::vector<double> ys = bandBoundaries(edges);
  std::vector<Crossing> crossings;
  double area = 0;
  for (size_t i = 0; i + 1 < ys.size(); ++i) {
    double middle = (ys[i] + ys[i + 1]) / 2;
    area += coveredWidth(edges, middle, rule, crossings) * (ys[i + 1] - ys[i]);
  }
  return area;
}

}  // namespace sinew::graphics
