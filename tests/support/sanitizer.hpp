// Whether the tests run under AddressSanitizer (slower, and freed blocks held in quarantine).
#pragma once

namespace v3c::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

}  // namespace v3c::test
