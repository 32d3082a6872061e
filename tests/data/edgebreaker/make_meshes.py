#!/usr/bin/env python3
"""Generate small test OBJ meshes with normals (vn) and texcoords (vt) for ebEncode.
All values printed with repr-like %.9g of float64 (the TM reads them with strtod then stores float32)."""
import math, os, sys

OUT = sys.argv[1] if len(sys.argv) > 1 else "meshes"
os.makedirs(OUT, exist_ok=True)

def fmt(x):
    return "%.9g" % x

def norm(v):
    l = math.sqrt(sum(c * c for c in v))
    return tuple(c / l for c in v)

def write_obj(path, V, VT, VN, F, comment):
    """F: list of triangles, each = 3 tuples (vi, ti, ni), 0-based, ti/ni may be None."""
    with open(path, "w") as f:
        f.write("# %s\n" % comment)
        for v in V: f.write("v %s %s %s\n" % tuple(fmt(c) for c in v))
        for t in VT: f.write("vt %s %s\n" % tuple(fmt(c) for c in t))
        for n in VN: f.write("vn %s %s %s\n" % tuple(fmt(c) for c in n))
        for tri in F:
            parts = []
            for (vi, ti, ni) in tri:
                if ti is None and ni is None: parts.append("%d" % (vi + 1))
                elif ni is None: parts.append("%d/%d" % (vi + 1, ti + 1))
                elif ti is None: parts.append("%d//%d" % (vi + 1, ni + 1))
                else: parts.append("%d/%d/%d" % (vi + 1, ti + 1, ni + 1))
            f.write("f %s\n" % " ".join(parts))
    print("%s: V=%d VT=%d VN=%d F=%d" % (path, len(V), len(VT), len(VN), len(F)))

# ---------- torus: closed, genus 1, positions unique (no duplicates) ----------
def torus(nu=24, nv=16, R=1.0, r=0.35):
    V, VN = [], []
    for i in range(nu):
        u = 2 * math.pi * i / nu
        for j in range(nv):
            v = 2 * math.pi * j / nv
            cx, cy = math.cos(u), math.sin(u)
            V.append(((R + r * math.cos(v)) * cx, (R + r * math.cos(v)) * cy, r * math.sin(v)))
            VN.append(norm((math.cos(v) * cx, math.cos(v) * cy, math.sin(v))))
    # texcoords with seams: (nu+1) x (nv+1) grid
    VT = [(i / nu, j / nv) for i in range(nu + 1) for j in range(nv + 1)]
    vid = lambda i, j: (i % nu) * nv + (j % nv)
    tid = lambda i, j: i * (nv + 1) + j
    F = []
    for i in range(nu):
        for j in range(nv):
            a, b, c, d = (i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)
            for tri in ((a, b, c), (a, c, d)):
                F.append([(vid(*p), tid(*p), vid(*p)) for p in tri])
    return V, VT, VN, F

# ---------- capped cylinder with hard edges: separate normal index ----------
def cylinder(n=32, h=1.0, r=0.5, rings=6):
    V, VT, VN, F = [], [], [], []
    # side rings k=0..rings (z from -h/2..h/2), n vertices each
    for k in range(rings + 1):
        z = -h / 2 + h * k / rings
        for i in range(n):
            a = 2 * math.pi * i / n
            V.append((r * math.cos(a), r * math.sin(a), z))
    ctop = len(V); V.append((0, 0, h / 2))
    cbot = len(V); V.append((0, 0, -h / 2))
    # normals: side normals per angle (n), top (1), bottom (1)
    for i in range(n):
        a = 2 * math.pi * i / n
        VN.append((math.cos(a), math.sin(a), 0.0))
    ntop = len(VN); VN.append((0.0, 0.0, 1.0))
    nbot = len(VN); VN.append((0.0, 0.0, -1.0))
    # texcoords: side grid (n+1)x(rings+1) in [0,1]x[0,0.5], caps in disk charts
    for k in range(rings + 1):
        for i in range(n + 1):
            VT.append((i / n, 0.5 * k / rings))
    ttop0 = len(VT)
    for i in range(n):
        a = 2 * math.pi * i / n
        VT.append((0.25 + 0.2 * math.cos(a), 0.75 + 0.2 * math.sin(a)))
    ttopc = len(VT); VT.append((0.25, 0.75))
    tbot0 = len(VT)
    for i in range(n):
        a = 2 * math.pi * i / n
        VT.append((0.75 + 0.2 * math.cos(a), 0.75 + 0.2 * math.sin(a)))
    tbotc = len(VT); VT.append((0.75, 0.75))
    vid = lambda k, i: k * n + (i % n)
    tid = lambda k, i: k * (n + 1) + i
    for k in range(rings):
        for i in range(n):
            a, b, c, d = (k, i), (k, i + 1), (k + 1, i + 1), (k + 1, i)
            for tri in ((a, b, c), (a, c, d)):
                F.append([(vid(*p), tid(*p), p[1] % n) for p in tri])
    for i in range(n):  # top cap, ccw seen from +z
        F.append([(ctop, ttopc, ntop), (vid(rings, i), ttop0 + i, ntop), (vid(rings, i + 1), ttop0 + (i + 1) % n, ntop)])
    for i in range(n):  # bottom cap
        F.append([(cbot, tbotc, nbot), (vid(0, i + 1), tbot0 + (i + 1) % n, nbot), (vid(0, i), tbot0 + i, nbot)])
    return V, VT, VN, F

