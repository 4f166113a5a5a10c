// Font programs opened through FreeType from bytes in memory, loaded by glyph index: the
// TrueType of a Type 42 or CIDFontType 2 font (SfntFace) and the CFF of a FontType 2 or
// CIDFontType 0 font (CffFace). They know nothing of PostScript objects; the operators map
// names and CIDs to glyph indexes with what the font dictionary says, or with these faces.
//
// Not thread-safe, as FontFile: loading a glyph uses the FreeType face.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "fonts/font_file.h"
#include "fonts/glyph_placement.h"
#include "graphics/path.h"

namespace sinew::fonts {

// The FreeType face both kinds share: its own library, the bytes it reads from, an id.
class MemoryFace {
 public:
  struct Handles;
  // `faceIndex` picks one font of a CFF FontSet. Null with `error` set when FreeType refuses.
  static std::unique_ptr<MemoryFace> open(std::vector<uint8_t> bytes, long faceIndex, std::string& error);
  ~MemoryFace();

  unsigned glyphCount() const;
  unsigned unitsPerEm() const;
  // Font units, unhinted and unscaled; an index out of range or a glyph FreeType cannot load
  // gives nullopt.
  std::optional<Glyph> loadUnscaled(unsigned glyphIndex) const;
  Handles& handles() const { return *handles_; }
  uint64_t id() const { return id_; }
  size_t programSize() const;  // the bytes FreeType reads from
  const std::vector<uint8_t>& program() const;

 private:
  explicit MemoryFace(std::unique_ptr<Handles> handles);
  std::unique_ptr<Handles> handles_;
  uint64_t id_;
};

// A TrueType sfnt (assembled by fonts/sfnt.h). Glyph space is that of a Type 42 font: the em
// is one unit, so outlines and advances are font units divided by unitsPerEm.
class SfntFace {
 public:
  struct Result {
    std::shared_ptr<const SfntFace> face;  // null on failure
    std::string error;
  };
  static Result fromMemory(std::vector<uint8_t> sfnt);

  unsigned glyphCount() const { return face_->glyphCount(); }
  unsigned unitsPerEm() const { return face_->unitsPerEm(); }
  uint64_t id() const { return face_->id(); }
  size_t programSize() const { return face_->programSize(); }
  // The TrueType program, for writers that embed it.
  const std::vector<uint8_t>& program() const { return face_->program(); }

  // The outline in glyph space (em = 1), unhinted, and the advance from hmtx. A glyph index out
  // of range gives glyph 0's outline, as Ghostscript draws .notdef for it.
  Glyph loadGlyph(unsigned glyphIndex) const;
  // The glyph as Ghostscript's FreeType bridge loads a TrueType glyph: scaled by FreeType at
  // `scaling` (from a GlyphPlacement of FontMatrix x CTM with this face's unitsPerEm) and hinted
  // by the font's own instructions. Device pixels relative to the origin, y down. Kept (up to
  // kScaledGlyphsKept, then started over) since hinting each shown glyph again is slow.
  const graphics::Path& loadScaledGlyph(unsigned glyphIndex, const FreeTypeScaling& scaling) const;

 private:
  struct ScaledKey {
    unsigned glyphIndex;
    FreeTypeScaling scaling;
    bool operator==(const ScaledKey& o) const;
  };
  struct ScaledKeyHash {
    size_t operator()(const ScaledKey& k) const;
  };
  static constexpr size_t kScaledGlyphsKept = 4096;

  explicit SfntFace(std::unique_ptr<MemoryFace> face) : face_(std::move(face)) {}
  unsigned checkedIndex(unsigned glyphIndex) const { return glyphIndex < glyphCount() ? glyphIndex : 0; }
  graphics::Path hintedGlyph(unsigned glyphIndex, const FreeTypeScaling& scaling) const;
  std::unique_ptr<MemoryFace> face_;
  mutable std::unordered_map<ScaledKey, graphics::Path, ScaledKeyHash> scaledGlyphs_;
};

// One font of a CFF FontSet (bare CFF data, as StartData reads it). Glyph space is the font's
// own units (1000 to the em for most fonts); FontMatrix maps it to text space.
class CffFace {
 public:
  struct Result {
    std::shared_ptr<const CffFace> face;
    std::string error;
  };
  // How many fonts the FontSet holds (0 if FreeType cannot read it).
  static long fontCount(const std::vector<uint8_t>& cff);
  static Result fromMemory(std::vector<uint8_t> cff, long fontIndex = 0);

  const FontInfo& info() const { return info_; }
  bool isCidKeyed() const { return cidKeyed_; }
  // CID-keyed fonts: the ROS of CIDSystemInfo (empty registry when FreeType finds none).
  struct CidSystemInfo {
    std::string registry, ordering;
    int supplement = 0;
  };
  CidSystemInfo cidSystemInfo() const;
  unsigned glyphCount() const { return face_->glyphCount(); }
  uint64_t id() const { return face_->id(); }
  size_t programSize() const { return face_->programSize(); }
  // Name-keyed fonts: the glyph names by index, and the font's Encoding (".notdef" where none).
  const std::vector<std::string>& glyphNames() const { return glyphNames_; }
  const std::array<std::string, 256>& builtinEncoding() const { return encoding_; }

  // By glyph index (the charset's order, for CID-keyed fonts too); an index out of range or a
  // bad charstring gives an empty glyph.
  Glyph loadGlyph(unsigned glyphIndex) const;
  // CID-keyed fonts: the glyph index of a CID through the charset (nullopt when absent).
  std::optional<unsigned> glyphIndexOfCid(unsigned cid) const;
  // By CID; a CID the font lacks gives CID 0's glyph.
  Glyph loadGlyphByCid(unsigned cid) const;

 private:
  explicit CffFace(std::unique_ptr<MemoryFace> face) : face_(std::move(face)) {}
  void readInfo();
  void readGlyphNamesAndEncoding();
  void readCidMap();
  std::unique_ptr<MemoryFace> face_;
  FontInfo info_;
  bool cidKeyed_ = false;
  std::vector<std::string> glyphNames_;
  std::array<std::string, 256> encoding_;
  std::unordered_map<unsigned, unsigned> glyphIndexByCid_, cidByGlyphIndex_;
};

}  // namespace sinew::fonts
