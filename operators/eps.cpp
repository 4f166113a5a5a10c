// EPS files as Ghostscript runs them: see eps.h.
#include "operators/eps.h"

#include <algorithm>
#include <array>
#include <string_view>

#include "interp/dict.h"
#include "interp/stream.h"
#include "operators/graphics_state.h"
#include "operators/internal.h"
#include "operators/operators.h"

namespace sinew::operators {

using namespace interp;

namespace {

// The PostScript section of a DOS EPS file: `length` bytes from `start` of a disk file.
class SectionStream final : public Stream {
 public:
  SectionStream(FILE* file, std::string name, long start, uint32_t length)
      : file_(file), start_(start), length_(length) {
    name_ = std::move(name);
    if (std::fseek(file_, start_, SEEK_SET) != 0) failed_ = true;
  }
  ~SectionStream() override { SectionStream::close(); }
  void close() override {
    if (closed_) return;
    closed_ = true;
    std::fclose(file_);
  }
  bool canRead() const override { return !closed_; }
  bool seek(int64_t pos) override {
    if (closed_ || pos < 0 || pos > length_ || std::fseek(file_, start_ + pos, SEEK_SET) != 0) return false;
    read_ = static_cast<uint32_t>(pos);
    setPosition(pos);
    return true;
  }

 protected:
  int readByte() override {
    if (closed_ || failed_ || read_ >= length_) return -1;
    int c = std::getc(file_);
    if (c == EOF) {
      if (std::ferror(file_)) failed_ = true;
      return -1;
    }
    ++read_;
    return c;
  }

 private:
  FILE* file_;
  long start_;
  uint32_t length_;
  uint32_t read_ = 0;
};

uint32_t littleEndian32(const uint8_t* p) {
  return p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<uint32_t>(p[3]) << 24);
}

// What gs's .runEPS records before the file runs, to undo after it.
struct EpsJob final : ExternalStore {
  size_t operandDepth = 0, dictDepth = 0;
  int pagesBefore = 0;
  Object save;          // the save taken before the file ran
  bool showing = false;  // the page is being shown; the next step is the cleanup
  size_t byteSize() const override { return sizeof(*this); }
  void forEachReference(const std::function<void(const Object&)>& visit) const override { visit(save); }
};

// job %eps_end -: after the EPS file (and again after the showpage it may need).
void opEpsEnd(Interpreter& I) {
  auto& job = continuationState<EpsJob>(I);
  if (!job.showing && graphicsOf(I).pagesShown == job.pagesBefore) {
    // No page yet: `/showpage load exec`, whatever showpage is now, then come back here.
    job.showing = true;
    I.pushExec(internalOp(I, InternalOp::EpsEnd));
    I.pushExec(I.vm.name("showpage", true));
    return;
  }
  Object save = job.save;
  I.execStack().pop_back();
  if (I.count() > job.operandDepth) I.pop(I.count() - job.operandDepth);
  while (I.dictStack().size() > job.dictDepth) I.endDict();
  I.push(save);
  I.pushExec(I.operatorObject("restore"));
}

// file %eps_run -: runs an EPS file as gs's .runEPS does.
void opEpsRun(Interpreter& I) {
  Object file = I.operandOfType(0, Type::File);
  I.pop();
  auto* job = I.vm.newExternal<EpsJob>();
  job->operandDepth = I.count();
  job->dictDepth = I.dictStack().size();
  job->pagesBefore = graphicsOf(I).pagesShown;
  job->save = saveVm(I);
  I.pushExec(Object::makeInternal(job));
  I.pushExec(internalOp(I, InternalOp::EpsEnd));
  I.pushExec(I.runBarrierOperator());
  file.setExecutable(true);
  I.pushExec(file);
}

bool epsDisabled(Interpreter& I) {
  return dictFindName(I.systemdict.dict, I.vm.names.intern("NOEPS")) != nullptr;
}

// gs peeks at "%!PS-Adobe-X.X EPSF-X.X": an EPS file has "EPSF" in those 23 bytes.
bool startsAsEps(std::string_view start) {
  return start.rfind("%!PS-Adobe-", 0) == 0 && start.substr(0, 23).find("EPSF") != std::string_view::npos;
}

}  // namespace

Object programFromFile(Interpreter& I, FILE* file, const std::string& name) {
  std::array<uint8_t, 30> head{};
  size_t got = std::fread(head.data(), 1, head.size(), file);
  std::string start(reinterpret_cast<const char*>(head.data()), std::min<size_t>(got, 23));
  std::shared_ptr<Stream> stream;
  if (got == head.size() && littleEndian32(head.data()) == 0xC6D3D0C5) {
    uint32_t offset = littleEndian32(head.data() + 4), length = littleEndian32(head.data() + 8);
    start.assign(std::min<uint32_t>(length, 23), '\0');
    if (std::fseek(file, static_cast<long>(offset), SEEK_SET) == 0) {
      start.resize(std::fread(start.data(), 1, start.size(), file));
    }
    stream = std::make_shared<SectionStream>(file, name, static_cast<long>(offset), length);
  } else {
    std::rewind(file);
    stream = std::make_shared<StdioStream>(file, name, true, false, true);
  }
  Object program = I.newFileObject(stream, true);
  if (!startsAsEps(start) || epsDisabled(I)) return program;
  // { file %eps_run }: the file is its operand.
  Object runner = I.vm.newArray(2);
  program.setExecutable(false);
  runner.array->elements[0] = program;
  runner.array->elements[1] = internalOp(I, InternalOp::EpsRun);
  runner.setExecutable(true);
  return runner;
}

void registerEpsOperators(Interpreter& I) {
  registerInternal(I, InternalOp::EpsRun, "%eps_run", opEpsRun);
  registerInternal(I, InternalOp::EpsEnd, "%eps_end", opEpsEnd);
}

}  // namespace sinew::operators
