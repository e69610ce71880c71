// baryviz-bench: one benchmark measurement per process (bench/run drives it; see
// bench/RESULTS-performance.md).
//
//   baryviz-bench list                      the scenes, one JSON object a line
//   baryviz-bench info                      {"gl_built": ...}
//   baryviz-bench run --scene ID [options]  time one scene on one backend, print one JSON line
//
// run options:
//   --backend cpu|gl    the reference rasterizer, or the OpenGL backend (GALLIUM_DRIVER=llvmpipe,
//                       LP_NUM_THREADS=--threads, EGL surfaceless: set here before the driver loads)
//   --threads N         worker threads (RenderState::threads / LP_NUM_THREADS), default 1
//   --cull none|back    face culling, default none
//   --frames N|auto     timed frames; auto: as many as fit --budget seconds (5 to 30)
//   --warmup N          untimed frames first (default 1; auto adds one more, to estimate)
//   --budget S          seconds of timed frames for --frames auto (default 4)
//   --expect-hash H     sha256_hex of the 1-thread frame: every timed frame must match
//   --mallopt           mallopt(M_MMAP_MAX, 0) and mallopt(M_TRIM_THRESHOLD, INT_MAX) first
//   --mesh-dir DIR      where horse.obj is (default: ../shared/meshes next to the source tree)
//   --save-png FILE     write the last frame
// Exit status: 0 measured (check "hash_ok"), 2 bad arguments or no GL context, 1 other errors.
#include "backends.hpp"
#include "json.hpp"
#include "memory.hpp"
#include "scenes.hpp"

#include "baryviz/image/hash.hpp"
#include "baryviz/image/png.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/vis/frame_timer.hpp"
#include "baryviz/vis/mode_inputs.hpp"

#include <malloc.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <string>

namespace baryviz::bench {

namespace {

struct Options {
    std::map<std::string, std::string> values;
    bool mallopt = false;

    std::string get(const std::string& key, const std::string& fallback) const {
        const auto it = values.find(key);
        return it == values.end() ? fallback : it->second;
    }
};

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--mallopt") {
            o.mallopt = true;
        } else if (a.rfind("--", 0) == 0 && i + 1 < argc) {
            o.values[a] = argv[++i];
        } else {
            throw InputError("unexpected argument '" + a + "'");
        }
    }
    return o;
}

int to_int(const std::string& flag, const std::string& text, int lo, int hi) {
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '\0' || v < lo || v > hi) {
        throw InputError(flag + ": expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + text + "'");
    }
    return static_cast<int>(v);
}

double median_of(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double sum_of(const std::vector<double>& v) {
    double s = 0.0;
    for (const double x : v) s += x;
    return s;
}

struct CpuUse {
    double user_s = 0, system_s = 0;
    long long minor_faults = 0;
};

CpuUse process_cpu() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return {static_cast<double>(u.ru_utime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec),
            static_cast<double>(u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_stime.tv_usec),
            static_cast<long long>(u.ru_minflt)};
}

