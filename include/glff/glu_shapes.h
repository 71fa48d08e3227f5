// glu_shapes.h -- GLU / GLUT conveniences expanded into plain GL 1.x calls.
//
// Part of glff test tooling.  Header-only, C++20, no allocation, no state.
// Every function is a template on a backend type `GL` exposing methods named
// like the GL entry points without the "gl" prefix (Begin, End, Normal3f,
// Vertex3f, MultMatrixf, MultMatrixd, Translated, Ortho, ...), taking the
// same arguments.  Feeding the same calls to two backends (OSMesa adaptor,
// glff) therefore yields bit-identical call streams.
//
// Conventions (all shapes):
//   * Geometry is computed in double and handed over as float.
//   * Only GL_TRIANGLES are emitted (one Begin/End per shape), every vertex
//     preceded by Normal3f with a unit-length normal.  Triangles are wound
//     counter-clockwise seen from outside, so the default glFrontFace(GL_CCW)
//     applies; no glFrontFace / glEnable / matrix state is touched by the
//     solid* functions.  (Triangles rather than quads/strips so that no
//     implementation-defined quad splitting can differ between backends.)
//   * Zero-area triangles at poles/apexes are not emitted.
//
// Floating point: to reproduce libGLU bit-for-bit (lookAt/perspective) do not
// compile with -ffast-math, and avoid FMA contraction (-ffp-contract=off when
// targeting an FMA-capable -march); the default x86-64 baseline is fine.
#pragma once

#include <GL/gl.h>

#include <cmath>

namespace glff::shapes {

// ---------------------------------------------------------------------------
// GLU matrix helpers
// ---------------------------------------------------------------------------

// gluOrtho2D: glOrtho(left, right, bottom, top, -1, 1).
template <class GL>
void ortho2D(GL& gl, double left, double right, double bottom, double top) {
    gl.Ortho(left, right, bottom, top, -1.0, 1.0);
}

// gluPerspective: one glMultMatrixd with the matrix computed in double exactly
// as libGLU does (radians = fovy/2*pi/180, cot = cos/sin); degenerate input
// (zFar == zNear, sin == 0, aspect == 0) emits nothing, like GLU.
template <class GL>
void perspective(GL& gl, double fovy, double aspect, double zNear, double zFar) {
    const double kPi = 3.14159265358979323846;
    const double rad = fovy / 2 * kPi / 180;
    const double dz = zFar - zNear;
    const double s = std::sin(rad);
    if (dz == 0 || s == 0 || aspect == 0) return;
    const double cot = std::cos(rad) / s;
    double m[16] = {cot / aspect, 0, 0, 0,
                    0, cot, 0, 0,
                    0, 0, -(zFar + zNear) / dz, -1,
                    0, 0, -2 * zNear * zFar / dz, 0};
    gl.MultMatrixd(m);
}

namespace detail {
// GLU's float normalize: float sum of squares, sqrt in double, float divide.
inline void normalizeF(float v[3]) {
    const float r = static_cast<float>(::sqrt(static_cast<double>(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])));
    if (r == 0.0f) return;
    v[0] /= r;
    v[1] /= r;
    v[2] /= r;
}
inline void crossF(const float a[3], const float b[3], float out[3]) {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}
}  // namespace detail

// gluLookAt: float forward/side/up (forward = normalize(center-eye),
// side = normalize(forward x up), up' = side x forward), one glMultMatrixf
// with rows side / up' / -forward, then glTranslated(-eye).
template <class GL>
void lookAt(GL& gl, double eyeX, double eyeY, double eyeZ, double centerX, double centerY,
            double centerZ, double upX, double upY, double upZ) {
    float f[3] = {static_cast<float>(centerX - eyeX), static_cast<float>(centerY - eyeY),
                  static_cast<float>(centerZ - eyeZ)};
    float up[3] = {static_cast<float>(upX), static_cast<float>(upY), static_cast<float>(upZ)};
    float s[3];
    detail::normalizeF(f);
    detail::crossF(f, up, s);
    detail::normalizeF(s);
    detail::crossF(s, f, up);
    // Column-major: element (row r, col c) at m[c*4 + r].
    float m[16] = {s[0], up[0], -f[0], 0.0f,
                   s[1], up[1], -f[1], 0.0f,
                   s[2], up[2], -f[2], 0.0f,
                   0.0f, 0.0f, 0.0f, 1.0f};
    gl.MultMatrixf(m);
    gl.Translated(-eyeX, -eyeY, -eyeZ);
}

