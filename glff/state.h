// The GL state glff keeps, in the GL 1.5 specification's terms (tables 6.5-6.13), and the batch of
// vertices waiting to be drawn. Everything derived from it lives in DerivedState (validate.cpp).
#pragma once

#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "stage_arrays.h"

#include "matrix.h"

namespace glff {

constexpr int kMaxLights = 8;
// Mesa's stack depths (src/mesa/main/config.h: MAX_MODELVIEW_STACK_DEPTH, MAX_PROJECTION_STACK_DEPTH,
// MAX_TEXTURE_STACK_DEPTH).
constexpr int kModelviewStackDepth = 32;
constexpr int kProjectionStackDepth = 32;
constexpr int kTextureStackDepth = 10;

using Vec3 = std::array<float, 3>;
using Vec4 = std::array<float, 4>;

// One light source, as glLight stores it (GL 1.5 table 6.10). Position and spot direction are kept
// in eye coordinates: transformed by the modelview current at the glLight call.
struct LightSource {
  bool enabled = false;
  Vec4 ambient{0, 0, 0, 1};
  Vec4 diffuse{0, 0, 0, 1};   // light 0 starts white (set in the Context constructor)
  Vec4 specular{0, 0, 0, 1};  // likewise
  Vec4 eyePosition{0, 0, 1, 0};
  Vec3 spotDirection{0, 0, -1};
  float spotExponent = 0;
  float spotCutoff = 180;
  float cosCutoff = 0;  // Mesa clamps cos(180°) = -1 to 0 (light.c init_light); unused while cutoff is 180
  float constantAttenuation = 1;
  float linearAttenuation = 0;
  float quadraticAttenuation = 0;

  bool positional() const { return eyePosition[3] != 0.0f; }
  bool spot() const { return spotCutoff != 180.0f; }
  // Mesa's key bit light_attenuated: anything but (1, 0, 0).
  bool attenuated() const {
    return constantAttenuation != 1.0f || linearAttenuation != 0.0f || quadraticAttenuation != 0.0f;
  }
};

struct Material {
  Vec4 ambient{0.2f, 0.2f, 0.2f, 1};
  Vec4 diffuse{0.8f, 0.8f, 0.8f, 1};
  Vec4 specular{0, 0, 0, 1};
  Vec4 emission{0, 0, 0, 1};
  float shininess = 0;
  // The rest of Mesa's four-float shininess attribute: (0, 0, 0) at first, (0, 0, 1) once a
  // glMaterial has set it (init_material, COPY_CLEAN_4V); it decides whether a copy changes it.
  std::array<float, 3> shininessRest{0, 0, 0};
  Vec4 indexes{0, 1, 1, 0};  // GL_COLOR_INDEXES: stored, colour-index mode does not exist

