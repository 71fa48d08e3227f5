#include "matrix.h"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace glff {
namespace {

constexpr float kIdentity[16] = {1, 0, 0, 0, 0, 1, 0, 0,
                                 0, 0, 1, 0, 0, 0, 0, 1};

// Element (row r, column c) of a column-major 4x4.
inline float& at(float* a, int r, int c) { return a[c * 4 + r]; }
inline float at(const float* a, int r, int c) { return a[c * 4 + r]; }

// Full product; `out` may alias `a` (each row of a is read before that row
// of out is written) but not `b`.  Mirrors matmul4.
void product4(float* out, const float* a, const float* b) {
  for (int r = 0; r < 4; r++) {
    const float a0 = at(a, r, 0), a1 = at(a, r, 1), a2 = at(a, r, 2),
                a3 = at(a, r, 3);
    for (int c = 0; c < 4; c++)
      at(out, r, c) = a0 * at(b, 0, c) + a1 * at(b, 1, c) +
                      a2 * at(b, 2, c) + a3 * at(b, 3, c);
  }
}

// Product assuming the bottom row of both operands is (0,0,0,1): the
// bottom-row terms are dropped rather than multiplied by zero, which can
// change the sign of zero results.  Mirrors matmul34.
void product34(float* out, const float* a, const float* b) {
  for (int r = 0; r < 3; r++) {
    const float a0 = at(a, r, 0), a1 = at(a, r, 1), a2 = at(a, r, 2),
                a3 = at(a, r, 3);
    for (int c = 0; c < 3; c++)
      at(out, r, c) = a0 * at(b, 0, c) + a1 * at(b, 1, c) + a2 * at(b, 2, c);
    at(out, r, 3) = a0 * at(b, 0, 3) + a1 * at(b, 1, 3) + a2 * at(b, 2, 3) + a3;
  }
  at(out, 3, 0) = 0;
  at(out, 3, 1) = 0;
  at(out, 3, 2) = 0;
  at(out, 3, 3) = 1;
}

inline float sq(float v) { return v * v; }

// Bits of the "shape" mask built by analyse_from_scratch: bit i means
// m[i] == 0, bit 16+i means m[i] == 1 (only tested for the diagonal).
constexpr uint32_t Z(int i) { return 1u << i; }
constexpr uint32_t O(int i) { return 1u << (i + 16); }

constexpr uint32_t kNoTranslation = Z(12) | Z(13) | Z(14);
constexpr uint32_t kNo2DScale = O(0) | O(5);
constexpr uint32_t kShapeIdentity =
    O(0) | Z(4) | Z(8) | Z(12) | Z(1) | O(5) | Z(9) | Z(13) | Z(2) | Z(6) |
    O(10) | Z(14) | Z(3) | Z(7) | Z(11) | O(15);
constexpr uint32_t kShape2DNoRot = Z(4) | Z(8) | Z(1) | Z(9) | Z(2) | Z(6) |
                                   O(10) | Z(14) | Z(3) | Z(7) | Z(11) | O(15);
constexpr uint32_t kShape2D =
    Z(8) | Z(9) | Z(2) | Z(6) | O(10) | Z(14) | Z(3) | Z(7) | Z(11) | O(15);
constexpr uint32_t kShape3DNoRot = Z(4) | Z(8) | Z(1) | Z(9) | Z(2) | Z(6) |
                                   Z(3) | Z(7) | Z(11) | O(15);
constexpr uint32_t kShape3D = Z(3) | Z(7) | Z(11) | O(15);
constexpr uint32_t kShapePerspective =
    Z(4) | Z(12) | Z(1) | Z(13) | Z(2) | Z(6) | Z(3) | Z(7) | Z(15);

inline float dot2(const float* a, const float* b) {
  return a[0] * b[0] + a[1] * b[1];
}
inline float dot3(const float* a, const float* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// ---- inverses, one per matrix type (Mesa's inv_mat_tab) ----

// The translation column of an affine inverse, given its 3x3 part already in
// `out` (shared tail of invert_matrix_3d_general and invert_matrix_3d).
void affineInverseTranslation(float* out, const float* in) {
  for (int r = 0; r < 3; r++)
    at(out, r, 3) = -(at(in, 0, 3) * at(out, r, 0) +
                      at(in, 1, 3) * at(out, r, 1) +
                      at(in, 2, 3) * at(out, r, 2));
}

// Cofactor inverse of the upper 3x3; the determinant accumulates positive and
// negative terms separately (invert_matrix_3d_general).
bool invertAffineGeneral(float* out, const float* in) {
  float pos = 0.0f, neg = 0.0f;
  auto accumulate = [&](float t) {
    if (t >= 0.0f)
      pos += t;
    else
      neg += t;
  };
  accumulate(at(in, 0, 0) * at(in, 1, 1) * at(in, 2, 2));
  accumulate(at(in, 1, 0) * at(in, 2, 1) * at(in, 0, 2));
  accumulate(at(in, 2, 0) * at(in, 0, 1) * at(in, 1, 2));
  accumulate(-at(in, 2, 0) * at(in, 1, 1) * at(in, 0, 2));
  accumulate(-at(in, 1, 0) * at(in, 0, 1) * at(in, 2, 2));
  accumulate(-at(in, 0, 0) * at(in, 2, 1) * at(in, 1, 2));
  float det = pos + neg;
  if (std::fabs(det) < 1e-25f) return false;
  det = 1.0f / det;

  // Each entry is (difference of products), sign-flipped for odd positions,
  // then scaled: the negation happens before the multiply by det.
  auto cof = [&](int r0, int c0, int r1, int c1, int r2, int c2, int r3,
                 int c3) {
    return at(in, r0, c0) * at(in, r1, c1) - at(in, r2, c2) * at(in, r3, c3);
  };
  at(out, 0, 0) = (cof(1, 1, 2, 2, 2, 1, 1, 2)) * det;
  at(out, 0, 1) = (-cof(0, 1, 2, 2, 2, 1, 0, 2)) * det;
  at(out, 0, 2) = (cof(0, 1, 1, 2, 1, 1, 0, 2)) * det;
  at(out, 1, 0) = (-cof(1, 0, 2, 2, 2, 0, 1, 2)) * det;
  at(out, 1, 1) = (cof(0, 0, 2, 2, 2, 0, 0, 2)) * det;
  at(out, 1, 2) = (-cof(0, 0, 1, 2, 1, 0, 0, 2)) * det;
  at(out, 2, 0) = (cof(1, 0, 2, 1, 2, 0, 1, 1)) * det;
  at(out, 2, 1) = (-cof(0, 0, 2, 1, 2, 0, 0, 1)) * det;
  at(out, 2, 2) = (cof(0, 0, 1, 1, 1, 0, 0, 1)) * det;

  affineInverseTranslation(out, in);
  // Row 3 of `out` is left as it was: Mesa never writes it here.
  return true;
}

// Affine inverse that exploits angle-preserving flags (invert_matrix_3d);
// also used for MATRIX_2D.
bool invertAffine(Matrix& mat) {
  const float* in = mat.m;
  float* out = mat.inv;
  if (!mat.flagsWithin(MAT_FLAGS_ANGLE_PRESERVING))
    return invertAffineGeneral(out, in);

  if (mat.flags & MAT_FLAG_UNIFORM_SCALE) {
    // Squared length of row 0 is the squared scale factor.
    float s = at(in, 0, 0) * at(in, 0, 0) + at(in, 0, 1) * at(in, 0, 1) +
              at(in, 0, 2) * at(in, 0, 2);
    if (s == 0.0f) return false;
    s = 1.0f / s;
    for (int r = 0; r < 3; r++)
      for (int c = 0; c < 3; c++) at(out, c, r) = s * at(in, r, c);
  } else if (mat.flags & MAT_FLAG_ROTATION) {
    for (int r = 0; r < 3; r++)
      for (int c = 0; c < 3; c++) at(out, c, r) = at(in, r, c);
  } else {
    // Only a translation can be left; bottom row comes from the identity.
    std::memcpy(out, kIdentity, sizeof kIdentity);
    at(out, 0, 3) = -at(in, 0, 3);
    at(out, 1, 3) = -at(in, 1, 3);
    at(out, 2, 3) = -at(in, 2, 3);
    return true;
  }

  if (mat.flags & MAT_FLAG_TRANSLATION) {
    affineInverseTranslation(out, in);
  } else {
    at(out, 0, 3) = at(out, 1, 3) = at(out, 2, 3) = 0.0f;
  }
  // As in Mesa, row 3 of inv is not written on these two paths.
  return true;
}

// Diagonal scale plus optional translation (invert_matrix_3d_no_rot).
bool invertNoRot3D(Matrix& mat) {
  const float* in = mat.m;
  float* out = mat.inv;
  if (at(in, 0, 0) == 0 || at(in, 1, 1) == 0 || at(in, 2, 2) == 0)
    return false;
  std::memcpy(out, kIdentity, sizeof kIdentity);
  at(out, 0, 0) = 1.0f / at(in, 0, 0);
  at(out, 1, 1) = 1.0f / at(in, 1, 1);
  at(out, 2, 2) = 1.0f / at(in, 2, 2);
  if (mat.flags & MAT_FLAG_TRANSLATION) {
    at(out, 0, 3) = -(at(in, 0, 3) * at(out, 0, 0));
    at(out, 1, 3) = -(at(in, 1, 3) * at(out, 1, 1));
    at(out, 2, 3) = -(at(in, 2, 3) * at(out, 2, 2));
  }
  return true;
}

// 2D diagonal scale plus optional x/y translation (invert_matrix_2d_no_rot).
bool invertNoRot2D(Matrix& mat) {
  const float* in = mat.m;
  float* out = mat.inv;
  if (at(in, 0, 0) == 0 || at(in, 1, 1) == 0) return false;
  std::memcpy(out, kIdentity, sizeof kIdentity);
  at(out, 0, 0) = 1.0f / at(in, 0, 0);
  at(out, 1, 1) = 1.0f / at(in, 1, 1);
  if (mat.flags & MAT_FLAG_TRANSLATION) {
    at(out, 0, 3) = -(at(in, 0, 3) * at(out, 0, 0));
    at(out, 1, 3) = -(at(in, 1, 3) * at(out, 1, 1));
  }
  return true;
}

}  // namespace

const char* matrixTypeName(MatrixType t) {
  switch (t) {
    case MatrixType::General: return "MATRIX_GENERAL";
    case MatrixType::Identity: return "MATRIX_IDENTITY";
    case MatrixType::NoRot3D: return "MATRIX_3D_NO_ROT";
    case MatrixType::Perspective: return "MATRIX_PERSPECTIVE";
    case MatrixType::TwoD: return "MATRIX_2D";
    case MatrixType::NoRot2D: return "MATRIX_2D_NO_ROT";
    case MatrixType::ThreeD: return "MATRIX_3D";
  }
  return "MATRIX_?";
}

// Gauss-Jordan on [M | I] with partial pivoting done by swapping row
// pointers; zero multipliers skip their update (which matters for the sign
// of zeros).  Mirrors util_invert_mat4x4, which 22.3's invert_matrix_general
// calls.
bool invertGeneral4x4(float out[16], const float in[16]) {
  float work[4][8];
  float* row[4] = {work[0], work[1], work[2], work[3]};
  for (int r = 0; r < 4; r++) {
    for (int c = 0; c < 4; c++) row[r][c] = at(in, r, c);
    for (int c = 4; c < 8; c++) row[r][c] = (c - 4 == r) ? 1.0f : 0.0f;
  }
  auto swapIfLarger = [&](int lo, int hi, int col) {
    // Bubble the larger |pivot| upwards one pair at a time, bottom first.
    if (std::fabs(row[hi][col]) > std::fabs(row[lo][col])) {
      float* t = row[hi];
      row[hi] = row[lo];
      row[lo] = t;
    }
  };

  // Column 0.
  swapIfLarger(2, 3, 0);
  swapIfLarger(1, 2, 0);
  swapIfLarger(0, 1, 0);
  if (row[0][0] == 0.0f) return false;
  {
    const float k1 = row[1][0] / row[0][0];
    const float k2 = row[2][0] / row[0][0];
    const float k3 = row[3][0] / row[0][0];
    for (int c = 1; c < 4; c++) {
      const float s = row[0][c];
      row[1][c] -= k1 * s;
      row[2][c] -= k2 * s;
      row[3][c] -= k3 * s;
    }
    for (int c = 4; c < 8; c++) {
      const float s = row[0][c];
      if (s != 0.0f) {
        row[1][c] -= k1 * s;
        row[2][c] -= k2 * s;
        row[3][c] -= k3 * s;
      }
    }
  }

  // Column 1.
  swapIfLarger(2, 3, 1);
  swapIfLarger(1, 2, 1);
  if (row[1][1] == 0.0f) return false;
  {
    const float k2 = row[2][1] / row[1][1];
    const float k3 = row[3][1] / row[1][1];
    for (int c = 2; c < 4; c++) {
      row[2][c] -= k2 * row[1][c];
      row[3][c] -= k3 * row[1][c];
    }
    for (int c = 4; c < 8; c++) {
      const float s = row[1][c];
      if (s != 0.0f) {
        row[2][c] -= k2 * s;
        row[3][c] -= k3 * s;
      }
    }
  }

  // Column 2 (no zero-skipping on this step).
  swapIfLarger(2, 3, 2);
  if (row[2][2] == 0.0f) return false;
  {
    const float k3 = row[3][2] / row[2][2];
    for (int c = 3; c < 8; c++) row[3][c] -= k3 * row[2][c];
  }
  if (row[3][3] == 0.0f) return false;

  // Back substitution: normalise the last row, then eliminate upwards.
  {
    const float s = 1.0f / row[3][3];
    for (int c = 4; c < 8; c++) row[3][c] *= s;
  }
  {
    const float k = row[2][3];
    const float s = 1.0f / row[2][2];
    for (int c = 4; c < 8; c++) row[2][c] = s * (row[2][c] - row[3][c] * k);
    const float k1 = row[1][3];
    for (int c = 4; c < 8; c++) row[1][c] -= row[3][c] * k1;
    const float k0 = row[0][3];
    for (int c = 4; c < 8; c++) row[0][c] -= row[3][c] * k0;
  }
  {
    const float k = row[1][2];
    const float s = 1.0f / row[1][1];
    for (int c = 4; c < 8; c++) row[1][c] = s * (row[1][c] - row[2][c] * k);
    const float k0 = row[0][2];
    for (int c = 4; c < 8; c++) row[0][c] -= row[2][c] * k0;
  }
  {
    const float k = row[0][1];
    const float s = 1.0f / row[0][0];
    for (int c = 4; c < 8; c++) row[0][c] = s * (row[0][c] - row[1][c] * k);
  }

  for (int r = 0; r < 4; r++)
    for (int c = 0; c < 4; c++) at(out, r, c) = row[r][c + 4];
  return true;
}

Matrix::Matrix() {
  std::memcpy(m, kIdentity, sizeof kIdentity);
  std::memcpy(inv, kIdentity, sizeof kIdentity);
}

// Keeps every geometry flag (including SINGULAR and GENERAL): only the dirty
// bits are dropped, so the next from-flags analysis still sees the old
// history.  Mirrors _math_matrix_set_identity.
void Matrix::setIdentity() {
  std::memcpy(m, kIdentity, sizeof kIdentity);
  std::memcpy(inv, kIdentity, sizeof kIdentity);
  type = MatrixType::Identity;
  flags &= ~(MAT_DIRTY_FLAGS | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE);
}

// A loaded matrix is unknown: force a from-scratch analysis
// (_math_matrix_loadf).  `type` and `inv` are left stale, as in Mesa.
void Matrix::loadf(const float src[16]) {
  std::memcpy(m, src, sizeof m);
  flags = MAT_FLAG_GENERAL | MAT_DIRTY;
}

// Always the full 4x4 product, and the right operand is treated as unknown
// (_math_matrix_mul_floats).
void Matrix::mulFloats(const float rhs[16]) {
  flags |= MAT_FLAG_GENERAL | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE |
           MAT_DIRTY_FLAGS;
  product4(m, m, rhs);
}

// Flags are merged *before* choosing the 3x4 or 4x4 product, so the product
// form depends on the operand's kind too (matrix_multf).
void Matrix::multiplyInPlace(const float rhs[16], uint32_t rhsFlags) {
  flags |= rhsFlags | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE;
  if (is3D())
    product34(m, m, rhs);
  else
    product4(m, m, rhs);
}

void Matrix::rotate(float angleDeg, float x, float y, float z) {
  // The radian conversion is done in double, then narrowed for sinf/cosf
  // (_math_matrix_rotate: sinf(angle * M_PI / 180.0)).
  const float rad = static_cast<float>(static_cast<double>(angleDeg) *
                                       3.14159265358979323846 / 180.0);
  const float s = sinf(rad);
  const float c = cosf(rad);

  float r[16];
  std::memcpy(r, kIdentity, sizeof kIdentity);
  bool axisAligned = false;

  // Exact axis-aligned fast paths: the axis length is ignored and only its
  // sign matters (_math_matrix_rotate).
  if (x == 0.0f) {
    if (y == 0.0f) {
      if (z != 0.0f) {
        axisAligned = true;
        at(r, 0, 0) = c;
        at(r, 1, 1) = c;
        if (z < 0.0f) {
          at(r, 0, 1) = s;
          at(r, 1, 0) = -s;
        } else {
          at(r, 0, 1) = -s;
          at(r, 1, 0) = s;
        }
      }
    } else if (z == 0.0f) {
      axisAligned = true;
      at(r, 0, 0) = c;
      at(r, 2, 2) = c;
      if (y < 0.0f) {
        at(r, 0, 2) = -s;
        at(r, 2, 0) = s;
      } else {
        at(r, 0, 2) = s;
        at(r, 2, 0) = -s;
      }
    }
  } else if (y == 0.0f && z == 0.0f) {
    axisAligned = true;
    at(r, 1, 1) = c;
    at(r, 2, 2) = c;
    if (x < 0.0f) {
      at(r, 1, 2) = s;
      at(r, 2, 1) = -s;
    } else {
      at(r, 1, 2) = -s;
      at(r, 2, 1) = s;
    }
  }

  if (!axisAligned) {
    const float mag = sqrtf(x * x + y * y + z * z);
    // Degenerate axis: silently no-op, flags untouched (_math_matrix_rotate).
    if (mag <= 1.0e-4f) return;
    x /= mag;
    y /= mag;
    z /= mag;
    const float xx = x * x, yy = y * y, zz = z * z;
    const float xy = x * y, yz = y * z, zx = z * x;
    const float xs = x * s, ys = y * s, zs = z * s;
    const float oneMinusC = 1.0f - c;
    at(r, 0, 0) = (oneMinusC * xx) + c;
    at(r, 0, 1) = (oneMinusC * xy) - zs;
    at(r, 0, 2) = (oneMinusC * zx) + ys;
    at(r, 1, 0) = (oneMinusC * xy) + zs;
    at(r, 1, 1) = (oneMinusC * yy) + c;
    at(r, 1, 2) = (oneMinusC * yz) - xs;
    at(r, 2, 0) = (oneMinusC * zx) - ys;
    at(r, 2, 1) = (oneMinusC * yz) + xs;
    at(r, 2, 2) = (oneMinusC * zz) + c;
  }
  multiplyInPlace(r, MAT_FLAG_ROTATION);
}

// Updates only column 3 in place, summing left to right then adding the old
// value last (_math_matrix_translate).
void Matrix::translate(float x, float y, float z) {
  for (int r = 0; r < 4; r++)
    m[12 + r] = m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r];
  flags |= MAT_FLAG_TRANSLATION | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE;
}

