#include "fonts/cmap.h"

#include <gtest/gtest.h>

#include <vector>

namespace sinew::fonts {
namespace {

using Bytes = std::vector<uint8_t>;

DecodedCode decodeBytes(const CMap& m, Bytes b) { return m.decode(b); }

// The codespace of a Shift-JIS-like CMap: one-byte codes 00-80 and A0-DF, two-byte 8140-9FFC.
CMap mixedWidthCMap() {
  CMap m;
  EXPECT_EQ(m.addCodespaceRange(Bytes{0x00}, Bytes{0x80}), CMapStatus::Ok);
  EXPECT_EQ(m.addCodespaceRange(Bytes{0xA0}, Bytes{0xDF}), CMapStatus::Ok);
  EXPECT_EQ(m.addCodespaceRange(Bytes{0x81, 0x40}, Bytes{0x9F, 0xFC}), CMapStatus::Ok);
  EXPECT_EQ(m.addCidRange(Bytes{0x20}, Bytes{0x7E}, 1), CMapStatus::Ok);
  EXPECT_EQ(m.addCidRange(Bytes{0x81, 0x40}, Bytes{0x81, 0x4F}, 633), CMapStatus::Ok);
  return m;
}

TEST(CMap, CodesTakeTheLengthOfTheirCodespaceRange) {
  CMap m = mixedWidthCMap();
  DecodedCode a = decodeBytes(m, {0x41, 0x81});
  EXPECT_EQ(a.length, 1);
  EXPECT_EQ(a.cid, 0x41u - 0x20 + 1);
  DecodedCode k = decodeBytes(m, {0x81, 0x42, 0x41});
  EXPECT_EQ(k.length, 2);
  EXPECT_EQ(k.code, 0x8142u);
  EXPECT_EQ(k.cid, 635u);
}

TEST(CMap, CodespaceRangesAreMultiDimensional) {
  CMap m = mixedWidthCMap();
  // 81 20: the first byte is in 81-9F but the second is below 40: not a two-byte code.
  DecodedCode d = decodeBytes(m, {0x81, 0x20});
  EXPECT_EQ(d.length, 1);
  EXPECT_EQ(d.cid, 0u);
}

TEST(CMap, UnmappedCodesShowTheirNotdefCidOrZero) {
  CMap m = mixedWidthCMap();
  EXPECT_EQ(decodeBytes(m, {0x05}).cid, 0u);
  ASSERT_EQ(m.addNotdefRange(Bytes{0x00}, Bytes{0x1F}, 7), CMapStatus::Ok);
  EXPECT_EQ(decodeBytes(m, {0x05}).cid, 7u);
  EXPECT_EQ(decodeBytes(m, {0x41}).cid, 34u);  // a mapping wins over a notdef range
}

TEST(CMap, LaterMappingsWinAndOwnMappingsWinOverTheParents) {
  auto parent = std::make_shared<CMap>(mixedWidthCMap());
  parent->seal();
  CMap child;
  ASSERT_EQ(child.setParent(parent), CMapStatus::Ok);
  ASSERT_EQ(child.addCidRange(Bytes{0x41}, Bytes{0x41}, 500), CMapStatus::Ok);
  EXPECT_EQ(decodeBytes(child, {0x41}).cid, 500u);
  EXPECT_EQ(decodeBytes(child, {0x42}).cid, 35u);           // from the parent
  EXPECT_EQ(decodeBytes(child, {0x81, 0x41}).length, 2);    // the parent's codespace
  ASSERT_EQ(child.addCidRange(Bytes{0x41}, Bytes{0x42}, 900), CMapStatus::Ok);
  EXPECT_EQ(decodeBytes(child, {0x41}).cid, 900u);
}

TEST(CMap, BytesInNoRangeTakeTheShortestLength) {
  CMap m;
  ASSERT_EQ(m.addCodespaceRange(Bytes{0x00, 0x00}, Bytes{0x7F, 0xFF}), CMapStatus::Ok);
  DecodedCode d = decodeBytes(m, {0x90, 0x01, 0x02});
  EXPECT_EQ(d.length, 2);
  EXPECT_EQ(d.cid, 0u);
  DecodedCode cut = decodeBytes(m, {0x12});  // a two-byte code cut short by the string's end
  EXPECT_EQ(cut.length, 1);
  EXPECT_EQ(cut.cid, 0u);
}

TEST(CMap, UsefontSelectsTheDescendantOfLaterMappings) {
  CMap m;
  ASSERT_EQ(m.addCodespaceRange(Bytes{0x00}, Bytes{0xFF}), CMapStatus::Ok);
  ASSERT_EQ(m.addCidRange(Bytes{0x00}, Bytes{0x7F}, 0), CMapStatus::Ok);
  ASSERT_EQ(m.setCurrentFont(1), CMapStatus::Ok);
  ASSERT_EQ(m.addCidRange(Bytes{0x80}, Bytes{0xFF}, 0), CMapStatus::Ok);
  EXPECT_EQ(decodeBytes(m, {0x10}).font, 0);
  EXPECT_EQ(decodeBytes(m, {0x90}).font, 1);
  EXPECT_EQ(decodeBytes(m, {0x90}).cid, 0x10u);
}

TEST(CMap, MalformedRangesAreRefused) {
  CMap m;
  EXPECT_EQ(m.addCodespaceRange(Bytes{0x00}, Bytes{0x00, 0xFF}), CMapStatus::RangeCheck);
  EXPECT_EQ(m.addCodespaceRange(Bytes{}, Bytes{}), CMapStatus::RangeCheck);
  EXPECT_EQ(m.addCodespaceRange(Bytes{1, 2, 3, 4, 5}, Bytes{1, 2, 3, 4, 5}), CMapStatus::RangeCheck);
  EXPECT_EQ(m.addCodespaceRange(Bytes{0x90}, Bytes{0x10}), CMapStatus::RangeCheck);
  EXPECT_EQ(m.addCidRange(Bytes{0x90}, Bytes{0x10}, 0), CMapStatus::RangeCheck);
  EXPECT_EQ(m.addCidRange(Bytes{0x00}, Bytes{0x10}, -1), CMapStatus::RangeCheck);
  // A huge range is one entry, not millions; one whose CIDs overflow is refused.
  EXPECT_EQ(m.addCidRange(Bytes{0, 0, 0, 0}, Bytes{0, 0xFF, 0xFF, 0xFF}, 0), CMapStatus::Ok);
  EXPECT_EQ(m.addCidRange(Bytes{0, 0, 0, 0}, Bytes{0xFF, 0xFF, 0xFF, 0xFF}, 0), CMapStatus::RangeCheck);
  EXPECT_EQ(m.setCurrentFont(-1), CMapStatus::RangeCheck);
}

TEST(CMap, ASealedCMapNoLongerChanges) {
  CMap m;
  m.seal();
  EXPECT_EQ(m.addCodespaceRange(Bytes{0x00}, Bytes{0xFF}), CMapStatus::Sealed);
  EXPECT_EQ(m.addCidRange(Bytes{0x00}, Bytes{0xFF}, 0), CMapStatus::Sealed);
  EXPECT_EQ(m.setParent(nullptr), CMapStatus::Sealed);
}

TEST(CMap, UsecmapChainsAreBounded) {
  std::shared_ptr<const CMap> chain;
  CMapStatus status = CMapStatus::Ok;
  int links = 0;
  while (status == CMapStatus::Ok && links < 100) {
    auto next = std::make_shared<CMap>();
    status = next->setParent(chain);
    next->seal();
    chain = next;
    ++links;
  }
  EXPECT_EQ(status, CMapStatus::LimitCheck);
  EXPECT_EQ(links, kMaxCMapParents + 2);
}

TEST(CMap, IdentityMapsTwoByteCodesToTheirValue) {
  auto id = identityCMap();
  DecodedCode d = id->decode(Bytes{0x12, 0x34});
  EXPECT_EQ(d.length, 2);
  EXPECT_EQ(d.cid, 0x1234u);
  EXPECT_TRUE(id->sealed());
}

}  // namespace
}  // namespace sinew::fonts
