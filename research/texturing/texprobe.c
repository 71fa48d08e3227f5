/*
 * texprobe: render a scene described in a text file with Mesa's OSMesa
 * (llvmpipe) and dump the RGBA8 framebuffer.
 *
 * usage: texprobe scene.txt out.rgba
 *
 * scene file (whitespace separated tokens):
 *   fb W H
 *   tex w h IFMT FMT          (IFMT/FMT as GL enum numbers, decimal)
 *     followed by w*h*ncomp(FMT) byte values
 *   filter MIN MAG            (GL enums)
 *   wrap S T                  (GL enums)
 *   env MODE                  (GL enum)
 *   envcolor r g b a          (floats)
 *   border r g b a            (floats)
 *   ortho                     (glOrtho(0,W,0,H,-1,1); otherwise identity)
 *   pquads N                  (N per-pixel quads follow:
 *                              x y  s t  r g b a    -- constant attributes)
 *   pquads4 N                (like pquads with x y s t r q r g b a, glTexCoord4f)
 *   tris N                    (N triangles follow, 3 vertices each:
 *                              x y z w  s t r q  cr cg cb ca)
 *   level L w h IFMT FMT      (glTexImage2D level L of the bound texture; data follows,
 *                              w*h*ncomp(FMT) bytes; "level L w h IFMT FMT nodata" passes NULL)
 *   newtex                    (glGenTextures + bind, filters NEAREST; then use "level")
 *   texi PNAME VAL            (glTexParameteri(GL_TEXTURE_2D, PNAME, VAL))
 *   texf PNAME VAL            (glTexParameterf(GL_TEXTURE_2D, PNAME, VAL))
 *   envf TARGET PNAME VAL     (glTexEnvf)
 *   genmipext                 (glGenerateMipmap(GL_TEXTURE_2D) via glGetProcAddress)
 *   dumplevels FMT file       (glGetTexImage of every level that exists, FMT/UNSIGNED_BYTE,
 *                              written as "L w h" header line + raw bytes, one after another)
 *   glubuild w h IFMT FMT data  (gluBuild2DMipmaps; only in texprobe_glu, built with
 *                              gcc -DTP_GLU -O1 -o texprobe_glu texprobe.c -lOSMesa -lGLU)
 *   hexfloats                 (subsequent float tokens may be C99 hex floats;
 *                              strtof handles both anyway)
 *   end
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef TP_GLU
#include <GL/glu.h>
#endif

static FILE *in;
static char tok[256];

static const char *next(void) {
  if (fscanf(in, "%255s", tok) != 1) return NULL;
  return tok;
}
static long nexti(void) { next(); return strtol(tok, NULL, 0); }
static float nextf(void) { next(); return strtof(tok, NULL); }

static int ncomp(GLenum fmt) {
  switch (fmt) {
  case GL_RGBA: case GL_BGRA: return 4;
  case GL_RGB: return 3;
  case GL_LUMINANCE_ALPHA: return 2;
  default: return 1;
  }
}

int main(int argc, char **argv) {
  if (argc < 3) { fprintf(stderr, "usage: %s scene out.rgba\n", argv[0]); return 1; }
  in = fopen(argv[1], "r");
  if (!in) { perror(argv[1]); return 1; }
  int W = 64, H = 64;
  OSMesaContext ctx = NULL;
  unsigned char *buf = NULL;
  const char *t;
  while ((t = next())) {
    if (!strcmp(t, "fb")) {
      W = nexti(); H = nexti();
      ctx = OSMesaCreateContextExt(getenv("TP_BGRA") ? OSMESA_BGRA : OSMESA_RGBA, 0, 0, 0, NULL);
      buf = calloc((size_t)W * H, 4);
      if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "osmesa failed\n"); return 1;
      }
      glViewport(0, 0, W, H);
      glClearColor(0, 0, 0, 0);
      glClear(GL_COLOR_BUFFER_BIT);
      glDisable(GL_DITHER);
      glEnable(GL_TEXTURE_2D);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    } else if (!strcmp(t, "tex")) {
      int w = nexti(), h = nexti();
      GLenum ifmt = nexti(), fmt = nexti();
      int n = w * h * ncomp(fmt);
      unsigned char *d = malloc(n);
      for (int i = 0; i < n; i++) d[i] = (unsigned char)nexti();
      GLuint id;
      glGenTextures(1, &id);
      glBindTexture(GL_TEXTURE_2D, id);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glTexImage2D(GL_TEXTURE_2D, 0, ifmt, w, h, 0, fmt, GL_UNSIGNED_BYTE, d);
      free(d);
    } else if (!strcmp(t, "newtex")) {
      GLuint id;
      glGenTextures(1, &id);
      glBindTexture(GL_TEXTURE_2D, id);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    } else if (!strcmp(t, "level")) {
      int L = nexti(), w = nexti(), h = nexti();
      GLenum ifmt = nexti(), fmt = nexti();
      int n = w * h * ncomp(fmt);
      long pos = ftell(in);
      next();
      unsigned char *d = NULL;
      if (strcmp(tok, "nodata")) {
        fseek(in, pos, SEEK_SET);
        d = malloc(n > 0 ? n : 1);
        for (int i = 0; i < n; i++) d[i] = (unsigned char)nexti();
      }
      glTexImage2D(GL_TEXTURE_2D, L, ifmt, w, h, 0, fmt, GL_UNSIGNED_BYTE, d);
      free(d);
#ifdef TP_GLU
    } else if (!strcmp(t, "glubuild")) {   /* glubuild w h IFMT FMT data: gluBuild2DMipmaps */
      int w = nexti(), h = nexti();
      GLenum ifmt = nexti(), fmt = nexti();
      int n = w * h * ncomp(fmt);
      unsigned char *d = malloc(n);
      for (int i = 0; i < n; i++) d[i] = (unsigned char)nexti();
      GLint r = gluBuild2DMipmaps(GL_TEXTURE_2D, ifmt, w, h, fmt, GL_UNSIGNED_BYTE, d);
      if (r) fprintf(stderr, "gluBuild2DMipmaps: %d\n", r);
      free(d);
