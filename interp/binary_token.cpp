#include "interp/binary_token.h"

#include <bit>
#include <cmath>
#include <vector>

#include "interp/errors.h"

namespace sinew::interp {

namespace {

// ---- The system name table ------------------------------------------------------------------

// PLRM Appendix F, indices 0-225 (226-255 are unassigned).
constexpr std::string_view kSystemNamesLow[] = {
    "abs", "add", "aload", "anchorsearch", "and", "arc", "arcn", "arct", "arcto", "array",
    "ashow", "astore", "awidthshow", "begin", "bind", "bitshift", "ceiling", "charpath", "clear",
    "cleartomark", "clip", "clippath", "closepath", "concat", "concatmatrix", "copy", "count",
    "counttomark", "currentcmykcolor", "currentdash", "currentdict", "currentfile", "currentfont",
    "currentgray", "currentgstate", "currenthsbcolor", "currentlinecap", "currentlinejoin",
    "currentlinewidth", "currentmatrix", "currentpoint", "currentrgbcolor", "currentshared",
    "curveto", "cvi", "cvlit", "cvn", "cvr", "cvrs", "cvs", "cvx", "def", "defineusername",
    "dict", "div", "dtransform", "dup", "end", "eoclip", "eofill", "eoviewclip", "eq", "exch",
    "exec", "exit", "file", "fill", "findfont", "flattenpath", "floor", "flush", "flushfile",
    "for", "forall", "ge", "get", "getinterval", "grestore", "gsave", "gstate", "gt",
    "identmatrix", "idiv", "idtransform", "if", "ifelse", "image", "imagemask", "index",
    "ineofill", "infill", "initviewclip", "inueofill", "inufill", "invertmatrix", "itransform",
    "known", "le", "length", "lineto", "load", "loop", "lt", "makefont", "matrix", "maxlength",
    "mod", "moveto", "mul", "ne", "neg", "newpath", "not", "null", "or", "pathbbox", "pathforall",
    "pop", "print", "printobject", "put", "putinterval", "rcurveto", "read", "readhexstring",
    "readline", "readstring", "rectclip", "rectfill", "rectstroke", "rectviewclip", "repeat",
    "restore", "rlineto", "rmoveto", "roll", "rotate", "round", "save", "scale", "scalefont",
    "search", "selectfont", "setbbox", "setcachedevice", "setcachedevice2", "setcharwidth",
    "setcmykcolor", "setdash", "setfont", "setgray", "setgstate", "sethsbcolor", "setlinecap",
    "setlinejoin", "setlinewidth", "setmatrix", "setrgbcolor", "setshared", "shareddict", "show",
    "showpage", "stop", "stopped", "store", "string", "stringwidth", "stroke", "strokepath",
    "sub", "systemdict", "token", "transform", "translate", "truncate", "type", "uappend",
    "ucache", "ueofill", "ufill", "undef", "upath", "userdict", "ustroke", "viewclip",
    "viewclippath", "where", "widthshow", "write", "writehexstring", "writeobject", "writestring",
    "wtranslation", "xor", "xshow", "xyshow", "yshow", "FontDirectory", "SharedFontDirectory",
    "Courier", "Courier-Bold", "Courier-BoldOblique", "Courier-Oblique", "Helvetica",
    "Helvetica-Bold", "Helvetica-BoldOblique", "Helvetica-Oblique", "Symbol", "Times-Bold",
    "Times-BoldItalic", "Times-Italic", "Times-Roman", "execuserobject", "currentcolor",
    "currentcolorspace", "currentglobal", "execform", "filter", "findresource", "globaldict",
    "makepattern", "setcolor", "setcolorspace", "setglobal", "setpagedevice", "setpattern",
};
// Indices 256-480.
constexpr std::string_view kSystemNamesHigh[] = {
    "=", "==", "ISOLatin1Encoding", "StandardEncoding", "[", "]", "atan", "banddevice",
    "bytesavailable", "cachestatus", "closefile", "colorimage", "condition", "copypage", "cos",
    "countdictstack", "countexecstack", "cshow", "currentblackgeneration", "currentcacheparams",
    "currentcolorscreen", "currentcolortransfer", "currentcontext", "currentflat",
    "currenthalftone", "currenthalftonephase", "currentmiterlimit", "currentobjectformat",
    "currentpacking", "currentscreen", "currentstrokeadjust", "currenttransfer",
    "currentundercolorremoval", "defaultmatrix", "definefont", "deletefile", "detach",
    "deviceinfo", "dictstack", "echo", "erasepage", "errordict", "execstack", "executeonly",
    "exp", "false", "filenameforall", "fileposition", "fork", "framedevice", "grestoreall",
    "handleerror", "initclip", "initgraphics", "initmatrix", "instroke", "inustroke", "join",
    "kshow", "ln", "lock", "log", "mark", "monitor", "noaccess", "notify", "nulldevice",
    "packedarray", "quit", "rand", "rcheck", "readonly", "realtime", "renamefile", "renderbands",
    "resetfile", "reversepath", "rootfont", "rrand", "run", "scheck", "setblackgeneration",
    "setcachelimit", "setcacheparams", "setcolorscreen", "setcolortransfer", "setfileposition",
    "setflat", "sethalftone", "sethalftonephase", "setmiterlimit", "setobjectformat",
    "setpacking", "setscreen", "setstrokeadjust", "settransfer", "setucacheparams",
    "setundercolorremoval", "sin", "sqrt", "srand", "stack", "status", "statusdict", "true",
    "ucachestatus", "undefinefont", "usertime", "ustrokepath", "version", "vmreclaim", "vmstatus",
    "wait", "wcheck", "xcheck", "yield", "defineuserobject", "undefineuserobject", "UserObjects",
    "cleardictstack", "A", "B", "C", "D", "E", "F", "G", "H", "I", "J", "K", "L", "M", "N", "O",
    "P", "Q", "R", "S", "T", "U", "V", "W", "X", "Y", "Z", "a", "b", "c", "d", "e", "f", "g", "h",
    "i", "j", "k", "l", "m", "n", "o", "p", "q", "r", "s", "t", "u", "v", "w", "x", "y", "z",
    "setvmthreshold", "<<", ">>", "currentcolorrendering", "currentdevparams", "currentoverprint",
    "currentpagedevice", "currentsystemparams", "currentuserparams", "defineresource",
    "findencoding", "gcheck", "glyphshow", "languagelevel", "product", "pstack", "resourceforall",
    "resourcestatus", "revision", "serialnumber", "setcolorrendering", "setdevparams",
    "setoverprint", "setsystemparams", "setuserparams", "startjob", "undefineresource",
    "GlobalFontDirectory", "ASCII85Decode", "ASCII85Encode", "ASCIIHexDecode", "ASCIIHexEncode",
    "CCITTFaxDecode", "CCITTFaxEncode", "DCTDecode", "DCTEncode", "LZWDecode", "LZWEncode",
    "NullEncode", "RunLengthDecode", "RunLengthEncode", "SubFileDecode", "CIEBasedA",
    "CIEBasedABC", "DeviceCMYK", "DeviceGray", "DeviceRGB", "Indexed", "Pattern", "Separation",
    "CIEBasedDEF", "CIEBasedDEFG", "DeviceN",
};

constexpr uint32_t kSystemNamesHighStart = 256;

// ---- Reading --------------------------------------------------------------------------------

[[noreturn]] void malformed() { throwError(ErrorCode::syntaxerror); }

// An unsigned number of `bytes` bytes (1 to 4) in the given byte order.
uint32_t readUnsigned(ByteSource& in, int bytes, bool bigEndian) {
  uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) {
    int c = in.get();
    if (c < 0) malformed();
    v = bigEndian ? (v << 8) | static_cast<uint32_t>(c) : v | (static_cast<uint32_t>(c) << (8 * i));
  }
  return v;
}

uint32_t loadUnsigned(const uint8_t* p, int bytes, bool bigEndian) {
  uint32_t v = 0;
  for (int i = 0; i < bytes; ++i)
    v = bigEndian ? (v << 8) | p[i] : v | (static_cast<uint32_t>(p[i]) << (8 * i));
  return v;
}

Object realFromBits(uint32_t bits) {
  float f = std::bit_cast<float>(bits);
  if (!std::isfinite(f)) throwError(ErrorCode::undefinedresult);  // as Ghostscript
  return Object::makeReal(f);
}

// A fixed-point number: an integer when there are no fraction bits, a real otherwise.
Object fixedPoint(int32_t value, int scale) {
  if (scale == 0) return Object::makeInt(value);
  return Object::makeReal(static_cast<float>(std::ldexp(static_cast<double>(value), -scale)));
}

// A number representation (the byte after tokens 137 and 149): 0-31 32-bit fixed point with r
// fraction bits, 32-47 16-bit fixed point, 48 IEEE real, 49 native real, all high byte first;
// the same plus 128, low byte first. Native reals are IEEE in the machine's (low-first) order.
struct NumberFormat {
  int bytes;
  bool bigEndian;
  bool ieee;
  int scale;
};

NumberFormat numberFormat(int r) {
  bool bigEndian = r < 128;
  int base = r & 127;
  if (base < 32) return {4, bigEndian, false, base};
  if (base < 48) return {2, bigEndian, false, base - 32};
  if (base == 48) return {4, bigEndian, true, 0};
  if (base == 49) return {4, std::endian::native == std::endian::big, true, 0};
  malformed();
}

Object readNumber(ByteSource& in, const NumberFormat& f) {
  uint32_t bits = readUnsigned(in, f.bytes, f.bigEndian);
  if (f.ieee) return realFromBits(bits);
  int32_t value = f.bytes == 2 ? static_cast<int16_t>(bits) : static_cast<int32_t>(bits);
  return fixedPoint(value, f.scale);
}

Object systemNameObject(Vm& vm, uint32_t index, bool executable) {
  auto text = systemName(index);
  if (!text) throwError(ErrorCode::undefined);
  return vm.name(*text, executable);
}

Object userNameObject(const ScannerContext& ctx, uint32_t index, bool executable) {
  if (!ctx.userNames || index >= ctx.userNames->size() || !(*ctx.userNames)[index])
    throwError(ErrorCode::undefined);
  return Object::makeName(*(*ctx.userNames)[index], executable);
}

// `size` bytes of the input, the buffer counted against the memory budget as it grows.
std::string readBytes(Vm& vm, ByteSource& in, size_t size) {
  std::string bytes;
  while (bytes.size() < size) {
    int c = in.get();
    if (c < 0) malformed();
    if (bytes.size() == bytes.capacity()) vm.checkBudget(2 * bytes.capacity() + 64);
    bytes.push_back(static_cast<char>(c));
  }
  return bytes;
}

// Token 149: r, a 16-bit count in r's byte order, then the numbers; a literal array.
Object scanNumberArray(Vm& vm, ByteSource& in) {
  int r = static_cast<int>(readUnsigned(in, 1, true));
  NumberFormat f = numberFormat(r);
  uint32_t count = readUnsigned(in, 2, r < 128);  // high byte first for native reals too, as gs
  std::vector<Object> numbers;
  numbers.reserve(count);
  for (uint32_t i = 0; i < count; ++i) numbers.push_back(readNumber(in, f));
  Object a = vm.newArray(count);
  std::copy(numbers.begin(), numbers.end(), a.array->elements.begin());
  return a;
}

// The objects of a binary object sequence, decoded from the bytes after its header. Only the
// objects reached from the top level are decoded (the rest of the bytes may be string text),
// each once: arrays are views of one store holding every 8-byte slot, as Ghostscript shares
// them (an array may contain itself), and strings are views of one string holding the bytes.
class SequenceDecoder {
 public:
  SequenceDecoder(ScannerContext& ctx, std::string data, bool bigEndian)
      : ctx_(ctx), data_(std::move(data)), bigEndian_(bigEndian), slotCount_(data_.size() / 8) {
    slots_ = ctx.vm.newArray(slotCount_);
    text_ = ctx.vm.newString(data_);
    next_.resize(slotCount_ + 1);
    for (size_t k = 0; k <= slotCount_; ++k) next_[k] = k;
  }

