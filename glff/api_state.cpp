// GL entry points that set or query state: enables, lights, materials, the light model, culling,
// depth, clears, viewport, errors. Error rules follow GL 1.5 and Mesa 22.3 (main/light.c,
// main/enable.c, main/depth.c, main/viewport.c, vbo's glMaterial), including where Mesa is more
// lenient than the spec (glLightf with a vector parameter reads one value and zeros).
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <map>

#include "context_impl.h"
#include "mesa_rules.h"
#include "raster.h"

namespace glff {

namespace {

// GL 1.5 table 2.9: a signed integer colour component maps to [-1, 1] by (2c + 1) / (2^32 - 1)
// (INT_TO_FLOAT, main/macros.h).
float intToFloat(GLint i) { return (2.0f * static_cast<float>(i) + 1.0f) * (1.0f / 4294967294.0f); }

bool isLight(GLenum light) { return light >= GL_LIGHT0 && light < GL_LIGHT0 + kMaxLights; }

bool equal4(const Vec4& a, const GLfloat* b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2] && a[3] == b[3]; }

// Valid GL 1.x capabilities that glff stores but does not act on yet; enabling one warns once.
const std::map<GLenum, const char*>& storedOnlyCaps() {
  static const std::map<GLenum, const char*> caps = {
      {GL_AUTO_NORMAL, "GL_AUTO_NORMAL"},
      {GL_CLIP_PLANE0, "GL_CLIP_PLANE0"},
      {GL_CLIP_PLANE1, "GL_CLIP_PLANE1"},
      {GL_CLIP_PLANE2, "GL_CLIP_PLANE2"},
      {GL_CLIP_PLANE3, "GL_CLIP_PLANE3"},
      {GL_CLIP_PLANE4, "GL_CLIP_PLANE4"},
      {GL_CLIP_PLANE5, "GL_CLIP_PLANE5"},
      {GL_COLOR_LOGIC_OP, "GL_COLOR_LOGIC_OP"},
      {GL_COLOR_SUM, "GL_COLOR_SUM"},
      {GL_INDEX_LOGIC_OP, "GL_INDEX_LOGIC_OP"},
      {GL_LINE_SMOOTH, "GL_LINE_SMOOTH"},
      {GL_MULTISAMPLE, "GL_MULTISAMPLE"},
      {GL_POINT_SMOOTH, "GL_POINT_SMOOTH"},
      {GL_POLYGON_SMOOTH, "GL_POLYGON_SMOOTH"},
      {GL_SAMPLE_ALPHA_TO_COVERAGE, "GL_SAMPLE_ALPHA_TO_COVERAGE"},
      {GL_SAMPLE_ALPHA_TO_ONE, "GL_SAMPLE_ALPHA_TO_ONE"},
      {GL_SAMPLE_COVERAGE, "GL_SAMPLE_COVERAGE"},
      {GL_STENCIL_TEST, "GL_STENCIL_TEST"},
      {GL_TEXTURE_3D, "GL_TEXTURE_3D"},
      {GL_TEXTURE_CUBE_MAP, "GL_TEXTURE_CUBE_MAP"},
      {GL_MAP1_VERTEX_3, "GL_MAP1_VERTEX_3"},
      {GL_MAP2_VERTEX_3, "GL_MAP2_VERTEX_3"},
  };
  return caps;
}

// Returns nullptr for an invalid capability.
bool* capability(ContextImpl& c, GLenum cap) {
  Lighting& L = c.lighting;
  if (isLight(cap)) return &L.lights[cap - GL_LIGHT0].enabled;
  switch (cap) {
    case GL_LIGHTING: return &L.enabled;
    case GL_COLOR_MATERIAL: return &L.colorMaterialEnabled;
    case GL_NORMALIZE: return &L.normalize;
    case GL_RESCALE_NORMAL: return &L.rescaleNormal;
    case GL_CULL_FACE: return &c.polygon.cullEnabled;
    case GL_DEPTH_TEST: return &c.depth.test;
    case GL_SCISSOR_TEST: return &c.scissor.enabled;
    case GL_DITHER: return &c.dither;
    case GL_BLEND: return &c.colorOps.blend;
    case GL_ALPHA_TEST: return &c.colorOps.alphaTest;
    case GL_FOG: return &c.fog.enabled;
    case GL_POLYGON_OFFSET_FILL: return &c.polygon.offsetFill;
    case GL_POLYGON_OFFSET_LINE: return &c.polygon.offsetLine;
    case GL_POLYGON_OFFSET_POINT: return &c.polygon.offsetPoint;
    case GL_POLYGON_STIPPLE: return &c.polygon.stipple;
    case GL_LINE_STIPPLE: return &c.lineStipple.enabled;
    case GL_TEXTURE_1D: case GL_TEXTURE_2D:  // these are read in validate.cpp
    case GL_TEXTURE_GEN_S: case GL_TEXTURE_GEN_T: case GL_TEXTURE_GEN_R: case GL_TEXTURE_GEN_Q:
      return &c.storedCaps[cap];
  }
  if (storedOnlyCaps().count(cap)) return &c.storedCaps[cap];
  return nullptr;
}

// The attribute group a capability belongs to besides GL_ENABLE_BIT (enable.c FLUSH_VERTICES).
GLbitfield capabilityGroup(GLenum cap) {
  if (isLight(cap)) return GL_LIGHTING_BIT;
  switch (cap) {
    case GL_LIGHTING: case GL_COLOR_MATERIAL: return GL_LIGHTING_BIT;
    case GL_NORMALIZE: case GL_RESCALE_NORMAL: return GL_TRANSFORM_BIT;
    case GL_CULL_FACE: case GL_POLYGON_OFFSET_FILL: case GL_POLYGON_OFFSET_LINE: case GL_POLYGON_OFFSET_POINT:
    case GL_POLYGON_STIPPLE: case GL_POLYGON_SMOOTH:
      return GL_POLYGON_BIT;
    case GL_DEPTH_TEST: return GL_DEPTH_BUFFER_BIT;
    case GL_SCISSOR_TEST: return GL_SCISSOR_BIT;
    case GL_DITHER: case GL_BLEND: case GL_ALPHA_TEST: case GL_COLOR_LOGIC_OP: case GL_INDEX_LOGIC_OP:
      return GL_COLOR_BUFFER_BIT;
    case GL_FOG: case GL_COLOR_SUM: return GL_FOG_BIT;
    case GL_LINE_SMOOTH: case GL_LINE_STIPPLE: return GL_LINE_BIT;
    case GL_TEXTURE_1D: case GL_TEXTURE_2D: case GL_TEXTURE_3D: case GL_TEXTURE_CUBE_MAP:
    case GL_TEXTURE_GEN_S: case GL_TEXTURE_GEN_T: case GL_TEXTURE_GEN_R: case GL_TEXTURE_GEN_Q:
      return GL_TEXTURE_BIT;
    case GL_POINT_SMOOTH: return GL_POINT_BIT;
    default: return 0;  // groups glPopAttrib does not restore in glff
  }
}


// glLight*v after the integer or scalar forms converted their arguments (_mesa_Lightfv, do_light).
void lightfv(ContextImpl& c, GLenum light, GLenum pname, const GLfloat* params) {
  if (!isLight(light)) {
    c.setError(GL_INVALID_ENUM);
    return;
  }
  LightSource& l = c.lighting.lights[light - GL_LIGHT0];
  Matrix& mv = c.modelview.top();
  float temp[4];
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR: {
      Vec4& dst = pname == GL_AMBIENT ? l.ambient : pname == GL_DIFFUSE ? l.diffuse : l.specular;
      if (equal4(dst, params)) return;
      c.flushVertices();
      c.changed(GL_LIGHTING_BIT);
      std::copy(params, params + 4, dst.begin());
      return;
    }
    case GL_POSITION:
      // Stored in eye coordinates: transformed by the modelview current now (lecture: a light
      // specified before the rotation stays fixed to the view, after it moves with the object).
      transformPoint(temp, mv.m, params);
      if (equal4(l.eyePosition, temp)) return;
      c.flushVertices();
      c.changed(GL_LIGHTING_BIT);
      std::copy(temp, temp + 4, l.eyePosition.begin());
      return;
    case GL_SPOT_DIRECTION:
      mv.analyse();  // _mesa_Lightfv analyses a dirty modelview first
      transformDirection(temp, params, mv.m);
      if (l.spotDirection[0] == temp[0] && l.spotDirection[1] == temp[1] && l.spotDirection[2] == temp[2]) return;
      c.flushVertices();
      c.changed(GL_LIGHTING_BIT);
      std::copy(temp, temp + 3, l.spotDirection.begin());
      return;
    case GL_SPOT_EXPONENT:
      if (params[0] < 0.0f || params[0] > 128.0f) {
        c.setError(GL_INVALID_VALUE);
        return;
      }
      if (l.spotExponent == params[0]) return;
      c.flushVertices();
      c.changed(GL_LIGHTING_BIT);
      l.spotExponent = params[0];
      return;
    case GL_SPOT_CUTOFF:
      if ((params[0] < 0.0f || params[0] > 90.0f) && params[0] != 180.0f) {
        c.setError(GL_INVALID_VALUE);
        return;
      }
      if (l.spotCutoff == params[0]) return;
      c.flushVertices();
      c.changed(GL_LIGHTING_BIT);
      l.spotCutoff = params[0];
      // do_light: cosf of the angle converted in double, clamped at 0.
      l.cosCutoff = std::cos(static_cast<float>(l.spotCutoff * M_PI / 180.0));
      if (l.cosCutoff < 0.0f) l.cosCutoff = 0.0f;
      return;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION: {
      if (params[0] < 0.0f) {
        c.setError(GL_INVALID_VALUE);
        return;
      }
      float& dst = pname == GL_CONSTANT_ATTENUATION ? l.constantAttenuation
                   : pname == GL_LINEAR_ATTENUATION ? l.linearAttenuation
                                                    : l.quadraticAttenuation;
      if (dst == params[0]) return;
      c.flushVertices();
      c.changed(GL_LIGHTING_BIT);
      dst = params[0];
      return;
    }
    default:
      c.setError(GL_INVALID_ENUM);
  }
}

