// The Type 1 charstring interpreter (Type 1 Font Format, chapter 6).
//
// A charstring is a little stack program: numbers are pushed on an operand stack and operators
// consume them, most clearing the stack. Paths are built with relative moves, lines and curves
// from a current point that hsbw/sbw first place at the side bearing. Three mechanisms need
// more than a line each:
// - Subroutines: callsubr runs a Subrs entry; return comes back. Nesting is capped.
// - OtherSubrs: callothersubr moves its arguments to a second stack (the "PostScript stack"
//   of the real BuildChar) from which `pop` takes results back. Only the standard OtherSubrs
//   matter for outlines: 1 starts flex, 2 records the current point, 0 ends flex and turns the
//   7 recorded points (reference point + 6) into two curves, 3 is hint replacement and returns 3
//   (so the program then calls Subrs 3, which by convention does nothing). Unknown OtherSubrs
//   leave their arguments for `pop`, as if the procedure were empty.
// - seac: an accented character is the base glyph plus the accent glyph, both looked up by
//   StandardEncoding code; the accent is moved so that its side bearing point lands at
//   (sbx + adx, ady), sbx being the composite's own, as FreeType and Ghostscript place it.
// Where a subpath starts when no move precedes the first line or curve follows Ghostscript (and
// FreeType): after hsbw/sbw at the glyph origin, not at the side bearing - the glyph's path
// continues from the show point - and after closepath at the current point, which closepath
// leaves where it is.
#include <cmath>
#include <climits>

#include "fonts/type1.h"

namespace sinew::fonts {

namespace {

using graphics::Point;

constexpr size_t kMaxOperands = 256;  // FreeType's limit; the spec promises at most 24
constexpr size_t kMaxOtherSubrStack = 256;
constexpr size_t kFlexPointCount = 7;

enum Operator : int {
  kHstem = 1, kVstem = 3, kVmoveto = 4, kRlineto = 5, kHlineto = 6, kVlineto = 7,
  kRrcurveto = 8, kClosepath = 9, kCallsubr = 10, kReturn = 11, kEscape = 12, kHsbw = 13,
  kEndchar = 14, kRmoveto = 21, kHmoveto = 22, kVhcurveto = 30, kHvcurveto = 31,
  // Two-byte operators: 12 followed by the second byte, stored as 32 + second byte.
  kDotsection = 32 + 0, kVstem3 = 32 + 1, kHstem3 = 32 + 2, kSeac = 32 + 6, kSbw = 32 + 7,
  kDiv = 32 + 12, kCallothersubr = 32 + 16, kPop = 32 + 17, kSetcurrentpoint = 32 + 33,
};

std::optional<int> toInteger(double value) {
  if (!std::isfinite(value) || value < INT_MIN || value > INT_MAX) return std::nullopt;
  int integer = static_cast<int>(value);
  if (integer != value) return std::nullopt;
  return integer;
}

class CharstringMachine {
 public:
  explicit CharstringMachine(const CharstringContext& context) : context_(context) {}

  Type1GlyphResult run(std::span<const uint8_t> charstring) {
    Type1GlyphResult result;
    Flow flow = runEncrypted(charstring, 0);
    if (flow == Flow::Error || flow == Flow::Return) {
      // Returning from the top level is as malformed as any other error.
      result.status = Type1Status::InvalidFont;
      return result;
    }
    result.path = std::move(path_);
    result.sideBearing = sideBearing_;
    result.advance = advance_;
    return result;
  }

 private:
  enum class Flow { Continue, Return, EndChar, Error };

  Flow runEncrypted(std::span<const uint8_t> cipher, int depth) {
    if (depth > kMaxSubrDepth) return Flow::Error;
    std::vector<uint8_t> plain = decryptCharstring(cipher, context_.lenIV);
    return execute(plain, depth);
  }

  Flow execute(std::span<const uint8_t> program, int depth) {
    size_t pos = 0;
    while (pos < program.size()) {
      if (++operations_ > kMaxCharstringOperations) return Flow::Error;
      uint8_t v = program[pos++];
      if (v >= 32) {
        std::optional<double> number = readNumber(v, program, pos);
        if (!number || operands_.size() >= kMaxOperands) return Flow::Error;
        operands_.push_back(*number);
        continue;
      }
      int op = v;
      if (op == kEscape) {
        if (pos >= program.size()) return Flow::Error;
        op = 32 + program[pos++];
      }
      Flow flow = executeOperator(op, depth);
      if (flow != Flow::Continue) return flow;
    }
    // Running off the end of a subroutine acts as return; of a glyph, as endchar.
    return depth == 0 ? Flow::EndChar : Flow::Return;
  }

