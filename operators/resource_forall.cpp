// resourceforall (PLRM 3.9): the instances of a resource category whose names match a template.
// The matching keys are collected first, then `forall` runs the procedure over them (so `exit`
// works as in Ghostscript, whose resourceforall is a forall too), each key copied into the
// scratch string as the procedure is called. Font is FontDirectory; other categories are their
// dictionaries in the resource directory (CMap, CIDFont, Encoding, ProcSet, defined ones).
#include "operators/resource_forall.h"

#include <string_view>

#include "interp/dict.h"
#include "operators/font_internal.h"
#include "operators/internal.h"

namespace sinew::operators {

using namespace interp;

namespace {

// Template matching: '*' any run of characters, '?' one character, '\' quotes the next.
bool matchesTemplate(std::string_view pattern, std::string_view text) {
  size_t p = 0, t = 0, starP = std::string_view::npos, starT = 0;
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      starP = p++;
      starT = t;
      continue;
    }
    if (p < pattern.size()) {
      bool quoted = pattern[p] == '\\' && p + 1 < pattern.size();
      char want = quoted ? pattern[p + 1] : pattern[p];
      if ((!quoted && want == '?') || want == text[t]) {
        p += quoted ? 2 : 1;
        ++t;
        continue;
      }
    }
    if (starP == std::string_view::npos) return false;
    p = starP + 1;  // let the last '*' take one more character
    t = ++starT;
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

std::string_view keyText(Interpreter& I, const Object& key) {
  if (key.type == Type::Name) return I.vm.names.text(key.name);
  if (key.type == Type::String) return stringView(key);
  return {};
}

// template proc scratch category resourceforall -
void opResourceforall(Interpreter& I) {
  Object category = I.operand(0), scratch = I.operand(1), proc = I.operand(2), pattern = I.operand(3);
  if (category.type != Type::Name || pattern.type != Type::String || scratch.type != Type::String)
    throwError(ErrorCode::typecheck);
  if (!proc.isProcedure()) throwError(ErrorCode::typecheck);
  checkWritable(scratch);
  bool fonts = I.vm.names.text(category.name) == "Font";
  Object d = fonts ? fontsOf(I).fontDirectory : categoryDict(I, category);
  std::vector<Object> keys;
  for (const auto& e : d.dict->entries) {
    std::string_view k = keyText(I, e.key);
    if (!e.live || k.empty() || !matchesTemplate(stringView(pattern), k)) continue;
    if (k.size() > scratch.size) throwError(ErrorCode::rangecheck);
    keys.push_back(I.vm.newString(k));
  }
  Object list = I.vm.newArray(keys.size());
  for (size_t i = 0; i < keys.size(); ++i) arrayData(list)[i] = keys[i];
  // { scratch copy proc }, run by forall over the keys
  Object body = I.vm.newArray(4);
  Object* b = arrayData(body);
  b[0] = scratch;
  b[1] = I.operatorObject("copy");
  b[2] = proc;
  b[3] = I.operatorObject("exec");
  body.setExecutable(true);
  I.pop(4);
  I.push(list);
  I.push(body);
  I.pushExec(I.operatorObject("forall"));
}

const OperatorDef kResourceForallOperators[] = {
    {"resourceforall", opResourceforall, 4},
};

}  // namespace

void registerResourceForall(Interpreter& I) { I.registerOperators(kResourceForallOperators); }

}  // namespace sinew::operators
