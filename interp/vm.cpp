#include "interp/vm.h"

#include <algorithm>

namespace sinew::interp {

NameId NameTable::intern(std::string_view text) {
  auto it = ids_.find(text);
  if (it != ids_.end()) return it->second;
  NameId id = static_cast<NameId>(names_.size());
  // A deque never moves its elements, so the map's keys can view the stored strings.
  names_.emplace_back(text);
  ids_.emplace(names_.back(), id);
  return id;
}

Vm::Vm() = default;

Vm::~Vm() {
  for (GcObject* p = allocated_; p;) {
    GcObject* next = p->nextAllocated;
    delete p;
    p = next;
  }
}

void Vm::adopt(GcObject* store) {
  store->serial = nextSerial_++;
  store->savedLevel = saveLevel_;
  store->global = globalMode_;
  store->nextAllocated = allocated_;
  allocated_ = store;
  size_t bytes = store->byteSize();
  bytesInUse_ += bytes;
  bytesEver_ += bytes;
  bytesSinceCollection_ += bytes;
}

void Vm::account(size_t bytes) {
  bytesInUse_ += bytes;
  bytesEver_ += bytes;
  bytesSinceCollection_ += bytes;
}

Object Vm::newString(size_t length) {
  checkBudget(length + sizeof(StringStore));
  auto* store = new StringStore();
  store->bytes.assign(length, 0);
  adopt(store);
  Object o;
  o.type = Type::String;
  o.size = static_cast<uint32_t>(length);
  o.string = store;
  return o;
}

Object Vm::newString(std::string_view text) {
  Object o = newString(text.size());
  if (!text.empty()) std::memcpy(o.string->bytes.data(), text.data(), text.size());
  return o;
}

Object Vm::newArray(size_t length) {
  checkBudget(length * sizeof(Object) + sizeof(ArrayStore));
  auto* store = new ArrayStore();
  store->elements.assign(length, Object());
  adopt(store);
  Object o;
  o.type = Type::Array;
  o.size = static_cast<uint32_t>(length);
  o.array = store;
  return o;
}

Object Vm::newDict(size_t capacity) {
  checkBudget(capacity * (sizeof(DictStore::Entry) + 2 * sizeof(int32_t)) + sizeof(DictStore));
  auto* store = new DictStore();
  store->maxLength = static_cast<uint32_t>(capacity);
  adopt(store);
  Object o;
  o.type = Type::Dictionary;
  o.dict = store;
  return o;
}

SaveStore* Vm::save() {
  auto* s = new SaveStore();
  adopt(s);
  s->level = ++saveLevel_;
  s->firstSerial = nextSerial_;
  s->globalMode = globalMode_;
  saves_.push_back(s);
  return s;
}

bool Vm::createdAfter(const Object& obj, const SaveStore* save) const {
  if (!isComposite(obj.type) || obj.gc == nullptr) return false;
  return !obj.gc->global && obj.gc->serial >= save->firstSerial;
}

void Vm::recordUndo(GcObject* store) {
  SaveStore* s = saves_.back();
  SaveStore::Undo u;
  u.store = store;
  u.previousSavedLevel = store->savedLevel;
  if (store->kind == StoreKind::Array) {
    u.arrayElements = static_cast<ArrayStore*>(store)->elements;
  } else if (store->kind == StoreKind::Dictionary) {
    auto* d = static_cast<DictStore*>(store);
    u.dictEntries = d->entries;
    u.dictIndex = d->index;
    u.dictCount = d->count;
    u.dictMaxLength = d->maxLength;
    u.dictAccess = d->access;
  }
  store->savedLevel = saveLevel_;
  s->undo.push_back(std::move(u));
}

void Vm::restore(SaveStore* target) {
  dictionariesChanged();
  while (!saves_.empty()) {
    SaveStore* s = saves_.back();
    for (auto it = s->undo.rbegin(); it != s->undo.rend(); ++it) {
      GcObject* store = it->store;
      if (store->kind == StoreKind::Array) {
        static_cast<ArrayStore*>(store)->elements = std::move(it->arrayElements);
      } else if (store->kind == StoreKind::Dictionary) {
        auto* d = static_cast<DictStore*>(store);
        d->entries = std::move(it->dictEntries);
        d->index = std::move(it->dictIndex);
        d->count = it->dictCount;
        d->maxLength = it->dictMaxLength;
        d->access = it->dictAccess;
      }
      store->savedLevel = it->previousSavedLevel;
    }
    s->undo.clear();
    s->valid = false;
    saves_.pop_back();
    --saveLevel_;
    if (s == target) {
      globalMode_ = s->globalMode;
      break;
    }
  }
}

void Vm::markObject(const Object& o, std::vector<GcObject*>& work) {
  if (!isComposite(o.type) || o.gc == nullptr || o.gc->marked) return;
  o.gc->marked = true;
  work.push_back(o.gc);
}

void Vm::collect(const std::function<void(const std::function<void(const Object&)>&)>& roots) {
  if (collectionHolds_ > 0) return;
  std::vector<GcObject*> work;
  auto mark = [&](const Object& o) { markObject(o, work); };
  roots(mark);
  for (SaveStore* s : saves_) {
    s->marked = true;
    work.push_back(s);
  }
  while (!work.empty()) {
    GcObject* g = work.back();
    work.pop_back();
    switch (g->kind) {
      case StoreKind::Array:
        for (const Object& e : static_cast<ArrayStore*>(g)->elements) mark(e);
        break;
      case StoreKind::Dictionary:
        for (const auto& e : static_cast<DictStore*>(g)->entries)
          if (e.live) { mark(e.key); mark(e.value); }
        break;
      case StoreKind::Save:
        for (const auto& u : static_cast<SaveStore*>(g)->undo) {
          if (!u.store->marked) { u.store->marked = true; work.push_back(u.store); }
          for (const Object& e : u.arrayElements) mark(e);
          for (const auto& e : u.dictEntries)
            if (e.live) { mark(e.key); mark(e.value); }
        }
        break;
      case StoreKind::External:
        static_cast<ExternalStore*>(g)->forEachReference(mark);
        break;
      case StoreKind::String:
      case StoreKind::File:
        break;
    }
  }
  GcObject** link = &allocated_;
  size_t live = 0;
  while (*link) {
    GcObject* g = *link;
    if (g->marked) {
      g->marked = false;
      live += g->byteSize();
      link = &g->nextAllocated;
    } else {
      *link = g->nextAllocated;
      delete g;
    }
  }
  bytesInUse_ = live;
  bytesSinceCollection_ = 0;
  collectionThreshold_ = std::max<size_t>(16u << 20, live);
}

}  // namespace sinew::interp
