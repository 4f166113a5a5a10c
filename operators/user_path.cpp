// User paths and insideness testing (PLRM 4.6 "User Paths", 8.1 "Insideness-Testing Operators"):
// uappend, upath, ufill, ueofill, ustroke, ustrokepath, setbbox, ucache, ucachestatus,
// setucacheparams; infill, ineofill, inufill, inueofill, instroke, inustroke.
//
// A user path is read here, not executed: only the path construction operators it may hold are
// carried out (through their own operator functions), so a user path can never run a procedure.
// There is no user path cache: ucache is accepted and ucachestatus reports an empty cache.
#include <cmath>
#include <cstring>
#include <optional>

#include "graphics/hit_test.h"
#include "graphics/stroke.h"
#include "interp/dict.h"
#include "operators/graphics_state.h"
#include "operators/internal.h"
#include "operators/paint.h"

namespace sinew::operators {

using namespace interp;
using graphics::FillRule;
using graphics::Verb;

namespace {

GraphicsContext& G(Interpreter& I) { return graphicsOf(I); }

// The operators a user path may hold, in the order of the encoded user path's operator codes.
enum class UserPathOp : uint8_t {
  Setbbox, Moveto, Rmoveto, Lineto, Rlineto, Curveto, Rcurveto, Arc, Arcn, Arct, Closepath, Ucache,
};
constexpr const char* kUserPathOpNames[] = {"setbbox", "moveto",   "rmoveto", "lineto", "rlineto", "curveto",
                                            "rcurveto", "arc",     "arcn",    "arct",   "closepath", "ucache"};
constexpr int kUserPathOpCount = 12;
constexpr int kOperandCounts[] = {4, 2, 2, 2, 2, 6, 6, 5, 5, 5, 0, 0};
// Operator codes beyond this in an encoded user path are repetition counts (code - 32).
constexpr int kFirstRepeatCode = 32;

std::optional<UserPathOp> userPathOpNamed(Interpreter& I, NameId name) {
  for (int i = 0; i < kUserPathOpCount; ++i)
    if (I.vm.name(kUserPathOpNames[i]).name == name) return static_cast<UserPathOp>(i);
  return std::nullopt;
}

// Carries out a user path's operators on the current path, checking what PLRM requires: an
// optional ucache, then setbbox, then construction operators whose points lie within the box.
class UserPathReader {
 public:
  explicit UserPathReader(Interpreter& I) : I_(I) {}

  void operate(UserPathOp op, const std::vector<Object>& operands) {
    if (operands.size() != static_cast<size_t>(kOperandCounts[static_cast<int>(op)]))
      throwError(ErrorCode::typecheck);
    for (const Object& o : operands)
      if (!o.isNumber()) throwError(ErrorCode::typecheck);
    if (op == UserPathOp::Ucache) {
      if (sawUcache_ || bounds_) throwError(ErrorCode::typecheck);
      sawUcache_ = true;
      return;
    }
    if (op == UserPathOp::Setbbox) {
      if (bounds_) throwError(ErrorCode::typecheck);
      declareBounds(operands);
      return;
    }
    if (!bounds_) throwError(ErrorCode::typecheck);
    auto& path = G(I_).gs.path;
    size_t before = path.points().size();
    for (const Object& o : operands) I_.push(o);
    const Object* fn = dictFindName(I_.systemdict.dict, I_.vm.name(kUserPathOpNames[static_cast<int>(op)]).name);
    if (!fn || fn->type != Type::Operator) throwError(ErrorCode::undefined);
    I_.operatorEntry(fn->op).fn(I_);
    for (size_t i = before; i < path.points().size(); ++i) checkWithinBounds(path.points()[i]);
  }

 private:
  void declareBounds(const std::vector<Object>& b) {
    double llx = b[0].number(), lly = b[1].number(), urx = b[2].number(), ury = b[3].number();
    if (llx > urx || lly > ury) throwError(ErrorCode::rangecheck);
    const Matrix& ctm = G(I_).gs.ctm;
    Point lo, hi;
    graphics::mappedBounds({llx, lly}, {urx, ury}, [&](Point p) { return ctm.apply(p); }, lo, hi);
    bounds_ = std::pair{lo, hi};
  }

  // Points may exceed the box by the rounding of device coordinates (1/256 pixel, as gs keeps them).
  void checkWithinBounds(Point p) const {
    constexpr double slack = 1.0 / 256;
    auto [lo, hi] = *bounds_;
    if (p.x < lo.x - slack || p.y < lo.y - slack || p.x > hi.x + slack || p.y > hi.y + slack)
      throwError(ErrorCode::rangecheck);
  }

