#!/usr/bin/env python3
"""Per-vertex curvature, baryviz against MeshLab's "Discrete Curvatures" filter.

The thesis left this comparison as a TODO (section 4). For each mesh (the built-in shapes, and the
scans in ../shared/meshes/ where that folder exists) the script

  1. writes the mesh as binary PLY with `baryviz convert` (Debian's MeshLab 2020.09 cannot read
     OBJ; PLY with double coordinates is what both tools then read, so they see the same mesh).
     Meshes that wind clockwise seen from outside (negative signed volume, e.g. the horse) are
     converted with --flip, so that both tools' normals point outwards and signs agree;
  2. runs `meshlabserver` under `xvfb-run` with a filter script that computes Gaussian (then mean)
     curvature into vertex quality and saves a binary PLY with that quality (-m vq);
  3. runs `baryviz curvature` on the same PLY: Gaussian (angle defect over the mixed area), mean
     by the cotangent Laplacian (MeshLab's formula) and mean by the edge formula (our default);
  4. matches vertices (by index, or by float32 position where MeshLab dropped unreferenced
     vertices) and reports, for interior and boundary vertices apart, the median and maximum
     relative difference |ours - meshlab| / max(|ours|, |meshlab|, floor), with floor = 1e-3 s
     for H and 1e-3 s^2 for K, s the mesh's curvature scale (the 90th percentile of |H| over its
     interior vertices, at least 1 / its bounding-box diagonal), so that where the true value is 0
     (a cylinder's K, a plane) float rounding does not read as a 100 % difference; and the wall
     time of each run.

Vertices that MeshLab sets to 0 because their mixed area is at most float epsilon (1.19e-7), and
vertices where baryviz reports no value (invalid), are counted apart and left out of the medians
and maxima.

It is a benchmark, not a test: where meshlabserver or xvfb-run is missing it says so and exits 0
without comparing anything (exit status 1 only with --require). Python 3 standard library only.

usage: bench/meshlab_compare.py [--baryviz PATH] [--markdown OUT.md] [--shape SPEC]...
                                [--no-scans] [--require] [--keep DIR]
"""
import argparse
import math
import os
import shutil
import statistics
import struct
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED_MESHES = os.path.join(os.path.dirname(REPO), "shared", "meshes")

DEFAULT_SHAPES = [
    "icosphere:2", "icosphere:4", "icosphere:6", "uvsphere", "torus", "genus2", "bumpy-sphere",
    "cylinder", "saddle", "cube:8",
]
SCANS = ["armadillo", "horse", "stanford-bunny"]

FLOAT_EPSILON = 1.1920928955078125e-07  # std::numeric_limits<float>::epsilon(), MeshLab's area cut

MLX = """<!DOCTYPE FilterScript>
<FilterScript>
 <filter name="Discrete Curvatures">
  <Param type="RichEnum" value="{value}" name="CurvatureType" enum_val0="Mean Curvature"
         enum_val1="Gaussian Curvature" enum_val2="RMS Curvature" enum_val3="ABS Curvature"
         enum_cardinality="4"/>
 </filter>
</FilterScript>
"""
MEAN, GAUSSIAN = 0, 1

PLY_TYPES = {
    "char": "b", "int8": "b", "uchar": "B", "uint8": "B", "short": "h", "int16": "h",
    "ushort": "H", "uint16": "H", "int": "i", "int32": "i", "uint": "I", "uint32": "I",
    "float": "f", "float32": "f", "double": "d", "float64": "d",
}


