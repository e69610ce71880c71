#pragma once
// What every test here checks: the checkerboard example's scene (../checkerboard), small.
#include "../checkerboard/scene.hpp"

namespace golden_test {

inline baryviz::ImageRGBA8 render() {
    return checkerboard::render_reference(checkerboard::make_scene(64, 64));
}

}  // namespace golden_test
