#pragma once
// Which golden names check_golden accepts (the rule is stated in golden.hpp).
#include <string>
#include <string_view>

namespace baryviz::testing::detail {

inline constexpr std::size_t kMaxGoldenNameLength = 200;

// Empty when `name` is acceptable; otherwise why not, in a few words ("contains '/'").
std::string golden_name_problem(std::string_view name);

}  // namespace baryviz::testing::detail
