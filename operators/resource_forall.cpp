// The loop of resourceforall (PLRM 3.9): the matching keys are collected first, then `forall`
// runs the procedure over them (so `exit` works as in Ghostscript, whose resourceforall is a
// forall too), each name copied into the scratch string as the procedure is called.
#include <string>
#include <string_view>

#include "operators/internal.h"
#include "operators/resource.h"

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

}  // namespace

// template proc scratch (keys) -
void forallMatchingKeys(Interpreter& I, const std::vector<Object>& keys) {
  Object scratch = I.operand(0), proc = I.operand(1), pattern = I.operand(2);
  if (pattern.type != Type::String || scratch.type != Type::String || !proc.isProcedure())
    throwError(ErrorCode::typecheck);
  checkWritable(scratch);
  std::vector<Object> matching;
  for (const Object& key : keys) {
    std::string integerText;
    std::string_view text;
    if (key.type == Type::Name) text = I.vm.names.text(key.name);
    else if (key.type == Type::String) text = stringView(key);
    else if (key.type == Type::Integer) text = integerText = std::to_string(key.integer);
    else continue;
    if (!matchesTemplate(stringView(pattern), text)) continue;
    if (key.type == Type::Integer) {
      matching.push_back(key);
      continue;
    }
    if (text.size() > scratch.size) throwError(ErrorCode::rangecheck);
    matching.push_back(I.vm.newString(text));
  }
  Object list = I.vm.newArray(matching.size());
  for (size_t i = 0; i < matching.size(); ++i) arrayData(list)[i] = matching[i];
  // { dup type /stringtype eq { scratch copy } if proc exec }, run by forall over the keys
  Object copy = I.vm.newArray(2);
  arrayData(copy)[0] = scratch;
  arrayData(copy)[1] = I.operatorObject("copy");
  copy.setExecutable(true);
  Object body = I.vm.newArray(8);
  Object* b = arrayData(body);
  b[0] = I.operatorObject("dup");
  b[1] = I.operatorObject("type");
  b[2] = I.vm.name("stringtype");
  b[3] = I.operatorObject("eq");
  b[4] = copy;
  b[5] = I.operatorObject("if");
  b[6] = proc;
  b[7] = I.operatorObject("exec");
  body.setExecutable(true);
  I.pop(3);
  I.push(list);
  I.push(body);
  I.pushExec(I.operatorObject("forall"));
}

}  // namespace sinew::operators
