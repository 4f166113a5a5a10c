// The PostScript calculator (FunctionType 4) without PostScript: a program of CalculatorOp run
// on a stack of numbers and booleans. Integers stay integers where PostScript keeps them so
// (add, sub, mul, idiv, mod, bitshift, cvi, ...), as gs's calculator does.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "paint/function.h"

namespace sinew::paint {

namespace {

enum class Kind : uint8_t { Real, Integer, Boolean };

struct Value {
  double v = 0;
  Kind kind = Kind::Real;
};

using Code = CalculatorOp::Code;

bool fitsInteger(double v) { return v >= -2147483648.0 && v <= 2147483647.0; }

// An integer result when both operands are integers and it fits, else a real (as PostScript).
Value arithmetic(Code code, Value a, Value b) {
  bool integers = a.kind == Kind::Integer && b.kind == Kind::Integer;
  double r = code == Code::Add ? a.v + b.v : code == Code::Sub ? a.v - b.v : a.v * b.v;
  return {r, integers && fitsInteger(r) ? Kind::Integer : Kind::Real};
}

class Machine {
 public:
  explicit Machine(std::vector<double>& stack) : out_(stack) {
    for (double v : stack) values_.push_back({v, Kind::Real});
  }
  bool run(const std::vector<CalculatorOp>& program) {
    for (size_t pc = 0; pc < program.size();) {
      const CalculatorOp& op = program[pc++];
      if (op.code == Code::Jump) {
        pc = op.target;
      } else if (op.code == Code::JumpUnless) {
        Value c;
        if (!pop(c, Kind::Boolean)) return false;
        if (c.v == 0) pc = op.target;
      } else if (!step(op)) {
        return false;
      }
    }
    out_.clear();
    for (const Value& v : values_) out_.push_back(v.v);
    return true;
  }

 private:
  bool push(Value v) {
    if (values_.size() >= kCalculatorStackLimit) return false;
    values_.push_back(v);
    return true;
  }
  bool pop(Value& v) {
    if (values_.empty()) return false;
    v = values_.back();
    values_.pop_back();
    return true;
  }
  bool pop(Value& v, Kind kind) { return pop(v) && v.kind == kind; }
  bool popNumber(Value& v) { return pop(v) && v.kind != Kind::Boolean; }
  bool real(double r) { return std::isfinite(r) && push({r, Kind::Real}); }
  bool integer(double r) { return push({r, Kind::Integer}); }
  bool boolean(bool b) { return push({b ? 1.0 : 0.0, Kind::Boolean}); }

  bool unary(Code code) {
    Value a;
    if (!popNumber(a)) return false;
    bool isInt = a.kind == Kind::Integer;
    switch (code) {
      case Code::Abs: return isInt && fitsInteger(std::fabs(a.v)) ? integer(std::fabs(a.v)) : real(std::fabs(a.v));
      case Code::Neg: return isInt && fitsInteger(-a.v) ? integer(-a.v) : real(-a.v);
      case Code::Ceiling: return push({std::ceil(a.v), a.kind});
      case Code::Floor: return push({std::floor(a.v), a.kind});
      case Code::Round: return push({std::floor(a.v + 0.5), a.kind});
      case Code::Truncate: return push({std::trunc(a.v), a.kind});
      case Code::Cos: return real(std::cos(a.v * M_PI / 180));
      case Code::Sin: return real(std::sin(a.v * M_PI / 180));
      case Code::Sqrt: return a.v >= 0 && real(std::sqrt(a.v));
      case Code::Exp: return false;  // binary: handled by binary()
      case Code::Ln: return a.v > 0 && real(std::log(a.v));
      case Code::Log: return a.v > 0 && real(std::log10(a.v));
      case Code::Cvi: return fitsInteger(std::trunc(a.v)) && integer(std::trunc(a.v));
      case Code::Cvr: return real(a.v);
      default: return false;
    }
  }

