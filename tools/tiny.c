/* A tiny OSMesa program as a whole process: create a context, draw a lit sphere of 1200
 * triangles at 128x128, read the pixels back, exit. Built twice, against Mesa (glff-tiny-mesa)
 * and against glff's drop-in (glff-tiny-glff); glff-bench --tiny runs both as child processes and
 * compares their wall time and peak memory. Prints a checksum of the pixels and the process's
 * peak resident memory in KiB (VmHWM: after exec, this program's own). */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

int main(void) {
  enum { W = 128, H = 128, SLICES = 30, STACKS = 20 };
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  static uint8_t buf[W * H * 4];
  if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) return 1;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat pos[] = {1, 1, 2, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1.2, 1.2, -1.2, 1.2, -2, 2);
  glMatrixMode(GL_MODELVIEW);
  glBegin(GL_TRIANGLES);
  for (int j = 0; j < STACKS; ++j)
    for (int i = 0; i < SLICES; ++i) {
      const int q[6][2] = {{i, j}, {i, j + 1}, {i + 1, j + 1}, {i, j}, {i + 1, j + 1}, {i + 1, j}};
      for (int k = 0; k < 6; ++k) {
        const double th = 2 * M_PI * q[k][0] / SLICES, ph = M_PI * q[k][1] / STACKS;
        const float n[3] = {(float)(sin(ph) * cos(th)), (float)(sin(ph) * sin(th)), (float)cos(ph)};
        glNormal3fv(n);
        glVertex3fv(n);
      }
    }
  glEnd();
  static uint8_t out[W * H * 4];
  glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out);
  uint32_t sum = 0;
  for (int i = 0; i < W * H * 4; ++i) sum = sum * 31 + out[i];
  OSMesaDestroyContext(ctx);
  long peak = -1;
  char line[256];
  FILE *f = fopen("/proc/self/status", "r");
  while (f && fgets(line, sizeof line, f))
    if (sscanf(line, "VmHWM: %ld", &peak) == 1) break;
  if (f) fclose(f);
  printf("%08x %ld\n", sum, peak);
  return 0;
}