  static std::optional<double> readNumber(uint8_t v, std::span<const uint8_t> program,
                                          size_t& pos) {
    if (v <= 246) return v - 139.0;
    if (v <= 254) {
      if (pos >= program.size()) return std::nullopt;
      int w = program[pos++];
      return v <= 250 ? (v - 247) * 256.0 + w + 108 : -(v - 251) * 256.0 - w - 108;
    }
    if (program.size() - pos < 4) return std::nullopt;
    uint32_t bits = uint32_t{program[pos]} << 24 | uint32_t{program[pos + 1]} << 16 |
                    uint32_t{program[pos + 2]} << 8 | uint32_t{program[pos + 3]};
    pos += 4;
    return static_cast<int32_t>(bits);
  }

  // The top `count` operands, bottom first; nullptr when there are fewer.
  const double* args(size_t count) const {
    return operands_.size() < count ? nullptr : operands_.data() + operands_.size() - count;
  }

  Flow executeOperator(int op, int depth) {
    switch (op) {
      case kHstem: case kVstem: case kVstem3: case kHstem3: case kDotsection:
        operands_.clear();  // hints do not change the outline
        return Flow::Continue;
      case kHsbw: case kSbw: return setWidth(op == kSbw);
      case kRmoveto: return withArgs(2, [&](const double* a) { moveBy({a[0], a[1]}); });
      case kHmoveto: return withArgs(1, [&](const double* a) { moveBy({a[0], 0}); });
      case kVmoveto: return withArgs(1, [&](const double* a) { moveBy({0, a[0]}); });
      case kRlineto: return withArgs(2, [&](const double* a) { lineBy({a[0], a[1]}); });
      case kHlineto: return withArgs(1, [&](const double* a) { lineBy({a[0], 0}); });
      case kVlineto: return withArgs(1, [&](const double* a) { lineBy({0, a[0]}); });
      case kRrcurveto:
        return withArgs(6, [&](const double* a) {
          curveBy({a[0], a[1]}, {a[2], a[3]}, {a[4], a[5]});
        });
      case kHvcurveto:
        return withArgs(4, [&](const double* a) { curveBy({a[0], 0}, {a[1], a[2]}, {0, a[3]}); });
      case kVhcurveto:
        return withArgs(4, [&](const double* a) { curveBy({0, a[0]}, {a[1], a[2]}, {a[3], 0}); });
      case kClosepath:
        if (!needMove_) path_.close();
        startNextSubpathAt(current_);
        operands_.clear();
        return Flow::Continue;
      case kCallsubr: return callSubr(depth);
      case kReturn: return depth == 0 ? Flow::Error : Flow::Return;
      case kEndchar: operands_.clear(); return Flow::EndChar;
      case kDiv: return divide();
      case kCallothersubr: return callOtherSubr();
      case kPop:
        if (otherSubrStack_.empty() || operands_.size() >= kMaxOperands) return Flow::Error;
        operands_.push_back(otherSubrStack_.back());
        otherSubrStack_.pop_back();
        return Flow::Continue;
      case kSetcurrentpoint:
        return withArgs(2, [&](const double* a) { current_ = origin_ + Point{a[0], a[1]}; });
      case kSeac: return composeAccented(depth);
      default: return Flow::Error;
    }
  }

  template <typename Action>
  Flow withArgs(size_t count, Action&& action) {
    const double* a = args(count);
    if (!a) return Flow::Error;
    action(a);
    operands_.clear();
    return Flow::Continue;
  }

  // sbx wx hsbw -     sbx sby wx wy sbw -
  Flow setWidth(bool bothAxes) {
    const double* a = args(bothAxes ? 4 : 2);
    if (!a) return Flow::Error;
    sideBearing_ = bothAxes ? Point{a[0], a[1]} : Point{a[0], 0};
    advance_ = bothAxes ? Point{a[2], a[3]} : Point{a[1], 0};
    current_ = origin_ + sideBearing_;
    startNextSubpathAt(origin_);
    operands_.clear();
    return Flow::Continue;
  }

  void moveBy(Point delta) {
    current_ = current_ + delta;
    // Inside flex the moves only carry points for OtherSubr 2 to record.
    if (!inFlex_) startNextSubpathAt(current_);
  }

  void startNextSubpathAt(Point start) {
    needMove_ = true;
    nextSubpathStart_ = start;
  }

  void startSubpathIfNeeded() {
    if (!needMove_) return;
    path_.moveTo(nextSubpathStart_);
    needMove_ = false;
  }

  void lineBy(Point delta) {
    startSubpathIfNeeded();
    current_ = current_ + delta;
    path_.lineTo(current_);
  }

  void curveBy(Point d1, Point d2, Point d3) {
    startSubpathIfNeeded();
    Point c1 = current_ + d1;
    Point c2 = c1 + d2;
    current_ = c2 + d3;
    path_.cubicTo(c1, c2, current_);
  }

