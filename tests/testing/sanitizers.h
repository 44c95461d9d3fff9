// Whether this build runs under AddressSanitizer (the debug preset). ASan
// reserves terabytes of shadow address space, so a test that limits the
// address space (RLIMIT_AS, `ulimit -v`) to make the system refuse threads
// cannot run under it; such a test skips there and runs in the Release suite.
#pragma once

namespace quadtune::testing {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif

}  // namespace quadtune::testing
