// The resource categories and the resource operators (PLRM 3.9, operators/resource.h).
// findresource and its kin take the category dictionary from the Category category, begin it
// and run its procedure, then `end` it (as gs_res.ps: an error inside the procedure leaves the
// category dictionary on the dictionary stack, as in Ghostscript).
#include "operators/resource.h"

#include <unordered_map>

#include "interp/dict.h"
#include "interp/filters.h"
#include "operators/internal.h"
#include "paint/function.h"
#include "paint/shading.h"

namespace sinew::operators {

using namespace interp;

namespace {

struct ResourceContext final : Extension {
  Object categories;      // global: category name -> category dictionary
  Object localInstances;  // local: category name -> the instances defined in local VM
  std::unordered_map<NameId, ResourceCheck> checks;
  void markRoots(const std::function<void(const Object&)>& mark) override {
    mark(categories);
    mark(localInstances);
  }
};

ResourceContext& resourcesOf(Interpreter& I) { return I.extension<ResourceContext>(); }

const Object* entryOf(Interpreter& I, const Object& dict, std::string_view key) {
  return dictFindName(dict.dict, I.vm.names.intern(key));
}

void putEntry(Interpreter& I, const Object& dict, std::string_view key, const Object& value) {
  dictPut(I.vm, dict.dict, I.vm.name(key), value);
}

// The category a Generic procedure works on: the current dictionary, which names itself.
Object currentCategory(Interpreter& I) {
  const Object& d = I.dictStack().back();
  const Object* name = entryOf(I, d, "Category");
  if (!name || name->type != Type::Name) throwError(ErrorCode::undefined);
  return d;
}

NameId categoryNameOf(Interpreter& I, const Object& category) { return entryOf(I, category, "Category")->name; }

const Object& globalInstances(Interpreter& I, const Object& category) {
  const Object* d = entryOf(I, category, ".Instances");
  if (!d || d->type != Type::Dictionary) throwError(ErrorCode::undefined);
  return *d;
}

// The category's local instances; nullptr when it has none and `create` is false.
const Object* localInstances(Interpreter& I, const Object& category, bool create) {
  auto& rc = resourcesOf(I);
  Object name = Object::makeName(categoryNameOf(I, category), false);
  if (const Object* d = dictFind(rc.localInstances.dict, name)) return d;
  if (!create) return nullptr;
  Vm::GlobalScope local(I.vm, false);
  dictPut(I.vm, rc.localInstances.dict, name, I.vm.newDict(8));
  return dictFind(rc.localInstances.dict, name);
}

// Local instances hide global ones, except in global allocation mode.
const Object* lookupInstance(Interpreter& I, const Object& category, const Object& key) {
  Object k = normalizeKey(I.vm, key);
  if (!I.vm.globalMode())
    if (const Object* local = localInstances(I, category, false))
      if (const Object* v = dictFind(local->dict, k)) return v;
  return dictFind(globalInstances(I, category).dict, k);
}

bool isCategoryCategory(Interpreter& I, const Object& category) {
  return I.vm.names.text(categoryNameOf(I, category)) == "Category";
}

Object findInstance(Interpreter& I, const Object& category, const Object& key) {
  if (const Object* v = lookupInstance(I, category, key)) return *v;
  // As gs_res.ps: an unknown category is `undefined`, an unknown instance `undefinedresource`.
  throwError(isCategoryCategory(I, category) ? ErrorCode::undefined : ErrorCode::undefinedresource);
}

void enterInstance(Interpreter& I, const Object& category, const Object& key, const Object& instance) {
  Object k = normalizeKey(I.vm, key);
  if (I.vm.globalMode()) {
    dictPut(I.vm, globalInstances(I, category).dict, k, instance);
  } else {
    dictPut(I.vm, localInstances(I, category, true)->dict, k, instance);
  }
}

void makeReadOnly(Interpreter& I, Object& o) {
  if (o.type == Type::Dictionary) {
    if (o.dict->access < Access::ReadOnly) {
      I.vm.noteChange(o.dict);
      o.dict->access = Access::ReadOnly;
    }
  } else if (o.type == Type::String || o.isArrayLike()) {
    if (o.access() < Access::ReadOnly) o.setAccess(Access::ReadOnly);
  }
}

const char* typeNameOf(const Object& o) {
  switch (o.type) {
    case Type::Integer: return "integertype";
    case Type::Real: return "realtype";
    case Type::Boolean: return "booleantype";
    case Type::Name: return "nametype";
    case Type::String: return "stringtype";
    case Type::Dictionary: return "dicttype";
    case Type::Array: return "arraytype";
    case Type::PackedArray: return "packedarraytype";
    default: return "";
  }
}

// key instance DefineResource instance
void opGenericDefine(Interpreter& I) {
  Object category = currentCategory(I);
  Object instance = I.operand(0), key = I.operand(1);
  const Object* type = entryOf(I, category, "InstanceType");
  if (type && type->type == Type::Name && I.vm.names.text(type->name) != typeNameOf(instance))
    throwError(ErrorCode::typecheck);
  auto& checks = resourcesOf(I).checks;
  if (auto it = checks.find(categoryNameOf(I, category)); it != checks.end()) instance = it->second(I, instance);
  // A global instance refers to global objects only (as gs: invalidaccess).
  if (I.vm.globalMode() && isComposite(instance.type) && !(instance.gc && instance.gc->global))
    throwError(ErrorCode::invalidaccess);
  makeReadOnly(I, instance);
  enterInstance(I, category, key, instance);
  I.pop(2);
  I.push(instance);
}

// key FindResource instance
void opGenericFind(Interpreter& I) {
  Object category = currentCategory(I);
  I.operand(0) = findInstance(I, category, I.operand(0));
}

// key UndefineResource -
void opGenericUndefine(Interpreter& I) {
  Object category = currentCategory(I);
  Object k = normalizeKey(I.vm, I.operand(0));
  if (I.vm.globalMode()) {
    dictRemove(I.vm, globalInstances(I, category).dict, k);
  } else if (const Object* local = localInstances(I, category, false)) {
    dictRemove(I.vm, local->dict, k);
  }
  I.pop();
}

// key ResourceStatus status size true | false
// Every instance is in VM, defined there (status 0), of a size nobody measures (-1), as gs says.
void opGenericStatus(Interpreter& I) {
  Object category = currentCategory(I);
  bool found = lookupInstance(I, category, I.operand(0)) != nullptr;
  I.pop();
  if (found) {
    I.push(Object::makeInt(0));
    I.push(Object::makeInt(-1));
  }
  I.push(Object::makeBool(found));
}

// template proc scratch ResourceForAll -
void opGenericForall(Interpreter& I) {
  Object category = currentCategory(I);
  std::vector<Object> keys;
  const Object* local = I.vm.globalMode() ? nullptr : localInstances(I, category, false);
  if (local)
    for (const auto& e : local->dict->entries)
      if (e.live) keys.push_back(e.key);
  for (const auto& e : globalInstances(I, category).dict->entries)
    if (e.live && !(local && dictFind(local->dict, e.key))) keys.push_back(e.key);
  forallMatchingKeys(I, keys);
}

// key instance DefineResource instance, in the Category category: a new category must be a
// dictionary in global VM, defined in global mode, with the five procedures (as gs_res.ps).
void opCategoryDefine(Interpreter& I) {
  Object instance = I.operand(0), key = I.operand(1);
  if (instance.type != Type::Dictionary) throwError(ErrorCode::typecheck);
  bool complete = instance.dict->global && I.vm.globalMode();  // gs's .CheckResource
  for (const char* proc : {"DefineResource", "FindResource", "ResourceForAll", "ResourceStatus", "UndefineResource"})
    complete = complete && entryOf(I, instance, proc);
  if (!complete) throwError(ErrorCode::invalidaccess);
  Object k = normalizeKey(I.vm, key);
  if (k.type != Type::Name) throwError(ErrorCode::typecheck);
  checkWritable(instance);
  putEntry(I, instance, "Category", k);
  // A copy of another category (`/Generic /Category findresource dup length dict copy`) gets
  // instances of its own.
  const Object* instances = entryOf(I, instance, ".Instances");
  bool shared = false;
  for (const auto& e : resourcesOf(I).categories.dict->entries)
    if (e.live && instances && e.value.dict != instance.dict) {
      const Object* other = entryOf(I, e.value, ".Instances");
      shared = shared || (other && other->dict == instances->dict);
    }
  if (!instances || shared) {
    checkWritable(instance);
    putEntry(I, instance, ".Instances", I.vm.newDict(16));
  }
  dictPut(I.vm, resourcesOf(I).categories.dict, k, instance);
  I.pop(2);
  I.push(instance);
}

// The implicit categories (FontType, Filter...) list what the interpreter does; a program
// cannot change them.
void opImplicitRefuse(Interpreter&) { throwError(ErrorCode::invalidaccess); }

// ---- the operators ----

// The category dictionary of a category name: typecheck for other than a name, undefined for
// an unknown category.
Object categoryNamed(Interpreter& I, const Object& name) {
  if (name.type != Type::Name) throwError(ErrorCode::typecheck);
  const Object* d = dictFind(resourcesOf(I).categories.dict, name);
  if (!d) throwError(ErrorCode::undefined);
  return *d;
}

// The dictionary stack as it was before a category procedure began the category.
struct ResourceJob final : ExternalStore {
  size_t dictDepth = 0;
  size_t byteSize() const override { return sizeof(*this); }
};

void endResourceJob(Interpreter& I, const ResourceJob& job) {
  while (I.dictStack().size() > job.dictDepth) I.endDict();
}

// - %resource_end -: the procedure has finished (the state is below)
void opResourceEnd(Interpreter& I) {
  auto& job = continuationState<ResourceJob>(I);
  I.execStack().pop_back();
  endResourceJob(I, job);
}

// An error or a stop in the procedure ends the category too (as Ghostscript's operators).
void cleanupResourceJob(Interpreter& I) { endResourceJob(I, continuationState<ResourceJob>(I)); }

// ... category (op) -: pops the category, begins it and runs its procedure, then ends it.
void runCategoryProcedure(Interpreter& I, std::string_view procedure) {
  Object category = categoryNamed(I, I.operand(0));
  const Object* proc = entryOf(I, category, procedure);
  if (!proc) throwError(ErrorCode::undefined);
  Object p = *proc;
  auto* job = I.vm.newExternal<ResourceJob>();
  job->dictDepth = I.dictStack().size();
  I.beginDict(category);
  I.pop();
  I.pushExec(Object::makeInternal(job));
  I.pushExec(internalOp(I, InternalOp::ResourceEnd));
  I.pushExec(p);
}

// key category findresource instance
void opFindresource(Interpreter& I) { runCategoryProcedure(I, "FindResource"); }
// key instance category defineresource instance
void opDefineresource(Interpreter& I) { runCategoryProcedure(I, "DefineResource"); }
// key category undefineresource -
void opUndefineresource(Interpreter& I) { runCategoryProcedure(I, "UndefineResource"); }
// key category resourcestatus status size true | false
void opResourcestatus(Interpreter& I) { runCategoryProcedure(I, "ResourceStatus"); }
// template proc scratch category resourceforall -
void opResourceforall(Interpreter& I) { runCategoryProcedure(I, "ResourceForAll"); }

using namespace operand;
// findresource and defineresource count their operands first (as gs).
const OperatorDef kResourceOperators[] = {
    {"findresource", opFindresource, 2, {Any, Name}, CountFirst},
    {"defineresource", opDefineresource, 3, {Any, Any, Name}, CountFirst},
    {"undefineresource", opUndefineresource, 2, {Any, Name}},
    {"resourcestatus", opResourcestatus, 2, {Any, Name}},
    {"resourceforall", opResourceforall, 4, {Any, Any, Any, Name}},
};

// An operator that lives in category dictionaries only (registered, then taken out of systemdict).
Object hiddenOperator(Interpreter& I, const char* name, OperatorFn fn, uint8_t arity) {
  Object op = Object::makeOperator(I.registerOperator({name, fn, arity}));
  dictRemove(I.vm, I.systemdict.dict, I.vm.name(name));
  return op;
}

Object newCategory(Interpreter& I, std::string_view name, const CategoryProcedures& p, const char* instanceType) {
  Object d = I.vm.newDict(12);
  putEntry(I, d, "Category", I.vm.name(name));
  if (instanceType) putEntry(I, d, "InstanceType", I.vm.name(instanceType));
  putEntry(I, d, "DefineResource", hiddenOperator(I, "DefineResource", p.define, 2));
  putEntry(I, d, "FindResource", hiddenOperator(I, "FindResource", p.find, 1));
  putEntry(I, d, "UndefineResource", hiddenOperator(I, "UndefineResource", p.undefine, 1));
  putEntry(I, d, "ResourceStatus", hiddenOperator(I, "ResourceStatus", p.status, 1));
  putEntry(I, d, "ResourceForAll", hiddenOperator(I, "ResourceForAll", p.forall, 3));
  putEntry(I, d, ".Instances", I.vm.newDict(16));
  dictPut(I.vm, resourcesOf(I).categories.dict, I.vm.name(name), d);
  return d;
}

constexpr CategoryProcedures kGeneric = {opGenericDefine, opGenericFind, opGenericUndefine, opGenericStatus,
                                         opGenericForall};
constexpr CategoryProcedures kImplicit = {opImplicitRefuse, opGenericFind, opImplicitRefuse, opGenericStatus,
                                          opGenericForall};

// The categories whose instances are defined by programs, with the type of their instances.
struct GenericCategory {
  const char* name;
  const char* instanceType;
};
constexpr GenericCategory kGenericCategories[] = {
    {"Generic", nullptr},       {"CIDFont", "dicttype"},   {"CMap", "dicttype"},
    {"Encoding", "arraytype"},  {"ProcSet", "dicttype"},   {"ColorSpace", "arraytype"},
    {"Pattern", "dicttype"},    {"Form", "dicttype"},      {"Halftone", "dicttype"},
    {"ColorRendering", "dicttype"}, {"FontSet", nullptr},  {"FunctionType", "integertype"},
    {"ShadingType", "integertype"},
};

// What this interpreter does, by implicit category (and the two integer categories gs lets
// programs extend). The families that learn a new type add it here.
const int64_t kFontTypes[] = {0, 1, 2, 3, 9, 10, 11, 42};
const int64_t kFMapTypes[] = {2, 3, 4, 5, 6, 7, 8, 9};
const int64_t kFormTypes[] = {1};
// sethalftone keeps any halftone dictionary; output is continuous tone, never screened.
const int64_t kHalftoneTypes[] = {1, 2, 3, 4, 5, 6, 10, 16};
const int64_t kImageTypes[] = {1};
const int64_t kPatternTypes[] = {1, 2};
const char* const kColorSpaceFamilies[] = {"DeviceGray", "DeviceRGB", "DeviceCMYK", "Indexed", "Separation",
                                           "DeviceN", "Pattern", "CIEBasedA", "CIEBasedABC", "ICCBased"};
const char* const kEmulators[] = {"PostScript", "PostScriptLevel1", "PostScriptLevel2", "PostScriptLevel3"};
const char* const kIODevices[] = {"%stdin%", "%stdout%", "%stderr%", "%lineedit%", "%statementedit%"};
// The standard filter names; the Filter category lists those interp/filters knows.
const char* const kFilterNames[] = {
    "ASCIIHexDecode", "ASCIIHexEncode", "ASCII85Decode", "ASCII85Encode", "LZWDecode", "LZWEncode",
    "FlateDecode", "FlateEncode", "RunLengthDecode", "RunLengthEncode", "CCITTFaxDecode", "CCITTFaxEncode",
    "DCTDecode", "DCTEncode", "SubFileDecode", "ReusableStreamDecode", "NullEncode", "eexecDecode"};

template <typename T, size_t N>
void addIntegers(Interpreter& I, const Object& category, const T (&values)[N]) {
  for (int64_t v : values) dictPut(I.vm, globalInstances(I, category).dict, Object::makeInt(v), Object::makeInt(v));
}

template <size_t N>
void addNames(Interpreter& I, const Object& category, const char* const (&names)[N]) {
  for (const char* n : names) dictPut(I.vm, globalInstances(I, category).dict, I.vm.name(n), I.vm.name(n));
}

void defineImplicitCategories(Interpreter& I) {
  auto implicit = [&](const char* name) { return newCategory(I, name, kImplicit, nullptr); };
  addIntegers(I, implicit("FontType"), kFontTypes);
  addIntegers(I, implicit("FMapType"), kFMapTypes);
  addIntegers(I, implicit("FormType"), kFormTypes);
  addIntegers(I, implicit("HalftoneType"), kHalftoneTypes);
  addIntegers(I, implicit("ImageType"), kImageTypes);
  addIntegers(I, implicit("PatternType"), kPatternTypes);
  implicit("ColorRenderingType");  // no setcolorrendering: colour is converted as gs's defaults do
  addNames(I, implicit("ColorSpaceFamily"), kColorSpaceFamilies);
  addNames(I, implicit("Emulator"), kEmulators);
  addNames(I, implicit("IODevice"), kIODevices);
  Object filters = implicit("Filter");
  for (const char* n : kFilterNames)
    if (isDecodeFilter(n) || isEncodeFilter(n))
      dictPut(I.vm, globalInstances(I, filters).dict, I.vm.name(n), I.vm.name(n));
}

}  // namespace

void registerResourceOperators(Interpreter& I) {
  auto context = std::make_unique<ResourceContext>();
  auto& rc = *context;
  I.addExtension(typeid(ResourceContext), std::move(context));
  I.registerOperators(kResourceOperators);
  registerInternal(I, InternalOp::ResourceEnd, "%resource_end", opResourceEnd, MarkerKind::None, cleanupResourceJob);
  {
    Vm::GlobalScope local(I.vm, false);
    rc.localInstances = I.vm.newDict(32);
  }
  Vm::GlobalScope global(I.vm, true);
  rc.categories = I.vm.newDict(40);
  Object category = newCategory(I, "Category", {opCategoryDefine, opGenericFind, opGenericUndefine,
                                                opGenericStatus, opGenericForall}, "dicttype");
  // The Category category's instances are the categories.
  putEntry(I, category, ".Instances", rc.categories);
  for (const GenericCategory& c : kGenericCategories) newCategory(I, c.name, kGeneric, c.instanceType);
  addIntegers(I, categoryNamed(I, I.vm.name("FunctionType")), paint::kFunctionTypes);
  addIntegers(I, categoryNamed(I, I.vm.name("ShadingType")), paint::kShadingTypes);
  defineImplicitCategories(I);
}

void defineSpecialCategory(Interpreter& I, std::string_view name, const CategoryProcedures& procedures) {
  Vm::GlobalScope global(I.vm, true);
  newCategory(I, name, procedures, "dicttype");
}

void setResourceCheck(Interpreter& I, std::string_view category, ResourceCheck check) {
  resourcesOf(I).checks[I.vm.names.intern(category)] = check;
}

const Object* resourceInstance(Interpreter& I, const Object& key, std::string_view category) {
  return lookupInstance(I, categoryNamed(I, I.vm.name(category)), key);
}

Object findResourceInstance(Interpreter& I, const Object& key, std::string_view category) {
  return findInstance(I, categoryNamed(I, I.vm.name(category)), key);
}

void defineResourceInstance(Interpreter& I, std::string_view category, const Object& key, const Object& instance) {
  enterInstance(I, categoryNamed(I, I.vm.name(category)), key, instance);
}

}  // namespace sinew::operators
