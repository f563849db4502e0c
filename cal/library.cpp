#include "cal/library.h"

#include <cmath>

#include "cal/noise.h"

namespace cal {

namespace {

constexpr Builtin kBuiltins[] = {
    {"if", Op::choose, 3, 3},        {"select", Op::select, 1, -1},   {"min", Op::min, 1, -1},
    {"max", Op::max, 1, -1},         {"arg", Op::host_arg, 1, 1},     {"rand", Op::rand, 1, 1},
    {"floor", Op::floor, 1, 1},      {"ceil", Op::ceil, 1, 1},        {"sqrt", Op::sqrt, 1, 1},
    {"exp", Op::exp, 1, 1},          {"log", Op::log, 1, 1},          {"log10", Op::log10, 1, 1},
    {"sin", Op::sin, 1, 1},          {"cos", Op::cos, 1, 1},          {"tan", Op::tan, 1, 1},
    {"asin", Op::asin, 1, 1},        {"acos", Op::acos, 1, 1},        {"atan", Op::atan, 1, 1},
    {"atan2", Op::atan2, 2, 2},      {"erf", Op::erf, 1, 1},          {"erfc", Op::erfc, 1, 1},
    {"noise3", Op::noise3, 3, 3},    {"noise3x", Op::noise3x, 3, 3},  {"noise3y", Op::noise3y, 3, 3},
    {"noise3z", Op::noise3z, 3, 3},  {"fnoise3", Op::fnoise3, 3, 3},
};

}  // namespace

const Builtin* findBuiltin(std::string_view name) {
  for (const Builtin& b : kBuiltins) {
    if (b.name == name) return &b;
  }
  return nullptr;
}

std::string_view builtinName(Op op) {
  for (const Builtin& b : kBuiltins) {
    if (b.op == op) return b.name;
  }
  return "";
}

double radianceRand(double x) {
  // calfunc.c's map: scale x by e (plus a term that keeps small x apart),
  // shift by pi/4 less its whole part, invert scaled by 1e5, and keep the
  // fraction. Radiance's Linux build (-mfma) computes 1 + x*x as one fused
  // multiply-add; so does this, for the same bits.
  x *= 1.0 / std::fma(x, x, 1.0) + 2.71828182845904;
  x += .785398163397447 - std::floor(x);
  x = 1e5 / x;
  return x - std::floor(x);
}

namespace {
double floorOf(double x) { return std::floor(x); }
double ceilOf(double x) { return std::ceil(x); }
double sqrtOf(double x) { return std::sqrt(x); }
double expOf(double x) { return std::exp(x); }
double logOf(double x) { return std::log(x); }
double log10Of(double x) { return std::log10(x); }
double sinOf(double x) { return std::sin(x); }
double cosOf(double x) { return std::cos(x); }
double tanOf(double x) { return std::tan(x); }
double asinOf(double x) { return std::asin(x); }
double acosOf(double x) { return std::acos(x); }
double atanOf(double x) { return std::atan(x); }
double erfOf(double x) { return std::erf(x); }
double erfcOf(double x) { return std::erfc(x); }
}  // namespace

UnaryFunction unaryLibraryFunction(Op op) {
  switch (op) {
    case Op::rand: return radianceRand;
    case Op::floor: return floorOf;
    case Op::ceil: return ceilOf;
    case Op::sqrt: return sqrtOf;
    case Op::exp: return expOf;
    case Op::log: return logOf;
    case Op::log10: return log10Of;
    case Op::sin: return sinOf;
    case Op::cos: return cosOf;
    case Op::tan: return tanOf;
    case Op::asin: return asinOf;
    case Op::acos: return acosOf;
    case Op::atan: return atanOf;
    case Op::erf: return erfOf;
    case Op::erfc: return erfcOf;
    default: return nullptr;
  }
}

double applyLibrary(Op op, const double* a, int n) {
  if (const UnaryFunction f = unaryLibraryFunction(op)) return f(a[0]);
  switch (op) {
    case Op::min: {
      // Radiance compares the first with the others from the last down.
      double v = a[0];
      for (int i = n - 1; i >= 1; --i) {
        if (v > a[i]) v = a[i];
      }
      return v;
    }
    case Op::max: {
      double v = a[0];
      for (int i = n - 1; i >= 1; --i) {
        if (v < a[i]) v = a[i];
      }
      return v;
    }
    case Op::atan2: return std::atan2(a[0], a[1]);
    case Op::noise3: return noise3(a[0], a[1], a[2]);
    case Op::noise3x: return noise3Slope(0, a[0], a[1], a[2]);
    case Op::noise3y: return noise3Slope(1, a[0], a[1], a[2]);
    case Op::noise3z: return noise3Slope(2, a[0], a[1], a[2]);
    case Op::fnoise3: return fnoise3(a[0], a[1], a[2]);
    default: return 0;  // never called with the others
  }
}

double applyPure(Op op, const double* a, int n, Warning& warning) {
  switch (op) {
    case Op::add: return (0.0 + a[0]) + a[1];  // from 0, as Radiance sums
    case Op::sub: return a[0] - a[1];
    case Op::mul: return a[0] * a[1];
    case Op::div:
      if (a[1] == 0) {
        warning = Warning::division_by_zero;
        return 0;
      }
      return a[0] / a[1];
    case Op::pow: {
      const double v = std::pow(a[0], a[1]);
      if (!std::isfinite(v)) {
        warning = Warning::illegal_power;
        return 0;
      }
      return v;
    }
    case Op::negate: return -a[0];
    default: break;
  }
  const double v = applyLibrary(op, a, n);
  if (std::isnan(v)) {
    warning = Warning::domain;
    return 0;
  }
  if (std::isinf(v)) {
    warning = Warning::range;
    return 0;
  }
  return v;
}

}  // namespace cal
