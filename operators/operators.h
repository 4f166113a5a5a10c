// The operator families. Each family's file ends with its table and one function that installs
// it, as Lua's libraries do; registerAllOperators is the one central list.
#pragma once

namespace sinew::interp { class Interpreter; }

namespace sinew::operators {

using interp::Interpreter;

void registerStackOperators(Interpreter&);
void registerMathOperators(Interpreter&);
void registerRelationalOperators(Interpreter&);
void registerGenericOperators(Interpreter&);
void registerArrayOperators(Interpreter&);
void registerDictOperators(Interpreter&);
void registerStringOperators(Interpreter&);
void registerControlOperators(Interpreter&);
void registerTypeOperators(Interpreter&);
void registerVmOperators(Interpreter&);
void registerFileOperators(Interpreter&);
void registerFilterOperators(Interpreter&);
void registerEpsOperators(Interpreter&);
void registerMiscOperators(Interpreter&);
void registerGsSystemdictOperators(Interpreter&);  // gs_systemdict.cpp
void registerErrorOperators(Interpreter&);
void registerSkeletalOperators(Interpreter&);
// --draft: every skeletal stroke is drawn as its deformed reference rectangle.
void setSkeletalDraft(Interpreter&, bool draft);

void registerAllOperators(Interpreter&);

}  // namespace sinew::operators
