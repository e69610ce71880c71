#pragma once
// check_golden (golden.hpp) as one line of a Catch2 test (v2 or v3, with or without
// CATCH_CONFIG_PREFIX_ALL). Include Catch2 first (<catch2/catch_test_macros.hpp> for v3,
// <catch2/catch.hpp> for v2): this header includes nothing of Catch2.
//
//   BARYVIZ_CHECK_GOLDEN("lit-sphere", image, options);    // fails the test case, goes on
//   BARYVIZ_REQUIRE_GOLDEN("lit-sphere", image, options);  // fails the test case, stops it
//
// A failure is reported with GoldenResult::message(); a golden created or updated in update mode
// is reported as a WARN, so the log names every file that changed.
#include "baryviz/testing/golden.hpp"

#if defined(CATCH_FAIL_CHECK) && defined(CATCH_FAIL) && defined(CATCH_WARN)
#define BARYVIZ_CATCH2_FAIL_CHECK_ CATCH_FAIL_CHECK
#define BARYVIZ_CATCH2_FAIL_ CATCH_FAIL
#define BARYVIZ_CATCH2_WARN_ CATCH_WARN
#elif defined(FAIL_CHECK) && defined(FAIL) && defined(WARN)
#define BARYVIZ_CATCH2_FAIL_CHECK_ FAIL_CHECK
#define BARYVIZ_CATCH2_FAIL_ FAIL
#define BARYVIZ_CATCH2_WARN_ WARN
#else
#error "include Catch2 (<catch2/catch_test_macros.hpp> or <catch2/catch.hpp>) before <baryviz/testing/catch2.hpp>"
#endif

#define BARYVIZ_CHECK_GOLDEN(name, image, options) BARYVIZ_GOLDEN_REPORT_(BARYVIZ_CATCH2_FAIL_CHECK_, BARYVIZ_CATCH2_WARN_, name, image, options)
#define BARYVIZ_REQUIRE_GOLDEN(name, image, options) BARYVIZ_GOLDEN_REPORT_(BARYVIZ_CATCH2_FAIL_, BARYVIZ_CATCH2_WARN_, name, image, options)
