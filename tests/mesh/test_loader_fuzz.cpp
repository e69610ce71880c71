// A small deterministic fuzz loop over the mesh readers: valid OBJ, OFF and PLY files (ASCII and
// binary) cut short, with bytes flipped, deleted or inserted ('\v', '\f', '\r', '\n', NUL, ...).
// Each result must load into a valid mesh or throw InputError with one printable line; nothing
// else, no crash (run under the ASan+UBSan build, this is the memory-safety check of issue 15).
#include <doctest/doctest.h>

#include "baryviz/mesh/load.hpp"
#include "mesh/test_support.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

using namespace baryviz;
using test_support::ScratchDir;

namespace {

// splitmix64: the same sequence on every platform (std:: distributions are not specified).
struct Rng {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
};

template <class T>
void put(std::string& s, T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    s.append(b, sizeof(T));
}

const char* kObj = "# seed\nmtllib none.mtl\no thing\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\n"
                   "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\nvn 0 0 -1\ng side\ns 1\n"
                   "f 1/1/1 2/2/1 3/3/1 4/1/1\nf -5/-3/-2 -4/-2/-2 -1/-1/-1\nf 2//2 3//2 5//2\nf 3 4 5\n";
const char* kOff = "OFF\n# seed\n5 4 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n4 0 1 2 3\n3 0 1 4 255 0 0\n"
                   "3 1 2 4\n3 2 3 4\n";
const char* kPlyAscii = "ply\nformat ascii 1.0\ncomment seed\nelement vertex 4\nproperty float x\nproperty float y\n"
                        "property float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
                        "element face 3\nproperty list uchar int vertex_indices\nproperty uchar flags\n"
                        "element extra 2\nproperty list uchar float w\nend_header\n"
                        "0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n1 1 1 0 1 0\n3 0 1 2 7\n4 0 1 3 2 0\n3 1 2 3 1\n"
                        "2 0.5 0.25\n0\n";

std::string ply_binary() {
    std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
                    "property double z\nproperty float confidence\nelement face 3\n"
                    "property list uchar float texcoord\nproperty list uint int vertex_indices\n"
                    "element material 1\nproperty ushort id\nend_header\n";
    const double p[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.1, 0.2, 1}};
    for (const auto& v : p) {
        for (double c : v) put<double>(s, c);
        put<float>(s, 0.5f);
    }
    const std::vector<std::vector<std::int32_t>> faces = {{0, 2, 1}, {0, 1, 3, 2}, {1, 2, 3}};
    for (const auto& f : faces) {
        put<std::uint8_t>(s, 1);
        put<float>(s, 0.f);
        put<std::uint32_t>(s, static_cast<std::uint32_t>(f.size()));
        for (auto i : f) put<std::int32_t>(s, i);
    }
    put<std::uint16_t>(s, 7);
    return s;
}

std::string mutate(std::string s, Rng& rng) {
    static const char kInserts[] = {'\v', '\f', '\r', '\n', '\0', ' ', '\t', '#', '-', '/', '9', 'e', '\xff', '\x1b'};
    const std::size_t ops = 1 + rng.below(4);
    for (std::size_t op = 0; op < ops; ++op) {
        switch (rng.below(6)) {
            case 0:  // truncate
                s.resize(rng.below(s.size() + 1));
                break;
            case 1:  // flip bits of one byte
                if (!s.empty()) s[rng.below(s.size())] ^= static_cast<char>(1 + rng.below(255));
                break;
            case 2:  // replace a byte by a separator or a line end
                if (!s.empty()) s[rng.below(s.size())] = kInserts[rng.below(6)];
                break;
            case 3:  // insert a troublesome byte
                s.insert(s.begin() + static_cast<std::ptrdiff_t>(rng.below(s.size() + 1)),
                         kInserts[rng.below(sizeof kInserts)]);
                break;
            case 4:  // delete a byte
                if (!s.empty()) s.erase(rng.below(s.size()), 1);
                break;
            default: {  // duplicate a short run (repeats lines, tokens, binary items)
                if (s.empty()) break;
                const std::size_t at = rng.below(s.size());
                const std::size_t n = 1 + rng.below(std::min<std::size_t>(16, s.size() - at));
                s.insert(at, s.substr(at, n));
                break;
            }
        }
    }
    return s;
}

bool one_printable_line(const std::string& message) {
    for (unsigned char c : message) {
        if (c < 0x20 || c == 0x7F) return false;
    }
    return !message.empty();
}

}  // namespace

TEST_CASE("fuzz: mutated OBJ, OFF and PLY files load or throw InputError, never anything else") {
    ScratchDir dir("fuzz");
    struct Seed {
        const char* name;
        std::string bytes;
    };
    const Seed seeds[] = {{"f.obj", kObj}, {"f.off", kOff}, {"a.ply", kPlyAscii}, {"b.ply", ply_binary()}};
    for (const auto& seed : seeds) REQUIRE(load_mesh(dir.write(seed.name, seed.bytes)).triangles.size() >= 3);

    constexpr int kIterations = 1000;  // per seed
    const auto start = std::chrono::steady_clock::now();
    int loaded = 0, refused = 0;
    for (const auto& seed : seeds) {
        Rng rng{0x15ull * 1000003 + seed.bytes.size()};
        for (int i = 0; i < kIterations; ++i) {
            const std::string input = mutate(seed.bytes, rng);
            const auto path = dir.write(seed.name, input);
            try {
                const Mesh m = load_mesh(path);
                validate_mesh(m);
                CHECK((m.corner_normals.empty() || m.corner_normals.size() == 3 * m.triangles.size()));
                CHECK((m.corner_uvs.empty() || m.corner_uvs.size() == 3 * m.triangles.size()));
                ++loaded;
            } catch (const InputError& e) {
                CHECK_MESSAGE(one_printable_line(e.what()), seed.name << " iteration " << i << ": " << e.what());
                ++refused;
            } catch (const std::exception& e) {
                FAIL_CHECK(seed.name << " iteration " << i << ": not an InputError: " << e.what());
            }
        }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    MESSAGE("fuzz: " << loaded << " loaded, " << refused << " refused in " << seconds << " s");
    CHECK(loaded + refused == 4 * kIterations);
    CHECK(loaded > 0);
    CHECK(refused > 0);
}
