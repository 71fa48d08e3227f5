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

void restoreEnables(ContextImpl& c, const Enables& e) {
  c.lighting.enabled = e.lighting;
  // Mesa pops enables through _mesa_set_enable: turning colour material back on copies the
  // current colour into the tracked material, as glEnable does (attrib.c pop_enable_group).
  const bool colorMaterialTurnsOn = e.colorMaterial && !c.lighting.colorMaterialEnabled;
  c.lighting.colorMaterialEnabled = e.colorMaterial;
  if (colorMaterialTurnsOn) c.updateColorMaterial();
  c.lighting.normalize = e.normalize;
  c.lighting.rescaleNormal = e.rescale;
  c.polygon.cullEnabled = e.cull;
  c.depth.test = e.depthTest;
  c.scissor.enabled = e.scissor;
  c.dither = e.dither;
  c.colorOps.blend = e.blend;
  c.colorOps.alphaTest = e.alphaTest;
  c.fog.enabled = e.fog;
  c.polygon.offsetFill = e.offsetFill;
  c.polygon.offsetLine = e.offsetLine;
  c.polygon.offsetPoint = e.offsetPoint;
  c.polygon.stipple = e.polygonStipple;
  c.lineStipple.enabled = e.lineStipple;
  // Mesa 22.3 saves the per-light enables in the enable group but pop_enable_group never restores
  // them (attrib.c); the lighting group does.
  c.storedCaps = e.stored;
}

}  // namespace

void Context::exec_PushAttrib(GLbitfield mask) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  auto& stack = c.attribStack;
  if (stack.size() >= kMaxAttribDepth) return c.setError(GL_STACK_OVERFLOW);
  if (mask & (GL_LIGHTING_BIT | GL_CURRENT_BIT)) c.materialPending = false;  // FLUSH_CURRENT (attrib.c)
  stack.push_back(AttribFrame{mask, c.popAttribState, c.current, enablesOf(c), c.lighting, c.matrixMode, c.lighting.normalize,
                        c.lighting.rescaleNormal, c.polygon, c.depth, c.colorOps, c.clearColor, c.dither,
                        c.viewport, c.scissor, c.pointSize, c.lineWidth, c.lineStipple, c.fog, c.hints,
                              c.polygonStipple, c.lists.base});
  c.popAttribState = 0;
}

void Context::exec_PopAttrib() {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  auto& stack = c.attribStack;
  if (stack.empty()) return c.setError(GL_STACK_UNDERFLOW);
  c.flushVertices();
  const AttribFrame s = stack.back();
  stack.pop_back();
  // Only the groups changed since the push come back (attrib.c). A change made inside a nested
  // push/pop to a group of this frame is forgotten with the nested frame's mask, as in Mesa.
  const GLbitfield m = s.mask & c.popAttribState;
  if (m & GL_CURRENT_BIT) {
    // An attribute in the vbo module's vertex format keeps its value: vbo copies it back over the
    // popped one at its next flush (vbo_exec_copy_to_current), before any draw or query reads it.
    const Current now = c.current;
    c.current = s.current;
    const unsigned f = c.perVertexAttribs;
    if (f & kAttribColor) c.current.color = now.color;
    if (f & kAttribNormal) c.current.normal = now.normal;
    if (f & kAttribSecondary) c.current.secondaryColor = now.secondaryColor;
    if (f & kAttribFog) c.current.fogCoord = now.fogCoord;
    if (f & kAttribEdge) c.current.edgeFlag = now.edgeFlag;
  }
  // Mesa pops the enable group before the lighting group (attrib.c _mesa_PopAttrib).
  if (m & GL_ENABLE_BIT) restoreEnables(c, s.enables);
  if (m & GL_LIGHTING_BIT) {
    if (c.modelview.top().isDirty()) c.modelview.top().analyse();  // before the per-light state (attrib.c)
    // Mesa restores the colour-material face and mode with _mesa_ColorMaterial (which flushes
    // current values) before it copies the saved materials back; a pending glMaterial that was
    // not flushed by then wins over the copy (attrib.c, vbo current values).
    if (c.lighting.colorMaterialFace != s.lighting.colorMaterialFace ||
        c.lighting.colorMaterialMode != s.lighting.colorMaterialMode)
      c.materialPending = false;
    const bool normalize = c.lighting.normalize, rescale = c.lighting.rescaleNormal;
    const auto materials = c.lighting.material;
    c.lighting = s.lighting;
    c.lighting.normalize = normalize;
    c.lighting.rescaleNormal = rescale;
    if (c.materialPending) c.lighting.material = materials;
  }
  if (m & GL_TRANSFORM_BIT) {
    c.matrixMode = s.matrixMode;
    c.lighting.normalize = s.normalize;
    c.lighting.rescaleNormal = s.rescale;
  }
  if (m & GL_FOG_BIT) {
    // Mesa pops the fog group through glFog for the enable, colour, density, start, end, index and
    // mode; the coordinate source and the distance mode stay as they are (attrib.c).
    const GLenum source = c.fog.coordSource, distance = c.fog.distanceMode;
    c.fog = s.fog;
    c.fog.coordSource = source;
    c.fog.distanceMode = distance;
  }
  if (m & GL_HINT_BIT) {
    // Every hint but GL_GENERATE_MIPMAP_HINT comes back (attrib.c).
    const GLenum mipmap = c.hints.generateMipmap;
    c.hints = s.hints;
    c.hints.generateMipmap = mipmap;
  }
  if (m & GL_POLYGON_BIT) c.polygon = s.polygon;
  if (m & GL_POLYGON_STIPPLE_BIT) c.polygonStipple = s.polygonStipple;
  if (m & GL_DEPTH_BUFFER_BIT) c.depth = s.depth;
  if (m & GL_COLOR_BUFFER_BIT) {
    c.colorOps = s.colorOps;
    c.clearColor = s.clearColor;
    c.dither = s.dither;
  }
  if (m & GL_VIEWPORT_BIT) c.viewport = s.viewport;
  if (m & GL_SCISSOR_BIT) c.scissor = s.scissor;
  if (m & GL_POINT_BIT) c.pointSize = s.pointSize;
  if (m & GL_LINE_BIT) {
    c.lineWidth = s.lineWidth;
    c.lineStipple = s.lineStipple;  // the enable, factor and pattern
  }
  if (m & GL_LIST_BIT) c.lists.base = s.listBase;
  // The recorded-only capabilities that these groups restore as well (attrib.c _mesa_PopAttrib).
  static constexpr struct { GLbitfield group; GLenum cap; } kGroupCaps[] = {
      {GL_LINE_BIT, GL_LINE_SMOOTH}, {GL_POINT_BIT, GL_POINT_SMOOTH}, {GL_POLYGON_BIT, GL_POLYGON_SMOOTH},
      {GL_COLOR_BUFFER_BIT, GL_COLOR_LOGIC_OP}, {GL_COLOR_BUFFER_BIT, GL_INDEX_LOGIC_OP}};
  for (const auto& g : kGroupCaps) {
    if (!(m & g.group)) continue;
    const auto saved = s.enables.stored.find(g.cap);
    const bool on = saved != s.enables.stored.end() && saved->second;
    c.storedCaps[g.cap] = on;
  }
  c.popAttribState = s.oldPopAttribState;
}

}  // namespace glff