// The part of a frame that both backends share: vis::prepare_mode_inputs (scene -> vertex and
// index buffers, data colouring, uniforms), timed alone, median of 3.
double mode_inputs_ms(const PreparedScene& p) {
    vis::Scene s = p.scene;
    s.state.viewport = {0, 0, s.width, s.height};
    const vis::Camera camera = vis::scene_camera(s);
    std::vector<double> ms;
    for (int i = 0; i < 3; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        const vis::ModeInputs in = vis::prepare_mode_inputs(s, camera);
        const auto t1 = std::chrono::steady_clock::now();
        ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    return median_of(ms);
}

int list_scenes() {
    for (const SceneSpec& s : scene_catalog()) {
        std::cout << JsonObject()
                         .add("id", s.id)
                         .add("group", s.group)
                         .add("mesh", s.mesh)
                         .add("mode", s.mode)
                         .add("width", s.width)
                         .add("height", s.height)
                         .str()
                  << "\n";
    }
    return 0;
}

int run(const Options& o) {
    const SceneSpec& spec = scene_by_id(o.get("--scene", ""));
    const std::string backend = o.get("--backend", "cpu");
    const int threads = to_int("--threads", o.get("--threads", "1"), 1, 1024);
    const std::string cull = o.get("--cull", "none");
    if (cull != "none" && cull != "back") throw InputError("--cull: expected none or back, got '" + cull + "'");
    const std::string frames_text = o.get("--frames", "auto");
    const int warmup = to_int("--warmup", o.get("--warmup", "1"), 0, 100);
    const double budget_s = std::atof(o.get("--budget", "4").c_str());
    const std::string expect = o.get("--expect-hash", "");
    if (backend == "gl") {  // before the driver loads
        ::setenv("GALLIUM_DRIVER", "llvmpipe", 1);
        ::setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
    }

    auto prepared = prepare_scene(spec, o.get("--mesh-dir", BARYVIZ_SOURCE_DIR "/../shared/meshes"));
    prepared->scene.state.threads = threads;
    prepared->scene.state.cull = cull == "back" ? CullMode::back : CullMode::none;
    const MemorySample before_reset = memory_now();  // peak so far: loading and geometry
    const bool reset = reset_peak_memory();
    const MemorySample baseline = memory_now();

    std::unique_ptr<FrameSource> source = make_frame_source(backend, *prepared);
    // CPU time of the whole process (every thread, the driver's too) inside the frame calls:
    // divided by the frames' wall time, the cores a frame kept busy on average.
    double frame_cpu_s = 0.0, frame_system_s = 0.0;
    long long frame_faults = 0;
    const vis::FrameFunction frame = [&] {
        const CpuUse c0 = process_cpu();
        ImageRGBA8 image = source->frame();
        const CpuUse c1 = process_cpu();
        frame_cpu_s += (c1.user_s + c1.system_s) - (c0.user_s + c0.system_s);
        frame_system_s += c1.system_s - c0.system_s;
        frame_faults += c1.minor_faults - c0.minor_faults;
        return image;
    };
    int frames = 0, warmups = warmup, timed_warmup = warmup;
    if (frames_text == "auto") {  // the warm-up, then one frame to size the run: both untimed
        const vis::FrameTimes estimate = vis::time_frames(frame, 1, warmup);
        warmups += 1;
        timed_warmup = 0;
        frames = std::clamp(static_cast<int>(budget_s * 1000.0 / std::max(estimate.median(), 1e-3)), 5, 30);
    } else {
        frames = to_int("--frames", frames_text, 1, 100000);
    }
    for (; timed_warmup > 0; --timed_warmup) (void)frame();
    frame_cpu_s = frame_system_s = 0.0;  // count the timed frames only
    frame_faults = 0;
    std::string first_hash;
    int mismatches = 0;
    ImageRGBA8 last;
    const bool save = !o.get("--save-png", "").empty();
    const vis::FrameTimes times = vis::time_frames(frame, frames, timed_warmup,
                                                   [&](const ImageRGBA8& image, int index) {
                                                       const std::string h = sha256_hex(image);
                                                       if (index == 0) first_hash = h;
                                                       if (h != (expect.empty() ? first_hash : expect)) ++mismatches;
                                                       if (save) last = image;
                                                   });
    const MemorySample after = memory_now();
    const std::string renderer = source->renderer();
    source.reset();
    const double inputs = mode_inputs_ms(*prepared);
    if (save) write_png(o.get("--save-png", ""), last);

    const Mesh& mesh = *prepared->mesh;
    const long long pixels = static_cast<long long>(spec.width) * spec.height;
    const double median_s = times.median() / 1000.0;
    const long long nv = static_cast<long long>(mesh.vertex_count()), nt = static_cast<long long>(mesh.triangle_count());
    JsonObject memory;
    memory.add("peak_reset_ok", reset)
        .add("setup_peak_mib", before_reset.peak_mib)
        .add("rss_before_frames_mib", baseline.rss_mib)
        .add("peak_during_frames_mib", after.peak_mib)
        .add("frame_working_set_mib", after.peak_mib - baseline.rss_mib)
        .add("process_peak_mib", std::max(before_reset.peak_mib, after.peak_mib))
        .add("vertex_index_data_mib", static_cast<double>(nv * sizeof(vis::SurfaceVertex) + nt * 12) / (1 << 20))
        .add("framebuffers_mib", static_cast<double>(pixels * 12) / (1 << 20));
    JsonObject out;
    out.add("scene", spec.id)
        .add("group", spec.group)
        .add("mesh", prepared->mesh_source)
        .add("mode", spec.mode)
        .add("width", spec.width)
        .add("height", spec.height)
        .add("triangles", nt)
        .add("vertices", nv)
        .add("pixels", pixels)
        .add("backend", backend)
        .add("renderer", renderer)
        .add("threads", threads)
        .add("cull", cull)
        .add("mallopt", o.mallopt)
        .add("warmup", warmups)
        .add("frames_ms", times.milliseconds)
        .add("median_ms", times.median())
        .add("min_ms", times.min())
        .add("max_ms", times.max())
        .add("triangles_per_s", static_cast<double>(nt) / median_s)
        .add("pixels_per_s", static_cast<double>(pixels) / median_s)
        .add("mode_inputs_ms", inputs)
        .add("cpu_cores_used", frame_cpu_s * 1000.0 / sum_of(times.milliseconds))
        .add("system_cpu_share", frame_cpu_s > 0 ? frame_system_s / frame_cpu_s : 0.0)
        .add("page_faults_per_frame", static_cast<double>(frame_faults) / frames)
        .add("hash", first_hash)
        .add("expected_hash", expect)
        .add("hash_mismatches", mismatches)
        .add("hash_ok", mismatches == 0)
        .add("memory", memory);
    std::cout << out.str() << std::endl;
    return 0;
}

}  // namespace

}  // namespace baryviz::bench

int main(int argc, char** argv) {
    using namespace baryviz::bench;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--mallopt") == 0) {  // before anything allocates or any driver loads
            mallopt(M_MMAP_MAX, 0);
            mallopt(M_TRIM_THRESHOLD, INT_MAX);
        }
    }
    try {
        const std::string command = argc > 1 ? argv[1] : "";
        if (command == "list") return list_scenes();
        if (command == "info") {
            std::cout << JsonObject().add("gl_built", gl_backend_built()).str() << "\n";
            return 0;
        }
        if (command == "run") return run(parse(argc, argv));
        std::cerr << "usage: baryviz-bench list | info | run --scene ID [--backend cpu|gl] [--threads N] [--cull none|back] "
                     "[--frames N|auto] [--warmup N] [--budget S] [--expect-hash H] [--mallopt] [--mesh-dir DIR] "
                     "[--save-png FILE]\n";
        return 2;
    } catch (const baryviz::InputError& e) {
        std::cerr << "baryviz-bench: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "baryviz-bench: " << e.what() << "\n";
        return 1;
    }
}
