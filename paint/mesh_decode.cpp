#include "paint/mesh_decode.h"

#include <cmath>

#include "paint/bit_reader.h"

namespace sinew::paint {

namespace {

// Reads the data's values in order; each read fails (false) once the data is exhausted.
class MeshReader {
 public:
  MeshReader(const MeshSource& source, int values) : source_(source), values_(values), bits_(source.bytes) {}

  bool flag(int& out) {
    double v;
    if (source_.packed) {
      bits_.alignToByte();  // a flag starts a new byte (gs: shade_next_flag)
      uint32_t raw;
      if (!bits_.read(source_.bitsPerFlag, raw)) return false;
      out = static_cast<int>(raw);
      return true;
    }
    if (!number(v)) return false;
    out = v >= 0 && v <= 3 ? static_cast<int>(v) : -1;  // -1: no flag the decoders accept
    return true;
  }
  bool point(Point& p) {
    return decoded(source_.bitsPerCoordinate, 0, p.x) && decoded(source_.bitsPerCoordinate, 1, p.y);
  }
  bool values(float* out) {
    for (int i = 0; i < values_; ++i) {
      double v;
      if (!decoded(source_.bitsPerComponent, 2 + i, v)) return false;
      out[i] = static_cast<float>(v);
    }
    return true;
  }
  bool vertex(MeshVertex& v) { return point(v.point) && values(v.values); }
  // Whether data is left: a number, or a byte beyond the one being read.
  bool leftOver() const {
    return source_.packed ? bits_.hasByteLeft() : next_ < source_.numbers.size();
  }

 private:
  bool number(double& v) {
    if (next_ >= source_.numbers.size()) return false;
    v = source_.numbers[next_++];
    return true;
  }
  // The next value, through the Decode pair `pair` when packed.
  bool decoded(int count, int pair, double& out) {
    if (!source_.packed) return number(out);
    uint32_t raw;
    if (!bits_.read(count, raw)) return false;
    double lo = 0, hi = 1;
    if (2 * static_cast<size_t>(pair) + 1 < source_.decode.size()) lo = source_.decode[2 * pair], hi = source_.decode[2 * pair + 1];
    out = lo + raw * (hi - lo) / (std::ldexp(1.0, count) - 1);
    return true;
  }

