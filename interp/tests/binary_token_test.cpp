// Binary tokens and binary object sequences: the scanner's reading, the writer, and what bad
// input gives (errors, never a crash or a blow-up).
#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "interp/binary_token.h"
#include "interp/errors.h"
#include "interp/scanner.h"

namespace sinew::interp {
namespace {

using namespace std::string_view_literals;

class BinaryTokenTest : public ::testing::Test {
 protected:
  // The first token of `bytes`; sets `sequence` as the scanner left ctx.scannedSequence.
  Object scan(std::string_view bytes) {
    StringSource in(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    ScannerContext ctx{vm, [this](NameId id) -> std::optional<Object> {
                         if (vm.names.text(id) == "add") return Object::makeInt(42);
                         return std::nullopt;
                       }};
    ctx.userNames = &userNames;
    Object t;
    EXPECT_TRUE(scanToken(ctx, in, t));
    sequence = ctx.scannedSequence;
    return t;
  }
  ErrorCode errorOf(std::string_view bytes) {
    try {
      scan(bytes);
    } catch (const PsError& e) {
      return e.code;
    }
    return ErrorCode::unregistered;
  }
  std::string text(const Object& o) {
    if (o.type == Type::Name) return std::string(vm.names.text(o.name));
    return std::string(reinterpret_cast<const char*>(o.string->bytes.data()) + o.offset, o.size);
  }
  const Object& element(const Object& a, size_t i) { return a.array->elements[a.offset + i]; }

  Vm vm;
  std::vector<std::optional<NameId>> userNames;
  bool sequence = false;
};

TEST_F(BinaryTokenTest, SystemNameTable) {
  EXPECT_EQ(systemName(0), "abs");
  EXPECT_EQ(systemName(225), "setpattern");
  EXPECT_EQ(systemName(226), std::nullopt);
  EXPECT_EQ(systemName(255), std::nullopt);
  EXPECT_EQ(systemName(256), "=");
  EXPECT_EQ(systemName(260), "[");
  EXPECT_EQ(systemName(375), "cleardictstack");
  EXPECT_EQ(systemName(376), "A");
  EXPECT_EQ(systemName(428), "setvmthreshold");
  EXPECT_EQ(systemName(480), "DeviceN");
  EXPECT_EQ(systemName(481), std::nullopt);
}

TEST_F(BinaryTokenTest, NumbersInBothByteOrders) {
  EXPECT_EQ(scan("\x84\x00\x00\x01\x00"sv).integer, 256);
  EXPECT_EQ(scan("\x85\x00\x00\x01\x00"sv).integer, 65536);
  EXPECT_EQ(scan("\x87\x00\x80"sv).integer, -32768);
  EXPECT_EQ(scan("\x88\xff"sv).integer, -1);
  EXPECT_EQ(scan("\x89\x00\x00\x00\x00\x05"sv).type, Type::Integer);  // no fraction bits
  EXPECT_FLOAT_EQ(scan("\x89\x01\x00\x00\x00\x05"sv).real, 2.5f);
  EXPECT_FLOAT_EQ(scan("\x89\xa1\x05\x00"sv).real, 2.5f);  // 16-bit, low byte first
  EXPECT_FLOAT_EQ(scan("\x8a\x3f\x80\x00\x00"sv).real, 1.0f);
  EXPECT_FLOAT_EQ(scan("\x8b\x00\x00\x80\x3f"sv).real, 1.0f);
  EXPECT_FALSE(sequence);
}

TEST_F(BinaryTokenTest, NamesFromBothTables) {
  Object add = scan("\x92\x01"sv);
  EXPECT_EQ(text(add), "add");
  EXPECT_TRUE(add.isExecutable());
  EXPECT_EQ(errorOf("\x93\x00"sv), ErrorCode::undefined);
  userNames = {std::nullopt, vm.names.intern("mine")};
  EXPECT_EQ(errorOf("\x93\x00"sv), ErrorCode::undefined);
  EXPECT_EQ(text(scan("\x93\x01"sv)), "mine");
}

TEST_F(BinaryTokenTest, SequenceIsFlaggedOnlyAtTheTop) {
  std::string seq("\x80\x01\x00\x0c\x01\x00\x00\x00\x00\x00\x00\x05", 12);
  Object top = scan(seq);
  EXPECT_TRUE(sequence);
  EXPECT_TRUE(top.isProcedure());
  EXPECT_EQ(element(top, 0).integer, 5);
  Object proc = scan("{" + seq + "}");
  EXPECT_FALSE(sequence);  // a procedure holding a sequence is pushed as procedures are
  EXPECT_TRUE(element(proc, 0).isProcedure());
}

TEST_F(BinaryTokenTest, WrittenSequencesReadBack) {
  // [7 -1.5 (ab) /nm {true null}] in every format
  Object inner = vm.newArray(2);
  inner.array->elements = {Object::makeBool(true), Object::makeNull()};
  inner.setExecutable(true);
  Object outer = vm.newArray(5);
  outer.array->elements = {Object::makeInt(7), Object::makeReal(-1.5f), vm.newString("ab"),
                           vm.name("nm"), inner};
  for (int format = 1; format <= kMaxObjectFormat; ++format) {
    std::string bytes = encodeObjectSequence(vm, outer, 9, format);
    EXPECT_EQ(static_cast<uint8_t>(bytes[0]), 127 + format);
    Object read = element(scan(bytes), 0);
    ASSERT_EQ(read.size, 5u) << format;
    EXPECT_EQ(element(read, 0).integer, 7);
    EXPECT_FLOAT_EQ(element(read, 1).real, -1.5f);
    EXPECT_EQ(text(element(read, 2)), "ab");
    EXPECT_EQ(text(element(read, 3)), "nm");
    const Object& proc = element(read, 4);
    EXPECT_TRUE(proc.isProcedure());
    EXPECT_TRUE(element(proc, 0).integer);
    EXPECT_EQ(element(proc, 1).type, Type::Null);
  }
}

TEST_F(BinaryTokenTest, WriterRefusals) {
  auto encodeError = [this](const Object& o) {
    try {
      encodeObjectSequence(vm, o, 0, 1);
    } catch (const PsError& e) {
      return e.code;
    }
    return ErrorCode::unregistered;
  };
  Object self = vm.newArray(1);
  self.array->elements[0] = self;  // contains itself: more than 65536 objects when unrolled
  EXPECT_EQ(encodeError(self), ErrorCode::limitcheck);
  EXPECT_EQ(encodeError(vm.newDict(1)), ErrorCode::typecheck);
  EXPECT_EQ(encodeError(Object::makeOperator(0)), ErrorCode::undefined);
  EXPECT_EQ(encodeError(vm.newString(70000)), ErrorCode::limitcheck);
}

TEST_F(BinaryTokenTest, ArrayContainingItselfIsShared) {
  Object top = scan(std::string("\x80\x01\x00\x0c\x09\x00\x00\x01\x00\x00\x00\x00", 12));
  const Object& a = element(top, 0);
  EXPECT_EQ(a.array, top.array);  // the view of slot 0, which is `a` itself
  EXPECT_EQ(a.offset, 0u);
}

// 2,000 arrays that all cover the same 2,000 slots: each slot is decoded once, not once per
// array (4 million decodings would be the quadratic blow-up).
TEST_F(BinaryTokenTest, OverlappingArraysDecodeOnce) {
  const uint32_t n = 2000;
  std::string body;
  for (uint32_t k = 0; k < n; ++k) {
    const char slot[8] = {'\x09', 0, char(n >> 8), char(n & 0xFF), 0, 0, 0, 0};  // array of all
    body.append(slot, 8);
  }
  uint32_t total = 8 + static_cast<uint32_t>(body.size());
  std::string seq = {'\x80', 0, 0, 1, char(total >> 24), char(total >> 16), char(total >> 8), char(total)};
  Object top = scan(seq + body);
  EXPECT_EQ(element(element(top, 0), n - 1).size, n);
}

TEST_F(BinaryTokenTest, EveryTruncationIsASyntaxError) {
  Object outer = vm.newArray(3);
  outer.array->elements = {vm.newString("text"), vm.name("n"), Object::makeReal(2.0f)};
  std::string bytes = encodeObjectSequence(vm, outer, 0, 2);
  for (size_t cut = 1; cut < bytes.size(); ++cut)
    EXPECT_EQ(errorOf(bytes.substr(0, cut)), ErrorCode::syntaxerror) << cut;
}

TEST_F(BinaryTokenTest, DeclaredSizeBeyondTheBudget) {
  vm.setMemoryLimit(vm.bytesInUse() + (1u << 20));
  EXPECT_EQ(errorOf(std::string("\x80\x00\x00\x01\x7f\xff\xff\xff", 8)), ErrorCode::VMerror);
}

}  // namespace
}  // namespace sinew::interp
