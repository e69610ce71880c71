// (a) The user's own shader (checkerboard.hpp) rendered by the CPU reference into a PNG.
// Prints the SHA-256 of the pixels: the same on every machine, compiler and optimisation level.
//
//   render_cpu [OUT.png]
#include "scene.hpp"

#include <baryviz/image/hash.hpp>
#include <baryviz/image/png.hpp>

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
    try {
        const char* out = argc > 1 ? argv[1] : "checkerboard.png";
        const baryviz::ImageRGBA8 image = checkerboard::render_reference(checkerboard::make_scene());
        baryviz::write_png(out, image);
        std::cout << "wrote " << out << "\nsha256 " << baryviz::sha256_hex(image) << "\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "render_cpu: " << e.what() << "\n";
        return 2;
    }
}
