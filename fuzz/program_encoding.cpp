#include "fuzz/program_encoding.h"

#include <algorithm>
#include <bit>
#include <optional>

namespace sinew::fuzz {

using interp::Object;

std::vector<Object> programOperators(const interp::Interpreter& I, bool withInternal) {
  std::vector<Object> operators;
  for (size_t id = 0; id < I.operatorCount(); ++id) {
    const std::string& name = I.operatorEntry(static_cast<interp::OperatorId>(id)).name;
    if (!withInternal && !name.empty() && name[0] == '%') continue;
    operators.push_back(Object::makeOperator(static_cast<interp::OperatorId>(id)));
  }
  return operators;
}

namespace {

class Decoder {
 public:
  Decoder(interp::Interpreter& I, const std::vector<Object>& operators,
          std::span<const uint8_t> data, size_t maxObjects)
      : I_(I), operators_(operators), data_(data), budget_(maxObjects) {}

  // Objects up to a kTagClose (or the end), as an executable array.
  Object procedure(int depth) {
    std::vector<Object> body;
    while (position_ < data_.size() && budget_ > 0) {
      --budget_;
      uint8_t tag = byte();
      if (tag == kTagClose) {
        if (depth > 0) break;
        continue;
      }
      if (tag == kTagOpen) {
        if (depth < kMaxDepth) body.push_back(procedure(depth + 1));
        continue;
      }
      if (auto object = simpleObject(tag)) body.push_back(*object);
    }
    Object array = I_.vm.newArray(body.size());
    for (size_t i = 0; i < body.size(); ++i) array.array->elements[i] = body[i];
    array.setExecutable(true);
    return array;
  }

 private:
  static constexpr int kMaxDepth = 32;

  uint8_t byte() { return position_ < data_.size() ? data_[position_++] : 0; }
  uint32_t word() {
    uint32_t value = 0;
    for (int i = 0; i < 4; ++i) value |= static_cast<uint32_t>(byte()) << (8 * i);
    return value;
  }
  const Object& pickOperator(uint8_t high) {
    size_t index = (static_cast<size_t>(high) << 8 | byte()) % operators_.size();
    return operators_[index];
  }
  Object name(bool executable) {
    return I_.vm.name(kNames[byte() % std::size(kNames)], executable);
  }

  std::optional<Object> simpleObject(uint8_t tag) {
    if (tag < kTagSmallInteger) return pickOperator(tag);
    if (tag < kTagInteger) return Object::makeInt(static_cast<int>(tag - kTagSmallInteger) - 4);
    switch (tag) {
      case kTagInteger: return Object::makeInt(static_cast<int32_t>(word()));
      case kTagReal: return Object::makeReal(std::bit_cast<float>(word()));
      case kTagString: {
        size_t length = std::min<size_t>(byte(), data_.size() - position_);
        Object string = I_.vm.newString(std::string_view(
            reinterpret_cast<const char*>(data_.data() + position_), length));
        position_ += length;
        return string;
      }
      case kTagLiteralName: return name(false);
      case kTagExecutableName: return name(true);
      case kTagTrue: return Object::makeBool(true);
      case kTagFalse: return Object::makeBool(false);
      case kTagNull: return Object::makeNull();
      case kTagArray: return I_.vm.newArray(byte());
      case kTagDictionary: return I_.vm.newDict(byte());
      case kTagOperatorName: {
        const Object& op = pickOperator(byte());
        return I_.vm.name(I_.operatorEntry(op.op).name, false);
      }
      default: return std::nullopt;
    }
  }

  interp::Interpreter& I_;
  const std::vector<Object>& operators_;
  std::span<const uint8_t> data_;
  size_t position_ = 0;
  size_t budget_;
};

}  // namespace

Object decodeProgram(interp::Interpreter& I, const std::vector<Object>& operators,
                     std::span<const uint8_t> data, size_t maxObjects) {
  return Decoder(I, operators, data, maxObjects).procedure(0);
}

}  // namespace sinew::fuzz
