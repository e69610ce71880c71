// `baryviz reference regenerate|check [DIR]`: the golden images of reference_images/.
//
// Every case is one `baryviz render` command on a built-in shape at 256×256. `regenerate` runs
// each command (in this process, through the same code path as `baryviz render`), writes
// DIR/<case>.png and DIR/manifest.tsv: per image the SHA-256 of its RGBA pixels
// (image/hash.hpp), its size, its file and the exact command that made it. `check` re-runs the
// command of every manifest line and requires the identical pixels (exit 1 otherwise), and that
// the manifest lists exactly the cases this program knows (a case added without regenerating,
// or a stale image, is a failure too).
#include "args.hpp"
#include "commands.hpp"

#include "baryviz/image/hash.hpp"
#include "baryviz/image/png.hpp"
#include "baryviz/util/atomic_file.hpp"
#include "baryviz/util/error.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace baryviz::cli {

namespace {

namespace fs = std::filesystem;

struct ReferenceCase {
    const char* name;       // file stem
    const char* arguments;  // of `baryviz render`, without -o and --size
};

// Every mode at least once, and the options that change pixels.
constexpr ReferenceCase kCases[] = {
    {"barycentric-icosphere", "--shape icosphere:1 --mode barycentric"},
    {"primitive-id-icosphere", "--shape icosphere:1 --mode primitive-id"},
    {"depth-torus", "--shape torus:1,0.4,24,12 --view tilted --mode depth"},
    {"interpolate-normals-icosphere", "--shape icosphere:2 --mode interpolate"},
    {"interpolate-z-isolines-torus", "--shape torus:1,0.4,24,12 --view tilted --mode interpolate --data z --isolines 6"},
    {"flat-icosphere", "--shape icosphere:2 --mode flat"},
    {"flat-wireframe-cube", "--shape cube:2 --view tilted --mode flat --wireframe --background 1,1,1"},
    {"gouraud-bumpy-sphere", "--shape bumpy-sphere:2 --mode gouraud"},
    {"phong-torus", "--shape torus:1,0.4,24,12 --view tilted --mode phong"},
    {"max-diagram-icosphere", "--shape icosphere:1 --mode max-diagram"},
    {"max-diagram-hard-borders-icosphere", "--shape icosphere:1 --mode max-diagram --antialias off --borders --unlit"},
    {"vertex-flat-icosphere", "--shape icosphere:2 --mode vertex-flat --borders"},
    {"curvature-constant-bumpy-sphere", "--shape bumpy-sphere:3 --mode curvature-constant --colorbar"},
    {"curvature-constant-mean-saddle",
     "--shape saddle:8 --view tilted --mode curvature-constant --data mean --boundary show --colorbar"},
    {"curvature-constant-corner-angle-cube",
     "--shape cube:2 --view tilted --mode curvature-constant --data angle --borders"},
    {"curvature-gouraud-bumpy-sphere", "--shape bumpy-sphere:3 --mode curvature-gouraud --colorbar"},
    {"curvature-gouraud-colour-thesis-bumpy-sphere",
     "--shape bumpy-sphere:3 --mode curvature-gouraud --interpolate colour --colormap thesis"},
    {"curvature-gouraud-k1-isolines-torus",
     "--shape torus:1,0.4,24,12 --view tilted --mode curvature-gouraud --data k1 --isolines 8 --unlit"},
    {"curvature-gouraud-saddle-no-data", "--shape saddle:8 --view tilted --mode curvature-gouraud --colorbar"},
    {"edge-regions-dihedral-icosphere", "--shape icosphere:2 --mode edge-regions --data dihedral"},
    {"edge-regions-halfedge-icosphere", "--shape icosphere:1 --mode edge-regions --data opposite-angle --borders"},
    {"edge-linear-edge-mean-torus",
     "--shape torus:1,0.4,24,12 --view tilted --mode edge-linear --data edge-mean --isolines 5 --colorbar"},
    {"edge-averaged-icosphere", "--shape icosphere:2 --mode interpolate --data dihedral --average-to-vertices"},
    {"face-flat-area-bumpy-sphere", "--shape bumpy-sphere:2 --mode face-flat --data area --wireframe"},
    {"face-flat-cylinder-range",
     "--shape cylinder:1,2,16,4 --view tilted --mode face-flat --data area --colormap coolwarm --range=0:0.5 --borders"},
    {"curvature-gouraud-torus-turbo",
     "--shape torus:1,0.4,24,12 --view tilted --mode curvature-gouraud --colormap turbo --range percentile:95"},
};

constexpr const char* kSize = "256x256";
constexpr const char* kManifest = "manifest.tsv";

std::string command_of(const ReferenceCase& c) {
    return std::string("baryviz render ") + c.arguments + " --size " + kSize + " -o " + c.name + ".png";
}


// Runs a manifest command ("baryviz render ... -o NAME.png") in this process, writing the image
// to `output` instead of NAME.png. Its "wrote" line is swallowed.
void run_command(const std::string& command, const std::string& output) {
    std::vector<std::string> words = split_words(command);
    if (words.size() < 4 || words[0] != "baryviz" || words[1] != "render") {
        throw InputError("reference: not a 'baryviz render' command: " + command);
    }
    bool replaced = false;
    for (std::size_t i = 2; i + 1 < words.size(); ++i) {
        if (words[i] == "-o") {
            words[i + 1] = output;
            replaced = true;
        }
    }
    if (!replaced) throw InputError("reference: command without -o: " + command);
    std::vector<char*> argv;
    for (std::size_t i = 1; i < words.size(); ++i) argv.push_back(words[i].data());
    argv.push_back(nullptr);
    std::ostringstream swallowed;
    std::streambuf* previous = std::cout.rdbuf(swallowed.rdbuf());
    try {
        run_render(static_cast<int>(argv.size() - 1), argv.data());
    } catch (...) {
        std::cout.rdbuf(previous);
        throw;
    }
    std::cout.rdbuf(previous);
}

struct ManifestLine {
    std::string digest, size, file, command;
};

std::vector<ManifestLine> read_manifest(const std::string& dir) {
    const std::string path = (fs::path(dir) / kManifest).string();
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot read (run 'baryviz reference regenerate " + dir + "' first)");
    std::vector<ManifestLine> lines;
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> fields;
        std::istringstream fields_in(line);
        std::string field;
        while (std::getline(fields_in, field, '\t')) fields.push_back(field);
        if (fields.size() != 4) {
            throw InputError(path + ":" + std::to_string(number) + ": expected 4 tab-separated fields (sha256, size, "
                             "file, command), got " + std::to_string(fields.size()));
        }
        lines.push_back({fields[0], fields[1], fields[2], fields[3]});
    }
    return lines;
}

