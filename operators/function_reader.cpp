// Function dictionaries read into paint::Function. A calculator function's procedure (FunctionType
// 4) is translated here into paint's op-code program: its operators by name, `{...} if` and
// `{...} {...} ifelse` into jumps; anything else in it is an error when the function is read.
#include "operators/function_reader.h"

#include <cmath>
#include <string_view>

#include "interp/dict.h"
#include "interp/stream.h"
#include "operators/internal.h"
#include "paint/bit_reader.h"

namespace sinew::operators {

using namespace interp;
using Code = paint::CalculatorOp::Code;

namespace {

// Stitching functions and calculator procedures nest; deeper than this is malformed (or hostile).
constexpr int kMaxFunctionDepth = 8;
constexpr int kMaxProcedureDepth = 32;
// The most samples a sampled function may hold (inputs' sizes times outputs).
constexpr size_t kMaxSamples = size_t{1} << 24;
constexpr size_t kMaxCalculatorOps = 1 << 13;

struct CalculatorName {
  std::string_view name;
  Code code;
};

constexpr CalculatorName kCalculatorNames[] = {
    {"abs", Code::Abs}, {"add", Code::Add}, {"atan", Code::Atan}, {"ceiling", Code::Ceiling},
    {"cos", Code::Cos}, {"cvi", Code::Cvi}, {"cvr", Code::Cvr}, {"div", Code::Div}, {"exp", Code::Exp},
    {"floor", Code::Floor}, {"idiv", Code::Idiv}, {"ln", Code::Ln}, {"log", Code::Log}, {"mod", Code::Mod},
    {"mul", Code::Mul}, {"neg", Code::Neg}, {"round", Code::Round}, {"sin", Code::Sin}, {"sqrt", Code::Sqrt},
    {"sub", Code::Sub}, {"truncate", Code::Truncate}, {"and", Code::And}, {"bitshift", Code::Bitshift},
    {"eq", Code::Eq}, {"ge", Code::Ge}, {"gt", Code::Gt}, {"le", Code::Le}, {"lt", Code::Lt}, {"ne", Code::Ne},
    {"not", Code::Not}, {"or", Code::Or}, {"xor", Code::Xor}, {"copy", Code::Copy}, {"dup", Code::Dup},
    {"exch", Code::Exch}, {"index", Code::Index}, {"pop", Code::Pop}, {"roll", Code::Roll},
};

class CalculatorCompiler {
 public:
  explicit CalculatorCompiler(Interpreter& I) : I_(I) {}
  std::vector<paint::CalculatorOp> program;

  void compile(const Object& procedure, int depth) {
    if (depth > kMaxProcedureDepth) throwError(ErrorCode::limitcheck);
    checkReadable(procedure);
    const Object* e = arrayData(procedure);
    for (uint32_t i = 0; i < procedure.size; ++i) {
      if (program.size() > kMaxCalculatorOps) throwError(ErrorCode::limitcheck);
      if (e[i].isProcedure()) {
        i = conditional(procedure, i, depth);
      } else {
        element(e[i]);
      }
    }
  }

 private:
  std::string_view nameOf(const Object& o) const {
    if (o.type == Type::Operator) return I_.vm.names.text(I_.operatorEntry(o.op).nameId);
    return I_.vm.names.text(o.name);
  }
  bool isNamed(const Object& o, std::string_view name) const {
    return ((o.type == Type::Name && o.isExecutable()) || o.type == Type::Operator) && nameOf(o) == name;
  }

  void element(const Object& o) {
    if (o.type == Type::Integer) return emit({Code::PushInteger, static_cast<double>(o.integer)});
    if (o.type == Type::Real) return emit({Code::PushNumber, o.real});
    if (o.type == Type::Boolean) return emit({Code::PushBool, o.boolean ? 1.0 : 0.0});
    if ((o.type != Type::Name || !o.isExecutable()) && o.type != Type::Operator) {
      throwError(o.type == Type::Name ? ErrorCode::rangecheck : ErrorCode::typecheck);
    }
    std::string_view name = nameOf(o);
    if (name == "true" || name == "false") return emit({Code::PushBool, name == "true" ? 1.0 : 0.0});
    for (const CalculatorName& c : kCalculatorNames)
      if (c.name == name) return emit({c.code});
    // `if` or `ifelse` without their procedures, or a name the calculator does not know.
    throwError(name == "if" || name == "ifelse" ? ErrorCode::rangecheck : ErrorCode::undefined);
  }

