// Which storage llvmpipe picks for each GL 1.x internal format and client type: the component
// sizes glGetTexLevelParameter reports, and what a ramp of 8-bit values reads back as.
//   gcc formats.c -o formats -lOSMesa && ./formats
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <string.h>

static const struct { GLenum e; const char* n; } kInternal[] = {
  {GL_RGBA, "RGBA"}, {GL_RGB, "RGB"}, {GL_ALPHA4, "ALPHA4"}, {GL_ALPHA12, "ALPHA12"}, {GL_ALPHA16, "ALPHA16"},
  {GL_LUMINANCE4, "LUMINANCE4"}, {GL_LUMINANCE12, "LUMINANCE12"}, {GL_LUMINANCE16, "LUMINANCE16"},
  {GL_LUMINANCE4_ALPHA4, "LUMINANCE4_ALPHA4"}, {GL_LUMINANCE6_ALPHA2, "LUMINANCE6_ALPHA2"},
  {GL_LUMINANCE12_ALPHA4, "LUMINANCE12_ALPHA4"}, {GL_LUMINANCE12_ALPHA12, "LUMINANCE12_ALPHA12"},
  {GL_LUMINANCE16_ALPHA16, "LUMINANCE16_ALPHA16"}, {GL_INTENSITY4, "INTENSITY4"}, {GL_INTENSITY12, "INTENSITY12"},
  {GL_INTENSITY16, "INTENSITY16"}, {GL_R3_G3_B2, "R3_G3_B2"}, {GL_RGB4, "RGB4"}, {GL_RGB5, "RGB5"},
  {GL_RGB10, "RGB10"}, {GL_RGB12, "RGB12"}, {GL_RGB16, "RGB16"}, {GL_RGBA2, "RGBA2"}, {GL_RGBA4, "RGBA4"},
  {GL_RGB5_A1, "RGB5_A1"}, {GL_RGB10_A2, "RGB10_A2"}, {GL_RGBA12, "RGBA12"}, {GL_RGBA16, "RGBA16"},
};
static const struct { GLenum e; const char* n; } kTypes[] = {
  {GL_UNSIGNED_BYTE, "UNSIGNED_BYTE"}, {GL_BYTE, "BYTE"}, {GL_UNSIGNED_SHORT, "UNSIGNED_SHORT"}, {GL_SHORT, "SHORT"},
  {GL_UNSIGNED_INT, "UNSIGNED_INT"}, {GL_INT, "INT"}, {GL_FLOAT, "FLOAT"},
  {GL_UNSIGNED_SHORT_4_4_4_4, "UNSIGNED_SHORT_4_4_4_4"}, {GL_UNSIGNED_SHORT_5_5_5_1, "UNSIGNED_SHORT_5_5_5_1"},
  {GL_UNSIGNED_INT_8_8_8_8, "UNSIGNED_INT_8_8_8_8"}, {GL_UNSIGNED_INT_8_8_8_8_REV, "UNSIGNED_INT_8_8_8_8_REV"},
  {GL_UNSIGNED_INT_10_10_10_2, "UNSIGNED_INT_10_10_10_2"},
};

static void sizes(const char* what) {
  GLint s[6];
  const GLenum p[6] = {GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE, GL_TEXTURE_ALPHA_SIZE,
                       GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE};
  for (int i = 0; i < 6; ++i) glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, p[i], &s[i]);
  unsigned char out[16 * 4];
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
  printf("%-44s R%d G%d B%d A%d L%d I%d | red of 0,17..255:", what, s[0], s[1], s[2], s[3], s[4], s[5]);
  for (int i = 0; i < 16; ++i) printf(" %d", out[i * 4]);
  printf("\n");
}

int main(void) {
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
  static unsigned char buf[16 * 16 * 4];
  OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 16, 16);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  unsigned char ramp[16 * 4];
  for (int i = 0; i < 16; ++i) ramp[i * 4] = ramp[i * 4 + 1] = ramp[i * 4 + 2] = ramp[i * 4 + 3] = (unsigned char)(i * 17);
  for (size_t f = 0; f < sizeof kInternal / sizeof kInternal[0]; ++f) {
    glTexImage2D(GL_TEXTURE_2D, 0, kInternal[f].e, 16, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, ramp);
    sizes(kInternal[f].n);
  }
  // Unsized GL_RGBA from each client type (data: the ramp scaled to the type's range, in the first
  // component of each group where packed).
  for (size_t t = 0; t < sizeof kTypes / sizeof kTypes[0]; ++t) {
    unsigned char data[16 * 16];
    memset(data, 0, sizeof data);
    for (int i = 0; i < 16; ++i) {
      switch (kTypes[t].e) {
        case GL_UNSIGNED_BYTE: for (int k = 0; k < 4; ++k) data[i * 4 + k] = (unsigned char)(i * 17); break;
        case GL_BYTE: for (int k = 0; k < 4; ++k) ((signed char*)data)[i * 4 + k] = (signed char)(i * 17 / 2); break;
        case GL_UNSIGNED_SHORT: for (int k = 0; k < 4; ++k) ((unsigned short*)data)[i * 4 + k] = (unsigned short)(i * 4369); break;
        case GL_SHORT: for (int k = 0; k < 4; ++k) ((short*)data)[i * 4 + k] = (short)(i * 2184); break;
        case GL_UNSIGNED_INT: for (int k = 0; k < 4 && i * 4 + k < 64; ++k) ((unsigned*)data)[i * 4 + k] = (unsigned)(i * 286331153u); break;
        case GL_INT: for (int k = 0; k < 4 && i * 4 + k < 64; ++k) ((int*)data)[i * 4 + k] = (int)(i * 143165576); break;
        case GL_FLOAT: for (int k = 0; k < 4 && i * 4 + k < 64; ++k) ((float*)data)[i * 4 + k] = i / 15.0f; break;
        case GL_UNSIGNED_SHORT_4_4_4_4: ((unsigned short*)data)[i] = (unsigned short)(i * 0x1111); break;
        case GL_UNSIGNED_SHORT_5_5_5_1: ((unsigned short*)data)[i] = (unsigned short)(((i * 31 / 15) << 11) | 1); break;
        default: ((unsigned*)data)[i] = (unsigned)(i * 0x11111111u); break;
      }
    }
    const size_t bytes = kTypes[t].e == GL_UNSIGNED_INT || kTypes[t].e == GL_INT || kTypes[t].e == GL_FLOAT ? 16 * 16 : sizeof data;
    static unsigned char big[16 * 16 * 4];
    memset(big, 0, sizeof big);
    memcpy(big, data, bytes > sizeof data ? sizeof data : bytes);
    if (kTypes[t].e == GL_UNSIGNED_INT || kTypes[t].e == GL_INT || kTypes[t].e == GL_FLOAT)
      for (int i = 0; i < 16; ++i)
        for (int k = 0; k < 4; ++k) {
          unsigned u = kTypes[t].e == GL_FLOAT ? 0 : 0;
          (void)u;
          if (kTypes[t].e == GL_UNSIGNED_INT) ((unsigned*)big)[i * 4 + k] = (unsigned)(i * 286331153u);
          else if (kTypes[t].e == GL_INT) ((int*)big)[i * 4 + k] = (int)(i * 143165576);
          else ((float*)big)[i * 4 + k] = i / 15.0f;
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 1, 0, GL_RGBA, kTypes[t].e, big);
    char what[80];
    snprintf(what, sizeof what, "RGBA from %s (err 0x%x)", kTypes[t].n, glGetError());
    sizes(what);
  }
  return 0;
}
