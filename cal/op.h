#pragma once
// The operations of a compiled cal program (Program's nodes).
#include <cstdint>

namespace cal {

// The order matters to isPure (add..negate, min..fnoise3).
enum class Op : uint8_t {
  number,
  add, sub, mul, div, pow, negate,
  variable,        // a definition's value, cached per epoch
  host,            // a host variable
  param,           // a parameter of the function being evaluated
  call,            // a call of a user function
  call_param,      // a call of a function parameter (its value is a function id)
  function_value,  // a function passed as an argument: its id
  host_arg,        // arg(n): the host's real arguments
  channel,         // $N: an input column, from the host
  host_call,       // a call of a function the host supplies
  invalid,         // an undefined name or a wrong call, reported if reachable
  // Fused forms made after linking (Linker::fuse): one operand is the node's
  // value instead of a child.
  add_number,        // child + value (a sum, from 0 as Radiance's)
  mul_number,        // child * value
  host_call_number,  // a host function of one argument, the value
  choose, select,  // choose is if(); both evaluate only the branch taken
  min, max,
  rand, floor, ceil, sqrt, exp, log, log10, sin, cos, tan, asin, acos, atan, atan2,
  erf, erfc, noise3, noise3x, noise3y, noise3z, fnoise3
};

// An operation whose value depends on its operands' values alone.
constexpr bool isPure(Op op) {
  return (op >= Op::add && op <= Op::negate) || (op >= Op::min && op <= Op::fnoise3);
}

// An operation that is a built-in function of the library (its result is
// checked as Radiance's libfunc() checks it: NaN or infinity gives 0 with a
// warning).
constexpr bool isLibraryFunction(Op op) { return op >= Op::choose; }

}  // namespace cal
