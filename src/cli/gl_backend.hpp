#pragma once
// The OpenGL side of the command line.
//
// `--backend cpu|gl` of `baryviz render`: which renderer draws the scene. Both give the same PNG
// layout (row 0 at the top, the colour bar appended when asked for); gl renders offscreen through
// EGL (include/baryviz/gl/headless.hpp). Without the OpenGL backend built in, gl is a one-line
// error (exit status 2).
//
// The view options `verify` and `view` share with `render` (--size, --camera, --view, --cull,
// --depth-test, --background), declared and applied the same way.
#include "args.hpp"
#include "mesh_input.hpp"

#include "baryviz/image/image.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/vis/scene.hpp"
#include "baryviz/vis/view_pose.hpp"

#ifdef BARYVIZ_HAVE_OPENGL
#include "baryviz/gl/headless.hpp"
#endif

#include <sstream>
#include <string>
#include <vector>

namespace baryviz::cli {

inline void add_view_options(ArgParser& p, const std::string& default_size) {
    p.option("--size", "WxH", "image size in pixels", default_size);
    p.option("--camera", "auto|window",
             "auto: fit the bounding sphere in a 45° perspective view down −Z; window: vertex x, y are window pixels",
             "auto");
    p.option("--view", "front|tilted", "front: the mesh as it is; tilted: turned as 'baryviz render --view tilted'",
             "front");
    p.option("--depth-test", "on|off", "depth test (less) and depth write", "on");
    p.option("--cull", "none|back|front", "face culling; front faces are counter-clockwise", "none");
    p.option("--background", "R,G,B", "clear colour, components in [0,1]", "0,0,0");
}

// The mesh of the MESH / --shape arguments, turned into the --view pose.
inline Mesh posed_mesh_from_arguments(const ArgParser& p) {
    return vis::posed_mesh(mesh_from_arguments(p), vis::parse_view_pose(p.get("--view")));
}

// The scene's size, camera, state and background from add_view_options.
inline void apply_view_options(const ArgParser& p, int max_side, vis::Scene& scene) {
    const auto size = parse_size("--size", p.get("--size"), max_side);
    scene.width = size.first;
    scene.height = size.second;
    const std::string camera = p.get("--camera");
    if (camera != "auto" && camera != "window") throw InputError("--camera: expected auto or window, got '" + camera + "'");
    scene.camera_mode = camera == "auto" ? vis::CameraMode::automatic : vis::CameraMode::window;
    const std::string depth = p.get("--depth-test");
    if (depth != "on" && depth != "off") throw InputError("--depth-test: expected on or off, got '" + depth + "'");
    scene.state.depth_test = depth == "on" ? DepthTest::less : DepthTest::off;
    const std::string cull = p.get("--cull");
    if (cull != "none" && cull != "back" && cull != "front") {
        throw InputError("--cull: expected none, back or front, got '" + cull + "'");
    }
    scene.state.cull = cull == "none" ? CullMode::none : cull == "back" ? CullMode::back : CullMode::front;
    std::vector<float> c;
    std::stringstream in(p.get("--background"));
    for (std::string part; std::getline(in, part, ',');) c.push_back(static_cast<float>(parse_number("--background", part)));
    if (c.size() != 3) throw InputError("--background: expected R,G,B in [0,1], got '" + p.get("--background") + "'");
    for (float v : c) {
        if (!(v >= 0.0f && v <= 1.0f)) throw InputError("--background: components must be in [0,1]");
    }
    scene.background = glm::vec4(c[0], c[1], c[2], 1.0f);
}

inline constexpr const char* kBackendHelp =
    "cpu: the bit-reproducible reference rasterizer; gl: OpenGL offscreen through EGL (the GLSL twins of the "
    "mode's shaders; BARYVIZ_EGL_PLATFORM=auto|device|surfaceless picks the EGL platform)";

inline std::string without_opengl_message(const std::string& what) {
    return what + ": this baryviz was built without the OpenGL backend (configure with -DBARYVIZ_OPENGL=ON; Debian "
                  "packages libepoxy-dev libegl-dev libglfw3-dev)";
}

inline ImageRGBA8 render_image_with_backend(const std::string& backend, const vis::Scene& scene,
                                            const vis::RenderMode& mode) {
    if (backend == "cpu") return vis::render_image(scene, mode);
    if (backend != "gl") throw InputError("--backend: expected cpu or gl, got '" + backend + "'");
#ifdef BARYVIZ_HAVE_OPENGL
    vis::validate_scene(scene, mode);  // report the scene's problems before the context's
    gl::HeadlessRenderer renderer;
    return renderer.render_image(scene, mode);
#else
    throw InputError(without_opengl_message("--backend gl"));
#endif
}

}  // namespace baryviz::cli
