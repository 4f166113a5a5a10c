// Function-based shadings (ShadingType 1) and meshes (4-7) as a device-space image: each pixel
// takes the colour at its centre. Meshes are drawn triangle by triangle (patches first split into
// a grid of triangles about two device pixels wide), later triangles over earlier ones, each
// vertex's values (colour components or t) interpolated linearly across it; pixels at the edge of
// the mesh whose centre no triangle covers take a covered neighbour's colour, since the outline
// clip gives them partial coverage.
#include <algorithm>
#include <cmath>

#include "graphics/path_ops.h"
#include "paint/shading.h"

namespace sinew::paint {

namespace {

// The most pixels the triangles of one shading may visit (their boxes' areas summed): beyond,
// painting stops with PaintLimitExceeded (limitcheck), as a mesh of many page-sized triangles
// would otherwise take minutes.
constexpr uint64_t kMaxShadingPixelVisits = uint64_t{1} << 27;
// A function-based shading whose functions cost more than this a page is evaluated at block
// centres (k x k pixels the same colour) rather than at every pixel.
constexpr uint64_t kMaxFunctionSteps = uint64_t{1} << 27;

class ShadingCanvas {
 public:
  ShadingCanvas(const Shading& shading, int x0, int y0, int x1, int y1)
      : shading_(shading), x0_(x0), y0_(y0), width_(x1 - x0), height_(y1 - y0),
        rgb_(static_cast<size_t>(width_) * height_ * 3), covered_(static_cast<size_t>(width_) * height_) {
    for (const Function& f : shading.functions) pixelCost_ += f.cost() / 16;
  }

  int x0() const { return x0_; }
  int y0() const { return y0_; }
  int width() const { return width_; }
  int height() const { return height_; }

  void set(int column, int row, const double* inputs) {
    Color c = shading_.colorOf(inputs);
    size_t at = static_cast<size_t>(row) * width_ + column;
    rgb_[3 * at] = toByte(c.r), rgb_[3 * at + 1] = toByte(c.g), rgb_[3 * at + 2] = toByte(c.b);
    covered_[at] = 1;
  }

  void copy(int fromColumn, int fromRow, int column, int row) {
    size_t from = static_cast<size_t>(fromRow) * width_ + fromColumn, at = static_cast<size_t>(row) * width_ + column;
    std::copy_n(&rgb_[3 * from], 3, &rgb_[3 * at]);
    covered_[at] = 1;
  }

  // Gouraud: the pixels whose centre lies in the device-space triangle. Returns which way it
  // turns: 1 counter-clockwise, -1 clockwise (device space), 0 degenerate.
  int triangle(const MeshVertex& a, const MeshVertex& b, const MeshVertex& c) {
    double area = cross(a.point, b.point, c.point);
    if (!(std::fabs(area) > 1e-12) || !std::isfinite(area)) return 0;
    double left = std::min({a.point.x, b.point.x, c.point.x}), right = std::max({a.point.x, b.point.x, c.point.x});
    double top = std::min({a.point.y, b.point.y, c.point.y}), bottom = std::max({a.point.y, b.point.y, c.point.y});
    int c0 = std::max(0, static_cast<int>(std::floor(left - x0_ - 0.5)));
    int c1 = std::min(width_ - 1, static_cast<int>(std::ceil(right - x0_ - 0.5)));
    int r0 = std::max(0, static_cast<int>(std::floor(top - y0_ - 0.5)));
    int r1 = std::min(height_ - 1, static_cast<int>(std::ceil(bottom - y0_ - 0.5)));
    int n = shading_.vertexValues();
    double values[4];
    if (r1 >= r0 && c1 >= c0) {
      visits_ += static_cast<uint64_t>(r1 - r0 + 1) * static_cast<uint64_t>(c1 - c0 + 1) * pixelCost_;
      if (visits_ > kMaxShadingPixelVisits) throw PaintLimitExceeded("shading mesh too large to paint");
    }
    for (int row = r0; row <= r1; ++row) {
      for (int column = c0; column <= c1; ++column) {
        Point p{x0_ + column + 0.5, y0_ + row + 0.5};
        double wa = cross(p, b.point, c.point) / area, wb = cross(a.point, p, c.point) / area;
        double wc = 1 - wa - wb;
        constexpr double kEdge = -1e-9;
        if (wa < kEdge || wb < kEdge || wc < kEdge) continue;
        for (int i = 0; i < n; ++i) values[i] = wa * a.values[i] + wb * b.values[i] + wc * c.values[i];
        set(column, row, values);
      }
    }
    return area > 0 ? 1 : -1;
  }

