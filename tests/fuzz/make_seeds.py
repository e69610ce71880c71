#!/usr/bin/env python3
# The hand-made seeds of tests/fuzz/corpus/<harness>/seed-*: valid and near-valid files of every
# format a harness reads, a few hundred bytes each. Run once to (re)write them:
#   python3 tests/fuzz/make_seeds.py tests/fuzz/corpus
# The other corpus files are what libFuzzer found (scripts/fuzz, BARYVIZ_FUZZ_MERGE=1) and the
# regression inputs (regress-*: each named after the bug it found); this script leaves them alone.
import os, struct, zlib, sys
root = sys.argv[1]
def w(h, name, data):
    d = os.path.join(root, h); os.makedirs(d, exist_ok=True)
    if isinstance(data, str): data = data.encode('latin-1')
    open(os.path.join(d, 'seed-' + name), 'wb').write(data)

# --- meshes
w('obj', 'quad-pyramid.obj', "# seed\nmtllib none.mtl\no thing\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\n"
  "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\nvn 0 0 -1\ng side\ns 1\n"
  "f 1/1/1 2/2/1 3/3/1 4/1/1\nf -5/-3/-2 -4/-2/-2 -1/-1/-1\nf 2//2 3//2 5//2\nf 3 4 5\n")
w('obj', 'triangle.obj', "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
w('obj', 'crlf-uv.obj', "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nvt 0 0\r\nvt 1 0\r\nvt 0 1\r\nf 1/1 2/2 3/3\r\n")
w('obj', 'continuation-w.obj', "v 0 0 0 1\nv 1e0 0 0 1\nv 0 1.5e-1 0\nv -1 -1 -1\nvn 0 0 1\nf 1//1 2//1 3//1\nf 1 3 4\nl 1 2\np 1\nusemtl x\n")
w('off', 'pyramid.off', "OFF\n# seed\n5 4 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n4 0 1 2 3\n3 0 1 4 255 0 0\n3 1 2 4\n3 2 3 4\n")
w('off', 'coff.off', "COFF\n3 1 3\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n")
w('off', 'noff-oneline.off', "NOFF 3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n")
w('off', 'stoff.off', "STOFF\n3 1 0\n0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 2 1 0\n")
w('ply', 'ascii.ply', "ply\nformat ascii 1.0\ncomment seed\nelement vertex 4\nproperty float x\nproperty float y\n"
  "property float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
  "element face 3\nproperty list uchar int vertex_indices\nproperty uchar flags\n"
  "element extra 2\nproperty list uchar float w\nend_header\n"
  "0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n1 1 1 0 1 0\n3 0 1 2 7\n4 0 1 3 2 0\n3 1 2 3 1\n2 0.5 0.25\n0\n")
b = ("ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
     "property double z\nproperty float confidence\nelement face 3\n"
     "property list uchar float texcoord\nproperty list uint int vertex_indices\n"
     "element material 1\nproperty ushort id\nend_header\n").encode()
for v in [(0,0,0),(1,0,0),(0,1,0),(0.1,0.2,1)]:
    b += struct.pack('<dddf', *v, 0.5)
for f in [(0,2,1),(0,1,3,2),(1,2,3)]:
    b += struct.pack('<Bf', 1, 0.0) + struct.pack('<I', len(f)) + struct.pack('<%di' % len(f), *f)
b += struct.pack('<H', 7)
w('ply', 'binary-le.ply', b)
bb = ("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar uint vertex_index\nend_header\r\n").encode()
for v in [(0,0,0),(1,0,0),(0,1,0)]: bb += struct.pack('<fff', *v)
bb += struct.pack('<B3I', 3, 0, 1, 2)
w('ply', 'binary-crlf-header.ply', bb)
w('ply', 'big-endian.ply', "ply\nformat binary_big_endian 1.0\nelement vertex 0\nend_header\n")

# --- PNG
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
def png(wd, ht, depth, ctype, rows, extra=b'', interlace=0):
    raw = b''.join(b'\0' + r for r in rows)
    return (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', wd, ht, depth, ctype, 0, 0, interlace))
            + extra + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b''))
