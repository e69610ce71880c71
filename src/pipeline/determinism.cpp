// The library's side of check_fp_contraction() (determinism.hpp).
#include "baryviz/pipeline/determinism.hpp"

namespace baryviz::detail {

float unfused_multiply_add(float a, float b, float c) {
    // This file is compiled with -ffp-contract=off (baryviz::determinism), so this is a
    // rounded product followed by a rounded sum.
    return a * b + c;
}

}  // namespace baryviz::detail
