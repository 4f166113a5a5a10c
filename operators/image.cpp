// image, imagemask and colorimage (PLRM 4.10). Samples are gathered from strings, files or
// procedures; procedure sources are called through a continuation on the execution stack.
// Decoding the samples into the display list's ImageItem is paint/image_decode.h's.
#include <algorithm>
#include <cmath>

#include "interp/dict.h"
#include "operators/font_internal.h"
#include "operators/graphics_state.h"
#include "operators/internal.h"
#include "operators/paint.h"
#include "paint/image_decode.h"

namespace sinew::operators {

using namespace interp;

namespace {

GraphicsContext& G(Interpreter& I) { return graphicsOf(I); }

constexpr int64_t kMaxImageSamples = int64_t(1) << 28;  // 256 Mi samples: beyond, limitcheck

// Images whose colours come from a procedure (a Separation or DeviceN tint transform, an
// Indexed lookup procedure) run it once per distinct pixel value, at most this many.
constexpr size_t kMaxConvertedColors = 1 << 16;

struct ImageJob final : ExternalStore {
  paint::ImageLayout layout;
  bool isMask = false, maskPolarity = true, interpolate = false;
  Matrix imageMatrix;
  Matrix ctm;
  ColorSpaceFamily family = ColorSpaceFamily::DeviceGray;  // the colour space at image time
  Object colorSpace;
  std::vector<Object> sources;
  paint::ImageData data;   // bytes gathered per source
  size_t nextSource = 0;   // for procedure round-robin with multiple sources
  // The colour procedure's pass over the distinct pixel values (keys), once the data is complete.
  Object colorProcedure;
  std::vector<uint64_t> keys;
  std::vector<Color> convertedColors;
  size_t byteSize() const override {
    size_t n = sizeof(*this) + keys.capacity() * sizeof(uint64_t) + convertedColors.capacity() * sizeof(Color);
    for (auto& d : data) n += d.capacity();
    return n;
  }
  void forEachReference(const std::function<void(const Object&)>& visit) const override {
    for (const Object& s : sources) visit(s);
    visit(colorSpace);
    visit(colorProcedure);
  }
  bool complete() const {
    for (auto& d : data)
      if (d.size() < layout.bytesPerSource()) return false;
    return true;
  }
};


void finishImage(Interpreter& I, ImageJob& j) {
  auto& g = G(I);
  auto toDevice = paint::imageToDevice(j.imageMatrix, j.ctm);
  if (!toDevice) throwError(ErrorCode::undefinedresult);
  graphics::ImageItem item;
  if (j.isMask) {
    item = paint::decodeMask(j.layout, j.data, j.maskPolarity);
  } else if (j.colorProcedure.type != Type::Null) {
    item = paint::decodeImage(j.layout, j.data,
                              paint::ImageColorMapping::converted(std::move(j.keys), std::move(j.convertedColors)));
  } else if (j.family == ColorSpaceFamily::Indexed) {
    item = paint::decodeImage(j.layout, j.data, paint::ImageColorMapping::indexedTable(indexedLookup(I, j.colorSpace)));
  } else {
    item = paint::decodeImage(j.layout, j.data, paint::ImageColorMapping::device(j.family));
  }
  item.imageToDevice = *toDevice;
  item.interpolate = j.interpolate;
  item.glyphMask = j.isMask && insideType3Glyph(I);
  item.color = g.gs.deviceColor;
  g.addImage(std::move(item));
}

// Runs the colour procedure for the next distinct pixel value (the components it decodes to, or
// an Indexed image's index), or finishes the image when every value has its colour.
void convertNextColor(Interpreter& I, const Object& jobObject) {
  auto& j = *static_cast<ImageJob*>(jobObject.external);
  size_t next = j.convertedColors.size();
  if (next == j.keys.size()) {
    finishImage(I, j);
    return;
  }
  float components[4];
  paint::decodeKey(j.layout, j.keys[next], components);
  bool indexed = j.family == ColorSpaceFamily::Indexed;
  if (indexed) {
    I.push(Object::makeInt(indexedIndex(j.colorSpace, components[0])));
  } else {
    for (int c = 0; c < j.layout.components; ++c) I.push(Object::makeReal(components[c]));
  }
  I.pushExec(jobObject);
  I.pushExec(internalOp(I, InternalOp::ImageColorContinue));
  I.pushExec(j.colorProcedure);
}

// alt1 ... altm %image_color_continue -   (the procedure's results for one pixel value)
void opImageColorContinue(Interpreter& I) {
  continuationState<ImageJob>(I);
  Object job = I.execStack().back();
  I.execStack().pop_back();
  auto& j = *static_cast<ImageJob*>(job.external);
  j.convertedColors.push_back(popProcedureColor(I, j.colorSpace, j.family == ColorSpaceFamily::Indexed));
  convertNextColor(I, job);
}

// All the data is in: paint, after running the colour procedure where the space has one.
void imageDataComplete(Interpreter& I, const Object& jobObject) {
  auto& j = *static_cast<ImageJob*>(jobObject.external);
  if (j.colorProcedure.type == Type::Null) {
    finishImage(I, j);
    return;
  }
  j.keys = paint::distinctPixelKeys(j.layout, j.data, kMaxConvertedColors);
  if (j.keys.empty()) throwError(ErrorCode::limitcheck);
  j.convertedColors.reserve(j.keys.size());
  convertNextColor(I, jobObject);
}

// Takes bytes from a string or file source into data[i]; returns false if a procedure must run.
bool gatherDirect(ImageJob& j, size_t i) {
  Object& src = j.sources[i];
  auto& d = j.data[i];
  const size_t wanted = j.layout.bytesPerSource();
  if (src.type == Type::String) {
    if (src.size == 0) {
      d.resize(wanted, 0);  // an empty string ends the data
      return true;
    }
    while (d.size() < wanted) {
      size_t take = std::min<size_t>(src.size, wanted - d.size());
      d.insert(d.end(), stringData(src), stringData(src) + take);
    }
    return true;
  }
  if (src.type == Type::File) {
    Stream& s = *static_cast<FileStore*>(src.external)->stream;
    while (d.size() < wanted) {
      int c = s.read();
      if (c < 0) {
        d.resize(wanted, 0);  // short data: the rest of the image is blank
        break;
      }
      d.push_back(static_cast<uint8_t>(c));
    }
    return true;
  }
  return false;
}

// Continues gathering: called first by the operator, then after each data procedure returns.
void runImageJob(Interpreter& I, Object jobObject, bool afterProcedure) {
  auto& j = *static_cast<ImageJob*>(jobObject.external);
  if (afterProcedure) {
    Object str = I.popObject();
    if (str.type != Type::String) throwError(ErrorCode::typecheck);
    auto& d = j.data[j.nextSource];
    const size_t wanted = j.layout.bytesPerSource();
    if (str.size == 0) d.resize(wanted, 0);
    size_t take = std::min<size_t>(str.size, wanted - std::min(d.size(), wanted));
    d.insert(d.end(), stringData(str), stringData(str) + take);
    if (j.layout.multipleSources) j.nextSource = (j.nextSource + 1) % j.sources.size();
  }
  for (;;) {
    if (j.complete()) {
      imageDataComplete(I, jobObject);
      return;
    }
    size_t i = j.layout.multipleSources ? j.nextSource : 0;
    if (j.data[i].size() >= j.layout.bytesPerSource()) {
      j.nextSource = (j.nextSource + 1) % j.sources.size();
      continue;
    }
    if (gatherDirect(j, i)) continue;
    j.nextSource = i;
    I.pushExec(jobObject);
    I.pushExec(internalOp(I, InternalOp::ImageContinue));
    I.pushExec(j.sources[i]);
    return;
  }
}

void opImageContinue(Interpreter& I) {
  continuationState<ImageJob>(I);
  Object job = I.execStack().back();
  I.execStack().pop_back();
  runImageJob(I, job, true);
}

void startImage(Interpreter& I, ImageJob* job, size_t operands) {
  paint::ImageLayout& layout = job->layout;
  if (layout.width <= 0 || layout.height <= 0) {
    I.pop(operands);
    return;  // nothing to paint
  }
  if (static_cast<int64_t>(layout.width) * layout.height * layout.components > kMaxImageSamples)
    throwError(ErrorCode::limitcheck);
  job->ctm = G(I).gs.ctm;
  job->data.assign(layout.sourceCount(), {});
  for (auto& d : job->data) d.reserve(layout.bytesPerSource());
  I.pop(operands);
  Object o = Object::makeInternal(job);
  runImageJob(I, o, false);
}

void checkBits(int64_t bits) {
  if (bits != 1 && bits != 2 && bits != 4 && bits != 8 && bits != 12 && bits != 16)
    throwError(ErrorCode::rangecheck);
}

void checkSource(const Object& s) {
  if (s.type != Type::String && s.type != Type::File && !s.isProcedure()) throwError(ErrorCode::typecheck);
}

int64_t dimension(Interpreter& I, size_t i) {
  int64_t v = I.integerOperand(i);
  if (v < 0) throwError(ErrorCode::rangecheck);
  return v;
}

const Object* dictValue(Interpreter& I, const Object& d, const char* key) {
  return dictFindName(d.dict, I.vm.names.intern(key));
}

int64_t dictInt(Interpreter& I, const Object& d, const char* key, bool required, int64_t fallback = 0) {
  const Object* v = dictValue(I, d, key);
  if (!v) {
    if (required) throwError(ErrorCode::rangecheck);
    return fallback;
  }
  if (v->type != Type::Integer) throwError(ErrorCode::typecheck);
  return v->integer;
}

// Fills a job from a Level 2 image dictionary.
void jobFromDict(Interpreter& I, const Object& d, ImageJob& job, int components) {
  checkReadable(d);
  int64_t type = dictInt(I, d, "ImageType", true);
  if (type != 1) throwError(ErrorCode::rangecheck);
  job.layout.width = static_cast<int>(dictInt(I, d, "Width", true));
  job.layout.height = static_cast<int>(dictInt(I, d, "Height", true));
  if (job.layout.width < 0 || job.layout.height < 0) throwError(ErrorCode::rangecheck);
  job.layout.bitsPerComponent = static_cast<int>(dictInt(I, d, "BitsPerComponent", true));
  checkBits(job.layout.bitsPerComponent);
  const Object* m = dictValue(I, d, "ImageMatrix");
  if (!m) throwError(ErrorCode::rangecheck);
  job.imageMatrix = matrixFromArray(*m);
  const Object* multi = dictValue(I, d, "MultipleDataSources");
  job.layout.multipleSources = multi && multi->type == Type::Boolean && multi->boolean;
  const Object* interp = dictValue(I, d, "Interpolate");
  job.interpolate = interp && interp->type == Type::Boolean && interp->boolean;
  job.layout.components = components;
  const Object* src = dictValue(I, d, "DataSource");
  if (!src) throwError(ErrorCode::rangecheck);
  if (job.layout.multipleSources) {
    if (!src->isArrayLike() || static_cast<int>(src->size) != components) throwError(ErrorCode::rangecheck);
    for (uint32_t i = 0; i < src->size; ++i) {
      checkSource(arrayData(*src)[i]);
      job.sources.push_back(arrayData(*src)[i]);
    }
  } else {
    checkSource(*src);
    job.sources.push_back(*src);
  }
  const Object* decode = dictValue(I, d, "Decode");
  if (decode) {
    if (!decode->isArrayLike() || static_cast<int>(decode->size) != 2 * components) throwError(ErrorCode::rangecheck);
    job.layout.decode.clear();
    for (uint32_t i = 0; i < decode->size; ++i) {
      if (!arrayData(*decode)[i].isNumber()) throwError(ErrorCode::typecheck);
      job.layout.decode.push_back(arrayData(*decode)[i].number());
    }
  }
}

// The image is painted in the current colour space (and its colour procedure, if it has one).
void useCurrentColorSpace(Interpreter& I, ImageJob& job) {
  auto& g = G(I);
  job.family = g.gs.color.family;
  job.colorSpace = g.gs.colorSpace;
  job.colorProcedure = colorProcedure(job.colorSpace, job.family);
}

std::vector<double> defaultDecode(const ImageJob& job) {
  return paint::ImageLayout::defaultDecode(job.layout.components, job.layout.bitsPerComponent,
                                           job.family == ColorSpaceFamily::Indexed);
}

// width height bits matrix datasrc image -  ;  dict image -
void opImage(Interpreter& I) {
  auto* job = I.vm.newExternal<ImageJob>();
  if (I.operand(0).type == Type::Dictionary) {
    Object d = I.operand(0);
    useCurrentColorSpace(I, *job);
    int n = G(I).gs.color.family == ColorSpaceFamily::Indexed ? 1 : G(I).gs.color.count;
    jobFromDict(I, d, *job, n);
    if (job->layout.decode.empty()) job->layout.decode = defaultDecode(*job);
    startImage(I, job, 1);
    return;
  }
  I.need(5);
  checkSource(I.operand(0));
  job->imageMatrix = matrixFromArray(I.operand(1));
  int64_t bits = I.integerOperand(2);
  checkBits(bits);
  job->layout.height = static_cast<int>(dimension(I, 3));
  job->layout.width = static_cast<int>(dimension(I, 4));
  job->layout.bitsPerComponent = static_cast<int>(bits);
  job->layout.components = 1;
  job->family = ColorSpaceFamily::DeviceGray;
  job->layout.decode = {0, 1};
  job->sources.push_back(I.operand(0));
  startImage(I, job, 5);
}

// width height polarity matrix datasrc imagemask -  ;  dict imagemask -
void opImagemask(Interpreter& I) {
  auto* job = I.vm.newExternal<ImageJob>();
  job->isMask = true;
  if (I.operand(0).type == Type::Dictionary) {
    Object d = I.operand(0);
    jobFromDict(I, d, *job, 1);
    if (job->layout.bitsPerComponent != 1) throwError(ErrorCode::rangecheck);
    bool inverted = !job->layout.decode.empty() && job->layout.decode[0] > job->layout.decode[1];
    job->layout.decode = {0, 1};
    job->maskPolarity = inverted;
    startImage(I, job, 1);
    return;
  }
  I.need(5);
  checkSource(I.operand(0));
  job->imageMatrix = matrixFromArray(I.operand(1));
  job->maskPolarity = I.booleanOperand(2);
  job->layout.height = static_cast<int>(dimension(I, 3));
  job->layout.width = static_cast<int>(dimension(I, 4));
  job->layout.bitsPerComponent = 1;
  job->layout.components = 1;
  job->layout.decode = {0, 1};
  job->sources.push_back(I.operand(0));
  startImage(I, job, 5);
}

// width height bits matrix datasrc0 ... datasrcn-1 multi ncomp colorimage -
void opColorimage(Interpreter& I) {
  int64_t ncomp = I.integerOperand(0);
  if (ncomp != 1 && ncomp != 3 && ncomp != 4) throwError(ErrorCode::rangecheck);
  bool multi = I.booleanOperand(1);
  size_t nsrc = multi ? static_cast<size_t>(ncomp) : 1;
  for (size_t i = 0; i < nsrc; ++i) checkSource(I.operand(2 + i));
  size_t at = 2 + nsrc;
  auto* job = I.vm.newExternal<ImageJob>();
  job->imageMatrix = matrixFromArray(I.operand(at));
  int64_t bits = I.integerOperand(at + 1);
  checkBits(bits);
  job->layout.height = static_cast<int>(dimension(I, at + 2));
  job->layout.width = static_cast<int>(dimension(I, at + 3));
  job->layout.bitsPerComponent = static_cast<int>(bits);
  job->layout.components = static_cast<int>(ncomp);
  job->layout.multipleSources = multi;
  job->family = ncomp == 4 ? ColorSpaceFamily::DeviceCMYK
                : ncomp == 3 ? ColorSpaceFamily::DeviceRGB : ColorSpaceFamily::DeviceGray;
  job->layout.decode = defaultDecode(*job);
  for (size_t i = nsrc; i-- > 0;) job->sources.push_back(I.operand(2 + i));
  startImage(I, job, at + 4);
}

// image and imagemask take one dictionary or five operands (counted when the top is no dictionary).
const OperatorDef kImageOperators[] = {
    {"image", opImage, 1}, {"imagemask", opImagemask, 1}, {"colorimage", opColorimage, 7},
};

}  // namespace

void registerImageOperators(Interpreter& I) {
  I.registerOperators(kImageOperators);
  registerInternal(I, InternalOp::ImageContinue, "%image_continue", opImageContinue);
  registerInternal(I, InternalOp::ImageColorContinue, "%image_color_continue", opImageColorContinue);
}

}  // namespace sinew::operators
