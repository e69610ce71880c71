// baryviz_bench_geometry: how long loading a mesh file, building its topology and computing its
// curvature take, in one process, with warm-up and repeated runs (bench/geometry_scaling.py
// drives it over icosphere levels and file formats and writes bench/RESULTS-geometry.md).
//
// usage: baryviz_bench_geometry MESH_FILE [--repeat N] [--warmup N]
//
// Prints one line of key=value pairs:
//   vertices, triangles, threads (OpenMP threads available to the parallel loops),
//   load_s, topology_s, curvature_s, curvature_cotan_s   median wall seconds of N runs each
//   load_min_s, ...                                     the fastest run, for comparison
//   rss_load_kb       peak resident memory once loading has run (getrusage ru_maxrss)
//   rss_peak_kb       peak resident memory of the whole process (mesh + topology + curvature)
// The file is read once before timing (warm-up), so load times are parse times from the page
// cache, not disk times. Exit status 2 with a one-line message on bad input.
#include "baryviz/geometry/curvature.hpp"
#include "baryviz/mesh/load.hpp"
#include "baryviz/mesh/topology.hpp"
#include "baryviz/util/error.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include <sys/resource.h>

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace {

struct Timing {
    double median = 0.0, minimum = 0.0;
};

// Runs `work` warmup times untimed, then `repeat` times timed.
Timing time_runs(int warmup, int repeat, const std::function<void()>& work) {
    for (int i = 0; i < warmup; ++i) work();
    std::vector<double> seconds;
    for (int i = 0; i < repeat; ++i) {
        const auto start = std::chrono::steady_clock::now();
        work();
        seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(seconds.begin(), seconds.end());
    const std::size_t n = seconds.size();
    return {n % 2 ? seconds[n / 2] : 0.5 * (seconds[n / 2 - 1] + seconds[n / 2]), seconds.front()};
}

long peak_rss_kb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;  // kilobytes on Linux
}

int threads() {
#if defined(_OPENMP)
    return omp_get_max_threads();
#else
    return 1;
#endif
}

}  // namespace

int main(int argc, char** argv) {
    try {
        std::string path;
        int repeat = 5, warmup = 1;
        for (int i = 1; i < argc; ++i) {
            const std::string arg = argv[i];
            if ((arg == "--repeat" || arg == "--warmup") && i + 1 < argc) {
                const int value = std::atoi(argv[++i]);
                if (value < (arg == "--repeat" ? 1 : 0)) throw baryviz::InputError(arg + " must be positive");
                (arg == "--repeat" ? repeat : warmup) = value;
            } else if (path.empty() && arg.rfind("--", 0) != 0) {
                path = arg;
            } else {
                throw baryviz::InputError("usage: baryviz_bench_geometry MESH_FILE [--repeat N] [--warmup N]");
            }
        }
        if (path.empty()) throw baryviz::InputError("usage: baryviz_bench_geometry MESH_FILE [--repeat N] [--warmup N]");

        baryviz::Mesh mesh;
        const Timing load = time_runs(warmup, repeat, [&] {
            mesh = {};  // one mesh in memory at a time
            mesh = baryviz::load_mesh(path);
        });
        const long rss_load = peak_rss_kb();
        baryviz::MeshTopology topology;
        const Timing topo = time_runs(warmup, repeat, [&] {
            topology = {};
            topology = baryviz::build_topology(mesh);
        });
        baryviz::Curvature curvature;
        const Timing curv = time_runs(warmup, repeat, [&] {
            curvature = {};
            curvature = baryviz::compute_curvature(mesh, topology);
        });
        baryviz::CurvatureOptions cotan;
        cotan.mean_method = baryviz::MeanCurvatureMethod::cotan;
        const Timing curv_cotan =
            time_runs(warmup, repeat, [&] {
                curvature = {};
                curvature = baryviz::compute_curvature(mesh, topology, cotan);
            });
        const long rss_peak = peak_rss_kb();

        std::printf(
            "vertices=%zu triangles=%zu threads=%d repeat=%d warmup=%d load_s=%.6f load_min_s=%.6f topology_s=%.6f "
            "topology_min_s=%.6f curvature_s=%.6f curvature_min_s=%.6f curvature_cotan_s=%.6f "
            "curvature_cotan_min_s=%.6f rss_load_kb=%ld rss_peak_kb=%ld total_gaussian=%.12f\n",
            mesh.vertex_count(), mesh.triangle_count(), threads(), repeat, warmup, load.median, load.minimum,
            topo.median, topo.minimum, curv.median, curv.minimum, curv_cotan.median, curv_cotan.minimum, rss_load,
            rss_peak, curvature.total_gaussian);
        return 0;
    } catch (const baryviz::InputError& e) {
        std::cerr << "baryviz_bench_geometry: error: " << e.what() << "\n";
        return 2;
    }
}
