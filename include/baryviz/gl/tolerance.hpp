#pragma once
// How far an OpenGL image may be from the reference image of the same scene, per mode: the
// defaults of `baryviz verify` and of the gl tests, measured on Mesa's llvmpipe against the CPU
// reference over every built-in shape, 128² to 512², and the overlay and data variants
// (the numbers and their reasons: README.md, "Measured differences and tolerances").
//
// The verdict itself (threshold T, position tolerance P, an outlier budget that grows with the
// image's side) is baryviz::judge (image/verdict.hpp), the same for CPU and GPU comparisons.
#include "baryviz/image/verdict.hpp"

#include <cstdint>
#include <string_view>

namespace baryviz::gl {

// The image library's tolerance model, under the names the backend has always used.
using baryviz::allowed_outliers;
using baryviz::judge;
using baryviz::Tolerance;
using baryviz::Verdict;

// The measured default of a mode (vis::RenderMode::name); a strict one (T 0, P 0, no outliers)
// for a name it does not know.
Tolerance default_tolerance(std::string_view mode);

}  // namespace baryviz::gl