std::string size_of(const ImageRGBA8& image) { return std::to_string(image.width) + "x" + std::to_string(image.height); }

int regenerate(const std::string& dir) {
    std::error_code error;
    fs::create_directories(dir, error);
    if (error) throw InputError(dir + ": cannot create: " + error.message());
    std::ostringstream manifest;
    manifest << "# Golden images of the CPU reference renderer: SHA-256 of the RGBA8 pixels (top row first, as\n"
                "# baryviz::sha256_hex(ImageRGBA8) computes it), size, file, and the command that made it.\n"
                "# Regenerate: baryviz reference regenerate " << dir << "\n"
                "# Check:      baryviz reference check " << dir << "  (and ctest -L vis)\n";
    std::set<std::string> files;
    for (const ReferenceCase& c : kCases) {
        const std::string file = std::string(c.name) + ".png";
        const std::string path = (fs::path(dir) / file).string();
        const std::string command = command_of(c);
        run_command(command, path);
        const ImageRGBA8 image = read_png(path);
        manifest << sha256_hex(image) << '\t' << size_of(image) << '\t' << file << '\t' << command << '\n';
        files.insert(file);
        std::cout << "wrote " << path << "\n";
    }
    write_file_atomically((fs::path(dir) / kManifest).string(), manifest.str());
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (entry.path().extension() == ".png" && !files.count(name)) {
            std::cout << "note: " << entry.path().string() << " is not a reference case (left in place)\n";
        }
    }
    std::cout << "wrote " << (fs::path(dir) / kManifest).string() << " (" << std::size(kCases) << " images)\n";
    return 0;
}

int check(const std::string& dir) {
    const std::vector<ManifestLine> lines = read_manifest(dir);
    int failures = 0;
    std::map<std::string, std::string> known;
    for (const ReferenceCase& c : kCases) known[std::string(c.name) + ".png"] = command_of(c);
    std::set<std::string> listed;
    const std::string scratch =
        (fs::temp_directory_path() / ("baryviz-reference-" + std::to_string(::getpid()) + ".png")).string();
    for (const ManifestLine& line : lines) {
        listed.insert(line.file);
        const auto it = known.find(line.file);
        if (it == known.end() || it->second != line.command) {
            std::cout << "FAIL " << line.file << ": not this program's case or command (regenerate)\n";
            ++failures;
            continue;
        }
        run_command(line.command, scratch);
        const ImageRGBA8 rendered = read_png(scratch);
        const std::string digest = sha256_hex(rendered);
        std::string golden_digest = "(unreadable)";
        try {
            golden_digest = sha256_hex(read_png((fs::path(dir) / line.file).string()));
        } catch (const InputError&) {
        }
        const bool ok = digest == line.digest && golden_digest == line.digest && size_of(rendered) == line.size;
        std::cout << (ok ? "ok   " : "FAIL ") << line.file;
        if (!ok) {
            std::cout << ": rendered " << digest << ", manifest " << line.digest << ", golden PNG " << golden_digest
                      << " (compare with: baryviz compare " << (fs::path(dir) / line.file).string() << " " << scratch
                      << ")";
            ++failures;
        }
        std::cout << "\n";
    }
    for (const auto& [file, command] : known) {
        if (!listed.count(file)) {
            std::cout << "FAIL " << file << ": a case missing from the manifest (regenerate)\n";
            ++failures;
        }
    }
    if (failures == 0) std::remove(scratch.c_str());
    std::cout << (failures ? "reference check failed: " + std::to_string(failures) + " of " : std::string("all "))
              << lines.size() << " reference images " << (failures ? "differ" : "identical") << "\n";
    return failures ? 1 : 0;
}

}  // namespace

int run_reference(int argc, char** argv) {
    ArgParser p("reference", "regenerate|check [DIR]",
                "The golden images of the reference renderer (default DIR: reference_images): 'regenerate' renders "
                "every case and writes DIR/<case>.png and DIR/manifest.tsv (pixel SHA-256, size, file, command); "
                "'check' re-renders every manifest command and exits 1 unless every pixel is identical.");
    p.positional("ACTION", "regenerate or check");
    p.positional("DIR", "the folder of the images and manifest.tsv", false);
    if (!p.parse(argc, argv)) return 0;
    const std::string action = *p.positional_value("ACTION");
    const std::string dir = p.positional_value("DIR").value_or("reference_images");
    if (action == "regenerate") return regenerate(dir);
    if (action == "check") return check(dir);
    throw InputError("reference: expected regenerate or check, got '" + action + "'");
}

}  // namespace baryviz::cli
