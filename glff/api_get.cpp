// glGetBooleanv/GetIntegerv/GetFloatv/GetDoublev for the state glff keeps, glGetLightiv and
// glGetMaterialiv. Each pname has the storage type Mesa 22.3 gives it (main/get_hash_params.py),
// because the conversions between the four queries depend on it (main/get.c):
//   Float   (TYPE_FLOAT):  to integer by lroundf            viewport, point size, line width
//   FloatN  (TYPE_FLOATN): to integer by FLOAT_TO_INT       colours, the current normal
//   Matrix  (TYPE_MATRIX): to integer by FLOAT_TO_INT too   (Mesa's choice, not the spec's)
//   DoubleN (TYPE_DOUBLEN): like FloatN, kept in double     depth range (stored as float), clear depth
//   Int, Enum, Bool: exact; to boolean by != 0.
// FLOAT_TO_INT(x) is (GLint)(2147483647.0 * x), which on x86 gives INT_MIN out of range.
// A valid pname glff does not track records GL_INVALID_ENUM and warns once, naming it.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "client_arrays.h"
#include "context_impl.h"
#include "mesa_rules.h"

namespace glff {

namespace {

enum class Kind { Bool, Int, Enum, Float, FloatN, Matrix, DoubleN };

struct Value {
  Kind kind = Kind::Int;
  int n = 0;
  double v[16] = {};
  void set(Kind k, std::initializer_list<double> vals) {
    kind = k;
    n = 0;
    for (double d : vals) v[n++] = d;
  }
};

// x86 truncation of a double to int32 (cvttsd2si): INT_MIN when out of range or NaN.
int32_t truncToInt(double d) {
  if (!(d > -2147483649.0 && d < 2147483648.0)) return INT32_MIN;
  return static_cast<int32_t>(d);
}
int32_t floatToIntN(double x) { return truncToInt(2147483647.0 * x); }
// lroundf, then the long's low 32 bits (Mesa assigns the long to a GLint); lroundf of NaN or an
// out-of-range value is LONG_MIN on glibc x86-64, whose low bits are 0.
int32_t lroundToInt(float f) {
  if (!(std::fabs(f) < 9.2233720368547758e18f)) return 0;
  return static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>(std::lroundf(f))));
}

// (double)(float)d. Through a volatile: GCC 12's SLP vectorizer drops the float rounding of a pair
// of such conversions at -O2 (seen with {(float)a, (float)b} into doubles).
double roundToFloat(double d) {
  volatile float f = static_cast<float>(d);
  return f;
}

void matrixValue(Value& out, const Matrix& m, bool transpose) {
  out.kind = Kind::Matrix;
  out.n = 16;
  for (int i = 0; i < 16; ++i) out.v[i] = transpose ? m.m[(i % 4) * 4 + i / 4] : m.m[i];
}