// ---------------------------------------------------------------------------
// Shared emission helpers
// ---------------------------------------------------------------------------
namespace detail {

struct V3 {
    double x, y, z;
};
constexpr V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr V3 operator*(double k, V3 a) { return {k * a.x, k * a.y, k * a.z}; }
constexpr V3 cross(V3 a, V3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
constexpr double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 normalized(V3 a) {
    const double l = std::sqrt(dot(a, a));
    return {a.x / l, a.y / l, a.z / l};
}

struct PN {
    V3 p, n;
};

template <class GL>
inline void vtx(GL& gl, const PN& v) {
    gl.Normal3f(static_cast<float>(v.n.x), static_cast<float>(v.n.y), static_cast<float>(v.n.z));
    gl.Vertex3f(static_cast<float>(v.p.x), static_cast<float>(v.p.y), static_cast<float>(v.p.z));
}
template <class GL>
inline void tri(GL& gl, const PN& a, const PN& b, const PN& c) {
    vtx(gl, a);
    vtx(gl, b);
    vtx(gl, c);
}

constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kPi = 3.14159265358979323846264338327950;

}  // namespace detail

// ---------------------------------------------------------------------------
// glutSolidSphere (gluSphere conventions): polar axis z, slice angle
// theta = 2*pi*i/slices measured from +y towards +x (x = sin(theta) sin(phi),
// y = cos(theta) sin(phi), z = cos(phi)), stacks from +z (phi = 0) to -z.
// Normals = position / radius.  Triangles: slices * (2*stacks - 2).
// ---------------------------------------------------------------------------
template <class GL>
void solidSphere(GL& gl, double radius, int slices, int stacks) {
    using namespace detail;
    if (slices < 3 || stacks < 2) return;
    auto at = [&](int i, int j) -> PN {
        if (j == 0) return {{0, 0, radius}, {0, 0, 1}};
        if (j == stacks) return {{0, 0, -radius}, {0, 0, -1}};
        const double th = kTwoPi * (i % slices) / slices;
        const double ph = kPi * j / stacks;
        const V3 n{std::sin(th) * std::sin(ph), std::cos(th) * std::sin(ph), std::cos(ph)};
        return {radius * n, n};
    };
    gl.Begin(GL_TRIANGLES);
    for (int j = 0; j < stacks; ++j)
        for (int i = 0; i < slices; ++i) {
            const PN a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            if (j != 0) tri(gl, a, b, c);
            if (j != stacks - 1) tri(gl, a, c, d);
        }
    gl.End();
}

// ---------------------------------------------------------------------------
// glutSolidTorus (GLUT doughnut conventions): axis z, innerRadius = tube
// radius r, outerRadius = distance R from the centre to the tube centre.
// Ring angle theta = 2*pi*i/rings runs from +x towards -y
// (x = cos(theta) d, y = -sin(theta) d, z = r sin(phi), d = R + r cos(phi)),
// tube angle phi = 2*pi*j/sides, normal (cos th cos ph, -sin th cos ph, sin ph).
// Triangles: 2 * sides * rings.
// ---------------------------------------------------------------------------
template <class GL>
void solidTorus(GL& gl, double innerRadius, double outerRadius, int sides, int rings) {
    using namespace detail;
    if (sides < 3 || rings < 3) return;
    auto at = [&](int i, int j) -> PN {
        const double th = kTwoPi * (i % rings) / rings;
        const double ph = kTwoPi * (j % sides) / sides;
        const double ct = std::cos(th), st = std::sin(th), cp = std::cos(ph), sp = std::sin(ph);
        const double d = outerRadius + innerRadius * cp;
        return {{ct * d, -st * d, innerRadius * sp}, {ct * cp, -st * cp, sp}};
    };
    gl.Begin(GL_TRIANGLES);
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < sides; ++j) {
            const PN a = at(i, j), b = at(i, j + 1), c = at(i + 1, j + 1), d = at(i + 1, j);
            tri(gl, a, b, c);
            tri(gl, a, c, d);
        }
    gl.End();
}

