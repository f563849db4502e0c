#pragma once
// The flat form of a linked Program that evaluation runs (cal::Bytecode):
// each definition's body, and each argument of a call of a user function,
// becomes a sequence of instructions for a small stack machine, with every
// name resolved to a slot, numbers folded into the operation that uses them,
// constant variables replaced by their values, and the branches of if() and
// select() as jumps. It computes what the recursive walk over the Program's
// nodes computes (evaluate.cpp keeps that walk), in the same order, with the
// same warnings and errors, at a fraction of the cost per operation.
//
// Depth: the walk counts one level per node; a sequence knows its height
// (the deepest level of its nodes, its root being 1), so that a sequence
// started at depth d can only exceed the bound if d + height does. Such a
// sequence is left to the walk, which fails at the node the bound is
// crossed at; every other runs without counting.
//
// A small variable's body is inlined where it is used, between `cached`
// and `store` (its value kept per epoch all the same), so that most
// evaluations run one sequence, not one per variable.
//
// Radiance's error state (cal_errno): each library function, power, if() and
// select() clears it before evaluating its arguments and looks at it when
// it ends. When nothing among its arguments can touch that state, the
// clearing is done by the instruction that ends it (the same thing, later);
// otherwise an explicit `clear` comes first.
#include <cstdint>
#include <vector>

#include "cal/op.h"

namespace cal {

class Program;

enum class Code : uint8_t {
  number,        // push k
  host,          // push host variable a
  host_mul_k,    // push host variable a * k
  host_k_mul,    // push k * host variable a
  channel,       // push input column $a
  variable,      // push definition a's value (its node's level b)
  cached,        // definition b's value if kept this epoch: push it and skip a
                 // (its body, inlined, follows, then `store`)
  store,         // keeps the top as definition b's value for the epoch
  param,         // push argument a of the current call (level b)
  add, sub, mul, // [x y] -> x op y; add as Radiance's (0 + x) + y
  add_k,         // x -> (0 + x) + k
  sub_k,         // x -> x - k
  mul_k,         // x -> x * k
  k_add,         // y -> k + y (k already 0 + the number)
  k_sub,         // y -> k - y
  k_mul,         // y -> k * y
  negate,        // x -> -x
  divisor,       // [.. d]: d == 0 gives 0 with a warning and skips a instructions
  divide,        // [d x] -> x / d
  k_divide,      // d -> k / d, or 0 with a warning when d == 0
  divide_k,      // x -> x / k (k is not 0)
  divide_zero,   // push 0 with a warning (a division by the number 0)
  power,         // [x y] -> x ^ y (fresh: clears the error state first)
  power_k,       // x -> x ^ k
  clear,         // clears the error state
  jump,          // skips a instructions
  branch,        // pops x; x > 0 continues, else skips a (fresh: clears first)
  select,        // pops the index; jumps into the table that follows (b choices)
  finish,        // checks the value of if() or select() (op)
  library,       // [a arguments] -> op(arguments), checked (fresh: clears first)
  unary,         // x -> op(x) as `function` computes it, checked (fresh: clears first)
  host_arg,      // x -> arg(x) (node b)
  host_call,     // [a arguments] -> host function of node b, checked
  host_call_k,   // push host function a of k (node b), checked (clears first)
  call,          // push the call of node b's user function (level a)
  walk,          // push node b's value by the walk (level a)
  invalid,       // throws node b's error
  ret,           // the sequence's value is the top
};

struct Instruction {
  Code code = Code::ret;
  bool fresh = false;
  Op op = Op::number;
  int32_t a = 0;
  int32_t b = 0;
  double k = 0;
  double (*function)(double) = nullptr;  // unary: the library function
};

struct Sequence {
  int32_t first = 0;   // its first instruction; -1: too high, left to the walk
  int32_t height = 0;  // the deepest level of its nodes (the root is 1)
  int32_t stack = 0;   // the most values it holds at once
  int32_t root = -1;   // its node, for the walk
};

struct Bytecode {
  std::vector<Instruction> instructions;
  std::vector<Sequence> sequences;
  std::vector<int32_t> body;      // per definition: its body's sequence (-1: none)
  std::vector<int32_t> argument;  // per entry of the Program's kids: an argument's sequence (-1: none)
  std::vector<int32_t> expression;  // per ExpressionId: its definition (-1: absent)
};

// The flat form of a linked program (its nodes, constants and definitions).
Bytecode lower(const Program& program);

}  // namespace cal