  Interpreter& I_;
  bool sawUcache_ = false;
  std::optional<std::pair<Point, Point>> bounds_;
};

// The numbers of an encoded user path's data: an array of numbers, or an encoded number string
// (PLRM 3.14.5, homogeneous number array: 149, representation, count, then the numbers).
std::vector<Object> encodedNumbers(const Object& data) {
  std::vector<Object> numbers;
  if (data.isArrayLike()) {
    checkReadable(data);
    const Object* e = arrayData(data);
    numbers.assign(e, e + data.size);
    return numbers;
  }
  if (data.type != Type::String) throwError(ErrorCode::typecheck);
  checkReadable(data);
  std::string_view s = stringView(data);
  if (s.size() < 4 || static_cast<uint8_t>(s[0]) != 149) throwError(ErrorCode::typecheck);
  int representation = static_cast<uint8_t>(s[1]);
  bool littleEndian = representation >= 128;
  int kind = littleEndian ? representation - 128 : representation;
  auto byteAt = [&](size_t i) { return static_cast<uint32_t>(static_cast<uint8_t>(s[i])); };
  auto readUnsigned = [&](size_t at, int bytes) {
    uint32_t v = 0;
    for (int k = 0; k < bytes; ++k) {
      uint32_t b = byteAt(at + static_cast<size_t>(littleEndian ? bytes - 1 - k : k));
      v = (v << 8) | b;
    }
    return v;
  };
  size_t count = readUnsigned(2, 2);
  int width = kind < 32 ? 4 : kind < 48 ? 2 : kind <= 49 ? 4 : 0;
  if (width == 0 || s.size() < 4 + count * static_cast<size_t>(width)) throwError(ErrorCode::typecheck);
  for (size_t i = 0; i < count; ++i) {
    uint32_t raw = readUnsigned(4 + i * static_cast<size_t>(width), width);
    if (kind < 32) {
      numbers.push_back(kind == 0 ? Object::makeInt(static_cast<int32_t>(raw))
                                  : Object::makeReal(static_cast<float>(std::ldexp(static_cast<int32_t>(raw), -kind))));
    } else if (kind < 48) {
      int16_t v = static_cast<int16_t>(raw);
      numbers.push_back(kind == 32 ? Object::makeInt(v) : Object::makeReal(static_cast<float>(std::ldexp(v, -(kind - 32)))));
    } else {
      float f;
      std::memcpy(&f, &raw, sizeof f);
      numbers.push_back(Object::makeReal(f));
    }
  }
  return numbers;
}

bool isEncodedUserPath(const Object& path) {
  return path.size == 2 && arrayData(path)[1].type == Type::String &&
         (arrayData(path)[0].isArrayLike() || arrayData(path)[0].type == Type::String);
}

// Appends the user path to the current path.
void appendUserPath(Interpreter& I, const Object& userPath) {
  if (!userPath.isArrayLike()) throwError(ErrorCode::typecheck);
  checkReadable(userPath);
  UserPathReader reader(I);
  std::vector<Object> operands;
  if (isEncodedUserPath(userPath)) {
    std::vector<Object> numbers = encodedNumbers(arrayData(userPath)[0]);
    const Object& ops = arrayData(userPath)[1];
    checkReadable(ops);
    size_t next = 0;
    int repeat = 1;
    for (char c : stringView(ops)) {
      int code = static_cast<uint8_t>(c);
      if (code >= kFirstRepeatCode) {
        repeat = code - kFirstRepeatCode;
        continue;
      }
      if (code >= kUserPathOpCount) throwError(ErrorCode::rangecheck);
      auto op = static_cast<UserPathOp>(code);
      size_t need = static_cast<size_t>(kOperandCounts[code]);
      for (int r = 0; r < repeat; ++r) {
        if (next + need > numbers.size()) throwError(ErrorCode::rangecheck);
        operands.assign(numbers.begin() + static_cast<long>(next), numbers.begin() + static_cast<long>(next + need));
        next += need;
        reader.operate(op, operands);
      }
      repeat = 1;
    }
    return;
  }
  const Object* e = arrayData(userPath);
  for (uint32_t i = 0; i < userPath.size; ++i) {
    const Object& o = e[i];
    if (o.isNumber()) {
      operands.push_back(o);
      continue;
    }
    std::optional<UserPathOp> op;
    if (o.type == Type::Name && o.isExecutable()) op = userPathOpNamed(I, o.name);
    else if (o.type == Type::Operator) op = userPathOpNamed(I, I.operatorEntry(o.op).nameId);
    if (!op) throwError(ErrorCode::typecheck);
    reader.operate(*op, operands);
    operands.clear();
  }
  if (!operands.empty()) throwError(ErrorCode::typecheck);
}

// The current path replaced for the length of a user path operation, restored however it ends.
class PathScope {
 public:
  explicit PathScope(Interpreter& I) : g_(G(I)), savedPath_(g_.gs.path), savedCtm_(g_.gs.ctm) {
    g_.gs.path.clear();
  }
  ~PathScope() {
    g_.gs.path = std::move(savedPath_);
    g_.gs.ctm = savedCtm_;
  }
  PathScope(const PathScope&) = delete;
  PathScope& operator=(const PathScope&) = delete;