w('png', 'rgba8-2x2.png', png(2, 2, 8, 6, [bytes([255,0,0,255, 0,255,0,128]), bytes([0,0,255,0, 9,9,9,255])]))
w('png', 'rgb16-2x1.png', png(2, 1, 16, 2, [struct.pack('>6H', 65535, 1, 256, 0, 4660, 65280)]))
w('png', 'grey1-8x2.png', png(8, 2, 1, 0, [bytes([0b10110010]), bytes([0b01001101])]))
w('png', 'grey-alpha16-1x1.png', png(1, 1, 16, 4, [struct.pack('>2H', 12345, 54321)]))
w('png', 'palette4-trns.png', png(3, 1, 4, 3, [bytes([0x01, 0x20])],
  chunk(b'PLTE', bytes([255,0,0, 0,255,0, 0,0,255])) + chunk(b'tRNS', bytes([128]))))
def adam7_grey2(wd, ht, value):  # rows of the seven Adam7 passes of a 2-bit grey image, value(x, y) in 0..3
    rows = []
    for x0, y0, dx, dy in [(0,0,8,8), (4,0,8,8), (0,4,4,8), (2,0,4,4), (0,2,2,4), (1,0,2,2), (0,1,1,2)]:
        xs = range(x0, wd, dx)
        if not xs: continue
        for y in range(y0, ht, dy):
            bits = 0
            for x in xs: bits = bits << 2 | value(x, y)
            bits <<= (-2 * len(xs)) % 8
            rows.append(bits.to_bytes((2 * len(xs) + 7) // 8, 'big'))
    return rows
w('png', 'grey2-interlaced-5x3.png', png(5, 3, 2, 0, adam7_grey2(5, 3, lambda x, y: (x + 2 * y) % 4), interlace=1))
w('png', 'rgb8-text-1x1.png', png(1, 1, 8, 2, [bytes([1,2,3])], chunk(b'tEXt', b'Comment\0seed') + chunk(b'gAMA', struct.pack('>I', 45455))))

# --- PFM
def pfm(magic, wd, ht, scale, floats, sep=b'\n'):
    fmt = ('<' if scale < 0 else '>') + '%df' % len(floats)
    return magic + b'\n' + b'%d %d' % (wd, ht) + b'\n' + (b'%g' % scale) + sep + struct.pack(fmt, *floats)
w('pfm', 'grey-2x2-le.pfm', pfm(b'Pf', 2, 2, -1.0, [0.0, 0.25, 1.0, float('nan')]))
w('pfm', 'rgb-1x2-be.pfm', pfm(b'PF', 1, 2, 1.0, [1.0, 2.0, 3.0, -1.0, float('inf'), 1e-40]))
w('pfm', 'rgba-2x1-le.pfm', pfm(b'PF4', 2, 1, -0.5, [0.5] * 8))
w('pfm', 'comment-crlf.pfm', b'Pf\r\n# depth\r\n1\t1\r\n-1.0\r\n' + struct.pack('<f', 0.75))

# --- data files: byte 0 the element (0 vertex, 1 edge, 2 halfedge, 3 corner, 4 face), byte 1 the column
counts = [12, 30, 60, 60, 20]
names = ['vertex', 'edge', 'halfedge', 'corner', 'face']
for e in range(5):
    n = counts[e]
    w('data_file', '%s-lines.txt' % names[e], bytes([e, 0]) + ''.join('%g\n' % (i * 0.5 - 3) for i in range(n)).encode())
    w('data_file', '%s-csv.csv' % names[e], bytes([e, 0]) + ('%s,value\n' % names[e] + ''.join('%d,%g\n' % (i, i * 1e-3) for i in range(n))).encode())
w('data_file', 'vertex-column-nan.csv', bytes([0, 3]) + ('# comment\nvertex,gaussian,other\n' + ''.join('%d,%s,1\n' % (i, 'nan' if i == 3 else ('' if i == 5 else '+%d.5e-2' % i)) for i in range(12))).encode())
w('data_file', 'edge-v0-v1.csv', bytes([1, 0]) + ('edge,v0,v1,value\n' + ''.join('%d,0,%d,%d\n' % (i, i + 1, i) for i in range(30))).encode())

# --- manifests and tolerances
w('manifest', 'manifest.tsv', "# Golden images of my renderer.\n\nname\tfile\ttolerance\tsha256\tcommand\n"
  "ico\tico.png\texact\t" + "9d" * 32 + "\tbaryviz render --shape icosphere:1 --size 64x64 -o ico.png\n"
  "lit\tlit/sphere.png\tthreshold=2,per-100px=1\t-\tbaryviz render --shape icosphere:2 --mode phong -o lit/sphere.png\n"
  "hdr\t\trelative=1e-5,ulp=4\t-\tbaryviz render --shape torus --float -o hdr.pfm\n")
w('manifest', 'columns-crlf.tsv', "name\ttolerance\r\na.b-c+d\tposition=1,max-diff-pixels=0.1%\r\ne_f\tmax-diff-pixels=20\r\n")
w('manifest', 'name-only.tsv', "name\nx\n")
w('manifest', 'tolerance.txt', "threshold=2,relative=0.5,ulp=4,position=64,max-diff-pixels=100%,per-100px=1.5")
w('manifest', 'exact.txt', "exact")

# --- command lines: argv[1..] separated by NUL
w('args', 'render.txt', "mesh.obj\0--size\x0064x32\0-o\0out.png\0--threads=2\0--scale\0-1.5e3\0--wireframe")
w('args', 'positionals.txt', "--vertex-data\0a.txt\0--vertex-data=b.txt\0--\0--mesh\0-")
w('args', 'help.txt', "-h")
w('args', 'bad-number.txt', "m.off\0--threads\x000x10\0--size=16385x1\0--scale=nan")

# --- draw: see fuzz_draw.cpp's decode_draw. Floats by tag: t in 32..159 is (t - 96) / 32.
def small(x): return bytes([int(x * 32 + 96)])
def vtx(p, c): return b''.join(small(v) for v in p) + b''.join(small(v) for v in c)
tri = vtx((-0.5, -0.5, 0, 1), (1, 0, 0, 1)) + vtx((0.5, -0.5, 0.5, 1), (0, 1, 0, 1)) + vtx((0, 0.5, -0.5, 1), (0, 0, 1, 0.5))
# 24x16, flags 4 (depth write), subpixel byte 7 (8 bits), cull none, depth less, tiles 2/16/64, 3 vertices
w('draw', 'triangle.bin', bytes([23, 15, 4, 7, 0, 1, 0, 5, 7, 3]) + tri + bytes([0, 1, 2]))
# 32x32 RGBA32F, flags 1|4|8|16|32|64: scissor, polygon offset, blending, write mask; 4 vertices, w ≈ 0 and w < 0
quad = (vtx((-1, -1, 0, 1), (1, 1, 0, 1)) + vtx((1, -1, 0, 1), (0, 1, 1, 1))
        + bytes([0, 0, 0, 12]) + small(1) * 4 + small(0.5) * 2 + small(0) + small(-1) + small(0.5) * 4)
w('draw', 'state-w-near-zero.bin', bytes([31, 31, 1 | 4 | 8 | 16 | 32 | 64, 7, 1, 2, 2, 3, 20, 20]) + small(1) + small(2)
  + bytes([0, 0, 6, 7, 0, 1]) + small(0.5) * 4 + bytes([0b1011]) + bytes([1, 2, 3, 4]) + quad + bytes([0, 1, 2, 0, 2, 3, 1, 2, 3]))
# triangle.bin with flag 128: the byte after the flags picks a colour format (bit 3 set: rgba16f,
# rg32f, r32f, rg8, r8 by bits 0-2) and a depth format (bits 4-5: depth32f_stencil8,
# depth24_stencil8, depth32f)
triangle = bytes([23, 15, 4, 7, 0, 1, 0, 5, 7, 3]) + tri + bytes([0, 1, 2])
for i, name in enumerate(['rgba16f', 'rg32f', 'r32f', 'rg8', 'r8']):
    w('draw', 'format-%s-depth%d.bin' % (name, i % 3), triangle[:2] + bytes([triangle[2] | 128, 8 | i | ((i % 3) << 4)]) + triangle[3:])
w('draw', 'depth24-rgba8.bin', triangle[:2] + bytes([triangle[2] | 128, 1 << 4]) + triangle[3:])
# NaN and huge coordinates, an out-of-range index (255) in a second triangle
w('draw', 'nan-huge.bin', bytes([9, 9, 4 | 2, 250, 250, 20, 20, 3, 2, 1, 0, 1, 2, 3])
  + bytes([24, 20, 96, 128]) + small(1) * 4 + bytes([18, 22, 96, 128]) + small(1) * 4 + bytes([30, 31, 12, 13]) + small(0) * 4
  + bytes([0, 1, 2, 2, 1, 255]))
