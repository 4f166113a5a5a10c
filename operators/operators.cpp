#include "operators/operators.h"

#include "operators/font.h"
#include "operators/graphics_state.h"
#include "operators/internal.h"
#include "operators/resource.h"

namespace sinew::operators {

Object registerInternal(Interpreter& I, InternalOp slot, const char* name, interp::OperatorFn fn,
                        interp::MarkerKind marker, interp::OperatorFn cleanup) {
  interp::OperatorId id = I.registerOperator(name, fn, marker, cleanup);
  I.setInternalOperator(static_cast<size_t>(slot), id);
  return Object::makeOperator(id);
}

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
  registerEpsOperators(I);
  registerMiscOperators(I);
  registerGsSystemdictOperators(I);
  registerResourceOperators(I);  // before the families that define instances
  registerGraphicsStateOperators(I);  // first of the graphics families: installs the GraphicsContext
  registerMatrixOperators(I);
  registerPathOperators(I);
  registerUserPathOperators(I);
  registerPaintOperators(I);
  registerDeviceOperators(I);
  registerPatternOperators(I);
  registerShadingOperators(I);
  registerFontOperators(I);
  registerSkeletalOperators(I);
  registerErrorOperators(I);  // last: errordict procedures refer to operators defined above
}

}  // namespace sinew::operators
