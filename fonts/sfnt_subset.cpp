#include "fonts/sfnt_subset.h"

#include <hb-subset.h>

#include <memory>

namespace sinew::fonts {

namespace {

struct HbDeleter {
  void operator()(hb_blob_t* b) const { hb_blob_destroy(b); }
  void operator()(hb_face_t* f) const { hb_face_destroy(f); }
  void operator()(hb_subset_input_t* i) const { hb_subset_input_destroy(i); }
};
template <class T>
using HbPointer = std::unique_ptr<T, HbDeleter>;

HbPointer<hb_face_t> faceOf(const std::vector<uint8_t>& sfnt) {
  HbPointer<hb_blob_t> blob(hb_blob_create(reinterpret_cast<const char*>(sfnt.data()),
                                           static_cast<unsigned>(sfnt.size()), HB_MEMORY_MODE_READONLY,
                                           nullptr, nullptr));
  return HbPointer<hb_face_t>(hb_face_create(blob.get(), 0));
}

std::vector<uint8_t> bytesOf(hb_blob_t* blob) {
  unsigned length = 0;
  const char* data = hb_blob_get_data(blob, &length);
  return std::vector<uint8_t>(data, data + length);
}

}  // namespace

std::optional<std::vector<uint8_t>> subsetSfnt(const std::vector<uint8_t>& sfnt, const std::set<unsigned>& glyphs) {
  HbPointer<hb_face_t> face = faceOf(sfnt);
  if (hb_face_get_glyph_count(face.get()) == 0) return std::nullopt;
  HbPointer<hb_subset_input_t> input(hb_subset_input_create_or_fail());
  if (!input) return std::nullopt;
  hb_set_t* glyphSet = hb_subset_input_glyph_set(input.get());
  for (unsigned glyph : glyphs) hb_set_add(glyphSet, glyph);
  // Glyph names and layout tables serve no PDF reader; the indexes must stay.
  hb_subset_input_set_flags(input.get(), HB_SUBSET_FLAGS_RETAIN_GIDS);
  for (hb_tag_t table : {HB_TAG('G', 'S', 'U', 'B'), HB_TAG('G', 'P', 'O', 'S'), HB_TAG('G', 'D', 'E', 'F')})
    hb_set_add(hb_subset_input_set(input.get(), HB_SUBSET_SETS_DROP_TABLE_TAG), table);
  HbPointer<hb_face_t> subset(hb_subset_or_fail(face.get(), input.get()));
  if (!subset) return std::nullopt;
  HbPointer<hb_blob_t> blob(hb_face_reference_blob(subset.get()));
  std::vector<uint8_t> bytes = bytesOf(blob.get());
  if (bytes.empty()) return std::nullopt;
  return bytes;
}

}  // namespace sinew::fonts