// Column scaling in place; "uniform" means all pairwise differences from x
// are under 1e-8 (_math_matrix_scale).
void Matrix::scale(float x, float y, float z) {
  for (int r = 0; r < 4; r++) {
    m[r] *= x;
    m[4 + r] *= y;
    m[8 + r] *= z;
  }
  if (std::fabs(x - y) < 1e-8f && std::fabs(x - z) < 1e-8f)
    flags |= MAT_FLAG_UNIFORM_SCALE;
  else
    flags |= MAT_FLAG_GENERAL_SCALE;
  flags |= MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE;
}

void Matrix::frustum(float left, float right, float bottom, float top,
                     float nearval, float farval) {
  // Operand order follows _math_matrix_frustum.
  const float x = (2.0f * nearval) / (right - left);
  const float y = (2.0f * nearval) / (top - bottom);
  const float a = (right + left) / (right - left);
  const float b = (top + bottom) / (top - bottom);
  const float c = -(farval + nearval) / (farval - nearval);
  const float d = -(2.0f * farval * nearval) / (farval - nearval);
  float f[16] = {};
  at(f, 0, 0) = x;
  at(f, 0, 2) = a;
  at(f, 1, 1) = y;
  at(f, 1, 2) = b;
  at(f, 2, 2) = c;
  at(f, 2, 3) = d;
  at(f, 3, 2) = -1.0f;
  multiplyInPlace(f, MAT_FLAG_PERSPECTIVE);
}

