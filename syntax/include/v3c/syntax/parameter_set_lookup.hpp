// A parameter set found by its id, as the descriptors that refer to one take it: a reference to
// a callable such as `[&](uint32_t id) { return sets.find_asps(id); }` returning the set received
// so far with that id, or nullptr. It borrows the callable (a temporary lives to the end of the
// call it is passed to), and being one type rather than a template parameter, it lets those
// descriptors be instantiated once, in syntax/src/.
#pragma once

#include <cstdint>
#include <type_traits>

namespace v3c {

template <class T>
class ParameterSetLookup;

// A callable giving the parameter set of type T with an id (the lookup itself excepted).
template <class F, class T>
concept ParameterSetFinder = !std::is_same_v<F, ParameterSetLookup<T>> &&
                             std::is_invocable_r_v<const T*, const F&, uint32_t>;

template <class T>
class ParameterSetLookup {
 public:
  template <ParameterSetFinder<T> F>
  ParameterSetLookup(const F& f)  // NOLINT(google-explicit-constructor): any finder converts
      : callable_(&f), call_([](const void* c, uint32_t id) -> const T* {
          return (*static_cast<const F*>(c))(id);
        }) {}

  const T* operator()(uint32_t id) const { return call_(callable_, id); }

 private:
  const void* callable_;
  const T* (*call_)(const void*, uint32_t);
};

}  // namespace v3c