  // Property p in the order of the per-vertex material attributes (0 ambient, 1 diffuse,
  // 2 specular, 3 emission, 4 shininess, 5 colour indexes), as the four floats of its attribute.
  Vec4 property(int p) const {
    switch (p) {
      case 0: return ambient;
      case 1: return diffuse;
      case 2: return specular;
      case 3: return emission;
      case 4: return Vec4{shininess, shininessRest[0], shininessRest[1], shininessRest[2]};
      default: return indexes;
    }
  }
  void setProperty(int p, const float* v) {
    Vec4* dst = p == 0 ? &ambient : p == 1 ? &diffuse : p == 2 ? &specular : p == 3 ? &emission : p == 5 ? &indexes : nullptr;
    if (dst) {
      std::copy(v, v + 4, dst->begin());
    } else {
      shininess = v[0];
      std::copy(v + 1, v + 4, shininessRest.begin());
    }
  }
};

struct LightModel {
  Vec4 ambient{0.2f, 0.2f, 0.2f, 1};
  bool localViewer = false;
  bool twoSide = false;
  GLenum colorControl = GL_SINGLE_COLOR;
};

// Material properties of one face, as bit masks (colour-material tracking, per-vertex materials).
enum MaterialBit : unsigned {
  kMatAmbient = 1,
  kMatDiffuse = 2,
  kMatSpecular = 4,
  kMatEmission = 8,
  kMatShininess = 16,
};

// The vertex attributes a draw can give per vertex (Mesa's vertex format: which attributes the
// vertex buffer holds; the others are constants from the current state). Material attribute i in
// Mesa's MAT_ATTRIB order (2 * property + face, properties ambient, diffuse, specular, emission,
// shininess) is bit kAttribMaterial0 << i.
enum VertexAttribBit : unsigned {
  kAttribNormal = 1u << 0,
  kAttribColor = 1u << 1,
  kAttribSecondary = 1u << 2,
  kAttribEdge = 1u << 3,
  kAttribFog = 1u << 4,
  kAttribMaterial0 = 1u << 5,
  kAttribTex0 = 1u << 15,  // texture coordinates of unit 0 (after the ten material bits)
};
constexpr int kMaterialAttribs = 10;
constexpr unsigned kAttribMaterials = ((1u << kMaterialAttribs) - 1) * kAttribMaterial0;

struct Lighting {
  bool enabled = false;
  std::array<LightSource, kMaxLights> lights;
  LightModel model;
  std::array<Material, 2> material;  // [0] front, [1] back
  bool colorMaterialEnabled = false;
  GLenum colorMaterialFace = GL_FRONT_AND_BACK;
  GLenum colorMaterialMode = GL_AMBIENT_AND_DIFFUSE;
  GLenum shadeModel = GL_SMOOTH;
  bool normalize = false;
  bool rescaleNormal = false;
  // The attributes colour material replaces, per face (bits of MaterialBit); 0 when disabled.
  std::array<unsigned, 2> trackedMask() const;
};

// llvmpipe's MAX_VIEWPORT_DIMS.
constexpr int kMaxViewportDim = 16384;

struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;
  double nearVal = 0.0, farVal = 1.0;
  bool operator==(const Viewport&) const = default;
  // The rectangle as Mesa stores it (clamp_viewport in main/viewport.c), for glViewport and for
  // the window size at the first MakeCurrent alike: the size clamped to MAX_VIEWPORT_DIMS and, as
  // llvmpipe exposes ARB_viewport_array, the origin to the viewport bounds [-32768, 32767]. The
  // bounds also keep window coordinates inside the rasterizer's fixed point.
  void setRect(int rx, int ry, int rwidth, int rheight) {
    x = rx < -32768 ? -32768 : rx > 32767 ? 32767 : rx;
    y = ry < -32768 ? -32768 : ry > 32767 ? 32767 : ry;
    width = rwidth < kMaxViewportDim ? rwidth : kMaxViewportDim;
    height = rheight < kMaxViewportDim ? rheight : kMaxViewportDim;
  }
};

struct Polygon {
  bool cullEnabled = false;
  GLenum cullFace = GL_BACK;
  GLenum frontFace = GL_CCW;
  GLenum modeFront = GL_FILL;
  GLenum modeBack = GL_FILL;
  // glPolygonOffset and its three enables (GL 1.5 section 3.5.5, table 6.13).
  float offsetFactor = 0;
  float offsetUnits = 0;
  bool offsetFill = false, offsetLine = false, offsetPoint = false;
  bool anyOffset() const { return offsetFill || offsetLine || offsetPoint; }
  bool stipple = false;  // GL_POLYGON_STIPPLE (Mesa keeps it in the polygon group)
  bool operator==(const Polygon&) const = default;
};

// glLineStipple and GL_LINE_STIPPLE (GL 1.5 section 3.4.2, table 6.11): the factor is kept clamped
// to [1, 256] (main/lines.c).
struct LineStipple {
  bool enabled = false;
  GLint factor = 1;
  GLushort pattern = 0xffff;
  bool operator==(const LineStipple&) const = default;
};

// glPolygonStipple's pattern: 32 rows from the bottom of the window, bit 31 the leftmost pixel
// (Mesa's ctx->PolygonStipple, all ones at first).
using StipplePattern = std::array<uint32_t, 32>;

// Fog (GL 1.5 section 3.10, table 6.12), with NV_fog_distance's mode, which Mesa accepts too.
struct Fog {
  bool enabled = false;
  GLenum mode = GL_EXP;
  // Clamped to [0, 1] when set. Mesa also keeps the unclamped value, but OSMesa's framebuffers all
  // count as fixed-point (_AllColorBuffersFixedPoint), so only the clamped one is ever used or read.
  Vec4 color{0, 0, 0, 0};
  float density = 1;
  float start = 0;
  float end = 1;
  float index = 0;  // GL_FOG_INDEX: stored, colour-index mode does not exist
  GLenum coordSource = GL_FRAGMENT_DEPTH;
  GLenum distanceMode = GL_EYE_PLANE_ABSOLUTE_NV;
  bool operator==(const Fog&) const = default;
};