void orthoFloats(float out[16], float left, float right, float bottom,
                 float top, float nearval, float farval) {
  // Operand order follows _math_float_ortho.
  for (int i = 0; i < 16; i++) out[i] = 0.0f;
  at(out, 0, 0) = 2.0f / (right - left);
  at(out, 0, 3) = -(right + left) / (right - left);
  at(out, 1, 1) = 2.0f / (top - bottom);
  at(out, 1, 3) = -(top + bottom) / (top - bottom);
  at(out, 2, 2) = -2.0f / (farval - nearval);
  at(out, 2, 3) = -(farval + nearval) / (farval - nearval);
  at(out, 3, 3) = 1.0f;
}

// Ortho is classified as scale + translation, so it keeps 3x4 products
// (_math_matrix_ortho).
void Matrix::ortho(float left, float right, float bottom, float top,
                   float nearval, float farval) {
  float o[16];
  orthoFloats(o, left, right, bottom, top, nearval, farval);
  multiplyInPlace(o, MAT_FLAG_GENERAL_SCALE | MAT_FLAG_TRANSLATION);
}

// Classifies from the actual values; replaces all geometry flags
// (analyse_from_scratch).  Perspective-shaped matrices get type
// PERSPECTIVE but only the GENERAL flag.
void Matrix::analyseFromScratch() {
  uint32_t shape = 0;
  for (int i = 0; i < 16; i++)
    if (m[i] == 0.0f) shape |= Z(i);
  if (m[0] == 1.0f) shape |= O(0);
  if (m[5] == 1.0f) shape |= O(5);
  if (m[10] == 1.0f) shape |= O(10);
  if (m[15] == 1.0f) shape |= O(15);

  flags &= ~MAT_FLAGS_GEOMETRY;
  if ((shape & kNoTranslation) != kNoTranslation) flags |= MAT_FLAG_TRANSLATION;

  const float eps2 = sq(1e-6f);
  if (shape == kShapeIdentity) {
    type = MatrixType::Identity;
  } else if ((shape & kShape2DNoRot) == kShape2DNoRot) {
    type = MatrixType::NoRot2D;
    if ((shape & kNo2DScale) != kNo2DScale) flags |= MAT_FLAG_GENERAL_SCALE;
  } else if ((shape & kShape2D) == kShape2D) {
    const float mm = dot2(m, m);
    const float m4m4 = dot2(m + 4, m + 4);
    const float mm4 = dot2(m, m + 4);
    type = MatrixType::TwoD;
    if (sq(mm - 1) > eps2 || sq(m4m4 - 1) > eps2)
      flags |= MAT_FLAG_GENERAL_SCALE;
    if (sq(mm4) > eps2)
      flags |= MAT_FLAG_GENERAL_3D;
    else
      flags |= MAT_FLAG_ROTATION;
  } else if ((shape & kShape3DNoRot) == kShape3DNoRot) {
    type = MatrixType::NoRot3D;
    if (sq(m[0] - m[5]) < eps2 && sq(m[0] - m[10]) < eps2) {
      if (sq(m[0] - 1.0f) > eps2) flags |= MAT_FLAG_UNIFORM_SCALE;
    } else {
      flags |= MAT_FLAG_GENERAL_SCALE;
    }
  } else if ((shape & kShape3D) == kShape3D) {
    const float c1 = dot3(m, m);
    const float c2 = dot3(m + 4, m + 4);
    const float c3 = dot3(m + 8, m + 8);
    const float d1 = dot3(m, m + 4);
    type = MatrixType::ThreeD;
    if (sq(c1 - c2) < eps2 && sq(c1 - c3) < eps2) {
      if (sq(c1 - 1.0f) > eps2) flags |= MAT_FLAG_UNIFORM_SCALE;
    } else {
      flags |= MAT_FLAG_GENERAL_SCALE;
    }
    if (sq(d1) < eps2) {
      // Right-handed orthogonal basis: col0 x col1 must equal col2.
      float cp[3] = {m[1] * m[6] - m[2] * m[5], m[2] * m[4] - m[0] * m[6],
                     m[0] * m[5] - m[1] * m[4]};
      cp[0] = cp[0] - m[8];
      cp[1] = cp[1] - m[9];
      cp[2] = cp[2] - m[10];
      if (dot3(cp, cp) < eps2)
        flags |= MAT_FLAG_ROTATION;
      else
        flags |= MAT_FLAG_GENERAL_3D;
    } else {
      flags |= MAT_FLAG_GENERAL_3D;
    }
  } else if ((shape & kShapePerspective) == kShapePerspective &&
             m[11] == -1.0f) {
    type = MatrixType::Perspective;
    flags |= MAT_FLAG_GENERAL;
  } else {
    type = MatrixType::General;
    flags |= MAT_FLAG_GENERAL;
  }
}

