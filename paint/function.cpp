#include "paint/function.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sinew::paint {

namespace {

double interpolate(double x, double x0, double x1, double y0, double y1) {
  return x1 == x0 ? y0 : y0 + (x - x0) * (y1 - y0) / (x1 - x0);
}

double clampTo(double v, double a, double b) { return std::clamp(v, std::min(a, b), std::max(a, b)); }

// Type 0: multilinear interpolation between the 2^m samples around the encoded inputs.
void evaluateSampled(const Function& f, const double* in, double* out) {
  size_t m = f.inputs(), n = f.outputs();
  double fraction[kMaxFunctionInputs];
  size_t base[kMaxFunctionInputs], stride[kMaxFunctionInputs];
  size_t step = 1;
  for (size_t i = 0; i < m; ++i) {
    double x = clampTo(in[i], f.domain[2 * i], f.domain[2 * i + 1]);
    double e = interpolate(x, f.domain[2 * i], f.domain[2 * i + 1], f.encode[2 * i], f.encode[2 * i + 1]);
    e = std::clamp(std::isfinite(e) ? e : 0.0, 0.0, static_cast<double>(f.size[i] - 1));
    base[i] = static_cast<size_t>(std::floor(e));
    if (base[i] + 1 >= static_cast<size_t>(f.size[i])) base[i] = std::max(0, f.size[i] - 2);
    fraction[i] = f.size[i] > 1 ? e - static_cast<double>(base[i]) : 0;
    stride[i] = step;
    step *= static_cast<size_t>(f.size[i]);
  }
  double maxSample = std::ldexp(1.0, f.bitsPerSample) - 1;
  for (size_t j = 0; j < n; ++j) {
    double value = 0;
    for (size_t corner = 0; corner < (size_t{1} << m); ++corner) {
      double weight = 1;
      size_t index = 0;
      for (size_t i = 0; i < m; ++i) {
        bool up = (corner >> i) & 1;
        weight *= up ? fraction[i] : 1 - fraction[i];
        index += (base[i] + (up && f.size[i] > 1 ? 1 : 0)) * stride[i];
      }
      if (weight == 0) continue;
      size_t at = index * n + j;
      value += weight * (at < f.samples.size() ? f.samples[at] : 0);  // short data reads as 0
    }
    out[j] = interpolate(value, 0, maxSample, f.decode[2 * j], f.decode[2 * j + 1]);
  }
}

void evaluateStitching(const Function& f, double t, double* out) {
  // The subdomain t falls in: [domain0, bounds0), [bounds0, bounds1), ... [boundsk-1, domain1].
  size_t k = 0;
  while (k < f.bounds.size() && t >= f.bounds[k]) ++k;
  double lo = k == 0 ? f.domain[0] : f.bounds[k - 1];
  double hi = k == f.bounds.size() ? f.domain[1] : f.bounds[k];
  double e0 = f.encode[2 * k], e1 = f.encode[2 * k + 1];
  double u = hi > lo ? e0 + (t - lo) * (e1 - e0) / (hi - lo) : e0;
  f.functions[k].evaluate(u, out);
}

void evaluateCalculator(const Function& f, const double* in, double* out) {
  std::vector<double> stack(in, in + f.inputs());
  size_t n = f.outputs();
  bool ok = runCalculator(f.program, stack) && stack.size() >= n;
  for (size_t j = 0; j < n; ++j) out[j] = ok ? stack[stack.size() - n + j] : 0;
}

}  // namespace

size_t Function::outputs() const {
  if (type == 2) return c0.size();
  if (type == 3) return functions.empty() ? 0 : functions.front().outputs();
  return range.size() / 2;
}

size_t Function::cost() const {
  switch (type) {
    case 0: return (size_t{1} << inputs()) * outputs();
    case 3: {
      size_t most = 1;
      for (const Function& f : functions) most = std::max(most, f.cost());
      return most + bounds.size();
    }
    case 4: return program.size() + 1;
    default: return outputs();
  }
}

void Function::evaluate(const double* in, double* out) const {
  size_t m = inputs();
  double clipped[kMaxFunctionInputs];
  for (size_t i = 0; i < m && i < kMaxFunctionInputs; ++i) clipped[i] = clampTo(in[i], domain[2 * i], domain[2 * i + 1]);
  switch (type) {
    case 0: evaluateSampled(*this, clipped, out); break;
    case 2: {
      double p = std::pow(clipped[0], exponent);
      for (size_t i = 0; i < c0.size(); ++i) out[i] = c0[i] + p * (c1[i] - c0[i]);
      break;
    }
    case 3: evaluateStitching(*this, clipped[0], out); break;
    default: evaluateCalculator(*this, clipped, out); break;
  }
  for (size_t i = 0; 2 * i + 1 < range.size(); ++i) out[i] = clampTo(out[i], range[2 * i], range[2 * i + 1]);
}

}  // namespace sinew::paint
