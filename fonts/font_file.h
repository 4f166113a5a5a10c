// A Type 1 font file loaded with FreeType: its FontInfo, metrics, built-in encoding and glyph
// outlines in glyph space (1000 units per em for Type 1), unhinted and unscaled.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "graphics/path.h"

namespace sinew::fonts {

struct FontInfo {
  std::string fontName;    // FontName, e.g. "NimbusSans-Regular"
  std::string familyName;  // FontInfo entries
  std::string fullName;
  std::string weight;
  double italicAngle = 0;
  bool isFixedPitch = false;
  double underlinePosition = 0;
  double underlineThickness = 0;
  // FontBBox in glyph units: llx lly urx ury.
  double bboxLeft = 0, bboxBottom = 0, bboxRight = 0, bboxTop = 0;
  // FontMatrix: glyph space -> text space, [0.001 0 0 0.001 0 0] for ordinary Type 1 fonts.
  graphics::Matrix fontMatrix{0.001, 0, 0, 0.001, 0, 0};
};

struct Glyph {
  graphics::Path outline;  // glyph space; Type 1 outlines are all lines and cubics
  // Glyph units. FreeType gives whole units; for a FontMatrix other than [k 0 0 k 0 0] outline
  // and width come back from FreeType's rounded transformed values, so within half a unit.
  // FreeType reports horizontal advances only: an sbw's vertical wy is not available here.
  double advanceX = 0;
};

class FontFile;
struct FontLoadResult {
  std::shared_ptr<const FontFile> font;  // null on failure
  std::string error;                     // why, when font is null
};

// Not thread-safe: loading a glyph uses the FreeType face. Share a FontFile between threads only
// with a lock, or open one per thread.
class FontFile {
 public:
  static FontLoadResult open(const std::string& path);
  // Loads from a copy of `bytes` (PFA or PFB); FreeType needs them for the font's lifetime.
  static FontLoadResult fromMemory(std::vector<uint8_t> bytes);

  ~FontFile();
  FontFile(const FontFile&) = delete;
  FontFile& operator=(const FontFile&) = delete;

  const FontInfo& info() const { return info_; }
  // The font's own Encoding: 256 glyph names, ".notdef" where nothing is encoded.
  const std::array<std::string, 256>& builtinEncoding() const { return encoding_; }
  // The keys of CharStrings, in the font's order.
  const std::vector<std::string>& glyphNames() const { return glyphNames_; }
  bool hasGlyph(std::string_view name) const;

  // The glyph's outline and width; a name the font lacks gives its .notdef glyph (an empty
  // outline in most fonts), and an empty zero-width glyph if it lacks that too.
  Glyph loadGlyph(std::string_view name) const;

  // The font program as it was read (PFA or PFB bytes).
  const std::vector<uint8_t>& program() const;

  // Distinct for every font loaded in this process, so caches can key on it.
  uint64_t id() const { return id_; }

 private:
  struct FreeTypeHandles;
  explicit FontFile(std::unique_ptr<FreeTypeHandles> handles);
  static FontLoadResult finishLoading(std::unique_ptr<FreeTypeHandles> handles, int error);
  void readInfo();
  void readFontMatrix(std::string_view clearText);
  void prepareUndoingFreeTypeTransform();
  void readEncoding();
  void readGlyphNames();
  std::optional<unsigned> glyphIndex(std::string_view name) const;

  std::unique_ptr<FreeTypeHandles> handles_;
  uint64_t id_;
  FontInfo info_;
  std::array<std::string, 256> encoding_;
  std::vector<std::string> glyphNames_;
  std::unordered_map<std::string, unsigned> glyphIndexByName_;
  std::optional<graphics::Matrix> freeTypeTransform_;  // set when FreeType's is not the identity
  graphics::Matrix undoFreeTypeTransform_;
};

// Glyphs by (font, glyph name), shared so that every show of a glyph reuses one outline.
// Not thread-safe. When it holds `capacity` glyphs it starts over empty, which keeps memory
// bounded and results independent of the order of lookups.
class GlyphCache {
 public:
  explicit GlyphCache(size_t capacity = 4096) : capacity_(capacity) {}

  std::shared_ptr<const Glyph> get(const FontFile& font, std::string_view glyphName);
  size_t size() const { return glyphs_.size(); }
  void clear() { glyphs_.clear(); }

 private:
  struct KeyHash {
    size_t operator()(const std::pair<uint64_t, std::string>& key) const {
      return std::hash<std::string>{}(key.second) ^ (std::hash<uint64_t>{}(key.first) * 31);
    }
  };
  size_t capacity_;
  std::unordered_map<std::pair<uint64_t, std::string>, std::shared_ptr<const Glyph>, KeyHash>
      glyphs_;
};

}  // namespace sinew::fonts