// ---------------------------------------------------------------------------
// glutSolidCube: axis-aligned, centred at the origin, edge length `size`,
// flat per-face normals (+-x, +-y, +-z).  Triangles: 12.
// ---------------------------------------------------------------------------
template <class GL>
void solidCube(GL& gl, double size) {
    using namespace detail;
    const double h = size / 2;
    // For each face: normal n and two in-plane axes u, v with u x v = n.
    static constexpr V3 face[6][3] = {
        {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}},
    };
    gl.Begin(GL_TRIANGLES);
    for (const auto& f : face) {
        const V3 n = f[0], u = f[1], v = f[2];
        auto corner = [&](double a, double b) -> PN { return {h * (n + a * u + b * v), n}; };
        const PN p0 = corner(-1, -1), p1 = corner(1, -1), p2 = corner(1, 1), p3 = corner(-1, 1);
        tri(gl, p0, p1, p2);
        tri(gl, p0, p2, p3);
    }
    gl.End();
}

// ---------------------------------------------------------------------------
// glutSolidCone (gluCylinder(base, 0, height) conventions): base circle of
// radius `base` in the z = 0 plane, apex at (0, 0, height), slice angle
// theta = 2*pi*i/slices from +y towards +x (x = r sin th, y = r cos th),
// stacks along z.  Smooth side normals (h sin th, h cos th, base)/|.|; the
// apex vertex of each slice uses the normal at the slice's mid angle.
// closeBase = true adds freeglut's base disk (normal -z); original GLUT
// (SGI) drew no base.  Triangles: slices*(2*stacks - 1) + (closeBase ? slices : 0).
// ---------------------------------------------------------------------------
template <class GL>
void solidCone(GL& gl, double base, double height, int slices, int stacks, bool closeBase = true) {
    using namespace detail;
    if (slices < 3 || stacks < 1) return;
    const double len = std::sqrt(base * base + height * height);
    const double nxy = height / len, nz = base / len;
    auto normalAt = [&](double th) -> V3 { return {nxy * std::sin(th), nxy * std::cos(th), nz}; };
    auto at = [&](int i, int j) -> PN {
        const double th = kTwoPi * (i % slices) / slices;
        const double z = height * j / stacks;
        const double r = base * (stacks - j) / stacks;
        return {{r * std::sin(th), r * std::cos(th), z}, normalAt(th)};
    };
    gl.Begin(GL_TRIANGLES);
    for (int j = 0; j < stacks; ++j)
        for (int i = 0; i < slices; ++i) {
            const PN a = at(i, j), b = at(i, j + 1), c = at(i + 1, j + 1), d = at(i + 1, j);
            if (j == stacks - 1) {
                const PN apex{{0, 0, height}, normalAt(kTwoPi * (i + 0.5) / slices)};
                tri(gl, a, apex, d);
            } else {
                tri(gl, a, b, c);
                tri(gl, a, c, d);
            }
        }
    if (closeBase) {
        const PN centre{{0, 0, 0}, {0, 0, -1}};
        for (int i = 0; i < slices; ++i) {
            PN a = at(i, 0), d = at(i + 1, 0);
            a.n = d.n = {0, 0, -1};
            tri(gl, centre, a, d);
        }
    }
    gl.End();
}

