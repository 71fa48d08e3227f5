// The benchmark workloads of issue 9, written once as templates on the backend (MesaGL or
// glff::Context): a heavy lit mesh from client arrays or in immediate mode, and a model drawn
// frame after frame. glff-bench times them against Mesa in one process.
#pragma once

#include <GL/gl.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace glff::bench {

// A sphere of `slices` x `stacks` quads split into triangles: positions and normals (the unit
// sphere) and the triangle list's indices.
struct Mesh {
  std::vector<float> xyz, normal, st;  // st: longitude and latitude in [0, 1], for textures
  std::vector<uint32_t> indices;
  size_t triangles() const { return indices.size() / 3; }
};

inline Mesh sphereMesh(int slices, int stacks) {
  Mesh m;
  for (int j = 0; j <= stacks; ++j) {
    const double ph = M_PI * j / stacks;
    for (int i = 0; i <= slices; ++i) {
      const double th = 2 * M_PI * i / slices;
      const float n[3] = {static_cast<float>(std::sin(ph) * std::cos(th)), static_cast<float>(std::sin(ph) * std::sin(th)),
                          static_cast<float>(std::cos(ph))};
      for (float c : n) {
        m.xyz.push_back(c);
        m.normal.push_back(c);
      }
      m.st.push_back(static_cast<float>(i) / static_cast<float>(slices));
      m.st.push_back(static_cast<float>(j) / static_cast<float>(stacks));
    }
  }
  const uint32_t row = static_cast<uint32_t>(slices + 1);
  for (uint32_t j = 0; j < static_cast<uint32_t>(stacks); ++j)
    for (uint32_t i = 0; i < static_cast<uint32_t>(slices); ++i) {
      const uint32_t a = j * row + i, b = a + 1, c = a + row + 1, d = a + row;
      m.indices.insert(m.indices.end(), {a, d, c, a, c, b});
    }
  return m;
}

// Projection, eight positional, attenuated, specular lights and a shiny material.
template <class GL>
void litState(GL& gl, int width, int height, int lights) {
  gl.Viewport(0, 0, width, height);
  gl.ClearColor(0.1f, 0.1f, 0.15f, 1);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  const double aspect = static_cast<double>(width) / height;
  gl.Frustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.0, 10.0);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.Translatef(0, 0, -3);
  gl.Enable(GL_LIGHTING);
  for (int l = 0; l < lights; ++l) {
    const float a = 6.2831853f * l / lights;
    const GLfloat pos[] = {2 * std::cos(a), 2 * std::sin(a), 1.5f, 1};
    const GLfloat dif[] = {0.3f + 0.1f * static_cast<float>(l % 3), 0.25f, 0.4f - 0.03f * static_cast<float>(l), 1}, spec[] = {0.5f, 0.5f, 0.5f, 1};
    const GLenum L = GL_LIGHT0 + l;
    gl.Lightfv(L, GL_POSITION, pos);
    gl.Lightfv(L, GL_DIFFUSE, dif);
    gl.Lightfv(L, GL_SPECULAR, spec);
    gl.Lightf(L, GL_CONSTANT_ATTENUATION, 0.8f);
    gl.Lightf(L, GL_LINEAR_ATTENUATION, 0.1f);
    gl.Lightf(L, GL_QUADRATIC_ATTENUATION, 0.05f);
    gl.Enable(L);
  }
  const GLfloat ms[] = {0.8f, 0.8f, 0.8f, 1};
  gl.Materialfv(GL_FRONT, GL_SPECULAR, ms);
  gl.Materialf(GL_FRONT, GL_SHININESS, 40);
}

// A 256 x 256 RGB texture of noise over a checker board, its mipmaps built by GL_GENERATE_MIPMAP,
// trilinear, modulating the lit colour with the specular colour added after it (the lit, textured
// model of most legacy programs).
template <class GL>
void texturedState(GL& gl) {
  std::vector<uint8_t> texels(256 * 256 * 3);
  uint32_t x = 12345;
  for (int j = 0; j < 256; ++j)
    for (int i = 0; i < 256; ++i)
      for (int c = 0; c < 3; ++c) {
        x = x * 1664525u + 1013904223u;
        const int checker = ((i / 32) + (j / 32)) % 2 ? 200 : 60;
        texels[(j * 256 + i) * 3 + c] = static_cast<uint8_t>(checker + static_cast<int>(x >> 27));
      }
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 256, 256, 0, GL_RGB, GL_UNSIGNED_BYTE, texels.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  gl.Enable(GL_TEXTURE_2D);
}

// The mesh from client arrays (glDrawElements), or per vertex in immediate mode; with `textured`,
// its texture coordinates too.
template <class GL>
void drawMesh(GL& gl, const Mesh& m, bool immediate, bool textured = false) {
  if (!immediate) {
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.EnableClientState(GL_NORMAL_ARRAY);
    if (textured) gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
    gl.VertexPointer(3, GL_FLOAT, 0, m.xyz.data());
    gl.NormalPointer(GL_FLOAT, 0, m.normal.data());
    if (textured) gl.TexCoordPointer(2, GL_FLOAT, 0, m.st.data());
    gl.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(m.indices.size()), GL_UNSIGNED_INT, m.indices.data());
    gl.DisableClientState(GL_VERTEX_ARRAY);
    gl.DisableClientState(GL_NORMAL_ARRAY);
    gl.DisableClientState(GL_TEXTURE_COORD_ARRAY);
    return;
  }
  gl.Begin(GL_TRIANGLES);
  for (uint32_t i : m.indices) {
    if (textured) gl.TexCoord2fv(&m.st[2 * i]);
    gl.Normal3fv(&m.normal[3 * i]);
    gl.Vertex3fv(&m.xyz[3 * i]);
  }
  gl.End();
}

}  // namespace glff::bench