void lightModelfv(ContextImpl& c, GLenum pname, const GLfloat* params) {
  LightModel& m = c.lighting.model;
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
      if (equal4(m.ambient, params)) return;
      c.flushVertices();
      c.changed(GL_LIGHTING_BIT);
      std::copy(params, params + 4, m.ambient.begin());
      return;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
      if (m.localViewer == (params[0] != 0.0f)) return;
      c.flushVertices();
      c.changed(GL_LIGHTING_BIT);
      m.localViewer = params[0] != 0.0f;
      return;
    case GL_LIGHT_MODEL_TWO_SIDE:
      if (m.twoSide == (params[0] != 0.0f)) return;
      c.flushVertices();
      c.changed(GL_LIGHTING_BIT);
      m.twoSide = params[0] != 0.0f;
      return;
    case GL_LIGHT_MODEL_COLOR_CONTROL: {
      GLenum v;
      if (params[0] == static_cast<GLfloat>(GL_SINGLE_COLOR)) v = GL_SINGLE_COLOR;
      else if (params[0] == static_cast<GLfloat>(GL_SEPARATE_SPECULAR_COLOR)) v = GL_SEPARATE_SPECULAR_COLOR;
      else {
        c.setError(GL_INVALID_ENUM);
        return;
      }
      if (m.colorControl == v) return;
      c.flushVertices();
      c.changed(GL_LIGHTING_BIT);
      m.colorControl = v;
      return;
    }
    default:
      c.setError(GL_INVALID_ENUM);
  }
}

