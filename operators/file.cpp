// File operators (PLRM 8.1 "File Operators") and the text output of =, ==, stack and pstack.
// Every open goes through the interpreter's FilePolicy. Behaviour follows Ghostscript 10: a file
// read to its end is closed; a closed file reads as empty and refuses writes (invalidaccess);
// filters have no position.
#include <algorithm>
#include <cstdio>
#include <glob.h>
#include <sys/stat.h>
#include <unistd.h>

#include "interp/binary_token.h"
#include "interp/filters.h"
#include "interp/format.h"
#include "interp/interpreter.h"
#include "interp/line_input.h"
#include "operators/eps.h"
#include "operators/internal.h"
#include "operators/operators.h"

namespace sinew::operators {

using namespace interp;

namespace {

std::shared_ptr<Stream> streamPtr(const Object& f) { return static_cast<FileStore*>(f.external)->stream; }
Stream& streamOf(const Object& f) { return *static_cast<FileStore*>(f.external)->stream; }

bool isStandardFile(Interpreter& I, const Object& f) {
  return f.external == I.stdinFile.external || f.external == I.stdoutFile.external ||
         f.external == I.stderrFile.external;
}

// The stream of the file operand i for reading; nullptr if the file is closed (it reads as empty).
std::shared_ptr<Stream> readableFile(Interpreter& I, size_t i) {
  Object& f = I.operandOfType(i, Type::File);
  if (f.access() >= Access::ExecuteOnly) throwError(ErrorCode::invalidaccess);
  auto s = streamPtr(f);
  if (s->closed()) return nullptr;
  if (!s->canRead()) throwError(ErrorCode::invalidaccess);
  return s;
}

Stream& writableFile(Interpreter& I, size_t i) {
  Object& f = I.operandOfType(i, Type::File);
  if (f.access() != Access::Unlimited) throwError(ErrorCode::invalidaccess);
  Stream& s = streamOf(f);
  if (!s.canWrite()) throwError(ErrorCode::invalidaccess);
  return s;
}

// Reads one byte of the file operand i: -1 at the end of the data, where the file is closed (the
// standard files stay open); ioerror if the data is bad.
int readByte(Interpreter& I, Stream& s, size_t i) {
  int c = s.read();
  if (c < 0) {
    if (s.failed()) throwError(ErrorCode::ioerror);
    if (!isStandardFile(I, I.operand(i)) && !isReusableStream(s)) s.close();  // gs lets those be repositioned
  }
  return c;
}

std::string stringArg(Interpreter& I, size_t i) {
  Object& s = I.stringOperand(i);
  checkReadable(s);
  return std::string(stringView(s));
}

// (%lineedit) reads a line of standard input, (%statementedit) lines until the statement is
// complete.
std::shared_ptr<Stream> editedInput(Interpreter& I, bool statement) {
  Stream& in = streamOf(I.stdinFile);
  std::string text;
  for (;;) {
    int c;
    size_t before = text.size();
    while ((c = in.read()) >= 0) {
      text += static_cast<char>(c);
      if (c == '\n') break;
    }
    if (text.size() == before || !statement || isCompleteStatement(text)) break;
  }
  if (text.empty()) throwError(ErrorCode::undefinedfilename);
  if (!statement && text.back() == '\n') text.pop_back();  // as Ghostscript's %lineedit
  return std::make_shared<MemoryStream>(std::vector<uint8_t>(text.begin(), text.end()), "%lineedit");
}

bool standardFile(Interpreter& I, const std::string& name, const std::string& access, Object& result) {
  if (name == "%stdin") result = I.stdinFile;
  else if (name == "%stdout") result = I.stdoutFile;
  else if (name == "%stderr") result = I.stderrFile;
  else if (name == "%lineedit" || name == "%statementedit") {
    if (access != "r") throwError(ErrorCode::invalidfileaccess);
    result = I.newFileObject(editedInput(I, name == "%statementedit"));
    result.setAccess(Access::ReadOnly);
    return true;
  } else return false;
  if ((access == "r") != (name == "%stdin")) throwError(ErrorCode::invalidfileaccess);
  return true;
}

// The error for a file the policy does not give: under SAFER everything out of bounds is
// invalidfileaccess, whether it exists or not (as Ghostscript).
[[noreturn]] void refuse(Interpreter& I, bool missing) {
  throwError(missing && !I.filePolicy.safer() ? ErrorCode::undefinedfilename : ErrorCode::invalidfileaccess);
}

Object openDiskFile(Interpreter& I, const std::string& name, const std::string& access) {
  if (access == "r") {
    bool missing = false;
    std::string path = I.filePolicy.resolveForRead(name, missing);
    if (path.empty()) refuse(I, missing);
    FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throwError(ErrorCode::undefinedfilename);
    Object o = I.newFileObject(std::make_shared<StdioStream>(f, name, true, false, true));
    o.setAccess(Access::ReadOnly);
    return o;
  }
  std::string path = I.filePolicy.resolveForWrite(name);
  if (path.empty()) throwError(ErrorCode::invalidfileaccess);
  bool plus = access.size() > 1;
  const char* mode = access[0] == 'r' ? "r+b" : access[0] == 'w' ? (plus ? "w+b" : "wb") : (plus ? "a+b" : "ab");
  FILE* f = std::fopen(path.c_str(), mode);
  if (!f) throwError(ErrorCode::undefinedfilename);
  return I.newFileObject(std::make_shared<StdioStream>(f, name, plus || access[0] == 'r', true, true));
}

// filename access file file
void opFile(Interpreter& I) {
  std::string access = stringArg(I, 0);
  std::string name = stringArg(I, 1);
  Object result;
  if (!standardFile(I, name, access, result)) {
    if (access != "r" && access != "w" && access != "a" && access != "r+" && access != "w+" && access != "a+")
      throwError(ErrorCode::invalidfileaccess);
    result = openDiskFile(I, name, access);
  }
  I.pop(2);
  I.push(result);
}

// file closefile -
void opClosefile(Interpreter& I) {
  Object& f = I.operandOfType(0, Type::File);
  // The standard files are shared by every file object naming them: closing flushes them.
  Stream& s = streamOf(f);
  if (isStandardFile(I, f)) {
    s.flush();
  } else {
    bool writing = s.canWrite();
    s.close();
    // An encoder whose target refused the last of its data (a string too short, say).
    if (writing && s.failed()) throwError(ErrorCode::ioerror);
  }
  I.pop();
}

// file read int true | false
void opRead(Interpreter& I) {
  auto s = readableFile(I, 0);
  int c = s ? readByte(I, *s, 0) : -1;
  I.pop();
  if (c < 0) {
    I.push(Object::makeBool(false));
  } else {
    I.push(Object::makeInt(c));
    I.push(Object::makeBool(true));
  }
}

// file int write -
void opWrite(Interpreter& I) {
  Stream& s = writableFile(I, 1);  // the file first, as Ghostscript: a read-only file wins
  int64_t v = I.integerOperand(0);
  uint8_t b = static_cast<uint8_t>(v & 0xFF);
  if (!s.write(&b, 1)) throwError(ErrorCode::ioerror);
  I.pop(2);
}

// Reads into the string operand 0 from the file operand 1 with `fill`, which returns the
// number of bytes stored and whether the string was filled (the boolean result).
template <typename Fill>
void readIntoString(Interpreter& I, Fill fill) {
  Object str = I.stringOperand(0);
  checkWritable(str);
  auto s = readableFile(I, 1);
  std::pair<uint32_t, bool> r{0, false};
  if (s) r = fill(*s, stringData(str), str.size);
  str.size = r.first;
  I.pop(2);
  I.push(str);
  I.push(Object::makeBool(r.second));
}

// file string readstring substring bool
void opReadstring(Interpreter& I) {
  if (I.stringOperand(0).size == 0) throwError(ErrorCode::rangecheck);
  readIntoString(I, [&](Stream& s, uint8_t* out, uint32_t size) {
    uint32_t n = 0;
    for (int c; n < size && (c = readByte(I, s, 1)) >= 0;) out[n++] = static_cast<uint8_t>(c);
    return std::make_pair(n, n == size);
  });
}

int hexValue(int c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// file string readhexstring substring bool
void opReadhexstring(Interpreter& I) {
  readIntoString(I, [&](Stream& s, uint8_t* out, uint32_t size) {
    uint32_t n = 0;
    int high = -1;
    for (int c; n < size && (c = readByte(I, s, 1)) >= 0;) {
      int d = hexValue(c);
      if (d < 0) continue;
      if (high < 0) high = d;
      else { out[n++] = static_cast<uint8_t>(high * 16 + d); high = -1; }
    }
    return std::make_pair(n, n == size);
  });
}

// file string readline substring bool
void opReadline(Interpreter& I) {
  readIntoString(I, [&](Stream& s, uint8_t* out, uint32_t size) {
    uint32_t n = 0;
    for (;;) {
      int c = readByte(I, s, 1);
      if (c < 0) return std::make_pair(n, false);
      if (c == '\n') return std::make_pair(n, true);
      if (c == '\r') {
        int next = s.read();
        if (next != '\n') s.unread(next);
        return std::make_pair(n, true);
      }
      if (n == size) throwError(ErrorCode::rangecheck);
      out[n++] = static_cast<uint8_t>(c);
    }
  });
}

// file string writestring -
void opWritestring(Interpreter& I) {
  Stream& s = writableFile(I, 1);
  Object& str = I.stringOperand(0);
  checkReadable(str);
  if (!s.write(stringData(str), str.size)) throwError(ErrorCode::ioerror);
  I.pop(2);
}

// file string writehexstring -
void opWritehexstring(Interpreter& I) {
  Stream& s = writableFile(I, 1);
  Object& str = I.stringOperand(0);
  checkReadable(str);
  std::string hex;
  static const char digits[] = "0123456789abcdef";
  for (uint8_t b : stringView(str)) { hex += digits[b >> 4]; hex += digits[b & 15]; }
  if (!s.write(hex)) throwError(ErrorCode::ioerror);
  I.pop(2);
}

bool isFilter(const Stream& s) { return s.name() == "%filter"; }

// file bytesavailable int
void opBytesavailable(Interpreter& I) {
  Object& f = I.operandOfType(0, Type::File);
  Stream& s = streamOf(f);
  f = Object::makeInt(s.closed() || isFilter(s) ? -1 : s.bytesAvailable());
}

// - flush -
void opFlush(Interpreter& I) { I.out().flush(); }

// file flushfile -
void opFlushfile(Interpreter& I) {
  Object& f = I.operandOfType(0, Type::File);
  auto s = streamPtr(f);
  if (s->canWrite()) {
    s->flush();
  } else if (s->canRead()) {
    while (s->read() >= 0) {}  // an input file is read to its end
    if (s->failed()) throwError(ErrorCode::ioerror);
    if (!isStandardFile(I, f)) s->close();
  }
  I.pop();
}

// file resetfile -   (a ReusableStreamDecode goes back to its start, as in Ghostscript)
void opResetfile(Interpreter& I) {
  Stream& s = streamOf(I.operandOfType(0, Type::File));
  if (isReusableStream(s) && !s.closed()) s.seek(0);
  I.pop();
}

// file status bool ; filename status pages bytes referenced created true | false
void opStatus(Interpreter& I) {
  Object& o = I.operand(0);
  if (o.type == Type::File) {
    o = Object::makeBool(!streamOf(o).closed());
    return;
  }
  std::string name = stringArg(I, 0);
  bool missing = false;
  std::string path = I.filePolicy.resolveForRead(name, missing);
  struct stat st;
  I.pop();
  if (path.empty() || stat(path.c_str(), &st) != 0) {
    I.push(Object::makeBool(false));
    return;
  }
  I.push(Object::makeInt(st.st_blocks));
  I.push(Object::makeInt(st.st_size));
  I.push(Object::makeInt(st.st_mtime));
  I.push(Object::makeInt(st.st_ctime));
  I.push(Object::makeBool(true));
}

// file fileposition int
void opFileposition(Interpreter& I) {
  Object& f = I.operandOfType(0, Type::File);
  Stream& s = streamOf(f);
  if (s.closed() || isFilter(s)) throwError(ErrorCode::ioerror);
  f = Object::makeInt(s.position());
}

// file int setfileposition -
void opSetfileposition(Interpreter& I) {
  int64_t pos = I.integerOperand(0);
  Object& f = I.operandOfType(1, Type::File);
  Stream& s = streamOf(f);
  if (s.closed() || isFilter(s) || pos < 0 || !s.seek(pos)) throwError(ErrorCode::ioerror);
  I.pop(2);
}

// string run -
void opRun(Interpreter& I) {
  std::string name = stringArg(I, 0);
  bool missing = false;
  std::string path = I.filePolicy.resolveForRead(name, missing);
  if (path.empty()) refuse(I, missing);
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throwError(ErrorCode::undefinedfilename);
  Object program = programFromFile(I, f, name);
  I.pop();
  I.pushExec(I.runBarrierOperator());
  I.pushExec(program);
}

// - currentfile file
void opCurrentfile(Interpreter& I) {
  Object f = I.currentFile();
  if (f.type != Type::File) {
    f = I.newFileObject(std::make_shared<MemoryStream>(std::vector<uint8_t>{}, "%invalid"));
    streamOf(f).close();
  }
  I.push(f);
}

// filename deletefile -
void opDeletefile(Interpreter& I) {
  std::string name = stringArg(I, 0);
  if (!I.filePolicy.mayDelete(name)) throwError(ErrorCode::invalidfileaccess);
  if (unlink(name.c_str()) != 0) throwError(ErrorCode::ioerror);
  I.pop();
}

// old new renamefile -
void opRenamefile(Interpreter& I) {
  std::string to = stringArg(I, 0), from = stringArg(I, 1);
  if (!I.filePolicy.mayDelete(from) || !I.filePolicy.mayDelete(to)) throwError(ErrorCode::invalidfileaccess);
  if (std::rename(from.c_str(), to.c_str()) != 0) throwError(ErrorCode::ioerror);
  I.pop(2);
}

// filenameforall keeps on the execution stack, below its continuation:
//   %filenameforall_mark  names  index  proc  scratch
constexpr size_t kEnumerationFrame = 5;

void opFilenameforallMark(Interpreter&) {}

void opFilenameforallNext(Interpreter& I) {
  auto& es = I.execStack();
  // Run out of place, the operator finds no frame of its own: invalidaccess.
  const Object& mark = internalOp(I, InternalOp::FilenameforallMark);
  if (es.size() < kEnumerationFrame) throwError(ErrorCode::invalidaccess);
  Object* frame = es.data() + es.size() - kEnumerationFrame;
  if (frame[0].type != Type::Operator || frame[0].op != mark.op || frame[1].type != Type::Array ||
      frame[2].type != Type::Integer || frame[4].type != Type::String)
    throwError(ErrorCode::invalidaccess);
  Object& names = frame[1];
  Object& index = frame[2];
  if (index.integer >= names.size) {
    es.resize(es.size() - kEnumerationFrame);
    return;
  }
  Object name = names.array->elements[names.offset + static_cast<uint32_t>(index.integer)];
  ++index.integer;
  Object scratch = frame[4];
  Object proc = frame[3];
  if (name.size > scratch.size) {
    es.resize(es.size() - kEnumerationFrame);
    throwError(ErrorCode::rangecheck);
  }
  std::copy_n(stringData(name), name.size, stringData(scratch));
  scratch.size = name.size;
  I.push(scratch);
  I.pushExec(internalOp(I, InternalOp::FilenameforallNext));
  I.pushExec(proc);
}

// template proc scratch filenameforall -
void opFilenameforall(Interpreter& I) {
  Object scratch = I.stringOperand(0);
  checkWritable(scratch);
  Object proc = I.procOperand(1);
  std::string pattern = stringArg(I, 2);
  if (!I.filePolicy.mayEnumerate() || !FilePolicy::isPlainPath(pattern)) throwError(ErrorCode::invalidfileaccess);
  glob_t g{};
  std::vector<std::string> found;
  if (glob(pattern.c_str(), GLOB_NOSORT, nullptr, &g) == 0)
    for (size_t i = 0; i < g.gl_pathc; ++i) found.emplace_back(g.gl_pathv[i]);
  globfree(&g);
  std::sort(found.begin(), found.end());
  Object names = I.vm.newArray(found.size());
  for (size_t i = 0; i < found.size(); ++i) names.array->elements[i] = I.vm.newString(found[i]);
  I.pop(3);
  I.pushExec(internalOp(I, InternalOp::FilenameforallMark));
  I.pushExec(names);
  I.pushExec(Object::makeInt(0));
  I.pushExec(proc);
  I.pushExec(scratch);
  opFilenameforallNext(I);
}

void writeOut(Interpreter& I, const std::string& text) {
  if (!I.out().write(text)) throwError(ErrorCode::ioerror);
}

// string print -
void opPrint(Interpreter& I) {
  Object& s = I.stringOperand(0);
  checkReadable(s);
  writeOut(I, std::string(stringView(s)));
  I.pop();
}

// any = -
void opEquals(Interpreter& I) {
  writeOut(I, cvsText(I, I.operand(0)) + "\n");
  I.pop();
}

// any =only -
void opEqualsOnly(Interpreter& I) {
  writeOut(I, cvsText(I, I.operand(0)));
  I.pop();
}

// any == -
void opEqualsEquals(Interpreter& I) {
  writeOut(I, syntaxForm(I, I.operand(0)) + "\n");
  I.pop();
}

// any ==only -
void opEqualsEqualsOnly(Interpreter& I) {
  writeOut(I, syntaxForm(I, I.operand(0)));
  I.pop();
}

// |- any1 ... anyn stack |- any1 ... anyn
void opStack(Interpreter& I) {
  std::string text;
  auto& s = I.operandStack();
  for (size_t i = s.size(); i-- > 0;) text += cvsText(I, s[i]) + "\n";
  writeOut(I, text);
}

// |- any1 ... anyn pstack |- any1 ... anyn
void opPstack(Interpreter& I) {
  std::string text;
  auto& s = I.operandStack();
  for (size_t i = s.size(); i-- > 0;) text += syntaxForm(I, s[i]) + "\n";
  writeOut(I, text);
}

// int setobjectformat -
void opSetobjectformat(Interpreter& I) {
  int64_t f = I.integerOperand(0);
  if (f < 0 || f > kMaxObjectFormat) throwError(ErrorCode::rangecheck);
  I.objectFormat = static_cast<int>(f);
  I.pop();
}

// restore brings back the object format that save saw, as Ghostscript's does.
class ObjectFormatSaves final : public Extension {
 public:
  explicit ObjectFormatSaves(Interpreter& I) : interpreter_(I) {}
  void onSave(SaveStore* save) override { saved_.push_back({save, interpreter_.objectFormat}); }
  void onRestore(SaveStore* save) override {
    while (!saved_.empty()) {  // entries of inner saves, which restore also undoes, go too
      auto [by, format] = saved_.back();
      saved_.pop_back();
      if (by == save) {
        interpreter_.objectFormat = format;
        return;
      }
    }
  }

 private:
  Interpreter& interpreter_;
  std::vector<std::pair<SaveStore*, int>> saved_;
};

// - currentobjectformat int
void opCurrentobjectformat(Interpreter& I) { I.push(Object::makeInt(I.objectFormat)); }

// The operands `obj tag` at the top of the stack as a binary object sequence in the current
// format. In Ghostscript's order: format 0 (undefined), the tag, then the object.
std::string objectSequenceOperand(Interpreter& I) {
  if (I.objectFormat == 0) throwError(ErrorCode::undefined);
  int64_t tag = I.integerOperand(0);
  if (tag < 0 || tag > 255) throwError(ErrorCode::rangecheck);
  return encodeObjectSequence(I.vm, I.operand(1), static_cast<uint8_t>(tag), I.objectFormat);
}

// obj tag printobject -
void opPrintobject(Interpreter& I) {
  writeOut(I, objectSequenceOperand(I));
  I.pop(2);
}

// file obj tag writeobject -
void opWriteobject(Interpreter& I) {
  std::string bytes = objectSequenceOperand(I);
  Stream& s = writableFile(I, 2);
  if (!s.write(bytes)) throwError(ErrorCode::ioerror);
  I.pop(3);
}

using namespace operand;
// write, writestring and writehexstring look at their file (type and access) before their data.
const OperatorDef kFileOperators[] = {
    {"file", opFile, 2, {String, String}},  {"closefile", opClosefile, 1, {File}},
    {"read", opRead, 1, {File}},            {"write", opWrite, 2, {File, Any}, CountFirst},
    {"readstring", opReadstring, 2, {File, String}},
    {"readhexstring", opReadhexstring, 2, {File, String}},
    {"readline", opReadline, 2, {File, String}},
    {"writestring", opWritestring, 2, {File, Any}, CountFirst},
    {"writehexstring", opWritehexstring, 2, {File, Any}, CountFirst},
    {"bytesavailable", opBytesavailable, 1, {File}}, {"flush", opFlush},
    {"flushfile", opFlushfile, 1, {File}},  {"resetfile", opResetfile, 1, {File}},
    {"status", opStatus, 1, {File | String}}, {"fileposition", opFileposition, 1, {File}},
    {"setfileposition", opSetfileposition, 2, {File, Integer}}, {"run", opRun, 1, {String}},
    {"currentfile", opCurrentfile},         {"deletefile", opDeletefile, 1, {String}},
    {"renamefile", opRenamefile, 2, {String, String}},
    {"filenameforall", opFilenameforall, 3, {String, Proc, String}},
    {"print", opPrint, 1, {String}},        {"=", opEquals, 1},       {"=only", opEqualsOnly, 1},
    {"==", opEqualsEquals, 1},              {"==only", opEqualsEqualsOnly, 1}, {"stack", opStack},
    {"pstack", opPstack},                   {"setobjectformat", opSetobjectformat, 1, {Integer}},
    {"=print", opEqualsOnly, 1},
    {"currentobjectformat", opCurrentobjectformat}, {"printobject", opPrintobject, 2},
    {"writeobject", opWriteobject, 3},
};

}  // namespace

void registerFileOperators(Interpreter& I) {
  I.registerOperators(kFileOperators);
  I.addExtension(typeid(ObjectFormatSaves), std::make_unique<ObjectFormatSaves>(I));
  registerInternal(I, InternalOp::FilenameforallMark, "%filenameforall_mark", opFilenameforallMark, MarkerKind::Loop);
  registerInternal(I, InternalOp::FilenameforallNext, "%filenameforall_next", opFilenameforallNext);
}

}  // namespace sinew::operators
