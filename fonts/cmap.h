// CMaps (Adobe Technical Note 5099, PLRM 5.11.4): the map from the byte codes of a shown string
// to CIDs and descendant font numbers, as the `begincmap` ... `endcmap` resources of CID-keyed
// fonts describe it. This is the parsed form only; the PostScript side (the CIDInit procedure
// set, the CMap resource category) builds it through operators/cmap.cpp.
//
// A code is 1 to 4 bytes. The codespace ranges say which byte sequences are codes, and so how
// many bytes the next code takes: a range is a pair of equally long byte strings, and a code
// matches when each of its bytes lies between the corresponding bytes of the pair (a
// multi-dimensional range, as the note defines it). Mappings (cidrange, cidchar) give a CID for
// each code of a range, in order; notdef mappings give the CID used for a code that has no
// mapping; a mapping range holds the codes whose big-endian value lies between its ends, as
// PDF readers and Ghostscript read them. Mappings defined later win over earlier ones, the
// CMap's own over those of the CMap it uses (`usecmap`, held as a parent), and a code with no
// mapping anywhere is CID 0.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace sinew::fonts {

enum class CMapStatus {
  Ok,
  RangeCheck,  // bad code lengths, a low end above its high end, a negative CID
  LimitCheck,  // too many ranges, or a usecmap chain too deep
  Sealed,      // the CMap is complete (endcmap) and can no longer change
};

inline constexpr int kMaxCodeLength = 4;
inline constexpr size_t kMaxCMapRanges = 1u << 20;  // codespace, cid and notdef ranges together
inline constexpr int kMaxCMapParents = 16;          // usecmap chain length
inline constexpr uint32_t kMaxCid = 0xFFFFFF;

struct DecodedCode {
  uint32_t code = 0;   // the bytes, big-endian
  int length = 1;      // bytes consumed (at least 1, at most what was left)
  uint32_t cid = 0;
  int font = 0;        // the FDepVector index `usefont` selected for the mapping
};

class CMap {
 public:
  // `low` and `high` are the two byte strings of a range.
  CMapStatus addCodespaceRange(std::span<const uint8_t> low, std::span<const uint8_t> high);
  // Codes low..high map to CIDs firstCid, firstCid + 1, ... (the ranges of `begincidrange`;
  // `begincidchar` is a range of one code).
  CMapStatus addCidRange(std::span<const uint8_t> low, std::span<const uint8_t> high, int64_t firstCid);
  // Every code low..high that has no mapping shows CID `cid`.
  CMapStatus addNotdefRange(std::span<const uint8_t> low, std::span<const uint8_t> high, int64_t cid);
  // The descendant font that mappings defined from now on select (`usefont`).
  CMapStatus setCurrentFont(int64_t font);
  // The CMap this one is built on; its codespace and mappings are consulted after this one's.
  CMapStatus setParent(std::shared_ptr<const CMap> parent);
  void seal() { sealed_ = true; }
  bool sealed() const { return sealed_; }

  // Decodes the code at the start of `bytes` (not empty). Bytes that fall in no codespace range
  // take the length of the shortest range (one byte when there is no range) and show CID 0; a
  // code cut short by the end of the string takes what is left and shows CID 0 too.
  DecodedCode decode(std::span<const uint8_t> bytes) const;

  size_t rangeCount() const { return codespace_.size() + mappings_.size() + notdefs_.size(); }

 private:
  struct CodespaceRange {
    uint8_t length;
    uint8_t low[kMaxCodeLength];
    uint8_t high[kMaxCodeLength];
    bool contains(std::span<const uint8_t> code) const;  // code.size() == length
  };
  struct Mapping {
    uint8_t length;
    uint32_t low, high;  // big-endian code values
    uint32_t cid;        // of the low end
    int font;
  };
  CMapStatus addMapping(std::vector<Mapping>& table, std::span<const uint8_t> low,
                        std::span<const uint8_t> high, int64_t cid);
  int codeLength(std::span<const uint8_t> bytes) const;  // 0: in no codespace range
  int shortestCodeLength() const;
  // The mapping for `code` of `length` bytes in this CMap or its parents (own ones first).
  const Mapping* find(const std::vector<Mapping> CMap::*table, uint32_t code, int length) const;

  std::vector<CodespaceRange> codespace_;
  std::vector<Mapping> mappings_, notdefs_;
  std::shared_ptr<const CMap> parent_;
  int currentFont_ = 0;
  int depth_ = 0;  // parents below this one
  bool sealed_ = false;
};

// The predefined identity CMaps: two-byte codes 0000..FFFF map to CIDs 0..65535.
std::shared_ptr<const CMap> identityCMap();

}  // namespace sinew::fonts
