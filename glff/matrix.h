// glff: 4x4 transformation matrix with the exact float behaviour of
// Mesa 22.3's fixed-function matrix code (src/mesa/math/m_matrix.c for the
// arithmetic, src/mesa/main/matrix.c for the GL entry points).
//
// Bit-exactness depends on building with -ffp-contract=off and without
// -ffast-math: every expression below is written in the evaluation order
// Mesa uses, and a fused multiply-add would change the rounding.
#pragma once

#include <cstdint>
#include <string>

namespace glff {

// Geometry bits describe what kind of transforms have been accumulated; the
// dirty bits say what must be recomputed by analyse().  Values are Mesa's.
inline constexpr uint32_t MAT_FLAG_IDENTITY = 0x0;  // absence of all others
inline constexpr uint32_t MAT_FLAG_GENERAL = 0x1;
inline constexpr uint32_t MAT_FLAG_ROTATION = 0x2;
inline constexpr uint32_t MAT_FLAG_TRANSLATION = 0x4;
inline constexpr uint32_t MAT_FLAG_UNIFORM_SCALE = 0x8;
inline constexpr uint32_t MAT_FLAG_GENERAL_SCALE = 0x10;
inline constexpr uint32_t MAT_FLAG_GENERAL_3D = 0x20;
inline constexpr uint32_t MAT_FLAG_PERSPECTIVE = 0x40;
inline constexpr uint32_t MAT_FLAG_SINGULAR = 0x80;
inline constexpr uint32_t MAT_DIRTY_TYPE = 0x100;
inline constexpr uint32_t MAT_DIRTY_FLAGS = 0x200;
inline constexpr uint32_t MAT_DIRTY_INVERSE = 0x400;

inline constexpr uint32_t MAT_FLAGS_ANGLE_PRESERVING =
    MAT_FLAG_ROTATION | MAT_FLAG_TRANSLATION | MAT_FLAG_UNIFORM_SCALE;
inline constexpr uint32_t MAT_FLAGS_GEOMETRY =
    MAT_FLAG_GENERAL | MAT_FLAG_ROTATION | MAT_FLAG_TRANSLATION |
    MAT_FLAG_UNIFORM_SCALE | MAT_FLAG_GENERAL_SCALE | MAT_FLAG_GENERAL_3D |
    MAT_FLAG_PERSPECTIVE | MAT_FLAG_SINGULAR;
inline constexpr uint32_t MAT_FLAGS_LENGTH_PRESERVING =
    MAT_FLAG_ROTATION | MAT_FLAG_TRANSLATION;
inline constexpr uint32_t MAT_FLAGS_3D =
    MAT_FLAG_ROTATION | MAT_FLAG_TRANSLATION | MAT_FLAG_UNIFORM_SCALE |
    MAT_FLAG_GENERAL_SCALE | MAT_FLAG_GENERAL_3D;
inline constexpr uint32_t MAT_DIRTY =
    MAT_DIRTY_TYPE | MAT_DIRTY_FLAGS | MAT_DIRTY_INVERSE;

// Same numbering as Mesa's enum GLmatrixtype (it indexes the inverse table).
enum class MatrixType : uint32_t {
  General = 0,
  Identity = 1,
  NoRot3D = 2,
  Perspective = 3,
  TwoD = 4,
  NoRot2D = 5,
  ThreeD = 6,
};

const char* matrixTypeName(MatrixType t);

// GL error codes returned by the api* functions (0 = GL_NO_ERROR).
inline constexpr uint32_t kNoError = 0;
inline constexpr uint32_t kInvalidValue = 0x0501;

struct Matrix {
  float m[16];    // column-major: m[col*4 + row]
  float inv[16];  // valid only when MAT_DIRTY_INVERSE is clear
  uint32_t flags = 0;
  MatrixType type = MatrixType::Identity;

  // Identity, no flags (_math_matrix_ctr).
  Matrix();

  // True when every geometry flag set lies inside `mask`
  // (Mesa's TEST_MAT_FLAGS).
  bool flagsWithin(uint32_t mask) const {
    return (MAT_FLAGS_GEOMETRY & ~mask & flags) == 0;
  }
  // Whether products may use the 3x4 shortcut (TEST_MAT_FLAGS(.., MAT_FLAGS_3D)).
  bool is3D() const { return flagsWithin(MAT_FLAGS_3D); }

