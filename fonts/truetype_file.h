// TrueType font files (.ttf) as Ghostscript turns them into Type 42 fonts when findfont finds
// one on the system (Resource/Init/gs_ttf.ps, .loadttfont): the file's bytes become the sfnts,
// the post table's glyph names the CharStrings, and the cmap gives each character code of the
// Encoding its glyph. This reads what that needs; it knows nothing of PostScript objects.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sinew::fonts {

struct TrueTypeFileFont {
  std::vector<uint8_t> sfnt;  // the whole file
  std::string postScriptName, familyName, fullName, notice, version;
  // In em units (font units / unitsPerEm), as a Type 42 FontMatrix [1 0 0 1 0 0] needs them.
  double bbox[4] = {0, 0, 0, 0};
  double italicAngle = 0, underlinePosition = 0, underlineThickness = 0;
  bool isFixedPitch = false;
  // By glyph index, the post table's names, made unique as gs makes them (a name met again,
  // and a glyph past the table's end, become "_<index>"). Empty when the font has no names.
  std::vector<std::string> glyphNames;
  // The glyph of each character code 0-255 through the cmap gs picks: the first Microsoft
  // (platform 3) subtable, else the first one; 0 (.notdef) where it maps none.
  std::array<unsigned, 256> codeGlyphs{};
  bool unicodeCmap = false;  // the subtable picked is Microsoft Unicode (3, 1)
};

// Reads a TrueType file (not a collection, not CFF outlines); nullopt with `error` set when it
// is not one FreeType can open.
std::optional<TrueTypeFileFont> readTrueTypeFile(const std::string& path, std::string& error);

// True when the file starts as a TrueType sfnt does (0x00010000 or 'true').
bool looksLikeTrueTypeFile(const std::string& path);

}  // namespace sinew::fonts