// The vertex array pnames (GL 1.5 table 6.6-6.8); strides are GLshort in Mesa.
bool arrayQuery(const ContextImpl& c, GLenum pname, Value& out) {
  const auto& A = c.arrays.a;
  auto stride = [](const ClientArray& a) { return static_cast<double>(static_cast<int16_t>(a.stride)); };
  auto size = [](const ClientArray& a) { return a.bgra ? static_cast<double>(GL_BGRA) : a.size; };
  switch (pname) {
    case GL_VERTEX_ARRAY_SIZE: out.set(Kind::Int, {size(A[kVertexArray])}); return true;
    case GL_VERTEX_ARRAY_TYPE: out.set(Kind::Enum, {double(A[kVertexArray].type)}); return true;
    case GL_VERTEX_ARRAY_STRIDE: out.set(Kind::Int, {stride(A[kVertexArray])}); return true;
    case GL_NORMAL_ARRAY_TYPE: out.set(Kind::Enum, {double(A[kNormalArray].type)}); return true;
    case GL_NORMAL_ARRAY_STRIDE: out.set(Kind::Int, {stride(A[kNormalArray])}); return true;
    case GL_COLOR_ARRAY_SIZE: out.set(Kind::Int, {size(A[kColorArray])}); return true;
    case GL_COLOR_ARRAY_TYPE: out.set(Kind::Enum, {double(A[kColorArray].type)}); return true;
    case GL_COLOR_ARRAY_STRIDE: out.set(Kind::Int, {stride(A[kColorArray])}); return true;
    case GL_SECONDARY_COLOR_ARRAY_SIZE: out.set(Kind::Int, {size(A[kSecondaryColorArray])}); return true;
    case GL_SECONDARY_COLOR_ARRAY_TYPE: out.set(Kind::Enum, {double(A[kSecondaryColorArray].type)}); return true;
    case GL_SECONDARY_COLOR_ARRAY_STRIDE: out.set(Kind::Int, {stride(A[kSecondaryColorArray])}); return true;
    case GL_EDGE_FLAG_ARRAY_STRIDE: out.set(Kind::Int, {stride(A[kEdgeFlagArray])}); return true;
    case GL_TEXTURE_COORD_ARRAY_SIZE: out.set(Kind::Int, {size(A[kTexCoordArray])}); return true;
    case GL_TEXTURE_COORD_ARRAY_TYPE: out.set(Kind::Enum, {double(A[kTexCoordArray].type)}); return true;
    case GL_TEXTURE_COORD_ARRAY_STRIDE: out.set(Kind::Int, {stride(A[kTexCoordArray])}); return true;
    case GL_INDEX_ARRAY_TYPE: out.set(Kind::Enum, {double(A[kIndexArray].type)}); return true;
    case GL_INDEX_ARRAY_STRIDE: out.set(Kind::Int, {stride(A[kIndexArray])}); return true;
    case GL_FOG_COORD_ARRAY_TYPE: out.set(Kind::Enum, {double(A[kFogCoordArray].type)}); return true;
    case GL_FOG_COORD_ARRAY_STRIDE: out.set(Kind::Int, {stride(A[kFogCoordArray])}); return true;
    // No buffer objects: every binding is 0 (GL 1.5 table 6.9).
    case GL_ARRAY_BUFFER_BINDING: case GL_ELEMENT_ARRAY_BUFFER_BINDING: case GL_VERTEX_ARRAY_BUFFER_BINDING:
    case GL_NORMAL_ARRAY_BUFFER_BINDING: case GL_COLOR_ARRAY_BUFFER_BINDING:
    case GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING: case GL_EDGE_FLAG_ARRAY_BUFFER_BINDING:
    case GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING: case GL_INDEX_ARRAY_BUFFER_BINDING:
    case GL_FOG_COORD_ARRAY_BUFFER_BINDING:
      out.set(Kind::Int, {0});
      return true;
    case GL_CLIENT_ACTIVE_TEXTURE: out.set(Kind::Int, {double(c.textures.clientActiveUnit)}); return true;
    case GL_CLIENT_ATTRIB_STACK_DEPTH: out.set(Kind::Int, {double(c.arrays.stack.size())}); return true;
    case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: out.set(Kind::Int, {kClientAttribStackDepth}); return true;
    case GL_MAX_ELEMENTS_VERTICES: case GL_MAX_ELEMENTS_INDICES: out.set(Kind::Int, {3000}); return true;
  }
  const PixelStore* ps = nullptr;
  GLenum p = pname;
  switch (pname) {
    case GL_PACK_SWAP_BYTES: case GL_PACK_LSB_FIRST: case GL_PACK_ROW_LENGTH: case GL_PACK_SKIP_ROWS:
    case GL_PACK_SKIP_PIXELS: case GL_PACK_ALIGNMENT: case GL_PACK_SKIP_IMAGES: case GL_PACK_IMAGE_HEIGHT:
      ps = &c.arrays.pack;
      break;
    case GL_UNPACK_SWAP_BYTES: p = GL_PACK_SWAP_BYTES; ps = &c.arrays.unpack; break;
    case GL_UNPACK_LSB_FIRST: p = GL_PACK_LSB_FIRST; ps = &c.arrays.unpack; break;
    case GL_UNPACK_ROW_LENGTH: p = GL_PACK_ROW_LENGTH; ps = &c.arrays.unpack; break;
    case GL_UNPACK_SKIP_ROWS: p = GL_PACK_SKIP_ROWS; ps = &c.arrays.unpack; break;
    case GL_UNPACK_SKIP_PIXELS: p = GL_PACK_SKIP_PIXELS; ps = &c.arrays.unpack; break;
    case GL_UNPACK_ALIGNMENT: p = GL_PACK_ALIGNMENT; ps = &c.arrays.unpack; break;
    case GL_UNPACK_SKIP_IMAGES: p = GL_PACK_SKIP_IMAGES; ps = &c.arrays.unpack; break;
    case GL_UNPACK_IMAGE_HEIGHT: p = GL_PACK_IMAGE_HEIGHT; ps = &c.arrays.unpack; break;
    default: return false;
  }
  switch (p) {
    case GL_PACK_SWAP_BYTES: out.set(Kind::Bool, {double(ps->swapBytes)}); break;
    case GL_PACK_LSB_FIRST: out.set(Kind::Bool, {double(ps->lsbFirst)}); break;
    case GL_PACK_ROW_LENGTH: out.set(Kind::Int, {double(ps->rowLength)}); break;
    case GL_PACK_SKIP_ROWS: out.set(Kind::Int, {double(ps->skipRows)}); break;
    case GL_PACK_SKIP_PIXELS: out.set(Kind::Int, {double(ps->skipPixels)}); break;
    case GL_PACK_ALIGNMENT: out.set(Kind::Int, {double(ps->alignment)}); break;
    case GL_PACK_SKIP_IMAGES: out.set(Kind::Int, {double(ps->skipImages)}); break;
    case GL_PACK_IMAGE_HEIGHT: out.set(Kind::Int, {double(ps->imageHeight)}); break;
  }
  return true;
}