  // The procedure at `at` and what follows: `{A} if` or `{A} {B} ifelse`. Returns the index of
  // the if or ifelse.
  uint32_t conditional(const Object& procedure, uint32_t at, int depth) {
    const Object* e = arrayData(procedure);
    size_t jump = program.size();
    if (at + 1 < procedure.size && isNamed(e[at + 1], "if")) {
      emit({Code::JumpUnless});
      compile(e[at], depth + 1);
      program[jump].target = static_cast<uint32_t>(program.size());
      return at + 1;
    }
    if (at + 2 < procedure.size && e[at + 1].isProcedure() && isNamed(e[at + 2], "ifelse")) {
      emit({Code::JumpUnless});
      compile(e[at], depth + 1);
      size_t skip = program.size();
      emit({Code::Jump});
      program[jump].target = static_cast<uint32_t>(program.size());
      compile(e[at + 1], depth + 1);
      program[skip].target = static_cast<uint32_t>(program.size());
      return at + 2;
    }
    throwError(ErrorCode::rangecheck);
  }

  void emit(paint::CalculatorOp op) { program.push_back(op); }

  Interpreter& I_;
};

int integerEntry(Interpreter& I, const Object& d, const char* key, int absent) {
  const Object* v = namedEntry(I, d, key);
  if (!v) return absent;
  if (v->type != Type::Integer) throwError(ErrorCode::typecheck);
  if (v->integer < INT32_MIN || v->integer > INT32_MAX) throwError(ErrorCode::rangecheck);
  return static_cast<int>(v->integer);
}

// Type 0: the grid's size, the samples and how inputs and samples are mapped.
void readSampled(Interpreter& I, const Object& d, paint::Function& f) {
  std::vector<double> size = numbers(requiredEntry(I, d, "Size"));
  if (size.size() != f.inputs()) throwError(ErrorCode::rangecheck);
  size_t outputs = f.outputs(), count = outputs;
  if (outputs == 0) throwError(ErrorCode::rangecheck);
  for (double s : size) {
    if (s != std::floor(s) || s < 1 || s > static_cast<double>(kMaxSamples)) throwError(ErrorCode::rangecheck);
    f.size.push_back(static_cast<int>(s));
    count *= static_cast<size_t>(s);
    if (count > kMaxSamples) throwError(ErrorCode::limitcheck);
  }
  f.bitsPerSample = integerEntry(I, d, "BitsPerSample", -1);
  if (f.bitsPerSample == -1) requiredEntry(I, d, "BitsPerSample");
  switch (f.bitsPerSample) {
    case 1: case 2: case 4: case 8: case 12: case 16: case 24: case 32: break;
    default: throwError(ErrorCode::rangecheck);
  }
  int order = integerEntry(I, d, "Order", 1);
  if (order != 1 && order != 3) throwError(ErrorCode::rangecheck);  // 3 (cubic) is painted as 1
  std::vector<double> encode;
  for (int s : f.size) encode.insert(encode.end(), {0.0, static_cast<double>(s - 1)});
  f.encode = numbersOf(I, d, "Encode", encode, encode.size());
  f.decode = numbersOf(I, d, "Decode", f.range, f.range.size());
  const Object& source = requiredEntry(I, d, "DataSource");
  if (source.type != Type::String && source.type != Type::File) throwError(ErrorCode::rangecheck);
  size_t bytes = (count * static_cast<size_t>(f.bitsPerSample) + 7) / 8;
  std::vector<uint8_t> data = dataSourceBytes(source, bytes);
  f.samples.resize(count, 0);  // short data: the rest reads as 0, as gs does
  paint::MsbBitReader bits(data);
  for (uint32_t& sample : f.samples) {
    if (!bits.read(f.bitsPerSample, sample)) break;
  }
}

void readExponential(Interpreter& I, const Object& d, paint::Function& f) {
  if (f.inputs() != 1) throwError(ErrorCode::rangecheck);
  f.c0 = numbersOf(I, d, "C0", {0});
  f.c1 = numbersOf(I, d, "C1", {1});
  if (f.c0.size() != f.c1.size() || f.c0.empty() || f.c0.size() > 4) throwError(ErrorCode::rangecheck);
  const Object& n = requiredEntry(I, d, "N");
  if (!n.isNumber()) throwError(ErrorCode::typecheck);
  f.exponent = n.number();
  if (!std::isfinite(f.exponent)) throwError(ErrorCode::rangecheck);
}

void readStitching(Interpreter& I, const Object& d, paint::Function& f, int depth) {
  if (f.inputs() != 1) throwError(ErrorCode::rangecheck);
  const Object& functions = requiredEntry(I, d, "Functions");
  if (!functions.isArrayLike()) throwError(ErrorCode::typecheck);
  if (functions.size == 0) throwError(ErrorCode::rangecheck);
  checkReadable(functions);
  for (uint32_t i = 0; i < functions.size; ++i) f.functions.push_back(readFunction(I, arrayData(functions)[i], depth + 1));
  for (const auto& g : f.functions)
    if (g.outputs() != f.functions.front().outputs() || g.inputs() != 1) throwError(ErrorCode::rangecheck);
  f.bounds = numbersOf(I, d, "Bounds", {}, 0);
  f.encode = numbersOf(I, d, "Encode", {}, 0);
  if (f.bounds.size() + 1 != f.functions.size() || f.encode.size() != 2 * f.functions.size())
    throwError(ErrorCode::rangecheck);
}

}  // namespace

std::vector<double> numbers(const Object& a) {
  if (!a.isArrayLike()) throwError(ErrorCode::typecheck);
  checkReadable(a);
  std::vector<double> out;
  out.reserve(a.size);
  for (uint32_t i = 0; i < a.size; ++i) {
    const Object& e = arrayData(a)[i];
    if (!e.isNumber()) throwError(ErrorCode::typecheck);
    double v = e.number();
    if (!std::isfinite(v)) throwError(ErrorCode::rangecheck);
    out.push_back(v);
  }
  return out;
}

std::vector<double> numbersOf(Interpreter& I, const Object& d, const char* key, std::vector<double> absent,
                              size_t size) {
  const Object* v = namedEntry(I, d, key);
  std::vector<double> out = v ? numbers(*v) : std::move(absent);
  if (size && out.size() != size) throwError(ErrorCode::rangecheck);
  return out;
}

std::vector<uint8_t> dataSourceBytes(const Object& source, size_t limit) {
  if (source.type == Type::String) {
    checkReadable(source);
    size_t take = std::min<size_t>(source.size, limit);
    return std::vector<uint8_t>(stringData(source), stringData(source) + take);
  }
  if (source.type != Type::File) throwError(ErrorCode::typecheck);
  Stream& s = *static_cast<FileStore*>(source.external)->stream;
  std::vector<uint8_t> out;
  while (out.size() < limit) {
    int c = s.read();
    if (c < 0) break;
    out.push_back(static_cast<uint8_t>(c));
  }
  return out;
}

paint::Function readFunction(Interpreter& I, const Object& d, int depth) {
  if (d.type != Type::Dictionary) throwError(ErrorCode::typecheck);
  checkReadable(d);
  if (depth > kMaxFunctionDepth) throwError(ErrorCode::limitcheck);
  paint::Function f;
  const Object& type = requiredEntry(I, d, "FunctionType");
  if (type.type != Type::Integer) throwError(ErrorCode::typecheck);
  requiredEntry(I, d, "Domain");
  f.domain = numbersOf(I, d, "Domain", {});
  if (f.domain.empty() || f.domain.size() % 2 || f.inputs() > paint::kMaxFunctionInputs) throwError(ErrorCode::rangecheck);
  f.range = numbersOf(I, d, "Range", {});
  if (f.range.size() % 2) throwError(ErrorCode::rangecheck);
  f.type = static_cast<int>(type.integer);
  if ((f.type == 0 || f.type == 4) && f.range.empty()) throwError(ErrorCode::rangecheck);
  switch (type.integer) {
    case 0: readSampled(I, d, f); break;
    case 2: readExponential(I, d, f); break;
    case 3: readStitching(I, d, f, depth); break;
    case 4: {
      const Object& procedure = requiredEntry(I, d, "Function");
      if (!procedure.isProcedure()) throwError(ErrorCode::typecheck);
      CalculatorCompiler compiler(I);
      compiler.compile(procedure, 0);
      f.program = std::move(compiler.program);
      break;
    }
    default: throwError(ErrorCode::rangecheck);
  }
  return f;
}

}  // namespace sinew::operators
