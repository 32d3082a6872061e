// Whether the tests run under AddressSanitizer (slower, and freed blocks held in quarantine).
#pragma once

namespace v3c::test {

#ifndef V3C_SANITIZED
#error "V3C_SANITIZED is set for test code by v3c_test_code() (cmake/Options.cmake)"
#endif
// Set by the build: the tests' own code may be compiled without the sanitizers that the code it
// tests runs under.
inline constexpr bool kSanitized = V3C_SANITIZED != 0;

}  // namespace v3c::test
