// The vertex data of mesh shadings (ShadingType 4-7, PLRM 3rd ed. 4.9.3): from a DataSource array
// of numbers, or from bytes (a string or a file's contents) packed BitsPerCoordinate /
// BitsPerComponent / BitsPerFlag wide and mapped through Decode. Data left over after the last
// whole triangle or patch (missing vertices, a truncated string) is reported: Ghostscript raises
// rangecheck for it when it paints.
#pragma once

#include <cstdint>
#include <vector>

#include "paint/shading.h"

namespace sinew::paint {

struct MeshSource {
  bool packed = false;           // bytes, else numbers
  std::vector<double> numbers;
  std::vector<uint8_t> bytes;
  int bitsPerCoordinate = 8, bitsPerComponent = 8, bitsPerFlag = 8;
  std::vector<double> decode;    // xmin xmax ymin ymax, then a pair per vertex value
};

enum class MeshDecodeResult { Complete, LeftOver, TooMany };

// Fills `shading.triangles` (types 4, 5) or `shading.patches` (6, 7) from `source`;
// `verticesPerRow` is type 5's row length (at least 2). Stops after `maxElements` triangles or
// patches (TooMany when data is left then), or at data that makes no whole element (LeftOver).
MeshDecodeResult decodeMesh(Shading& shading, const MeshSource& source, int verticesPerRow, size_t maxElements);

// The Coons patch's interior control points (PDF 1.7, 8.7.4.5.8): the tensor-product patch with
// the same boundary.
void completeCoonsPatch(MeshPatch& patch);

}  // namespace sinew::paint
