// A std::variant whose construction, assignment and destruction are compiled once, in the
// syntax library, instead of in every file that copies or destroys a structure holding one: the
// variants of the syntax structures have dozens of alternatives, and instantiating those members
// costs seconds per file. Everything else is std::variant's (std::visit, std::get and
// std::holds_alternative take it as it is); std::variant_size and std::variant_alternative need
// its Base.
#pragma once

#include <variant>

namespace v3c {

template <class... Alternatives>
class OutOfLineVariant : public std::variant<Alternatives...> {
 public:
  using Base = std::variant<Alternatives...>;
  using Base::Base;
  using Base::operator=;

  OutOfLineVariant();
  OutOfLineVariant(const OutOfLineVariant&);
  OutOfLineVariant(OutOfLineVariant&&) noexcept;
  OutOfLineVariant& operator=(const OutOfLineVariant&);
  OutOfLineVariant& operator=(OutOfLineVariant&&) noexcept;
  ~OutOfLineVariant();
};

}  // namespace v3c
