#!/usr/bin/env python3
"""Load, topology and curvature time against mesh size ("Speed and scale", bench/RESULTS-geometry.md).

For icosphere levels 4..9 (5K to 5.2M triangles) the script writes each mesh as binary PLY and as
OBJ with `baryviz convert`, then runs bench/geometry_scaling.cpp (baryviz_bench_geometry) on each
file: one warm-up run, then N timed runs of loading, building the topology, and computing all
curvature (face geometry, mixed areas, edge and vertex curvature, with the edge or the cotangent
mean curvature); medians, triangles per second, and the peak resident memory (getrusage). The
main figures run on one thread (OMP_NUM_THREADS=1); for the PLY files topology and curvature are
timed again with every OpenMP thread.

The benchmark program is --program, or the target baryviz_bench_geometry in (or next to) the build
folder (bench/geometry_scaling.cmake defines it; with `cmake -S bench -B build-bench` the main
project lies in build-bench/baryviz, so pass --build build-bench/baryviz), or else it is compiled
here from bench/geometry_scaling.cpp against that build's libbaryviz_mesh.a and libbaryviz_util.a.

usage: bench/geometry_scaling.py [--build DIR] [--program EXE] [--levels 4,5,6,7,8,9] [--repeat N]
                                 [--markdown OUT.md] [--keep DIR]
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FLAGS = ["-O3", "-DNDEBUG", "-ffp-contract=off", "-fno-fast-math", "-msse2",
         "-mfpmath=sse", "-fopenmp", "-std=c++20"]


def run(command, env=None):
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    if result.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} failed ({result.returncode}):\n{result.stdout[-2000:]}")
    return result.stdout


def bench_program(build, scratch, given):
    if given:
        return given
    for built in (os.path.join(build, "baryviz_bench_geometry"),
                  os.path.join(os.path.dirname(os.path.abspath(build)), "baryviz_bench_geometry")):
        if os.access(built, os.X_OK):
            return built
    libs = [os.path.join(build, "libbaryviz_mesh.a"), os.path.join(build, "libbaryviz_util.a")]
    for lib in libs:
        if not os.path.exists(lib):
            raise RuntimeError(f"{lib} is missing: build the baryviz_mesh target in {build} first")
    out = os.path.join(scratch, "baryviz_bench_geometry")
    print(f"geometry_scaling: compiling {out} from bench/geometry_scaling.cpp", flush=True)
    run(["c++", *FLAGS, "-I", os.path.join(REPO, "include"), os.path.join(REPO, "bench", "geometry_scaling.cpp"),
         *libs, "-ltinyobjloader_double", "-o", out])
    return out


def parse(line):
    return {k: v for k, v in (item.split("=", 1) for item in line.split())}


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown CPU"


def load_average():
    try:
        with open("/proc/loadavg") as f:
            return " ".join(f.read().split()[:3])
    except OSError:
        return "?"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default=os.path.join(REPO, "build"), help="CMake build folder with baryviz")
    parser.add_argument("--levels", default="4,5,6,7,8,9", help="icosphere levels (20*4^level triangles)")
    parser.add_argument("--program", help="the baryviz_bench_geometry executable (default: found in or next to "
                        "the build folder, else compiled here)")
    parser.add_argument("--repeat", type=int, default=0,
                        help="timed runs per measurement (default 7, 3 from level 8 on)")
    parser.add_argument("--markdown", help="also write the table to this file")
    parser.add_argument("--keep", help="write the mesh files here instead of a temporary folder")
    args = parser.parse_args()

    baryviz = os.path.join(args.build, "baryviz")
    if not os.access(baryviz, os.X_OK):
        print(f"geometry_scaling: error: no baryviz executable in {args.build} (build it, or pass --build)")
        return 2
    scratch = args.keep or tempfile.mkdtemp(prefix="baryviz-scaling-")
    os.makedirs(scratch, exist_ok=True)
    load_before = load_average()
    rows = []
    try:
        program = bench_program(args.build, scratch, args.program)
        for level in (int(x) for x in args.levels.split(",")):
            repeat = args.repeat or (7 if level < 8 else 3)
            for ext in ("ply", "obj"):
                path = os.path.join(scratch, f"icosphere-{level}.{ext}")
                run([baryviz, "convert", "--shape", f"icosphere:{level}", "-o", path])
                print(f"geometry_scaling: icosphere:{level} .{ext} ...", flush=True)
                one = dict(os.environ, OMP_NUM_THREADS="1")
                result = parse(run([program, path, "--repeat", str(repeat)], env=one).strip().splitlines()[-1])
                parallel = parse(run([program, path, "--repeat", str(repeat)]).strip().splitlines()[-1]) \
                    if ext == "ply" else None
                result["parallel"] = parallel
                result["level"], result["ext"] = level, ext
                result["bytes"] = os.path.getsize(path)
                rows.append(result)
                if not args.keep:
                    os.remove(path)
    finally:
        if not args.keep:
            shutil.rmtree(scratch, ignore_errors=True)
    load_after = load_average()

    threads = next((r["parallel"]["threads"] for r in rows if r["parallel"]), "?")
    lines = [
        "| icosphere level | triangles | vertices | file | MB | load s median (best) | load Mtri/s | topology s "
        "| curvature s median (best) | curvature Mtri/s | curvature s, cotan H | topology s, "
        f"{threads} threads | curvature s, {threads} threads "
        "| peak RSS after load MB | peak RSS MB |",
        "|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        tri = int(r["triangles"])
        load_s, curv_s = float(r["load_s"]), float(r["curvature_s"])
        par = r["parallel"]
        par_topology = f"{float(par['topology_s']):.3f}" if par else "–"
        par_curvature = f"{float(par['curvature_s']):.3f}" if par else "–"
        lines.append(
            f"| {r['level']} | {tri:,} | {int(r['vertices']):,} | .{r['ext']} | {r['bytes'] / 1e6:.1f} "
            f"| {load_s:.3f} ({float(r['load_min_s']):.3f}) | {tri / load_s / 1e6:.2f} | {float(r['topology_s']):.3f} "
            f"| {curv_s:.3f} ({float(r['curvature_min_s']):.3f}) | {tri / curv_s / 1e6:.2f} "
            f"| {float(r['curvature_cotan_s']):.3f} | {par_topology} | {par_curvature} "
            f"| {int(r['rss_load_kb']) / 1024:.0f} | {int(r['rss_peak_kb']) / 1024:.0f} |")
    lines += [
        "",
        f"Machine: {os.cpu_count()} logical CPUs ({cpu_model()}); load average {load_before} before, {load_after} "
        "after (1, 5, 15 min). One thread (OMP_NUM_THREADS=1) unless the column says otherwise. Medians of "
        f"{args.repeat or '7 (3 from level 8 on)'} timed runs after one warm-up; load times are parse times from "
        "the page cache; Mtri/s from the medians. Peak RSS of the one-thread run (getrusage).",
    ]
    text = "\n".join(lines) + "\n"
    print()
    print(text)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
