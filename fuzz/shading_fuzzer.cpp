// libFuzzer target: shading dictionaries through the shading reader and painter. The input's
// first bytes choose the ShadingType, colour space, bit widths, how DataSource is given (array,
// string or file) and a function (none, sampled, calculator, exponential); the bytes up to the
// first 0xff are PostScript put into the dictionary verbatim (entries the fuzzer invents); the
// rest is the mesh's data, the sampled function's samples or, mapped onto the calculator's
// operators, its procedure. The dictionary is shfilled and used as a shading pattern, then the
// page is shown (fuzz_job.h renders it).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fuzz/fuzz_job.h"
#include "interp/stream.h"

using namespace sinew;

namespace {

const char* const kCalculatorWords[] = {
    "abs", "add", "atan", "ceiling", "cos", "cvi", "cvr", "div", "exp", "floor", "idiv", "ln", "log",
    "mod", "mul", "neg", "round", "sin", "sqrt", "sub", "truncate", "and", "bitshift", "eq", "ge", "gt",
    "le", "lt", "ne", "not", "or", "xor", "copy", "dup", "exch", "index", "pop", "roll", "true", "false",
    "{", "}", "} if", "} ifelse", "0.5", "2", "-1", "3",
};

std::string hex(const uint8_t* data, size_t size) {
  static const char digits[] = "0123456789abcdef";
  std::string out = "<";
  for (size_t i = 0; i < size; ++i) out += {digits[data[i] >> 4], digits[data[i] & 15]};
  return out + ">";
}

std::string numbers(const uint8_t* data, size_t size) {
  std::string out = "[";
  for (size_t i = 0; i < size; ++i) out += std::to_string(static_cast<int>(data[i]) - 64) + " ";
  return out + "]";
}

std::string calculator(const uint8_t* data, size_t size) {
  std::string out = "{";
  for (size_t i = 0; i < size && i < 256; ++i) {
    out += " ";
    out += kCalculatorWords[data[i] % (sizeof kCalculatorWords / sizeof *kCalculatorWords)];
  }
  return out + " }";
}

std::string program(const uint8_t* data, size_t size) {
  if (size < 6) return "";
  static const char* const spaces[] = {"/DeviceGray", "/DeviceRGB", "/DeviceCMYK"};
  static const int coordinateBits[] = {1, 2, 4, 8, 12, 16, 24, 32};
  static const int componentBits[] = {1, 2, 4, 8, 12, 16};
  static const int flagBits[] = {2, 4, 8};
  int type = 1 + data[0] % 7, space = data[0] / 7 % 3, components = space == 0 ? 1 : space == 1 ? 3 : 4;
  int source = data[4] % 3, function = data[4] / 3 % 4, inputs = type == 1 ? 2 : 1;
  int outputs = function == 0 && type >= 4 ? 0 : components;
  size_t split = 6;
  while (split < size && data[split] != 0xff) ++split;
  std::string verbatim(reinterpret_cast<const char*>(data + 6), split - 6);
  const uint8_t* rest = data + std::min(size, split + 1);
  size_t restSize = size - std::min(size, split + 1);

  std::string ps = "/sh << /ShadingType " + std::to_string(type) + " /ColorSpace " + spaces[space];
  ps += " /Coords [10 10 " + std::to_string(data[5]) + " 60 70 30] /Extend [true false] /Matrix [50 0 0 50 5 5]";
  ps += " /VerticesPerRow " + std::to_string(data[5] % 5);
  ps += " /BitsPerCoordinate " + std::to_string(coordinateBits[data[1] % 8]);
  ps += " /BitsPerComponent " + std::to_string(componentBits[data[2] % 6]);
  ps += " /BitsPerFlag " + std::to_string(flagBits[data[3] % 3]);
  ps += " /Decode [0 600 0 700";
  for (int i = 0; i < (outputs ? 1 : components); ++i) ps += " 0 1";
  ps += "]";
  std::string domain = inputs == 2 ? "[0 1 0 1]" : "[0 1]", range;
  for (int i = 0; i < components; ++i) range += " 0 1";
  std::string bytes = hex(rest, restSize);
  if (function == 1) {
    ps += " /Function << /FunctionType 0 /Domain " + domain + " /Range [" + range + "] /BitsPerSample " +
          std::to_string(coordinateBits[data[3] % 8]) + " /Size [" + std::to_string(1 + data[5] % 7) +
          (inputs == 2 ? " 3" : "") + "] /DataSource " + bytes + " >>";
  } else if (function == 2) {
    ps += " /Function << /FunctionType 4 /Domain " + domain + " /Range [" + range + "] /Function " +
          calculator(rest, restSize) + " >>";
  } else if (function == 3 || type <= 3) {
    ps += " /Function << /FunctionType 2 /Domain [0 1] /N " + std::to_string(data[5] % 4) + " /C1 [" + range + "] /C0 [" +
          range + "] >>";
  }
  if (type >= 4) {
    if (source == 0) ps += " /DataSource " + numbers(rest, restSize);
    else if (source == 1) ps += " /DataSource " + bytes;
    else ps += " /DataSource " + bytes.substr(1) + " /ASCIIHexDecode filter";  // a file
  }
  ps += " " + verbatim + "\n>> def\n";
  ps += "{ sh shfill } stopped pop clear\n";
  ps += "{ << /PatternType 2 /Shading sh >> matrix makepattern setpattern 0 0 300 300 rectfill } stopped pop\n";
  ps += "showpage\n";
  return ps;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text = program(data, size);
  if (text.empty()) return 0;
  fuzz::FuzzJob job;
  interp::Object file = job.I.newFileObject(
      std::make_shared<interp::MemoryStream>(std::vector<uint8_t>(text.begin(), text.end()), "%fuzz"));
  file.setExecutable(true);
  job.I.runJob(file);
  return 0;
}
