// glPushAttrib / glPopAttrib (GL 1.5 section 6.1.14, table 6.x "attribute" column): the server
// state groups glff implements, saved as copies of the state structs and restored group by group.
// Mesa's stack depth is 16 (MAX_ATTRIB_STACK_DEPTH).
#include "context_impl.h"

namespace glff {

namespace {

constexpr size_t kMaxAttribDepth = 16;

Enables enablesOf(const ContextImpl& c) {
  Enables e{c.lighting.enabled, c.lighting.colorMaterialEnabled, c.lighting.normalize, c.lighting.rescaleNormal,
            c.polygon.cullEnabled, c.depth.test, c.scissor.enabled, c.dither, c.colorOps.blend,
            c.colorOps.alphaTest, c.fog.enabled, c.polygon.offsetFill, c.polygon.offsetLine,
            c.polygon.offsetPoint, c.polygon.stipple, c.lineStipple.enabled, {}, c.storedCaps};
  for (int i = 0; i < kMaxLights; ++i) e.lights[i] = c.lighting.lights[i].enabled;
  return e;
}

// Whether two enable sets differ in the capabilities of `caps` (recorded-only ones included).
bool storedDiffer(const Enables& a, const Enables& b, std::initializer_list<GLenum> caps) {
  auto get = [](const Enables& e, GLenum cap) {
    const auto it = e.stored.find(cap);
    return it != e.stored.end() && it->second;
  };
  for (GLenum cap : caps)
    if (get(a, cap) != get(b, cap)) return true;
  return false;
}

// pop_enable_group (attrib.c): each enable that differs goes back through _mesa_set_enable, in
// Mesa's order. Only the flushes matter between them (a FLUSH_VERTICES copies vbo's format to
// the current state and empties it), and colour material, which copies the current colour:
// first the alpha test, blending and the clip planes, then colour material, then the rest.
void popEnableGroup(ContextImpl& c, const Enables& e) {
  const Enables now = enablesOf(c);
  if (now.alphaTest != e.alphaTest || now.blend != e.blend ||
      storedDiffer(now, e, {GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_CLIP_PLANE2, GL_CLIP_PLANE3, GL_CLIP_PLANE4, GL_CLIP_PLANE5}))
    c.flushVertices();
  c.colorOps.alphaTest = e.alphaTest;
  c.colorOps.blend = e.blend;
  if (now.colorMaterial != e.colorMaterial) setCapability(c, GL_COLOR_MATERIAL, e.colorMaterial);
  Enables rest = enablesOf(c);
  rest.lights = e.lights;  // not restored by this group (Mesa 22.3 saves them but pop_enable_group skips them)
  if (!(rest.lighting == e.lighting && rest.normalize == e.normalize && rest.rescale == e.rescale &&
        rest.cull == e.cull && rest.depthTest == e.depthTest && rest.scissor == e.scissor && rest.dither == e.dither &&
        rest.fog == e.fog && rest.offsetFill == e.offsetFill && rest.offsetLine == e.offsetLine &&
        rest.offsetPoint == e.offsetPoint && rest.polygonStipple == e.polygonStipple &&
        rest.lineStipple == e.lineStipple && rest.stored == e.stored))
    c.flushVertices();
  c.lighting.enabled = e.lighting;
  c.lighting.normalize = e.normalize;
  c.lighting.rescaleNormal = e.rescale;
  c.polygon.cullEnabled = e.cull;
  c.depth.test = e.depthTest;
  c.scissor.enabled = e.scissor;
  c.dither = e.dither;
  c.fog.enabled = e.fog;
  c.polygon.offsetFill = e.offsetFill;
  c.polygon.offsetLine = e.offsetLine;
  c.polygon.offsetPoint = e.offsetPoint;
  c.polygon.stipple = e.polygonStipple;
  c.lineStipple.enabled = e.lineStipple;
  c.storedCaps = e.stored;
}

// The lighting group as _mesa_PopAttrib restores it: the enable, the light sources and the model
// (copied), each light's enable, the shade model, glColorMaterial's face and mode (which flushes
// and, with colour material on, copies the current colour), the colour-material enable, and last
// the materials, copied over whatever colour material wrote.
void popLightingGroup(ContextImpl& c, const Lighting& s) {
  Lighting& L = c.lighting;
  if (L.enabled != s.enabled) setCapability(c, GL_LIGHTING, s.enabled);
  if (c.modelview.top().isDirty()) c.modelview.top().analyse();
  for (int i = 0; i < kMaxLights; ++i) {
    const bool enabled = L.lights[i].enabled;
    L.lights[i] = s.lights[i];
    L.lights[i].enabled = enabled;
  }
  L.model = s.model;
  for (int i = 0; i < kMaxLights; ++i)
    if (L.lights[i].enabled != s.lights[i].enabled) setCapability(c, GL_LIGHT0 + i, s.lights[i].enabled);
  setState(c, GL_LIGHTING_BIT, L.shadeModel, s.shadeModel);
  setColorMaterial(c, s.colorMaterialFace, s.colorMaterialMode);
  if (L.colorMaterialEnabled != s.colorMaterialEnabled) setCapability(c, GL_COLOR_MATERIAL, s.colorMaterialEnabled);
  L.material = s.material;
}

// A group restored by setters that flush when a value changes (FLUSH_VERTICES): here, one flush
// when anything differs, then the copy.
template <class T>
void popFlushing(ContextImpl& c, T& now, const T& saved) {
  if (!(now == saved)) c.flushVertices();
  now = saved;
}

}  // namespace

void Context::exec_PushAttrib(GLbitfield mask) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  auto& stack = c.attribStack;
  if (stack.size() >= kMaxAttribDepth) return c.setError(GL_STACK_OVERFLOW);
  // The current values and the materials are saved after vbo has copied its format to them.
  if (mask & (GL_CURRENT_BIT | GL_LIGHTING_BIT)) c.flushCurrent();
  stack.push_back(AttribFrame{mask, c.popAttribState, c.current, enablesOf(c), c.lighting, c.matrixMode, c.lighting.normalize,
                              c.lighting.rescaleNormal, c.polygon, c.depth, c.colorOps, c.clearColor, c.dither,
                              c.viewport, c.scissor, c.pointSize, c.lineWidth, c.lineStipple, c.fog, c.hints,
                              c.polygonStipple, c.lists.base, {}});
  if (mask & GL_TEXTURE_BIT) stack.back().texture = pushTextureGroup(c);
  c.popAttribState = 0;
}