#endif
    } else if (!strcmp(t, "texi")) {
      GLenum pn = nexti(); GLint v = nexti();
      glTexParameteri(GL_TEXTURE_2D, pn, v);
    } else if (!strcmp(t, "texf")) {
      GLenum pn = nexti(); float v = nextf();
      glTexParameterf(GL_TEXTURE_2D, pn, v);
    } else if (!strcmp(t, "envf")) {
      GLenum tg = nexti(), pn = nexti(); float v = nextf();
      glTexEnvf(tg, pn, v);
    } else if (!strcmp(t, "genmipext")) {
      void (*gm)(GLenum) = (void (*)(GLenum))OSMesaGetProcAddress("glGenerateMipmap");
      if (!gm) gm = (void (*)(GLenum))OSMesaGetProcAddress("glGenerateMipmapEXT");
      if (!gm) { fprintf(stderr, "no glGenerateMipmap\n"); return 1; }
      gm(GL_TEXTURE_2D);
    } else if (!strcmp(t, "dumplevels")) {
      GLenum fmt = nexti(); next();
      FILE *o = fopen(tok, "wb");
      glPixelStorei(GL_PACK_ALIGNMENT, 1);
      for (int L = 0; L < 16; L++) {
        GLint w = 0, h = 0;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, L, GL_TEXTURE_WIDTH, &w);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, L, GL_TEXTURE_HEIGHT, &h);
        if (w <= 0 || h <= 0) continue;
        size_t n = (size_t)w * h * ncomp(fmt);
        unsigned char *d = malloc(n);
        glGetTexImage(GL_TEXTURE_2D, L, fmt, GL_UNSIGNED_BYTE, d);
        fprintf(o, "%d %d %d\n", L, w, h);
        fwrite(d, 1, n, o);
        free(d);
      }
      fclose(o);
    } else if (!strcmp(t, "filter")) {
      GLenum mn = nexti(), mg = nexti();
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mn);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mg);
    } else if (!strcmp(t, "wrap")) {
      GLenum s = nexti(), tt = nexti();
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, s);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, tt);
    } else if (!strcmp(t, "env")) {
      glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, nexti());
    } else if (!strcmp(t, "envcolor")) {
      float c[4]; for (int i = 0; i < 4; i++) c[i] = nextf();
      glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
    } else if (!strcmp(t, "border")) {
      float c[4]; for (int i = 0; i < 4; i++) c[i] = nextf();
      glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, c);
    } else if (!strcmp(t, "ortho")) {
      glMatrixMode(GL_PROJECTION); glLoadIdentity();
      glOrtho(0, W, 0, H, -1, 1);
      glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    } else if (!strcmp(t, "identity")) {
      glMatrixMode(GL_PROJECTION); glLoadIdentity();
      glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    } else if (!strcmp(t, "pquads")) {
      long n = nexti();
      glBegin(GL_QUADS);
      for (long i = 0; i < n; i++) {
        float x = nextf(), y = nextf(), s = nextf(), tt = nextf();
        float c[4]; for (int k = 0; k < 4; k++) c[k] = nextf();
        glColor4fv(c);
        glTexCoord2f(s, tt);
        glVertex2f(x, y); glVertex2f(x + 1, y); glVertex2f(x + 1, y + 1); glVertex2f(x, y + 1);
      }
      glEnd();
    } else if (!strcmp(t, "pquads4")) {   /* x y s t r q cr cg cb ca */
      long n = nexti();
      glBegin(GL_QUADS);
      for (long i = 0; i < n; i++) {
        float x = nextf(), y = nextf();
        float tc[4]; for (int k = 0; k < 4; k++) tc[k] = nextf();
        float c[4]; for (int k = 0; k < 4; k++) c[k] = nextf();
        glColor4fv(c);
        glTexCoord4fv(tc);
        glVertex2f(x, y); glVertex2f(x + 1, y); glVertex2f(x + 1, y + 1); glVertex2f(x, y + 1);
      }
      glEnd();
    } else if (!strcmp(t, "tris")) {
      long n = nexti();
      glBegin(GL_TRIANGLES);
      for (long i = 0; i < 3 * n; i++) {
        float v[4], tc[4], c[4];
        for (int k = 0; k < 4; k++) v[k] = nextf();
        for (int k = 0; k < 4; k++) tc[k] = nextf();
        for (int k = 0; k < 4; k++) c[k] = nextf();
        glColor4fv(c);
        glTexCoord4fv(tc);
        glVertex4fv(v);
      }
      glEnd();
    } else if (!strcmp(t, "end")) {
      break;
    } else {
      fprintf(stderr, "unknown token %s\n", t); return 1;
    }
  }
  glFinish();
  if (getenv("TP_BGRA")) for (long i = 0; i < (long)W * H; i++) { unsigned char t0 = buf[4*i]; buf[4*i] = buf[4*i+2]; buf[4*i+2] = t0; }
  FILE *o = fopen(argv[2], "wb");
  fwrite(buf, 4, (size_t)W * H, o);
  fclose(o);
  OSMesaDestroyContext(ctx);
  return 0;
}
