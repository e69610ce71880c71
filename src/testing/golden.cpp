// check_golden: the decision of golden.hpp (compare, fail with the evidence, or update).
#include "baryviz/testing/golden.hpp"

#include "golden_files.hpp"
#include "golden_name.hpp"

#include "baryviz/image/compare.hpp"
#include "baryviz/image/png.hpp"
#include "baryviz/util/error.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace baryviz::testing {
namespace fs = std::filesystem;

bool update_requested() {
    const char* value = std::getenv(kUpdateGoldenVariable);
    return value != nullptr && std::string_view(value) == "1";
}

namespace {

// The same directory, whether the paths exist yet or not ("dir", "dir/", "x/../dir", a link).
bool same_directory(const std::string& a, const std::string& b) {
    auto normal = [](const std::string& path, std::error_code& ec) {
        fs::path p = fs::weakly_canonical(path, ec);
        return p.has_filename() ? p : p.parent_path();  // "dir/" names "dir"
    };
    std::error_code ec_a, ec_b;
    const fs::path ca = normal(a, ec_a), cb = normal(b, ec_b);
    return !ec_a && !ec_b && ca == cb;
}

// Why the call cannot be carried out at all; empty when it can.
std::string rejected(std::string_view name, const std::string& golden_dir, bool explicit_path, const ImageRGBA8& image,
                     const GoldenOptions& options) {
    if (const std::string problem = detail::golden_name_problem(name); !problem.empty()) return "the name " + problem;
    if (golden_dir.empty()) return "GoldenOptions::golden_dir is empty";
    if (options.output_dir.empty()) return "GoldenOptions::output_dir is empty";
    if (same_directory(golden_dir, options.output_dir)) {
        return std::string("GoldenOptions::output_dir is ") + (explicit_path ? "the golden's directory" : "golden_dir") +
               " ('" + golden_dir + "'): the images of a failure would be mixed with the goldens";
    }
    if (const std::string problem = tolerance_problem(options.tolerance, ChannelFormat::unorm8); !problem.empty()) {
        return "the tolerance's " + problem;
    }
    const long long w = image.width, h = image.height;
    if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide || w * h > kMaxImagePixels) {
        return "the image's size " + std::to_string(w) + "x" + std::to_string(h) + " is empty or too large";
    }
    if (image.pixels.size() != static_cast<std::size_t>(w * h * 4)) {
        return "the image's pixel buffer does not hold width*height*4 bytes";
    }
    return {};
}

// A golden committed with Git LFS but checked out without it is a small text file; say so,
// since "not a PNG file" alone sends people looking in the wrong place.
std::string lfs_hint(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string start(24, '\0');
    in.read(start.data(), static_cast<std::streamsize>(start.size()));
    if (start.rfind("version https://git-lfs", 0) == 0) {
        return " (it is a Git LFS pointer: fetch the real file with 'git lfs pull')";
    }
    return {};
}

}  // namespace

namespace {

// check_golden with the golden at `golden_path` (empty: <golden_dir>/<name>.png) in `golden_dir`.
GoldenResult check(std::string_view name, const std::string& golden_path, const std::string& golden_dir,
                   const ImageRGBA8& image, const GoldenOptions& options) {
    GoldenResult r;
    r.name = std::string(name);
    r.update = options.update;
    r.tolerance = options.tolerance;
    r.width = image.width;
    r.height = image.height;
    if (std::string problem = rejected(name, golden_dir, !golden_path.empty(), image, options); !problem.empty()) {
        r.problem = std::move(problem);
        return r;  // nothing is read, written or removed: the paths may not even be sane
    }
    r.golden_path = golden_path.empty() ? (fs::path(golden_dir) / (r.name + ".png")).string() : golden_path;

    // Update mode: the image becomes the golden, and the check passes.
    auto accept = [&](GoldenStatus status) {
        if (detail::write_golden(r, golden_dir, image)) {
            r.passed = true;
            r.status = status;
        }
        detail::remove_stale_failure_images(r, options.output_dir);
    };
    // A failure: leave the evidence.
    auto fail = [&](GoldenStatus status, const ImageRGBA8* expected, const ImageRGBA8* diff) {
        r.status = status;
        r.problem = detail::write_failure_images(r, options.output_dir, image, expected, diff);
    };

    std::error_code ec;
    if (!fs::exists(r.golden_path, ec) && !ec) {
        if (options.update) accept(GoldenStatus::created);
        else fail(GoldenStatus::missing, nullptr, nullptr);
        return r;
    }
    ImageRGBA8 golden;
    try {
        golden = read_png(r.golden_path);
    } catch (const InputError& e) {
        // Not replaced even in update mode: a file that is not a PNG may be something else's.
        const std::string unreadable = e.what() + lfs_hint(r.golden_path) + "; remove it to create it anew in update mode";
        fail(GoldenStatus::error, nullptr, nullptr);
        r.problem = r.problem.empty() ? unreadable : unreadable + "; and the image could not be written: " + r.problem;
        return r;
    }
    r.golden_width = golden.width;
    r.golden_height = golden.height;
    if (golden.width != image.width || golden.height != image.height) {
        if (options.update) accept(GoldenStatus::updated);
        else fail(GoldenStatus::size_differs, &golden, nullptr);
        return r;
    }
    r.verdict = judge(golden, image, options.tolerance);
    if (r.verdict->within()) {
        r.passed = true;
        r.status = GoldenStatus::matched;
        detail::remove_stale_failure_images(r, options.output_dir);
    } else if (options.update) {
        accept(GoldenStatus::updated);
    } else {
        fail(GoldenStatus::differs, &golden, &r.verdict->comparison.error_mask);
    }
    return r;
}

}  // namespace

GoldenResult check_golden(std::string_view name, const ImageRGBA8& image, const GoldenOptions& options) {
    return check(name, {}, options.golden_dir, image, options);
}

GoldenResult check_golden_file(std::string_view name, const std::string& golden_path, const ImageRGBA8& image,
                               const GoldenOptions& options) {
    if (golden_path.empty()) {
        GoldenResult r;
        r.name = std::string(name);
        r.update = options.update;
        r.tolerance = options.tolerance;
        r.width = image.width;
        r.height = image.height;
        r.problem = "the golden's path is empty";
        return r;
    }
    const fs::path parent = fs::path(golden_path).parent_path();
    return check(name, golden_path, parent.empty() ? std::string(".") : parent.string(), image, options);
}

}  // namespace baryviz::testing
