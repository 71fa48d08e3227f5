// validate(): derives, once per draw, what the stages need from the GL state: the lighting key,
// per-light vectors in the space lighting runs in, light products, the MVP and the viewport
// transform. Mesa does the same work in _mesa_update_state (light.c, prog_statevars.c, st atoms).
#pragma once

#include <array>
#include <string>

#include "context_impl.h"
#include "mesa_rules.h"

namespace glff {

// Which parts of the lighting equation this state needs. The lighting stage specialises on it;
// the general kernel reads the same fields at run time (lighting.cpp).
struct LightingKey {
  bool enabled = false;     // GL_LIGHTING
  bool eyeSpace = false;    // Mesa's _NeedEyeCoords; false: lighting in object space
  bool localViewer = false;
  bool twoSide = false;
  bool separateSpecular = false;
  bool shininessZero = false;  // ffvertex_prog material_shininess_is_zero: no half vectors at all
  bool normalize = false;
  bool rescale = false;
  bool needVertexPosition = false;  // positional lights or local viewer
  // Material properties (MaterialBit) per face that vary per vertex: from the vertex colour
  // (colour material, only when the colour is per vertex) or from glMaterial between vertices.
  std::array<unsigned, 2> tracked{0, 0};
  std::array<unsigned, 2> varyingMat{0, 0};
  // The back face takes a light product from the vertex (two-sided, with the back ambient,
  // diffuse or specular per vertex): Mesa 22.3's vertex program then writes only its red channel
  // (lighting.cpp, FfvpTemps).
  bool backProductQuirk = false;
  int lightCount = 0;
  std::string to_string() const;
};

struct LightDerived {
  bool positional = false;
  bool spot = false;
  bool attenuated = false;  // distance attenuation is computed (positional and not (1,0,0))
  float VPinf[3] = {};      // directional: normalised _Position (STATE_LIGHT_POSITION_NORMALIZED)
  float Hinf[3] = {};       // directional, infinite viewer (STATE_LIGHT_HALF_VECTOR)
  float P[3] = {};          // positional: _Position divided by its w
  float spotDir[3] = {};    // _NormSpotDirection
  float cosCutoff = 0;
  float spotExponent = 0;
  float k[3] = {1, 0, 0};   // constant, linear, quadratic attenuation
  float ambient[3] = {}, diffuse[3] = {}, specular[3] = {};  // the light's own colours
  // Light products a_cli*a_cm, d_cli*d_cm, s_cli*s_cm per face (STATE_LIGHTPROD, C float).
  float prodAmbient[2][3] = {}, prodDiffuse[2][3] = {}, prodSpecular[2][3] = {};
};

enum class TexGenMode : uint8_t { None, ObjectLinear, EyeLinear, SphereMap, ReflectionMap, NormalMap };

// How the vertex program turns the object normal into the one lighting and texgen use
// (ffvertex_prog.c get_transformed_normal): untouched, or through the inverse-transpose modelview
// in eye space, then normalised or multiplied by STATE_NORMAL_SCALE.
struct NormalRule {
  bool raw = true;         // the object normal as it is
  bool eyeSpace = false;   // through the modelview's inverse-transpose
  bool normalize = false;  // GL_NORMALIZE
  bool multiply = false;   // by `scale` (left out where it is exactly 1)
  float scale = 1.0f;
};

// Where the vertex program takes the fog coordinate from (ffvertex_prog.c translate_fog_distance_mode).
enum class FogSource { None, EyePlaneAbs, EyePlane, EyeRadial, Attribute };

struct DerivedState {
  Precision precision = Precision::Mesa;  // the context's (never Default)
  LightingKey key;
  std::array<LightDerived, kMaxLights> lights;
  // e_cm + a_cs*a_cm per face, alpha = the face's diffuse alpha (STATE_LIGHTMODEL_SCENECOLOR).
  float sceneColor[2][4] = {};
  float lightModelAmbient[3] = {};
  float shininess[2] = {0, 0};
  float emission[2][3] = {};
  float materialAmbient[2][3] = {};
  float eyeZDir[3] = {0, 0, 1};

  float mvp[16] = {};        // clipFromObject, column-major (ctx->_ModelProjectMatrix)
  const Matrix* eyeFromObject = nullptr;
  const Lighting* lighting = nullptr;  // the state the precise lighting kernel reads whole

  // Window transform in gallium coordinates (y down): xw = fma(x_ndc, scale, translate).
  float vpScale[3] = {}, vpTranslate[3] = {};
  bool colorSum = false;     // secondary colour added per fragment
  bool flat = false;

  FogSource fogSource = FogSource::None;  // None: fog is off
  // Lighting computed the whole eye position (a positional light, or a local viewer with non-zero
  // shininess), and build_fog reads its z instead of a DP4 of its own.
  bool fogEyeFromLighting = false;
  // Computed here, in the caller's floating-point mode, as Mesa computes them while validating state:
  // the fragment program's fog constants and the polygon-offset units of llvmpipe's setup.
  mesa::FogConstants fogConstants{};
  float setupOffsetUnits = 0.0f;

  // Texture unit 0 as the fragment program samples it (texture.h); with it on, the vertex program
  // outputs the texture coordinates, through the texture matrix when that is not the identity
  // (ffvertex_prog.c build_texture_transform, texmat_enabled).
  TextureDraw texture;
  bool texMatrix = false;
  float texMatrixM[16] = {};
  // Texgen per coordinate (translate_texgen), None where the coordinate is copied from the vertex;
  // eye-plane modes make the whole vertex program work in eye space (TEXGEN_NEED_EYE_COORD).
  std::array<TexGenMode, 4> texGen{};
  float texGenPlane[4][4] = {};  // the object or eye plane each linear mode takes
  bool texGenOn = false;
  // What the modes read (ffvertex_prog.c build_texture_transform): the eye position (EYE_LINEAR,
  // SPHERE_MAP, REFLECTION_MAP), the eye-space normal (SPHERE_MAP, REFLECTION_MAP, NORMAL_MAP), and
  // the normalised eye position (SPHERE_MAP, REFLECTION_MAP).
  bool texGenEyePosition = false, texGenNormal = false, texGenEyeDirection = false;
  // The normal lighting and texgen read (get_transformed_normal).
  NormalRule normalRule;
};

void validate(ContextImpl& ctx, DerivedState& out);

}  // namespace glff
