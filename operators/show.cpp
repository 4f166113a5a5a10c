// The show family (PLRM 5.1, 8.1): show, ashow, widthshow, awidthshow, kshow, xshow, yshow,
// xyshow, cshow, glyphshow, stringwidth and charpath. One state machine (ShowJob) serves all of
// them; it runs natively for glyphs that come from outlines and yields to PostScript through a
// continuation for Type 3 BuildGlyph/BuildChar procedures and for kshow/cshow procedures. The
// string is decoded into glyphs first, in one place (decodeShownString: one glyph per byte for a
// base font, the descendants' glyphs of a composite font).
#include <cmath>

#include "fonts/cmap.h"
#include "fonts/encodings.h"
#include "fonts/glyph_placement.h"
#include "fonts/type1.h"
#include "interp/dict.h"
#include "operators/composite_font.h"
#include "operators/font_internal.h"
#include "operators/graphics_state.h"
#include "operators/internal.h"
#include "operators/show_text.h"

namespace sinew::operators {

using namespace interp;

namespace {

GraphicsContext& G(Interpreter& I) { return graphicsOf(I); }

constexpr int kMaxShowNesting = 16;

enum class ShowMode { Show, Ashow, Widthshow, Awidthshow, Kshow, Xshow, Yshow, Xyshow, Cshow, Glyphshow,
                      Stringwidth, Charpath };

struct ShowJob final : ExternalStore {
  ShowMode mode = ShowMode::Show;
  std::vector<ShownGlyph> glyphs;
  Object glyphName;  // glyphshow by name
  size_t index = 0;
  Object font, proc, widths;
  uint32_t widthIndex = 0;
  double ax = 0, ay = 0, cx = 0, cy = 0;
  int64_t widthChar = -1;
  Matrix glyphSpace;     // the current glyph's space -> user space
  Point cursor;          // device space
  Point totalWidth;      // user space (stringwidth)
  bool procCalledForIndex = false;
  bool inType3 = false;  // a BuildChar is running for codes[index]
  Point type3Width;      // glyph space, from setcharwidth / setcachedevice
  size_t savedStackDepth = 0;
  PaintCapture* savedCapture = nullptr;
  GraphicsContext::CharpathCollector charpath;  // a Type 3 glyph's path under charpath
  GraphicsContext::CharpathCollector* savedCharpath = nullptr;
  size_t byteSize() const override {
    return sizeof(*this) + glyphs.size() * sizeof(ShownGlyph) + charpath.path.points().size() * sizeof(Point);
  }
  void forEachReference(const std::function<void(const Object&)>& visit) const override {
    visit(font);
    visit(proc);
    visit(widths);
    visit(glyphName);
    for (const ShownGlyph& g : glyphs) visit(g.font);
  }
};

// Discards what a BuildChar paints while only its width is wanted.
class DiscardCapture final : public PaintCapture {
 public:
  void fill(const Path&, graphics::FillRule, Color, const std::shared_ptr<const ClipChain>&) override {}
} discardCapture;

// The show job whose BuildGlyph or BuildChar runs innermost, or null: setcharwidth and
// setcachedevice give its glyph's width. Found on the execution stack, so each interpreter has
// its own.
ShowJob* findInnermostType3Job(Interpreter& I) {
  auto& es = I.execStack();
  for (size_t i = es.size(); i-- > 0;) {
    if (es[i].type != Type::Internal) continue;
    auto* job = dynamic_cast<ShowJob*>(es[i].external);
    if (job && job->inType3) return job;
  }
  return nullptr;
}

ShowJob* innermostType3Job(Interpreter& I) {
  if (ShowJob* job = findInnermostType3Job(I)) return job;
  throwError(ErrorCode::undefined);
}

}  // namespace

bool insideType3Glyph(Interpreter& I) { return findInnermostType3Job(I) != nullptr; }

namespace {

const ShownGlyph& currentGlyph(const ShowJob& job) { return job.glyphs[job.index]; }

struct GlyphOutline {
  Path path;       // glyph space
  Point advance;   // glyph space
  // A TrueType glyph, which FreeType scales and hints at each glyph matrix as Ghostscript has it.
  const fonts::SfntFace* sfnt = nullptr;
  unsigned glyphIndex = 0;
  std::optional<Point> sideBearing;  // glyph space, when the charstring says it (hsbw, sbw)
};

Object glyphNameFor(Interpreter& I, const ShowJob& job, int code) {
  if (job.mode == ShowMode::Glyphshow) return job.glyphName;
  const Object* enc = fontEntry(I, currentGlyph(job).font, "Encoding");
  if (!enc || !enc->isArrayLike() || static_cast<uint32_t>(code) >= enc->size) return I.vm.name(".notdef");
  Object n = arrayData(*enc)[code];
  if (n.type == Type::String) n = Object::makeName(I.vm.names.intern(stringView(n)), false);
  if (n.type != Type::Name) return I.vm.name(".notdef");
  return n;
}

std::optional<std::span<const uint8_t>> stringBytes(const Object* o) {
  if (!o || o->type != Type::String) return std::nullopt;
  return std::span<const uint8_t>(stringData(*o), o->size);
}

GlyphOutline embeddedType1Glyph(Interpreter& I, const Object& font, const Object& name) {
  const Object* cs = fontEntry(I, font, "CharStrings");
  const Object* priv = fontEntry(I, font, "Private");
  if (!cs || cs->type != Type::Dictionary) throwError(ErrorCode::invalidfont);
  const Object* program = dictFind(cs->dict, normalizeKey(I.vm, name));
  if (!program) program = dictFindName(cs->dict, I.vm.names.intern(".notdef"));
  if (!program) return {};
  fonts::CharstringContext ctx;
  const Object* subrs = nullptr;
  if (priv && priv->type == Type::Dictionary) {
    subrs = dictFindName(priv->dict, I.vm.names.intern("Subrs"));
    const Object* lenIV = dictFindName(priv->dict, I.vm.names.intern("lenIV"));
    if (lenIV && lenIV->type == Type::Integer) ctx.lenIV = static_cast<int>(lenIV->integer);
  }
  ctx.subr = [subrs](int i) -> std::optional<std::span<const uint8_t>> {
    if (!subrs || !subrs->isArrayLike() || i < 0 || static_cast<uint32_t>(i) >= subrs->size) return std::nullopt;
    return stringBytes(&arrayData(*subrs)[i]);
  };
  ctx.glyphForStandardCode = [&I, cs](int code) -> std::optional<std::span<const uint8_t>> {
    if (code < 0 || code > 255) return std::nullopt;
    std::string_view n = fonts::standardEncoding()[code];
    return stringBytes(dictFindName(cs->dict, I.vm.names.intern(n)));
  };
  auto bytes = stringBytes(program);
  if (!bytes) {
    if (program->type == Type::Integer) return {};
    throwError(ErrorCode::invalidfont);
  }
  fonts::Type1GlyphResult r = fonts::interpretCharstring(*bytes, ctx);
  if (r.status != fonts::Type1Status::Ok) throwError(ErrorCode::invalidfont);
  // Ghostscript takes the advance from FreeType's Type 1 driver, which rounds the hsbw/sbw
  // width to whole glyph units (FIXED_TO_INT in t1gload.c): 277.8 (2778 10 div) is 278.
  Point advance = {std::floor(r.advance.x + 0.5), std::floor(r.advance.y + 0.5)};
  GlyphOutline outline{std::move(r.path), advance};
  outline.sideBearing = r.sideBearing;
  return outline;
}

// A font's /Metrics entry for the glyph overrides its advance, in glyph space (PLRM 5.9.2
// "Changes to Existing Fonts"); dvips writes the widths TeX set the text with there. A new side
// bearing moves the outline when its own is known (Type 1 charstrings; not TrueType or CFF).
void applyMetrics(Interpreter& I, const Object& font, const Object& name, GlyphOutline& glyph) {
  std::optional<GlyphMetrics> metrics = metricsOverride(I, font, name);
  if (!metrics) return;
  glyph.advance = metrics->advance;
  if (metrics->sideBearing && glyph.sideBearing) {
    Point shift = *metrics->sideBearing - *glyph.sideBearing;
    glyph.path = glyph.path.transformed(Matrix::translation(shift.x, shift.y));
  }
}

// Type 42 and FontType 2: CharStrings gives the glyph index.
GlyphOutline indexedGlyph(Interpreter& I, const FontHandle& handle, const Object& font, const Object& name) {
  unsigned index = glyphIndexOfName(I, font, name);
  fonts::Glyph glyph = handle.sfnt ? handle.sfnt->loadGlyph(index) : handle.cff->loadGlyph(index);
  return {std::move(glyph.outline), {glyph.advanceX, 0}, handle.sfnt.get(), index};
}

GlyphOutline outlineGlyph(Interpreter& I, const FontHandle& handle, const Object& font, const Object& name) {
  GlyphOutline outline;
  if (handle.kind == FontKind::EmbeddedType1) {
    outline = embeddedType1Glyph(I, font, name);
  } else if (handle.kind == FontKind::Type42 || handle.kind == FontKind::Cff) {
    outline = indexedGlyph(I, handle, font, name);
  } else {
    auto glyph = fontsOf(I).glyphCache.get(*handle.file, I.vm.names.text(name.name));
    outline = {glyph->outline, {glyph->advanceX, 0}};
  }
  applyMetrics(I, font, name, outline);
  return outline;
}

// The glyph -> device matrix for a glyph drawn at the cursor.
Matrix glyphToDevice(Interpreter& I, const ShowJob& job) {
  Matrix ctm = G(I).gs.ctm;
  ctm.tx = job.cursor.x;
  ctm.ty = job.cursor.y;
  return concat(job.glyphSpace, ctm);
}

// A font glyph's outline on the device, placed as Ghostscript places it (fonts/glyph_placement.h).
// A painted glyph goes through gs's character cache, which rounds its origin to the pixel grid
// (show_origin_setup in base/gxchar.c); charpath keeps the exact origin. Inside a skeletal
// stroke's capture, device space is the capture's own, so the matrix is exact.
Path placeGlyph(Interpreter& I, const ShowJob& job, const GlyphOutline& glyph, bool painted) {
  auto& g = G(I);
  Matrix m = glyphToDevice(I, job);
  if (g.capture && g.capture != &discardCapture) return glyph.path.transformed(m);
  unsigned unitsPerEm = glyph.sfnt ? glyph.sfnt->unitsPerEm() : 0;
  fonts::GlyphPlacement placement(m, g.device.xResolution, g.device.yResolution, unitsPerEm);
  Point origin = job.cursor;
  if (painted) origin = {std::floor(origin.x + 0.5), std::floor(origin.y + 0.5)};
  if (glyph.sfnt && placement.followsGhostscript()) {
    return placement.placeScaled(glyph.sfnt->loadScaledGlyph(glyph.glyphIndex, placement.scaling()), origin);
  }
  return placement.place(glyph.path, origin);
}

// As Ghostscript, advances are kept in device space in 24.8 fixed point: each glyph's advance
// is cut to 1/256 device pixel before it is added (stringwidth reports the same sums, cshow the
// same widths). Returns the user-space advance after the cut and its device form in `device`.
Point quantisedAdvance(Interpreter& I, Point user, Point& device) {
  const Matrix& ctm = G(I).gs.ctm;
  device = ctm.applyDelta(user);
  device = {std::trunc(device.x * 256) / 256, std::trunc(device.y * 256) / 256};
  if (auto inverse = ctm.inverted()) user = inverse->applyDelta(device);
  return user;
}

bool movesCursor(ShowMode m) { return m != ShowMode::Stringwidth && m != ShowMode::Cshow; }

// Moves on after codes[index] whose advance (glyph space) is `advance`.
void advance(Interpreter& I, ShowJob& job, Point glyphAdvance) {
  Point user = job.glyphSpace.applyDelta(glyphAdvance);
  int64_t code = job.mode == ShowMode::Glyphshow ? -1 : currentGlyph(job).fullCode;
  if (job.mode == ShowMode::Ashow || job.mode == ShowMode::Awidthshow) user = user + Point{job.ax, job.ay};
  if ((job.mode == ShowMode::Widthshow || job.mode == ShowMode::Awidthshow) && code == job.widthChar)
    user = user + Point{job.cx, job.cy};
  if (job.mode == ShowMode::Xshow || job.mode == ShowMode::Yshow || job.mode == ShowMode::Xyshow) {
    auto next = [&]() {
      if (job.widthIndex >= job.widths.size) throwError(ErrorCode::rangecheck);
      const Object& v = arrayData(job.widths)[job.widthIndex++];
      if (!v.isNumber()) throwError(ErrorCode::typecheck);
      return v.number();
    };
    if (job.mode == ShowMode::Xshow) user = {next(), 0};
    else if (job.mode == ShowMode::Yshow) user = {0, next()};
    else { double x = next(); user = {x, next()}; }
  }
  Point device;
  user = quantisedAdvance(I, user, device);
  job.totalWidth = job.totalWidth + user;
  if (movesCursor(job.mode)) {
    job.cursor = job.cursor + device;
    G(I).gs.path.moveTo(job.cursor);
  }
  ++job.index;
  job.procCalledForIndex = false;
}

size_t glyphCount(const ShowJob& job) { return job.glyphs.size(); }

void finishShow(Interpreter& I, ShowJob& job) {
  --fontsOf(I).showNesting;
  if (job.mode == ShowMode::Stringwidth) {
    I.push(realResult(job.totalWidth.x));
    I.push(realResult(job.totalWidth.y));
  }
}

// Starts the Type 3 procedure for the current glyph; the continuation resumes the job after it.
// A CIDFontType 1 BuildGlyph gets the CID.
void startType3Glyph(Interpreter& I, Object jobObject, ShowJob& job) {
  auto& g = G(I);
  const ShownGlyph& glyph = currentGlyph(job);
  Object font = glyph.font;
  Object buildGlyph = fontEntry(I, font, "BuildGlyph") ? *fontEntry(I, font, "BuildGlyph") : Object();
  Object buildChar = fontEntry(I, font, "BuildChar") ? *fontEntry(I, font, "BuildChar") : Object();
  int code = static_cast<int>(glyph.code);
  g.checkRoomToSave();
  job.savedStackDepth = g.stack.size();
  g.stack.push_back(g.gs);  // gsave
  g.stack.back().savedBy = nullptr;
  g.gs.ctm = glyphToDevice(I, job);
  g.gs.path.clear();
  g.gs.font = font;
  job.savedCapture = g.capture;
  job.savedCharpath = g.charpath;
  if (job.mode == ShowMode::Stringwidth || job.mode == ShowMode::Charpath || job.mode == ShowMode::Cshow)
    g.capture = &discardCapture;
  if (job.mode == ShowMode::Charpath) {
    job.charpath.path.clear();
    g.charpath = &job.charpath;
  }
  job.inType3 = true;
  job.type3Width = {0, 0};
  I.push(font);
  I.pushExec(jobObject);
  I.pushExec(internalOp(I, InternalOp::ShowContinue));
  if (buildGlyph.isProcedure()) {
    I.push(glyph.isCid ? Object::makeInt(code) : glyphNameFor(I, job, code));
    I.pushExec(buildGlyph);
  } else {
    I.push(Object::makeInt(code));
    if (!buildChar.isProcedure()) throwError(ErrorCode::invalidfont);
    I.pushExec(buildChar);
  }
}

void endType3Glyph(Interpreter& I, ShowJob& job) {
  auto& g = G(I);
  g.returnToSavedState(job.savedStackDepth, job.savedCapture, job.savedCharpath);
  if (job.mode == ShowMode::Charpath) {
    g.gs.path.append(job.charpath.path);
    job.charpath.path.clear();
  }
  job.inType3 = false;
}

// In vertical writing (the root font's WMode 1), a CIDFontType 0's /Metrics2 entry for the CID,
// [w1x w1y vx vy], gives the advance (w1x, w1y) in glyph space. As in Ghostscript, the glyph is
// not moved by the vertical origin (vx, vy), and a CIDFont without the entry advances
// horizontally (testsuite/ops/composite_font.ps).
std::optional<Point> verticalAdvance(Interpreter& I, const ShowJob& job, const ShownGlyph& glyph) {
  if (job.font.type != Type::Dictionary || glyph.font.type != Type::Dictionary) return std::nullopt;
  const Object* wmode = dictFindName(job.font.dict, I.vm.names.intern("WMode"));
  const Object* metrics = dictFindName(glyph.font.dict, I.vm.names.intern("Metrics2"));
  if (!wmode || wmode->type != Type::Integer || wmode->integer != 1 || !metrics || metrics->type != Type::Dictionary)
    return std::nullopt;
  const Object* m = dictFind(metrics->dict, Object::makeInt(static_cast<int64_t>(glyph.code)));
  if (!m || !m->isArrayLike() || m->size != 4) return std::nullopt;
  const Object* values = arrayData(*m);
  if (!values[0].isNumber() || !values[1].isNumber()) return std::nullopt;
  return Point{values[0].number(), values[1].number()};
}

// The outline of the current glyph, and its space in job.glyphSpace; nullopt for a glyph that
// a procedure draws (Type 3, CIDFontType 1).
std::optional<GlyphOutline> currentOutline(Interpreter& I, ShowJob& job) {
  const ShownGlyph& glyph = currentGlyph(job);
  auto handle = fontHandleOf(I, glyph.font);
  job.glyphSpace = glyph.matrix;
  if (handle->kind == FontKind::Type3) return std::nullopt;
  // CIDFonts, and the CID-keyed CFF fonts that StartData defines (whose FID is the program's).
  if (handle->kind == FontKind::CidFont || (handle->kind == FontKind::Cff && handle->cff->isCidKeyed())) {
    if (cidFontType(I, glyph.font) == 1) return std::nullopt;
    CidOutline o = cidFontOutline(I, glyph.font, glyph.code);
    job.glyphSpace = concat(o.fdMatrix, glyph.matrix);
    if (cidFontType(I, glyph.font) == 0)
      if (std::optional<Point> vertical = verticalAdvance(I, job, glyph)) o.advance = *vertical;
    return GlyphOutline{std::move(o.path), o.advance, o.sfnt, o.glyphIndex};
  }
  if (handle->kind == FontKind::Composite) throwError(ErrorCode::invalidfont);
  return outlineGlyph(I, *handle, glyph.font, glyphNameFor(I, job, static_cast<int>(glyph.code)));
}

// Fills the glyph, and says on the fill which glyph it is (operators/show_text.h) when it is
// one fill on the page itself (not a pattern's tiles, not inside a skeletal stroke's capture).
void paintGlyph(Interpreter& I, ShowJob& job, const GlyphOutline& glyph) {
  auto& g = G(I);
  const size_t itemsBefore = g.page.items.size();
  g.fillPath(placeGlyph(I, job, glyph, true), graphics::FillRule::NonZero);
  if (g.capture || g.page.items.size() != itemsBefore + 1 || currentGlyph(job).isCid) return;
  Object name = glyphNameFor(I, job, static_cast<int>(currentGlyph(job).code));
  std::optional<unsigned> index;
  if (glyph.sfnt) index = glyph.glyphIndex;
  recordGlyphText(I, {currentGlyph(job).font, name, index, glyphToDevice(I, job), glyph.advance.x});
}

// Runs glyphs until the job ends or needs PostScript to run.
void runShow(Interpreter& I, Object jobObject) {
  auto& job = *static_cast<ShowJob*>(jobObject.external);
  auto& g = G(I);
  while (job.index < glyphCount(job)) {
    if (job.mode == ShowMode::Kshow && job.index > 0 && !job.procCalledForIndex) {
      job.procCalledForIndex = true;
      I.push(Object::makeInt(job.glyphs[job.index - 1].code));
      I.push(Object::makeInt(currentGlyph(job).code));
      I.pushExec(jobObject);
      I.pushExec(internalOp(I, InternalOp::ShowContinue));
      I.pushExec(job.proc);
      return;
    }
    std::optional<GlyphOutline> outline = currentOutline(I, job);
    if (!outline) {
      startType3Glyph(I, jobObject, job);
      return;
    }
    GlyphOutline& glyph = *outline;
    if (job.mode == ShowMode::Cshow) {
      if (job.procCalledForIndex) {
        job.procCalledForIndex = false;
        ++job.index;
        continue;
      }
      job.procCalledForIndex = true;
      Point device, w = quantisedAdvance(I, job.glyphSpace.applyDelta(glyph.advance), device);
      g.gs.font = currentGlyph(job).font;  // the descendant, for the procedure; rootfont is the root
      I.push(Object::makeInt(currentGlyph(job).code));
      I.push(realResult(w.x));
      I.push(realResult(w.y));
      I.pushExec(jobObject);
      I.pushExec(internalOp(I, InternalOp::ShowContinue));
      I.pushExec(job.proc);
      return;
    }
    if (job.mode == ShowMode::Charpath) {
      g.gs.path.append(placeGlyph(I, job, glyph, false));
    } else if (job.mode != ShowMode::Stringwidth) {
      paintGlyph(I, job, glyph);
    }
    advance(I, job, glyph.advance);
  }
  finishShow(I, job);
}

// After a kshow/cshow procedure or a BuildChar: resume the job.
void opShowContinue(Interpreter& I) {
  auto& job = continuationState<ShowJob>(I);
  Object jobObject = I.execStack().back();
  I.execStack().pop_back();
  if (job.inType3) {
    endType3Glyph(I, job);
    advance(I, job, job.type3Width);
  } else if (job.mode == ShowMode::Kshow && G(I).gs.path.hasCurrentPoint()) {
    job.cursor = G(I).gs.path.currentPoint();  // the procedure may have moved it
  } else if (job.mode == ShowMode::Cshow) {
    G(I).gs.font = job.font;
  }
  runShow(I, jobObject);
}

void cleanupShow(Interpreter& I) {
  auto& job = continuationState<ShowJob>(I);
  if (job.inType3) endType3Glyph(I, job);
  --fontsOf(I).showNesting;
}

Object currentFontOrError(Interpreter& I) {
  Object f = G(I).gs.font;
  if (f.type == Type::Null) f = findFont(I, I.vm.name("Courier"));
  return f;
}

// Makes a job for the string at operand `stringAt`; `operands` are popped once it is checked.
ShowJob* newJob(Interpreter& I, ShowMode mode, size_t stringAt) {
  auto* job = I.vm.newExternal<ShowJob>();
  job->mode = mode;
  job->font = currentFontOrError(I);
  auto handle = fontHandleOf(I, job->font);
  if (mode == ShowMode::Glyphshow) {
    Object n = I.operand(stringAt);
    bool byCid = handle->kind == FontKind::CidFont;
    if (handle->kind == FontKind::Composite) throwError(ErrorCode::invalidfont);
    if (byCid ? n.type != Type::Integer : n.type != Type::Name && n.type != Type::String)
      throwError(ErrorCode::typecheck);
    if (byCid && (n.integer < 0 || n.integer > fonts::kMaxCid)) throwError(ErrorCode::rangecheck);
    if (!byCid) job->glyphName = normalizeKey(I.vm, n);
    uint32_t cid = byCid ? static_cast<uint32_t>(n.integer) : 0;
    job->glyphs.push_back({job->font, fontMatrixOf(I, job->font), cid, cid, byCid});
  } else {
    Object& s = I.stringOperand(stringAt);
    checkReadable(s);
    if (mode == ShowMode::Kshow && handle->kind == FontKind::Composite) throwError(ErrorCode::invalidfont);
    job->glyphs = decodeShownString(I, job->font, {stringData(s), s.size});
  }
  auto& g = G(I);
  if (mode != ShowMode::Stringwidth && mode != ShowMode::Cshow) {
    if (!g.gs.path.hasCurrentPoint()) throwError(ErrorCode::nocurrentpoint);
    job->cursor = g.gs.path.currentPoint();
  }
  return job;
}

void startJob(Interpreter& I, ShowJob* job, size_t operands) {
  auto& fc = fontsOf(I);
  if (fc.showNesting >= kMaxShowNesting) throwError(ErrorCode::limitcheck);
  I.pop(operands);
  ++fc.showNesting;
  Object o = Object::makeInternal(job);
  runShow(I, o);
}

// string show -
void opShow(Interpreter& I) { startJob(I, newJob(I, ShowMode::Show, 0), 1); }

// ax ay string ashow -
void opAshow(Interpreter& I) {
  double ay = I.numberOperand(1), ax = I.numberOperand(2);
  ShowJob* job = newJob(I, ShowMode::Ashow, 0);
  job->ax = ax;
  job->ay = ay;
  startJob(I, job, 3);
}

// The character widthshow adjusts: a byte for a base font, the whole code for a composite one.
int64_t widthChar(Interpreter& I, const ShowJob& job, int64_t c) {
  return fontHandleOf(I, job.font)->kind == FontKind::Composite ? c : c & 0xFF;
}

// cx cy char string widthshow -
void opWidthshow(Interpreter& I) {
  int64_t c = I.integerOperand(1);
  double cy = I.numberOperand(2), cx = I.numberOperand(3);
  ShowJob* job = newJob(I, ShowMode::Widthshow, 0);
  job->cx = cx;
  job->cy = cy;
  job->widthChar = widthChar(I, *job, c);
  startJob(I, job, 4);
}

// cx cy char ax ay string awidthshow -
void opAwidthshow(Interpreter& I) {
  double ay = I.numberOperand(1), ax = I.numberOperand(2);
  int64_t c = I.integerOperand(3);
  double cy = I.numberOperand(4), cx = I.numberOperand(5);
  ShowJob* job = newJob(I, ShowMode::Awidthshow, 0);
  job->ax = ax;
  job->ay = ay;
  job->cx = cx;
  job->cy = cy;
  job->widthChar = widthChar(I, *job, c);
  startJob(I, job, 6);
}

// proc string kshow -
void opKshow(Interpreter& I) {
  Object proc = I.procOperand(1);
  ShowJob* job = newJob(I, ShowMode::Kshow, 0);
  job->proc = proc;
  startJob(I, job, 2);
}

// proc string cshow -
void opCshow(Interpreter& I) {
  Object proc = I.procOperand(1);
  ShowJob* job = newJob(I, ShowMode::Cshow, 0);
  job->proc = proc;
  startJob(I, job, 2);
}

// Reads an xshow numarray, or a Level 2 encoded number string (only arrays are accepted here).
template <ShowMode Mode>
void xyShow(Interpreter& I) {
  Object widths = I.operand(0);
  if (!widths.isArrayLike()) throwError(ErrorCode::typecheck);
  checkReadable(widths);
  ShowJob* job = newJob(I, Mode, 1);
  job->widths = widths;
  startJob(I, job, 2);
}

// name glyphshow -   /   cid glyphshow -   (the current font a CIDFont)
void opGlyphshow(Interpreter& I) { startJob(I, newJob(I, ShowMode::Glyphshow, 0), 1); }

// - rootfont font
// The font a show began with while one of its glyph or cshow procedures runs (where currentfont
// is the descendant), otherwise the current font.
void opRootfont(Interpreter& I) {
  auto& es = I.execStack();
  for (size_t i = es.size(); i-- > 0;) {
    auto* job = es[i].type == Type::Internal ? dynamic_cast<ShowJob*>(es[i].external) : nullptr;
    if (job) {
      I.push(job->font);
      return;
    }
  }
  I.push(currentFontOrError(I));
}

// string stringwidth wx wy
void opStringwidth(Interpreter& I) { startJob(I, newJob(I, ShowMode::Stringwidth, 0), 1); }

// string bool charpath -
void opCharpath(Interpreter& I) {
  bool strokeOutlines = I.booleanOperand(0);
  ShowJob* job = newJob(I, ShowMode::Charpath, 1);
  job->charpath.strokeOutlines = strokeOutlines;
  startJob(I, job, 2);
}

// wx wy setcharwidth -
void opSetcharwidth(Interpreter& I) {
  ShowJob* job = innermostType3Job(I);
  double wy = I.numberOperand(0), wx = I.numberOperand(1);
  job->type3Width = {wx, wy};
  I.pop(2);
}

// wx wy llx lly urx ury setcachedevice -
void opSetcachedevice(Interpreter& I) {
  ShowJob* job = innermostType3Job(I);
  for (int i = 0; i < 6; ++i) I.numberOperand(i);
  double wy = I.numberOperand(4), wx = I.numberOperand(5);
  job->type3Width = {wx, wy};
  I.pop(6);
}

// w0x w0y llx lly urx ury w1x w1y vx vy setcachedevice2 -
void opSetcachedevice2(Interpreter& I) {
  ShowJob* job = innermostType3Job(I);
  for (int i = 0; i < 10; ++i) I.numberOperand(i);
  double wy = I.numberOperand(8), wx = I.numberOperand(9);
  job->type3Width = {wx, wy};
  I.pop(10);
}

using namespace operand;
// setcharwidth and the setcachedevices first ask whether a glyph is being built (undefined
// outside one, as in Ghostscript), so they count their operands themselves.
const OperatorDef kShowOperators[] = {
    {"show", opShow, 1, {String}}, {"ashow", opAshow, 3, {Number, Number, String}, TopLast},
    {"widthshow", opWidthshow, 4, {Number, Number, Integer, String}},
    {"awidthshow", opAwidthshow, 6, {Number, Number, Integer, Number, Number, String}},
    {"kshow", opKshow, 2, {Proc, String}}, {"cshow", opCshow, 2, {Proc, String}, CountFirst},
    {"xshow", xyShow<ShowMode::Xshow>, 2}, {"yshow", xyShow<ShowMode::Yshow>, 2},
    {"xyshow", xyShow<ShowMode::Xyshow>, 2},
    {"glyphshow", opGlyphshow, 1}, {"rootfont", opRootfont}, {"stringwidth", opStringwidth, 1, {String}},
    {"charpath", opCharpath, 2, {String, Boolean}},
    {"setcharwidth", opSetcharwidth}, {"setcachedevice", opSetcachedevice},
    {"setcachedevice2", opSetcachedevice2},
};

}  // namespace

void registerShowOperators(Interpreter& I) {
  I.registerOperators(kShowOperators);
  registerInternal(I, InternalOp::ShowContinue, "%show_continue", opShowContinue, MarkerKind::None, cleanupShow);
}

}  // namespace sinew::operators
