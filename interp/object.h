// The PostScript object: a small tagged value, as Lua's TValue - a tag byte, attribute bits and
// a payload. Simple objects (integers, reals, names, operators...) live entirely in the value;
// composite objects (strings, arrays, dictionaries, files, saves) point at a store owned by the
// VM, and several objects can share one store (getinterval shares, put is seen by all).
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

namespace sinew::interp {

enum class Type : uint8_t {
  Null, Integer, Real, Boolean, Name, Operator, Mark,  // simple
  String, Array, PackedArray, Dictionary, File, Save, GState, FontID,  // composite
  Internal,  // state of an operator in progress, kept on the execution stack; never an operand
};

inline bool isComposite(Type t) { return t >= Type::String; }

enum class Access : uint8_t { Unlimited = 0, ReadOnly = 1, ExecuteOnly = 2, None = 3 };

struct GcObject;
struct StringStore;
struct ArrayStore;
struct DictStore;
struct FileStore;
struct SaveStore;
struct ExternalStore;

using NameId = uint32_t;
using OperatorId = uint32_t;

struct Object {
  Type type = Type::Null;
  uint8_t flags = 0;   // bit 0: executable; bits 1-2: Access (strings and arrays; dicts keep theirs)
  uint16_t reserved = 0;
  uint32_t size = 0;   // strings and arrays: length of this view
  uint32_t offset = 0; // strings and arrays: start of this view in its store
  uint32_t reserved2 = 0;
  union {
    int64_t integer;
    float real;
    bool boolean;
    NameId name;
    OperatorId op;
    GcObject* gc;
    StringStore* string;
    ArrayStore* array;
    DictStore* dict;
    FileStore* file;
    SaveStore* save;
    ExternalStore* external;
  };

  Object() : integer(0) {}

  static Object makeNull() { return Object(); }
  static Object makeInt(int64_t v) { Object o; o.type = Type::Integer; o.integer = v; return o; }
  // The payload is always written whole (8 bytes): a narrower store into it, read back soon
  // after as the whole object is copied, stalls the load until the store retires.
  static Object makeReal(float v) {
    Object o; o.type = Type::Real; o.integer = std::bit_cast<uint32_t>(v); return o;
  }
  static Object makeBool(bool v) { Object o; o.type = Type::Boolean; o.integer = v ? 1 : 0; return o; }
  static Object makeMark() { Object o; o.type = Type::Mark; return o; }
  static Object makeName(NameId id, bool executable) {
    Object o; o.type = Type::Name; o.integer = id; o.setExecutable(executable); return o;
  }
  // The state of an operator in progress (Type::Internal), for the execution stack.
  static Object makeInternal(ExternalStore* state) {
    Object o; o.type = Type::Internal; o.external = state; return o;
  }
  static Object makeOperator(OperatorId id) {
    Object o; o.type = Type::Operator; o.integer = id; o.setExecutable(true); return o;
  }

  bool isExecutable() const { return flags & 1; }
  void setExecutable(bool e) { flags = static_cast<uint8_t>(e ? (flags | 1) : (flags & ~1)); }
  Access access() const { return static_cast<Access>((flags >> 1) & 3); }
  void setAccess(Access a) { flags = static_cast<uint8_t>((flags & ~6) | (static_cast<int>(a) << 1)); }

  bool isNumber() const { return type == Type::Integer || type == Type::Real; }
  double number() const { return type == Type::Integer ? static_cast<double>(integer) : real; }
  bool isArrayLike() const { return type == Type::Array || type == Type::PackedArray; }
  bool isProcedure() const { return isArrayLike() && isExecutable(); }
};

static_assert(sizeof(Object) == 24, "Object should stay small");
static_assert(std::endian::native == std::endian::little,
              "the narrow payloads are written as the low bytes of `integer`");

}  // namespace sinew::interp
