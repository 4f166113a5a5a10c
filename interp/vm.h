// Virtual memory: the stores behind composite objects, interned names, a mark-and-sweep
// collector, and save/restore.
//
// save/restore: every store records the allocation serial it was created with and the save
// level whose undo log already holds its old contents. The first change to an array or
// dictionary after a save copies its old contents into that save's undo log; restore replays
// the logs back to the save. Strings are not restored, as in Ghostscript. Objects created after
// a save are simply unreachable after restore (the check for references to them from the stacks
// is `invalidrestore`) and the collector reclaims them.
//
// Collection runs only between operators (the execution loop asks `collectionDue`), so C++ code
// inside an operator may hold objects in locals freely. The one operator that runs PostScript in
// a nested execution loop - a procedure-fed filter asking its procedure for data, from inside
// whatever operator is reading or writing the filter - holds a `CollectionHold` for the nested
// run: `collect` does nothing while a hold lives, so neither the nested loop nor `vmreclaim`
// inside it can free what the outer operators hold in C++ locals.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "interp/errors.h"
#include "interp/object.h"

namespace sinew::interp {

enum class StoreKind : uint8_t { String, Array, Dictionary, File, Save, External };

struct GcObject {
  GcObject* nextAllocated = nullptr;
  uint64_t serial = 0;      // allocation order; "created after save S" is serial >= S.firstSerial
  uint32_t savedLevel = 0;  // the save level whose undo log holds (or need not hold) our contents
  StoreKind kind;
  bool marked = false;
  bool global = false;
  explicit GcObject(StoreKind k) : kind(k) {}
  virtual ~GcObject() = default;
  virtual size_t byteSize() const = 0;
};

struct StringStore final : GcObject {
  std::vector<uint8_t> bytes;
  StringStore() : GcObject(StoreKind::String) {}
  size_t byteSize() const override { return sizeof(*this) + bytes.capacity(); }
};

struct ArrayStore final : GcObject {
  std::vector<Object> elements;
  ArrayStore() : GcObject(StoreKind::Array) {}
  size_t byteSize() const override { return sizeof(*this) + elements.capacity() * sizeof(Object); }
};

// A dictionary keeps entries in insertion order (so forall is predictable) and an open-addressing
// index into them. Removed entries become holes that the next growth compacts.
struct DictStore final : GcObject {
  struct Entry {
    Object key;
    Object value;
    bool live = false;
  };
  std::vector<Entry> entries;
  std::vector<int32_t> index;  // -1 empty, otherwise an entries position; size is a power of 2
  uint32_t count = 0;
  uint32_t maxLength = 0;
  Access access = Access::Unlimited;
  DictStore() : GcObject(StoreKind::Dictionary) {}
  size_t byteSize() const override {
    return sizeof(*this) + entries.capacity() * sizeof(Entry) + index.capacity() * sizeof(int32_t);
  }
};

// Stores that other layers define (files, gstates, fonts) derive from this and say which
// objects they reference.
struct ExternalStore : GcObject {
  ExternalStore() : GcObject(StoreKind::External) {}
  virtual void forEachReference(const std::function<void(const Object&)>& visit) const {}
};

struct SaveStore final : GcObject {
  struct Undo {
    GcObject* store;
    uint32_t previousSavedLevel;
    std::vector<Object> arrayElements;
    std::vector<DictStore::Entry> dictEntries;
    std::vector<int32_t> dictIndex;
    uint32_t dictCount = 0, dictMaxLength = 0;
    Access dictAccess = Access::Unlimited;
  };
  uint32_t level = 0;          // 1 for the outermost save
  uint64_t firstSerial = 0;    // serial of the first store allocated after this save
  bool valid = true;
  bool globalMode = false;     // allocation mode at the save, restored with it
  std::vector<Undo> undo;
  SaveStore() : GcObject(StoreKind::Save) {}
  size_t byteSize() const override { return sizeof(*this) + undo.size() * sizeof(Undo); }
};

class NameTable {
 public:
  NameId intern(std::string_view text);
  std::string_view text(NameId id) const { return names_[id]; }
  size_t size() const { return names_.size(); }

 private:
  std::deque<std::string> names_;
  std::unordered_map<std::string_view, NameId> ids_;
};

class Vm {
 public:
  Vm();
  ~Vm();
  Vm(const Vm&) = delete;
  Vm& operator=(const Vm&) = delete;