// Trusts the accumulated flags and only peeks at a few entries
// (analyse_from_flags).
void Matrix::analyseFromFlags() {
  if (flagsWithin(0)) {
    type = MatrixType::Identity;
  } else if (flagsWithin(MAT_FLAG_TRANSLATION | MAT_FLAG_UNIFORM_SCALE |
                         MAT_FLAG_GENERAL_SCALE)) {
    type = (m[10] == 1.0f && m[14] == 0.0f) ? MatrixType::NoRot2D
                                            : MatrixType::NoRot3D;
  } else if (flagsWithin(MAT_FLAGS_3D)) {
    const bool flat = m[8] == 0.0f && m[9] == 0.0f && m[2] == 0.0f &&
                      m[6] == 0.0f && m[10] == 1.0f && m[14] == 0.0f;
    type = flat ? MatrixType::TwoD : MatrixType::ThreeD;
  } else if (m[4] == 0.0f && m[12] == 0.0f && m[1] == 0.0f && m[13] == 0.0f &&
             m[2] == 0.0f && m[6] == 0.0f && m[3] == 0.0f && m[7] == 0.0f &&
             m[11] == -1.0f && m[15] == 0.0f) {
    type = MatrixType::Perspective;
  } else {
    type = MatrixType::General;
  }
}

