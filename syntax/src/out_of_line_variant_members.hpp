// The members of OutOfLineVariant, for the one file that instantiates each of the syntax
// layer's variants (`template class OutOfLineVariant<...>;`).
#pragma once

#include "v3c/syntax/out_of_line_variant.hpp"

namespace v3c {

template <class... A>
OutOfLineVariant<A...>::OutOfLineVariant() = default;
template <class... A>
OutOfLineVariant<A...>::OutOfLineVariant(const OutOfLineVariant&) = default;
template <class... A>
OutOfLineVariant<A...>::OutOfLineVariant(OutOfLineVariant&&) noexcept = default;
template <class... A>
OutOfLineVariant<A...>& OutOfLineVariant<A...>::operator=(const OutOfLineVariant&) = default;
template <class... A>
OutOfLineVariant<A...>& OutOfLineVariant<A...>::operator=(OutOfLineVariant&&) noexcept = default;
template <class... A>
OutOfLineVariant<A...>::~OutOfLineVariant() = default;

}  // namespace v3c
