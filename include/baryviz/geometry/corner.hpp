#pragma once
// Which corner of a triangle a vertex is (used when gathering per-corner values at vertices).
#include "baryviz/mesh/mesh.hpp"

namespace baryviz {

// 0, 1 or 2; the triangle must contain v.
inline int corner_of(const Triangle& t, std::uint32_t v) { return t[0] == v ? 0 : (t[1] == v ? 1 : 2); }

}  // namespace baryviz