def read_ply(path):
    """Vertex properties (dict name -> list) and faces (list of tuples) of an ASCII or binary
    little-endian PLY file. Enough for what baryviz and MeshLab write."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header")
    end = data.index(b"\n", end) + 1
    header = data[:end].decode("ascii").splitlines()
    fmt = None
    elements = []  # [name, count, [(name, type) or (name, ("list", count_type, item_type))]]
    for line in header:
        words = line.split()
        if not words:
            continue
        if words[0] == "format":
            fmt = words[1]
        elif words[0] == "element":
            elements.append([words[1], int(words[2]), []])
        elif words[0] == "property":
            if words[1] == "list":
                elements[-1][2].append((words[4], ("list", words[2], words[3])))
            else:
                elements[-1][2].append((words[2], words[1]))
    if fmt not in ("ascii", "binary_little_endian"):
        raise RuntimeError(f"{path}: PLY format {fmt} not supported here")
    vertices, faces = {}, []
    if fmt == "ascii":
        tokens = data[end:].split()
        pos = 0
        for name, count, props in elements:
            for _ in range(count):
                for pname, ptype in props:
                    if isinstance(ptype, tuple):
                        n = int(tokens[pos])
                        items = tuple(int(t) for t in tokens[pos + 1:pos + 1 + n])
                        pos += 1 + n
                        if name == "face":
                            faces.append(items)
                    else:
                        value = float(tokens[pos])
                        pos += 1
                        if name == "vertex":
                            vertices.setdefault(pname, []).append(value)
        return vertices, faces
    pos = end
    for name, count, props in elements:
        if all(not isinstance(t, tuple) for _, t in props):
            record = struct.Struct("<" + "".join(PLY_TYPES[t] for _, t in props))
            block = data[pos:pos + record.size * count]
            pos += record.size * count
            columns = list(zip(*record.iter_unpack(block))) if count else [[] for _ in props]
            if name == "vertex":
                for (pname, _), column in zip(props, columns):
                    vertices[pname] = list(column)
            continue
        for _ in range(count):
            for pname, ptype in props:
                if isinstance(ptype, tuple):
                    cfmt, ifmt = PLY_TYPES[ptype[1]], PLY_TYPES[ptype[2]]
                    (n,) = struct.unpack_from("<" + cfmt, data, pos)
                    pos += struct.calcsize(cfmt)
                    items = struct.unpack_from("<" + ifmt * n, data, pos)
                    pos += struct.calcsize(ifmt) * n
                    if name == "face":
                        faces.append(items)
                else:
                    (value,) = struct.unpack_from("<" + PLY_TYPES[ptype], data, pos)
                    pos += struct.calcsize(PLY_TYPES[ptype])
                    if name == "vertex":
                        vertices.setdefault(pname, []).append(value)
    return vertices, faces


def read_csv_values(path):
    """vertex,value rows -> list of float or None (empty value: not defined)."""
    values = []
    with open(path) as f:
        next(f)
        for line in f:
            _, value = line.rstrip("\n").split(",")
            values.append(float(value) if value else None)
    return values


def boundary_vertices(vertex_count, faces):
    edge_faces = {}
    for face in faces:
        for i in range(3):
            a, b = face[i], face[(i + 1) % 3]
            key = (a, b) if a < b else (b, a)
            edge_faces[key] = edge_faces.get(key, 0) + 1
    flags = [False] * vertex_count
    for (a, b), n in edge_faces.items():
        if n == 1:
            flags[a] = flags[b] = True
    return flags


def mixed_areas(vertices, faces):
    """Meyer et al.'s mixed area per vertex (as both tools compute it), in double precision: to
    know where MeshLab's cut (area <= float epsilon) applies."""
    x, y, z = vertices["x"], vertices["y"], vertices["z"]
    area = [0.0] * len(x)
    for f in faces:
        p = [(x[v], y[v], z[v]) for v in f]
        e = [[p[(i + 2) % 3][k] - p[(i + 1) % 3][k] for k in range(3)] for i in range(3)]  # opposite corner i
        sq = [sum(c * c for c in v) for v in e]
        cx = [e[0][1] * e[1][2] - e[0][2] * e[1][1], e[0][2] * e[1][0] - e[0][0] * e[1][2],
              e[0][0] * e[1][1] - e[0][1] * e[1][0]]
        a_t = 0.5 * math.sqrt(sum(c * c for c in cx))
        if a_t == 0.0:
            continue
        # cot of the angle at corner i = (dot of its two edges) / (2 A)
        dots = [(sq[(i + 1) % 3] + sq[(i + 2) % 3] - sq[i]) / 2.0 for i in range(3)]
        if min(dots) < 0.0:  # obtuse
            for i in range(3):
                area[f[i]] += a_t / 2.0 if dots[i] < 0.0 else a_t / 4.0
        else:
            cot = [d / (2.0 * a_t) for d in dots]
            for i in range(3):
                area[f[i]] += (sq[(i + 1) % 3] * cot[(i + 1) % 3] + sq[(i + 2) % 3] * cot[(i + 2) % 3]) / 8.0
    return area


def timed(command):
    start = time.perf_counter()
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    seconds = time.perf_counter() - start
    if result.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} failed ({result.returncode}):\n{result.stdout[-2000:]}")
    return seconds, result.stdout


def float32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


