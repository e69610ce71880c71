// `baryviz render`: one mesh or shape, one mode, one image (PNG or PFM, and optionally the depth
// buffer), with the reference pipeline.
#include "args.hpp"
#include "commands.hpp"
#include "gl_backend.hpp"
#include "mesh_input.hpp"
#include "render_command.hpp"
#include "scene_options.hpp"

#include "baryviz/image/convert.hpp"
#include "baryviz/image/pfm.hpp"
#include "baryviz/image/png.hpp"
#include "baryviz/pipeline/fixed_point.hpp"
#include "baryviz/mesh/topology.hpp"
#include "baryviz/util/atomic_file.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/vis/frame_timer.hpp"
#include "baryviz/vis/scene.hpp"
#include "baryviz/vis/view_pose.hpp"

#include <cctype>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <unistd.h>

namespace baryviz::cli {

namespace {

std::string mode_list() {
    std::string s;
    for (const auto& m : vis::render_modes()) s += "\n        " + std::string(m.name) + ": " + std::string(m.summary) + " [" + std::string(m.citation) + "]";
    return s;
}

glm::vec4 parse_color(const std::string& flag, const std::string& text) {
    std::vector<float> c;
    std::stringstream in(text);
    std::string part;
    while (std::getline(in, part, ',')) c.push_back(static_cast<float>(parse_number(flag, part)));
    if (c.size() != 3 && c.size() != 4) throw InputError(flag + ": expected R,G,B or R,G,B,A in [0,1], got '" + text + "'");
    for (float v : c) {
        if (v < 0.0f || v > 1.0f) throw InputError(flag + ": components must be in [0,1], got '" + text + "'");
    }
    return glm::vec4(c[0], c[1], c[2], c.size() == 4 ? c[3] : 1.0f);
}

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

// Refuses, before anything is rendered, an output path that cannot be written (a directory, a
// FIFO or device, a file in a folder that does not exist or is not writable) or that is one of
// the command's inputs (the mesh, a data file).
void check_output_path(const ArgParser& p, const std::string& flag, const std::string& path) {
    check_output_file(flag, path);
    std::vector<NamedInput> inputs = mesh_input_files(p);
    for (NamedInput& input : scene_input_files(p)) inputs.push_back(std::move(input));
    refuse_output_onto_inputs(flag, path, inputs);
}

// What `render` writes: -o in --format from a --target, and optionally --depth-out.
struct RenderOutputs {
    std::string color_path;
    bool pfm = false;                             // --format pfm
    ColorFormat target = ColorFormat::rgba8;      // --target
    std::optional<std::string> depth_path;        // --depth-out
    bool depth_pfm = false;                       // .pfm (else .png)
    // The reference's own route: render_image, 8-bit PNG (or PFM of those bytes), no depth.
    bool through_render_image() const { return target == ColorFormat::rgba8 && !depth_path; }
};

RenderOutputs render_outputs(const ArgParser& p) {
    RenderOutputs o;
    o.color_path = p.get("-o");
    const RenderColorOutput color = render_color_output(p);
    o.pfm = color.pfm;
    o.target = color.target;
    check_output_path(p, "-o", o.color_path);
    if (p.has("--depth-out")) {
        o.depth_path = p.get("--depth-out");
        const std::string ext = lower_extension(*o.depth_path);
        if (ext != ".pfm" && ext != ".png") {
            throw InputError("--depth-out: expected a .pfm or .png file name, got '" + *o.depth_path + "'");
        }
        o.depth_pfm = ext == ".pfm";
        check_output_path(p, "--depth-out", *o.depth_path);
        std::error_code ignored;
        if (*o.depth_path == o.color_path || std::filesystem::equivalent(*o.depth_path, o.color_path, ignored)) {
            throw InputError("--depth-out: '" + *o.depth_path + "' is also the -o file");
        }
    }
    if (!o.through_render_image() && p.get("--backend") != "cpu") {
        throw InputError("--target other than rgba8 and --depth-out need --backend cpu (the OpenGL backend reads back 8 bits)");
    }
    return o;
}

std::vector<std::uint8_t> encode_float_color(const ImageRGBA32F& image, bool pfm, const std::string& path,
                                             std::string& what) {
    const AnyImage file = render_file_image(image, pfm);
    if (const auto* floats = std::get_if<ImageRGBA32F>(&file)) {
        const PfmChannels channels = pfm_channels_for(*floats);
        what = std::string("PFM ") + pfm_magic(channels) + ", 32-bit float";
        return encode_pfm(*floats, channels, path);
    }
    what = "16-bit PNG";
    return encode_png16(std::get<ImageRGBA16>(file), path);
}

void write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace

RenderColorOutput render_color_output(const ArgParser& p) {
    RenderColorOutput o;
    if (p.has("--format")) {
        const std::string format = p.get("--format");
        if (format != "png" && format != "pfm") throw InputError("--format: expected png or pfm, got '" + format + "'");
        o.pfm = format == "pfm";
    } else {
        o.pfm = lower_extension(p.get("-o")) == ".pfm";
    }
    if (p.has("--target")) {
        const std::string target = p.get("--target");
        // The float and unorm formats (color_target.hpp); the modes write colours, so an integer
        // target, which takes uvec4 outputs, is not among them.
        static constexpr ColorFormat kTargets[] = {ColorFormat::rgba8, ColorFormat::rgba32f, ColorFormat::rgba16f,
                                                   ColorFormat::rg32f, ColorFormat::r32f,    ColorFormat::rg8,
                                                   ColorFormat::r8};
        const ColorFormat* found = nullptr;
        for (const ColorFormat& f : kTargets) {
            if (target == color_format_name(f)) found = &f;
        }
        if (!found) {
            throw InputError("--target: expected rgba8, rgba32f, rgba16f, rg32f, r32f, rg8 or r8, got '" + target + "'" +
                             (target == "r32ui" || target == "rgba32ui" ? " (integer targets take uvec4 outputs; the modes write colours)" : ""));
        }
        o.target = *found;
    } else {
        o.target = o.pfm ? ColorFormat::rgba32f : ColorFormat::rgba8;
    }
    return o;
}

AnyImage render_file_image(AnyImage rendered, bool pfm) {
    if (auto* bytes = std::get_if<ImageRGBA8>(&rendered)) {
        if (!pfm) return rendered;
        return to_rgba32f(*bytes);
    }
    if (auto* floats = std::get_if<ImageRGBA32F>(&rendered)) {
        if (pfm) return rendered;
        return to_rgba16(*floats);
    }
    return rendered;  // already 16-bit
}

AnyImage render_color_image(const ArgParser& p, const vis::Scene& scene, const vis::RenderMode& mode) {
    const RenderColorOutput o = render_color_output(p);
    if (o.target == ColorFormat::rgba8) return render_file_image(vis::render_image(scene, mode), o.pfm);
    if (scene.colorbar) throw InputError("--colorbar needs --target rgba8 (the colour bar is drawn at 8 bits)");
    vis::validate_scene(scene, mode);
    const Framebuffer fb = vis::render(scene, mode, o.target);
    return render_file_image(fb.read_rgba32f(scene.state.threads), o.pfm);
}

bool orient_outward(Mesh& mesh, int threads) {
    validate_mesh(mesh);
    const MeshTopology topology = build_topology(mesh, threads);
    if (!topology.is_closed() || topology.inconsistent_edge_count != 0 || !(signed_volume(mesh) < 0.0)) return false;
    flip_orientation(mesh);
    return true;
}

void add_render_options(ArgParser& p) {
    add_mesh_input_options(p);
    p.option("--mode", "MODE", "what to draw:" + mode_list(), "barycentric");
    p.option("-o", "OUT.png", "output image (written to a temporary file, then renamed)");
    p.option("--format", "png|pfm", "file format of -o; default: pfm for a name ending in .pfm, else png");
    p.option("--target", "rgba8|rgba32f|rgba16f|rg32f|r32f|rg8|r8",
             "colour target: rgba8 (8 bits a channel, the reference's PNGs) or rgba32f (the fragment shaders' floats, "
             "unclamped; written as a PFM -- PF when every alpha is 1, else PF4 -- or, with --format png, as a 16-bit "
             "PNG of the values clamped to [0,1]); rgba16f (halves, rounded to nearest even), rg32f, r32f, rg8 and r8 are "
             "read back as rgba32f is, missing channels as GL gives them (0, 0, 1 alpha); default rgba32f with --format "
             "pfm, else rgba8");
    p.option("--depth-out", "FILE.pfm|FILE.png",
             "also write the depth buffer (window depth in [0,1], 1 where nothing was drawn): .pfm as a grey PFM (Pf, "
             "the exact floats), .png as a 16-bit grey PNG (depth x 65535, rounded); with --samples, sample 0's (as GL "
             "resolves depth); needs --backend cpu");
    p.option("--size", "WxH", "image size in pixels", "512x512");
    p.option("--camera", "auto|window",
             "auto: fit the bounding sphere in a 45° perspective view down −Z; window: vertex x, y are window "
             "pixels (origin bottom-left), z is depth in [0,1]",
             "auto");
    p.option("--view", "front|tilted",
             "front: the mesh as it is; tilted: turned about x by atan(3/4) and about y by atan(5/12) first, so "
             "shapes around the z axis or over the xy plane are seen at an angle",
             "front");
    p.flag("--outward", "reverse every face of a closed mesh whose signed volume is negative (faces wound clockwise "
                        "seen from outside, as the horse's), so normals point outwards");
    p.option("--threads", "N", "worker threads, 0 = all cores (the image does not depend on it)", "0");
    p.option("--tile-size", "N",
             "screen tile size in pixels, even, " + std::to_string(kMinTileSize) + ".." + std::to_string(kMaxTileSize) +
                 " (the image does not depend on it)",
             "64");
    p.flag("--scalar-shading", "shade one fragment at a time even where a mode's shader is lane-parallel (four "
                               "fragments per SIMD operation, the default): the same pixels, slower; for checking that");
    p.flag("--baseline-isa", "rasterize with the baseline build of the raster stage even on an x86-64 CPU with AVX2 (whose "
                             "AVX2 build runs by default): the same pixels, slower; for checking that");
    p.option("--subpixel-bits", "N", "sub-pixel precision of vertex snapping, 1..12 (match your GPU's GL_SUBPIXEL_BITS)", "8");
    p.option("--samples", "N",
             "samples per pixel: 1 (single-sample, as the reference images), or 2, 4, 8, 16 at the standard sample "
             "positions, resolved by a box filter (anti-aliased silhouettes)",
             "1");
    p.option("--depth-test", "on|off", "depth test (less) and depth write", "on");
    p.option("--cull", "none|back|front", "face culling; front faces are counter-clockwise", "none");
    p.option("--background", "R,G,B[,A]", "clear colour, components in [0,1]", "0,0,0,1");
    p.option("--backend", "cpu|gl", kBackendHelp, "cpu");
    p.option("--repeat", "N", "then render the same frame N more times after one warm-up frame and print the median and "
                              "minimum frame time (scene to pixels in memory, timed as bench/ times it)", "0");
    add_scene_options(p);
}

ArgParser parse_render_command(std::vector<std::string> words) {
    ArgParser p("render", "", "");
    add_render_options(p);
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    p.parse(static_cast<int>(argv.size()), argv.data());
    return p;
}

Mesh render_mesh(const ArgParser& p, int threads) {
    Mesh mesh = vis::posed_mesh(mesh_from_arguments(p, threads), vis::parse_view_pose(p.get("--view")));
    if (p.has("--outward")) orient_outward(mesh, threads);
    return mesh;
}

vis::Scene render_scene(const ArgParser& p, const vis::RenderMode& mode, const Mesh& mesh,
                        const vis::MeshGeometry& geometry) {
    const auto [width, height] = parse_size("--size", p.get("--size"), kMaxFramebufferSide);
    vis::Scene scene;
    scene.width = width;
    scene.height = height;
    const std::string camera = p.get("--camera");
    if (camera == "auto") {
        scene.camera_mode = vis::CameraMode::automatic;
    } else if (camera == "window") {
        scene.camera_mode = vis::CameraMode::window;
    } else {
        throw InputError("--camera: expected auto or window, got '" + camera + "'");
    }
    scene.state.threads = static_cast<int>(p.get_int("--threads", 0, 1024));
    scene.state.tile_size = static_cast<int>(p.get_int("--tile-size", kMinTileSize, kMaxTileSize));
    scene.state.subpixel_bits = static_cast<int>(p.get_int("--subpixel-bits", kMinSubpixelBits, kMaxSubpixelBits));
    scene.state.lane_shading = !p.has("--scalar-shading");
    scene.state.instruction_set_dispatch = !p.has("--baseline-isa");
    scene.samples = static_cast<int>(p.get_int("--samples", 1, kMaxSamples));
    const std::string depth = p.get("--depth-test");
    if (depth != "on" && depth != "off") throw InputError("--depth-test: expected on or off, got '" + depth + "'");
    scene.state.depth_test = depth == "on" ? DepthTest::less : DepthTest::off;
    const std::string cull = p.get("--cull");
    if (cull == "none") {
        scene.state.cull = CullMode::none;
    } else if (cull == "back") {
        scene.state.cull = CullMode::back;
    } else if (cull == "front") {
        scene.state.cull = CullMode::front;
    } else {
        throw InputError("--cull: expected none, back or front, got '" + cull + "'");
    }
    scene.background = parse_color("--background", p.get("--background"));
    scene.mesh = &mesh;
    scene.geometry = &geometry;
    apply_scene_options(p, mode, geometry, scene);
    if (scene.colorbar && !scene.data) throw InputError("--colorbar needs data (mode " + std::string(mode.name) + " shows none)");
    return scene;
}

// --repeat is a quick look at a frame's time, not a benchmark (bench/run is): at most kMaxRepeat
// frames, and at most kMaxRepeatWork pixels plus triangles drawn over all of them (a 4K frame of
// a small mesh: ~500 frames), so a short command line cannot ask for hours of work.
constexpr long long kMaxRepeat = 1000;
constexpr long long kMaxRepeatWork = 1LL << 32;

void check_repeat_work(int repeat, const vis::Scene& scene, const Mesh& mesh) {
    const long long per_frame = static_cast<long long>(scene.width) * scene.height + static_cast<long long>(mesh.triangle_count());
    if (repeat > 0 && per_frame > kMaxRepeatWork / repeat) {
        throw InputError("render: --repeat " + std::to_string(repeat) + " frames of " + std::to_string(scene.width) + "x" +
                         std::to_string(scene.height) + " pixels and " + std::to_string(mesh.triangle_count()) +
                         " triangles is more than the limit of " + std::to_string(kMaxRepeatWork) +
                         " pixels + triangles in all (measure longer runs with bench/run)");
    }
}

int run_render(int argc, char** argv) {
    ArgParser p("render", "MESH|--shape S [options] -o OUT.png|OUT.pfm [--depth-out DEPTH.pfm|DEPTH.png]",
                "Rasterizes a mesh with the bit-reproducible CPU reference pipeline and writes a PNG or a PFM.");
    add_render_options(p);
    if (!p.parse(argc, argv)) return 0;

    const std::string out = p.get("-o");
    const vis::RenderMode& mode = vis::render_mode_by_name(p.get("--mode"));
    const int threads = static_cast<int>(p.get_int("--threads", 0, 1024));
    const int repeat = static_cast<int>(p.get_int("--repeat", 0, kMaxRepeat));  // checked before anything is written
    const RenderOutputs outputs = render_outputs(p);                          // so are the output paths
    const Mesh mesh = render_mesh(p, threads);
    const vis::MeshGeometry geometry = vis::build_mesh_geometry(mesh, threads);
    const vis::Scene scene = render_scene(p, mode, mesh, geometry);
    check_repeat_work(repeat, scene, mesh);
    if (scene.colorbar && outputs.target != ColorFormat::rgba8) {
        throw InputError("--colorbar needs --target rgba8 (the colour bar is drawn at 8 bits)");
    }
    // Every file is encoded before the first is written, so a failure leaves none.
    int width = 0, height = 0;
    std::string what;  // the file's kind, for the "wrote" line; empty for the plain 8-bit PNG
    std::vector<std::uint8_t> color_bytes, depth_bytes;
    std::string depth_what;
    if (outputs.through_render_image()) {
        const ImageRGBA8 image = render_image_with_backend(p.get("--backend"), scene, mode);
        width = image.width;
        height = image.height;
        if (!outputs.pfm) {
            write_png(out, image);
        } else {
            color_bytes = encode_float_color(to_rgba32f(image), true, out, what);
        }
    } else {
        vis::validate_scene(scene, mode);
        Framebuffer fb = vis::render(scene, mode, outputs.target);
        if (outputs.depth_path) {
            const ImageRGBA32F depth = fb.read_depth(scene.state.threads);
            if (outputs.depth_pfm) {
                depth_bytes = encode_pfm(depth, PfmChannels::grey, *outputs.depth_path);
                depth_what = "PFM Pf, 32-bit float";
            } else {
                depth_bytes = encode_png16(to_rgba16(depth), *outputs.depth_path, Png16Channels::grey);
                depth_what = "16-bit grey PNG";
            }
        }
        if (outputs.target != ColorFormat::rgba8) {
            const ImageRGBA32F image = fb.read_rgba32f(scene.state.threads);
            width = image.width;
            height = image.height;
            color_bytes = encode_float_color(image, outputs.pfm, out, what);
        } else {
            const ImageRGBA8 image = vis::append_scene_colorbar(scene, std::move(fb).take_rgba8(scene.state.threads));
            width = image.width;
            height = image.height;
            if (outputs.pfm) {
                color_bytes = encode_float_color(to_rgba32f(image), true, out, what);
            } else {
                color_bytes = encode_png(image, out);
            }
        }
    }
    if (!color_bytes.empty()) write_bytes(out, color_bytes);
    if (outputs.depth_path) write_bytes(*outputs.depth_path, depth_bytes);
    std::cout << "wrote " << out << " (" << width << "x" << height << ", mode " << mode.name;
    if (scene.data) std::cout << ", " << vis::to_string(scene.data->element) << " data " << scene.data->name;
    std::cout << ", " << mesh.triangle_count() << " triangles" << (what.empty() ? "" : "; " + what) << ")\n";
    if (outputs.depth_path) {
        std::cout << "wrote depth " << *outputs.depth_path << " (" << scene.width << "x" << scene.height << "; "
                  << depth_what << ")\n";
    }
    if (repeat > 0) {
        vis::FrameFunction frame = [&] { return vis::render_image(scene, mode); };
#ifdef BARYVIZ_HAVE_OPENGL
        std::optional<gl::HeadlessRenderer> gl_renderer;  // one context for every frame, made in the warm-up frame
        if (p.get("--backend") == "gl") frame = [&] { return (gl_renderer ? *gl_renderer : gl_renderer.emplace()).render_image(scene, mode); };
#endif
        std::cout << vis::format_frame_times(vis::time_frames(frame, repeat, 1)) << "\n";
    }
    return 0;
}

}  // namespace baryviz::cli