# ---------- open height-field grid (boundary) ----------
def grid(n=20):
    V, VT, VN, F = [], [], [], []
    for j in range(n + 1):
        for i in range(n + 1):
            x, y = -1 + 2 * i / n, -1 + 2 * j / n
            z = 0.25 * math.sin(2.5 * x) * math.cos(2.0 * y)
            dzdx = 0.25 * 2.5 * math.cos(2.5 * x) * math.cos(2.0 * y)
            dzdy = -0.25 * 2.0 * math.sin(2.5 * x) * math.sin(2.0 * y)
            V.append((x, y, z)); VT.append((i / n, j / n)); VN.append(norm((-dzdx, -dzdy, 1.0)))
    vid = lambda i, j: j * (n + 1) + i
    for j in range(n):
        for i in range(n):
            a, b, c, d = vid(i, j), vid(i + 1, j), vid(i + 1, j + 1), vid(i, j + 1)
            for tri in ((a, b, c), (a, c, d)):
                F.append([(t, t, t) for t in tri])
    return V, VT, VN, F

# ---------- UV sphere with duplicated seam/pole vertices (for unify / reverse unification) ----------
def sphere_dup(nlon=24, nlat=12):
    V, VT, VN, F = [], [], [], []
    idx = {}
    for j in range(nlat + 1):
        th = math.pi * j / nlat
        for i in range(nlon + 1):
            ph = 2 * math.pi * i / nlon
            p = (math.sin(th) * math.cos(ph), math.sin(th) * math.sin(ph), math.cos(th))
            if j == 0: p = (0.0, 0.0, 1.0)
            if j == nlat: p = (0.0, 0.0, -1.0)
            if i == nlon: p = V[idx[(0, j)]]  # exact duplicate of seam start
            idx[(i, j)] = len(V)
            V.append(p); VN.append(p); VT.append((i / nlon, 1 - j / nlat))
    for j in range(nlat):
        for i in range(nlon):
            a, b, c, d = idx[(i, j)], idx[(i, j + 1)], idx[(i + 1, j + 1)], idx[(i + 1, j)]
            if j != 0: F.append([(t, t, t) for t in (a, b, d)])
            if j != nlat - 1: F.append([(t, t, t) for t in (b, c, d)])
    return V, VT, VN, F

# ---------- two grids sharing one vertex (non-manifold vertex) for dedup ----------
def bowtie(n=8):
    V, VT, VN, F = [], [], [], []
    def patch(ox, oy, sgn, shared=None):
        base = len(V)
        ids = {}
        for j in range(n + 1):
            for i in range(n + 1):
                if shared is not None and i == 0 and j == 0:
                    ids[(i, j)] = shared; continue
                x, y = ox + sgn * i / n, oy + sgn * j / n
                z = 0.1 * math.sin(3 * x + 2 * y)
                ids[(i, j)] = len(V)
                V.append((x, y, z)); VT.append(((x + 1) / 2, (y + 1) / 2))
                VN.append(norm((-0.3 * math.cos(3 * x + 2 * y), -0.2 * math.cos(3 * x + 2 * y), 1.0)))
        for j in range(n):
            for i in range(n):
                a, b, c, d = ids[(i, j)], ids[(i + 1, j)], ids[(i + 1, j + 1)], ids[(i, j + 1)]
                for tri in ((a, b, c), (a, c, d)):
                    F.append([(t, t, t) for t in tri])
        return ids[(0, 0)]
    s = patch(0.0, 0.0, 1)
    patch(0.0, 0.0, -1, shared=s)
    return V, VT, VN, F

