#pragma once
// The built-in functions of Radiance 6's calcomp library (calfunc.c: if,
// select, min, max, rand, floor .. atan2) and those rtrace adds (func.c,
// noise3.c: erf, erfc, arg, noise3, noise3x/y/z, fnoise3), with their
// argument counts and their arithmetic as Radiance computes it.
#include <string_view>

#include "cal/op.h"

namespace cal {

struct Builtin {
  std::string_view name;
  Op op;
  int min_args;
  int max_args;  // -1: any number
};

// The built-in of that name, or nullptr. arg() is Op::host_arg.
const Builtin* findBuiltin(std::string_view name);
// Its name ("" for an operation that is not a built-in function).
std::string_view builtinName(Op op);

// What went wrong in an operation, as Radiance warns of it: a division by
// zero, a power that is not a finite number, a library function whose
// result is not (domain: NaN, range: infinite). Each gives 0.
enum class Warning : uint8_t { none, division_by_zero, illegal_power, domain, range };

// The value of a pure operation (isPure) on n operands; sets warning (and
// returns 0) as Radiance does. Library functions' results are checked here.
double applyPure(Op op, const double* operands, int n, Warning& warning);
// A library function's (min..fnoise3) value as computed, unchecked.
double applyLibrary(Op op, const double* operands, int n);
// The one-argument library functions (rand .. erfc, but atan2): what
// applyLibrary computes for them; nullptr for another op.
using UnaryFunction = double (*)(double);
UnaryFunction unaryLibraryFunction(Op op);

// Radiance's rand(x): a value in [0, 1) from a chaotic map of x.
double radianceRand(double x);

}  // namespace cal