// ---------------------------------------------------------------------------
// glutSolidTeapot: the Utah (Newell) teapot, 32 bicubic Bezier patches
// (rim 4, body 8, lid 8, bottom 4, handle 4, spout 4; 306-vertex set).
//
// Data: the surfaces of revolution (rim, body, lid, bottom) are stored as
// profile curves; each profile control point (r, k, z) expands to the
// quadrant row (r,0,z) (r,-k,z) (k,-r,z) (0,-r,z) (k ~ 0.56 r, the classic
// circle approximation) and the quadrant is rotated by -90 deg three times.
// Handle and spout are stored as their y <= 0 halves and mirrored in y.
// Patch orientation is normalised so that dP/du x dP/dv points outwards for
// all 32 patches (mirrored halves get their columns reversed, the bottom
// profile runs from the body towards the centre).
//
// Evaluation: each patch on a grid x grid lattice (u, v = k/grid), two
// triangles per cell, CCW from outside; cells touching a collapsed patch edge
// (lid knob top, bottom centre) emit only their non-degenerate triangle.
// Normal = normalize(P_u x P_v) in double; where P_u or P_v vanishes (the
// collapsed edges) the limit normal P_uv x P_v (resp. P_u x P_uv) is used,
// then a nudged-parameter sample, then the up axis: never NaN or zero.
// Triangles: 32*2*grid^2 - 8*grid (6320 for grid = 10).
//
// Placement: exactly GLUT's (SGI glut_teapot.c) object placement
//     glRotatef(270, 1,0,0); glScalef(0.5*size x3); glTranslatef(0,0,-1.5)
// but baked into the vertex data in double instead of emitted as matrix
// calls (so normals stay unit length without GL_NORMALIZE and no matrix
// state is touched):  (x, y, z)_data -> 0.5*size * (x, z - 1.5, -y),
// normals (x, y, z) -> (x, z, -y).  Result: y up, spout towards +x, handle
// towards -x, extents x in [-1.5, 1.7125]*size, y in [-0.75, 0.825]*size.
// GLUT evaluates clockwise-wound patches and sets glFrontFace(GL_CW) around
// them; we emit CCW triangles and leave glFrontFace alone.
// ---------------------------------------------------------------------------
namespace teapot_detail {

using detail::V3;

struct ProfilePt {
    double r, k, z;
};

// Profiles for the surfaces of revolution (4 control points each).
inline constexpr ProfilePt kProfiles[6][4] = {
    // rim (lip): inner edge, over the top, outer edge
    {{1.4, 0.784, 2.4}, {1.3375, 0.749, 2.53125}, {1.4375, 0.805, 2.53125}, {1.5, 0.84, 2.4}},
    // body, upper
    {{1.5, 0.84, 2.4}, {1.75, 0.98, 1.875}, {2.0, 1.12, 1.35}, {2.0, 1.12, 0.9}},
    // body, lower
    {{2.0, 1.12, 0.9}, {2.0, 1.12, 0.45}, {1.5, 0.84, 0.225}, {1.5, 0.84, 0.15}},
    // lid, knob (starts collapsed at the top point)
    {{0.0, 0.0, 3.15}, {0.8, 0.45, 3.15}, {0.0, 0.0, 2.85}, {0.2, 0.112, 2.7}},
    // lid, outer part
    {{0.2, 0.112, 2.7}, {0.4, 0.224, 2.55}, {1.3, 0.728, 2.55}, {1.3, 0.728, 2.4}},
    // bottom, from the body edge to the centre (ends collapsed)
    {{1.5, 0.84, 0.15}, {1.5, 0.84, 0.075}, {1.425, 0.798, 0.0}, {0.0, 0.0, 0.0}},
};

// Handle and spout, y <= 0 halves; rows run along the part, columns across.
inline constexpr V3 kHalves[4][4][4] = {
    // handle, upper
    {{{-1.6, 0, 2.025}, {-1.6, -0.3, 2.025}, {-1.5, -0.3, 2.25}, {-1.5, 0, 2.25}},
     {{-2.3, 0, 2.025}, {-2.3, -0.3, 2.025}, {-2.5, -0.3, 2.25}, {-2.5, 0, 2.25}},
     {{-2.7, 0, 2.025}, {-2.7, -0.3, 2.025}, {-3.0, -0.3, 2.25}, {-3.0, 0, 2.25}},
     {{-2.7, 0, 1.8}, {-2.7, -0.3, 1.8}, {-3.0, -0.3, 1.8}, {-3.0, 0, 1.8}}},
    // handle, lower
    {{{-2.7, 0, 1.8}, {-2.7, -0.3, 1.8}, {-3.0, -0.3, 1.8}, {-3.0, 0, 1.8}},
     {{-2.7, 0, 1.575}, {-2.7, -0.3, 1.575}, {-3.0, -0.3, 1.35}, {-3.0, 0, 1.35}},
     {{-2.5, 0, 1.125}, {-2.5, -0.3, 1.125}, {-2.65, -0.3, 0.9375}, {-2.65, 0, 0.9375}},
     {{-2.0, 0, 0.9}, {-2.0, -0.3, 0.9}, {-1.9, -0.3, 0.6}, {-1.9, 0, 0.6}}},
    // spout, lower
    {{{1.7, 0, 1.425}, {1.7, -0.66, 1.425}, {1.7, -0.66, 0.6}, {1.7, 0, 0.6}},
     {{2.6, 0, 1.425}, {2.6, -0.66, 1.425}, {3.1, -0.66, 0.825}, {3.1, 0, 0.825}},
     {{2.3, 0, 2.1}, {2.3, -0.25, 2.1}, {2.4, -0.25, 2.025}, {2.4, 0, 2.025}},
     {{2.7, 0, 2.4}, {2.7, -0.25, 2.4}, {3.3, -0.25, 2.4}, {3.3, 0, 2.4}}},
    // spout, tip
    {{{2.7, 0, 2.4}, {2.7, -0.25, 2.4}, {3.3, -0.25, 2.4}, {3.3, 0, 2.4}},
     {{2.8, 0, 2.475}, {2.8, -0.25, 2.475}, {3.525, -0.25, 2.49375}, {3.525, 0, 2.49375}},
     {{2.9, 0, 2.475}, {2.9, -0.15, 2.475}, {3.45, -0.15, 2.5125}, {3.45, 0, 2.5125}},
     {{2.8, 0, 2.4}, {2.8, -0.15, 2.4}, {3.2, -0.15, 2.4}, {3.2, 0, 2.4}}},
};

struct Patch {
    V3 c[4][4];  // c[row j (v)][column i (u)]
};

constexpr int kPatchCount = 32;

// Builds the 32 patches in a fixed order: 6 profiles x 4 quadrants, then
// 4 halves x {original, mirrored}.
inline void buildPatches(Patch out[kPatchCount]) {
    int n = 0;
    for (const auto& prof : kProfiles) {
        Patch q{};
        for (int j = 0; j < 4; ++j) {
            const ProfilePt p = prof[j];
            q.c[j][0] = {p.r, 0.0, p.z};
            q.c[j][1] = {p.r, -p.k, p.z};
            q.c[j][2] = {p.k, -p.r, p.z};
            q.c[j][3] = {0.0, -p.r, p.z};
        }
        for (int rot = 0; rot < 4; ++rot) {
            out[n++] = q;
            for (auto& row : q.c)
                for (auto& v : row) v = {v.y, -v.x, v.z};  // rotate -90 deg about z (exact)
        }
    }
    for (const auto& h : kHalves) {
        Patch a{}, b{};
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) {
                a.c[j][i] = h[j][i];
                const V3 m = h[j][3 - i];  // mirrored: reverse columns to keep orientation
                b.c[j][i] = {m.x, -m.y, m.z};
            }
        out[n++] = a;
        out[n++] = b;
    }
}