bool query(ContextImpl& c, GLenum pname, Value& out) {
  const Lighting& L = c.lighting;
  const bool unorm = c.fb.storage == ColorStorage::Unorm8;
  switch (pname) {
    case GL_MODELVIEW_MATRIX: matrixValue(out, c.modelview.top(), false); return true;
    case GL_PROJECTION_MATRIX: matrixValue(out, c.projection.top(), false); return true;
    case GL_TEXTURE_MATRIX: matrixValue(out, c.texture.top(), false); return true;
    case GL_TRANSPOSE_MODELVIEW_MATRIX: matrixValue(out, c.modelview.top(), true); return true;
    case GL_TRANSPOSE_PROJECTION_MATRIX: matrixValue(out, c.projection.top(), true); return true;
    case GL_TRANSPOSE_TEXTURE_MATRIX: matrixValue(out, c.texture.top(), true); return true;
    case GL_MATRIX_MODE: out.set(Kind::Enum, {double(c.matrixMode)}); return true;
    case GL_MODELVIEW_STACK_DEPTH: out.set(Kind::Int, {double(c.modelview.stack.size())}); return true;
    case GL_PROJECTION_STACK_DEPTH: out.set(Kind::Int, {double(c.projection.stack.size())}); return true;
    case GL_TEXTURE_STACK_DEPTH: out.set(Kind::Int, {double(c.texture.stack.size())}); return true;
    case GL_MAX_MODELVIEW_STACK_DEPTH: out.set(Kind::Int, {kModelviewStackDepth}); return true;
    case GL_MAX_PROJECTION_STACK_DEPTH: out.set(Kind::Int, {kProjectionStackDepth}); return true;
    case GL_MAX_TEXTURE_STACK_DEPTH: out.set(Kind::Int, {kTextureStackDepth}); return true;
    case GL_VIEWPORT:
      out.set(Kind::Float, {float(c.viewport.x), float(c.viewport.y), float(c.viewport.width), float(c.viewport.height)});
      return true;
    case GL_DEPTH_RANGE:  // Mesa keeps Near and Far as floats
      out.set(Kind::DoubleN, {roundToFloat(c.viewport.nearVal), roundToFloat(c.viewport.farVal)});
      return true;
    case GL_MAX_VIEWPORT_DIMS: out.set(Kind::Int, {kMaxViewportDim, kMaxViewportDim}); return true;
    case GL_CURRENT_COLOR: {
      const Vec4& v = c.current.color;
      out.set(Kind::FloatN, {v[0], v[1], v[2], v[3]});
      return true;
    }
    case GL_CURRENT_SECONDARY_COLOR: {
      const Vec4& v = c.current.secondaryColor;
      out.set(Kind::FloatN, {v[0], v[1], v[2], v[3]});
      return true;
    }
    case GL_CURRENT_NORMAL: {
      const Vec3& v = c.current.normal;
      out.set(Kind::FloatN, {v[0], v[1], v[2]});
      return true;
    }
    case GL_EDGE_FLAG: out.set(Kind::Bool, {double(c.current.edgeFlag)}); return true;
    case GL_CURRENT_TEXTURE_COORDS: {  // TYPE_FLOAT_4: rounded, not scaled, as integers
      const Vec4& v = c.current.texCoord;
      out.set(Kind::Float, {v[0], v[1], v[2], v[3]});
      return true;
    }
    case GL_TEXTURE_BINDING_1D: out.set(Kind::Int, {double(c.textures.unit.bound1D->name)}); return true;
    case GL_TEXTURE_BINDING_2D: out.set(Kind::Int, {double(c.textures.unit.bound2D->name)}); return true;
    case GL_TEXTURE_BINDING_3D: out.set(Kind::Int, {double(c.textures.unit.bound3D->name)}); return true;
    case GL_TEXTURE_BINDING_CUBE_MAP: out.set(Kind::Int, {double(c.textures.unit.boundCube->name)}); return true;
    case GL_ACTIVE_TEXTURE: out.set(Kind::Int, {double(c.textures.activeUnit)}); return true;
    // llvmpipe's limits (lp_limits.h: 15 2D and cube levels, 12 3D levels; 8 fixed-function units).
    case GL_MAX_TEXTURE_SIZE: out.set(Kind::Int, {double(kMaxTextureSize)}); return true;
    case GL_MAX_CUBE_MAP_TEXTURE_SIZE: out.set(Kind::Int, {double(kMaxTextureSize)}); return true;
    case GL_MAX_3D_TEXTURE_SIZE: out.set(Kind::Int, {2048}); return true;
    case GL_MAX_TEXTURE_UNITS: out.set(Kind::Int, {8}); return true;
    case GL_LIGHT_MODEL_AMBIENT: {
      const Vec4& v = L.model.ambient;
      out.set(Kind::FloatN, {v[0], v[1], v[2], v[3]});
      return true;
    }
    case GL_LIGHT_MODEL_LOCAL_VIEWER: out.set(Kind::Bool, {double(L.model.localViewer)}); return true;
    case GL_LIGHT_MODEL_TWO_SIDE: out.set(Kind::Bool, {double(L.model.twoSide)}); return true;
    case GL_LIGHT_MODEL_COLOR_CONTROL: out.set(Kind::Enum, {double(L.model.colorControl)}); return true;
    case GL_SHADE_MODEL: out.set(Kind::Enum, {double(L.shadeModel)}); return true;
    case GL_COLOR_MATERIAL_FACE: out.set(Kind::Enum, {double(L.colorMaterialFace)}); return true;
    case GL_COLOR_MATERIAL_PARAMETER: out.set(Kind::Enum, {double(L.colorMaterialMode)}); return true;
    case GL_MAX_LIGHTS: out.set(Kind::Int, {kMaxLights}); return true;
    // Both GLuint names, which Mesa's get table reads as GLint (TYPE_INT): 0xFFFFFFFF is -1 in
    // every glGet type.
    case GL_LIST_INDEX: out.set(Kind::Int, {double(static_cast<GLint>(c.lists.name))}); return true;
    case GL_LIST_MODE: out.set(Kind::Enum, {double(c.lists.mode)}); return true;
    case GL_LIST_BASE: out.set(Kind::Int, {double(static_cast<GLint>(c.lists.base))}); return true;
    case GL_MAX_LIST_NESTING: out.set(Kind::Int, {64}); return true;
    case GL_CULL_FACE_MODE: out.set(Kind::Enum, {double(c.polygon.cullFace)}); return true;
    case GL_FRONT_FACE: out.set(Kind::Enum, {double(c.polygon.frontFace)}); return true;
    case GL_POLYGON_MODE: out.set(Kind::Enum, {double(c.polygon.modeFront), double(c.polygon.modeBack)}); return true;
    case GL_DEPTH_FUNC: out.set(Kind::Enum, {double(c.depth.func)}); return true;
    case GL_DEPTH_WRITEMASK: out.set(Kind::Bool, {double(c.depth.writeMask)}); return true;
    case GL_DEPTH_CLEAR_VALUE: out.set(Kind::DoubleN, {c.depth.clear}); return true;
    case GL_COLOR_CLEAR_VALUE: {
      // Clamped (GL_CLAMP_FRAGMENT_COLOR is GL_FIXED_ONLY, and Mesa clamps for OSMesa's float
      // buffers as well: checked).
      Vec4 v = c.clearColor;
      for (float& x : v) x = mesa::clampLikeMesa(x, 0.0f, 1.0f);  // NaN reads as 0
      out.set(Kind::FloatN, {v[0], v[1], v[2], v[3]});
      return true;
    }
    case GL_SCISSOR_BOX:
      out.set(Kind::Int, {double(c.scissor.x), double(c.scissor.y), double(c.scissor.width), double(c.scissor.height)});
      return true;
    case GL_FOG_COLOR: {
      const Vec4& v = c.fog.color;
      out.set(Kind::FloatN, {v[0], v[1], v[2], v[3]});
      return true;
    }
    case GL_FOG_DENSITY: out.set(Kind::Float, {c.fog.density}); return true;
    case GL_FOG_START: out.set(Kind::Float, {c.fog.start}); return true;
    case GL_FOG_END: out.set(Kind::Float, {c.fog.end}); return true;
    case GL_FOG_INDEX: out.set(Kind::Float, {c.fog.index}); return true;
    case GL_FOG_MODE: out.set(Kind::Enum, {double(c.fog.mode)}); return true;
    case GL_FOG_COORDINATE_SOURCE: out.set(Kind::Enum, {double(c.fog.coordSource)}); return true;
    case GL_FOG_DISTANCE_MODE_NV: out.set(Kind::Enum, {double(c.fog.distanceMode)}); return true;
    case GL_CURRENT_FOG_COORDINATE: out.set(Kind::Float, {c.current.fogCoord}); return true;
    case GL_PERSPECTIVE_CORRECTION_HINT: out.set(Kind::Enum, {double(c.hints.perspectiveCorrection)}); return true;
    case GL_POINT_SMOOTH_HINT: out.set(Kind::Enum, {double(c.hints.pointSmooth)}); return true;
    case GL_LINE_SMOOTH_HINT: out.set(Kind::Enum, {double(c.hints.lineSmooth)}); return true;
    case GL_POLYGON_SMOOTH_HINT: out.set(Kind::Enum, {double(c.hints.polygonSmooth)}); return true;
    case GL_FOG_HINT: out.set(Kind::Enum, {double(c.hints.fog)}); return true;
    case GL_GENERATE_MIPMAP_HINT: out.set(Kind::Enum, {double(c.hints.generateMipmap)}); return true;
    case GL_TEXTURE_COMPRESSION_HINT: out.set(Kind::Enum, {double(c.hints.textureCompression)}); return true;
    case GL_POLYGON_OFFSET_FACTOR: out.set(Kind::Float, {c.polygon.offsetFactor}); return true;
    case GL_POLYGON_OFFSET_UNITS: out.set(Kind::Float, {c.polygon.offsetUnits}); return true;
    case GL_POINT_SIZE: out.set(Kind::Float, {c.pointSize}); return true;
    case GL_LINE_WIDTH: out.set(Kind::Float, {c.lineWidth}); return true;
    case GL_LINE_STIPPLE_PATTERN: out.set(Kind::Int, {double(c.lineStipple.pattern)}); return true;
    case GL_LINE_STIPPLE_REPEAT: out.set(Kind::Int, {double(c.lineStipple.factor)}); return true;
    // Framebuffer: RGBA8 or RGBA32F colour; depth and stencil as configured.
    case GL_RED_BITS: case GL_GREEN_BITS: case GL_BLUE_BITS: case GL_ALPHA_BITS:
      out.set(Kind::Int, {unorm ? 8.0 : 32.0});
      return true;
    case GL_DEPTH_BITS: out.set(Kind::Int, {double(c.fb.depthBits)}); return true;
    case GL_STENCIL_BITS: out.set(Kind::Int, {double(c.config.stencilBits)}); return true;
    case GL_RGBA_MODE: out.set(Kind::Bool, {1}); return true;
    case GL_DOUBLEBUFFER: case GL_STEREO: out.set(Kind::Bool, {0}); return true;
    // llvmpipe's limits (checked against OSMesa).
    case GL_SUBPIXEL_BITS: out.set(Kind::Int, {8}); return true;
    case GL_POINT_SIZE_RANGE: out.set(Kind::Float, {1.0, 255.0}); return true;
    case GL_POINT_SIZE_GRANULARITY: out.set(Kind::Float, {0.1f}); return true;
    case GL_LINE_WIDTH_RANGE: out.set(Kind::Float, {1.0, 255.0}); return true;
    case GL_LINE_WIDTH_GRANULARITY: out.set(Kind::Float, {0.1f}); return true;
    case GL_ALIASED_POINT_SIZE_RANGE: out.set(Kind::Float, {1.0, 255.0}); return true;
    case GL_ALIASED_LINE_WIDTH_RANGE: out.set(Kind::Float, {1.0, 255.0}); return true;
  }
  return arrayQuery(c, pname, out);
}