// Dispatch on type; PERSPECTIVE uses the general inverse because Mesa's
// dedicated one is disabled, MATRIX_2D uses the 3D one.  A failure sets
// SINGULAR and loads identity (matrix_invert / inv_mat_tab).
bool Matrix::invert() {
  bool ok = false;
  switch (type) {
    case MatrixType::General:
    case MatrixType::Perspective:
      ok = invertGeneral4x4(inv, m);
      break;
    case MatrixType::Identity:
      std::memcpy(inv, kIdentity, sizeof kIdentity);
      ok = true;
      break;
    case MatrixType::NoRot3D:
      ok = invertNoRot3D(*this);
      break;
    case MatrixType::TwoD:
    case MatrixType::ThreeD:
      ok = invertAffine(*this);
      break;
    case MatrixType::NoRot2D:
      ok = invertNoRot2D(*this);
      break;
  }
  if (ok) {
    flags &= ~MAT_FLAG_SINGULAR;
  } else {
    flags |= MAT_FLAG_SINGULAR;
    std::memcpy(inv, kIdentity, sizeof kIdentity);
  }
  return ok;
}

// Scratch analysis only when DIRTY_FLAGS is set (i.e. after loadf or
// mulFloats); the inverse is recomputed only when DIRTY_INVERSE is set
// (_math_matrix_analyse).
void Matrix::analyse() {
  if (flags & MAT_DIRTY_TYPE) {
    if (flags & MAT_DIRTY_FLAGS)
      analyseFromScratch();
    else
      analyseFromFlags();
  }
  if (flags & MAT_DIRTY_INVERSE) {
    invert();
    flags &= ~MAT_DIRTY_INVERSE;
  }
  flags &= ~(MAT_DIRTY_FLAGS | MAT_DIRTY_TYPE);
}

