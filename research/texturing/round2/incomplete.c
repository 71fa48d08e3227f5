/* incomplete.c: what a fixed-function textured draw does with incomplete / missing
 * textures, with 1D+2D both enabled, and with no glTexCoord ever given.
 * Each case: a fresh OSMesa RGBA context, 16x16, a quad with 4 different vertex colours.
 * Compared pixel by pixel with (a) the same draw with texturing disabled and
 * (b) the expected "texel (0,0,0,1)" result, or the expected texel. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

#define N 16
static unsigned char buf[N * N * 4], ref[N * N * 4];
static OSMesaContext ctx;

static void begin(void) {
  ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
  OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, N, N);
  memset(buf, 0, sizeof buf);
  glViewport(0, 0, N, N);
  glClearColor(0, 0, 0, 0); glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_DITHER);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
}
static void end(void) { glFinish(); OSMesaDestroyContext(ctx); }

static const float vc[4][4] = {{0.1f, 0.2f, 0.9f, 0.3f}, {0.8f, 0.3f, 0.2f, 0.6f},
                               {0.5f, 0.9f, 0.4f, 1.0f}, {0.3f, 0.7f, 0.6f, 0.9f}};
static const float vx[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
static void quad(int with_tc, float s, float t) {
  glBegin(GL_QUADS);
  for (int i = 0; i < 4; i++) {
    glColor4fv(vc[i]);
    if (with_tc) glTexCoord2f(s, t);
    glVertex2fv(vx[i]);
  }
  glEnd();
}
static void reference(void) { /* no texturing at all */
  begin(); quad(1, 0.5f, 0.5f); end(); memcpy(ref, buf, sizeof buf);
}
static unsigned char tex4[4 * 4 * 4];
static void mk2d(GLuint *id, GLenum minf) {
  glGenTextures(1, id); glBindTexture(GL_TEXTURE_2D, *id);
  if (minf) glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, minf);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex4);
}
/* count pixels equal to ref, and equal to f(ref) for the texel-(0,0,0,1) hypothesis */
static void report(const char *name, GLenum env) {
  int same = 0, blackmod = 0;
  for (int i = 0; i < N * N; i++) {
    if (!memcmp(buf + 4 * i, ref + 4 * i, 4)) same++;
    /* texel (0,0,0,1): MODULATE -> (0,0,0,a); REPLACE -> (0,0,0,255) */
    unsigned char e[4] = {0, 0, 0, env == GL_REPLACE ? 255 : ref[4 * i + 3]};
    if (!memcmp(buf + 4 * i, e, 4)) blackmod++;
  }
  printf("%-52s env %-8s: %3d/%d = untextured, %3d/%d = texel(0,0,0,1); px(0,0)=%u,%u,%u,%u\n", name,
         env == GL_MODULATE ? "MODULATE" : env == GL_REPLACE ? "REPLACE" : env == GL_DECAL ? "DECAL" :
         env == GL_BLEND ? "BLEND" : "ADD", same, N * N, blackmod, N * N, buf[0], buf[1], buf[2], buf[3]);
}