// glMaterial (_mesa_Materialfv): each property it sets is an attribute of Mesa's vertex format
// (MAT_ATTR), inside or outside glBegin/glEnd, in this order: the front face's, then the back's
// (ambient before diffuse); the ones colour material tracks are left alone. The light state takes
// them when vbo copies the format to the current state (vbo_exec.h).
void materialfv(ContextImpl& c, GLenum face, GLenum pname, const GLfloat* params) {
  if (listRecording(c) && !listMaterial(c, face, pname, params)) return;
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) {
    c.setError(GL_INVALID_ENUM);
    return;
  }
  unsigned bits = 0;
  int n = 4;
  switch (pname) {
    case GL_AMBIENT: bits = kMatAmbient; break;
    case GL_DIFFUSE: bits = kMatDiffuse; break;
    case GL_SPECULAR: bits = kMatSpecular; break;
    case GL_EMISSION: bits = kMatEmission; break;
    case GL_AMBIENT_AND_DIFFUSE: bits = kMatAmbient | kMatDiffuse; break;
    case GL_SHININESS:
      if (params[0] < 0.0f || params[0] > 128.0f) {
        c.setError(GL_INVALID_VALUE);
        return;
      }
      bits = kMatShininess;
      n = 1;
      break;
    case GL_COLOR_INDEXES:
      bits = kMatShininess << 1;  // property 5
      n = 3;
      break;
    default:
      c.setError(GL_INVALID_ENUM);
      return;
  }
  const auto tracked = c.lighting.trackedMask();
  for (int f = 0; f < 2; ++f) {
    if ((f == 0 && face == GL_BACK) || (f == 1 && face == GL_FRONT)) continue;
    for (int prop = 0; prop < 6; ++prop)
      if (bits & ~tracked[f] & (1u << prop)) vboAttrib(c, kVboMat0 + 2 * prop + f, n, params);
  }
}

bool isColorParam(GLenum pname) {
  return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR || pname == GL_EMISSION ||
         pname == GL_AMBIENT_AND_DIFFUSE;
}

// A null vector for glLight*v, glLightModel*v, glMaterial*v. Mesa reads it (and crashes) once the
// enums are valid; glff ignores such a call, but records the GL_INVALID_ENUM Mesa gives for an
// invalid enum, which Mesa checks before reading.
void nullLightVector(ContextImpl& c, GLenum light, GLenum pname) {
  if (!isLight(light) || !oneOf(pname, {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION,
                                        GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION,
                                        GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION}))
    c.setError(GL_INVALID_ENUM);
}
void nullLightModelVector(ContextImpl& c, GLenum pname) {
  if (!oneOf(pname, {GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_TWO_SIDE,
                     GL_LIGHT_MODEL_COLOR_CONTROL}))
    c.setError(GL_INVALID_ENUM);
}
void nullMaterialVector(ContextImpl& c, GLenum face, GLenum pname) {
  if (!oneOf(face, {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK}) ||
      !(isColorParam(pname) || pname == GL_SHININESS || pname == GL_COLOR_INDEXES))
    c.setError(GL_INVALID_ENUM);
}

}  // namespace

