// Dictionary operations on DictStore: lookup, insertion (growing as Level 2 dictionaries do),
// removal, and the key rules of PostScript (strings are converted to names; 1 and 1.0 are the
// same key).
#pragma once

#include "interp/vm.h"

namespace sinew::interp {

// Are two objects `eq`?
bool objectsEqual(const Object& a, const Object& b);

// The key under which `key` is stored: strings become names (vm needed to intern them).
Object normalizeKey(Vm& vm, const Object& key);

const Object* dictFind(const DictStore* d, const Object& normalizedKey);
inline Object* dictFind(DictStore* d, const Object& normalizedKey) {
  return const_cast<Object*>(dictFind(static_cast<const DictStore*>(d), normalizedKey));
}
// Name lookups are the hot path of the interpreter.
const Object* dictFindName(const DictStore* d, NameId name);

// Inserts or replaces. Raises VMerror through the vm budget; notes the change for restore.
void dictPut(Vm& vm, DictStore* d, const Object& normalizedKey, const Object& value);
bool dictRemove(Vm& vm, DictStore* d, const Object& normalizedKey);
void dictClear(Vm& vm, DictStore* d);

// Iteration over live entries in insertion order: returns the next live position >= pos, or -1.
int64_t dictNextLive(const DictStore* d, int64_t pos);

}  // namespace sinew::interp