int main(void) {
  for (int i = 0; i < 64; i++) tex4[i] = (unsigned char)(37 * i + 11);
  for (int i = 0; i < 16; i++) tex4[4 * i + 3] = (unsigned char)(100 + 9 * i);
  reference();
  GLenum envs[5] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD};
  for (int e = 0; e < 5; e++) {
    GLuint id;
    float ec[4] = {0.3f, 0.6f, 0.9f, 0.2f};
    /* A: level 0 only, default min filter NEAREST_MIPMAP_LINEAR */
    begin(); glEnable(GL_TEXTURE_2D); mk2d(&id, 0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, envs[e]); glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ec);
    quad(1, 0.5f, 0.5f); end(); report("A level0 only, min=NEAREST_MIPMAP_LINEAR", envs[e]);
    /* B: texture object 0, never specified */
    begin(); glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, envs[e]); glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ec);
    quad(1, 0.5f, 0.5f); end(); report("B object 0 never specified", envs[e]);
    /* C: level 0 of width 0 (and height 0), min filter NEAREST */
    begin(); glEnable(GL_TEXTURE_2D); glGenTextures(1, &id); glBindTexture(GL_TEXTURE_2D, id);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, envs[e]); glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ec);
    quad(1, 0.5f, 0.5f); end(); report("C level0 0x0, min=NEAREST", envs[e]);
    begin(); glEnable(GL_TEXTURE_2D); glGenTextures(1, &id); glBindTexture(GL_TEXTURE_2D, id);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex4);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, envs[e]); glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ec);
    quad(1, 0.5f, 0.5f); end(); report("C' level0 0x4, min=NEAREST", envs[e]);
    /* C'': a complete texture, then level 0 respecified with width 0 */
    begin(); glEnable(GL_TEXTURE_2D); mk2d(&id, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, envs[e]); glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ec);
    quad(1, 0.5f, 0.5f); end(); report("C'' complete 4x4, then level0 respecified 0x0", envs[e]);
  }
  /* 1D + 2D */
  {
    unsigned char red[4 * 4] = {255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255};
    unsigned char green[16 * 4];
    for (int i = 0; i < 16; i++) { green[4 * i] = 0; green[4 * i + 1] = 255; green[4 * i + 2] = 0; green[4 * i + 3] = 255; }
    const char *names[4] = {"D 1D(red)+2D(green) both complete", "E 1D(red) complete + 2D(green) incomplete (mipmap min)",
                            "F only 1D(red) enabled", "G 1D(red) incomplete + 2D(green) complete"};
    for (int c = 0; c < 4; c++) {
      GLuint t1, t2;
      begin();
      glGenTextures(1, &t1); glBindTexture(GL_TEXTURE_1D, t1);
      glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, c == 3 ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST);
      glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, red);
      glGenTextures(1, &t2); glBindTexture(GL_TEXTURE_2D, t2);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, c == 1 ? GL_NEAREST_MIPMAP_LINEAR : GL_NEAREST);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, green);
      glEnable(GL_TEXTURE_1D);
      if (c != 2) glEnable(GL_TEXTURE_2D);
      glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
      quad(1, 0.5f, 0.5f); end();
      int r = 0, g = 0, u = 0;
      for (int i = 0; i < N * N; i++) {
        unsigned char *p = buf + 4 * i;
        if (p[0] == 255 && p[1] == 0 && p[2] == 0 && p[3] == 255) r++;
        else if (p[0] == 0 && p[1] == 255 && p[2] == 0 && p[3] == 255) g++;
        else if (!memcmp(p, ref + 4 * i, 4)) u++;
      }
      printf("%-56s REPLACE: red(1D) %d, green(2D) %d, untextured %d of %d\n", names[c], r, g, u, N * N);
    }
  }
  /* no glTexCoord ever: current texcoord (0,0,0,1) */
  {
    GLenum filt[2] = {GL_NEAREST, GL_LINEAR};
    GLenum wraps[2] = {GL_REPEAT, GL_CLAMP_TO_EDGE};
    for (int f = 0; f < 2; f++) for (int w = 0; w < 2; w++) {
      GLuint id;
      begin(); glEnable(GL_TEXTURE_2D); mk2d(&id, filt[f]);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filt[f]);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wraps[w]);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wraps[w]);
      glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
      quad(0, 0, 0); end();
      int same = 0;
      for (int i = 0; i < N * N; i++) if (!memcmp(buf + 4 * i, buf, 4)) same++;
      printf("H no glTexCoord, %s %s REPLACE: %d/%d pixels equal px(0,0)=%u,%u,%u,%u\n",
             f ? "LINEAR " : "NEAREST", w ? "CLAMP_TO_EDGE" : "REPEAT", same, N * N, buf[0], buf[1], buf[2], buf[3]);
    }
  }
  printf("tex4 texel(0,0)=%u,%u,%u,%u texel(3,0)=%u,%u,%u,%u texel(0,3)=%u,%u,%u,%u texel(3,3)=%u,%u,%u,%u\n",
         tex4[0], tex4[1], tex4[2], tex4[3], tex4[12], tex4[13], tex4[14], tex4[15],
         tex4[48], tex4[49], tex4[50], tex4[51], tex4[60], tex4[61], tex4[62], tex4[63]);
  return 0;
}
