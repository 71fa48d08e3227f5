/* A C program written for Mesa's OSMesa, unchanged: it must build both with
 *   cc osmesa_program.c -lOSMesa -lGLU
 * and with
 *   cc osmesa_program.c $(pkg-config --cflags --libs glff-osmesa) -lGLU
 * and write the same bytes. It uses GLU (gluPerspective, gluLookAt, a quadric sphere and
 * cylinder), whose own gl* calls must land in whichever library provides them. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#define W 160
#define H 120

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s OUT.rgba\n", argv[0]);
    return 2;
  }
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
  unsigned char *buffer = malloc(W * H * 4);
  if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
    fprintf(stderr, "OSMesa context failed\n");
    return 1;
  }
  GLfloat lpos[] = {1.0f, 2.0f, 3.0f, 0.0f};
  GLfloat red[] = {0.9f, 0.2f, 0.1f, 1.0f};
  GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
  glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  gluPerspective(40.0, (double)W / H, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  gluLookAt(0.0, 1.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glLightfv(GL_LIGHT0, GL_POSITION, lpos);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
  GLUquadric *q = gluNewQuadric();
  gluQuadricNormals(q, GLU_SMOOTH);
  glPushMatrix();
  glTranslatef(-1.0f, 0.0f, 0.0f);
  gluSphere(q, 1.0, 24, 16);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.3f, -0.8f, 0.0f);
  glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
  gluCylinder(q, 0.6, 0.2, 1.6, 20, 4);
  glPopMatrix();
  gluDeleteQuadric(q);
  glFinish();
  GLint w = 0, h = 0, bpv = 0;
  void *depth = NULL;
  OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &depth);
  FILE *f = fopen(argv[1], "wb");
  if (!f) return 1;
  fwrite(buffer, 1, W * H * 4, f);
  if (depth) fwrite(depth, 1, (size_t)w * h * bpv, f);
  fclose(f);
  printf("%s\n", (const char *)glGetString(GL_RENDERER));
  OSMesaDestroyContext(ctx);
  free(buffer);
  return 0;
}