// glHint targets (GL 1.5 table 6.29); llvmpipe acts on none of them.
struct Hints {
  GLenum perspectiveCorrection = GL_DONT_CARE;
  GLenum pointSmooth = GL_DONT_CARE;
  GLenum lineSmooth = GL_DONT_CARE;
  GLenum polygonSmooth = GL_DONT_CARE;
  GLenum fog = GL_DONT_CARE;
  GLenum generateMipmap = GL_DONT_CARE;
  GLenum textureCompression = GL_DONT_CARE;
  bool operator==(const Hints&) const = default;
};

struct DepthState {
  bool test = false;
  GLenum func = GL_LESS;
  bool writeMask = true;
  double clear = 1.0;
  bool operator==(const DepthState&) const = default;
};

struct Scissor {
  bool enabled = false;
  int x = 0, y = 0, width = 0, height = 0;
  bool operator==(const Scissor&) const = default;
};

// Blending, the alpha test and the colour mask (GL 1.5 sections 4.1.3, 4.1.8, 4.2.2).
struct ColorOps {
  bool blend = false;
  GLenum srcRGB = GL_ONE, dstRGB = GL_ZERO, srcAlpha = GL_ONE, dstAlpha = GL_ZERO;
  GLenum equationRGB = GL_FUNC_ADD, equationAlpha = GL_FUNC_ADD;
  Vec4 blendColor{0, 0, 0, 0};
  bool alphaTest = false;
  GLenum alphaFunc = GL_ALWAYS;
  float alphaRef = 0;
  float alphaRefUnclamped = 0;
  std::array<bool, 4> colorMask{true, true, true, true};
  bool operator==(const ColorOps&) const = default;
};

struct MatrixStack {
  std::vector<Matrix> stack;  // stack.back() is the top
  int maxDepth = 0;
  Matrix& top() { return stack.back(); }
  const Matrix& top() const { return stack.back(); }
};

// The current vertex attributes (GL 1.5 table 6.5).
struct Current {
  Vec4 color{1, 1, 1, 1};
  Vec4 secondaryColor{0, 0, 0, 1};
  Vec3 normal{0, 0, 1};
  float fogCoord = 0;
  bool edgeFlag = true;
  Vec4 texCoord{0, 0, 0, 1};  // unit 0
  bool operator==(const Current&) const = default;
};

// Vertices between glBegin and glEnd (and consecutive glBegin/glEnd blocks that Mesa's vbo module
// merges into one draw) in structure-of-arrays form: one array per attribute, so that the transform
// and lighting stages run over whole batches.
struct Primitive {
  GLenum mode;
  uint32_t start;
  uint32_t count;
  // From glDrawElements/glDrawRangeElements: llvmpipe splits such quads on the 1-3 diagonal and
  // cuts long draws into 1024-vertex segments (draw_pt_vsplit.c), not 4096.
  bool indexed = false;
  // vbo's markers: the primitive starts at its glBegin and ends at its glEnd, rather than going on
  // from or into another vertex buffer (vbo_exec_wrap_buffers).
  bool begin = true, end = true;
};

struct VertexBatch {
  StageArray<float> x, y, z, w;     // object position
  StageArray<float> nx, ny, nz;     // object normal
  StageArray<float> r, g, b, a;     // primary colour
  StageArray<float> sr, sg, sb;     // secondary colour
  StageArray<float> fog;            // fog coordinate (glFogCoord)
  StageArray<uint8_t> edge;         // edge flag
  // Texture coordinates of unit 0, only while they vary per vertex (kAttribTex0 in the draw's
  // per-vertex attributes); otherwise the draw takes the current ones (Current::texCoord).
  StageArray<float> s0, t0, r0, q0;
  // The array element of each vertex of an indexed array draw (glDrawElements), which the draw
  // module's vertex cache shares vertices by (pipeline.cpp); empty for other draws.
  StageArray<uint32_t> element;
  // An indexed draw fetches, transforms and lights each array element once: the batch's vertices
  // are the distinct elements, and position k of the primitive stream (what Primitive::start and
  // count count) is batch vertex ref[k]. Empty: position k is vertex k. Lighting is a function of
  // the element alone within one draw, so the bits are those of lighting every position.
  StageArray<uint32_t> ref;
  // Per-vertex material attributes (glMaterial between vertices), for the material bits of
  // ContextImpl::perVertexAttribs; [attribute][component][vertex].
  std::array<std::array<StageArray<float>, 4>, kMaterialAttribs> mat;
  std::vector<Primitive> prims;
  uint32_t size() const { return static_cast<uint32_t>(x.size()); }
  // Positions of the primitive stream.
  uint32_t streamSize() const { return ref.empty() ? size() : static_cast<uint32_t>(ref.size()); }
  void clear();
  void reserve(size_t n);
};

}  // namespace glff
