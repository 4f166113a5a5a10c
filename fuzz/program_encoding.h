// The input format of the operator-program fuzzer (program_fuzzer.cpp): a program as a list of
// objects, each picked by index rather than spelled, so that every operator is reachable -
// systemdict's and the internal continuations (%for_pos_int_continue...) that copies of the
// execution stack can hand out, executed out of place - and most inputs do something.
//
// Each object starts with a tag byte:
//   0x00-0x7f t, b   the operator with id ((t << 8) | b) % count, executable
//   0x80-0x8f        the integer tag - 0x84 (-4 .. 11)
//   0x90 b0..b3      a 32-bit integer, little-endian
//   0x91 b0..b3      a 32-bit float, little-endian
//   0x92 n bytes...  a string of n (0..255) bytes
//   0x93 i / 0x94 i  the literal / executable name kNames[i % size] (shared by defining and use)
//   0x95 / 0x96      { and }: a procedure opens and closes (closed at the end if left open)
//   0x97 0x98 0x99   true, false, null
//   0x9a n           an array of n nulls;  0x9b n  an empty dictionary of capacity n
//   0x9c t, b        the operator picked as by 0x00-0x7f, as a literal name (for load, where)
//   others           skipped
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "interp/interpreter.h"

namespace sinew::fuzz {

enum ProgramTag : uint8_t {
  kTagSmallInteger = 0x80,  // 16 values
  kTagInteger = 0x90,
  kTagReal = 0x91,
  kTagString = 0x92,
  kTagLiteralName = 0x93,
  kTagExecutableName = 0x94,
  kTagOpen = 0x95,
  kTagClose = 0x96,
  kTagTrue = 0x97,
  kTagFalse = 0x98,
  kTagNull = 0x99,
  kTagArray = 0x9a,
  kTagDictionary = 0x9b,
  kTagOperatorName = 0x9c,
};

// The names programs may use: keys that operators look for, then general ones for a program's
// own definitions (seeds map every other name onto those).
inline constexpr std::string_view kNames[] = {
    "PageSize", "Picture", "Stroke", "Spacing", "FontType", "FontMatrix", "Encoding", "BuildChar",
    "BuildGlyph", "CharStrings", "Private", "FontName", "PaintType", "PatternType", "PaintProc",
    "BBox", "XStep", "YStep", "ImageType", "Width", "Height", "BitsPerComponent", "Decode",
    "DataSource", "ImageMatrix", "Filter", "DecodeParms", "ShadingType", "ColorSpace", "Function",
    "FunctionType", "Domain", "Range", "C0", "C1", "N", "Coords", "Helvetica", "Times-Roman",
    "Courier", "Symbol", "DeviceRGB", "DeviceGray", "DeviceCMYK", "Pattern", "Indexed",
    "Separation", "Font", "ProcSet", "Category", "Generic", "HWResolution", "a", "b", "c", "d",
    "e", "f", "g", "h", "i", "j", "k", "l", "m", "n", "o", "p"};
inline constexpr size_t kGeneralNames = 16;  // the last 16: "a" .. "p"

// Every registered operator, by id (internal ones too unless `withInternal` is false).
std::vector<interp::Object> programOperators(const interp::Interpreter& I, bool withInternal);

// The program `data` encodes, as an executable array; at most `maxObjects` objects are decoded.
interp::Object decodeProgram(interp::Interpreter& I, const std::vector<interp::Object>& operators,
                             std::span<const uint8_t> data, size_t maxObjects = 20000);

}  // namespace sinew::fuzz