void setCapability(ContextImpl& c, GLenum cap, bool on) {
  GLFF_OUTSIDE_BEGIN_END(c);
  // glEnable(GL_VERTEX_ARRAY) and the other client arrays, as Mesa accepts them in a compatibility context.
  if (cap != GL_PRIMITIVE_RESTART_NV && setClientState(c, cap, on)) return;
  bool* p = capability(c, cap);
  if (!p) {
    c.setError(GL_INVALID_ENUM);
    return;
  }
  if (*p == on) return;
  c.flushVertices();
  c.changed(GL_ENABLE_BIT | capabilityGroup(cap));
  // _mesa_set_enable: colour material takes the current colour, after vbo has copied its format
  // to the current state (FLUSH_CURRENT).
  if (cap == GL_COLOR_MATERIAL) c.flushCurrent();
  *p = on;
  auto it = storedOnlyCaps().find(cap);
  if (on && it != storedOnlyCaps().end()) {
    warnOnce(std::string("glEnable(") + it->second + ") is recorded but has no effect yet");
  }
  if (cap == GL_COLOR_MATERIAL && on) c.updateColorMaterial();
}

// --- Enables ---

void Context::exec_Enable(GLenum cap) { setCapability(*impl_, cap, true); }
void Context::exec_Disable(GLenum cap) { setCapability(*impl_, cap, false); }
GLboolean Context::exec_IsEnabled(GLenum cap) {
  ContextImpl& c = *impl_;
  if (c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return GL_FALSE;
  }
  if (const ClientArray* a = clientArrayForCap(c, cap)) return a->enabled ? GL_TRUE : GL_FALSE;
  if (cap == GL_PRIMITIVE_RESTART_NV) return c.arrays.primitiveRestart ? GL_TRUE : GL_FALSE;
  bool* p = capability(c, cap);
  if (!p) {
    c.setError(GL_INVALID_ENUM);
    return GL_FALSE;
  }
  return *p ? GL_TRUE : GL_FALSE;
}

// --- Lights ---

namespace {

// How many values glLight and glLightModel read for a pname (save_Lightfv, save_LightModelfv).
int lightParamCount(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: return 4;
    case GL_SPOT_DIRECTION: return 3;
    case GL_SPOT_EXPONENT: case GL_SPOT_CUTOFF: case GL_CONSTANT_ATTENUATION: case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION: return 1;
    default: return 0;
  }
}
int lightModelParamCount(GLenum pname) { return pname == GL_LIGHT_MODEL_AMBIENT ? 4 : 1; }

// The values a pointer argument holds, copied into a display list being compiled.
template <class T>
std::array<T, 4> copy4(const T* p, int n) {
  std::array<T, 4> a{};
  std::copy(p, p + n, a.begin());
  return a;
}

}  // namespace

void Context::exec_Lightfv(GLenum light, GLenum pname, const GLfloat* params) {
  if (params && !listCompileState(*impl_, [=, a = copy4(params, lightParamCount(pname))](Context& x) {
        x.Lightfv(light, pname, a.data());
      }))
    return;
  GLFF_OUTSIDE_BEGIN_END(*impl_);
  if (!params) return nullLightVector(*impl_, light, pname);
  lightfv(*impl_, light, pname, params);
}
void Context::exec_Lightf(GLenum light, GLenum pname, GLfloat param) {
  GLFF_OUTSIDE_BEGIN_END(*impl_);
  const GLfloat p[4] = {param, 0, 0, 0};
  lightfv(*impl_, light, pname, p);
}
void Context::exec_Lightiv(GLenum light, GLenum pname, const GLint* params) {
  if (params && !listCompileState(*impl_, [=, a = copy4(params, lightParamCount(pname))](Context& x) {
        x.Lightiv(light, pname, a.data());
      }))
    return;
  GLFF_OUTSIDE_BEGIN_END(*impl_);
  if (!params) return nullLightVector(*impl_, light, pname);
  GLfloat p[4] = {0, 0, 0, 0};
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
      for (int i = 0; i < 4; ++i) p[i] = intToFloat(params[i]);
      break;
    case GL_POSITION:
      for (int i = 0; i < 4; ++i) p[i] = static_cast<GLfloat>(params[i]);
      break;
    case GL_SPOT_DIRECTION:
      for (int i = 0; i < 3; ++i) p[i] = static_cast<GLfloat>(params[i]);
      break;
    default:
      p[0] = static_cast<GLfloat>(params[0]);
  }
  lightfv(*impl_, light, pname, p);
}
void Context::exec_Lighti(GLenum light, GLenum pname, GLint param) {
  const GLint p[4] = {param, 0, 0, 0};
  Lightiv(light, pname, p);
}