// Valid GL 1.0-1.5 glGet pnames that glff does not track (Mesa 22.3 accepts every one of them).
bool knownUntracked(GLenum pname);

// Looks the pname up, recording the error if it has no value. Capabilities (everything glIsEnabled
// accepts) are booleans.
bool lookup(Context& ctx, ContextImpl& c, GLenum pname, Value& out) {
  if (c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return false;
  }
  // The current values are read after vbo has copied its format to them (get.c extra_flush_current).
  if (oneOf(pname, {GL_CURRENT_COLOR, GL_CURRENT_SECONDARY_COLOR, GL_CURRENT_NORMAL, GL_CURRENT_FOG_COORDINATE,
                    GL_CURRENT_INDEX, GL_CURRENT_TEXTURE_COORDS, GL_EDGE_FLAG}))
    c.flushCurrent();
  if (query(c, pname, out)) return true;
  const GLenum saved = c.error;
  c.error = GL_NO_ERROR;
  const GLboolean on = ctx.IsEnabled(pname);
  const GLenum e = c.error;
  c.error = saved;
  if (e == GL_NO_ERROR) {
    out.set(Kind::Bool, {double(on)});
    return true;
  }
  if (knownUntracked(pname)) {
    const std::string what = "glGet(" + enumName(pname) + ")";
    warnUnimplemented(what.c_str(), "it records GL_INVALID_ENUM");
  }
  c.setError(GL_INVALID_ENUM);
  return false;
}

}  // namespace