inline void bernstein(double t, double b[4], double d[4]) {
    const double s = 1.0 - t;
    b[0] = s * s * s;
    b[1] = 3.0 * t * s * s;
    b[2] = 3.0 * t * t * s;
    b[3] = t * t * t;
    d[0] = -3.0 * s * s;
    d[1] = 3.0 * s * s - 6.0 * t * s;
    d[2] = 6.0 * t * s - 3.0 * t * t;
    d[3] = 3.0 * t * t;
}

struct Eval {
    V3 p, pu, pv, puv;
};

inline Eval evaluate(const Patch& P, double u, double v) {
    double bu[4], du[4], bv[4], dv[4];
    bernstein(u, bu, du);
    bernstein(v, bv, dv);
    Eval e{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    for (int j = 0; j < 4; ++j) {
        V3 row{0, 0, 0}, rowd{0, 0, 0};
        for (int i = 0; i < 4; ++i) {
            row = row + bu[i] * P.c[j][i];
            rowd = rowd + du[i] * P.c[j][i];
        }
        e.p = e.p + bv[j] * row;
        e.pv = e.pv + dv[j] * row;
        e.pu = e.pu + bv[j] * rowd;
        e.puv = e.puv + dv[j] * rowd;
    }
    return e;
}

inline bool tiny(V3 n) { return !(detail::dot(n, n) > 1e-24); }

inline V3 normalAt(const Patch& P, double u, double v) {
    using detail::cross;
    const Eval e = evaluate(P, u, v);
    V3 n = cross(e.pu, e.pv);
    if (tiny(n)) {
        // Collapsed edge: P_u ~ (v - v0) P_uv or P_v ~ (u - u0) P_uv.
        if (detail::dot(e.pu, e.pu) <= detail::dot(e.pv, e.pv))
            n = (v < 0.5 ? 1.0 : -1.0) * cross(e.puv, e.pv);
        else
            n = (u < 0.5 ? 1.0 : -1.0) * cross(e.pu, e.puv);
    }
    if (tiny(n)) {
        const double eps = 1e-3;
        const Eval f = evaluate(P, u < 0.5 ? u + eps : u - eps, v < 0.5 ? v + eps : v - eps);
        n = cross(f.pu, f.pv);
    }
    if (tiny(n)) n = {0, 0, 1};
    return detail::normalized(n);
}

inline bool rowCollapsed(const Patch& P, int j) {
    for (int i = 1; i < 4; ++i) {
        const V3 a = P.c[j][0], b = P.c[j][i];
        if (a.x != b.x || a.y != b.y || a.z != b.z) return false;
    }
    return true;
}
inline bool colCollapsed(const Patch& P, int i) {
    for (int j = 1; j < 4; ++j) {
        const V3 a = P.c[0][i], b = P.c[j][i];
        if (a.x != b.x || a.y != b.y || a.z != b.z) return false;
    }
    return true;
}

}  // namespace teapot_detail

