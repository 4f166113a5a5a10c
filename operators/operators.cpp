#include "operators/operators.h"

#include "operators/font.h"
#include "operators/graphics_state.h"

namespace sinew::operators {

void registerAllOperators(Interpreter& I) {
  registerStackOperators(I);
  registerMathOperators(I);
  registerRelationalOperators(I);
  registerGenericOperators(I);
  registerArrayOperators(I);
  registerDictOperators(I);
  registerStringOperators(I);
  registerControlOperators(I);
  registerTypeOperators(I);
  registerVmOperators(I);
  registerFileOperators(I);
  registerFilterOperators(I);
  registerMiscOperators(I);
  registerGraphicsStateOperators(I);  // first of the graphics families: installs the GraphicsContext
  registerMatrixOperators(I);
  registerPathOperators(I);
  registerUserPathOperators(I);
  registerPaintOperators(I);
  registerDeviceOperators(I);
  registerPatternOperators(I);
  registerFontOperators(I);
  registerSkeletalOperators(I);
  registerErrorOperators(I);  // last: errordict procedures refer to operators defined above
}

}  // namespace sinew::operators