void Context::exec_GetBooleanv(GLenum pname, GLboolean* params) {
  Value v;
  if (!lookup(*this, *impl_, pname, v) || !params) return;
  for (int i = 0; i < v.n; ++i) params[i] = v.v[i] != 0.0 || std::isnan(v.v[i]) ? GL_TRUE : GL_FALSE;
}

void Context::exec_GetIntegerv(GLenum pname, GLint* params) {
  Value v;
  if (!lookup(*this, *impl_, pname, v) || !params) return;
  for (int i = 0; i < v.n; ++i) {
    switch (v.kind) {
      case Kind::Bool: params[i] = v.v[i] != 0.0 ? 1 : 0; break;
      case Kind::Int: case Kind::Enum: params[i] = static_cast<GLint>(v.v[i]); break;
      case Kind::Float: params[i] = lroundToInt(static_cast<float>(v.v[i])); break;
      case Kind::FloatN: case Kind::Matrix: params[i] = floatToIntN(static_cast<float>(v.v[i])); break;
      case Kind::DoubleN: params[i] = floatToIntN(v.v[i]); break;
    }
  }
}

void Context::exec_GetFloatv(GLenum pname, GLfloat* params) {
  Value v;
  if (!lookup(*this, *impl_, pname, v) || !params) return;
  for (int i = 0; i < v.n; ++i) params[i] = static_cast<GLfloat>(v.v[i]);
}