std::string Matrix::to_string() const {
  std::string s;
  char buf[160];
  std::snprintf(buf, sizeof buf, "Matrix type: %s, flags: 0x%x\n",
                matrixTypeName(type), flags);
  s += buf;
  auto dump = [&](const float* a) {
    for (int r = 0; r < 4; r++) {
      std::snprintf(buf, sizeof buf, "  %.9g %.9g %.9g %.9g\n", a[r],
                    a[4 + r], a[8 + r], a[12 + r]);
      s += buf;
    }
  };
  dump(m);
  s += "Inverse:\n";
  dump(inv);
  return s;
}

// Flags are simply OR-ed, including any dirty bits of the operands
// (_math_matrix_mul_matrix).
Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix d;
  d.flags = a.flags | b.flags | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE;
  if (d.is3D())
    product34(d.m, a.m, b.m);
  else
    product4(d.m, a.m, b.m);
  return d;
}

void transformPoint(float q[4], const float mat[16], const float p[4]) {
  for (int r = 0; r < 4; r++)
    q[r] = mat[r] * p[0] + mat[4 + r] * p[1] + mat[8 + r] * p[2] +
           mat[12 + r] * p[3];
}

void transformNormal(float to[3], const float n[3], const float mat[16]) {
  // Results are computed from copies so `to` may alias `n`.
  const float n0 = n[0], n1 = n[1], n2 = n[2];
  to[0] = n0 * mat[0] + n1 * mat[1] + n2 * mat[2];
  to[1] = n0 * mat[4] + n1 * mat[5] + n2 * mat[6];
  to[2] = n0 * mat[8] + n1 * mat[9] + n2 * mat[10];
}