 private:
  GraphicsContext& g_;
  Path savedPath_;
  Matrix savedCtm_;
};

// A user path as a device-space path (the current path is left as it was).
Path userPathInDevice(Interpreter& I, const Object& userPath) {
  PathScope scope(I);
  appendUserPath(I, userPath);
  return G(I).gs.path;
}

// A matrix operand above a user path: six elements, literal, and not an encoded user path.
bool matrixAboveUserPath(Interpreter& I) {
  return I.count() > 0 && I.operand(0).isArrayLike() && I.operand(0).size == 6 && !isEncodedUserPath(I.operand(0)) &&
         !I.operand(0).isExecutable();
}

// The outline a user path strokes to (userpath [matrix] ustroke: the matrix is concatenated after
// the path is built, so it shapes only the pen). Pops the user path and the matrix.
Path userStrokeOutline(Interpreter& I) {
  std::optional<Matrix> extra;
  if (matrixAboveUserPath(I)) {
    extra = matrixFromArray(I.operand(0));
    I.pop();
  }
  auto& g = G(I);
  PathScope scope(I);
  appendUserPath(I, I.operand(0));
  if (extra) g.gs.ctm = concat(*extra, g.gs.ctm);
  Path outline = strokeOutlineOfCurrentPath(I);  // within the budgets
  I.pop();
  return outline;
}

// ---- user path operators ----

// userpath uappend -
void opUappend(Interpreter& I) {
  Object path = I.operand(0);
  appendUserPath(I, path);
  I.pop();
}

void fillUserPath(Interpreter& I, FillRule rule) {
  Path p = userPathInDevice(I, I.operand(0));
  G(I).fillPath(p, rule);
  I.pop();
}

// userpath ufill -  /  userpath ueofill -
void opUfill(Interpreter& I) { fillUserPath(I, FillRule::NonZero); }
void opUeofill(Interpreter& I) { fillUserPath(I, FillRule::EvenOdd); }

// userpath [matrix] ustroke -
void opUstroke(Interpreter& I) { G(I).fillPath(userStrokeOutline(I), FillRule::NonZero); }

// userpath [matrix] ustrokepath -
void opUstrokepath(Interpreter& I) { G(I).gs.path = userStrokeOutline(I); }

// llx lly urx ury setbbox -  (outside a user path it checks its operands and declares nothing)
void opSetbbox(Interpreter& I) {
  double ury = I.numberOperand(0), urx = I.numberOperand(1), lly = I.numberOperand(2), llx = I.numberOperand(3);
  if (llx > urx || lly > ury) throwError(ErrorCode::rangecheck);
  I.pop(4);
}

// - ucache -
void opUcache(Interpreter&) {}

// - ucachestatus mark bsize bmax rsize rmax blimit
void opUcachestatus(Interpreter& I) {
  I.push(Object::makeMark());
  for (int i = 0; i < 5; ++i) I.push(Object::makeInt(0));
}

// mark blimit setucacheparams -
void opSetucacheparams(Interpreter& I) { I.pop(countToMark(I) + 1); }

// bool upath userpath: the current path as a user path, its box first (as pathbbox reports it,
// a trailing moveto included) and its points as pathforall reports them.
void opUpath(Interpreter& I) {
  bool withUcache = I.booleanOperand(0);
  auto& g = G(I);
  const auto& points = g.gs.path.points();
  std::vector<Point> user;
  user.reserve(points.size());
  for (Point p : points) user.push_back(inverseTransform(g.gs.ctm, deviceFixedPoint(p)));
  Point lo{0, 0}, hi{0, 0};
  if (!points.empty()) reportedUserBounds(g.gs.path, points.size(), g.gs.ctm, lo, hi);
  std::vector<Object> elements;
  auto op = [&](const char* name) {
    Object n = I.vm.name(name);
    n.setExecutable(true);
    elements.push_back(n);
  };
  auto number = [&](double v) { elements.push_back(realResult(v)); };
  if (withUcache) op("ucache");
  for (double v : {lo.x, lo.y, hi.x, hi.y}) number(v);
  op("setbbox");
  size_t at = 0;
  for (Verb v : g.gs.path.verbs()) {
    int count = graphics::pointCount(v);
    for (int k = 0; k < count; ++k, ++at) {
      number(user[at].x);
      number(user[at].y);
    }
    op(v == Verb::Move ? "moveto" : v == Verb::Line ? "lineto" : v == Verb::Cubic ? "curveto" : "closepath");
  }
  Object array = I.vm.newArray(elements.size());
  std::copy(elements.begin(), elements.end(), array.array->elements.begin());
  array.setExecutable(true);
  I.operand(0) = array;
}

// ---- insideness ----

// The region an insideness test asks about, popped from the stack: a user path, or the device
// pixel that holds the point x y.
Path apertureOperand(Interpreter& I) {
  if (I.operand(0).isArrayLike()) {
    Path p = userPathInDevice(I, I.operand(0));
    I.pop();
    return p;
  }
  Point user = pointOperand(I, 0);
  I.pop(2);
  return graphics::pixelAperture(transformPoint(G(I).gs.ctm, user));
}

void pushOverlap(Interpreter& I, const Path& painted, FillRule rule, const Path& aperture) {
  I.push(Object::makeBool(graphics::fillOverlaps(painted, rule, aperture, G(I).flatnessTolerance())));
}

// x y infill bool  /  userpath infill bool  (and ineofill): would fill paint there?
void currentPathTest(Interpreter& I, FillRule rule) {
  Path aperture = apertureOperand(I);
  pushOverlap(I, G(I).gs.path, rule, aperture);
}
void opInfill(Interpreter& I) { currentPathTest(I, FillRule::NonZero); }
void opIneofill(Interpreter& I) { currentPathTest(I, FillRule::EvenOdd); }

// x y instroke bool  /  userpath instroke bool
void opInstroke(Interpreter& I) {
  Path aperture = apertureOperand(I);
  pushOverlap(I, strokeOutlineOfCurrentPath(I), FillRule::NonZero, aperture);
}

// x y userpath inufill bool  /  userpath1 userpath2 inufill bool  (and inueofill)
void userPathTest(Interpreter& I, FillRule rule) {
  Path painted = userPathInDevice(I, I.arrayOperand(0));
  I.pop();
  Path aperture = apertureOperand(I);
  pushOverlap(I, painted, rule, aperture);
}
void opInufill(Interpreter& I) { userPathTest(I, FillRule::NonZero); }
void opInueofill(Interpreter& I) { userPathTest(I, FillRule::EvenOdd); }

// x y userpath [matrix] inustroke bool  /  userpath1 userpath2 [matrix] inustroke bool
void opInustroke(Interpreter& I) {
  Path painted = userStrokeOutline(I);
  Path aperture = apertureOperand(I);
  pushOverlap(I, painted, FillRule::NonZero, aperture);
}

using namespace operand;
const OperatorDef kUserPathOperators[] = {
    {"uappend", opUappend, 1},  {"upath", opUpath, 1, {Boolean}}, {"ufill", opUfill, 1},
    {"ueofill", opUeofill, 1},  {"ustroke", opUstroke, 1},  {"ustrokepath", opUstrokepath, 1},
    {"setbbox", opSetbbox, 4, {Number, Number, Number, Number}}, {"ucache", opUcache},
    {"ucachestatus", opUcachestatus}, {"setucacheparams", opSetucacheparams},
    {"infill", opInfill, 1},    {"ineofill", opIneofill, 1}, {"instroke", opInstroke, 1},
    {"inufill", opInufill, 1},  {"inueofill", opInueofill, 1}, {"inustroke", opInustroke, 1},
};

}  // namespace

void registerUserPathOperators(Interpreter& I) { I.registerOperators(kUserPathOperators); }

}  // namespace sinew::operators
