// Helpers for the skeletal tests: coverage by point sampling, and small stroke definitions.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "skeletal/apply_stroke.h"
#include "skeletal/flatten.h"
#include "tests/ghostscript_outlines.h"

namespace sinew::skeletal::testing {

inline bool covers(const std::vector<Polyline>& lines, Point p, FillRule rule) {
  int w = windingNumber(lines, p);
  return rule == FillRule::NonZero ? w != 0 : (w & 1) != 0;
}

// The x intervals of row y that the polylines cover under `rule`.
inline std::vector<std::pair<double, double>> rowSpans(const std::vector<Polyline>& lines, double y,
                                                       FillRule rule) {
  std::vector<std::pair<double, int>> crossings;
  for (const Polyline& line : lines) {
    for (size_t i = 0; i < line.size(); ++i) {
      Point a = line[i], b = line[(i + 1) % line.size()];
      if ((a.y <= y) == (b.y <= y)) continue;
      crossings.push_back({a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y), b.y > a.y ? 1 : -1});
    }
  }
  std::sort(crossings.begin(), crossings.end());
  std::vector<std::pair<double, double>> spans;
  int winding = 0;
  for (auto [x, direction] : crossings) {
    bool was = rule == FillRule::NonZero ? winding != 0 : (winding & 1) != 0;
    winding += direction;
    bool is = rule == FillRule::NonZero ? winding != 0 : (winding & 1) != 0;
    if (!was && is) spans.push_back({x, x});
    if (was && !is) spans.back().second = x;
  }
  return spans;
}

// Union of sorted-or-not spans as a sorted disjoint list.
inline std::vector<std::pair<double, double>> unite(std::vector<std::pair<double, double>> spans) {
  std::sort(spans.begin(), spans.end());
  std::vector<std::pair<double, double>> out;
  for (auto s : spans) {
    if (!out.empty() && s.first <= out.back().second) {
      out.back().second = std::max(out.back().second, s.second);
    } else {
      out.push_back(s);
    }
  }
  return out;
}

inline double spanLength(const std::vector<std::pair<double, double>>& spans) {
  double total = 0;
  for (auto s : spans) total += s.second - s.first;
  return total;
}

// Length of the part of the row covered by exactly one of the two disjoint span lists.
inline double symmetricDifference(const std::vector<std::pair<double, double>>& a,
                                  const std::vector<std::pair<double, double>>& b) {
  std::vector<std::pair<double, double>> both;
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    double lo = std::max(a[i].first, b[j].first), hi = std::min(a[i].second, b[j].second);
    if (hi > lo) both.push_back({lo, hi});
    (a[i].second < b[j].second ? i : j)++;
  }
  return spanLength(a) + spanLength(b) - 2 * spanLength(both);
}

// Painted area of the items (each under its rule), sampled in rows `step` apart.
inline double coveredArea(const std::vector<FleshItem>& items, double minY, double maxY,
                          double step) {
  std::vector<std::vector<Polyline>> flattened;
  for (const FleshItem& item : items) flattened.push_back(flattenForFill(item.path, step * 0.01));
  double area = 0;
  for (double y = minY + step / 2; y < maxY; y += step) {
    std::vector<std::pair<double, double>> row;
    for (size_t i = 0; i < items.size(); ++i) {
      auto spans = rowSpans(flattened[i], y, items[i].rule);
      row.insert(row.end(), spans.begin(), spans.end());
    }
    area += spanLength(unite(row)) * step;
  }
  return area;
}

// The area covered by exactly one of the two (nonzero) paths, sampled in rows `step` apart.
inline double differenceArea(const Path& a, const Path& b, double minY, double maxY, double step) {
  auto la = flattenForFill(a, 0.01), lb = flattenForFill(b, 0.01);
  double area = 0;
  for (double y = minY + step / 2; y < maxY; y += step) {
    area += symmetricDifference(rowSpans(la, y, FillRule::NonZero),
                                rowSpans(lb, y, FillRule::NonZero)) *
            step;
  }
  return area;
}

template <size_t N>
Path pathFromOutline(const OutlineStep (&steps)[N]) {
  Path path;
  for (const OutlineStep& s : steps) {
    if (s.verb == 'm') path.moveTo({s.x, s.y});
    if (s.verb == 'l') path.lineTo({s.x, s.y});
    if (s.verb == 'z') path.close();
  }
  return path;
}

inline Path polyline(std::initializer_list<Point> points, bool closed = false) {
  Path path;
  bool first = true;
  for (Point p : points) {
    if (first)
      path.moveTo(p);
    else
      path.lineTo(p);
    first = false;
  }
  if (closed) path.close();
  return path;
}

inline Path rectanglePath(Point lowerLeft, Point upperRight) {
  return polyline({lowerLeft, {upperRight.x, lowerLeft.y}, upperRight, {lowerLeft.x, upperRight.y}},
                  true);
}

// Flesh of one uniform rectangle [0,1] x [-1/2,1/2], backbone (0,0)-(1,0), thickness 1.
inline StrokeDefinition rectangleStroke() {
  StrokeDefinition d;
  d.picture.push_back(FleshItem{rectanglePath({0, -0.5}, {1, 0.5}), FillRule::NonZero, {}});
  return d;
}

inline Path itemsAsPath(const std::vector<FleshItem>& items) {
  Path all;
  for (const FleshItem& item : items) all.append(item.path);
  return all;
}

inline size_t segmentCount(const Path& path) {
  size_t n = 0;
  for (auto v : path.verbs()) n += (v == graphics::Verb::Line || v == graphics::Verb::Cubic);
  return n;
}

inline bool allFinite(const std::vector<FleshItem>& items) {
  for (const FleshItem& item : items) {
    for (Point p : item.path.points()) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
    }
  }
  return true;
}

}  // namespace sinew::skeletal::testing
