// The filter operator (PLRM 3.8.4 and 8.2 "filter") and eexec. Data sources and targets are
// files, strings or procedures; a procedure is run to completion in a nested, bounded execution
// of the interpreter each time its filter needs data (or has data to hand over). The nested run
// happens inside whatever operator reads or writes the filter (readstring, token, the scanner of
// an executed file, image...), which may hold objects in C++ locals: the collector is held off
// for the nested run (interp/vm.h, docs/architecture.md).
#include "interp/dict.h"
#include "interp/filters.h"
#include "interp/interpreter.h"
#include "operators/internal.h"
#include "operators/operators.h"

namespace sinew::operators {

using namespace interp;

namespace {

// Procedures feeding filters that feed procedures... deeper than this is limitcheck. The
// nested runs in progress are the collection holds they keep.
constexpr int kMaxProcedureNesting = 8;

// After a procedure was stopped: the error it met (recorded in $error), to be raised again by
// the filter that ran it; ioerror for a plain stop.
[[noreturn]] void raiseNestedError(Interpreter& I) {
  const Object* name = dictFindName(I.dollarError.dict, I.names.errorname);
  if (name && name->type == Type::Name) {
    std::string_view text = I.vm.names.text(name->name);
    for (size_t i = 0; i < std::size(kErrorNames); ++i)
      if (kErrorNames[i] == text) throwError(static_cast<ErrorCode>(i));
  }
  throwError(ErrorCode::ioerror);
}

// Runs `proc` to completion; false if it was stopped (by an error inside it) or the job ended.
bool runNested(Interpreter& I, const Object& proc) {
  if (I.vm.collectionHolds() >= kMaxProcedureNesting) throwError(ErrorCode::limitcheck);
  Vm::CollectionHold hold(I.vm);
  size_t depth = I.execStack().size();
  I.pushExec(I.stoppedPushOperator());
  I.pushExec(proc);
  I.run(depth);
  if (I.quitRequested || I.count() == 0 || I.operand(0).type != Type::Boolean) return false;
  bool stopped = I.operand(0).boolean;
  I.pop();
  return !stopped;
}

// The string a procedure left on the operand stack.
Object popString(Interpreter& I) {
  if (I.count() == 0) throwError(ErrorCode::stackunderflow);
  Object s = I.operand(0);
  if (s.type != Type::String) throwError(ErrorCode::typecheck);
  I.pop();
  return s;
}

std::shared_ptr<Stream> procedureSource(Interpreter& I, const Object& proc) {
  return std::make_shared<ProcedureSourceStream>([&I, proc](std::string& out) {
    if (!runNested(I, proc)) raiseNestedError(I);
    out = std::string(stringView(popString(I)));
    return true;
  });
}

std::shared_ptr<Stream> procedureTarget(Interpreter& I, const Object& proc) {
  return std::make_shared<ProcedureTargetStream>([&I, proc](const std::string& data, bool more) -> size_t {
    I.push(I.vm.newString(data));
    I.push(Object::makeBool(more));
    if (!runNested(I, proc)) raiseNestedError(I);
    return popString(I).size;
  });
}

Stream& streamOf(const Object& f) { return *static_cast<FileStore*>(f.external)->stream; }

// The stream a decoder reads: a file's, a copy of a string, or a procedure's results.
std::shared_ptr<Stream> sourceStream(Interpreter& I, const Object& src) {
  if (src.type == Type::File) {
    if (src.access() >= Access::ExecuteOnly) throwError(ErrorCode::invalidaccess);
    return static_cast<FileStore*>(src.external)->stream;
  }
  if (src.type == Type::String) {
    checkReadable(src);
    auto v = stringView(src);
    return std::make_shared<MemoryStream>(std::vector<uint8_t>(v.begin(), v.end()));
  }
  if (src.isProcedure()) return procedureSource(I, src);
  throwError(ErrorCode::typecheck);
}

std::shared_ptr<Stream> targetStream(Interpreter& I, const Object& dst) {
  if (dst.type == Type::File) {
    if (dst.access() != Access::Unlimited) throwError(ErrorCode::invalidaccess);
    if (!streamOf(dst).canWrite()) throwError(ErrorCode::ioerror);
    return static_cast<FileStore*>(dst.external)->stream;
  }
  if (dst.type == Type::String) {
    checkWritable(dst);
    return std::make_shared<StringTargetStream>(stringData(dst), dst.size);
  }
  if (dst.isProcedure()) return procedureTarget(I, dst);
  throwError(ErrorCode::typecheck);
}

// Reads the entries of a filter's parameter dictionary that sinew's filters use.
void readParams(Interpreter& I, const Object& dict, FilterParams& p) {
  checkReadable(dict);
  auto find = [&](const char* key) { return dictFindName(dict.dict, I.vm.names.intern(key)); };
  auto integer = [&](const char* key, auto& field) {
    if (const Object* v = find(key)) {
      if (v->type != Type::Integer) throwError(ErrorCode::typecheck);
      if (v->integer < INT32_MIN || v->integer > INT32_MAX) throwError(ErrorCode::rangecheck);
      field = static_cast<std::remove_reference_t<decltype(field)>>(v->integer);
    }
  };
  auto boolean = [&](const char* key, bool& field) {
    if (const Object* v = find(key)) {
      if (v->type != Type::Boolean) throwError(ErrorCode::typecheck);
      field = v->boolean;
    }
  };
  integer("Predictor", p.predictor);
  integer("Colors", p.colors);
  integer("BitsPerComponent", p.bitsPerComponent);
  integer("Columns", p.columns);
  integer("Columns", p.ccitt.columns);
  integer("K", p.ccitt.k);
  integer("DamagedRowsBeforeError", p.ccitt.damagedRows);
  boolean("EndOfLine", p.ccitt.endOfLine);
  boolean("EncodedByteAlign", p.ccitt.encodedByteAlign);
  boolean("EndOfBlock", p.ccitt.endOfBlock);
  boolean("BlackIs1", p.ccitt.blackIs1);
  integer("EarlyChange", p.earlyChange);
  integer("EODCount", p.eodCount);
  integer("RecordSize", p.recordSize);
  integer("ColorTransform", p.colorTransform);
  integer("Rows", p.rows);
  if (const Object* v = find("QFactor")) {
    if (!v->isNumber()) throwError(ErrorCode::typecheck);
    p.qFactor = v->number();
  }
  int64_t seed = p.eexecKey;
  integer("seed", seed);
  p.eexecKey = static_cast<uint16_t>(seed);
  boolean("CloseSource", p.closeSource);
  boolean("CloseTarget", p.closeTarget);
  if (const Object* v = find("EODString")) {
    if (v->type != Type::String) throwError(ErrorCode::typecheck);
    p.eodString = std::string(stringView(*v));
  }
}

// Reads the parameters above the data source or target (the name is gone); returns how many
// operands they take.
size_t filterParams(Interpreter& I, std::string_view name, FilterParams& p) {
  size_t n = 0;
  if (name == "SubFileDecode" && I.operand(0).type != Type::Dictionary) {
    Object& eod = I.stringOperand(0);
    checkReadable(eod);
    p.eodString = std::string(stringView(eod));
    p.eodCount = I.integerOperand(1);
    n = 2;
  } else if ((name == "RunLengthEncode" || name == "eexecDecode") && I.operand(0).type == Type::Integer) {
    int64_t v = I.integerOperand(0);
    if (name == "RunLengthEncode") p.recordSize = v;
    else p.eexecKey = static_cast<uint16_t>(v);
    n = 1;
  }
  if (I.operand(n).type == Type::Dictionary) {
    const Object& dict = I.operand(n);
    readParams(I, dict, p);
    // Ghostscript's SubFileDecode needs the string in its dictionary.
    if (name == "SubFileDecode" && n == 0 && !dictFindName(dict.dict, I.vm.names.intern("EODString")))
      throwError(ErrorCode::rangecheck);
    ++n;
  }
  return n;
}

// ReusableStreamDecode: the source through the filters its dictionary names (/Filter, a name
// or an array, with /DecodeParms, a dictionary, null or an array of them), read to its end
// now. Malformed data is an ioerror here, as in Ghostscript.
std::shared_ptr<Stream> reusableStream(Interpreter& I, const Object* dict, std::shared_ptr<Stream> source) {
  auto find = [&](const char* key) {
    const Object* v = dict ? dictFindName(dict->dict, I.vm.names.intern(key)) : nullptr;
    return v && v->type != Type::Null ? v : nullptr;
  };
  const Object* filters = find("Filter");
  const Object* parms = find("DecodeParms");
  auto element = [&](const Object* o, uint32_t i) -> const Object* {
    if (!o) return nullptr;
    if (!o->isArrayLike()) return i == 0 ? o : nullptr;
    if (i >= o->size) throwError(ErrorCode::rangecheck);
    const Object* e = &arrayData(*o)[i];
    return e->type == Type::Null ? nullptr : e;
  };
  if (filters && filters->type != Type::Name && !filters->isArrayLike()) throwError(ErrorCode::typecheck);
  uint32_t count = !filters ? 0 : filters->type == Type::Name ? 1 : filters->size;
  for (uint32_t i = 0; i < count; ++i) {
    FilterParams p;
    if (const Object* parm = element(parms, i)) {
      if (parm->type != Type::Dictionary) throwError(ErrorCode::typecheck);
      readParams(I, *parm, p);
    }
    const Object* name = element(filters, i);
    if (!name || name->type != Type::Name) throwError(ErrorCode::typecheck);
    std::string text(I.vm.names.text(name->name));
    if (!isDecodeFilter(text)) throwError(ErrorCode::rangecheck);
    source = makeDecodeFilter(text, std::move(source), p);
  }
  std::vector<uint8_t> data;
  for (int c; (c = source->read()) >= 0;) {
    if (data.size() >= kMaxReusableBytes) throwError(ErrorCode::limitcheck);
    data.push_back(static_cast<uint8_t>(c));
  }
  if (source->failed()) throwError(ErrorCode::ioerror);
  return makeReusableStream(std::move(data));
}

Object makeFilterFile(Interpreter& I, std::shared_ptr<Stream> stream, const Object& reference) {
  Object f = I.newFileObject(std::move(stream));
  static_cast<FileStore*>(f.external)->references.push_back(reference);
  return f;
}

// source|target [params] /Name filter file
void opFilter(Interpreter& I) {
  // Ghostscript looks the filter's name up in a dictionary: a string names it too, and
  // anything else is undefined.
  Object& nameObj = I.operand(0);
  if (nameObj.type != Type::Name && nameObj.type != Type::String) throwError(ErrorCode::undefined);
  std::string name(nameObj.type == Type::Name ? I.vm.names.text(nameObj.name) : stringView(nameObj));
  const bool reusable = name == "ReusableStreamDecode";
  bool decode = reusable || isDecodeFilter(name);
  if (!decode && !isEncodeFilter(name)) throwError(ErrorCode::undefined);
  // From here on the name is consumed, as by Ghostscript's filter procedures: errors in the
  // parameters or the source leave the stack without it.
  I.pop();
  FilterParams p;
  size_t n = filterParams(I, name, p);
  Object end = I.operand(n);
  // A procedure target belongs to this filter alone, and hears of its closing (Ghostscript
  // calls it with false then).
  if (!decode && end.isProcedure()) p.closeTarget = true;
  std::shared_ptr<Stream> s;
  if (reusable) s = reusableStream(I, n > 0 ? &I.operand(n - 1) : nullptr, sourceStream(I, end));
  else if (decode) s = makeDecodeFilter(name, sourceStream(I, end), p);
  else s = makeEncodeFilter(name, targetStream(I, end), p);
  Object f = makeFilterFile(I, std::move(s), end);
  if (decode) f.setAccess(Access::ReadOnly);
  I.pop(1 + n);
  I.push(f);
}

// Ends the encrypted part run by eexec: systemdict comes off the dictionary stack if it is still
// on top (as Ghostscript and Adobe interpreters do).
void opEexecEnd(Interpreter& I) {
  auto& ds = I.dictStack();
  if (ds.size() > I.permanentDicts() && ds.back().dict == I.systemdict.dict) I.endDict();
}

// file|string eexec -
void opEexec(Interpreter& I) {
  Object src = I.operand(0);
  if (src.type != Type::File && src.type != Type::String) throwError(ErrorCode::typecheck);
  FilterParams p;
  Object f = makeFilterFile(I, makeDecodeFilter("eexecDecode", sourceStream(I, src), p), src);
  f.setExecutable(true);
  I.beginDict(I.systemdict);
  I.pop();
  I.pushExec(internalOp(I, InternalOp::EexecEnd));
  I.pushExec(f);
}

const OperatorDef kFilterOperators[] = {
    {"filter", opFilter, 1},
    {"eexec", opEexec, 1},
};

}  // namespace

void registerFilterOperators(Interpreter& I) {
  I.registerOperators(kFilterOperators);
  registerInternal(I, InternalOp::EexecEnd, "%eexec_end", opEexecEnd);
}

}  // namespace sinew::operators