  // The top-level array of `count` objects, executable.
  Object decode(size_t count) {
    pending_.push_back({0, count});
    while (!pending_.empty()) {
      auto [start, end] = pending_.back();
      pending_.pop_back();
      for (size_t k = undecodedFrom(start); k < end; k = undecodedFrom(k + 1)) {
        next_[k] = k + 1;
        slots_.array->elements[k] = decodeSlot(k);
      }
    }
    Object top = view(0, count);
    top.setExecutable(true);
    return top;
  }

 private:
  // The first slot at or after k not decoded yet (a union-find "next" chain, path halving), so
  // arrays that overlap cost no more than the slots they add.
  size_t undecodedFrom(size_t k) {
    while (next_[k] != k) {
      next_[k] = next_[next_[k]];
      k = next_[k];
    }
    return k;
  }

  Object view(size_t start, size_t count) const {
    Object a = slots_;
    a.offset = static_cast<uint32_t>(start);
    a.size = static_cast<uint32_t>(count);
    return a;
  }

  // Bytes [offset, offset + length) of the data, checked.
  void checkRange(uint64_t offset, uint64_t length) const {
    if (offset + length > data_.size()) malformed();
  }

  Object decodeName(uint32_t length, uint32_t value, bool executable) {
    if (length == 0) return userNameObject(ctx_, value, executable);
    if (length == 0xFFFF) return systemNameObject(ctx_.vm, value, executable);
    checkRange(value, length);
    return ctx_.vm.name(std::string_view(data_).substr(value, length), executable);
  }