template <class GL>
void solidTeapot(GL& gl, double size, int grid = 10) {
    using namespace detail;
    using namespace teapot_detail;
    if (grid < 1) return;
    Patch patches[kPatchCount];
    buildPatches(patches);
    const double k = 0.5 * size;
    auto at = [&](const Patch& P, int i, int j) -> PN {
        const double u = static_cast<double>(i) / grid, v = static_cast<double>(j) / grid;
        const V3 p = evaluate(P, u, v).p;
        const V3 n = normalAt(P, u, v);
        // GLUT placement: Rotate(270, x) * Scale(0.5 size) * Translate(0, 0, -1.5).
        return {{k * p.x, k * (p.z - 1.5), -(k * p.y)}, {n.x, n.z, -n.y}};
    };
    gl.Begin(GL_TRIANGLES);
    for (const Patch& P : patches) {
        const bool v0 = rowCollapsed(P, 0), v1 = rowCollapsed(P, 3);
        const bool u0 = colCollapsed(P, 0), u1 = colCollapsed(P, 3);
        for (int j = 0; j < grid; ++j)
            for (int i = 0; i < grid; ++i) {
                const PN a = at(P, i, j), b = at(P, i + 1, j), c = at(P, i + 1, j + 1), d = at(P, i, j + 1);
                // Triangle (a, b, c) loses area when a == b (v0 edge) or b == c (u1 edge);
                // triangle (a, c, d) when c == d (v1 edge) or d == a (u0 edge).
                if (!((v0 && j == 0) || (u1 && i == grid - 1))) tri(gl, a, b, c);
                if (!((v1 && j == grid - 1) || (u0 && i == 0))) tri(gl, a, c, d);
            }
    }
    gl.End();
}

}  // namespace glff::shapes
