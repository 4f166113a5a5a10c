// Dictionaries: growth, removal, and key normalisation.
#include <gtest/gtest.h>

#include "interp/dict.h"

namespace sinew::interp {
namespace {

class DictTest : public ::testing::Test {
 protected:
  DictStore* newDict(size_t capacity) { return vm.newDict(capacity).dict; }
  void put(DictStore* d, const Object& k, const Object& v) { dictPut(vm, d, normalizeKey(vm, k), v); }
  const Object* find(DictStore* d, const Object& k) { return dictFind(d, normalizeKey(vm, k)); }
  Vm vm;
};

TEST_F(DictTest, GrowsPastItsCapacity) {
  DictStore* d = newDict(1);
  for (int i = 0; i < 1000; ++i) put(d, Object::makeInt(i), Object::makeInt(i * 2));
  EXPECT_EQ(d->count, 1000u);
  EXPECT_GE(d->maxLength, 1000u);
  for (int i = 0; i < 1000; ++i) {
    const Object* v = find(d, Object::makeInt(i));
    ASSERT_NE(v, nullptr) << i;
    EXPECT_EQ(v->integer, i * 2);
  }
}

TEST_F(DictTest, ReplacingKeepsTheCount) {
  DictStore* d = newDict(4);
  put(d, vm.name("a"), Object::makeInt(1));
  put(d, vm.name("a"), Object::makeInt(2));
  EXPECT_EQ(d->count, 1u);
  EXPECT_EQ(find(d, vm.name("a"))->integer, 2);
}

TEST_F(DictTest, RemovalAndReinsertion) {
  DictStore* d = newDict(4);
  for (int i = 0; i < 50; ++i) put(d, Object::makeInt(i), Object::makeInt(i));
  for (int i = 0; i < 50; i += 2) EXPECT_TRUE(dictRemove(vm, d, Object::makeInt(i)));
  EXPECT_FALSE(dictRemove(vm, d, Object::makeInt(0)));
  EXPECT_EQ(d->count, 25u);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(find(d, Object::makeInt(i)) != nullptr, i % 2 == 1) << i;
  for (int i = 100; i < 200; ++i) put(d, Object::makeInt(i), Object::makeInt(i));
  EXPECT_EQ(d->count, 125u);
  EXPECT_EQ(find(d, Object::makeInt(1))->integer, 1);
}

TEST_F(DictTest, IntegralRealKeyIsTheInteger) {
  DictStore* d = newDict(4);
  put(d, Object::makeInt(1), Object::makeInt(10));
  const Object* v = find(d, Object::makeReal(1.0f));
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->integer, 10);
  put(d, Object::makeReal(1.0f), Object::makeInt(11));
  EXPECT_EQ(d->count, 1u);
  EXPECT_EQ(find(d, Object::makeReal(1.5f)), nullptr);
}

TEST_F(DictTest, StringKeysAreNames) {
  DictStore* d = newDict(4);
  put(d, vm.newString("key"), Object::makeInt(7));
  const Object* v = find(d, vm.name("key"));
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->integer, 7);
  EXPECT_EQ(normalizeKey(vm, vm.newString("key")).type, Type::Name);
}

TEST_F(DictTest, ExecutableAndLiteralNamesAreOneKey) {
  DictStore* d = newDict(4);
  put(d, vm.name("n", true), Object::makeInt(1));
  EXPECT_NE(find(d, vm.name("n", false)), nullptr);
}

TEST_F(DictTest, InsertionOrderIteration) {
  DictStore* d = newDict(4);
  const char* keys[] = {"z", "a", "m"};
  for (const char* k : keys) put(d, vm.name(k), Object::makeNull());
  int seen = 0;
  for (int64_t pos = dictNextLive(d, 0); pos >= 0; pos = dictNextLive(d, pos + 1)) {
    EXPECT_EQ(vm.names.text(d->entries[pos].key.name), keys[seen]);
    ++seen;
  }
  EXPECT_EQ(seen, 3);
}

TEST_F(DictTest, ObjectsEqualIsIdentityForCompositesAndValueForNumbers) {
  EXPECT_TRUE(objectsEqual(vm.name("ab"), vm.name("ab", true)));
  EXPECT_FALSE(objectsEqual(vm.name("ab"), vm.name("ac")));
  Object a = vm.newArray(1);
  EXPECT_TRUE(objectsEqual(a, a));
  EXPECT_FALSE(objectsEqual(a, vm.newArray(1)));
  EXPECT_TRUE(objectsEqual(Object::makeInt(2), Object::makeReal(2.0f)));
}

}  // namespace
}  // namespace sinew::interp
