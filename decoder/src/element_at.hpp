// v[i], or a default value where the vector is shorter: coded lists a stream may leave short
// (hostile or not) are read without going past their end.
#pragma once

#include <cstddef>
#include <vector>

namespace v3c::decoder {

template <class T>
T element_at(const std::vector<T>& v, size_t i) {
  return i < v.size() ? v[i] : T{};
}

}  // namespace v3c::decoder
