// SPDX-License-Identifier: MIT
#pragma once
// kSanitized: true in a build with AddressSanitizer (scripts/test.sh's second pass). The tests
// that fly whole missions fly a shorter version there (fewer yos, the first minute of each
// scenario): the Release pass flies them whole; the sanitizer pass still flies every phase of them
// (dive, inflection, climb, surfacing) and every shipped scenario's start.

namespace aug::test {
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif
}  // namespace aug::test