void Context::exec_LightModelfv(GLenum pname, const GLfloat* params) {
  if (params && !listCompileState(*impl_, [=, a = copy4(params, lightModelParamCount(pname))](Context& x) {
        x.LightModelfv(pname, a.data());
      }))
    return;
  GLFF_OUTSIDE_BEGIN_END(*impl_);
  if (!params) return nullLightModelVector(*impl_, pname);
  lightModelfv(*impl_, pname, params);
}
void Context::exec_LightModelf(GLenum pname, GLfloat param) {
  const GLfloat p[4] = {param, 0, 0, 0};
  LightModelfv(pname, p);
}
void Context::exec_LightModeliv(GLenum pname, const GLint* params) {
  if (params && !listCompileState(*impl_, [=, a = copy4(params, lightModelParamCount(pname))](Context& x) {
        x.LightModeliv(pname, a.data());
      }))
    return;
  GLFF_OUTSIDE_BEGIN_END(*impl_);
  if (!params) return nullLightModelVector(*impl_, pname);
  GLfloat p[4] = {0, 0, 0, 0};
  if (pname == GL_LIGHT_MODEL_AMBIENT) {
    for (int i = 0; i < 4; ++i) p[i] = intToFloat(params[i]);
  } else {
    p[0] = static_cast<GLfloat>(params[0]);
  }
  lightModelfv(*impl_, pname, p);
}
void Context::exec_LightModeli(GLenum pname, GLint param) {
  const GLint p[4] = {param, 0, 0, 0};
  LightModeliv(pname, p);
}

// --- Materials ---

void Context::exec_Materialfv(GLenum face, GLenum pname, const GLfloat* params) {
  if (!params) return nullMaterialVector(*impl_, face, pname);
  materialfv(*impl_, face, pname, params);
}
void Context::exec_Materialf(GLenum face, GLenum pname, GLfloat param) {
  const GLfloat p[4] = {param, 0, 0, 0};
  materialfv(*impl_, face, pname, p);
}
void Context::exec_Materialiv(GLenum face, GLenum pname, const GLint* params) {
  if (!params) return nullMaterialVector(*impl_, face, pname);
  GLfloat p[4] = {0, 0, 0, 0};
  if (isColorParam(pname)) {
    for (int i = 0; i < 4; ++i) p[i] = intToFloat(params[i]);
  } else if (pname == GL_COLOR_INDEXES) {
    for (int i = 0; i < 3; ++i) p[i] = static_cast<GLfloat>(params[i]);
  } else {
    p[0] = static_cast<GLfloat>(params[0]);
  }
  materialfv(*impl_, face, pname, p);
}
void Context::exec_Materiali(GLenum face, GLenum pname, GLint param) {
  const GLint p[4] = {param, 0, 0, 0};
  Materialiv(face, pname, p);
}

void Context::exec_ColorMaterial(GLenum face, GLenum mode) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) {
    c.setError(GL_INVALID_ENUM);
    return;
  }
  if (mode != GL_EMISSION && mode != GL_AMBIENT && mode != GL_DIFFUSE && mode != GL_SPECULAR &&
      mode != GL_AMBIENT_AND_DIFFUSE) {
    c.setError(GL_INVALID_ENUM);
    return;
  }
  setColorMaterial(c, face, mode);
}

void setColorMaterial(ContextImpl& c, GLenum face, GLenum mode) {
  if (c.lighting.colorMaterialFace == face && c.lighting.colorMaterialMode == mode) return;
  c.flushVertices();
  c.changed(GL_LIGHTING_BIT);
  c.lighting.colorMaterialFace = face;
  c.lighting.colorMaterialMode = mode;
  if (c.lighting.colorMaterialEnabled) {
    c.flushCurrent();
    c.updateColorMaterial();
  }
}

void Context::exec_GetLightfv(GLenum light, GLenum pname, GLfloat* params) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  // A null result pointer: the query runs into a scratch buffer, so its errors are Mesa's (which
  // would write through the null pointer where there is no error).
  GLfloat scratch[4];
  if (!params) params = scratch;
  if (!isLight(light)) {
    c.setError(GL_INVALID_ENUM);
    return;
  }
  const LightSource& l = c.lighting.lights[light - GL_LIGHT0];
  switch (pname) {
    case GL_AMBIENT: std::copy(l.ambient.begin(), l.ambient.end(), params); break;
    case GL_DIFFUSE: std::copy(l.diffuse.begin(), l.diffuse.end(), params); break;
    case GL_SPECULAR: std::copy(l.specular.begin(), l.specular.end(), params); break;
    case GL_POSITION: std::copy(l.eyePosition.begin(), l.eyePosition.end(), params); break;
    case GL_SPOT_DIRECTION: std::copy(l.spotDirection.begin(), l.spotDirection.end(), params); break;
    case GL_SPOT_EXPONENT: params[0] = l.spotExponent; break;
    case GL_SPOT_CUTOFF: params[0] = l.spotCutoff; break;
    case GL_CONSTANT_ATTENUATION: params[0] = l.constantAttenuation; break;
    case GL_LINEAR_ATTENUATION: params[0] = l.linearAttenuation; break;
    case GL_QUADRATIC_ATTENUATION: params[0] = l.quadraticAttenuation; break;
    default: c.setError(GL_INVALID_ENUM);
  }
}

