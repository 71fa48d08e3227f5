// glFog* (GL 1.5 section 3.10) with Mesa 22.3's argument rules (main/fog.c): every form ends in
// the float-vector form; the scalar forms pass (param, 0, 0, 0), so glFogf(GL_FOG_COLOR, x) is
// accepted; enum-valued parameters are converted float -> int -> enum; a negative density is
// GL_INVALID_VALUE (NaN is not negative and is stored); GL_FOG_DISTANCE_MODE_NV (NV_fog_distance,
// always exposed by Mesa) is accepted beside the GL 1.5 pnames.
#include <array>
#include "context_impl.h"
#include "mesa_rules.h"

namespace glff {

namespace {

// (GLenum)(GLint)f as x86 computes it: a value outside the int range (or NaN) becomes INT_MIN,
// which is no valid enum.
GLenum enumParam(float f) {
  if (!(f > -2147483649.0f && f < 2147483648.0f)) return static_cast<GLenum>(INT32_MIN);
  return static_cast<GLenum>(static_cast<GLint>(f));
}

void fogfv(ContextImpl& c, GLenum pname, const GLfloat* p) {
  Fog& fog = c.fog;
  switch (pname) {
    case GL_FOG_MODE: {
      const GLenum m = enumParam(p[0]);
      if (!oneOf(m, {GL_LINEAR, GL_EXP, GL_EXP2})) return c.setError(GL_INVALID_ENUM);
      return setState(c, GL_FOG_BIT, fog.mode, m);
    }
    case GL_FOG_DENSITY:
      if (p[0] < 0.0f) return c.setError(GL_INVALID_VALUE);
      return setState(c, GL_FOG_BIT, fog.density, p[0]);
    case GL_FOG_START: return setState(c, GL_FOG_BIT, fog.start, p[0]);
    case GL_FOG_END: return setState(c, GL_FOG_BIT, fog.end, p[0]);
    case GL_FOG_INDEX: return setState(c, GL_FOG_BIT, fog.index, p[0]);
    case GL_FOG_COLOR: {
      // Mesa compares the stored (clamped) colour with the new unclamped one before it flushes.
      if (fog.color[0] == p[0] && fog.color[1] == p[1] && fog.color[2] == p[2] && fog.color[3] == p[3]) return;
      c.flushVertices();
      c.changed(GL_FOG_BIT);
      for (int i = 0; i < 4; ++i) fog.color[i] = mesa::saturate(p[i]);
      return;
    }
    case GL_FOG_COORDINATE_SOURCE: {
      const GLenum s = enumParam(p[0]);
      if (!oneOf(s, {GL_FOG_COORDINATE, GL_FRAGMENT_DEPTH})) return c.setError(GL_INVALID_ENUM);
      return setState(c, GL_FOG_BIT, fog.coordSource, s);
    }
    case GL_FOG_DISTANCE_MODE_NV: {
      const GLenum m = enumParam(p[0]);
      if (!oneOf(m, {GL_EYE_RADIAL_NV, GL_EYE_PLANE, GL_EYE_PLANE_ABSOLUTE_NV})) return c.setError(GL_INVALID_ENUM);
      return setState(c, GL_FOG_BIT, fog.distanceMode, m);
    }
    default:
      c.setError(GL_INVALID_ENUM);
  }
}

// How many values glFog reads for a pname (save_Fogfv).
int fogParamCount(GLenum pname) { return pname == GL_FOG_COLOR ? 4 : 1; }

}  // namespace

void Context::exec_Fogfv(GLenum pname, const GLfloat* params) {
  if (params) {
    std::array<GLfloat, 4> a{};
    std::copy(params, params + fogParamCount(pname), a.begin());
    if (!listCompileState(*impl_, [=](Context& x) { x.Fogfv(pname, a.data()); })) return;
  }
  GLFF_OUTSIDE_BEGIN_END(*impl_);
  if (!params) return;
  fogfv(*impl_, pname, params);
}

void Context::exec_Fogf(GLenum pname, GLfloat param) {
  const GLfloat p[4] = {param, 0, 0, 0};
  Fogfv(pname, p);
}

void Context::exec_Fogi(GLenum pname, GLint param) {
  // Compiled, save_Fogi goes through save_Fogiv, so a colour converts as integer components; run
  // at once, _mesa_Fogi passes the value on as a float.
  if (listRecording(*impl_)) {
    const GLint a[4] = {param, 0, 0, 0};
    return Fogiv(pname, a);
  }
  const GLfloat p[4] = {static_cast<GLfloat>(param), 0, 0, 0};
  Fogfv(pname, p);
}

namespace {

// glFogiv's values as the float form takes them (_mesa_Fogiv). save_Fogiv, which compiles them,
// does not know GL_FOG_DISTANCE_MODE_NV and passes zeros, an error when the list runs.
void fogivToFloats(GLenum pname, const GLint* params, bool compiling, GLfloat p[4]) {
  switch (pname) {
    case GL_FOG_DISTANCE_MODE_NV:
      if (compiling) break;
      [[fallthrough]];
    case GL_FOG_MODE: case GL_FOG_DENSITY: case GL_FOG_START: case GL_FOG_END: case GL_FOG_INDEX:
    case GL_FOG_COORDINATE_SOURCE:
      p[0] = static_cast<GLfloat>(params[0]);
      break;
    case GL_FOG_COLOR:
      for (int i = 0; i < 4; ++i) p[i] = mesa::intToFloat(params[i]);
      break;
    default:
      break;  // the error comes from the float form
  }
}

}  // namespace

void Context::exec_Fogiv(GLenum pname, const GLint* params) {
  ContextImpl& c = *impl_;
  GLfloat p[4] = {0, 0, 0, 0};
  if (params && listRecording(c)) {
    fogivToFloats(pname, params, true, p);
    return Fogfv(pname, p);  // compiled as glFogfv (and run so under GL_COMPILE_AND_EXECUTE)
  }
  GLFF_OUTSIDE_BEGIN_END(c);
  if (!params) return;
  fogivToFloats(pname, params, false, p);
  fogfv(c, pname, p);
}

}  // namespace glff
