// The C++ API through the installed package: one lit triangle into glff's own buffer.
#include <glff/context.h>

#include <cstdio>
#include <vector>

int main() {
  glff::Context gl;
  gl.setFramebuffer(8, 8, glff::ColorStorage::Unorm8);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Begin(GL_TRIANGLES);
  gl.Normal3f(0, 0, 1);
  gl.Vertex2f(-1, -1);
  gl.Vertex2f(1, -1);
  gl.Vertex2f(0, 1);
  gl.End();
  std::vector<uint8_t> px(8 * 8 * 4);
  gl.readRGBA8(px.data(), true);
  // Default material diffuse 0.8, light 0 white, ambient 0.2*0.2: 0.04 + 0.8 -> 214.
  const uint8_t v = px[(3 * 8 + 4) * 4];
  std::printf("centre red = %d\n", v);
  return v == 214 ? 0 : 1;
}
