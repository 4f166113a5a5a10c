// The picture a definition shows at aspect factor k: examples blended at k (§4, higher order),
// then anchored regions squeezed back to their own proportions (§4, zeroth order). With both,
// the anchors decide inside their regions and the examples elsewhere.
#pragma once

#include "skeletal/stroke_definition.h"

namespace sinew::skeletal {

struct EffectivePicture {
  Picture picture;
  // The blended picture lives in a box whose backbone is this many times the definition's.
  double backboneScale = 1;
};

// When the definition has neither examples nor anchors that act at this k, `usesBase` is true
// and the caller uses definition.picture as it is (no copy of a large picture).
struct EffectivePictureResult {
  bool usesBase = true;
  EffectivePicture effective;
};

EffectivePictureResult effectivePicture(const StrokeDefinition& definition, double k);

}  // namespace sinew::skeletal