void Context::exec_GetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (face != GL_FRONT && face != GL_BACK) {
    c.setError(GL_INVALID_ENUM);
    return;
  }
  GLfloat scratch[4];  // a null result pointer, as in glGetLightfv
  if (!params) params = scratch;
  // "update materials" and "update ctx->Light.Material from vertex buffer" (_mesa_GetMaterialfv).
  c.flushVertices();
  c.flushCurrent();
  const Material& m = c.lighting.material[face == GL_BACK ? 1 : 0];
  switch (pname) {
    case GL_AMBIENT: std::copy(m.ambient.begin(), m.ambient.end(), params); break;
    case GL_DIFFUSE: std::copy(m.diffuse.begin(), m.diffuse.end(), params); break;
    case GL_SPECULAR: std::copy(m.specular.begin(), m.specular.end(), params); break;
    case GL_EMISSION: std::copy(m.emission.begin(), m.emission.end(), params); break;
    case GL_SHININESS: params[0] = m.shininess; break;
    case GL_COLOR_INDEXES: std::copy(m.indexes.begin(), m.indexes.begin() + 3, params); break;
    default: c.setError(GL_INVALID_ENUM);
  }
}

// --- Rasterization state ---

void Context::exec_ShadeModel(GLenum mode) {
  ContextImpl& c = *impl_;
  if (listRecording(c)) return listShadeModel(c, mode);
  GLFF_OUTSIDE_BEGIN_END(c);
  if (!oneOf(mode, {GL_FLAT, GL_SMOOTH})) return c.setError(GL_INVALID_ENUM);
  setState(c, GL_LIGHTING_BIT, c.lighting.shadeModel, mode);
}

void Context::exec_CullFace(GLenum mode) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (!oneOf(mode, {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK})) return c.setError(GL_INVALID_ENUM);
  setState(c, GL_POLYGON_BIT, c.polygon.cullFace, mode);
}

void Context::exec_FrontFace(GLenum mode) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (!oneOf(mode, {GL_CW, GL_CCW})) return c.setError(GL_INVALID_ENUM);
  setState(c, GL_POLYGON_BIT, c.polygon.frontFace, mode);
}

void Context::exec_DepthFunc(GLenum func) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (!oneOf(func, {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS})) return c.setError(GL_INVALID_ENUM);
  setState(c, GL_DEPTH_BUFFER_BIT, c.depth.func, func);
}

void Context::exec_DepthMask(GLboolean flag) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  setState(c, GL_DEPTH_BUFFER_BIT, c.depth.writeMask, flag != GL_FALSE);
}

void Context::exec_ClearDepth(GLclampd depth) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  c.changed(GL_DEPTH_BUFFER_BIT);  // even for the same value (depth.c)
  c.depth.clear = mesa::clampLikeMesa(depth, 0.0, 1.0);  // NaN clears to 0, as in Mesa
}

void Context::exec_ClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  c.changed(GL_COLOR_BUFFER_BIT);  // even for the same value (clear.c)
  c.clearColor = {r, g, b, a};
}

void Context::exec_Clear(GLbitfield mask) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (mask & ~static_cast<GLbitfield>(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT |
                                      GL_ACCUM_BUFFER_BIT)) {
    c.setError(GL_INVALID_VALUE);
    return;
  }
  c.flushVertices();
  Framebuffer& fb = c.fb;
  int x0, y0, x1, y1;
  writableRect(c, x0, y0, x1, y1);
  if (x0 >= x1 || y0 >= y1) return;
  if (mask & GL_COLOR_BUFFER_BIT) {
    // glClear honours the colour mask (GL 1.5 section 4.2.3).
    const bool colorMask[4] = {c.colorOps.colorMask[0], c.colorOps.colorMask[1], c.colorOps.colorMask[2],
                               c.colorOps.colorMask[3]};
    if (fb.storage == ColorStorage::Unorm8) {
      uint8_t px[4];
      for (int i = 0; i < 4; ++i) px[i] = mesa::clearColorUnorm8(c.clearColor[i]);
      fb.fillColor8(x0, y0, x1, y1, px, colorMask);
    } else {
      const float px[4] = {c.clearColor[0], c.clearColor[1], c.clearColor[2], c.clearColor[3]};
      fb.fillColorF(x0, y0, x1, y1, px, colorMask);
    }
  }
  if ((mask & GL_DEPTH_BUFFER_BIT) && fb.hasDepth() && c.depth.writeMask)
    fb.fillDepth(x0, y0, x1, y1, fb.depthBits == 16 ? mesa::clearDepthZ16(c.depth.clear) : mesa::clearDepthZ24(c.depth.clear));
}

void Context::exec_Viewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (width < 0 || height < 0) {
    c.setError(GL_INVALID_VALUE);
    return;
  }
  // Clamped as Mesa does, which then returns early if nothing changes.
  glff::Viewport v = c.viewport;
  v.setRect(x, y, width, height);
  if (v == c.viewport) return;
  c.flushVertices();
  c.changed(GL_VIEWPORT_BIT);
  c.viewport = v;
}