  bool binary(Code code) {
    Value b, a;
    if (!pop(b) || !pop(a)) return false;
    bool numbers = a.kind != Kind::Boolean && b.kind != Kind::Boolean;
    bool integers = a.kind == Kind::Integer && b.kind == Kind::Integer;
    switch (code) {
      case Code::Add: case Code::Sub: case Code::Mul:
        return numbers && push(arithmetic(code, a, b));
      case Code::Div: return numbers && b.v != 0 && real(a.v / b.v);
      case Code::Idiv: return integers && b.v != 0 && fitsInteger(std::trunc(a.v / b.v)) && integer(std::trunc(a.v / b.v));
      case Code::Mod: return integers && b.v != 0 && integer(std::fmod(a.v, b.v));
      case Code::Exp: return numbers && real(std::pow(a.v, b.v));
      case Code::Atan: {
        if (!numbers || (a.v == 0 && b.v == 0)) return false;
        double angle = std::atan2(a.v, b.v) * 180 / M_PI;
        return real(angle < 0 ? angle + 360 : angle);
      }
      case Code::Bitshift: {
        if (!integers) return false;
        auto x = static_cast<uint32_t>(static_cast<int32_t>(a.v));
        int s = static_cast<int>(b.v);
        uint32_t r = s >= 32 || s <= -32 ? 0 : s >= 0 ? x << s : x >> -s;
        return integer(static_cast<int32_t>(r));
      }
      case Code::And: case Code::Or: case Code::Xor: {
        if (a.kind != b.kind || a.kind == Kind::Real) return false;
        auto x = static_cast<int32_t>(a.v), y = static_cast<int32_t>(b.v);
        int32_t r = code == Code::And ? x & y : code == Code::Or ? x | y : x ^ y;
        return push({static_cast<double>(r), a.kind});
      }
      case Code::Eq: return (numbers || a.kind == b.kind) && boolean(a.v == b.v);
      case Code::Ne: return (numbers || a.kind == b.kind) && boolean(a.v != b.v);
      case Code::Ge: return numbers && boolean(a.v >= b.v);
      case Code::Gt: return numbers && boolean(a.v > b.v);
      case Code::Le: return numbers && boolean(a.v <= b.v);
      case Code::Lt: return numbers && boolean(a.v < b.v);
      default: return false;
    }
  }

  bool stackOp(Code code) {
    Value a;
    switch (code) {
      case Code::Dup: return !values_.empty() && push(values_.back());
      case Code::Pop: return pop(a);
      case Code::Exch: {
        if (values_.size() < 2) return false;
        std::swap(values_[values_.size() - 1], values_[values_.size() - 2]);
        return true;
      }
      case Code::Copy: {
        if (!pop(a, Kind::Integer) || a.v < 0 || a.v > static_cast<double>(values_.size())) return false;
        size_t n = static_cast<size_t>(a.v), first = values_.size() - n;
        for (size_t i = 0; i < n; ++i)
          if (!push(values_[first + i])) return false;
        return true;
      }
      case Code::Index: {
        if (!pop(a, Kind::Integer) || a.v < 0 || a.v >= static_cast<double>(values_.size())) return false;
        return push(values_[values_.size() - 1 - static_cast<size_t>(a.v)]);
      }
      case Code::Roll: {
        Value j, n;
        if (!pop(j, Kind::Integer) || !pop(n, Kind::Integer)) return false;
        if (n.v < 0 || n.v > static_cast<double>(values_.size())) return false;
        auto count = static_cast<long>(n.v);
        if (count == 0) return true;
        long shift = static_cast<long>(std::fmod(j.v, static_cast<double>(count)));
        if (shift < 0) shift += count;
        auto first = values_.end() - count;
        std::rotate(first, values_.end() - shift, values_.end());
        return true;
      }
      default: return false;
    }
  }

  bool step(const CalculatorOp& op) {
    switch (op.code) {
      case Code::PushNumber: return push({op.value, Kind::Real});
      case Code::PushInteger: return push({op.value, Kind::Integer});
      case Code::PushBool: return boolean(op.value != 0);
      case Code::Not: {
        Value a;
        if (!pop(a) || a.kind == Kind::Real) return false;
        return push({a.kind == Kind::Boolean ? (a.v == 0 ? 1.0 : 0.0) : static_cast<double>(~static_cast<int32_t>(a.v)), a.kind});
      }
      case Code::Abs: case Code::Neg: case Code::Ceiling: case Code::Floor: case Code::Round:
      case Code::Truncate: case Code::Cos: case Code::Sin: case Code::Sqrt: case Code::Ln: case Code::Log:
      case Code::Cvi: case Code::Cvr:
        return unary(op.code);
      case Code::Copy: case Code::Dup: case Code::Exch: case Code::Index: case Code::Pop: case Code::Roll:
        return stackOp(op.code);
      default: return binary(op.code);
    }
  }

  std::vector<double>& out_;
  std::vector<Value> values_;
};

}  // namespace

bool runCalculator(const std::vector<CalculatorOp>& program, std::vector<double>& stack) {
  return Machine(stack).run(program);
}

}  // namespace sinew::paint
