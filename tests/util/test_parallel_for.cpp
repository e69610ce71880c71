// parallel_for and parallel_for_dynamic: every index once, and an exception thrown by a body
// reaches the caller -- the lowest index's, for any thread count -- instead of ending the program.
#include "baryviz/util/parallel_for.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

using namespace baryviz;

namespace {

// Runs a loop of `count` bodies, those at the indices in `throwing` throwing their index; returns
// the message that reached the caller ("" when none) and which indices ran.
template <bool Dynamic>
std::string run_loop(int threads, long long count, const std::vector<long long>& throwing, std::vector<int>& ran) {
    ran.assign(static_cast<std::size_t>(count), 0);
    const auto body = [&](long long i) {
        ran[static_cast<std::size_t>(i)] += 1;
        for (const long long t : throwing) {
            if (i == t) throw std::runtime_error("body " + std::to_string(i));
        }
    };
    try {
        if constexpr (Dynamic) {
            parallel_for_dynamic(threads, count, 3, body);
        } else {
            parallel_for(threads, count, body);
        }
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

template <bool Dynamic>
void check_loops() {
    for (const int threads : {1, 2, 4}) {
        CAPTURE(threads);
        std::vector<int> ran;
        CHECK(run_loop<Dynamic>(threads, 1000, {}, ran).empty());
        CHECK(std::count(ran.begin(), ran.end(), 1) == 1000);  // every index exactly once
        // Throwing at 900 (late in the second thread's half), 130 and 131: 130's reaches the caller.
        CHECK(run_loop<Dynamic>(threads, 1000, {900, 131, 130}, ran) == "body 130");
        for (long long i = 0; i <= 130; ++i) CHECK(ran[static_cast<std::size_t>(i)] == 1);  // all below it ran
        for (const int r : ran) CHECK(r <= 1);  // none twice
        CHECK(run_loop<Dynamic>(threads, 1000, {999}, ran) == "body 999");
        CHECK(run_loop<Dynamic>(threads, 1000, {0}, ran) == "body 0");
    }
}

}  // namespace

TEST_CASE("parallel_for runs every index once and rethrows the lowest index's exception, for any thread count") {
    check_loops<false>();
}

TEST_CASE("parallel_for_dynamic runs every index once and rethrows the lowest index's exception, for any thread count") {
    check_loops<true>();
}
