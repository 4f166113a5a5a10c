// PostScript functions (PLRM 3rd ed. 3.10): sampled (FunctionType 0), exponential (2), stitching
// (3) and PostScript calculator (4) functions of m inputs and n outputs, as smooth shadings use
// them. The interpreter reads the dictionaries (operators/shading_reader.cpp) and translates a
// calculator procedure into the small program of CalculatorOp below; everything here is plain
// arithmetic on doubles.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sinew::paint {

// One step of a calculator function's program: the operators of PLRM Table 3.44, numbers and
// booleans to push, and the jumps that `if` and `ifelse` become.
struct CalculatorOp {
  enum class Code : uint8_t {
    PushNumber, PushInteger, PushBool,
    JumpUnless,  // pops a boolean; when false, continues at `target`
    Jump,        // continues at `target`
    Abs, Add, Atan, Ceiling, Cos, Cvi, Cvr, Div, Exp, Floor, Idiv, Ln, Log, Mod, Mul, Neg, Round, Sin,
    Sqrt, Sub, Truncate,
    And, Bitshift, Eq, Ge, Gt, Le, Lt, Ne, Not, Or, Xor,
    Copy, Dup, Exch, Index, Pop, Roll,
  };
  Code code = Code::PushNumber;
  double value = 0;     // Push*: the value
  uint32_t target = 0;  // Jump*: the op to continue at
};

// A calculator function's operand stack holds at most this many values (PLRM: 100).
inline constexpr size_t kCalculatorStackLimit = 100;

// The FunctionTypes evaluated: every type of PostScript LanguageLevel 3.
inline constexpr int kFunctionTypes[] = {0, 2, 3, 4};

struct Function {
  int type = 2;                        // 0 sampled, 2 exponential, 3 stitching, 4 calculator
  std::vector<double> domain{0, 1};    // 2 per input
  std::vector<double> range;           // 2 per output; empty when unbounded (types 2 and 3)
  // Type 0: samples in a grid of size[0] x size[1] ..., each bitsPerSample wide; `encode` maps
  // each input onto the grid, `decode` each sample onto the output.
  std::vector<int> size;
  int bitsPerSample = 8;
  std::vector<uint32_t> samples;       // size[0] * size[1] ... * outputs, first input fastest
  std::vector<double> decode;
  // Types 0 and 3: 2 per input (0) or per stitched function (3).
  std::vector<double> encode;
  // Type 2: C0 + t^N (C1 - C0).
  std::vector<double> c0, c1;
  double exponent = 1;
  // Type 3: the one-input functions, and the bounds between their subdomains.
  std::vector<Function> functions;
  std::vector<double> bounds;
  // Type 4.
  std::vector<CalculatorOp> program;

  size_t inputs() const { return domain.size() / 2; }
  size_t outputs() const;
  // Writes outputs() values for the inputs() values at `in` (each clipped to the domain).
  void evaluate(const double* in, double* out) const;
  void evaluate(double t, double* out) const { evaluate(&t, out); }
  // About how many steps one evaluation takes (the painters' budgets weigh pixels by it).
  size_t cost() const;
};

// The most inputs a function may have (type 0 interpolates between 2^inputs samples).
inline constexpr size_t kMaxFunctionInputs = 8;

// Runs a calculator program on `stack` (the inputs on entry, the results on exit); false when it
// fails (too few operands, a wrong type, overflow): the caller then takes zeros.
bool runCalculator(const std::vector<CalculatorOp>& program, std::vector<double>& stack);

}  // namespace sinew::paint