  Object decodeSlot(size_t k) {
    const auto* p = reinterpret_cast<const uint8_t*>(data_.data()) + 8 * k;
    int type = p[0] & 0x7F;
    bool executable = p[0] & 0x80;
    uint32_t length = loadUnsigned(p + 2, 2, bigEndian_);
    uint32_t value = loadUnsigned(p + 4, 4, bigEndian_);
    Object o;
    switch (type) {
      case 0:  // null
      case 10:  // mark
        if (length != 0 || value != 0) malformed();
        if (type == 10) o = Object::makeMark();
        break;
      case 1:
        if (length != 0) malformed();
        o = Object::makeInt(static_cast<int32_t>(value));
        break;
      case 2:  // length 0: IEEE; 1-31: fixed point with that many fraction bits
        if (length > 31) malformed();
        o = length == 0 ? realFromBits(value) : fixedPoint(static_cast<int32_t>(value), static_cast<int>(length));
        break;
      case 3:
        return decodeName(length, value, executable);
      case 4:
        if (length != 0) malformed();
        o = Object::makeBool(value != 0);
        break;
      case 5:
        o = text_;
        o.size = 0;
        if (length != 0) {
          checkRange(value, length);
          o.offset = value;
          o.size = length;
        }
        break;
      case 6: {  // an immediately evaluated name: its value now
        Object name = decodeName(length, value, false);
        auto found = ctx_.immediateLookup ? ctx_.immediateLookup(name.name) : std::nullopt;
        if (!found) throwError(ErrorCode::undefined);
        return *found;
      }
      case 9:
        if (value % 8 != 0) malformed();
        checkRange(value, 8ull * length);
        pending_.push_back({value / 8, value / 8 + length});
        o = view(value / 8, length);
        break;
      default:
        malformed();
    }
    o.setExecutable(executable);
    return o;
  }

