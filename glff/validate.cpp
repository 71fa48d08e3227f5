#include "validate.h"

#include <algorithm>
#include <bit>
#include <cstring>

#include <sstream>

#include "mesa_rules.h"

namespace glff {

std::array<unsigned, 2> Lighting::trackedMask() const {
  if (!colorMaterialEnabled) return {0, 0};
  unsigned bits = 0;
  switch (colorMaterialMode) {
    case GL_AMBIENT: bits = kMatAmbient; break;
    case GL_DIFFUSE: bits = kMatDiffuse; break;
    case GL_SPECULAR: bits = kMatSpecular; break;
    case GL_EMISSION: bits = kMatEmission; break;
    case GL_AMBIENT_AND_DIFFUSE: bits = kMatAmbient | kMatDiffuse; break;
  }
  const bool front = colorMaterialFace != GL_BACK;
  const bool back = colorMaterialFace != GL_FRONT;
  return {front ? bits : 0u, back ? bits : 0u};
}

std::string LightingKey::to_string() const {
  std::ostringstream s;
  s << "lighting=" << enabled << " lights=" << lightCount << " space=" << (eyeSpace ? "eye" : "object")
    << " localViewer=" << localViewer << " twoSide=" << twoSide << " separateSpecular=" << separateSpecular
    << " shininessZero=" << shininessZero << " normalize=" << normalize << " rescale=" << rescale
    << " tracked=" << tracked[0] << "/" << tracked[1] << " perVertexMaterial=" << varyingMat[0] << "/"
    << varyingMat[1];
  return s.str();
}

namespace {

void mul3(float* out, const float* a, const float* b) {
  out[0] = a[0] * b[0];
  out[1] = a[1] * b[1];
  out[2] = a[2] * b[2];
}

// The viewport transform of _mesa_get_viewport_xform (main/viewport.c) flipped for OSMesa's
// Y_0_TOP framebuffer by st_update_viewport (st_atom_viewport.c).
void viewportTransform(const ContextImpl& ctx, DerivedState& out) {
  const Viewport& vp = ctx.viewport;
  const float halfW = 0.5f * static_cast<float>(vp.width);
  const float halfH = 0.5f * static_cast<float>(vp.height);
  out.vpScale[0] = halfW;
  out.vpTranslate[0] = halfW + static_cast<float>(vp.x);
  out.vpScale[1] = -halfH;
  out.vpTranslate[1] = static_cast<float>(ctx.fb.height) - (halfH + static_cast<float>(vp.y));
  out.vpScale[2] = static_cast<float>(0.5 * (vp.farVal - vp.nearVal));
  out.vpTranslate[2] = static_cast<float>(0.5 * (vp.nearVal + vp.farVal));
}

}  // namespace

namespace {

// get_transformed_normal's choices, with STATE_NORMAL_SCALE (light.c update_modelview_scale).
NormalRule normalRule(const Matrix& mv, bool eyeSpace, bool normalize, bool rescale) {
  NormalRule r;
  r.eyeSpace = eyeSpace;
  r.normalize = normalize;
  r.raw = !eyeSpace && !normalize && rescale;
  r.scale = modelViewInvScale(mv, eyeSpace);
  r.multiply = !normalize && eyeSpace == rescale && r.scale != 1.0f;
  return r;
}

// _mesa_test_texobj_completeness for a 1D or 2D texture, as the fragment program sees it, at a draw
// with its target enabled (update_ff_texture_state).
enum class Completeness { Incomplete, NoLevels, Complete };

// Complete: the base level defined, and with a mipmap minification filter every level down to 1x1
// (or the max level), each half the one above, of the same internal format. An incomplete texture
// turns the unit off. MAX_LEVEL below BASE_LEVEL makes only the mipmap incomplete, and Mesa's test
// returns before it updates _MaxLevel: with a non-mipmap filter the texture counts as complete, st's
// sampler view runs from BASE_LEVEL to the stale _MaxLevel, and where that is below BASE_LEVEL
// llvmpipe's view has no level: every texel (0, 0, 0, 0), GL_CLAMP's border colour still blended in
// (measured in every environment and base format, and after a draw that left _MaxLevel higher).
// The same early return skips the test for the base image, so with none st_finalize_texture works
// on nothing and Mesa crashes at the draw: glff leaves the unit off (docs/robustness.md).
Completeness completeness(TextureObject& t) {
  if (t.baseLevel >= kMaxTextureLevels) return Completeness::Incomplete;
  const TextureImage& base = t.levels[t.baseLevel];
  const bool mipmapFilter = t.minFilter != GL_NEAREST && t.minFilter != GL_LINEAR;
  if (!base.defined() || (t.baseLevel > t.maxLevel && mipmapFilter)) return Completeness::Incomplete;
  if (t.baseLevel > t.maxLevel) return t.mesaMaxLevel < t.baseLevel ? Completeness::NoLevels : Completeness::Complete;
  const int log2Size = std::bit_width(static_cast<unsigned>(std::max(base.width, base.height))) - 1;
  t.mesaMaxLevel = std::min({t.maxLevel, t.baseLevel + log2Size, kMaxTextureLevels - 1});
  if (!mipmapFilter) return Completeness::Complete;
  int w = base.width, h = base.height;
  for (int level = t.baseLevel + 1; level <= t.mesaMaxLevel && (w > 1 || h > 1); ++level) {
    w = std::max(w / 2, 1);
    h = std::max(h / 2, 1);
    const TextureImage& img = t.levels[level];
    if (img.width != w || img.height != h || img.internalFormat != base.internalFormat)
      return Completeness::Incomplete;
  }
  return Completeness::Complete;
}

// What the fragment program samples on unit 0 (texstate.c update_texture_state): the enabled
// target of highest priority (cube map, 3D, 2D, 1D); only 2D is implemented.
// Texgen on unit 0 (texgen.c state, update_texgen, translate_texgen): only with the unit on.
void validateTexGen(const ContextImpl& ctx, DerivedState& out) {
  static constexpr GLenum kEnables[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};
  for (int j = 0; j < 4; ++j) {
    if (!ctx.storedCap(kEnables[j])) continue;
    const TexGen& g = ctx.textures.unit.gen[j];
    switch (g.mode) {
      case GL_OBJECT_LINEAR: out.texGen[j] = TexGenMode::ObjectLinear; break;
      case GL_EYE_LINEAR: out.texGen[j] = TexGenMode::EyeLinear; break;
      case GL_SPHERE_MAP: out.texGen[j] = TexGenMode::SphereMap; break;
      case GL_REFLECTION_MAP: out.texGen[j] = TexGenMode::ReflectionMap; break;
      case GL_NORMAL_MAP: out.texGen[j] = TexGenMode::NormalMap; break;
    }
    std::memcpy(out.texGenPlane[j], g.mode == GL_OBJECT_LINEAR ? g.objectPlane : g.eyePlane, sizeof out.texGenPlane[j]);
    out.texGenOn = true;
    const bool reflect = g.mode == GL_SPHERE_MAP || g.mode == GL_REFLECTION_MAP;
    out.texGenEyePosition |= reflect || g.mode == GL_EYE_LINEAR;
    out.texGenNormal |= reflect || g.mode == GL_NORMAL_MAP;
    out.texGenEyeDirection |= reflect;
  }
}

void validateTexture(ContextImpl& ctx, DerivedState& out) {
  TextureDraw& td = out.texture;
  td = TextureDraw{};
  out.texGen = {};
  out.texGenOn = out.texGenEyePosition = out.texGenNormal = out.texGenEyeDirection = false;
  if (ctx.storedCap(GL_TEXTURE_3D) || ctx.storedCap(GL_TEXTURE_CUBE_MAP))
    warnUnimplemented("3D and cube-map texturing", "drawn with the 2D or 1D texture, or untextured");
  // update_ff_texture_state takes the first enabled target, by priority (2D before 1D), whose
  // texture is complete; with none the unit is off (measured against OSMesa for every environment).
  TextureObject* chosen = nullptr;
  Completeness c = Completeness::Incomplete;
  if (ctx.storedCap(GL_TEXTURE_2D)) c = completeness(*ctx.textures.unit.bound2D), chosen = ctx.textures.unit.bound2D.get();
  if (c == Completeness::Incomplete && ctx.storedCap(GL_TEXTURE_1D))
    c = completeness(*ctx.textures.unit.bound1D), chosen = ctx.textures.unit.bound1D.get();
  if (c == Completeness::Incomplete) return;
  const TextureObject& t = *chosen;
  td.enabled = true;
  td.noLevels = c == Completeness::NoLevels;
  td.oneD = chosen == ctx.textures.unit.bound1D.get();
  validateTexGen(ctx, out);
  td.envMode = ctx.textures.unit.envMode;
  // The environment colour reaches the fragment program clamped to [0, 1], with a float buffer too
  // (measured: conformance/scenes/texture/env-blend-rgb-linear-float-out-of-range-color.scene).
  std::copy(ctx.textures.unit.envColor, ctx.textures.unit.envColor + 4, td.envColor);
  Matrix& tm = ctx.texture.top();
  tm.analyse();
  out.texMatrix = tm.type != MatrixType::Identity;
  std::memcpy(out.texMatrixM, tm.m, sizeof out.texMatrixM);
  // The sampler view and state (st_sampler_view.c, st_convert_sampler, lp_sampler_static_*):
  // levels from the base level to _MaxLevel, the filters split into image and mip parts, the LOD
  // state. research/texturing/round3/NOTES.md measured each rule.
  const TextureImage& base = t.levels[t.baseLevel];
  td.image = &base;
  td.first = t.baseLevel;
  // The view's last level; with MAX_LEVEL below BASE_LEVEL the filter is not a mipmap one, and only
  // the base level is sampled.
  td.last = t.baseLevel > t.maxLevel ? td.first : t.mesaMaxLevel;
  for (int l = td.first; l <= td.last; ++l) td.levels[l] = &t.levels[l];
  td.filter = t.magFilter;
  td.wrapS = t.wrapS;
  td.wrapT = td.oneD ? GL_CLAMP_TO_EDGE : t.wrapT;  // a 1D texture has no t axis (its one row)
  // The 8-bit sampler takes GL_REPEAT and GL_CLAMP_TO_EDGE alone (lp_is_simple_wrap_mode).
  td.aos = oneOf(td.wrapS, {GL_REPEAT, GL_CLAMP_TO_EDGE}) && oneOf(td.wrapT, {GL_REPEAT, GL_CLAMP_TO_EDGE});
  // The resource's level-0 size is the base level's times 2^base: a power of two where that is.
  td.potS = mesa::powerOfTwo(base.width);
  td.potT = mesa::powerOfTwo(base.height);
  switch (t.minFilter) {
    case GL_NEAREST_MIPMAP_NEAREST: td.minFilter = GL_NEAREST, td.mipFilter = GL_NEAREST; break;
    case GL_LINEAR_MIPMAP_NEAREST: td.minFilter = GL_LINEAR, td.mipFilter = GL_NEAREST; break;
    case GL_NEAREST_MIPMAP_LINEAR: td.minFilter = GL_NEAREST, td.mipFilter = GL_LINEAR; break;
    case GL_LINEAR_MIPMAP_LINEAR: td.minFilter = GL_LINEAR, td.mipFilter = GL_LINEAR; break;
    default: td.minFilter = t.minFilter, td.mipFilter = GL_NONE; break;
  }
  td.lodBias = mesa::quantizeLodBias(t.lodBias) + mesa::quantizeLodBias(ctx.textures.unit.lodBias);
  td.minLod = t.minLod > 0.0f ? t.minLod : 0.0f;  // MAX2(min_lod, 0)
  td.maxLod = t.maxLod;
  if (td.mipFilter != GL_NONE || td.minFilter != td.filter) {
    td.minMaxLodEqual = td.minLod == td.maxLod;
    td.applyMinLod = !td.minMaxLodEqual && td.minLod > 0.0f;
    td.applyMaxLod = !td.minMaxLodEqual && td.maxLod < 14.0f;  // PIPE_MAX_TEXTURE_LEVELS - 1
  }
  // lp_build_sample_soa_code: a view of level 0 alone samples without the mip filter.
  if (td.last == 0 && td.maxLod > 0.0f) td.mipFilter = GL_NONE;
  td.lodSelect = td.mipFilter != GL_NONE || td.minFilter != td.filter;
  // The border colour as the sampler sees it: clamped, then swizzled like a texel of the base
  // format (RGB: R, G, B, 1; L: R, R, R, 1; A: 0, 0, 0, A; I: R, R, R, R; LA: R, R, R, A).
  float b[4];
  std::copy(t.borderColor, t.borderColor + 4, b);  // clamped when set
  switch (td.image->baseFormat) {
    case GL_RGB: b[3] = 1; break;
    case GL_LUMINANCE: b[1] = b[2] = b[0], b[3] = 1; break;
    case GL_ALPHA: b[0] = b[1] = b[2] = 0; break;
    case GL_INTENSITY: b[1] = b[2] = b[3] = b[0]; break;
    case GL_LUMINANCE_ALPHA: b[1] = b[2] = b[0]; break;
  }
  std::copy(b, b + 4, td.borderColor);
  td.combine = ctx.textures.unit.combine;
  if (td.envMode == GL_COMBINE || td.envMode == GL_COMBINE4_NV)
    for (const auto* sources : {&td.combine.sourceRGB, &td.combine.sourceA})
      for (GLenum src : *sources)
        if (src > GL_TEXTURE0 && src < GL_TEXTURE0 + 8)
          warnUnimplemented("GL_COMBINE sources from texture units other than 0", "they read as zero");
}

}  // namespace

void validate(ContextImpl& ctx, DerivedState& out) {
  Matrix& mv = ctx.modelview.top();
  Matrix& proj = ctx.projection.top();
  mv.analyse();
  proj.analyse();
  // _mesa_update_modelview_project: P * MV with Mesa's product (m_matrix.c).
  const Matrix mvp = multiply(proj, mv);
  std::memcpy(out.mvp, mvp.m, sizeof out.mvp);
  out.eyeFromObject = &mv;
  out.lighting = &ctx.lighting;
  viewportTransform(ctx, out);

  const Fog& fog = ctx.fog;
  out.fogSource = FogSource::None;
  out.fogEyeFromLighting = false;
  if (fog.enabled) {
    if (fog.coordSource == GL_FOG_COORDINATE) out.fogSource = FogSource::Attribute;
    else if (fog.distanceMode == GL_EYE_RADIAL_NV) out.fogSource = FogSource::EyeRadial;
    else if (fog.distanceMode == GL_EYE_PLANE) out.fogSource = FogSource::EyePlane;
    else out.fogSource = FogSource::EyePlaneAbs;
    out.fogConstants = mesa::fogConstants(fog.start, fog.end, fog.density);
  }
  // llvmpipe_update_derived builds the setup key before draw_vbo turns on flush-to-zero.
  out.setupOffsetUnits = mesa::offsetUnits(ctx.polygon.offsetUnits, ctx.fb.depthBits);

  validateTexture(ctx, out);

  out.precision = ctx.config.precision;
  const Lighting& L = ctx.lighting;
  LightingKey& key = out.key;
  key = LightingKey{};
  out.flat = L.shadeModel == GL_FLAT;
  key.enabled = L.enabled;
  // _mesa_update_tnl_spaces: texgen from eye coordinates or normals (TEXGEN_NEED_EYE_COORD) puts
  // the whole vertex program, lighting included, in eye space.
  const bool texGenEye = out.texGenEyePosition || out.texGenNormal;
  if (!L.enabled) {
    out.colorSum = false;  // GL_COLOR_SUM is not implemented yet; secondary colour only with lighting
    out.normalRule = normalRule(mv, texGenEye, L.normalize, L.rescaleNormal);
    return;
  }

  // _mesa_update_lighting (light.c): which lights are on, and whether lighting needs eye space.
  bool anyPositional = false, anySpot = false;
  for (int i = 0; i < kMaxLights; ++i) {
    const LightSource& l = L.lights[i];
    if (!l.enabled) continue;
    anyPositional |= l.positional();
    anySpot |= l.spot();
  }
  key.localViewer = L.model.localViewer;
  key.twoSide = L.model.twoSide;
  key.separateSpecular = L.model.colorControl == GL_SEPARATE_SPECULAR_COLOR;
  key.needVertexPosition = anyPositional || key.localViewer;
  const bool needVertices = anyPositional || anySpot || key.separateSpecular || key.localViewer;
  // _mesa_update_tnl_spaces: lighting under a modelview that is not length-preserving (by its
  // flags, which glLoadIdentity leaves sticky) also needs eye coordinates.
  key.eyeSpace = needVertices || !mv.isLengthPreserving() || texGenEye;
  key.normalize = L.normalize;
  key.rescale = L.rescaleNormal;
  // set_material_flags (ffvertex_prog.c): colour material reads the vertex colour only when the
  // colour is per vertex; otherwise the material state, which glColor has already updated.
  const unsigned varying = ctx.perVertexAttribs;
  if (varying & kAttribColor) key.tracked = L.trackedMask();
  for (int f = 0; f < 2; ++f)
    for (int prop = 0; prop < 5; ++prop)
      if (varying & (kAttribMaterial0 << (2 * prop + f))) key.varyingMat[f] |= 1u << prop;
  out.colorSum = key.separateSpecular;
  key.backProductQuirk =
      key.twoSide && ((key.tracked[1] | key.varyingMat[1]) & (kMatAmbient | kMatDiffuse | kMatSpecular)) != 0;

  // check_active_shininess: shininess 0 on the faces in use and not per vertex.
  auto activeShininess = [&](int f) {
    return (key.varyingMat[f] & kMatShininess) != 0 || L.material[f].shininess != 0.0f;
  };
  key.shininessZero = !activeShininess(0) && (!key.twoSide || !activeShininess(1));
  // Fast mode leaves out the back faces' lighting where culling hides every back face (after the
  // choice above, which two-sided lighting changes for the front face too).
  if (out.precision == Precision::Fast && key.twoSide && ctx.polygon.cullEnabled && ctx.polygon.cullFace != GL_FRONT)
    key.twoSide = false;
  key.backProductQuirk = key.backProductQuirk && key.twoSide;

  out.normalRule = normalRule(mv, key.eyeSpace, key.normalize, key.rescale);

  // compute_light_positions (light.c): _EyeZDir, _Position, _NormSpotDirection.
  if (key.eyeSpace) {
    out.eyeZDir[0] = 0;
    out.eyeZDir[1] = 0;
    out.eyeZDir[2] = 1;
  } else {
    const float z[3] = {0, 0, 1};
    transformNormal(out.eyeZDir, z, mv.m);
  }

  for (int f = 0; f < 2; ++f) {
    const Material& m = L.material[f];
    out.shininess[f] = m.shininess;
    for (int c = 0; c < 3; ++c) {
      out.emission[f][c] = m.emission[c];
      out.materialAmbient[f][c] = m.ambient[c];
      // _BaseColor = e_cm + a_cs * a_cm (ACC_SCALE_3V in _mesa_update_material).
      out.sceneColor[f][c] = m.emission[c] + L.model.ambient[c] * m.ambient[c];
    }
    out.sceneColor[f][3] = m.diffuse[3];
  }
  for (int c = 0; c < 3; ++c) out.lightModelAmbient[c] = L.model.ambient[c];

  int n = 0;
  for (int i = 0; i < kMaxLights; ++i) {
    const LightSource& l = L.lights[i];
    if (!l.enabled) continue;
    LightDerived& d = out.lights[n++];
    d = LightDerived{};
    d.positional = l.positional();
    d.spot = l.spot();
    d.attenuated = d.positional && l.attenuated();
    float pos[4];
    if (key.eyeSpace) {
      std::memcpy(pos, l.eyePosition.data(), sizeof pos);
    } else {
      transformPoint(pos, mv.inv, l.eyePosition.data());
    }
    if (!d.positional) {
      // STATE_LIGHT_POSITION_NORMALIZED and STATE_LIGHT_HALF_VECTOR (prog_statevars.c).
      std::memcpy(d.VPinf, pos, sizeof d.VPinf);
      mesa::normalize3fv(d.VPinf);
      for (int c = 0; c < 3; ++c) d.Hinf[c] = d.VPinf[c] + out.eyeZDir[c];
      mesa::normalize3fv(d.Hinf);
    } else {
      const float wInv = 1.0f / pos[3];
      for (int c = 0; c < 3; ++c) d.P[c] = pos[c] * wInv;
    }
    if (d.spot) {
      if (key.eyeSpace) {
        std::memcpy(d.spotDir, l.spotDirection.data(), sizeof d.spotDir);
        mesa::normalize3fv(d.spotDir);
      } else {
        float dir[3];
        std::memcpy(dir, l.spotDirection.data(), sizeof dir);
        mesa::normalize3fv(dir);
        transformNormal(d.spotDir, dir, mv.m);
      }
      mesa::normalize3fv(d.spotDir);
      d.cosCutoff = l.cosCutoff;
      d.spotExponent = l.spotExponent;
    }
    d.k[0] = l.constantAttenuation;
    d.k[1] = l.linearAttenuation;
    d.k[2] = l.quadraticAttenuation;
    for (int c = 0; c < 3; ++c) {
      d.ambient[c] = l.ambient[c];
      d.diffuse[c] = l.diffuse[c];
      d.specular[c] = l.specular[c];
    }
    for (int f = 0; f < 2; ++f) {
      mul3(d.prodAmbient[f], l.ambient.data(), L.material[f].ambient.data());
      mul3(d.prodDiffuse[f], l.diffuse.data(), L.material[f].diffuse.data());
      mul3(d.prodSpecular[f], l.specular.data(), L.material[f].specular.data());
    }
  }
  key.lightCount = n;
  // build_lighting asks for the eye position for a positional light (VP), and for the local
  // viewer's direction only where a specular term is computed.
  out.fogEyeFromLighting = n > 0 && (anyPositional || (key.localViewer && !key.shininessZero));
}

}  // namespace glff
