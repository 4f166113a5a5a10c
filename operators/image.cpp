// image, imagemask and colorimage (PLRM 4.10). Samples are gathered from strings, files or
// procedures; procedure sources are called through a continuation on the execution stack.
// Decoded samples become an 8-bit gray or RGB ImageItem in the display list.
#include <cmath>

#include "interp/dict.h"
#include "operators/graphics_state.h"
#include "operators/internal.h"
#include "operators/paint.h"

namespace sinew::operators {

using namespace interp;

namespace {

GraphicsContext& G(Interpreter& I) { return graphicsOf(I); }

constexpr int64_t kMaxImageSamples = int64_t(1) << 28;  // 256 Mi samples: beyond, limitcheck

struct ImageJob final : ExternalStore {
  int width = 0, height = 0, bitsPerComponent = 8, components = 1;
  bool isMask = false, maskPolarity = true, multipleSources = false, interpolate = false;
  std::vector<double> decode;  // 2 per component
  Matrix imageMatrix;
  Matrix ctm;
  PaintColor colorTemplate;    // the colour space family (and Indexed table) at image time
  Object colorSpace;
  std::vector<Object> sources;
  std::vector<std::vector<uint8_t>> data;  // bytes gathered per source
  size_t bytesPerSource = 0;
  size_t nextSource = 0;                   // for procedure round-robin with multiple sources
  size_t byteSize() const override {
    size_t n = sizeof(*this);
    for (auto& d : data) n += d.capacity();
    return n;
  }
  void forEachReference(const std::function<void(const Object&)>& visit) const override {
    for (const Object& s : sources) visit(s);
    visit(colorSpace);
  }
  bool complete() const {
    for (auto& d : data)
      if (d.size() < bytesPerSource) return false;
    return true;
  }
};

size_t rowBytes(const ImageJob& j, int componentsInSource) {
  return (static_cast<size_t>(j.width) * componentsInSource * j.bitsPerComponent + 7) / 8;
}

// Reads a sample of `bits` bits at sample index i of a row.
unsigned sampleAt(const uint8_t* row, size_t i, int bits) {
  if (bits == 8) return row[i];
  if (bits == 16) return row[2 * i];  // keep the high byte
  size_t bit = i * bits;
  unsigned byte = row[bit / 8];
  unsigned shift = 8 - bits - (bit % 8);
  return (byte >> shift) & ((1u << bits) - 1);
}

void finishImage(Interpreter& I, ImageJob& j) {
  auto& g = G(I);
  graphics::ImageItem item;
  item.width = j.width;
  item.height = j.height;
  item.isMask = j.isMask;
  item.interpolate = j.interpolate;
  item.color = g.gs.deviceColor;
  auto inv = j.imageMatrix.inverted();
  if (!inv) throwError(ErrorCode::undefinedresult);
  item.imageToDevice = concat(*inv, j.ctm);
  bool indexed = j.colorTemplate.family == ColorSpaceFamily::Indexed;
  int outComponents = j.isMask ? 1 : (j.components == 1 && !indexed) ? 1 : 3;
  item.components = outComponents;
  item.samples.resize(static_cast<size_t>(j.width) * j.height * outComponents);
  double maxValue = (1 << std::min(j.bitsPerComponent, 8)) - 1;
  for (int y = 0; y < j.height; ++y) {
    for (int x = 0; x < j.width; ++x) {
      float comps[4] = {0, 0, 0, 0};
      for (int c = 0; c < j.components; ++c) {
        const std::vector<uint8_t>& src = j.multipleSources ? j.data[c] : j.data[0];
        int perRow = j.multipleSources ? 1 : j.components;
        const uint8_t* row = src.data() + static_cast<size_t>(y) * rowBytes(j, perRow);
        unsigned s = sampleAt(row, static_cast<size_t>(x) * perRow + (j.multipleSources ? 0 : c),
                              j.bitsPerComponent);
        double d0 = j.decode[2 * c], d1 = j.decode[2 * c + 1];
        comps[c] = static_cast<float>(d0 + s * (d1 - d0) / maxValue);
      }
      uint8_t* out = item.samples.data() + (static_cast<size_t>(y) * j.width + x) * outComponents;
      if (j.isMask) {
        bool paint = (comps[0] < 0.5f) == j.maskPolarity ? false : true;
        // imagemask paints where the sample equals the polarity's "paint" value.
        out[0] = paint ? 255 : 0;
        continue;
      }
      PaintColor pc = j.colorTemplate;
      if (indexed) {
        PaintColor base;
        const Object& space = j.colorSpace;
        int hival = 0;
        const Object* lookup = nullptr;
        if (space.isArrayLike() && space.size >= 4) {
          hival = arrayData(space)[2].type == Type::Integer ? static_cast<int>(arrayData(space)[2].integer) : 0;
          lookup = &arrayData(space)[3];
        }
        int idx = std::clamp(static_cast<int>(std::lround(comps[0])), 0, hival);
        int baseN = std::max(1, static_cast<int>((lookup && lookup->type == Type::String ? lookup->size : 0) /
                                                 std::max(1, hival + 1)));
        base.family = baseN == 4 ? ColorSpaceFamily::DeviceCMYK : baseN == 3 ? ColorSpaceFamily::DeviceRGB
                                                                             : ColorSpaceFamily::DeviceGray;
        for (int k = 0; k < baseN && k < 4; ++k) {
          size_t pos = static_cast<size_t>(idx) * baseN + k;
          base.components[k] = lookup && lookup->type == Type::String && pos < lookup->size
                                   ? stringData(*lookup)[pos] / 255.0f : 0;
        }
        pc = base;
      } else {
        for (int c = 0; c < 4; ++c) pc.components[c] = comps[c];
      }
      Color rgb = toDeviceRgb(pc);
      if (outComponents == 1) {
        out[0] = static_cast<uint8_t>(std::lround(rgb.r * 255));
      } else {
        out[0] = static_cast<uint8_t>(std::lround(rgb.r * 255));
        out[1] = static_cast<uint8_t>(std::lround(rgb.g * 255));
        out[2] = static_cast<uint8_t>(std::lround(rgb.b * 255));
      }
    }
  }
  g.addImage(std::move(item));
}

// Takes bytes from a string or file source into data[i]; returns false if a procedure must run.
bool gatherDirect(ImageJob& j, size_t i) {
  Object& src = j.sources[i];
  auto& d = j.data[i];
  if (src.type == Type::String) {
    if (src.size == 0) {
      d.resize(j.bytesPerSource, 0);  // an empty string ends the data
      return true;
    }
    while (d.size() < j.bytesPerSource) {
      size_t take = std::min<size_t>(src.size, j.bytesPerSource - d.size());
      d.insert(d.end(), stringData(src), stringData(src) + take);
    }
    return true;
  }
  if (src.type == Type::File) {
    Stream& s = *static_cast<FileStore*>(src.external)->stream;
    while (d.size() < j.bytesPerSource) {
      int c = s.read();
      if (c < 0) {
        d.resize(j.bytesPerSource, 0);  // short data: the rest of the image is blank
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
    if (str.size == 0) d.resize(j.bytesPerSource, 0);
    size_t take = std::min<size_t>(str.size, j.bytesPerSource - std::min(d.size(), j.bytesPerSource));
    d.insert(d.end(), stringData(str), stringData(str) + take);
    if (j.multipleSources) j.nextSource = (j.nextSource + 1) % j.sources.size();
  }
  for (;;) {
    if (j.complete()) {
      finishImage(I, j);
      return;
    }
    size_t i = j.multipleSources ? j.nextSource : 0;
    if (j.data[i].size() >= j.bytesPerSource) {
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
  if (job->width <= 0 || job->height <= 0) {
    I.pop(operands);
    return;  // nothing to paint
  }
  if (static_cast<int64_t>(job->width) * job->height * job->components > kMaxImageSamples)
    throwError(ErrorCode::limitcheck);
  job->ctm = G(I).gs.ctm;
  int perSource = job->multipleSources ? 1 : job->components;
  job->bytesPerSource = rowBytes(*job, perSource) * job->height;
  job->data.assign(job->multipleSources ? job->components : 1, {});
  for (auto& d : job->data) d.reserve(job->bytesPerSource);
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
  job.width = static_cast<int>(dictInt(I, d, "Width", true));
  job.height = static_cast<int>(dictInt(I, d, "Height", true));
  if (job.width < 0 || job.height < 0) throwError(ErrorCode::rangecheck);
  job.bitsPerComponent = static_cast<int>(dictInt(I, d, "BitsPerComponent", true));
  checkBits(job.bitsPerComponent);
  const Object* m = dictValue(I, d, "ImageMatrix");
  if (!m) throwError(ErrorCode::rangecheck);
  job.imageMatrix = matrixFromArray(*m);
  const Object* multi = dictValue(I, d, "MultipleDataSources");
  job.multipleSources = multi && multi->type == Type::Boolean && multi->boolean;
  const Object* interp = dictValue(I, d, "Interpolate");
  job.interpolate = interp && interp->type == Type::Boolean && interp->boolean;
  job.components = components;
  const Object* src = dictValue(I, d, "DataSource");
  if (!src) throwError(ErrorCode::rangecheck);
  if (job.multipleSources) {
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
    job.decode.clear();
    for (uint32_t i = 0; i < decode->size; ++i) {
      if (!arrayData(*decode)[i].isNumber()) throwError(ErrorCode::typecheck);
      job.decode.push_back(arrayData(*decode)[i].number());
    }
  }
}

void setColorTemplate(Interpreter& I, ImageJob& job) {
  auto& g = G(I);
  job.colorTemplate = g.gs.color;
  job.colorSpace = g.gs.colorSpace;
}

std::vector<double> defaultDecode(const ImageJob& job) {
  std::vector<double> d;
  for (int c = 0; c < job.components; ++c) {
    d.push_back(0);
    d.push_back(job.colorTemplate.family == ColorSpaceFamily::Indexed ? (1 << job.bitsPerComponent) - 1 : 1);
  }
  return d;
}

// width height bits matrix datasrc image -  ;  dict image -
void opImage(Interpreter& I) {
  auto* job = I.vm.newExternal<ImageJob>();
  if (I.operand(0).type == Type::Dictionary) {
    Object d = I.operand(0);
    setColorTemplate(I, *job);
    int n = G(I).gs.color.family == ColorSpaceFamily::Indexed ? 1 : G(I).gs.color.count;
    jobFromDict(I, d, *job, n);
    if (job->decode.empty()) job->decode = defaultDecode(*job);
    startImage(I, job, 1);
    return;
  }
  checkSource(I.operand(0));
  job->imageMatrix = matrixFromArray(I.operand(1));
  int64_t bits = I.integerOperand(2);
  checkBits(bits);
  job->height = static_cast<int>(dimension(I, 3));
  job->width = static_cast<int>(dimension(I, 4));
  job->bitsPerComponent = static_cast<int>(bits);
  job->components = 1;
  job->colorTemplate.family = ColorSpaceFamily::DeviceGray;
  job->decode = {0, 1};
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
    if (job->bitsPerComponent != 1) throwError(ErrorCode::rangecheck);
    bool inverted = !job->decode.empty() && job->decode[0] > job->decode[1];
    job->decode = {0, 1};
    job->maskPolarity = inverted;
    startImage(I, job, 1);
    return;
  }
  checkSource(I.operand(0));
  job->imageMatrix = matrixFromArray(I.operand(1));
  job->maskPolarity = I.booleanOperand(2);
  job->height = static_cast<int>(dimension(I, 3));
  job->width = static_cast<int>(dimension(I, 4));
  job->bitsPerComponent = 1;
  job->components = 1;
  job->decode = {0, 1};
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
  job->height = static_cast<int>(dimension(I, at + 2));
  job->width = static_cast<int>(dimension(I, at + 3));
  job->bitsPerComponent = static_cast<int>(bits);
  job->components = static_cast<int>(ncomp);
  job->multipleSources = multi;
  job->colorTemplate.family = ncomp == 4 ? ColorSpaceFamily::DeviceCMYK
                              : ncomp == 3 ? ColorSpaceFamily::DeviceRGB : ColorSpaceFamily::DeviceGray;
  job->colorTemplate.count = static_cast<int>(ncomp);
  job->decode = defaultDecode(*job);
  for (size_t i = nsrc; i-- > 0;) job->sources.push_back(I.operand(2 + i));
  startImage(I, job, at + 4);
}

const OperatorDef kImageOperators[] = {
    {"image", opImage}, {"imagemask", opImagemask}, {"colorimage", opColorimage},
};

}  // namespace

void registerImageOperators(Interpreter& I) {
  I.registerOperators(kImageOperators);
  registerInternal(I, InternalOp::ImageContinue, "%image_continue", opImageContinue);
}

}  // namespace sinew::operators
