// Smooth shadings (PLRM 3rd ed. 4.9.3) of every ShadingType, as shfill and shading patterns
// (PatternType 2) paint them, with their colours from the functions of paint/function.h.
// Axial (2) and radial (3) shadings are painted as bands of constant colour one device pixel
// wide or less (or one 1/255 step of colour), each band reaching into the next so that
// antialiased edges leave no seams; radial shadings as rings from the largest circle to the
// smallest, likewise. Function-based shadings (1) and meshes (4-7) become a device-space image,
// each pixel's colour at its centre (meshes: Gouraud-interpolated over small triangles, patches
// split until a piece is about two device pixels), clipped by the outline they cover, so that
// they are antialiased at their edges and seam-free inside.
#pragma once

#include <memory>
#include <vector>

#include "paint/color.h"
#include "paint/function.h"
#include "paint/page_painter.h"

namespace sinew::paint {

// A vertex of a triangle mesh (ShadingType 4, 5), or a corner of a patch: its colour components,
// or the one parameter t that the shading's function maps to a colour.
struct MeshVertex {
  Point point;
  float values[4] = {0, 0, 0, 0};
};

// A tensor-product patch (ShadingType 7; a Coons patch, 6, gets the interior points its boundary
// implies): control points p[i][j] with S(u, v) = sum B_i(u) B_j(v) p[i][j], and the values at
// the corners (u, v) = (0, 0), (0, 1), (1, 1), (1, 0).
struct MeshPatch {
  Point points[4][4];
  float corners[4][4] = {};
};

// The ShadingTypes painted: every type of PostScript LanguageLevel 3.
inline constexpr int kShadingTypes[] = {1, 2, 3, 4, 5, 6, 7};

struct Shading {
  int type = 2;                   // 1 function-based, 2 axial, 3 radial, 4-7 meshes
  double coords[6] = {0, 0, 0, 0, 0, 0};  // x0 y0 x1 y1, or x0 y0 r0 x1 y1 r1 (shading space)
  double domain[2] = {0, 1};      // t at the start and at the end
  bool extend[2] = {false, false};
  PaintColor space;               // family and count of the colour space (components unused)
  // One function of `space.count` outputs, or `space.count` functions of one output each; none
  // for a mesh whose vertices carry colour components.
  std::vector<Function> functions;
  // Type 1: the functions' (x, y) domain, and the map from it to shading space.
  double functionDomain[4] = {0, 1, 0, 1};
  Matrix matrix;
  // Types 4-7.
  std::vector<MeshVertex> triangles;  // 3 a triangle
  std::vector<MeshPatch> patches;
  // /Background (painted by shading patterns, not by shfill) and /BBox (shading space).
  bool hasBackground = false;
  Color background;
  bool hasBBox = false;
  double bbox[4] = {0, 0, 0, 0};

  // The values a mesh vertex carries: 1 (t) with a function, else the colour's components.
  int vertexValues() const { return functions.empty() ? space.count : 1; }
  // The colour at parameter t (in the domain).
  Color colorAt(double t) const;
  // The colour of `inputs` (1 or 2 values through the functions, or the colour's components).
  Color colorOf(const double* inputs) const;
};

// The most bands one shading is painted with.
inline constexpr int kMaxShadingBands = 4096;

// The most triangles the meshes of one shading are painted with (patches are split into fewer
// pieces when they would need more).
inline constexpr size_t kMaxMeshTriangles = 1 << 21;

// Paints `shading` (whose space maps to the device by `toDevice`) over `devicePath` filled by
// `rule`, under `state`'s clip; shfill passes the page's rectangle. A shading pattern fills
// `withBackground`: the Background colour first, where the shading does not reach.
void paintShading(PagePainter& painter, const Shading& shading, const Matrix& toDevice,
                  const DeviceGraphicsState& state, const Path& devicePath, graphics::FillRule rule,
                  bool withBackground = false);

// Types 1 and 4-7: the shading as a device-space image of the pixels [x0, x1) x [y0, y1) and the
// device-space outline it covers (paint/shading_image.cpp).
struct ShadingImage {
  graphics::ImageItem image;
  Path outline;  // non-zero
};
ShadingImage shadingImage(const Shading& shading, const Matrix& toDevice, int x0, int y0, int x1, int y1);

}  // namespace sinew::paint
