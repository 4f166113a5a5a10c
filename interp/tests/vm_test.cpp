// The VM: save/restore undo of arrays and dictionaries, and the collector.
#include <gtest/gtest.h>

#include "interp/dict.h"
#include "interp/vm.h"

namespace sinew::interp {
namespace {

class VmTest : public ::testing::Test {
 protected:
  void setElement(const Object& a, size_t i, const Object& v) {
    vm.noteChange(a.array);
    a.array->elements[a.offset + i] = v;
  }
  int64_t element(const Object& a, size_t i) { return a.array->elements[a.offset + i].integer; }
  void collectWithRoots(std::vector<Object> roots) {
    vm.collect([&](const std::function<void(const Object&)>& mark) {
      for (const Object& o : roots) mark(o);
    });
  }
  Vm vm;
};

TEST_F(VmTest, RestoreUndoesArrayChanges) {
  Object a = vm.newArray(2);
  setElement(a, 0, Object::makeInt(1));
  SaveStore* s = vm.save();
  setElement(a, 0, Object::makeInt(2));
  setElement(a, 0, Object::makeInt(3));
  EXPECT_EQ(element(a, 0), 3);
  vm.restore(s);
  EXPECT_EQ(element(a, 0), 1);
  EXPECT_EQ(vm.saveLevel(), 0u);
}

TEST_F(VmTest, RestoreUndoesDictionaryChanges) {
  Object d = vm.newDict(2);
  dictPut(vm, d.dict, vm.name("kept"), Object::makeInt(1));
  SaveStore* s = vm.save();
  dictPut(vm, d.dict, vm.name("added"), Object::makeInt(2));
  dictRemove(vm, d.dict, vm.name("kept"));
  for (int i = 0; i < 100; ++i) dictPut(vm, d.dict, Object::makeInt(i), Object::makeInt(i));
  vm.restore(s);
  EXPECT_EQ(d.dict->count, 1u);
  EXPECT_NE(dictFind(d.dict, vm.name("kept")), nullptr);
  EXPECT_EQ(dictFind(d.dict, vm.name("added")), nullptr);
}

TEST_F(VmTest, NestedSavesRestoreInnerThenOuter) {
  Object a = vm.newArray(1);
  setElement(a, 0, Object::makeInt(0));
  SaveStore* outer = vm.save();
  setElement(a, 0, Object::makeInt(1));
  SaveStore* inner = vm.save();
  setElement(a, 0, Object::makeInt(2));
  EXPECT_EQ(vm.saveLevel(), 2u);
  vm.restore(inner);
  EXPECT_EQ(element(a, 0), 1);
  vm.restore(outer);
  EXPECT_EQ(element(a, 0), 0);
}

TEST_F(VmTest, RestoringOuterInvalidatesInner) {
  Object a = vm.newArray(1);
  SaveStore* outer = vm.save();
  SaveStore* inner = vm.save();
  setElement(a, 0, Object::makeInt(5));
  vm.restore(outer);
  EXPECT_EQ(a.array->elements[0].type, Type::Null);
  EXPECT_FALSE(inner->valid);
  EXPECT_FALSE(outer->valid);
}

TEST_F(VmTest, StringsAreNotRestored) {
  Object str = vm.newString("abc");
  SaveStore* s = vm.save();
  str.string->bytes[0] = 'X';
  vm.restore(s);
  EXPECT_EQ(str.string->bytes[0], 'X');
}

TEST_F(VmTest, CreatedAfter) {
  Object before = vm.newArray(1);
  SaveStore* s = vm.save();
  Object after = vm.newArray(1);
  EXPECT_FALSE(vm.createdAfter(before, s));
  EXPECT_TRUE(vm.createdAfter(after, s));
  EXPECT_FALSE(vm.createdAfter(Object::makeInt(1), s));
  vm.setGlobalMode(true);
  Object global = vm.newArray(1);
  vm.setGlobalMode(false);
  EXPECT_FALSE(vm.createdAfter(global, s));
  vm.restore(s);
}

TEST_F(VmTest, GlobalStoresAreNotRestored) {
  vm.setGlobalMode(true);
  Object g = vm.newArray(1);
  vm.setGlobalMode(false);
  SaveStore* s = vm.save();
  setElement(g, 0, Object::makeInt(9));
  vm.restore(s);
  EXPECT_EQ(element(g, 0), 9);
}

TEST_F(VmTest, CollectorFreesUnreachableAndKeepsReachable) {
  Object kept = vm.newArray(10);
  Object child = vm.newString("child");
  setElement(kept, 3, child);
  collectWithRoots({kept});
  size_t baseline = vm.bytesInUse();
  for (int i = 0; i < 100; ++i) vm.newArray(1000);
  EXPECT_GT(vm.bytesInUse(), baseline + 100 * 1000 * sizeof(Object) / 2);
  collectWithRoots({kept});
  EXPECT_EQ(vm.bytesInUse(), baseline);
  // What the kept array holds survived (ASan would report a use after free here otherwise).
  Object survivor = kept.array->elements[3];
  ASSERT_EQ(survivor.type, Type::String);
  EXPECT_EQ(survivor.string->bytes[0], 'c');
}

TEST_F(VmTest, CollectionHoldKeepsWhatOnlyCppLocalsHold) {
  Object heldByCpp = vm.newString("scanned");  // as the scanner's half-built procedure holds it
  size_t before = vm.bytesInUse();
  {
    Vm::CollectionHold outer(vm);
    Vm::CollectionHold nested(vm);
    EXPECT_EQ(vm.collectionHolds(), 2);
    collectWithRoots({});
    EXPECT_EQ(vm.bytesInUse(), before);
    EXPECT_EQ(heldByCpp.string->bytes[0], 's');
  }
  EXPECT_EQ(vm.collectionHolds(), 0);
  collectWithRoots({});
  EXPECT_LT(vm.bytesInUse(), before);
}

TEST_F(VmTest, CollectorHandlesCycles) {
  Object a = vm.newArray(1), b = vm.newArray(1);
  setElement(a, 0, b);
  setElement(b, 0, a);
  Object self = vm.newArray(1);
  setElement(self, 0, self);
  collectWithRoots({a, self});
  size_t withCycles = vm.bytesInUse();
  EXPECT_EQ(b.array->elements[0].array, a.array);
  collectWithRoots({});
  EXPECT_LT(vm.bytesInUse(), withCycles);
}

TEST_F(VmTest, DictionaryValuesAndKeysAreReachable) {
  Object d = vm.newDict(4);
  Object value = vm.newString("value");
  dictPut(vm, d.dict, vm.name("k"), value);
  collectWithRoots({d});
  size_t before = vm.bytesInUse();
  collectWithRoots({d});
  EXPECT_EQ(vm.bytesInUse(), before);
  EXPECT_EQ(dictFind(d.dict, vm.name("k"))->string->bytes[0], 'v');
}

TEST_F(VmTest, NamesAreInternedOnce) {
  NameId a = vm.names.intern("same");
  NameId b = vm.names.intern(std::string("sa") + "me");
  EXPECT_EQ(a, b);
  EXPECT_NE(a, vm.names.intern("other"));
  EXPECT_EQ(vm.names.text(a), "same");
}

}  // namespace
}  // namespace sinew::interp