  const MeshSource& source_;
  int values_;
  MsbBitReader bits_;
  size_t next_ = 0;
};

// Type 4: each vertex has a flag; 0 starts a triangle, 1 and 2 continue from the last one's
// (b, c) and (a, c) edges. The decoders return false when the data ends inside an element or
// a flag is out of range (gs: rangecheck).
bool decodeFreeForm(Shading& s, MeshReader& in, size_t maxElements) {
  MeshVertex a, b, c;
  int f;
  bool started = false;
  while (s.triangles.size() / 3 < maxElements && in.flag(f)) {
    if (f < 0 || f > 2) return false;
    if (f == 0 || !started) {
      int ignored;
      if (!in.vertex(a) || !in.flag(ignored) || !in.vertex(b) || !in.flag(ignored) || !in.vertex(c)) return false;
      started = true;
    } else {
      MeshVertex d;
      if (!in.vertex(d)) return false;
      if (f == 1) a = b;
      b = c;
      c = d;
    }
    s.triangles.insert(s.triangles.end(), {a, b, c});
  }
  return true;
}

// Type 5: rows of `perRow` vertices; each pair of rows makes 2 (perRow - 1) triangles.
bool decodeLattice(Shading& s, MeshReader& in, int perRow, size_t maxElements) {
  std::vector<MeshVertex> above, row(static_cast<size_t>(perRow));
  while (s.triangles.size() / 3 < maxElements && in.leftOver()) {
    for (MeshVertex& v : row)
      if (!in.vertex(v)) return false;
    if (!above.empty()) {
      for (size_t i = 0; i + 1 < row.size(); ++i) {
        s.triangles.insert(s.triangles.end(), {above[i], above[i + 1], row[i]});
        s.triangles.insert(s.triangles.end(), {above[i + 1], row[i + 1], row[i]});
      }
    }
    above = row;
  }
  return true;
}

// The order in which a patch's points come in the data, as (i, j) of p[i][j]: the boundary
// from p00 round, then (type 7) the interior.
constexpr int kPatchOrder[16][2] = {{0, 0}, {0, 1}, {0, 2}, {0, 3}, {1, 3}, {2, 3}, {3, 3}, {3, 2},
                                    {3, 1}, {3, 0}, {2, 0}, {1, 0}, {1, 1}, {1, 2}, {2, 2}, {2, 1}};

Point& patchPoint(MeshPatch& p, int k) { return p.points[kPatchOrder[k][0]][kPatchOrder[k][1]]; }

// Types 6 and 7: a flag, then the points and the corner colours the flag does not take from the
// previous patch's edge (1: its D2 side, 2: D3, 3: D4).
bool decodePatches(Shading& s, MeshReader& in, size_t maxElements) {
  bool tensor = s.type == 7;
  int points = tensor ? 16 : 12;
  MeshPatch previous;
  bool started = false;
  int f;
  while (s.patches.size() < maxElements && in.flag(f)) {
    if (f < 0 || f > 3) return false;
    MeshPatch p;
    int first = 0, firstCorner = 0;
    if (f != 0 && started) {
      int edge = f == 1 ? 3 : f == 2 ? 6 : 9;
      for (int k = 0; k < 4; ++k) patchPoint(p, k) = patchPoint(previous, (edge + k) % 12);
      int corner = f;  // the edge from corner f to corner f + 1 (0-based: c00 c03 c33 c30)
      std::copy_n(previous.corners[corner], 4, p.corners[0]);
      std::copy_n(previous.corners[(corner + 1) % 4], 4, p.corners[1]);
      first = 4, firstCorner = 2;
    }
    for (int k = first; k < points; ++k)
      if (!in.point(patchPoint(p, k))) return false;
    for (int c = firstCorner; c < 4; ++c)
      if (!in.values(p.corners[c])) return false;
    if (!tensor) completeCoonsPatch(p);
    s.patches.push_back(p);
    previous = p;
    started = true;
  }
  return true;
}

}  // namespace

void completeCoonsPatch(MeshPatch& patch) {
  auto& p = patch.points;
  auto combine = [&](Point a, Point b1, Point b2, Point c1, Point c2, Point d1, Point d2, Point e) {
    return Point{(-4 * a.x + 6 * (b1.x + b2.x) - 2 * (c1.x + c2.x) + 3 * (d1.x + d2.x) - e.x) / 9,
                 (-4 * a.y + 6 * (b1.y + b2.y) - 2 * (c1.y + c2.y) + 3 * (d1.y + d2.y) - e.y) / 9};
  };
  p[1][1] = combine(p[0][0], p[0][1], p[1][0], p[0][3], p[3][0], p[3][1], p[1][3], p[3][3]);
  p[1][2] = combine(p[0][3], p[0][2], p[1][3], p[0][0], p[3][3], p[3][2], p[1][0], p[3][0]);
  p[2][1] = combine(p[3][0], p[3][1], p[2][0], p[3][3], p[0][0], p[0][1], p[2][3], p[0][3]);
  p[2][2] = combine(p[3][3], p[3][2], p[2][3], p[3][0], p[0][3], p[2][0], p[0][2], p[0][0]);
}

MeshDecodeResult decodeMesh(Shading& shading, const MeshSource& source, int verticesPerRow, size_t maxElements) {
  MeshReader in(source, shading.vertexValues());
  bool whole = shading.type == 4   ? decodeFreeForm(shading, in, maxElements)
               : shading.type == 5 ? decodeLattice(shading, in, verticesPerRow, maxElements)
                                   : decodePatches(shading, in, maxElements);
  if (!whole) return MeshDecodeResult::LeftOver;
  return in.leftOver() ? MeshDecodeResult::TooMany : MeshDecodeResult::Complete;
}

}  // namespace sinew::paint