void Context::exec_DepthRange(GLclampd nearVal, GLclampd farVal) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  // set_depth_range_no_notify compares the stored floats with the new doubles before clamping.
  if (static_cast<float>(c.viewport.nearVal) == nearVal && static_cast<float>(c.viewport.farVal) == farVal) return;
  c.flushVertices();
  c.changed(GL_VIEWPORT_BIT);
  c.viewport.nearVal = mesa::clampLikeMesa(nearVal, 0.0, 1.0);  // SATURATE: NaN gives 0
  c.viewport.farVal = mesa::clampLikeMesa(farVal, 0.0, 1.0);
}

void Context::exec_Scissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (width < 0 || height < 0) {
    c.setError(GL_INVALID_VALUE);
    return;
  }
  glff::Scissor& r = c.scissor;
  if (r.x == x && r.y == y && r.width == width && r.height == height) return;
  c.flushVertices();
  c.changed(GL_SCISSOR_BIT);
  r.x = x;
  r.y = y;
  r.width = width;
  r.height = height;
}

void Context::exec_PointSize(GLfloat size) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  // Mesa tests `size <= 0`, so a NaN size is accepted (and rasterizes as 1 pixel); an unchanged
  // size returns before the test (main/points.c).
  if (c.pointSize == size) return;
  if (size <= 0.0f) {
    c.setError(GL_INVALID_VALUE);
    return;
  }
  setState(c, GL_POINT_BIT, c.pointSize, size);
}

void Context::exec_LineWidth(GLfloat width) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  // As glPointSize: a NaN width is accepted (main/lines.c), and draws as width 1.
  if (c.lineWidth == width) return;
  if (width <= 0.0f) {
    c.setError(GL_INVALID_VALUE);
    return;
  }
  setState(c, GL_LINE_BIT, c.lineWidth, width);
}

void Context::exec_LineStipple(GLint factor, GLushort pattern) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  // No error for any factor: it is clamped to [1, 256], and an unchanged value marks no group.
  glff::LineStipple next = c.lineStipple;  // (Context::LineStipple hides the struct)
  next.factor = std::clamp(factor, 1, 256);
  next.pattern = pattern;
  setState(c, GL_LINE_BIT, c.lineStipple, next);
}

void Context::exec_Hint(GLenum target, GLenum mode) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  // _mesa_Hint checks the mode before the target.
  if (!oneOf(mode, {GL_FASTEST, GL_NICEST, GL_DONT_CARE})) return c.setError(GL_INVALID_ENUM);
  Hints& h = c.hints;
  switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT: return setState(c, GL_HINT_BIT, h.perspectiveCorrection, mode);
    case GL_POINT_SMOOTH_HINT: return setState(c, GL_HINT_BIT, h.pointSmooth, mode);
    case GL_LINE_SMOOTH_HINT: return setState(c, GL_HINT_BIT, h.lineSmooth, mode);
    case GL_POLYGON_SMOOTH_HINT: return setState(c, GL_HINT_BIT, h.polygonSmooth, mode);
    case GL_FOG_HINT: return setState(c, GL_HINT_BIT, h.fog, mode);
    case GL_GENERATE_MIPMAP_HINT: return setState(c, GL_HINT_BIT, h.generateMipmap, mode);
    case GL_TEXTURE_COMPRESSION_HINT: return setState(c, GL_HINT_BIT, h.textureCompression, mode);
    default: c.setError(GL_INVALID_ENUM);
  }
}

// --- Errors and synchronisation ---

GLenum Context::exec_GetError() {
  ContextImpl& c = *impl_;
  if (c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return 0;  // Mesa returns 0 here (ASSERT_OUTSIDE_BEGIN_END_WITH_RETVAL)
  }
  const GLenum e = c.error;
  c.error = GL_NO_ERROR;
  return e;
}

void Context::exec_Flush() {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  c.flushVertices();
  if (c.onFlush) c.onFlush();
}

void Context::exec_Finish() {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  c.flushVertices();
  if (c.onFlush) c.onFlush();
}

const GLubyte* Context::exec_GetString(GLenum name) {
  ContextImpl& c = *impl_;
  if (c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return nullptr;
  }
  static const std::string renderer = std::string("glff ") + version() + " (software fixed-function pipeline)";
  static const std::string versionString = std::string("1.5 glff ") + version();
  switch (name) {
    case GL_VENDOR: return reinterpret_cast<const GLubyte*>("glff");
    case GL_RENDERER: return reinterpret_cast<const GLubyte*>(renderer.c_str());
    case GL_VERSION: return reinterpret_cast<const GLubyte*>(versionString.c_str());
    case GL_EXTENSIONS:
      return reinterpret_cast<const GLubyte*>("GL_EXT_rescale_normal GL_EXT_separate_specular_color");
    default:
      c.setError(GL_INVALID_ENUM);
      return nullptr;
  }
}

std::string enumName(GLenum e) {
  static const std::map<GLenum, const char*> names = [] {
    std::map<GLenum, const char*> m;
#define GLFF_ENUM(name, value) m.emplace(static_cast<GLenum>(value), #name);
#include <glff/gl_enums.def>
#undef GLFF_ENUM
    return m;
  }();
  auto it = names.find(e);
  if (it != names.end()) return it->second;
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", e);
  return buf;
}

}  // namespace glff