void transformDirection(float to[3], const float d[3], const float mat[16]) {
  const float d0 = d[0], d1 = d[1], d2 = d[2];
  to[0] = d0 * mat[0] + d1 * mat[4] + d2 * mat[8];
  to[1] = d0 * mat[1] + d1 * mat[5] + d2 * mat[9];
  to[2] = d0 * mat[2] + d1 * mat[6] + d2 * mat[10];
}

void transformVector(float u[4], const float v[4], const float mat[16]) {
  // Mesa reads v into locals first, so in-place use is allowed.
  const float v0 = v[0], v1 = v[1], v2 = v[2], v3 = v[3];
  for (int c = 0; c < 4; c++)
    u[c] = v0 * mat[c * 4 + 0] + v1 * mat[c * 4 + 1] + v2 * mat[c * 4 + 2] +
           v3 * mat[c * 4 + 3];
}

namespace {
// Squared length of the third row of the inverse, with the degenerate case
// mapped to 1 (update_modelview_scale in light.c).
float invRow2LengthSq(const Matrix& mv) {
  const float* n = mv.inv;
  float f = n[2] * n[2] + n[6] * n[6] + n[10] * n[10];
  if (f < 1e-12f) f = 1.0f;
  return f;
}
}  // namespace

float modelViewInvScale(const Matrix& mv, bool eyeSpace) {
  if (mv.isLengthPreserving()) return 1.0f;
  const float f = invRow2LengthSq(mv);
  return eyeSpace ? 1.0f / sqrtf(f) : sqrtf(f);
}

float modelViewInvScaleEyespace(const Matrix& mv) {
  if (mv.isLengthPreserving()) return 1.0f;
  return 1.0f / sqrtf(invRow2LengthSq(mv));
}

// ---------------- API layer ----------------

uint32_t apiLoadIdentity(Matrix& top) {
  top.setIdentity();
  return kNoError;
}

// Loading the bytes already present is a complete no-op: the flags (even a
// stale GENERAL or dirty bits) stay as they were (_mesa_load_matrix's memcmp).
uint32_t apiLoadMatrixf(Matrix& top, const float* m) {
  if (!m) return kNoError;
  if (std::memcmp(m, top.m, 16 * sizeof(float)) != 0) top.loadf(m);
  return kNoError;
}

// Elementwise (GLfloat) casts, then the float path (_mesa_LoadMatrixd).
uint32_t apiLoadMatrixd(Matrix& top, const double* m) {
  if (!m) return kNoError;
  float f[16];
  for (int i = 0; i < 16; i++) f[i] = static_cast<float>(m[i]);
  return apiLoadMatrixf(top, f);
}

