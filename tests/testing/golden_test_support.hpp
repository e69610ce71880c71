#pragma once
// Helpers for the golden-check tests: scratch directories under the build tree, and images.
#include "baryviz/image/image.hpp"
#include "baryviz/testing/golden.hpp"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

namespace baryviz::test {

// A fresh directory under the build tree (BARYVIZ_TESTING_SCRATCH_DIR), removed with everything
// in it; golden() and output() are two directories below it, not created.
class ScratchDir {
public:
    ScratchDir() {
        static std::atomic<int> counter{0};
        path_ = std::filesystem::path(BARYVIZ_TESTING_SCRATCH_DIR) /
                ("golden-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;

    std::string golden() const { return (path_ / "golden").string(); }
    std::string output() const { return (path_ / "out").string(); }
    std::string golden_file(const std::string& name) const { return golden() + "/" + name; }
    std::string output_file(const std::string& name) const { return output() + "/" + name; }

    testing::GoldenOptions options() const {
        testing::GoldenOptions o;
        o.golden_dir = golden();
        o.output_dir = output();
        o.update = false;  // whatever the environment of the test run says
        return o;
    }

    // Names of the files in a directory, sorted; empty when it does not exist.
    static std::vector<std::string> entries(const std::string& dir) {
        std::vector<std::string> names;
        std::error_code ec;
        for (const auto& e : std::filesystem::directory_iterator(dir, ec)) names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }

private:
    std::filesystem::path path_;
};

// A smooth image with every pixel different: R = 8x, G = 10 row, B = 128, A = 255.
inline ImageRGBA8 gradient(int width = 32, int height = 24) {
    ImageRGBA8 image(width, height);
    for (int row = 0; row < height; ++row) {
        for (int x = 0; x < width; ++x) {
            std::uint8_t* p = image.at(x, row);
            p[0] = static_cast<std::uint8_t>(8 * x);
            p[1] = static_cast<std::uint8_t>(10 * row);
            p[2] = 128;
            p[3] = 255;
        }
    }
    return image;
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace baryviz::test
