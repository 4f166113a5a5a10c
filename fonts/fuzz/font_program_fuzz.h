// What the font-program fuzzers run on one input, shared with the test that replays their
// seeds and findings (fonts/tests/fuzz_regressions_test.cpp).
//
// fuzzSfnt: Type 42 reassembly and TrueType loading. The first byte says how the rest is cut:
// its low 4 bits into how many sfnts strings (each given an odd padding byte when bit 4 is
// set), bit 5 whether the last quarter becomes a GlyphDirectory of 16-byte glyphs. The face
// FreeType opens from the result loads a few glyphs unscaled and at a gs scaling, as show does.
//
// fuzzCff: bare CFF data as StartData hands it over, every font of the FontSet opened (at most
// 4) and a few glyphs loaded by index, name-keyed or by CID.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fonts/glyph_placement.h"
#include "fonts/memory_face.h"
#include "fonts/sfnt.h"

namespace sinew::fonts {

inline void fuzzSfnt(const uint8_t* data, size_t size) {
  if (size < 1) return;
  uint8_t mode = data[0];
  std::span<const uint8_t> input(data + 1, size - 1);
  std::optional<GlyphDirectoryData> glyphs;
  if (mode & 0x20) {
    size_t directorySize = input.size() / 4;
    std::span<const uint8_t> directory = input.last(directorySize);
    input = input.first(input.size() - directorySize);
    glyphs.emplace();
    for (size_t at = 0; at < directory.size(); at += 16)
      glyphs->push_back(directory.subspan(at, std::min<size_t>(16, directory.size() - at)));
  }
  size_t pieces = (mode & 0x0f) + 1;
  std::vector<std::vector<uint8_t>> strings;
  size_t step = input.size() / pieces + 1;
  for (size_t at = 0; at < input.size(); at += step) {
    strings.emplace_back(input.begin() + at, input.begin() + std::min(input.size(), at + step));
    if ((mode & 0x10) && strings.back().size() % 2 == 0) strings.back().push_back(0);
  }
  std::vector<std::span<const uint8_t>> spans(strings.begin(), strings.end());
  SfntAssembly sfnt = assembleType42(spans, glyphs);
  if (sfnt.bytes.empty()) return;
  SfntFace::Result face = SfntFace::fromMemory(std::move(sfnt.bytes));
  if (!face.face) return;
  GlyphPlacement placement(sinew::graphics::Matrix{25, 0, 5, -25, 0, 0}, 150, 150, face.face->unitsPerEm());
  for (unsigned gid = 0; gid < 4; ++gid) {
    face.face->loadGlyph(gid);
    face.face->loadScaledGlyph(gid, placement.scaling());
  }
}

inline void fuzzCff(const uint8_t* data, size_t size) {
  std::vector<uint8_t> cff(data, data + size);
  long count = std::min<long>(CffFace::fontCount(cff), 4);
  for (long i = 0; i < count; ++i) {
    CffFace::Result face = CffFace::fromMemory(cff, i);
    if (!face.face) continue;
    for (unsigned gid = 0; gid < 8; ++gid) {
      face.face->loadGlyph(gid);
      face.face->loadGlyphByCid(gid);
    }
  }
}

}  // namespace sinew::fonts