uint32_t apiLoadTransposeMatrixf(Matrix& top, const float* m) {
  if (!m) return kNoError;
  float t[16];
  for (int r = 0; r < 4; r++)
    for (int c = 0; c < 4; c++) t[c * 4 + r] = m[r * 4 + c];
  return apiLoadMatrixf(top, t);
}

// Transposes while narrowing to float (_math_transposefd).
uint32_t apiLoadTransposeMatrixd(Matrix& top, const double* m) {
  if (!m) return kNoError;
  float t[16];
  for (int r = 0; r < 4; r++)
    for (int c = 0; c < 4; c++) t[c * 4 + r] = static_cast<float>(m[r * 4 + c]);
  return apiLoadMatrixf(top, t);
}

// A byte-exact identity argument is skipped (so -0.0 entries are *not*
// skipped); anything else goes through the full 4x4 product and marks the
// matrix GENERAL (matrix_mult in main/matrix.c).
uint32_t apiMultMatrixf(Matrix& top, const float* m) {
  if (!m || std::memcmp(m, kIdentity, sizeof kIdentity) == 0) return kNoError;
  top.mulFloats(m);
  return kNoError;
}

uint32_t apiMultMatrixd(Matrix& top, const double* m) {
  if (!m) return kNoError;
  float f[16];
  for (int i = 0; i < 16; i++) f[i] = static_cast<float>(m[i]);
  return apiMultMatrixf(top, f);
}

uint32_t apiMultTransposeMatrixf(Matrix& top, const float* m) {
  if (!m) return kNoError;
  float t[16];
  for (int r = 0; r < 4; r++)
    for (int c = 0; c < 4; c++) t[c * 4 + r] = m[r * 4 + c];
  return apiMultMatrixf(top, t);
}

uint32_t apiMultTransposeMatrixd(Matrix& top, const double* m) {
  if (!m) return kNoError;
  float t[16];
  for (int r = 0; r < 4; r++)
    for (int c = 0; c < 4; c++) t[c * 4 + r] = static_cast<float>(m[r * 4 + c]);
  return apiMultMatrixf(top, t);
}

// A zero angle (either sign) is skipped before any flag changes
// (matrix_rotate in main/matrix.c).
uint32_t apiRotatef(Matrix& top, float angle, float x, float y, float z) {
  if (angle != 0.0f) top.rotate(angle, x, y, z);
  return kNoError;
}

uint32_t apiRotated(Matrix& top, double angle, double x, double y, double z) {
  return apiRotatef(top, static_cast<float>(angle), static_cast<float>(x),
                    static_cast<float>(y), static_cast<float>(z));
}

// Never skipped, even for (0,0,0) (_mesa_Translatef).
uint32_t apiTranslatef(Matrix& top, float x, float y, float z) {
  top.translate(x, y, z);
  return kNoError;
}

uint32_t apiTranslated(Matrix& top, double x, double y, double z) {
  return apiTranslatef(top, static_cast<float>(x), static_cast<float>(y),
                       static_cast<float>(z));
}

// Never skipped, even for (1,1,1), and zero scales are accepted (_mesa_Scalef).
uint32_t apiScalef(Matrix& top, float x, float y, float z) {
  top.scale(x, y, z);
  return kNoError;
}

uint32_t apiScaled(Matrix& top, double x, double y, double z) {
  return apiScalef(top, static_cast<float>(x), static_cast<float>(y),
                   static_cast<float>(z));
}

// Arguments are narrowed to float before validation, so values that differ
// only in double precision (or tiny positive near values that underflow to
// 0.0f) are rejected (_mesa_Frustum -> matrix_frustum).
uint32_t apiFrustum(Matrix& top, double left, double right, double bottom,
                    double top_, double nearval, double farval) {
  const float l = static_cast<float>(left), r = static_cast<float>(right);
  const float b = static_cast<float>(bottom), t = static_cast<float>(top_);
  const float n = static_cast<float>(nearval), f = static_cast<float>(farval);
  if (n <= 0.0f || f <= 0.0f || n == f || l == r || t == b)
    return kInvalidValue;
  top.frustum(l, r, b, t, n, f);
  return kNoError;
}

// Same narrowing-before-validation as glFrustum; negative near/far allowed
// (_mesa_Ortho -> matrix_ortho).
uint32_t apiOrtho(Matrix& top, double left, double right, double bottom,
                  double top_, double nearval, double farval) {
  const float l = static_cast<float>(left), r = static_cast<float>(right);
  const float b = static_cast<float>(bottom), t = static_cast<float>(top_);
  const float n = static_cast<float>(nearval), f = static_cast<float>(farval);
  if (l == r || b == t || n == f) return kInvalidValue;
  top.ortho(l, r, b, t, n, f);
  return kNoError;
}

// _math_matrix_push_copy analyses the source only when something is dirty.
void pushAnalyse(Matrix& top) {
  if (top.isDirty()) top.analyse();
}

}  // namespace glff
