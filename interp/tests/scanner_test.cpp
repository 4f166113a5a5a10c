// The scanner, token kind by token kind, and its syntax errors.
#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "interp/dict.h"
#include "interp/scanner.h"

namespace sinew::interp {
namespace {

class ScannerTest : public ::testing::Test {
 protected:
  // Every token of `text`, or the error the scanner raised.
  std::vector<Object> scanAll(std::string_view text) {
    StringSource in(reinterpret_cast<const uint8_t*>(text.data()), text.size());
    ScannerContext ctx{vm, [this](NameId id) -> std::optional<Object> {
                         if (vm.names.text(id) == "known") return Object::makeInt(42);
                         return std::nullopt;
                       }};
    std::vector<Object> tokens;
    Object t;
    while (scanToken(ctx, in, t)) tokens.push_back(t);
    return tokens;
  }
  Object scanOne(std::string_view text) {
    auto tokens = scanAll(text);
    EXPECT_EQ(tokens.size(), 1u) << text;
    return tokens.empty() ? Object() : tokens[0];
  }
  ErrorCode errorOf(std::string_view text) {
    try {
      scanAll(text);
    } catch (const PsError& e) {
      return e.code;
    }
    ADD_FAILURE() << "no error for " << text;
    return ErrorCode::unregistered;
  }
  std::string bytes(const Object& s) {
    EXPECT_EQ(s.type, Type::String);
    return std::string(reinterpret_cast<const char*>(s.string->bytes.data()) + s.offset, s.size);
  }
  std::string nameText(const Object& n) { return std::string(vm.names.text(n.name)); }
  Vm vm;
};

TEST_F(ScannerTest, Integers) {
  EXPECT_EQ(scanOne("123").integer, 123);
  EXPECT_EQ(scanOne("-17").integer, -17);
  EXPECT_EQ(scanOne("+5").integer, 5);
  EXPECT_EQ(scanOne("9223372036854775807").integer, INT64_MAX);
  EXPECT_EQ(scanOne("99999999999999999999").type, Type::Real);
}

TEST_F(ScannerTest, Reals) {
  EXPECT_FLOAT_EQ(scanOne("1.5").real, 1.5f);
  EXPECT_FLOAT_EQ(scanOne(".5").real, 0.5f);
  EXPECT_FLOAT_EQ(scanOne("-1.").real, -1.0f);
  EXPECT_FLOAT_EQ(scanOne("1e3").real, 1000.0f);
  EXPECT_FLOAT_EQ(scanOne("2.5E-1").real, 0.25f);
}

TEST_F(ScannerTest, RadixNumbers) {
  EXPECT_EQ(scanOne("16#FF").integer, 255);
  EXPECT_EQ(scanOne("2#1010").integer, 10);
  EXPECT_EQ(scanOne("36#zz").integer, 1295);
  EXPECT_EQ(scanOne("16#FFFFFFFF").integer, 4294967295);
  EXPECT_EQ(scanOne("16#FFFFFFFFFFFFFFFF").integer, -1);
  EXPECT_EQ(errorOf("16#1FFFFFFFFFFFFFFFF"), ErrorCode::limitcheck);
  EXPECT_EQ(scanOne("2#102").type, Type::Name);  // a bad digit makes a name
}

TEST_F(ScannerTest, NamesLiteralAndExecutable) {
  Object lit = scanOne("/abc");
  EXPECT_EQ(lit.type, Type::Name);
  EXPECT_FALSE(lit.isExecutable());
  EXPECT_EQ(nameText(lit), "abc");
  Object exe = scanOne("abc");
  EXPECT_TRUE(exe.isExecutable());
  EXPECT_EQ(nameText(scanOne("1.2.3")), "1.2.3");
  EXPECT_EQ(nameText(scanOne("/ ")), "");
  auto two = scanAll("/a/b");
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(nameText(two[1]), "b");
}

TEST_F(ScannerTest, ImmediateNames) {
  EXPECT_EQ(scanOne("//known").integer, 42);
  EXPECT_EQ(errorOf("//unknown"), ErrorCode::undefined);
}

TEST_F(ScannerTest, StringEscapes) {
  EXPECT_EQ(bytes(scanOne("(a\\nb\\t\\r\\b\\f)")), "a\nb\t\r\b\f");
  EXPECT_EQ(bytes(scanOne("(\\(\\)\\\\)")), "()\\");
  EXPECT_EQ(bytes(scanOne("(\\101\\0623)")), "A23");
  EXPECT_EQ(bytes(scanOne("(\\q)")), "q");
  EXPECT_EQ(bytes(scanOne("(a\\\nb)")), "ab");
  EXPECT_EQ(bytes(scanOne("(a(b)c)")), "a(b)c");
  EXPECT_EQ(bytes(scanOne("(a\r\nb)")), "a\nb");
}

TEST_F(ScannerTest, HexAndAscii85Strings) {
  EXPECT_EQ(bytes(scanOne("<48 65 6c6C>")), "Hell");
  EXPECT_EQ(bytes(scanOne("<414>")), "A@");
  EXPECT_EQ(bytes(scanOne("<~87cURD]i,\"Ebo7~>")), "Hello World");
  EXPECT_EQ(bytes(scanOne("<~z~>")), std::string(4, '\0'));
  EXPECT_EQ(errorOf("<4G>"), ErrorCode::syntaxerror);
  EXPECT_EQ(errorOf("<~ab{~>"), ErrorCode::syntaxerror);
}

TEST_F(ScannerTest, NestedProcedures) {
  Object proc = scanOne("{ 1 { 2 { 3 } } add }");
  ASSERT_TRUE(proc.isProcedure());
  ASSERT_EQ(proc.size, 3u);
  Object inner = proc.array->elements[proc.offset + 1];
  ASSERT_TRUE(inner.isProcedure());
  Object innermost = inner.array->elements[inner.offset + 1];
  ASSERT_EQ(innermost.size, 1u);
  EXPECT_EQ(innermost.array->elements[innermost.offset].integer, 3);
  EXPECT_TRUE(proc.array->elements[proc.offset + 2].isExecutable());
}

TEST_F(ScannerTest, SelfDelimitingNames) {
  auto tokens = scanAll("[1(a)]<<>>");
  ASSERT_EQ(tokens.size(), 6u);
  EXPECT_EQ(nameText(tokens[0]), "[");
  EXPECT_EQ(tokens[2].type, Type::String);
  EXPECT_EQ(nameText(tokens[3]), "]");
  EXPECT_EQ(nameText(tokens[4]), "<<");
  EXPECT_EQ(nameText(tokens[5]), ">>");
}

TEST_F(ScannerTest, CommentsAreSkipped) {
  auto tokens = scanAll("1 % two three\n4");
  ASSERT_EQ(tokens.size(), 2u);
  EXPECT_EQ(tokens[1].integer, 4);
}

TEST_F(ScannerTest, SyntaxErrors) {
  EXPECT_EQ(errorOf("}"), ErrorCode::syntaxerror);
  EXPECT_EQ(errorOf("{ 1 2"), ErrorCode::syntaxerror);
  EXPECT_EQ(errorOf("(abc"), ErrorCode::syntaxerror);
  EXPECT_EQ(errorOf(")"), ErrorCode::syntaxerror);
  EXPECT_EQ(errorOf(">"), ErrorCode::syntaxerror);
}

TEST_F(ScannerTest, DeepNestingIsLimitedNotACrash) {
  std::string deep(100000, '{');
  EXPECT_NE(errorOf(deep), ErrorCode::unregistered);
}

}  // namespace
}  // namespace sinew::interp
