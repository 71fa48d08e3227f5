// The 8-bit texel llvmpipe stores for each value of the client types it stores with 8 bits
// (GL_RGBA internal format): every byte, a sweep of shorts and ints. One value per texel, red
// channel, read back with glGetTexImage.
//   gcc types.c -o types -lOSMesa && ./types > types.txt
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdint.h>
#include <stdlib.h>

static void run(GLenum type, const char* name, int n, void (*fill)(void* p, int i, uint64_t* v), size_t elem) {
  unsigned char* data = calloc((size_t)n, 4 * elem);
  uint64_t* vals = calloc((size_t)n, sizeof(uint64_t));
  for (int i = 0; i < n; ++i) fill((char*)data + (size_t)i * 4 * elem, i, &vals[i]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, n, 1, 0, GL_RGBA, type, data);
  unsigned char* out = calloc((size_t)n, 4);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
  for (int i = 0; i < n; ++i) printf("%s %lld %d\n", name, (long long)(int64_t)vals[i], out[i * 4]);
  free(data); free(vals); free(out);
}
static void fb(void* p, int i, uint64_t* v) { signed char x = (signed char)(i - 128); for (int k = 0; k < 4; ++k) ((signed char*)p)[k] = x; *v = (uint64_t)(int64_t)x; }
static void fs(void* p, int i, uint64_t* v) { short x = (short)(-32768 + i * 37); for (int k = 0; k < 4; ++k) ((short*)p)[k] = x; *v = (uint64_t)(int64_t)x; }
static void fui(void* p, int i, uint64_t* v) { uint32_t x = (uint32_t)((uint64_t)i * 2654435761u * 977u); for (int k = 0; k < 4; ++k) ((uint32_t*)p)[k] = x; *v = x; }
static void fi(void* p, int i, uint64_t* v) { int32_t x = (int32_t)((uint32_t)i * 2654435761u); for (int k = 0; k < 4; ++k) ((int32_t*)p)[k] = x; *v = (uint64_t)(int64_t)x; }
int main(void) {
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
  static unsigned char buf[16 * 16 * 4];
  OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 16, 16);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  run(GL_BYTE, "BYTE", 256, fb, 1);
  run(GL_SHORT, "SHORT", 1772, fs, 2);
  run(GL_UNSIGNED_INT, "UINT", 4096, fui, 4);
  run(GL_INT, "INT", 4096, fi, 4);
  return 0;
}
