// File operators (PLRM 8.1 "File Operators") and the text output of =, ==, stack and pstack.
// Every open goes through the interpreter's FilePolicy.
#include <cstdio>
#include <unistd.h>

#include "interp/format.h"
#include "interp/interpreter.h"
#include "operators/internal.h"
#include "operators/operators.h"

namespace sinew::operators {

using namespace interp;

namespace {

Stream& streamOf(const Object& f) { return *static_cast<FileStore*>(f.external)->stream; }

Stream& readableFile(Interpreter& I, size_t i) {
  Object& f = I.operandOfType(i, Type::File);
  if (f.access() >= Access::ExecuteOnly) throwError(ErrorCode::invalidaccess);
  Stream& s = streamOf(f);
  if (!s.canRead()) throwError(ErrorCode::ioerror);
  return s;
}

Stream& writableFile(Interpreter& I, size_t i) {
  Object& f = I.operandOfType(i, Type::File);
  if (f.access() != Access::Unlimited) throwError(ErrorCode::invalidaccess);
  Stream& s = streamOf(f);
  if (!s.canWrite()) throwError(ErrorCode::ioerror);
  return s;
}

std::string stringArg(Interpreter& I, size_t i) {
  Object& s = I.stringOperand(i);
  checkReadable(s);
  return std::string(stringView(s));
}

// Reads standard input up to the end of a line (%lineedit) for the interactive forms.
std::shared_ptr<Stream> lineFromStdin(Interpreter& I) {
  Stream& in = streamOf(I.stdinFile);
  std::vector<uint8_t> line;
  int c;
  while ((c = in.read()) >= 0) {
    line.push_back(static_cast<uint8_t>(c));
    if (c == '\n') break;
  }
  if (line.empty()) throwError(ErrorCode::undefinedfilename);
  return std::make_shared<MemoryStream>(std::move(line), "%lineedit");
}

// filename access file file
void opFile(Interpreter& I) {
  std::string access = stringArg(I, 0);
  std::string name = stringArg(I, 1);
  Object result;
  if (name == "%stdin") result = I.stdinFile;
  else if (name == "%stdout") result = I.stdoutFile;
  else if (name == "%stderr") result = I.stderrFile;
  else if (name == "%lineedit" || name == "%statementedit") result = I.newFileObject(lineFromStdin(I));
  if (result.type == Type::File) {
    bool wantWrite = access != "r";
    if (wantWrite != streamOf(result).canWrite() && !(name == "%stdin" && access == "r"))
      throwError(ErrorCode::invalidfileaccess);
    I.pop(2);
    I.push(result);
    return;
  }
  if (access != "r" && access != "w" && access != "a" && access != "r+" && access != "w+" && access != "a+")
    throwError(ErrorCode::invalidfileaccess);
  if (access == "r") {
    bool missing = false;
    std::string path = I.filePolicy.resolveForRead(name, missing);
    if (path.empty()) throwError(missing ? ErrorCode::undefinedfilename : ErrorCode::invalidfileaccess);
    FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throwError(ErrorCode::undefinedfilename);
    result = I.newFileObject(std::make_shared<StdioStream>(f, name, true, false, true));
  } else {
    std::string path = I.filePolicy.resolveForWrite(name);
    if (path.empty()) throwError(ErrorCode::invalidfileaccess);
    std::string mode = access[0] == 'r' ? "r+b" : access[0] == 'w' ? (access.size() > 1 ? "w+b" : "wb")
                                                                    : (access.size() > 1 ? "a+b" : "ab");
    FILE* f = std::fopen(path.c_str(), mode.c_str());
    if (!f) throwError(access[0] == 'r' ? ErrorCode::undefinedfilename : ErrorCode::invalidfileaccess);
    result = I.newFileObject(std::make_shared<StdioStream>(f, name, access.size() > 1 || access[0] == 'r', true, true));
  }
  I.pop(2);
  I.push(result);
}

// file closefile -
void opClosefile(Interpreter& I) {
  Object& f = I.operandOfType(0, Type::File);
  streamOf(f).close();
  I.pop();
}

// file read int true | false
void opRead(Interpreter& I) {
  Stream& s = readableFile(I, 0);
  int c = s.read();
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
  int64_t v = I.integerOperand(0);
  Stream& s = writableFile(I, 1);
  uint8_t b = static_cast<uint8_t>(v & 0xFF);
  if (!s.write(&b, 1)) throwError(ErrorCode::ioerror);
  I.pop(2);
}

// file string readstring substring bool
void opReadstring(Interpreter& I) {
  Object str = I.stringOperand(0);
  checkWritable(str);
  Stream& s = readableFile(I, 1);
  uint32_t n = 0;
  for (; n < str.size; ++n) {
    int c = s.read();
    if (c < 0) break;
    stringData(str)[n] = static_cast<uint8_t>(c);
  }
  bool full = n == str.size;
  str.size = n;
  I.pop(2);
  I.push(str);
  I.push(Object::makeBool(full));
}

// file string readhexstring substring bool
void opReadhexstring(Interpreter& I) {
  Object str = I.stringOperand(0);
  checkWritable(str);
  Stream& s = readableFile(I, 1);
  uint32_t n = 0;
  int high = -1;
  while (n < str.size) {
    int c = s.read();
    if (c < 0) break;
    int d = (c >= '0' && c <= '9') ? c - '0' : (c >= 'a' && c <= 'f') ? c - 'a' + 10
            : (c >= 'A' && c <= 'F') ? c - 'A' + 10 : -1;
    if (d < 0) continue;
    if (high < 0) high = d;
    else { stringData(str)[n++] = static_cast<uint8_t>(high * 16 + d); high = -1; }
  }
  bool full = n == str.size;
  str.size = n;
  I.pop(2);
  I.push(str);
  I.push(Object::makeBool(full));
}

// file string readline substring bool
void opReadline(Interpreter& I) {
  Object str = I.stringOperand(0);
  checkWritable(str);
  Stream& s = readableFile(I, 1);
  uint32_t n = 0;
  bool sawEnd = false;
  for (;;) {
    int c = s.read();
    if (c < 0) break;
    if (c == '\n') { sawEnd = true; break; }
    if (c == '\r') {
      int next = s.read();
      if (next != '\n') s.unread(next);
      sawEnd = true;
      break;
    }
    if (n == str.size) throwError(ErrorCode::rangecheck);
    stringData(str)[n++] = static_cast<uint8_t>(c);
  }
  str.size = n;
  I.pop(2);
  I.push(str);
  I.push(Object::makeBool(sawEnd));
}

// file string writestring -
void opWritestring(Interpreter& I) {
  Object& str = I.stringOperand(0);
  checkReadable(str);
  Stream& s = writableFile(I, 1);
  if (!s.write(stringData(str), str.size)) throwError(ErrorCode::ioerror);
  I.pop(2);
}

// file string writehexstring -
void opWritehexstring(Interpreter& I) {
  Object& str = I.stringOperand(0);
  checkReadable(str);
  Stream& s = writableFile(I, 1);
  std::string hex;
  static const char digits[] = "0123456789abcdef";
  for (uint8_t b : stringView(str)) { hex += digits[b >> 4]; hex += digits[b & 15]; }
  if (!s.write(hex)) throwError(ErrorCode::ioerror);
  I.pop(2);
}

// file bytesavailable int
void opBytesavailable(Interpreter& I) {
  Object& f = I.operandOfType(0, Type::File);
  int64_t n = streamOf(f).bytesAvailable();
  f = Object::makeInt(n);
}

// - flush -
void opFlush(Interpreter& I) { I.out().flush(); }

// file flushfile -
void opFlushfile(Interpreter& I) {
  Object& f = I.operandOfType(0, Type::File);
  Stream& s = streamOf(f);
  if (s.canWrite()) s.flush();
  else while (s.read() >= 0) {}  // an input file is read to its end
  I.pop();
}

// file resetfile -
void opResetfile(Interpreter& I) { I.operandOfType(0, Type::File); I.pop(); }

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
  I.pop();
  FILE* f = path.empty() ? nullptr : std::fopen(path.c_str(), "rb");
  if (!f) {
    I.push(Object::makeBool(false));
    return;
  }
  std::fseek(f, 0, SEEK_END);
  long size = std::ftell(f);
  std::fclose(f);
  I.push(Object::makeInt((size + 1023) / 1024));
  I.push(Object::makeInt(size));
  I.push(Object::makeInt(0));
  I.push(Object::makeInt(0));
  I.push(Object::makeBool(true));
}

// file fileposition int
void opFileposition(Interpreter& I) {
  Object& f = I.operandOfType(0, Type::File);
  f = Object::makeInt(streamOf(f).position());
}

// file int setfileposition -
void opSetfileposition(Interpreter& I) {
  int64_t pos = I.integerOperand(0);
  Object& f = I.operandOfType(1, Type::File);
  if (!streamOf(f).seek(pos)) throwError(ErrorCode::ioerror);
  I.pop(2);
}

// string run -
void opRun(Interpreter& I) {
  std::string name = stringArg(I, 0);
  bool missing = false;
  std::string path = I.filePolicy.resolveForRead(name, missing);
  if (path.empty()) throwError(missing ? ErrorCode::undefinedfilename : ErrorCode::invalidfileaccess);
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throwError(ErrorCode::undefinedfilename);
  Object file = I.newFileObject(std::make_shared<StdioStream>(f, name, true, false, true), true);
  I.pop();
  I.pushExec(I.operatorObject("%run_barrier"));
  I.pushExec(file);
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
  if (unlink(name.c_str()) != 0) throwError(ErrorCode::undefinedfilename);
  I.pop();
}

// old new renamefile -
void opRenamefile(Interpreter& I) {
  std::string to = stringArg(I, 0), from = stringArg(I, 1);
  if (!I.filePolicy.mayDelete(from) || !I.filePolicy.mayDelete(to)) throwError(ErrorCode::invalidfileaccess);
  if (std::rename(from.c_str(), to.c_str()) != 0) throwError(ErrorCode::undefinedfilename);
  I.pop(2);
}

// template proc scratch filenameforall -
void opFilenameforall(Interpreter& I) {
  I.stringOperand(0);
  I.procOperand(1);
  I.stringOperand(2);
  if (!I.filePolicy.mayEnumerate()) throwError(ErrorCode::invalidfileaccess);
  // Enumerating the file system is refused under SAFER; without it, nothing is enumerated yet.
  I.pop(3);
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
  I.need(1);
  writeOut(I, cvsText(I, I.operand(0)) + "\n");
  I.pop();
}

// any =only -
void opEqualsOnly(Interpreter& I) {
  I.need(1);
  writeOut(I, cvsText(I, I.operand(0)));
  I.pop();
}

// any == -
void opEqualsEquals(Interpreter& I) {
  I.need(1);
  writeOut(I, syntaxForm(I, I.operand(0)) + "\n");
  I.pop();
}

// any ==only -
void opEqualsEqualsOnly(Interpreter& I) {
  I.need(1);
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

// int setobjectformat -   (binary object output is not produced; the setting is accepted)
void opSetobjectformat(Interpreter& I) {
  int64_t f = I.integerOperand(0);
  if (f < 0 || f > 4) throwError(ErrorCode::rangecheck);
  I.pop();
}

const OperatorDef kFileOperators[] = {
    {"file", opFile},           {"closefile", opClosefile},       {"read", opRead},
    {"write", opWrite},         {"readstring", opReadstring},     {"readhexstring", opReadhexstring},
    {"readline", opReadline},   {"writestring", opWritestring},   {"writehexstring", opWritehexstring},
    {"bytesavailable", opBytesavailable}, {"flush", opFlush},     {"flushfile", opFlushfile},
    {"resetfile", opResetfile}, {"status", opStatus},             {"fileposition", opFileposition},
    {"setfileposition", opSetfileposition}, {"run", opRun},       {"currentfile", opCurrentfile},
    {"deletefile", opDeletefile}, {"renamefile", opRenamefile},   {"filenameforall", opFilenameforall},
    {"print", opPrint},         {"=", opEquals},                  {"=only", opEqualsOnly},
    {"==", opEqualsEquals},     {"==only", opEqualsEqualsOnly},   {"stack", opStack},
    {"pstack", opPstack},       {"setobjectformat", opSetobjectformat}, {"=print", opEqualsOnly},
};

}  // namespace

void registerFileOperators(Interpreter& I) { I.registerOperators(kFileOperators); }

}  // namespace sinew::operators
