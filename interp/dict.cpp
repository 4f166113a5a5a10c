#include "interp/dict.h"

#include <algorithm>
#include <cmath>

namespace sinew::interp {

namespace {

uint64_t mix(uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  return h;
}

uint64_t keyHash(const Object& k) {
  switch (k.type) {
    case Type::Name: return mix(k.name * 2 + 1);
    case Type::Integer: return mix(static_cast<uint64_t>(k.integer) * 4 + 2);
    case Type::Real: {
      uint32_t bits;
      std::memcpy(&bits, &k.real, sizeof bits);
      return mix(bits * 8ULL + 3);
    }
    case Type::Boolean: return k.boolean ? 5 : 7;
    case Type::Operator: return mix(k.op * 16ULL + 9);
    default:
      if (isComposite(k.type))
        return mix(reinterpret_cast<uintptr_t>(k.gc) ^ (uint64_t(k.offset) << 40) ^ k.size);
      return mix(static_cast<uint64_t>(k.type));
  }
}

void rebuildIndex(DictStore* d, size_t minimumEntries) {
  // Compact removed entries, then size the index at twice the entries (power of two).
  std::vector<DictStore::Entry> live;
  live.reserve(minimumEntries);
  for (auto& e : d->entries)
    if (e.live) live.push_back(e);
  d->entries = std::move(live);
  size_t cap = 8;
  while (cap < minimumEntries * 2) cap *= 2;
  d->index.assign(cap, -1);
  for (size_t i = 0; i < d->entries.size(); ++i) {
    size_t mask = cap - 1, slot = keyHash(d->entries[i].key) & mask;
    while (d->index[slot] >= 0) slot = (slot + 1) & mask;
    d->index[slot] = static_cast<int32_t>(i);
  }
}

}  // namespace

bool objectsEqual(const Object& a, const Object& b) {
  if (a.isNumber() && b.isNumber()) {
    if (a.type == Type::Integer && b.type == Type::Integer) return a.integer == b.integer;
    return a.number() == b.number();
  }
  if ((a.type == Type::String || a.type == Type::Name) && (b.type == Type::String || b.type == Type::Name)) {
    if (a.type == Type::Name && b.type == Type::Name) return a.name == b.name;
    return false;  // string comparisons by content are done by the caller, which has the name table
  }
  if (a.type != b.type) {
    if (a.isArrayLike() && b.isArrayLike()) return a.array == b.array && a.offset == b.offset && a.size == b.size;
    return false;
  }
  switch (a.type) {
    case Type::Null: case Type::Mark: return true;
    case Type::Boolean: return a.boolean == b.boolean;
    case Type::Operator: return a.op == b.op;
    case Type::Array: case Type::PackedArray:
      return a.array == b.array && a.offset == b.offset && a.size == b.size;
    default: return a.gc == b.gc;
  }
}

Object normalizeKey(Vm& vm, const Object& key) {
  if (key.type == Type::String) {
    const auto& bytes = key.string->bytes;
    std::string_view text(reinterpret_cast<const char*>(bytes.data()) + key.offset, key.size);
    return Object::makeName(vm.names.intern(text), false);
  }
  if (key.type == Type::Real && std::isfinite(key.real) && key.real == std::floor(key.real) &&
      std::fabs(key.real) < 9.2e18) {
    return Object::makeInt(static_cast<int64_t>(key.real));
  }
  Object k = key;
  k.setExecutable(false);  // attributes are not part of a key's identity
  return k;
}

const Object* dictFind(const DictStore* d, const Object& key) {
  if (key.type == Type::Name) return dictFindName(d, key.name);
  if (d->index.empty()) return nullptr;
  size_t mask = d->index.size() - 1, slot = keyHash(key) & mask;
  for (;;) {
    int32_t i = d->index[slot];
    if (i < 0) return nullptr;
    const auto& e = d->entries[i];
    if (e.live && e.key.type == key.type && objectsEqual(e.key, key)) return &e.value;
    slot = (slot + 1) & mask;
  }
}

const Object* dictFindName(const DictStore* d, NameId name) {
  if (d->index.empty()) return nullptr;
  size_t mask = d->index.size() - 1, slot = mix(name * 2 + 1) & mask;
  for (;;) {
    int32_t i = d->index[slot];
    if (i < 0) return nullptr;
    const auto& e = d->entries[i];
    if (e.live && e.key.type == Type::Name && e.key.name == name) return &e.value;
    slot = (slot + 1) & mask;
  }
}

void dictPut(Vm& vm, DictStore* d, const Object& key, const Object& value) {
  if (const Object* old = dictFind(d, key)) {
    vm.noteChange(d);  // copies the old contents into the undo log, leaving ours in place
    *const_cast<Object*>(old) = value;
    return;
  }
  vm.noteChange(d);
  vm.dictionariesChanged();
  if ((d->entries.size() + 1) * 2 > d->index.size()) {
    size_t before = d->byteSize();
    size_t want = std::max<size_t>({size_t(d->maxLength), (d->count + 1) * size_t(2), 4});
    vm.checkBudget(want * (sizeof(DictStore::Entry) + 2 * sizeof(int32_t)));
    rebuildIndex(d, want);
    size_t after = d->byteSize();
    if (after > before) vm.account(after - before);
  }
  d->entries.push_back({key, value, true});
  size_t mask = d->index.size() - 1, slot = keyHash(key) & mask;
  while (d->index[slot] >= 0) slot = (slot + 1) & mask;
  d->index[slot] = static_cast<int32_t>(d->entries.size() - 1);
  ++d->count;
  if (d->count > d->maxLength) d->maxLength = d->count;
}

bool dictRemove(Vm& vm, DictStore* d, const Object& key) {
  if (!dictFind(d, key)) return false;
  vm.noteChange(d);
  vm.dictionariesChanged();
  size_t mask = d->index.size() - 1, slot = keyHash(key) & mask;
  for (;;) {
    int32_t i = d->index[slot];
    auto& e = d->entries[i];
    if (e.live && e.key.type == key.type && objectsEqual(e.key, key)) {
      e.live = false;
      e.value = Object();
      --d->count;
      break;
    }
    slot = (slot + 1) & mask;
  }
  // The hole stays in the probe chain (entry not live); compaction happens on the next growth.
  return true;
}

void dictClear(Vm& vm, DictStore* d) {
  vm.noteChange(d);
  vm.dictionariesChanged();
  d->entries.clear();
  d->index.assign(d->index.size(), -1);
  d->count = 0;
}

int64_t dictNextLive(const DictStore* d, int64_t pos) {
  for (int64_t i = pos; i < static_cast<int64_t>(d->entries.size()); ++i)
    if (d->entries[i].live) return i;
  return -1;
}

}  // namespace sinew::interp
