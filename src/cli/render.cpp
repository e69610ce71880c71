// `baryviz render`: one mesh or shape, one mode, one PNG, with the reference pipeline.
#include "args.hpp"
#include "commands.hpp"
#include "gl_backend.hpp"
#include "mesh_input.hpp"
#include "render_command.hpp"
#include "scene_options.hpp"

#include "baryviz/image/png.hpp"
#include "baryviz/pipeline/fixed_point.hpp"
#include "baryviz/mesh/topology.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/vis/frame_timer.hpp"
#include "baryviz/vis/scene.hpp"
#include "baryviz/vis/view_pose.hpp"

#include <iostream>
#include <sstream>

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

}  // namespace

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
    p.option("--tile-size", "N", "screen tile size in pixels, even, 2..1024 (the image does not depend on it)", "64");
    p.option("--subpixel-bits", "N", "sub-pixel precision of vertex snapping, 1..12 (match your GPU's GL_SUBPIXEL_BITS)", "8");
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
    scene.state.tile_size = static_cast<int>(p.get_int("--tile-size", 2, 1024));
    scene.state.subpixel_bits = static_cast<int>(p.get_int("--subpixel-bits", kMinSubpixelBits, kMaxSubpixelBits));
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

int run_render(int argc, char** argv) {
    ArgParser p("render", "MESH|--shape S [options] -o OUT.png",
                "Rasterizes a mesh with the bit-reproducible CPU reference pipeline and writes a PNG.");
    add_render_options(p);
    if (!p.parse(argc, argv)) return 0;

    const std::string out = p.get("-o");
    const vis::RenderMode& mode = vis::render_mode_by_name(p.get("--mode"));
    const int threads = static_cast<int>(p.get_int("--threads", 0, 1024));
    const int repeat = static_cast<int>(p.get_int("--repeat", 0, 1000000));  // checked before anything is written
    const Mesh mesh = render_mesh(p, threads);
    const vis::MeshGeometry geometry = vis::build_mesh_geometry(mesh, threads);
    const vis::Scene scene = render_scene(p, mode, mesh, geometry);
    const ImageRGBA8 image = render_image_with_backend(p.get("--backend"), scene, mode);
    write_png(out, image);
    std::cout << "wrote " << out << " (" << image.width << "x" << image.height << ", mode " << mode.name;
    if (scene.data) std::cout << ", " << vis::to_string(scene.data->element) << " data " << scene.data->name;
    std::cout << ", " << mesh.triangle_count() << " triangles)\n";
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