  ScannerContext& ctx_;
  std::string data_;
  bool bigEndian_;
  size_t slotCount_;
  Object slots_, text_;
  std::vector<size_t> next_;
  std::vector<std::pair<size_t, size_t>> pending_;  // slot ranges [start, end) to decode
};

// Tokens 128-131: the header (a short one, or 0 then 16-bit count and 32-bit length), then the
// objects and the text; the length counts the header.
Object scanSequence(ScannerContext& ctx, ByteSource& in, int first) {
  bool bigEndian = first == 128 || first == 130;
  uint32_t count = readUnsigned(in, 1, bigEndian);
  uint64_t total;
  size_t header = 4;
  if (count != 0) {
    total = readUnsigned(in, 2, bigEndian);
  } else {
    count = readUnsigned(in, 2, bigEndian);
    total = readUnsigned(in, 4, bigEndian);
    header = 8;
  }
  if (total < header + 8ull * count) malformed();
  size_t size = static_cast<size_t>(total - header);
  // The slots' store will take three times the bytes: known before reading them.
  ctx.vm.checkBudget(size / 8 * sizeof(Object));
  SequenceDecoder decoder(ctx, readBytes(ctx.vm, in, size), bigEndian);
  ctx.scannedSequence = true;
  return decoder.decode(count);
}

Object scanString(Vm& vm, ByteSource& in, int lengthBytes, bool bigEndian) {
  uint32_t length = readUnsigned(in, lengthBytes, bigEndian);
  return vm.newString(readBytes(vm, in, length));
}

}  // namespace

