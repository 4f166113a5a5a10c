// Every operator in systemdict, run on an empty operand stack: one that declares operands raises
// stackunderflow (from the dispatcher, before its body runs); one that declares none needs none,
// so it runs without error, or with the error it has for an empty stack's other reasons.
// testsuite/conformance/empty-stack.ps compares the same walk with Ghostscript.
#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <set>
#include <string>

#include "interp/interpreter.h"
#include "operators/operators.h"

namespace sinew::operators {
namespace {

using interp::ErrorCode;
using interp::Interpreter;
using interp::Object;

// The error an operator raises when run alone on an empty operand stack, or none.
std::optional<ErrorCode> runAlone(Interpreter& I, interp::OperatorId id) {
  I.operandStack().clear();
  I.execStack().clear();
  I.clearDictStack();
  try {
    I.execute(Object::makeOperator(id));
  } catch (const interp::PsError& e) {
    return e.code;
  }
  return std::nullopt;
}

TEST(OperatorSignatures, EmptyStackGivesStackunderflowWhereOperandsAreDeclared) {
  Interpreter I;
  registerAllOperators(I);
  // Operators without operands that end the job or print an error report are not run.
  const std::set<std::string> notRun = {"quit", "start", "stop", "handleerror", "showpage", "copypage"};
  // Operators without operands whose empty stack (or empty dictionary stack, or no current
  // point) is an error of another kind, as in Ghostscript.
  const std::map<std::string, ErrorCode> otherError = {
      {"]", ErrorCode::unmatchedmark},          {">>", ErrorCode::unmatchedmark},
      {"cleartomark", ErrorCode::unmatchedmark}, {"counttomark", ErrorCode::unmatchedmark},
      {"setucacheparams", ErrorCode::unmatchedmark}, {"setcacheparams", ErrorCode::unmatchedmark},
      {"end", ErrorCode::dictstackunderflow},
      {"exit", ErrorCode::invalidexit},         {"currentpoint", ErrorCode::nocurrentpoint},
      {"pathbbox", ErrorCode::nocurrentpoint},  {"setcharwidth", ErrorCode::undefined},
      {"setcachedevice", ErrorCode::undefined}, {"setcachedevice2", ErrorCode::undefined},
      // The CIDInit procedure set's range ends (begincmap, run earlier, made userdict a CMap).
      {"endcodespacerange", ErrorCode::unmatchedmark}, {"endcidrange", ErrorCode::unmatchedmark},
      {"endcidchar", ErrorCode::unmatchedmark},      {"endnotdefrange", ErrorCode::unmatchedmark},
      {"endnotdefchar", ErrorCode::unmatchedmark},   {"endbfchar", ErrorCode::unmatchedmark},
      {"endbfrange", ErrorCode::unmatchedmark},      {"endusematrix", ErrorCode::unmatchedmark},
  };
  size_t declaring = 0, notDeclaring = 0;
  for (interp::OperatorId id = 0; id < I.operatorCount(); ++id) {
    const interp::OperatorEntry& e = I.operatorEntry(id);
    if (e.name.empty() || e.name[0] == '%' || notRun.count(e.name)) continue;
    std::optional<ErrorCode> error = runAlone(I, id);
    std::string got = error ? std::string(interp::errorName(*error)) : "no error";
    if (e.arity > 0) {
      ++declaring;
      EXPECT_EQ(got, "stackunderflow") << e.name << " declares " << int(e.arity) << " operands";
    } else {
      ++notDeclaring;
      auto expected = otherError.find(e.name);
      std::string want = expected == otherError.end() ? "no error" : std::string(interp::errorName(expected->second));
      EXPECT_EQ(got, want) << e.name << " declares no operands";
    }
  }
  EXPECT_GT(declaring, 200u);  // the walk saw the operator tables
  EXPECT_GT(notDeclaring, 50u);
}

// A signature that declares types must declare one for each operand.
TEST(OperatorSignatures, IncompleteSignatureIsRefused) {
  Interpreter I;
  interp::OperatorDef def{"%test", [](Interpreter&) {}, 2, {interp::operand::Number}};
  EXPECT_THROW(I.registerOperator(def), std::logic_error);
}

// The dispatcher's order: top-down operators see a wrong type above a missing operand,
// count-first ones see the missing operand.
TEST(OperatorSignatures, OrderDecidesBetweenTypecheckAndStackunderflow) {
  using namespace interp::operand;
  Interpreter I;
  interp::OperatorId topDown = I.registerOperator({"%topdown", [](Interpreter&) {}, 2, {Number, Proc}});
  interp::OperatorId countFirst =
      I.registerOperator({"%countfirst", [](Interpreter&) {}, 2, {Number, Proc}, CountFirst});
  interp::OperatorId topLast = I.registerOperator({"%toplast", [](Interpreter&) {}, 2, {Number, Proc}, TopLast});
  // The error the operator raises on a stack of exactly `operands`, or "no error".
  auto run = [&](interp::OperatorId id, std::initializer_list<Object> operands) -> std::string {
    I.operandStack().clear();
    I.execStack().clear();
    for (const Object& o : operands) I.push(o);
    try {
      I.execute(Object::makeOperator(id));
    } catch (const interp::PsError& e) {
      return std::string(interp::errorName(e.code));
    }
    return "no error";
  };
  Object one = Object::makeInt(1), null;
  EXPECT_EQ(run(topDown, {null}), "typecheck");
  EXPECT_EQ(run(countFirst, {null}), "stackunderflow");
  EXPECT_EQ(run(topLast, {null}), "stackunderflow");
  EXPECT_EQ(run(topDown, {one, null}), "typecheck");
  EXPECT_EQ(run(countFirst, {null, one}), "typecheck");
  EXPECT_EQ(run(topLast, {null, one}), "typecheck");
  EXPECT_EQ(run(topDown, {}), "stackunderflow");
}

}  // namespace
}  // namespace sinew::operators