def strip(F, keep_t=True, keep_n=True):
    return [[(v, t if keep_t else None, nn if keep_n else None) for (v, t, nn) in tri] for tri in F]

V, VT, VN, F = torus()
write_obj(f"{OUT}/torus_vtvn.obj", V, VT, VN, F, "torus 24x16, f v/vt/vn, vn index == v index, vt separate (seams)")
write_obj(f"{OUT}/torus_vn.obj", V, [], VN, strip(F, keep_t=False), "torus, normals only: f v//vn (vn index == v index)")
# normals without index in faces -> TM uses the position index table for normals (indexRef 0)
write_obj(f"{OUT}/torus_vt_vnnoidx.obj", V, VT, VN, strip(F, keep_n=False), "torus, f v/vt; vn listed per position (no normal indices)")
V, VT, VN, F = cylinder()
write_obj(f"{OUT}/cyl_sepn.obj", V, VT, VN, F, "capped cylinder, hard rim edges: normal index != position index")
write_obj(f"{OUT}/cyl_sepn_novt.obj", V, [], VN, strip(F, keep_t=False), "capped cylinder, f v//vn, separate normal index, no texcoords")
V, VT, VN, F = grid()
write_obj(f"{OUT}/grid_open.obj", V, VT, VN, F, "open height-field 20x20 grid, f v/vt/vn all indices equal")
V, VT, VN, F = sphere_dup()
write_obj(f"{OUT}/sphere_dup.obj", V, VT, VN, F, "uv sphere with duplicated seam and pole vertices, f v/vt/vn equal indices")
V, VT, VN, F = bowtie()
write_obj(f"{OUT}/bowtie_nm.obj", V, VT, VN, F, "two grids sharing a single vertex (non-manifold vertex)")
V, VT, VN, F = sphere_dup()
write_obj(f"{OUT}/sphere_dup_vnnoidx.obj", V, VT, VN, strip(F, keep_n=False), "uv sphere with duplicated seam/pole vertices, f v/vt, vn per position (no normal indices)")
write_obj(f"{OUT}/sphere_dup_vnnoidx_novt.obj", V, [], VN, strip(F, keep_t=False, keep_n=False), "uv sphere with duplicated seam/pole vertices, f v, vn per position")
V, VT, VN, F = torus()
write_obj(f"{OUT}/torus_novt_vnnoidx.obj", V, [], VN, strip(F, keep_t=False, keep_n=False), "torus, f v only; vn listed per position (no normal indices)")
# ---------- pre-quantized integer torus (V-DMC style intAttr input) ----------
def quant(vals, q, mn, rng):
    s = rng / ((1 << q) - 1)
    return [tuple(int(math.floor((c - m) / s + 0.5)) for c, m in zip(v, mn)) for v in vals]
V, VT, VN, F = torus()
mnp = [min(v[k] for v in V) for k in range(3)]; rngp = max(max(v[k] for v in V) - mnp[k] for k in range(3))
Vq = quant(V, 11, mnp, rngp)
VTq = quant(VT, 10, (0.0, 0.0), 1.0)
VNq = quant(VN, 16, (-1.0, -1.0, -1.0), 2.0)
with open(f"{OUT}/torus_int.obj", "w") as f:
    f.write("# torus 24x16 pre-quantized integers: v 11 bits, vt 10 bits, vn 16 bits (q=floor((x-min)/scale+0.5)); f v/vt/vn, vn idx == v idx\n")
    for v in Vq: f.write("v %d %d %d\n" % v)
    for t in VTq: f.write("vt %d %d\n" % t)
    for n in VNq: f.write("vn %d %d %d\n" % n)
    for tri in F: f.write("f %s\n" % " ".join("%d/%d/%d" % (a + 1, b + 1, c + 1) for a, b, c in tri))
print("torus_int.obj written")
