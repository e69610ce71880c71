#pragma once
// check_golden (golden.hpp) as a GoogleTest assertion. Include <gtest/gtest.h> first: this
// header includes nothing of GoogleTest, so it works with whichever version your project uses.
//
//   BARYVIZ_EXPECT_GOLDEN("lit-sphere", image, options);   // fails the test, goes on
//   BARYVIZ_ASSERT_GOLDEN("lit-sphere", image, options) << "more context, if you like";  // and returns
//
// A failure is reported with GoldenResult::message() (a predicate-formatter assertion, so the log
// shows that paragraph and nothing else). A golden created or updated in update mode is printed
// to stdout, so the log names every file that changed: GoogleTest prints nothing for an
// assertion that passes.
//
// ::testing is GoogleTest's namespace and baryviz::testing ours: the macros name both in full,
// but a file that says `using namespace baryviz;` and then `testing::Test` is ambiguous.
#include "baryviz/testing/golden.hpp"

#include <iostream>

#if !defined(EXPECT_PRED_FORMAT3) || !defined(ASSERT_PRED_FORMAT3)
#error "include <gtest/gtest.h> before <baryviz/testing/gtest.hpp>"
#endif

namespace baryviz::testing {

// The predicate-formatter behind the macros (the three expression texts are not used: the
// message names the golden).
inline ::testing::AssertionResult golden_assertion(const char*, const char*, const char*, std::string_view name,
                                                   const ImageRGBA8& image, const GoldenOptions& options) {
    const GoldenResult result = check_golden(name, image, options);
    if (!result.passed) return ::testing::AssertionFailure() << result.message();
    if (result.status != GoldenStatus::matched) std::cout << "[ GOLDEN   ] " << result.message() << std::endl;
    return ::testing::AssertionSuccess();
}

}  // namespace baryviz::testing

#define BARYVIZ_EXPECT_GOLDEN(name, image, options) \
    EXPECT_PRED_FORMAT3(::baryviz::testing::golden_assertion, name, image, options)
#define BARYVIZ_ASSERT_GOLDEN(name, image, options) \
    ASSERT_PRED_FORMAT3(::baryviz::testing::golden_assertion, name, image, options)