namespace glff {

void Context::exec_PolygonMode(GLenum face, GLenum mode) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) {
    c.setError(GL_INVALID_ENUM);
    return;
  }
  if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) {
    c.setError(GL_INVALID_ENUM);
    return;
  }
  const GLenum front = face != GL_BACK ? mode : c.polygon.modeFront;
  const GLenum back = face != GL_FRONT ? mode : c.polygon.modeBack;
  if (front == c.polygon.modeFront && back == c.polygon.modeBack) return;
  c.flushVertices();
  c.changed(GL_POLYGON_BIT);
  c.polygon.modeFront = front;
  c.polygon.modeBack = back;
}

// No error but between glBegin and glEnd; any float is accepted (_mesa_polygon_offset_clamp).
void Context::exec_PolygonOffset(GLfloat factor, GLfloat units) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  Polygon& p = c.polygon;
  if (p.offsetFactor == factor && p.offsetUnits == units) return;
  c.flushVertices();
  c.changed(GL_POLYGON_BIT);
  p.offsetFactor = factor;
  p.offsetUnits = units;
}

}  // namespace glff

namespace glff {

namespace {

// Every factor is valid on both sides: Mesa accepts GL_SRC_ALPHA_SATURATE as a destination
// factor too (blend.c legal_dst_factor: with ARB_blend_func_extended, which llvmpipe exposes).
bool isBlendFactor(GLenum f) {
  switch (f) {
    case GL_ZERO: case GL_ONE: case GL_SRC_COLOR: case GL_ONE_MINUS_SRC_COLOR: case GL_DST_COLOR:
    case GL_ONE_MINUS_DST_COLOR: case GL_SRC_ALPHA: case GL_ONE_MINUS_SRC_ALPHA: case GL_DST_ALPHA:
    case GL_ONE_MINUS_DST_ALPHA: case GL_CONSTANT_COLOR: case GL_ONE_MINUS_CONSTANT_COLOR:
    case GL_CONSTANT_ALPHA: case GL_ONE_MINUS_CONSTANT_ALPHA: case GL_SRC_ALPHA_SATURATE:
      return true;
    default:
      return false;
  }
}

bool isBlendEquation(GLenum e) {
  return e == GL_FUNC_ADD || e == GL_FUNC_SUBTRACT || e == GL_FUNC_REVERSE_SUBTRACT || e == GL_MIN || e == GL_MAX;
}

}  // namespace

void Context::exec_BlendFuncSeparate(GLenum srcRGB, GLenum dstRGB, GLenum srcAlpha, GLenum dstAlpha) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (!isBlendFactor(srcRGB) || !isBlendFactor(dstRGB) || !isBlendFactor(srcAlpha) || !isBlendFactor(dstAlpha))
    return c.setError(GL_INVALID_ENUM);
  ColorOps& o = c.colorOps;
  if (o.srcRGB == srcRGB && o.dstRGB == dstRGB && o.srcAlpha == srcAlpha && o.dstAlpha == dstAlpha) return;
  c.flushVertices();
  c.changed(GL_COLOR_BUFFER_BIT);
  o.srcRGB = srcRGB;
  o.dstRGB = dstRGB;
  o.srcAlpha = srcAlpha;
  o.dstAlpha = dstAlpha;
}

void Context::exec_BlendFunc(GLenum sfactor, GLenum dfactor) { BlendFuncSeparate(sfactor, dfactor, sfactor, dfactor); }

void Context::exec_BlendEquation(GLenum mode) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (!isBlendEquation(mode)) return c.setError(GL_INVALID_ENUM);
  if (c.colorOps.equationRGB == mode && c.colorOps.equationAlpha == mode) return;
  c.flushVertices();
  c.changed(GL_COLOR_BUFFER_BIT);
  c.colorOps.equationRGB = c.colorOps.equationAlpha = mode;
}

void Context::exec_BlendColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  setState(c, GL_COLOR_BUFFER_BIT, c.colorOps.blendColor, Vec4{r, g, b, a});
}

void Context::exec_AlphaFunc(GLenum func, GLclampf ref) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (func < GL_NEVER || func > GL_ALWAYS) return c.setError(GL_INVALID_ENUM);
  ColorOps& o = c.colorOps;
  if (o.alphaFunc == func && o.alphaRefUnclamped == ref) return;  // alpha.c compares the unclamped value
  c.flushVertices();
  c.changed(GL_COLOR_BUFFER_BIT);
  o.alphaFunc = func;
  o.alphaRefUnclamped = ref;
  o.alphaRef = std::clamp(ref, 0.0f, 1.0f);  // what RGBA8 buffers compare with (alpha.c clamps)
}

void Context::exec_ColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  setState(c, GL_COLOR_BUFFER_BIT, c.colorOps.colorMask, std::array<bool, 4>{r != 0, g != 0, b != 0, a != 0});
}

}  // namespace glff