std::optional<std::string_view> systemName(uint32_t index) {
  constexpr uint32_t lowCount = std::size(kSystemNamesLow);
  constexpr uint32_t highCount = std::size(kSystemNamesHigh);
  if (index < lowCount) return kSystemNamesLow[index];
  if (index >= kSystemNamesHighStart && index - kSystemNamesHighStart < highCount)
    return kSystemNamesHigh[index - kSystemNamesHighStart];
  return std::nullopt;
}

Object scanBinaryToken(ScannerContext& ctx, ByteSource& in, int first) {
  Vm& vm = ctx.vm;
  switch (first) {
    case 128: case 129: case 130: case 131:
      return scanSequence(ctx, in, first);
    case 132: case 133:
      return Object::makeInt(static_cast<int32_t>(readUnsigned(in, 4, first == 132)));
    case 134: case 135:
      return Object::makeInt(static_cast<int16_t>(readUnsigned(in, 2, first == 134)));
    case 136:
      return Object::makeInt(static_cast<int8_t>(readUnsigned(in, 1, true)));
    case 137:
      return readNumber(in, numberFormat(static_cast<int>(readUnsigned(in, 1, true))));
    case 138: case 139:
      return realFromBits(readUnsigned(in, 4, first == 138));
    case 140:
      return realFromBits(readUnsigned(in, 4, std::endian::native == std::endian::big));
    case 141: {
      uint32_t b = readUnsigned(in, 1, true);
      if (b > 1) malformed();
      return Object::makeBool(b == 1);
    }
    case 142: return scanString(vm, in, 1, true);
    case 143: case 144: return scanString(vm, in, 2, first == 143);
    case 145: case 146: return systemNameObject(vm, readUnsigned(in, 1, true), first == 146);
    case 147: case 148: return userNameObject(ctx, readUnsigned(in, 1, true), first == 148);
    case 149: return scanNumberArray(vm, in);
    default: malformed();  // 150-159: unassigned
  }
}

// ---- Writing --------------------------------------------------------------------------------