void Context::exec_GetDoublev(GLenum pname, GLdouble* params) {
  Value v;
  if (!lookup(*this, *impl_, pname, v) || !params) return;
  for (int i = 0; i < v.n; ++i) params[i] = v.v[i];
}

// --- glGetLightiv / glGetMaterialiv (main/light.c): colours by FLOAT_TO_INT, the rest truncated
// (lights) or rounded (shininess) ---

namespace {

// Runs the float form of a query and says whether it recorded an error, keeping the rule that the
// first error sticks.
template <class Query>
bool queryFailed(ContextImpl& c, Query query) {
  const GLenum saved = c.error;
  c.error = GL_NO_ERROR;
  query();
  const GLenum e = c.error;
  c.error = saved;
  if (e == GL_NO_ERROR) return false;
  c.setError(e);
  return true;
}

}  // namespace

void Context::exec_GetLightiv(GLenum light, GLenum pname, GLint* params) {
  ContextImpl& c = *impl_;
  if (c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return;
  }
  GLfloat f[4];
  if (queryFailed(c, [&] { GetLightfv(light, pname, f); })) return;
  if (!params) return;
  int n = 1;
  switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR:
      for (int i = 0; i < 4; ++i) params[i] = floatToIntN(f[i]);
      return;
    case GL_POSITION: n = 4; break;
    case GL_SPOT_DIRECTION: n = 3; break;
    default: break;
  }
  for (int i = 0; i < n; ++i) params[i] = truncToInt(f[i]);
}