  NameTable names;

  Object newString(size_t length);
  Object newString(std::string_view text);
  Object newArray(size_t length);
  Object newDict(size_t capacity);
  template <typename T, typename... Args>
  T* newExternal(Args&&... args) {
    auto* store = new T(std::forward<Args>(args)...);
    adopt(store);
    return store;
  }
  Object name(std::string_view text, bool executable = false) {
    return Object::makeName(names.intern(text), executable);
  }

  bool globalMode() const { return globalMode_; }
  void setGlobalMode(bool g) { globalMode_ = g; }
  // Allocates in global (or local) VM for the life of the scope.
  class GlobalScope {
   public:
    GlobalScope(Vm& vm, bool global) : vm_(vm), previous_(vm.globalMode()) { vm.setGlobalMode(global); }
    ~GlobalScope() { vm_.setGlobalMode(previous_); }
   private:
    Vm& vm_;
    bool previous_;
  };

  // Called before any change to an array's or dictionary's contents.
  void noteChange(GcObject* store) {
    if (store->savedLevel < saveLevel_ && !store->global) recordUndo(store);
  }

  // Changes whenever a dictionary's entries may have moved (a key added or removed, a restore)
  // or the dictionary stack changed: name lookups cached under one epoch stay valid until then.
  uint64_t dictionaryEpoch() const { return dictionaryEpoch_; }
  void dictionariesChanged() { ++dictionaryEpoch_; }

  // save / restore
  uint32_t saveLevel() const { return saveLevel_; }
  SaveStore* save();
  // Is `obj` a local composite created after `save`? (what restore would discard)
  bool createdAfter(const Object& obj, const SaveStore* save) const;
  void restore(SaveStore* save);  // caller has checked validity and invalidrestore
  SaveStore* innermostSave() const { return saves_.empty() ? nullptr : saves_.back(); }

  // Memory: budget and collection.
  void setMemoryLimit(size_t bytes) { memoryLimit_ = bytes; }
  size_t memoryLimit() const { return memoryLimit_; }
  size_t bytesInUse() const { return bytesInUse_; }
  size_t bytesAllocatedEver() const { return bytesEver_; }
  bool collectionDue() const { return bytesSinceCollection_ > collectionThreshold_; }
  // Marks from the roots the callback visits, then frees every unmarked store; does nothing
  // while a CollectionHold lives.
  void collect(const std::function<void(const std::function<void(const Object&)>&)>& roots);
  // Counts growth of an existing store (a dictionary that grows, say) against the budget.
  void account(size_t bytes);
  // Raises VMerror if the budget is exceeded by `extra` more bytes.
  void checkBudget(size_t extra) const {
    if (bytesInUse_ + extra > memoryLimit_) throwError(ErrorCode::VMerror);
  }
  // What the budget still allows (0 when it is spent).
  size_t bytesAvailable() const { return bytesInUse_ < memoryLimit_ ? memoryLimit_ - bytesInUse_ : 0; }

  // Holds collection off for the life of the scope (see the top of this file); holds nest, and
  // their count is the depth of nested execution loops.
  class CollectionHold {
   public:
    explicit CollectionHold(Vm& vm) : vm_(vm) { ++vm.collectionHolds_; }
    ~CollectionHold() { --vm_.collectionHolds_; }
    CollectionHold(const CollectionHold&) = delete;
    CollectionHold& operator=(const CollectionHold&) = delete;
   private:
    Vm& vm_;
  };
  int collectionHolds() const { return collectionHolds_; }

 private:
  uint64_t dictionaryEpoch_ = 0;
  void adopt(GcObject* store);
  void recordUndo(GcObject* store);
  void markObject(const Object& o, std::vector<GcObject*>& work);

  GcObject* allocated_ = nullptr;
  uint64_t nextSerial_ = 1;
  uint32_t saveLevel_ = 0;
  std::vector<SaveStore*> saves_;
  bool globalMode_ = false;
  size_t bytesInUse_ = 0;
  size_t bytesEver_ = 0;
  size_t bytesSinceCollection_ = 0;
  size_t collectionThreshold_ = 16u << 20;
  size_t memoryLimit_ = size_t(2) << 30;
  int collectionHolds_ = 0;
};

}  // namespace sinew::interp