  // Uncovered pixels next to covered ones take their colour (twice: two pixels of reach).
  void spreadToEdges() {
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<uint8_t> was = covered_;
      for (int row = 0; row < height_; ++row) {
        for (int column = 0; column < width_; ++column) {
          size_t at = static_cast<size_t>(row) * width_ + column;
          if (was[at]) continue;
          const int offsets[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
          for (const auto& o : offsets) {
            int c = column + o[0], r = row + o[1];
            if (c < 0 || r < 0 || c >= width_ || r >= height_) continue;
            size_t from = static_cast<size_t>(r) * width_ + c;
            if (!was[from]) continue;
            copy(c, r, column, row);
            break;
          }
        }
      }
    }
  }

  graphics::ImageItem image() {
    graphics::ImageItem item;
    item.width = width_, item.height = height_, item.components = 3;
    item.samples = std::move(rgb_);
    item.imageToDevice = Matrix::translation(x0_, y0_);
    return item;
  }

 private:
  static double cross(Point a, Point b, Point c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }
  static uint8_t toByte(float v) { return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); }

  const Shading& shading_;
  int x0_, y0_, width_, height_;
  uint64_t visits_ = 0;  // the pixels the triangles' boxes have covered, times pixelCost_
  uint64_t pixelCost_ = 1;
  std::vector<uint8_t> rgb_, covered_;
};

double signedArea(const std::vector<Point>& polygon) {
  double area = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Point& p = polygon[i];
    const Point& q = polygon[(i + 1) % polygon.size()];
    area += p.x * q.y - q.x * p.y;
  }
  return area / 2;
}

// Appends the polygon to the outline, turning so that non-zero filling unites all of them.
void appendPolygon(Path& outline, std::vector<Point> polygon) {
  double area = signedArea(polygon);
  if (!(std::fabs(area) > 1e-12) || !std::isfinite(area)) return;
  if (area < 0) std::reverse(polygon.begin(), polygon.end());
  outline.moveTo(polygon.front());
  for (size_t i = 1; i < polygon.size(); ++i) outline.lineTo(polygon[i]);
  outline.close();
}

void paintFunctionBased(ShadingCanvas& canvas, const Shading& s, const Matrix& toDevice, Path& outline) {
  Matrix domainToDevice = graphics::concat(s.matrix, toDevice);
  auto inverse = domainToDevice.inverted();
  if (!inverse) return;
  const double* d = s.functionDomain;
  appendPolygon(outline, {domainToDevice.apply({d[0], d[2]}), domainToDevice.apply({d[1], d[2]}),
                          domainToDevice.apply({d[1], d[3]}), domainToDevice.apply({d[0], d[3]})});
  uint64_t cost = 1;
  for (const Function& f : s.functions) cost += f.cost();
  double steps = static_cast<double>(cost) * canvas.width() * canvas.height();
  int block = std::max(1, static_cast<int>(std::ceil(std::sqrt(steps / kMaxFunctionSteps))));
  for (int row = 0; row < canvas.height(); row += block) {
    for (int column = 0; column < canvas.width(); column += block) {
      Point p = inverse->apply({canvas.x0() + column + block / 2.0, canvas.y0() + row + block / 2.0});
      double inputs[2] = {std::clamp(p.x, std::min(d[0], d[1]), std::max(d[0], d[1])),
                          std::clamp(p.y, std::min(d[2], d[3]), std::max(d[2], d[3]))};
      canvas.set(column, row, inputs);
      for (int r = row; r < std::min(row + block, canvas.height()); ++r)
        for (int c = column; c < std::min(column + block, canvas.width()); ++c) canvas.copy(column, row, c, r);
    }
  }
}

double bernstein(int i, double t) {
  double s = 1 - t;
  switch (i) {
    case 0: return s * s * s;
    case 1: return 3 * t * s * s;
    case 2: return 3 * t * t * s;
    default: return t * t * t;
  }
}

Point surfacePoint(const MeshPatch& patch, double u, double v) {
  Point p{0, 0};
  for (int i = 0; i < 4; ++i) {
    double bu = bernstein(i, u);
    for (int j = 0; j < 4; ++j) {
      double w = bu * bernstein(j, v);
      p.x += w * patch.points[i][j].x, p.y += w * patch.points[i][j].y;
    }
  }
  return p;
}

