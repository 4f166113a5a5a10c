// String operators (PLRM 8.1 "String Operators"), with token for strings and files.
#include "interp/interpreter.h"
#include "interp/scanner.h"
#include "operators/internal.h"
#include "operators/operators.h"

namespace sinew::operators {

using namespace interp;

namespace {

// int string string
void opString(Interpreter& I) {
  int64_t n = I.integerOperand(0);
  if (n < 0) throwError(ErrorCode::rangecheck);
  if (n > 0x7FFFFFFF) throwError(ErrorCode::limitcheck);
  I.chargeWork(static_cast<size_t>(n) / 16);  // bytes: zeroing 16 costs about one object copy
  I.operand(0) = I.vm.newString(static_cast<size_t>(n));
}

Object sub(const Object& s, size_t start, size_t length) {
  Object o = s;
  o.offset += static_cast<uint32_t>(start);
  o.size = static_cast<uint32_t>(length);
  return o;
}

// string seek anchorsearch post match true | string false
void opAnchorsearch(Interpreter& I) {
  Object seek = I.stringOperand(0);
  Object s = I.stringOperand(1);
  checkReadable(seek);
  checkReadable(s);
  if (stringView(s).substr(0, seek.size) == stringView(seek)) {
    I.operand(1) = sub(s, seek.size, s.size - seek.size);
    I.operand(0) = sub(s, 0, seek.size);
    I.push(Object::makeBool(true));
  } else {
    I.pop();
    I.push(Object::makeBool(false));
  }
}

// string seek search post match pre true | string false
void opSearch(Interpreter& I) {
  Object seek = I.stringOperand(0);
  Object s = I.stringOperand(1);
  checkReadable(seek);
  checkReadable(s);
  size_t at = stringView(s).find(stringView(seek));
  if (at == std::string_view::npos) {
    I.pop();
    I.push(Object::makeBool(false));
    return;
  }
  size_t after = at + seek.size;
  I.operand(1) = sub(s, after, s.size - after);
  I.operand(0) = sub(s, at, seek.size);
  I.push(sub(s, 0, at));
  I.push(Object::makeBool(true));
}

ScannerContext scannerFor(Interpreter& I) {
  return ScannerContext{I.vm,
                        [&I](NameId id) -> std::optional<Object> {
                          const Object* v = I.lookupName(id);
                          return v ? std::optional<Object>(*v) : std::nullopt;
                        },
                        I.budgets.maxProcedureNesting, I.packing, &I.userNames};
}

// string token post any true | false ; file token any true | false
void opToken(Interpreter& I) {
  Object src = I.operand(0);
  ScannerContext ctx = scannerFor(I);
  Object tok;
  if (src.type == Type::String) {
    checkReadable(src);
    StringSource in(stringData(src), src.size);
    bool got = scanToken(ctx, in, tok);
    if (!got) {
      I.operand(0) = Object::makeBool(false);
      return;
    }
    size_t used = in.position();
    I.operand(0) = sub(src, used, src.size - used);
    I.push(tok);
    I.push(Object::makeBool(true));
  } else if (src.type == Type::File) {
    checkReadable(src);
    auto& stream = static_cast<FileStore*>(src.external)->stream;
    StreamSource in(*stream);
    bool got = scanToken(ctx, in, tok);
    I.pop();
    if (got) {
      I.push(tok);
      I.push(Object::makeBool(true));
    } else {
      I.push(Object::makeBool(false));
    }
  } else {
    throwError(ErrorCode::typecheck);
  }
}

using namespace operand;
const OperatorDef kStringOperators[] = {
    {"string", opString, 1, {Integer}},
    {"anchorsearch", opAnchorsearch, 2, {String, String}},
    {"search", opSearch, 2, {String, String}, CountFirst},
    {"token", opToken, 1, {String | File}},
};

}  // namespace

void registerStringOperators(Interpreter& I) { I.registerOperators(kStringOperators); }

}  // namespace sinew::operators