  // subr# callsubr -
  Flow callSubr(int depth) {
    if (operands_.empty() || !context_.subr) return Flow::Error;
    std::optional<int> index = toInteger(operands_.back());
    operands_.pop_back();
    if (!index) return Flow::Error;
    std::optional<std::span<const uint8_t>> subr = context_.subr(*index);
    if (!subr) return Flow::Error;
    Flow flow = runEncrypted(*subr, depth + 1);
    return flow == Flow::Return ? Flow::Continue : flow;
  }

  // num1 num2 div quotient
  Flow divide() {
    const double* a = args(2);
    if (!a || a[1] == 0) return Flow::Error;
    double quotient = a[0] / a[1];
    operands_.resize(operands_.size() - 2);
    operands_.push_back(quotient);
    return Flow::Continue;
  }

  // arg1 ... argn n othersubr# callothersubr -
  Flow callOtherSubr() {
    const double* a = args(2);
    if (!a) return Flow::Error;
    std::optional<int> count = toInteger(a[0]);
    std::optional<int> number = toInteger(a[1]);
    operands_.resize(operands_.size() - 2);
    if (!count || !number || *count < 0 || static_cast<size_t>(*count) > operands_.size() ||
        otherSubrStack_.size() + static_cast<size_t>(*count) > kMaxOtherSubrStack) {
      return Flow::Error;
    }
    for (int i = 0; i < *count; ++i) {
      otherSubrStack_.push_back(operands_.back());
      operands_.pop_back();
    }
    switch (*number) {
      case 0: return endFlex(static_cast<size_t>(*count));
      case 1:
        startSubpathIfNeeded();
        inFlex_ = true;
        flexPoints_.clear();
        return Flow::Continue;
      case 2:
        if (!inFlex_ || flexPoints_.size() >= kFlexPointCount) return Flow::Error;
        flexPoints_.push_back(current_);
        return Flow::Continue;
      case 3:
        if (*count != 1) return Flow::Error;
        otherSubrStack_.back() = 3;
        return Flow::Continue;
      default:
        return Flow::Continue;
    }
  }

  // flexheight x y 3 0 callothersubr: draws the flex, leaves y x for `pop pop setcurrentpoint`.
  Flow endFlex(size_t count) {
    if (!inFlex_ || count != 3 || flexPoints_.size() != kFlexPointCount) return Flow::Error;
    const std::vector<Point>& p = flexPoints_;
    path_.cubicTo(p[1], p[2], p[3]);
    path_.cubicTo(p[4], p[5], p[6]);
    inFlex_ = false;
    // The stack holds y x flexheight (top last); results are popped x first, then y.
    otherSubrStack_.pop_back();
    return Flow::Continue;
  }

  // asb adx ady bchar achar seac -
  Flow composeAccented(int depth) {
    const double* a = args(5);
    if (!a || inSeac_ || !context_.glyphForStandardCode) return Flow::Error;
    double asb = a[0];
    Point accentOffset{a[1], a[2]};
    std::optional<int> baseCode = toInteger(a[3]);
    std::optional<int> accentCode = toInteger(a[4]);
    operands_.clear();
    if (!baseCode || !accentCode) return Flow::Error;
    auto base = context_.glyphForStandardCode(*baseCode);
    auto accent = context_.glyphForStandardCode(*accentCode);
    if (!base || !accent) return Flow::Error;

    Point compositeSideBearing = sideBearing_;
    Point compositeAdvance = advance_;
    inSeac_ = true;
    if (!runComponent(*base, {0, 0}, depth)) return Flow::Error;
    Point accentOrigin{compositeSideBearing.x + accentOffset.x - asb, accentOffset.y};
    if (!runComponent(*accent, accentOrigin, depth)) return Flow::Error;
    sideBearing_ = compositeSideBearing;
    advance_ = compositeAdvance;
    return Flow::EndChar;
  }

  bool runComponent(std::span<const uint8_t> charstring, Point origin, int depth) {
    origin_ = origin;
    current_ = origin;
    startNextSubpathAt(origin);
    inFlex_ = false;
    operands_.clear();
    // A component that runs off its end without endchar is accepted, as a glyph is.
    Flow flow = runEncrypted(charstring, depth + 1);
    return flow == Flow::EndChar || flow == Flow::Return;
  }

  const CharstringContext& context_;
  std::vector<double> operands_;
  std::vector<double> otherSubrStack_;
  graphics::Path path_;
  Point current_{};
  Point origin_{};  // where the glyph being run has its origin: non-zero for a seac accent
  Point sideBearing_{};
  Point advance_{};
  bool needMove_ = true;  // the next line or curve first moves to nextSubpathStart_
  Point nextSubpathStart_{};
  bool inFlex_ = false;
  bool inSeac_ = false;
  std::vector<Point> flexPoints_;
  int operations_ = 0;
};

}  // namespace

Type1GlyphResult interpretCharstring(std::span<const uint8_t> charstring,
                                     const CharstringContext& context) {
  CharstringMachine machine(context);
  return machine.run(charstring);
}

}  // namespace sinew::fonts