def match_vertices(ours, theirs):
    """For each MeshLab vertex, the index of our vertex with the same position (float32)."""
    n_ours, n_theirs = len(ours["x"]), len(theirs["x"])
    if n_ours == n_theirs:
        worst = max(max(abs(float32(ours[c][i]) - theirs[c][i]) for c in "xyz") for i in range(n_ours))
        scale = max(max(abs(v) for v in ours[c]) for c in "xyz")
        if worst <= 1e-6 * scale:
            return list(range(n_ours))
    index = {}
    for i in range(n_ours):
        index.setdefault((float32(ours["x"][i]), float32(ours["y"][i]), float32(ours["z"][i])), i)
    mapping = []
    for j in range(n_theirs):
        key = (theirs["x"][j], theirs["y"][j], theirs["z"][j])
        if key not in index:
            raise RuntimeError(f"MeshLab vertex {j} at {key} matches no vertex of ours")
        mapping.append(index[key])
    return mapping


def curvature_scale(mean_values, mapping, boundary, vertices):
    """s = the 90th percentile of |H| over interior vertices, at least 1 / bounding-box diagonal."""
    magnitudes = sorted(abs(mean_values[i]) for i in mapping if mean_values[i] is not None and not boundary[i])
    p90 = magnitudes[int(0.9 * (len(magnitudes) - 1))] if magnitudes else 0.0
    diagonal = math.sqrt(sum((max(vertices[c]) - min(vertices[c])) ** 2 for c in "xyz"))
    return max(p90, 1.0 / diagonal)


def relative_differences(ours, theirs, mapping, boundary, zeroed, floor):
    """(interior list, boundary list, skipped count) of |a - b| / max(|a|, |b|, floor)."""
    result = {False: [], True: []}
    skipped = 0
    for j, i in enumerate(mapping):
        if ours[i] is None or zeroed[j]:
            skipped += 1
            continue
        a, b = ours[i], theirs[j]
        result[boundary[i]].append(abs(a - b) / max(abs(a), abs(b), floor))
    return result[False], result[True], skipped


def stats(values):
    if not values:
        return "–", "–"
    return f"{statistics.median(values):.2e}", f"{max(values):.2e}"


def meshlab_available():
    missing = [tool for tool in ("meshlabserver", "xvfb-run") if shutil.which(tool) is None]
    return missing


def compare_mesh(name, source_args, baryviz, work):
    ply = os.path.join(work, "in.ply")
    _, info = timed([baryviz, "info", *source_args])
    flip = "normals point inwards" in info
    timed([baryviz, "convert", *source_args, *(["--flip"] if flip else []), "-o", ply])
    ours_ply, faces = read_ply(ply)
    n = len(ours_ply["x"])
    boundary = boundary_vertices(n, faces)

    row = {"name": name + (" (flipped)" if flip else ""), "V": n, "F": len(faces),
           "boundary": sum(boundary)}
    # MeshLab: load + save alone, then each curvature.
    scripts = {}
    for label, value in (("mean", MEAN), ("gaussian", GAUSSIAN)):
        path = os.path.join(work, f"{label}.mlx")
        with open(path, "w") as f:
            f.write(MLX.format(value=value))
        scripts[label] = path
    xvfb = ["xvfb-run", "-a", "meshlabserver"]
    row["t_ml_io"], _ = timed(xvfb + ["-i", ply, "-o", os.path.join(work, "io.ply")])
    meshlab = {}
    for label in ("gaussian", "mean"):
        out = os.path.join(work, f"ml_{label}.ply")
        row[f"t_ml_{label}"], _ = timed(xvfb + ["-i", ply, "-o", out, "-m", "vq", "-s", scripts[label]])
        meshlab[label] = read_ply(out)[0]
    mapping = match_vertices(ours_ply, meshlab["gaussian"])
    row["dropped"] = n - len(mapping)

    ours = {}
    for label, extra in (("gaussian", ["--quantity", "gaussian"]),
                         ("cotan", ["--quantity", "mean", "--method", "cotan"]),
                         ("edge", ["--quantity", "mean", "--method", "edge"])):
        csv = os.path.join(work, f"ours_{label}.csv")
        row[f"t_ours_{label}"], _ = timed([baryviz, "curvature", ply, *extra, "-o", csv])
        ours[label] = read_csv_values(csv)

    # MeshLab writes 0 for both quantities where the mixed area is <= float epsilon.
    kg, kh = meshlab["gaussian"]["quality"], meshlab["mean"]["quality"]
    area = mixed_areas(ours_ply, faces)
    zeroed = [area[mapping[j]] <= FLOAT_EPSILON for j in range(len(mapping))]
    row["zeroed"] = sum(zeroed)
    scale = curvature_scale(ours["cotan"], mapping, boundary, ours_ply)
    row["scale"] = scale
    for label, theirs in (("gaussian", kg), ("cotan", kh), ("edge", kh)):
        floor = 1e-3 * (scale * scale if label == "gaussian" else scale)
        interior, border, skipped = relative_differences(ours[label], theirs, mapping, boundary, zeroed, floor)
        row[f"{label}_interior"] = stats(interior)
        row[f"{label}_boundary"] = stats(border)
        row[f"{label}_skipped"] = skipped
    return row


