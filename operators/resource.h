// Resources (PLRM 3.9), kept as Ghostscript's gs_res.ps keeps them: every category is a
// dictionary, an instance of the Category category, holding its /Category name, its
// /InstanceType and the five procedures (DefineResource, FindResource, ResourceStatus,
// UndefineResource, ResourceForAll) that the resource operators run with the category dictionary
// current. The built-in categories' procedures are operators (Generic ones here, the Font
// category's in font.cpp); a program may define a category of its own with procedures of its
// own. Instances defined in global VM live in the category's .Instances dictionary; those defined
// in local VM in a local dictionary per category, so that restore takes them back.
#pragma once

#include <string_view>

#include "interp/interpreter.h"

namespace sinew::operators {

// Checks (and may complete) an instance before DefineResource enters it; returns the instance.
using ResourceCheck = interp::Object (*)(interp::Interpreter&, const interp::Object& instance);

// The procedures of a category that has behaviour of its own (Font), as operators.
struct CategoryProcedures {
  interp::OperatorFn define, find, undefine, status, forall;
};

// Installs the resource directory with every standard category, and the resource operators.
// Runs before the families that define instances (fonts, CMaps, procedure sets).
void registerResourceOperators(interp::Interpreter&);

// Makes `name` a category with its own procedures (registered as operators, not in systemdict).
void defineSpecialCategory(interp::Interpreter&, std::string_view name, const CategoryProcedures& procedures);
// The check DefineResource runs on every new instance of the category (CMap, CIDFont).
void setResourceCheck(interp::Interpreter&, std::string_view category, ResourceCheck check);

// An instance of a Generic-style category, local instances first unless the VM is in global
// mode: nullptr when there is none (Font: see findFont).
const interp::Object* resourceInstance(interp::Interpreter&, const interp::Object& key, std::string_view category);
// The same; undefinedresource when there is none.
interp::Object findResourceInstance(interp::Interpreter&, const interp::Object& key, std::string_view category);
// Defines an instance without the category's checks, in the VM the allocation mode says.
void defineResourceInstance(interp::Interpreter&, std::string_view category, const interp::Object& key,
                            const interp::Object& instance);

// The part of resourceforall after the keys are known: runs `proc` over those that match
// `pattern` ('*', '?', '\'), each name copied into `scratch` as a string, other keys (integers)
// given as they are. Pops the four operands and pushes the loop (a forall, so `exit` works).
void forallMatchingKeys(interp::Interpreter&, const std::vector<interp::Object>& keys);

}  // namespace sinew::operators
