#pragma once
// A non-owning reference to a callable, for callbacks on hot paths: one
// indirect call, no allocation, no virtual dispatch. The callable must
// outlive the view (a lambda passed as an argument does).
#include <memory>
#include <type_traits>
#include <utility>

namespace engine {

template <class Signature>
class FunctionView;

template <class R, class... Args>
class FunctionView<R(Args...)> {
  using Plain = R (*)(Args...);

 public:
  template <class F>
    requires(!std::is_same_v<std::remove_cvref_t<F>, FunctionView> && std::is_invocable_r_v<R, F&, Args...>)
  FunctionView(F&& f) {  // NOLINT: implicit on purpose, so lambdas pass directly
    using T = std::remove_reference_t<F>;
    if constexpr (std::is_function_v<T> || std::is_pointer_v<std::remove_cv_t<T>>) {
      context_.function = f;
      call_ = [](Context c, Args... args) -> R { return c.function(std::forward<Args>(args)...); };
    } else {
      context_.object = const_cast<void*>(static_cast<const void*>(std::addressof(f)));
      call_ = [](Context c, Args... args) -> R { return (*static_cast<T*>(c.object))(std::forward<Args>(args)...); };
    }
  }
  R operator()(Args... args) const { return call_(context_, std::forward<Args>(args)...); }

 private:
  union Context {
    void* object;
    Plain function;
  };
  Context context_{};
  R (*call_)(Context, Args...) = nullptr;
};

}  // namespace engine