namespace {

constexpr size_t kMaxSequenceObjects = 65536;  // as Ghostscript's writeobject

void appendUnsigned(std::string& out, uint32_t v, int bytes, bool bigEndian) {
  for (int i = 0; i < bytes; ++i) {
    int shift = bigEndian ? 8 * (bytes - 1 - i) : 8 * i;
    out.push_back(static_cast<char>((v >> shift) & 0xFF));
  }
}

// The text a string or name contributes after the objects.
std::string_view textOf(const NameTable& names, const Object& o) {
  if (o.type == Type::Name) return names.text(o.name);
  return {reinterpret_cast<const char*>(o.string->bytes.data()) + o.offset, o.size};
}

// Every object of the sequence, breadth first: the top-level object, then the elements of each
// array in the order the arrays come. Checks that each has a binary form.
std::vector<Object> flatten(const NameTable& names, const Object& top, size_t& textBytes) {
  std::vector<Object> objects{top};
  textBytes = 0;
  for (size_t k = 0; k < objects.size(); ++k) {
    Object o = objects[k];
    switch (o.type) {
      case Type::Null: case Type::Integer: case Type::Real: case Type::Boolean: case Type::Mark:
        break;
      case Type::String: case Type::Name: {
        size_t length = textOf(names, o).size();
        if (length > 0xFFFF) throwError(ErrorCode::limitcheck);
        textBytes += length;
        break;
      }
      case Type::Array: case Type::PackedArray: {
        if (objects.size() + o.size > kMaxSequenceObjects) throwError(ErrorCode::limitcheck);
        const Object* elements = o.array->elements.data() + o.offset;
        objects.insert(objects.end(), elements, elements + o.size);
        break;
      }
      case Type::Dictionary:
        throwError(ErrorCode::typecheck);
      default:
        throwError(ErrorCode::undefined);
    }
  }
  return objects;
}

}  // namespace

std::string encodeObjectSequence(Vm& vm, const Object& obj, uint8_t tag, int format) {
  const NameTable& names = vm.names;
  bool bigEndian = format == 1 || format == 3;
  size_t textBytes;
  std::vector<Object> objects = flatten(names, obj, textBytes);
  uint64_t body = 8ull * objects.size() + textBytes;
  vm.checkBudget(static_cast<size_t>(body));
  std::string out;
  out.reserve(static_cast<size_t>(body) + 8);
  out.push_back(static_cast<char>(127 + format));
  if (body <= 65531) {  // the short header: one top-level object, 16-bit length
    out.push_back(1);
    appendUnsigned(out, static_cast<uint32_t>(body + 4), 2, bigEndian);
  } else {
    out.push_back(0);
    appendUnsigned(out, 1, 2, bigEndian);
    appendUnsigned(out, static_cast<uint32_t>(body + 8), 4, bigEndian);
  }
  size_t nextChild = 1;                    // slot of the next array's first element
  uint32_t nextText = static_cast<uint32_t>(8 * objects.size());
  for (size_t k = 0; k < objects.size(); ++k) {
    const Object& o = objects[k];
    uint8_t type = 0;
    uint32_t length = 0, value = 0;
    switch (o.type) {
      case Type::Integer: type = 1; value = static_cast<uint32_t>(o.integer); break;  // low 32 bits, as gs
      case Type::Real: type = 2; value = std::bit_cast<uint32_t>(o.real); break;
      case Type::Boolean: type = 4; value = o.integer != 0; break;
      case Type::Mark: type = 10; break;
      case Type::String: case Type::Name:
        type = o.type == Type::Name ? 3 : 5;
        length = static_cast<uint32_t>(textOf(names, o).size());
        value = nextText;
        nextText += length;
        break;
      case Type::Array: case Type::PackedArray:
        type = 9;
        length = o.size;
        value = static_cast<uint32_t>(8 * nextChild);
        nextChild += o.size;
        break;
      default: break;  // null
    }
    out.push_back(static_cast<char>(type | (o.isExecutable() ? 0x80 : 0)));
    out.push_back(static_cast<char>(k == 0 ? tag : 0));
    appendUnsigned(out, length, 2, bigEndian);
    appendUnsigned(out, value, 4, bigEndian);
  }
  for (const Object& o : objects)
    if (o.type == Type::String || o.type == Type::Name) out.append(textOf(names, o));
  return out;
}

}  // namespace sinew::interp
