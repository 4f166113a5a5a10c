// CMaps: codespace ranges and code -> CID mappings (fonts/cmap.h).
#include "fonts/cmap.h"

#include <algorithm>

namespace sinew::fonts {

namespace {

bool validEnds(std::span<const uint8_t> low, std::span<const uint8_t> high) {
  return !low.empty() && low.size() == high.size() && low.size() <= kMaxCodeLength;
}

uint32_t bigEndian(std::span<const uint8_t> bytes) {
  uint32_t v = 0;
  for (uint8_t b : bytes) v = (v << 8) | b;
  return v;
}

}  // namespace

bool CMap::CodespaceRange::contains(std::span<const uint8_t> code) const {
  for (size_t i = 0; i < length; ++i)
    if (code[i] < low[i] || code[i] > high[i]) return false;
  return true;
}

CMapStatus CMap::addCodespaceRange(std::span<const uint8_t> low, std::span<const uint8_t> high) {
  if (sealed_) return CMapStatus::Sealed;
  if (!validEnds(low, high)) return CMapStatus::RangeCheck;
  if (rangeCount() >= kMaxCMapRanges) return CMapStatus::LimitCheck;
  CodespaceRange r{static_cast<uint8_t>(low.size()), {}, {}};
  for (size_t i = 0; i < low.size(); ++i) {
    if (low[i] > high[i]) return CMapStatus::RangeCheck;
    r.low[i] = low[i];
    r.high[i] = high[i];
  }
  codespace_.push_back(r);
  return CMapStatus::Ok;
}

CMapStatus CMap::addMapping(std::vector<Mapping>& table, std::span<const uint8_t> low,
                            std::span<const uint8_t> high, int64_t cid) {
  if (sealed_) return CMapStatus::Sealed;
  if (!validEnds(low, high) || cid < 0) return CMapStatus::RangeCheck;
  uint32_t lo = bigEndian(low), hi = bigEndian(high);
  if (lo > hi || cid > kMaxCid || hi - lo > kMaxCid - cid) return CMapStatus::RangeCheck;
  if (rangeCount() >= kMaxCMapRanges) return CMapStatus::LimitCheck;
  table.push_back({static_cast<uint8_t>(low.size()), lo, hi, static_cast<uint32_t>(cid), currentFont_});
  return CMapStatus::Ok;
}

CMapStatus CMap::addCidRange(std::span<const uint8_t> low, std::span<const uint8_t> high, int64_t firstCid) {
  return addMapping(mappings_, low, high, firstCid);
}

CMapStatus CMap::addNotdefRange(std::span<const uint8_t> low, std::span<const uint8_t> high, int64_t cid) {
  return addMapping(notdefs_, low, high, cid);
}

CMapStatus CMap::setCurrentFont(int64_t font) {
  if (sealed_) return CMapStatus::Sealed;
  if (font < 0 || font > 0xFFFF) return CMapStatus::RangeCheck;
  currentFont_ = static_cast<int>(font);
  return CMapStatus::Ok;
}

CMapStatus CMap::setParent(std::shared_ptr<const CMap> parent) {
  if (sealed_) return CMapStatus::Sealed;
  // A parent is sealed, so it cannot come to use this CMap: chains are finite, only long.
  if (parent && parent->depth_ + 1 > kMaxCMapParents) return CMapStatus::LimitCheck;
  depth_ = parent ? parent->depth_ + 1 : 0;
  parent_ = std::move(parent);
  return CMapStatus::Ok;
}

int CMap::codeLength(std::span<const uint8_t> bytes) const {
  for (int length = 1; length <= kMaxCodeLength && static_cast<size_t>(length) <= bytes.size(); ++length) {
    std::span<const uint8_t> code = bytes.first(static_cast<size_t>(length));
    for (const CMap* m = this; m; m = m->parent_.get())
      for (const CodespaceRange& r : m->codespace_)
        if (r.length == length && r.contains(code)) return length;
  }
  return 0;
}

int CMap::shortestCodeLength() const {
  int shortest = 0;
  for (const CMap* m = this; m; m = m->parent_.get())
    for (const CodespaceRange& r : m->codespace_)
      if (shortest == 0 || r.length < shortest) shortest = r.length;
  return shortest == 0 ? 1 : shortest;
}

const CMap::Mapping* CMap::find(const std::vector<Mapping> CMap::*table, uint32_t code, int length) const {
  for (const CMap* m = this; m; m = m->parent_.get()) {
    const std::vector<Mapping>& ranges = m->*table;
    for (auto it = ranges.rbegin(); it != ranges.rend(); ++it)
      if (it->length == length && code >= it->low && code <= it->high) return &*it;
  }
  return nullptr;
}

DecodedCode CMap::decode(std::span<const uint8_t> bytes) const {
  DecodedCode d;
  int length = codeLength(bytes);
  if (length == 0) {  // no codespace range: the shortest length, CID 0
    d.length = static_cast<int>(std::min<size_t>(static_cast<size_t>(shortestCodeLength()), bytes.size()));
    d.code = bigEndian(bytes.first(static_cast<size_t>(d.length)));
    if (const Mapping* n = find(&CMap::notdefs_, d.code, d.length)) d.font = n->font;
    return d;
  }
  d.length = length;
  d.code = bigEndian(bytes.first(static_cast<size_t>(length)));
  if (const Mapping* m = find(&CMap::mappings_, d.code, length)) {
    d.cid = m->cid + (d.code - m->low);
    d.font = m->font;
  } else if (const Mapping* n = find(&CMap::notdefs_, d.code, length)) {
    d.cid = n->cid;
    d.font = n->font;
  }
  return d;
}

std::shared_ptr<const CMap> identityCMap() {
  auto m = std::make_shared<CMap>();
  const uint8_t low[2] = {0x00, 0x00}, high[2] = {0xFF, 0xFF};
  m->addCodespaceRange(low, high);
  m->addCidRange(low, high, 0);
  m->seal();
  return m;
}

}  // namespace sinew::fonts