def markdown(rows, machine):
    out = []
    out.append("| mesh | V | F | boundary V | MeshLab zeroed | K interior median / max | K boundary median / max "
               "| H cotan interior median / max | H cotan boundary median / max | H edge interior median / max |")
    out.append("|---|---:|---:|---:|---:|---|---|---|---|---|")
    for r in rows:
        out.append(
            f"| {r['name']} | {r['V']} | {r['F']} | {r['boundary']} | {r['zeroed']}"
            + (f" (+{r['dropped']} unreferenced dropped)" if r["dropped"] else "")
            + f" | {' / '.join(r['gaussian_interior'])} | {' / '.join(r['gaussian_boundary'])}"
            f" | {' / '.join(r['cotan_interior'])} | {' / '.join(r['cotan_boundary'])}"
            f" | {' / '.join(r['edge_interior'])} |")
    out.append("")
    out.append("Wall time in seconds (each a separate process: start-up, load, compute, write):")
    out.append("")
    out.append("| mesh | MeshLab load+save only | MeshLab K | MeshLab H | baryviz K | baryviz H cotan | baryviz H edge |")
    out.append("|---|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        out.append(f"| {r['name']} | {r['t_ml_io']:.2f} | {r['t_ml_gaussian']:.2f} | {r['t_ml_mean']:.2f} | "
                   f"{r['t_ours_gaussian']:.2f} | {r['t_ours_cotan']:.2f} | {r['t_ours_edge']:.2f} |")
    out.append("")
    out.append(machine)
    return "\n".join(out) + "\n"


def machine_line(baryviz):
    cpu = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    version = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "meshlab"], stdout=subprocess.PIPE,
                             stderr=subprocess.DEVNULL, text=True).stdout or "unknown"
    return f"Machine: {os.cpu_count()} logical CPUs ({cpu}); MeshLab (Debian meshlab {version}); {baryviz}."


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--baryviz", default=os.environ.get("BARYVIZ", os.path.join(REPO, "build", "baryviz")))
    parser.add_argument("--markdown", help="also write the tables to this file")
    parser.add_argument("--shape", action="append", dest="shapes",
                        help="a shape spec to compare (repeatable; default: a fixed list of built-in shapes)")
    parser.add_argument("--no-scans", action="store_true", help="leave out ../shared/meshes/")
    parser.add_argument("--require", action="store_true", help="exit 1 (not 0) when MeshLab is missing")
    parser.add_argument("--keep", help="keep the intermediate files in this folder")
    args = parser.parse_args()

    missing = meshlab_available()
    if missing:
        print(f"meshlab_compare: SKIPPED: {', '.join(missing)} not found. On Debian: "
              "apt-get update && apt-get install -y meshlab xvfb xauth")
        return 1 if args.require else 0
    if not os.access(args.baryviz, os.X_OK):
        print(f"meshlab_compare: error: no baryviz executable at {args.baryviz} (build it, or pass --baryviz)")
        return 2

    meshes = [(spec, ["--shape", spec]) for spec in (args.shapes or DEFAULT_SHAPES)]
    if not args.no_scans:
        if os.path.isdir(SHARED_MESHES):
            for name in SCANS:
                path = os.path.join(SHARED_MESHES, name + ".obj")
                if os.path.exists(path):
                    meshes.append((name, [path]))
        else:
            print(f"meshlab_compare: {SHARED_MESHES} is absent: built-in shapes only")

    rows = []
    for name, source in meshes:
        work = tempfile.mkdtemp(prefix="baryviz-meshlab-")
        try:
            print(f"meshlab_compare: {name} ...", flush=True)
            rows.append(compare_mesh(name, source, args.baryviz, work))
        finally:
            if args.keep:
                target = os.path.join(args.keep, name.replace(":", "_").replace("/", "_"))
                shutil.rmtree(target, ignore_errors=True)
                shutil.copytree(work, target)
            shutil.rmtree(work, ignore_errors=True)
    text = markdown(rows, machine_line(args.baryviz))
    print()
    print(text)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
