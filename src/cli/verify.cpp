// `baryviz verify`: the same scene rendered by the CPU reference and by OpenGL (headless, EGL),
// compared mode by mode with the measured tolerances of include/baryviz/gl/tolerance.hpp.
//
// Exit status: 0 every mode within tolerance, 1 some mode outside, 2 bad input or no OpenGL
// context (one line).
#include "args.hpp"
#include "commands.hpp"
#include "tolerance_flags.hpp"
#include "gl_backend.hpp"
#include "mesh_input.hpp"
#include "scene_options.hpp"

#include "baryviz/util/error.hpp"

#ifdef BARYVIZ_HAVE_OPENGL
#include "baryviz/gl/headless.hpp"
#include "baryviz/gl/mode_programs.hpp"
#include "baryviz/gl/tolerance.hpp"
#include "baryviz/image/diff_image.hpp"
#include "baryviz/image/png.hpp"
#include "baryviz/pipeline/fixed_point.hpp"
#include "baryviz/vis/mesh_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <vector>
#endif

namespace baryviz::cli {

#ifdef BARYVIZ_HAVE_OPENGL

namespace {

std::string format(const char* pattern, double a = 0, double b = 0) {
    char buffer[128];
    std::snprintf(buffer, sizeof buffer, pattern, a, b);
    return buffer;
}

struct Row {
    std::string mode;
    std::string skipped;  // why, when the mode was not compared
    gl::Tolerance tolerance;
    std::optional<gl::Verdict> verdict;
};

void print_row(std::ostream& out, const Row& row) {
    char line[256];
    if (!row.verdict) {
        std::snprintf(line, sizeof line, "%-19s skipped: %s\n", row.mode.c_str(), row.skipped.c_str());
        out << line;
        return;
    }
    const CompareResult& c = row.verdict->comparison;
    const double max_difference = std::max({c.max_abs_difference[0], c.max_abs_difference[1], c.max_abs_difference[2]});
    const std::string psnr = std::isinf(c.psnr_rgb_db) ? "inf" : format("%.1f", c.psnr_rgb_db);
    std::uint64_t any = 0;  // pixels with any difference at all (the histogram counts them)
    for (std::uint64_t n : c.histogram) any += n;
    std::snprintf(line, sizeof line, "%-19s %7llu %7.3f%% %4g %4g %2d %7llu / %-6llu %6s  %s\n", row.mode.c_str(),
                  static_cast<unsigned long long>(any), 100.0 * static_cast<double>(any) / static_cast<double>(c.pixel_count),
                  max_difference, row.tolerance.threshold, row.tolerance.position_tolerance,
                  static_cast<unsigned long long>(c.unexplained_pixels),
                  static_cast<unsigned long long>(row.verdict->allowed), psnr.c_str(),
                  row.verdict->within() ? "ok" : "OUTSIDE tolerance");
    out << line;
}

// Where a mode outside tolerance differs: the box of the differences and the first few pixels.
void print_where(std::ostream& out, const CompareResult& c) {
    char line[256];
    if (c.difference_box) {
        const PixelBox& b = *c.difference_box;
        std::snprintf(line, sizeof line, "    differences in x %d..%d, rows %d..%d from the top; first:", b.x_min, b.x_max,
                      b.row_min, b.row_max);
        out << line;
    }
    for (std::size_t i = 0; i < c.first_differing_pixels.size() && i < 3; ++i) {
        const DifferingPixel& d = c.first_differing_pixels[i];
        std::snprintf(line, sizeof line, " (%d,%d) reference %g,%g,%g gl %g,%g,%g;", d.x, d.row, d.a[0], d.a[1], d.a[2],
                      d.b[0], d.b[1], d.b[2]);
        out << line;
    }
    out << " (-o DIR writes the diff images)\n";
}

std::vector<const vis::RenderMode*> selected_modes(const ArgParser& p) {
    if (p.has("--all-modes") && p.has("--mode")) throw InputError("give --mode M or --all-modes, not both");
    std::vector<const vis::RenderMode*> modes;
    if (p.has("--all-modes")) {
        for (const vis::RenderMode& m : vis::render_modes()) modes.push_back(&m);
    } else {
        modes.push_back(&vis::render_mode_by_name(p.get("--mode")));
    }
    return modes;
}

// Pixels where the two backends show different triangles (primitive-id), at near-equal depths.
std::uint64_t visibility_differences(gl::HeadlessRenderer& renderer, const vis::Scene& base) {
    vis::Scene s = base;
    s.data.reset();
    s.wireframe = false;
    s.borders = false;
    s.isolines = 0;
    s.colorbar = false;
    const vis::RenderMode& ids = vis::render_mode_by_name("primitive-id");
    return compare_images(vis::render_image(s, ids), renderer.render_image(s, ids)).differing_pixels;
}

}  // namespace

int run_verify(int argc, char** argv) {
    ArgParser p("verify", "MESH|--shape S [--mode M | --all-modes] [--threshold T] [--position-tolerance P]\n"
                "        [--max-diff-pixels N|P%] [--outliers-per-100px R] [-o DIR]",
                "Renders the same scene with the CPU reference and with OpenGL (offscreen, EGL) and compares them mode\n"
                "by mode: pixels differing, the largest channel difference, pixels not explained within the threshold\n"
                "T and position tolerance P against the outliers allowed, PSNR. The defaults of T, P and the outlier\n"
                "allowance are each mode's, measured on Mesa's llvmpipe (README.md, section Measured differences and tolerances); the flags\n"
                "override them for every mode. Prints which OpenGL renderer ran (GL_RENDERER). The reference snaps to\n"
                "the GPU's GL_SUBPIXEL_BITS. Exit status: 0 within tolerance, 1 some mode outside, 2 bad input or no\n"
                "OpenGL context.");
    add_mesh_input_options(p);
    p.option("--mode", "MODE", "the mode to compare (see 'baryviz render --help')", "barycentric");
    p.flag("--all-modes", "compare every mode");
    add_tolerance_flags(p, /*defaults_are_exact=*/false, /*float_flags=*/false);
    p.option("-o", "DIR", "write <mode>-reference.png, <mode>-gl.png, <mode>-diff.png (the diff image of "
                          "'baryviz compare --diff') and <mode>-heatmap.png (its flat error mask) into DIR");
    p.option("--glsl-dir", "DIR", "use the *.glsl files of DIR instead of the embedded ones of the same name");
    add_view_options(p, "256x256");
    add_scene_options(p);
    if (!p.parse(argc, argv)) return 0;

    const std::vector<const vis::RenderMode*> modes = selected_modes(p);
    vis::Scene base;
    apply_view_options(p, kMaxFramebufferSide, base);
    const std::string out_dir = p.has("-o") ? p.get("-o") : "";
    if (!out_dir.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(out_dir, ec);
        if (ec) throw InputError("-o: cannot create directory '" + out_dir + "': " + ec.message());
    }
    gl::SourceOverrides overrides;
    if (p.has("--glsl-dir")) overrides = gl::read_source_overrides(p.get("--glsl-dir"));

    const Mesh mesh = posed_mesh_from_arguments(p);
    const vis::MeshGeometry geometry = vis::build_mesh_geometry(mesh);
    base.mesh = &mesh;
    base.geometry = &geometry;

    // Every mode's scene first, so that bad input is reported before anything is printed.
    std::vector<Row> rows;
    std::vector<vis::Scene> scenes;
    for (const vis::RenderMode* mode : modes) {
        Row row;
        row.mode = std::string(mode->name);
        row.tolerance = gl::default_tolerance(mode->name);
        apply_tolerance_flags(p, /*float_flags=*/false, row.tolerance);
        vis::Scene scene = base;
        try {
            apply_scene_options(p, *mode, geometry, scene);
            if (mode->data == vis::DataUse::none && modes.size() > 1) scene.data.reset();
            vis::validate_scene(scene, *mode);
            if (!gl::has_glsl(*mode)) throw InputError("no GLSL counterpart yet");
        } catch (const InputError& e) {
            if (modes.size() == 1) throw;
            row.skipped = e.what();
        }
        rows.push_back(row);
        scenes.push_back(scene);
    }

    gl::HeadlessRenderer renderer(gl::egl_platform_from_environment(), overrides);
    const gl::GlInfo& info = renderer.info();
    if (info.subpixel_bits >= kMinSubpixelBits && info.subpixel_bits <= kMaxSubpixelBits) {
        base.state.subpixel_bits = info.subpixel_bits;
        for (vis::Scene& s : scenes) s.state.subpixel_bits = info.subpixel_bits;
    }
    std::cout << "renderer: " << info.renderer << " | OpenGL " << info.version << " | " << info.platform << "\n";
    std::cout << "scene: " << mesh.source << " (" << mesh.triangle_count() << " triangles), " << base.width << "x"
              << base.height << ", " << base.state.subpixel_bits << " sub-pixel bits (GL_SUBPIXEL_BITS "
              << info.subpixel_bits << ")\n";
    if (!info.is_llvmpipe()) std::cout << "note: the default tolerances were measured on llvmpipe\n";
    std::cout << "mode                 differ   share   max    T  P  unexplained     PSNR  result\n"
                 "                      (any)           diff         (> T) / allowed  (dB)\n";

    int outside = 0, compared = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        Row& row = rows[i];
        if (!row.skipped.empty()) {
            print_row(std::cout, row);
            continue;
        }
        const vis::RenderMode& mode = *modes[i];
        const ImageRGBA8 reference = vis::render_image(scenes[i], mode);
        const ImageRGBA8 image = renderer.render_image(scenes[i], mode);
        row.verdict = gl::judge(reference, image, row.tolerance);
        ++compared;
        if (!row.verdict->within()) ++outside;
        print_row(std::cout, row);
        if (!row.verdict->within()) print_where(std::cout, row.verdict->comparison);
        if (!out_dir.empty()) {
            const std::string stem = (std::filesystem::path(out_dir) / row.mode).string();
            write_png(stem + "-reference.png", reference);
            write_png(stem + "-gl.png", image);
            DiffImageOptions look;
            look.crop_scale = 4;
            write_png(stem + "-diff.png", diff_image(reference, row.verdict->comparison.map, look));
            write_png(stem + "-heatmap.png", row.verdict->comparison.error_mask());
        }
    }
    const std::uint64_t hidden = visibility_differences(renderer, base);
    if (hidden > 0) {
        std::cout << "visibility: " << hidden
                  << " pixels show a different triangle (depth at near-equal depths, e.g. front and back faces "
                     "meeting at a silhouette)\n";
    }
    if (!out_dir.empty()) std::cout << "images written to " << out_dir << "\n";
    std::cout << "result: " << (compared - outside) << " of " << compared << " modes within tolerance\n";
    std::cout.flush();
    return outside == 0 ? 0 : 1;
}

#else

int run_verify(int, char**) { throw InputError(without_opengl_message("verify")); }

#endif

}  // namespace baryviz::cli