// How many pieces each side of the patch is split into: about two device pixels a piece, within
// the triangles left in the budget.
int patchDivisions(const MeshPatch& patch, const Matrix& toDevice, size_t budget) {
  double length = 0;
  for (int k = 0; k < 4; k += 3) {
    double row = 0, column = 0;
    for (int m = 0; m < 3; ++m) {
      Point a = toDevice.apply(patch.points[k][m]), b = toDevice.apply(patch.points[k][m + 1]);
      Point c = toDevice.apply(patch.points[m][k]), d = toDevice.apply(patch.points[m + 1][k]);
      row += std::hypot(b.x - a.x, b.y - a.y), column += std::hypot(d.x - c.x, d.y - c.y);
    }
    length = std::max({length, row, column});
  }
  double n = std::isfinite(length) ? std::ceil(length / 2) : 1;
  n = std::min({n, 256.0, std::floor(std::sqrt(static_cast<double>(budget) / 2))});
  return std::max(1, static_cast<int>(n));
}

// Returns the triangles it drew.
size_t paintPatch(ShadingCanvas& canvas, const Shading& s, const MeshPatch& patch, const Matrix& toDevice,
                  size_t budget, Path& outline) {
  int n = patchDivisions(patch, toDevice, budget);
  int values = s.vertexValues();
  std::vector<MeshVertex> grid(static_cast<size_t>(n + 1) * (n + 1));
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
      MeshVertex& g = grid[static_cast<size_t>(i) * (n + 1) + j];
      g.point = toDevice.apply(surfacePoint(patch, u, v));
      for (int k = 0; k < values; ++k)
        g.values[k] = static_cast<float>((1 - u) * (1 - v) * patch.corners[0][k] + (1 - u) * v * patch.corners[1][k] +
                                         u * v * patch.corners[2][k] + u * (1 - v) * patch.corners[3][k]);
    }
  }
  auto at = [&](int i, int j) -> const MeshVertex& { return grid[static_cast<size_t>(i) * (n + 1) + j]; };
  // Where a patch folds over itself, larger v and then larger u is painted over (PDF 1.7
  // 8.7.4.5.7): v is the outer loop.
  int turns[3] = {0, 0, 0};  // clockwise, degenerate, counter-clockwise
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      turns[1 + canvas.triangle(at(i, j), at(i + 1, j), at(i + 1, j + 1))]++;
      turns[1 + canvas.triangle(at(i, j), at(i + 1, j + 1), at(i, j + 1))]++;
    }
  }
  if (turns[0] && turns[2]) {  // folded: its boundary does not outline it; its pieces do
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i)
        appendPolygon(outline, {at(i, j).point, at(i + 1, j).point, at(i + 1, j + 1).point, at(i, j + 1).point});
    }
    return static_cast<size_t>(2) * n * n;
  }
  std::vector<Point> boundary;
  for (int j = 0; j < n; ++j) boundary.push_back(at(0, j).point);
  for (int i = 0; i < n; ++i) boundary.push_back(at(i, n).point);
  for (int j = n; j > 0; --j) boundary.push_back(at(n, j).point);
  for (int i = n; i > 0; --i) boundary.push_back(at(i, 0).point);
  appendPolygon(outline, std::move(boundary));
  return static_cast<size_t>(2) * n * n;
}

void paintMesh(ShadingCanvas& canvas, const Shading& s, const Matrix& toDevice, Path& outline) {
  for (size_t t = 0; t + 2 < s.triangles.size(); t += 3) {
    MeshVertex v[3] = {s.triangles[t], s.triangles[t + 1], s.triangles[t + 2]};
    for (MeshVertex& vertex : v) vertex.point = toDevice.apply(vertex.point);
    canvas.triangle(v[0], v[1], v[2]);
    appendPolygon(outline, {v[0].point, v[1].point, v[2].point});
  }
  size_t used = s.triangles.size() / 3;
  for (size_t p = 0; p < s.patches.size(); ++p) {
    size_t left = kMaxMeshTriangles > used ? kMaxMeshTriangles - used : 0;
    used += paintPatch(canvas, s, s.patches[p], toDevice, left / (s.patches.size() - p), outline);
  }
  canvas.spreadToEdges();
}

}  // namespace

ShadingImage shadingImage(const Shading& shading, const Matrix& toDevice, int x0, int y0, int x1, int y1) {
  ShadingCanvas canvas(shading, x0, y0, x1, y1);
  ShadingImage out;
  if (shading.type == 1) paintFunctionBased(canvas, shading, toDevice, out.outline);
  else paintMesh(canvas, shading, toDevice, out.outline);
  out.image = canvas.image();
  return out;
}

}  // namespace sinew::paint
