// libFuzzer entry for the function language: any text either builds or is
// refused with CalError, and a built program's expressions, output columns
// and function reference evaluate or fail with CalError; nothing else may
// happen (no crash, no other exception, no stack exhaustion). Each is
// evaluated by the bytecode and by the walk (Context::setReferenceEvaluation),
// which must agree in every bit, warning and error.
//
// The input is split at its first two NUL bytes: a function file loaded in
// the global context, one loaded in context "f", and an expression compiled
// in context "f" (so contexts, $N columns, output columns and context marks
// are all reachable).
#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cal/builder.h"
#include "cal/error.h"
#include "cal/program.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::string_view parts[3];
  std::string_view rest = input;
  for (int i = 0; i < 2; ++i) {
    const size_t cut = rest.find('\0');
    if (cut == std::string_view::npos) break;
    parts[i] = rest.substr(0, cut);
    rest.remove_prefix(cut + 1);
  }
  parts[2] = rest;
  try {
    cal::ProgramBuilder builder;
    builder.allowChannels();
    const cal::HostId dx = builder.addHostVariable("Dx");
    builder.addHostVariable("Dy");
    const cal::HostFunctionId host = builder.addHostFunction("hf", -1);
    builder.addSource({"global.cal", std::string(parts[0]), ""});
    builder.addSource({"f.cal", std::string(parts[1]), "f"});
    const cal::ExpressionId e = builder.addExpression(std::string(parts[2]), "f", "fuzz");
    const cal::ExpressionId x = builder.addVariableIfDefined("x", "x");
    const cal::Program program = std::move(builder).build();
    std::vector<cal::ExpressionId> roots{e};
    if (program.present(x)) roots.push_back(x);
    for (const auto& o : program.outputs()) roots.push_back(o.expression);
    // What each root gives (its bits, or an error) and the warnings, in order.
    std::vector<std::string> outcomes[2];
    for (const bool reference : {false, true}) {
      std::vector<std::string>& out = outcomes[reference ? 1 : 0];
      // A small depth bound: sanitizers make every level's frame larger.
      cal::Context context(program, 500);
      context.setReferenceEvaluation(reference);
      context.setWarnings({&out, [](const void* w, std::string_view m) {
                             static_cast<std::vector<std::string>*>(const_cast<void*>(w))->emplace_back(m);
                           }});
      context.set(dx, 0.5);
      context.setHostFunction(host, {nullptr, [](const void*, std::span<const double> a) {
                                       return a.empty() ? 1.0 : a[0];
                                     }});
      context.setChannels({nullptr, [](const void*, int n) { return n * 0.25; }});
      const double args[] = {1, 2, 3};
      context.setArguments(args);
      for (int pass = 0; pass < 2; ++pass) {
        for (const cal::ExpressionId r : roots) {
          try {
            out.push_back(std::to_string(std::bit_cast<uint64_t>(cal::evaluate(program, context, r))));
          } catch (const cal::CalError& error) {
            out.emplace_back(error.what());
          }
        }
        // Again after a new epoch, all at once.
        context.newEpoch();
        std::vector<double> values(roots.size());
        try {
          const size_t n = cal::evaluate(program, context, roots, values);
          out.push_back(std::to_string(n));
          for (size_t i = 0; i < n; ++i) out.push_back(std::to_string(std::bit_cast<uint64_t>(values[i])));
        } catch (const cal::CalError& error) {
          out.emplace_back(error.what());
        }
        context.set(dx, -3);
      }
    }
    if (outcomes[0] != outcomes[1]) __builtin_trap();
  } catch (const cal::CalError&) {
  }
  return 0;
}
