// What glPushAttrib saves: copies of the state structs of each group (api_attrib.cpp).
#pragma once

#include <map>

#include "state.h"
#include "texture.h"

namespace glff {

// The enables GL_ENABLE_BIT covers, gathered so one copy can be saved and restored.
struct Enables {
  bool lighting, colorMaterial, normalize, rescale, cull, depthTest, scissor, dither, blend, alphaTest, fog;
  bool offsetFill, offsetLine, offsetPoint, polygonStipple, lineStipple;
  std::array<bool, kMaxLights> lights;
  std::map<GLenum, bool> stored;
};

struct AttribFrame {
  GLbitfield mask;
  GLbitfield oldPopAttribState;  // ctx->PopAttribState at the push (OldPopAttribStateMask)
  Current current;
  Enables enables;
  Lighting lighting;
  GLenum matrixMode;
  bool normalize, rescale;
  Polygon polygon;
  DepthState depth;
  ColorOps colorOps;
  Vec4 clearColor;
  bool dither;
  Viewport viewport;
  Scissor scissor;
  float pointSize, lineWidth;
  LineStipple lineStipple;
  Fog fog;
  Hints hints;
  StipplePattern polygonStipple;
  GLuint listBase;
  TextureFrame texture;  // GL_TEXTURE_BIT only
};


}  // namespace glff