void Context::exec_GetMaterialiv(GLenum face, GLenum pname, GLint* params) {
  ContextImpl& c = *impl_;
  if (c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return;
  }
  if (face != GL_FRONT && face != GL_BACK) {
    c.setError(GL_INVALID_ENUM);
    return;
  }
  GLfloat f[4];
  if (queryFailed(c, [&] { GetMaterialfv(face, pname, f); })) return;
  if (!params) return;
  if (pname == GL_SHININESS || pname == GL_COLOR_INDEXES) {
    for (int i = 0; i < (pname == GL_SHININESS ? 1 : 3); ++i) params[i] = lroundToInt(f[i]);
    return;
  }
  for (int i = 0; i < 4; ++i) params[i] = floatToIntN(f[i]);
}

namespace {

bool knownUntracked(GLenum pname) {
  // Generated with arrays_osmesa_check --untracked: the GL 1.0-1.5 enums Mesa 22.3 answers in
  // glGetDoublev and glff does not.
  static const GLenum known[] = {
      GL_CURRENT_INDEX, GL_CURRENT_TEXTURE_COORDS, GL_CURRENT_RASTER_COLOR, GL_CURRENT_RASTER_INDEX,
      GL_CURRENT_RASTER_TEXTURE_COORDS, GL_CURRENT_RASTER_POSITION, GL_CURRENT_RASTER_POSITION_VALID,
      GL_CURRENT_RASTER_DISTANCE,
      GL_ACCUM_CLEAR_VALUE, GL_STENCIL_CLEAR_VALUE,
      GL_STENCIL_FUNC, GL_STENCIL_VALUE_MASK, GL_STENCIL_FAIL, GL_STENCIL_PASS_DEPTH_FAIL,
      GL_STENCIL_PASS_DEPTH_PASS, GL_STENCIL_REF, GL_STENCIL_WRITEMASK, GL_ATTRIB_STACK_DEPTH,
      GL_ALPHA_TEST_FUNC, GL_ALPHA_TEST_REF, GL_BLEND_DST, GL_BLEND_SRC, GL_LOGIC_OP_MODE, GL_AUX_BUFFERS,
      GL_DRAW_BUFFER, GL_READ_BUFFER, GL_INDEX_CLEAR_VALUE, GL_INDEX_WRITEMASK, GL_COLOR_WRITEMASK,
      GL_INDEX_MODE, GL_RENDER_MODE, GL_PIXEL_MAP_I_TO_I_SIZE, GL_PIXEL_MAP_S_TO_S_SIZE,
      GL_PIXEL_MAP_I_TO_R_SIZE, GL_PIXEL_MAP_I_TO_G_SIZE, GL_PIXEL_MAP_I_TO_B_SIZE, GL_PIXEL_MAP_I_TO_A_SIZE,
      GL_PIXEL_MAP_R_TO_R_SIZE, GL_PIXEL_MAP_G_TO_G_SIZE, GL_PIXEL_MAP_B_TO_B_SIZE, GL_PIXEL_MAP_A_TO_A_SIZE,
      GL_MAP_COLOR, GL_MAP_STENCIL, GL_INDEX_SHIFT, GL_INDEX_OFFSET, GL_RED_SCALE, GL_RED_BIAS, GL_ZOOM_X,
      GL_ZOOM_Y, GL_GREEN_SCALE, GL_GREEN_BIAS, GL_BLUE_SCALE, GL_BLUE_BIAS, GL_ALPHA_SCALE, GL_ALPHA_BIAS,
      GL_DEPTH_SCALE, GL_DEPTH_BIAS, GL_MAX_EVAL_ORDER, GL_MAX_CLIP_PLANES, 
      GL_MAX_PIXEL_MAP_TABLE, GL_MAX_ATTRIB_STACK_DEPTH, GL_MAX_NAME_STACK_DEPTH, GL_INDEX_BITS,
      GL_ACCUM_RED_BITS, GL_ACCUM_GREEN_BITS, GL_ACCUM_BLUE_BITS, GL_ACCUM_ALPHA_BITS, GL_NAME_STACK_DEPTH,
      GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1, GL_MAP1_TEXTURE_COORD_2,
      GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4, GL_MAP1_VERTEX_4, GL_MAP2_COLOR_4, GL_MAP2_INDEX,
      GL_MAP2_NORMAL, GL_MAP2_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_3,
      GL_MAP2_TEXTURE_COORD_4, GL_MAP2_VERTEX_4, GL_MAP1_GRID_DOMAIN, GL_MAP1_GRID_SEGMENTS,
      GL_MAP2_GRID_DOMAIN, GL_MAP2_GRID_SEGMENTS, GL_FEEDBACK_BUFFER_SIZE, GL_FEEDBACK_BUFFER_TYPE,
      GL_SELECTION_BUFFER_SIZE, GL_BLEND_COLOR, GL_BLEND_EQUATION, 
         GL_SAMPLE_BUFFERS, GL_SAMPLES,
      GL_SAMPLE_COVERAGE_VALUE, GL_SAMPLE_COVERAGE_INVERT, GL_BLEND_DST_RGB, GL_BLEND_SRC_RGB,
      GL_BLEND_DST_ALPHA, GL_BLEND_SRC_ALPHA, GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX,
      GL_POINT_FADE_THRESHOLD_SIZE, GL_POINT_DISTANCE_ATTENUATION,  
      GL_MAX_TEXTURE_LOD_BIAS,  
      GL_NUM_COMPRESSED_TEXTURE_FORMATS, GL_COMPRESSED_TEXTURE_FORMATS,
  };
  return std::find(std::begin(known), std::end(known), pname) != std::end(known);
}

}  // namespace

}  // namespace glff
