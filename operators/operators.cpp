#include "operators/operators.h"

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
  registerErrorOperators(I);  // last: errordict procedures refer to operators defined above
}

}  // namespace sinew::operators