// _mesa_PopAttrib: the groups changed since the push, in Mesa's order. Between the groups, vbo's
// flushes decide whether a value in its vertex format reaches the restored state now or later.
void Context::exec_PopAttrib() {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  c.flushVertices();
  auto& stack = c.attribStack;
  if (stack.empty()) return c.setError(GL_STACK_UNDERFLOW);
  const AttribFrame s = stack.back();
  stack.pop_back();
  if (s.mask & GL_CURRENT_BIT) c.flushCurrent();  // before PopAttribState is applied
  // Only the groups changed since the push come back (attrib.c). A change made inside a nested
  // push/pop to a group of this frame is forgotten with the nested frame's mask, as in Mesa.
  const GLbitfield m = s.mask & c.popAttribState;
  auto saved = [&](GLenum cap) {
    const auto it = s.enables.stored.find(cap);
    return it != s.enables.stored.end() && it->second;
  };
  // The recorded-only capabilities that a group restores besides the enable group.
  auto popCaps = [&](std::initializer_list<GLenum> caps) {
    bool differ = false;
    for (GLenum cap : caps) differ |= c.storedCap(cap) != saved(cap);
    if (differ) c.flushVertices();
    for (GLenum cap : caps) c.storedCaps[cap] = saved(cap);
  };
  if (m & GL_COLOR_BUFFER_BIT) {
    c.clearColor = s.clearColor;  // glClearColor does not flush
    if (!(c.colorOps == s.colorOps) || c.dither != s.dither) c.flushVertices();
    c.colorOps = s.colorOps;
    c.dither = s.dither;
    popCaps({GL_COLOR_LOGIC_OP, GL_INDEX_LOGIC_OP});
  }
  if (m & GL_CURRENT_BIT) c.current = s.current;  // a copy: no flush
  if (m & GL_DEPTH_BUFFER_BIT) {
    DepthState d = s.depth;
    d.clear = c.depth.clear;
    popFlushing(c, c.depth, d);
    c.depth.clear = s.depth.clear;  // glClearDepth does not flush
  }
  if (m & GL_ENABLE_BIT) popEnableGroup(c, s.enables);
  if (m & GL_FOG_BIT) {
    // Mesa pops the fog group through glFog for the enable, colour, density, start, end, index and
    // mode; the coordinate source and the distance mode stay as they are (attrib.c).
    Fog f = s.fog;
    f.coordSource = c.fog.coordSource;
    f.distanceMode = c.fog.distanceMode;
    popFlushing(c, c.fog, f);
  }
  if (m & GL_HINT_BIT) {
    // Every hint but GL_GENERATE_MIPMAP_HINT comes back (attrib.c).
    Hints h = s.hints;
    h.generateMipmap = c.hints.generateMipmap;
    popFlushing(c, c.hints, h);
  }
  if (m & GL_LIGHTING_BIT) popLightingGroup(c, s.lighting);
  if (m & GL_LINE_BIT) {
    if (c.lineWidth != s.lineWidth || !(c.lineStipple == s.lineStipple)) c.flushVertices();
    c.lineWidth = s.lineWidth;
    c.lineStipple = s.lineStipple;  // the enable, factor and pattern
    popCaps({GL_LINE_SMOOTH});
  }
  if (m & GL_LIST_BIT) c.lists.base = s.listBase;
  if (m & GL_POINT_BIT) {
    if (c.pointSize != s.pointSize) c.flushVertices();
    c.pointSize = s.pointSize;
    popCaps({GL_POINT_SMOOTH});
  }
  if (m & GL_POLYGON_BIT) {
    popFlushing(c, c.polygon, s.polygon);
    popCaps({GL_POLYGON_SMOOTH});
  }
  if (m & GL_POLYGON_STIPPLE_BIT) c.polygonStipple = s.polygonStipple;
  if (m & GL_SCISSOR_BIT) popFlushing(c, c.scissor, s.scissor);
  if (m & GL_TEXTURE_BIT) {
    popTextureGroup(c, s.texture);
    popCaps({GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T,
             GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q});
  }
  if (m & GL_TRANSFORM_BIT) {
    if (c.matrixMode != s.matrixMode || c.lighting.normalize != s.normalize || c.lighting.rescaleNormal != s.rescale)
      c.flushVertices();
    c.matrixMode = s.matrixMode;
    c.lighting.normalize = s.normalize;
    c.lighting.rescaleNormal = s.rescale;
  }
  if (m & GL_VIEWPORT_BIT) c.viewport = s.viewport;  // a copy: no flush
  c.popAttribState = s.oldPopAttribState;
}

}  // namespace glff
