#include "fonts/sfnt.h"

#include <algorithm>

namespace sinew::fonts {

namespace {

constexpr uint32_t kGlyf = sfntTag("glyf");
constexpr uint32_t kLoca = sfntTag("loca");
constexpr uint32_t kHead = sfntTag("head");
constexpr uint32_t kMaxp = sfntTag("maxp");
constexpr size_t kHeaderSize = 12, kRecordSize = 16;
constexpr size_t kHeadIndexToLocFormat = 50;  // int16 in head
constexpr size_t kMaxpNumGlyphs = 4;          // uint16 in maxp
constexpr size_t kMaxGlyphs = 65535;

uint16_t read16(std::span<const uint8_t> b, size_t at) { return uint16_t((b[at] << 8) | b[at + 1]); }
uint32_t read32(std::span<const uint8_t> b, size_t at) {
  return (uint32_t(b[at]) << 24) | (uint32_t(b[at + 1]) << 16) | (uint32_t(b[at + 2]) << 8) | b[at + 3];
}
void write16(std::vector<uint8_t>& b, size_t at, uint32_t v) {
  b[at] = uint8_t(v >> 8);
  b[at + 1] = uint8_t(v);
}
void write32(std::vector<uint8_t>& b, size_t at, uint32_t v) {
  write16(b, at, v >> 16);
  write16(b, at + 2, v & 0xffff);
}
void append32(std::vector<uint8_t>& b, uint32_t v) {
  b.resize(b.size() + 4);
  write32(b, b.size() - 4, v);
}

bool fail(std::string* error, const char* why) {
  if (error) *error = why;
  return false;
}

// A table's bytes in the sfnt (readSfntDirectory has cut its extent to what there is).
std::span<const uint8_t> tableBytes(std::span<const uint8_t> sfnt, const SfntTable& t) {
  return sfnt.subspan(t.offset, t.length);
}

// Writes `tables` (tag, contents) as an sfnt: the directory sorted by tag, each table on a
// four-byte boundary. Checksums are left 0: FreeType does not check them.
std::vector<uint8_t> writeSfnt(uint32_t version, std::vector<std::pair<uint32_t, std::vector<uint8_t>>> tables) {
  std::sort(tables.begin(), tables.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  uint16_t count = static_cast<uint16_t>(tables.size());
  uint16_t power = 1, log2 = 0;
  while (power * 2u <= count) power = static_cast<uint16_t>(power * 2), ++log2;
  std::vector<uint8_t> out;
  append32(out, version);
  out.resize(kHeaderSize);
  write16(out, 4, count);
  write16(out, 6, power * 16u);
  write16(out, 8, log2);
  write16(out, 10, count * 16u - power * 16u);
  size_t offset = kHeaderSize + kRecordSize * count;
  for (const auto& [tag, data] : tables) {
    append32(out, tag);
    append32(out, 0);
    append32(out, static_cast<uint32_t>(offset));
    append32(out, static_cast<uint32_t>(data.size()));
    offset += (data.size() + 3) & ~size_t{3};
  }
  for (const auto& table : tables) {
    out.insert(out.end(), table.second.begin(), table.second.end());
    out.resize((out.size() + 3) & ~size_t{3});
  }
  return out;
}

}  // namespace

std::vector<uint8_t> joinSfntStrings(std::span<const std::span<const uint8_t>> strings) {
  std::vector<uint8_t> sfnt;
  for (std::span<const uint8_t> s : strings) sfnt.insert(sfnt.end(), s.begin(), s.begin() + (s.size() & ~size_t{1}));
  return sfnt;
}

const SfntTable* SfntDirectory::find(uint32_t tag) const {
  for (const SfntTable& t : tables)
    if (t.tag == tag) return &t;
  return nullptr;
}

std::optional<SfntDirectory> readSfntDirectory(std::span<const uint8_t> sfnt, std::string* error) {
  if (sfnt.size() < kHeaderSize) return fail(error, "sfnt shorter than its header"), std::nullopt;
  SfntDirectory directory;
  directory.version = read32(sfnt, 0);
  size_t count = read16(sfnt, 4);
  if (sfnt.size() < kHeaderSize + count * kRecordSize) return fail(error, "sfnt table directory cut short"), std::nullopt;
  for (size_t i = 0; i < count; ++i) {
    size_t at = kHeaderSize + i * kRecordSize;
    SfntTable t{read32(sfnt, at), read32(sfnt, at + 8), read32(sfnt, at + 12)};
    if (t.offset > sfnt.size()) return fail(error, "sfnt table starts past the end"), std::nullopt;
    t.length = static_cast<uint32_t>(std::min<size_t>(t.length, sfnt.size() - t.offset));
    directory.tables.push_back(t);
  }
  return directory;
}

std::optional<std::vector<uint8_t>> sfntWithGlyphDirectory(std::span<const uint8_t> sfnt,
                                                           const GlyphDirectoryData& glyphs,
                                                           std::string* error) {
  std::optional<SfntDirectory> directory = readSfntDirectory(sfnt, error);
  if (!directory) return std::nullopt;
  const SfntTable* head = directory->find(kHead);
  const SfntTable* maxp = directory->find(kMaxp);
  if (!head || head->length < kHeadIndexToLocFormat + 2) return fail(error, "sfnt without a head table"), std::nullopt;
  if (!maxp || maxp->length < kMaxpNumGlyphs + 2) return fail(error, "sfnt without a maxp table"), std::nullopt;
  if (glyphs.size() > kMaxGlyphs) return fail(error, "GlyphDirectory has more than 65535 glyphs"), std::nullopt;

  std::vector<std::pair<uint32_t, std::vector<uint8_t>>> tables;
  for (const SfntTable& t : directory->tables) {
    if (t.tag == kGlyf || t.tag == kLoca) continue;
    std::span<const uint8_t> data = tableBytes(sfnt, t);
    tables.emplace_back(t.tag, std::vector<uint8_t>(data.begin(), data.end()));
  }
  std::vector<uint8_t> glyf, loca;
  append32(loca, 0);
  for (const auto& glyph : glyphs) {
    if (glyph) glyf.insert(glyf.end(), glyph->begin(), glyph->end());
    append32(loca, static_cast<uint32_t>(glyf.size()));
  }
  for (auto& [tag, data] : tables) {
    if (tag == kHead) write16(data, kHeadIndexToLocFormat, 1);
    if (tag == kMaxp) {
      size_t numGlyphs = std::max<size_t>(read16(data, kMaxpNumGlyphs), glyphs.size());
      write16(data, kMaxpNumGlyphs, static_cast<uint32_t>(numGlyphs));
      // FreeType reads loca for numGlyphs glyphs: entries past the directory are empty.
      for (size_t i = glyphs.size(); i < numGlyphs; ++i) append32(loca, static_cast<uint32_t>(glyf.size()));
    }
  }
  tables.emplace_back(kGlyf, std::move(glyf));
  tables.emplace_back(kLoca, std::move(loca));
  return writeSfnt(directory->version, std::move(tables));
}

SfntAssembly assembleType42(std::span<const std::span<const uint8_t>> sfntsStrings,
                            const std::optional<GlyphDirectoryData>& glyphDirectory) {
  SfntAssembly result;
  std::vector<uint8_t> joined = joinSfntStrings(sfntsStrings);
  if (!glyphDirectory) {
    if (!readSfntDirectory(joined, &result.error)) return result;
    result.bytes = std::move(joined);
    return result;
  }
  if (auto rebuilt = sfntWithGlyphDirectory(joined, *glyphDirectory, &result.error)) result.bytes = std::move(*rebuilt);
  return result;
}

}  // namespace sinew::fonts