  // ---- math layer (src/mesa/math/m_matrix.c) ----
  void setIdentity();
  void loadf(const float src[16]);
  void mulFloats(const float rhs[16]);
  void rotate(float angleDeg, float x, float y, float z);
  void translate(float x, float y, float z);
  void scale(float x, float y, float z);
  void frustum(float left, float right, float bottom, float top,
               float nearval, float farval);
  void ortho(float left, float right, float bottom, float top,
             float nearval, float farval);
  // Recomputes type (from flags or from scratch) and, if dirty, the inverse.
  void analyse();

  bool isLengthPreserving() const {
    return flagsWithin(MAT_FLAGS_LENGTH_PRESERVING);
  }
  bool isGeneralScale() const { return (flags & MAT_FLAG_GENERAL_SCALE) != 0; }
  bool isDirty() const { return (flags & MAT_DIRTY) != 0; }

  std::string to_string() const;

 private:
  void multiplyInPlace(const float rhs[16], uint32_t rhsFlags);
  void analyseFromScratch();
  void analyseFromFlags();
  bool invert();
};

// a * b with the flags of _math_matrix_mul_matrix.  Mesa leaves the
// destination's `inv` and `type` stale (only marked dirty); here the result
// starts from a default Matrix, so they are identity / Identity.
Matrix multiply(const Matrix& a, const Matrix& b);

// The 4x4 Gauss-Jordan inverse Mesa uses for general matrices
// (util_invert_mat4x4).  Returns false, leaving `out` untouched, if singular.
bool invertGeneral4x4(float out[16], const float in[16]);

// Builds the ortho matrix alone (_math_float_ortho).
void orthoFloats(float out[16], float left, float right, float bottom,
                 float top, float nearval, float farval);

// ---- vector helpers with Mesa's summation order ----
// q = M * p, full 4x4 (TRANSFORM_POINT).
void transformPoint(float q[4], const float mat[16], const float p[4]);
// Row vector n times the upper 3x3 (TRANSFORM_NORMAL); light.c passes
// either m or inv depending on the caller.
void transformNormal(float to[3], const float n[3], const float mat[16]);
// Upper 3x3 times column vector d (TRANSFORM_DIRECTION).
void transformDirection(float to[3], const float d[3], const float mat[16]);
// Row vector v times the full matrix (_mesa_transform_vector); used for
// clip planes / eye planes with the inverse modelview.
void transformVector(float u[4], const float v[4], const float mat[16]);

// light.c update_modelview_scale: ctx->_ModelViewInvScale, where eyeSpace is
// ctx->_NeedEyeCoords.  `mv` must be analysed (flags and inv up to date).
float modelViewInvScale(const Matrix& mv, bool eyeSpace);
// ctx->_ModelViewInvScaleEyespace (same formula, always the eye-space form).
float modelViewInvScaleEyespace(const Matrix& mv);

// ---- GL entry points acting on the top of a matrix stack ----
// (src/mesa/main/matrix.c).  Each returns the GL error it raises.
//
// Double variants: Mesa converts every GLdouble argument (and every matrix
// element) to GLfloat first and then runs the float path; glFrustum/glOrtho
// also cast to float *before* their error checks.
uint32_t apiLoadIdentity(Matrix& top);
uint32_t apiLoadMatrixf(Matrix& top, const float* m);
uint32_t apiLoadMatrixd(Matrix& top, const double* m);
uint32_t apiLoadTransposeMatrixf(Matrix& top, const float* m);
uint32_t apiLoadTransposeMatrixd(Matrix& top, const double* m);
uint32_t apiMultMatrixf(Matrix& top, const float* m);
uint32_t apiMultMatrixd(Matrix& top, const double* m);
uint32_t apiMultTransposeMatrixf(Matrix& top, const float* m);
uint32_t apiMultTransposeMatrixd(Matrix& top, const double* m);
uint32_t apiRotatef(Matrix& top, float angle, float x, float y, float z);
uint32_t apiRotated(Matrix& top, double angle, double x, double y, double z);
uint32_t apiTranslatef(Matrix& top, float x, float y, float z);
uint32_t apiTranslated(Matrix& top, double x, double y, double z);
uint32_t apiScalef(Matrix& top, float x, float y, float z);
uint32_t apiScaled(Matrix& top, double x, double y, double z);
uint32_t apiFrustum(Matrix& top, double left, double right, double bottom,
                    double top_, double nearval, double farval);
uint32_t apiOrtho(Matrix& top, double left, double right, double bottom,
                  double top_, double nearval, double farval);

// What glPushMatrix does to the matrix being pushed: it is analysed first
// if dirty (_math_matrix_push_copy), and the new top is a copy of it.  A
// Push immediately followed by Pop therefore leaves an analysed matrix.
void pushAnalyse(Matrix& top);

}  // namespace glff
