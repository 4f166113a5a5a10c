// program_seeds OUTDIR FILE...: translates PostScript files into the operator-program fuzzer's
// input format (program_encoding.h), one OUTDIR/<name>.bin per file, as its seed corpus. Names
// that are operators become those operators; the names the format has stay; every other name
// is mapped onto one of the general names, the same one wherever it appears. A file is
// translated up to its first syntax error.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz/fuzz_job.h"
#include "fuzz/program_encoding.h"
#include "interp/errors.h"
#include "interp/scanner.h"

using namespace sinew;
using interp::Object;
using interp::Type;

namespace {

uint8_t nameIndex(std::string_view text) {
  const auto* found = std::find(std::begin(fuzz::kNames), std::end(fuzz::kNames), text);
  if (found != std::end(fuzz::kNames)) return static_cast<uint8_t>(found - std::begin(fuzz::kNames));
  size_t general = std::hash<std::string_view>{}(text) % fuzz::kGeneralNames;
  return static_cast<uint8_t>(std::size(fuzz::kNames) - fuzz::kGeneralNames + general);
}

void putWord(std::vector<uint8_t>& out, uint32_t value) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>(value >> (8 * i)));
}

void putOperator(std::vector<uint8_t>& out, interp::OperatorId id) {
  out.push_back(static_cast<uint8_t>((id >> 8) & 0x7f));
  out.push_back(static_cast<uint8_t>(id & 0xff));
}

void encode(interp::Interpreter& I, const Object& o, std::vector<uint8_t>& out) {
  switch (o.type) {
    case Type::Integer:
      if (o.integer >= -4 && o.integer <= 11) {
        out.push_back(static_cast<uint8_t>(fuzz::kTagSmallInteger + o.integer + 4));
      } else {
        out.push_back(fuzz::kTagInteger);
        putWord(out, static_cast<uint32_t>(std::clamp<int64_t>(o.integer, INT32_MIN, INT32_MAX)));
      }
      break;
    case Type::Real:
      out.push_back(fuzz::kTagReal);
      putWord(out, std::bit_cast<uint32_t>(o.real));
      break;
    case Type::Boolean: out.push_back(o.boolean ? fuzz::kTagTrue : fuzz::kTagFalse); break;
    case Type::Null: out.push_back(fuzz::kTagNull); break;
    case Type::Operator: putOperator(out, o.op); break;
    case Type::String: {
      size_t length = std::min<size_t>(o.size, 255);
      out.push_back(fuzz::kTagString);
      out.push_back(static_cast<uint8_t>(length));
      const auto& bytes = o.string->bytes;
      out.insert(out.end(), bytes.begin() + o.offset, bytes.begin() + o.offset + length);
      break;
    }
    case Type::Name: {
      const Object* value = I.lookup(Object::makeName(o.name, false));
      if (value && value->type == Type::Operator) {
        if (!o.isExecutable()) out.push_back(fuzz::kTagOperatorName);
        putOperator(out, value->op);
        break;
      }
      out.push_back(o.isExecutable() ? fuzz::kTagExecutableName : fuzz::kTagLiteralName);
      out.push_back(nameIndex(I.vm.names.text(o.name)));
      break;
    }
    case Type::Array:
    case Type::PackedArray:
      out.push_back(fuzz::kTagOpen);
      for (uint32_t i = 0; i < o.size; ++i) encode(I, o.array->elements[o.offset + i], out);
      out.push_back(fuzz::kTagClose);
      break;
    default: break;
  }
}

std::vector<uint8_t> translate(interp::Interpreter& I, const std::vector<uint8_t>& source) {
  interp::ScannerContext context{I.vm, [&I](interp::NameId id) -> std::optional<Object> {
                                   const Object* value = I.lookup(Object::makeName(id, false));
                                   return value ? std::optional<Object>(*value) : std::nullopt;
                                 }};
  interp::StringSource in(source.data(), source.size());
  std::vector<uint8_t> out;
  Object token;
  try {
    while (scanToken(context, in, token)) encode(I, token, out);
  } catch (const interp::PsError&) {
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s OUTDIR FILE...\n", argv[0]);
    return 2;
  }
  fuzz::FuzzJob job;
  job.I.vm.setMemoryLimit(1u << 30);  // the scanned files, not a fuzzed job
  for (int i = 2; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    std::vector<uint8_t> source((std::istreambuf_iterator<char>(in)), {});
    std::vector<uint8_t> program = translate(job.I, source);
    if (program.empty()) continue;
    std::filesystem::path name = std::filesystem::path(argv[1]) /
                                 (std::filesystem::path(argv[i]).stem().string() + ".bin");
    std::ofstream(name, std::ios::binary)
        .write(reinterpret_cast<const char*>(program.data()), static_cast<std::streamsize>(program.size()));
    job.I.collectGarbage();
  }
  return 0;
}
