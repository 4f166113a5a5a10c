// Helpers shared by the raster tests.
#pragma once

#include <vector>

#include "graphics/path.h"
#include "raster/rasterizer.h"

namespace sinew::raster::testing {

inline graphics::Path rectanglePath(double x0, double y0, double x1, double y1) {
  graphics::Path path;
  path.moveTo({x0, y0});
  path.lineTo({x1, y0});
  path.lineTo({x1, y1});
  path.lineTo({x0, y1});
  path.close();
  return path;
}

inline graphics::Path polygonPath(const std::vector<graphics::Point>& points) {
  graphics::Path path;
  path.moveTo(points.front());
  for (size_t i = 1; i < points.size(); ++i) path.lineTo(points[i]);
  path.close();
  return path;
}

// Coverage of every pixel of a width x height page, row-major, 0..255.
inline std::vector<int> rasterize(const graphics::Path& path, int width, int height,
                                  graphics::FillRule rule = graphics::FillRule::NonZero,
                                  bool antialias = true,
                                  IntRect target = {0, 0, 1 << 20, 1 << 20}) {
  Rasterizer rasterizer;
  rasterizer.reset(width, height, target);
  rasterizer.addPath(path);
  std::vector<int> coverage(static_cast<size_t>(width) * height, 0);
  rasterizer.sweep(rule, antialias, [&](int y, int x, int count, const uint8_t* row) {
    for (int i = 0; i < count; ++i) coverage[static_cast<size_t>(y) * width + x + i] = row[i];
  });
  return coverage;
}

inline double totalCoverage(const std::vector<int>& coverage) {
  double sum = 0;
  for (int c : coverage) sum += c / 255.0;
  return sum;
}

}  // namespace sinew::raster::testing
