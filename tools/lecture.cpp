// The main job: the lecture's lit teapot (the "OpenGL Lighting" slide: light at (1,10,-1,1), red
// ambient/diffuse, white specular, shininess 50, local viewer, two-sided), in both variants of the
// "Lighting Coordinates" slide — rotating object (light given before glRotate) and rotating view
// (light given after it) — rendered with glff and with Mesa's OSMesa, written as PNGs with their
// difference, and reported with timings.
//
//   glff-lecture [--out DIR] [--size N] [--angle DEGREES]
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <glff/glu_shapes.h>

#include "backends.h"
#include "image_diff.h"

namespace {

using namespace glff::conformance;

// The slide's code, as a template so both backends run the very same calls.
template <class GL>
void lectureTeapot(GL& gl, float angle, bool rotatingView, int w, int h) {
  GLfloat lpos[] = {1.0, 10.0, -1.0, 1.0};
  GLfloat La[] = {1.0, 1.0, 1.0, 1.0};
  GLfloat Lid[] = {1.0, 1.0, 1.0, 1.0};
  GLfloat Lis[] = {1.0, 1.0, 1.0, 1.0};
  GLfloat ka[] = {1.0, 0.0, 0.0, 1.0};
  GLfloat kd[] = {1.0, 0.0, 0.0, 1.0};
  GLfloat ks[] = {1.0, 1.0, 1.0, 1.0};
  gl.ClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  glff::shapes::perspective(gl, 40.0, double(w) / h, 1.0, 20.0);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
#define BOTHSIDES GL_FRONT_AND_BACK
  gl.LightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);  // the slide writes GL_LIGHT_MODEL_TWO_SIDED
  glff::shapes::lookAt(gl, 0.0, 2.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  if (!rotatingView) gl.Lightfv(GL_LIGHT0, GL_POSITION, lpos);
  gl.Rotatef(angle, 0, 1, 0);
  if (rotatingView) gl.Lightfv(GL_LIGHT0, GL_POSITION, lpos);
  gl.Lightfv(GL_LIGHT0, GL_AMBIENT, La);
  gl.Lightfv(GL_LIGHT0, GL_DIFFUSE, Lid);
  gl.Lightfv(GL_LIGHT0, GL_SPECULAR, Lis);
  gl.Materialfv(BOTHSIDES, GL_AMBIENT, ka);
  gl.Materialfv(BOTHSIDES, GL_DIFFUSE, kd);
  gl.Materialfv(BOTHSIDES, GL_SPECULAR, ks);
  gl.Materialf(BOTHSIDES, GL_SHININESS, 50.0);
  glff::shapes::solidTeapot(gl, 1.0);
#undef BOTHSIDES
}

}  // namespace

int main(int argc, char** argv) {
  std::string outDir = "out";
  int size = 512;
  float angle = 60.0f;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) outDir = argv[++i];
    else if (a == "--size" && i + 1 < argc) size = std::atoi(argv[++i]);
    else if (a == "--angle" && i + 1 < argc) angle = static_cast<float>(std::atof(argv[++i]));
    else {
      std::fprintf(stderr, "usage: %s [--out DIR] [--size N] [--angle DEGREES]\n", argv[0]);
      return 2;
    }
  }
  std::filesystem::create_directories(outDir);
  std::printf("reference: %s\n", mesaDescription().c_str());
  RenderSettings rs;
  rs.width = rs.height = size;
  const uint8_t clear[4] = {26, 26, 38, 255};
  for (bool view : {false, true}) {
    const char* variant = view ? "rotating-view" : "rotating-object";
    const Image mesa = renderMesa(rs, [&](MesaGL& gl) { lectureTeapot(gl, angle, view, size, size); });
    const Image ours = renderGlff(rs, [&](glff::Context& gl) { lectureTeapot(gl, angle, view, size, size); });
    const DiffStats d = compare(mesa, ours, clear);
    std::string err;
    const std::string base = outDir + "/lecture-" + variant;
    if (!writePng(base + "-mesa.png", mesa, &err) || !writePng(base + "-glff.png", ours, &err) ||
        !writeDiffPng(base + "-diff.png", mesa, ours, clear, &err)) {
      std::fprintf(stderr, "%s\n", err.c_str());
      return 2;
    }
    std::printf("%-16s %s\n", variant, d.to_string().c_str());
    std::printf("%-16s render: glff %.2f ms, Mesa %.2f ms (ratio %.1fx); with context: glff %.2f ms, Mesa %.2f ms\n",
                "", ours.renderMs, mesa.renderMs, mesa.renderMs / ours.renderMs, ours.totalMs, mesa.totalMs);
    std::printf("%-16s wrote %s-{mesa,glff,diff}.png\n", "", base.c_str());
  }
  return 0;
}
