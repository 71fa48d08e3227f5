// Drives Mesa's own OSMesa (llvmpipe) and glff::Matrix with the same random
// sequences of matrix calls and compares bit for bit:
//   * GL_MODELVIEW_MATRIX after every sequence (memcmp),
//   * the GL error raised by every call,
//   * the inverse modelview, read back indirectly: glClipPlane multiplies the
//     plane by Top->inv (after analysing the matrix), and glGetClipPlane
//     returns the stored floats.  Probing with the four unit planes exposes
//     all sixteen inverse entries.
//   * glLightfv(GL_POSITION / GL_SPOT_DIRECTION) read back with glGetLightfv,
//     which checks transformPoint / transformDirection.
// The mirror matrix is never reset between sequences, because Mesa's sticky
// flags survive glLoadIdentity and decide later arithmetic paths.
//
// Usage: osmesa_check [sequences] [seed]; exit status 0 iff all matched.
#include <GL/osmesa.h>

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "matrix.h"

namespace {

std::mt19937 rng;

uint32_t u32() { return static_cast<uint32_t>(rng()); }
int pick(int n) { return static_cast<int>(u32() % static_cast<uint32_t>(n)); }
// Uniform in [lo, hi) built from raw bits so the stream is reproducible.
double uniform(double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(u32()) / 4294967296.0);
}

// Values that stress special cases: zeros of both signs, ones, exact halves.
float interestingFloat() {
  switch (pick(10)) {
    case 0: return 0.0f;
    case 1: return -0.0f;
    case 2: return 1.0f;
    case 3: return -1.0f;
    case 4: return 0.5f;
    case 5: return 2.0f;
    default: return static_cast<float>(uniform(-4.0, 4.0));
  }
}

void randomGeneral(float out[16]) {
  for (int i = 0; i < 16; i++) out[i] = static_cast<float>(uniform(-3.0, 3.0));
}

// A matrix of one of the shapes analyse_from_scratch distinguishes.
void randomShaped(float out[16]) {
  static const float I[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  std::memcpy(out, I, sizeof I);
  switch (pick(9)) {
    case 0:  // general
      randomGeneral(out);
      break;
    case 1:  // identity
      break;
    case 2:  // 2D no rotation
      out[0] = interestingFloat();
      out[5] = interestingFloat();
      out[12] = interestingFloat();
      out[13] = interestingFloat();
      break;
    case 3: {  // 2D rotation, maybe scaled
      const float a = static_cast<float>(uniform(-3.2, 3.2));
      const float k = pick(2) ? 1.0f : static_cast<float>(uniform(0.2, 3.0));
      out[0] = k * cosf(a);
      out[1] = k * sinf(a);
      out[4] = -k * sinf(a);
      out[5] = k * cosf(a);
      out[12] = interestingFloat();
      break;
    }
    case 4:  // 3D no rotation
      out[0] = interestingFloat();
      out[5] = pick(2) ? out[0] : interestingFloat();
      out[10] = pick(2) ? out[0] : interestingFloat();
      out[12] = interestingFloat();
      out[14] = interestingFloat();
      break;
    case 5:  // 3D affine
      for (int c = 0; c < 4; c++)
        for (int r = 0; r < 3; r++)
          out[c * 4 + r] = static_cast<float>(uniform(-2.0, 2.0));
      break;
    case 6: {  // perspective-shaped
      out[0] = static_cast<float>(uniform(0.1, 3.0));
      out[5] = static_cast<float>(uniform(0.1, 3.0));
      out[8] = static_cast<float>(uniform(-1.0, 1.0));
      out[9] = static_cast<float>(uniform(-1.0, 1.0));
      out[10] = static_cast<float>(uniform(-2.0, -1.0));
      out[11] = -1.0f;
      out[14] = static_cast<float>(uniform(-3.0, -0.1));
      out[15] = 0.0f;
      break;
    }
    case 7:  // singular affine
      for (int c = 0; c < 4; c++)
        for (int r = 0; r < 3; r++)
          out[c * 4 + r] = static_cast<float>(uniform(-2.0, 2.0));
      for (int r = 0; r < 3; r++) out[8 + r] = out[r] * 2.0f;
      break;
    case 8:  // identity with a negative zero (not skipped by glMultMatrixf)
      out[4 * pick(4) + pick(4)] = (pick(2) ? -0.0f : 1.0f);
      if (out[0] == 1.0f && out[5] == 1.0f && out[10] == 1.0f && out[15] == 1.0f)
        out[1] = -0.0f;
      break;
  }
}

struct Stats {
  long sequences = 0, matched = 0;
  long calls = 0, errorMismatches = 0;
  long probes = 0, probeMismatches = 0;
  long mMismatches = 0;
  long errorsRaised = 0;
};

Stats stats;
glff::Matrix mirror;
bool seqOk = true;
bool verbose = false;

void expectError(uint32_t expected, const char* what) {
  if (verbose)
    std::printf("  op %s -> flags 0x%x type %s\n", what, mirror.flags,
                glff::matrixTypeName(mirror.type));
  stats.calls++;
  const GLenum got = glGetError();
  if (got != 0) stats.errorsRaised++;
  if (got != expected) {
    stats.errorMismatches++;
    seqOk = false;
    if (verbose)
      std::printf("error mismatch in %s: gl 0x%x glff 0x%x\n", what, got,
                  expected);
  }
}

// Reads the inverse through the clip planes and compares with glff.
void compareModelview(const char* where) {
  float got[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, got);
  if (std::memcmp(got, mirror.m, sizeof got) != 0) {
    seqOk = false;
    stats.mMismatches++;
    if (verbose) {
      std::printf("m mismatch (%s)\n", where);
      for (int i = 0; i < 16; i++)
        std::printf("  [%d] gl %.9g glff %.9g\n", i, got[i], mirror.m[i]);
    }
  }
}

// Mirror of ctx->Transform.EyeUserPlane: _mesa_ClipPlane keeps the old
// plane when the new one compares equal with float == (TEST_EQ_4V), so a
// +0/-0 change is not stored.  Mesa initialises the planes to zero.
float eyePlanes[5][4] = {};

void probeInverse() {
  compareModelview("before probe");
  if (mirror.isDirty()) mirror.analyse();  // what _mesa_ClipPlane does
  float planes[5][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  for (int i = 0; i < 4; i++) planes[4][i] = static_cast<float>(uniform(-2, 2));
  bool ok = true;
  for (int p = 0; p < 5; p++) {
    const double eq[4] = {planes[p][0], planes[p][1], planes[p][2],
                          planes[p][3]};
    glClipPlane(GL_CLIP_PLANE0 + p, eq);
    double back[4];
    glGetClipPlane(GL_CLIP_PLANE0 + p, back);
    float got[4], want[4];
    for (int i = 0; i < 4; i++) got[i] = static_cast<float>(back[i]);
    glff::transformVector(want, planes[p], mirror.inv);
    float* stored = eyePlanes[p];
    if (!(stored[0] == want[0] && stored[1] == want[1] &&
          stored[2] == want[2] && stored[3] == want[3]))
      std::memcpy(stored, want, sizeof want);
    std::memcpy(want, stored, sizeof want);
    if (std::memcmp(got, want, sizeof got) != 0) {
      ok = false;
      if (verbose)
        std::printf("inverse probe %d: gl %.9g %.9g %.9g %.9g glff %.9g %.9g "
                    "%.9g %.9g\n%s",
                    p, got[0], got[1], got[2], got[3], want[0], want[1],
                    want[2], want[3], mirror.to_string().c_str());
      if (verbose) {
        std::printf("m bits:");
        for (int i = 0; i < 16; i++) std::printf(" %a", mirror.m[i]);
        std::printf("\ninv bits:");
        for (int i = 0; i < 16; i++) std::printf(" %a", mirror.inv[i]);
        std::printf("\n");
      }
    }
  }
  expectError(0, "probe");
  stats.probes++;
  if (!ok) {
    stats.probeMismatches++;
    seqOk = false;
  }
}

// glLightfv(GL_POSITION) stores TRANSFORM_POINT(m, p) and GL_SPOT_DIRECTION
// stores TRANSFORM_DIRECTION(d, m) after analysing a dirty modelview; both
// are skipped when equal by value (TEST_EQ_4V / TEST_EQ_3V in do_light).
float lightPos[4] = {0, 0, 1, 0};
float spotDir[3] = {0, 0, -1};
long lightProbes = 0, lightMismatches = 0;

void probeLight() {
  float p[4] = {interestingFloat(), interestingFloat(), interestingFloat(),
                pick(2) ? 1.0f : interestingFloat()};
  float d[3] = {interestingFloat(), interestingFloat(), interestingFloat()};
  glLightfv(GL_LIGHT0, GL_POSITION, p);
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
  float q[4], e[3];
  glff::transformPoint(q, mirror.m, p);
  if (mirror.isDirty()) mirror.analyse();
  glff::transformDirection(e, d, mirror.m);
  if (!(q[0] == lightPos[0] && q[1] == lightPos[1] && q[2] == lightPos[2] &&
        q[3] == lightPos[3]))
    std::memcpy(lightPos, q, sizeof q);
  if (!(e[0] == spotDir[0] && e[1] == spotDir[1] && e[2] == spotDir[2]))
    std::memcpy(spotDir, e, sizeof e);
  float gp[4], gd[3];
  glGetLightfv(GL_LIGHT0, GL_POSITION, gp);
  glGetLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, gd);
  expectError(0, "light probe");
  lightProbes++;
  if (std::memcmp(gp, lightPos, sizeof gp) || std::memcmp(gd, spotDir, sizeof gd)) {
    lightMismatches++;
    seqOk = false;
  }
}

void randomOp() {
  switch (pick(18)) {
    case 0:
    case 1: {  // rotate, float or double entry point
      static const float angles[] = {0.0f, -0.0f, 90.0f, -90.0f, 180.0f,
                                     45.0f, 30.0f, 360.0f, 1e-3f};
      float a = pick(3) ? static_cast<float>(uniform(-360, 360))
                        : angles[pick(9)];
      float x, y, z;
      switch (pick(4)) {
        case 0: {  // exactly axis aligned, any length or sign
          x = y = z = 0.0f;
          const float len = pick(2) ? 1.0f : static_cast<float>(uniform(-3, 3));
          (pick(3) == 0 ? x : pick(2) ? y : z) = len;
          if (pick(4) == 0) y = -0.0f * y;
          break;
        }
        case 1:  // degenerate or tiny axis
          x = pick(2) ? 0.0f : 3e-5f;
          y = pick(2) ? 0.0f : -2e-5f;
          z = pick(2) ? 0.0f : 5e-5f;
          break;
        default:
          x = interestingFloat();
          y = interestingFloat();
          z = interestingFloat();
      }
      if (pick(2)) {
        glRotatef(a, x, y, z);
        expectError(glff::apiRotatef(mirror, a, x, y, z), "glRotatef");
      } else {
        const double da = a + uniform(-1e-3, 1e-3);
        glRotated(da, x, y, z);
        expectError(glff::apiRotated(mirror, da, x, y, z), "glRotated");
      }
      break;
    }
    case 2:
    case 3: {
      const double x = pick(4) ? uniform(-5, 5) : 0.0;
      const double y = pick(4) ? uniform(-5, 5) : 0.0;
      const double z = pick(4) ? uniform(-5, 5) : -0.0;
      if (pick(2)) {
        glTranslatef((float)x, (float)y, (float)z);
        expectError(glff::apiTranslatef(mirror, (float)x, (float)y, (float)z),
                    "glTranslatef");
      } else {
        glTranslated(x, y, z);
        expectError(glff::apiTranslated(mirror, x, y, z), "glTranslated");
      }
      break;
    }
    case 4:
    case 5: {
      double x, y, z;
      switch (pick(5)) {
        case 0: x = y = z = uniform(-3, 3); break;
        case 1:  // differs by less than 1e-8 after narrowing? often equal
          x = uniform(0.1, 3);
          y = x + 1e-9;
          z = x - 5e-9;
          break;
        case 2: x = y = z = 0.0; break;
        case 3: x = 1; y = 1; z = 1; break;
        default:
          x = interestingFloat();
          y = interestingFloat();
          z = interestingFloat();
      }
      if (pick(2)) {
        glScalef((float)x, (float)y, (float)z);
        expectError(glff::apiScalef(mirror, (float)x, (float)y, (float)z),
                    "glScalef");
      } else {
        glScaled(x, y, z);
        expectError(glff::apiScaled(mirror, x, y, z), "glScaled");
      }
      break;
    }
    case 6: {
      double l = uniform(-2, 0), r = uniform(0, 2), b = uniform(-2, 0),
             t = uniform(0, 2), n = uniform(0.05, 2), f = uniform(2, 100);
      switch (pick(8)) {
        case 0: n = 0.0; break;
        case 1: n = 1e-50; break;  // becomes 0.0f: rejected
        case 2: r = l; break;
        case 3: f = n; break;
        case 4: f = -f; break;
        case 5: l = 1.0; r = 1.0 + 1e-12; break;  // equal once narrowed
        default: break;
      }
      glFrustum(l, r, b, t, n, f);
      expectError(glff::apiFrustum(mirror, l, r, b, t, n, f), "glFrustum");
      break;
    }
    case 7: {
      double l = uniform(-10, 0), r = uniform(0, 10), b = uniform(-10, 0),
             t = uniform(0, 10), n = uniform(-10, 1), f = uniform(1, 100);
      switch (pick(6)) {
        case 0: t = b; break;
        case 1: f = n; break;
        case 2: l = 1.0; r = 1.0 + 1e-12; break;
        default: break;
      }
      glOrtho(l, r, b, t, n, f);
      expectError(glff::apiOrtho(mirror, l, r, b, t, n, f), "glOrtho");
      break;
    }
    case 8:
    case 9: {
      float m[16];
      randomShaped(m);
      const int how = pick(4);
      if (how == 0) {
        double d[16];
        for (int i = 0; i < 16; i++) d[i] = m[i] + uniform(-1e-9, 1e-9);
        glMultMatrixd(d);
        expectError(glff::apiMultMatrixd(mirror, d), "glMultMatrixd");
      } else if (how == 1) {
        glMultTransposeMatrixf(m);
        expectError(glff::apiMultTransposeMatrixf(mirror, m),
                    "glMultTransposeMatrixf");
      } else {
        glMultMatrixf(m);
        expectError(glff::apiMultMatrixf(mirror, m), "glMultMatrixf");
      }
      break;
    }
    case 10:
    case 11: {
      float m[16];
      if (pick(5) == 0)
        std::memcpy(m, mirror.m, sizeof m);  // reload of the current matrix
      else
        randomShaped(m);
      const int how = pick(4);
      if (how == 0) {
        double d[16];
        for (int i = 0; i < 16; i++) d[i] = m[i];
        glLoadMatrixd(d);
        expectError(glff::apiLoadMatrixd(mirror, d), "glLoadMatrixd");
      } else if (how == 1) {
        double d[16];
        for (int i = 0; i < 16; i++) d[i] = m[i];
        glLoadTransposeMatrixd(d);
        expectError(glff::apiLoadTransposeMatrixd(mirror, d),
                    "glLoadTransposeMatrixd");
      } else {
        glLoadMatrixf(m);
        expectError(glff::apiLoadMatrixf(mirror, m), "glLoadMatrixf");
      }
      break;
    }
    case 12:
      glLoadIdentity();
      expectError(glff::apiLoadIdentity(mirror), "glLoadIdentity");
      break;
    case 13:
      glPushMatrix();
      glPopMatrix();
      glff::pushAnalyse(mirror);
      expectError(0, "push/pop");
      break;
    case 14:
    case 15:
      probeInverse();
      break;
    case 16:  // compare m mid-sequence as well
      compareModelview("mid-sequence");
      break;
    case 17:
      probeLight();
      break;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const long nseq = argc > 1 ? std::atol(argv[1]) : 5000;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atol(argv[2]))
                                 : 12345u;
  verbose = std::getenv("GLFF_VERBOSE") != nullptr;
  rng.seed(seed);

  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx) {
    std::fprintf(stderr, "OSMesaCreateContextExt failed\n");
    return 2;
  }
  std::vector<unsigned char> buffer(4 * 4 * 4);
  if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, 4, 4)) {
    std::fprintf(stderr, "OSMesaMakeCurrent failed\n");
    return 2;
  }
  std::printf("GL_RENDERER: %s\nGL_VERSION: %s\n",
              reinterpret_cast<const char*>(glGetString(GL_RENDERER)),
              reinterpret_cast<const char*>(glGetString(GL_VERSION)));
  glMatrixMode(GL_MODELVIEW);
  expectError(0, "setup");
  stats.calls = 0;

  for (long s = 0; s < nseq; s++) {
    seqOk = true;
    glLoadIdentity();
    expectError(glff::apiLoadIdentity(mirror), "glLoadIdentity");
    const int n = 1 + pick(12);
    for (int i = 0; i < n; i++) randomOp();
    compareModelview("end of sequence");
    // Most sequences end with an inverse probe; some leave the flags
    // unanalysed so the next sequence inherits them.
    if (pick(10) < 7) probeInverse();
    stats.sequences++;
    if (seqOk) stats.matched++;
  }

  std::printf("sequences matched: %ld/%ld\n", stats.matched, stats.sequences);
  std::printf("calls with matching GL error: %ld/%ld (%ld raised an error)\n",
              stats.calls - stats.errorMismatches, stats.calls,
              stats.errorsRaised);
  std::printf("inverse probes matched: %ld/%ld\n",
              stats.probes - stats.probeMismatches, stats.probes);
  std::printf("light position/spot probes matched: %ld/%ld\n",
              lightProbes - lightMismatches, lightProbes);
  std::printf("modelview mismatches: %ld\n", stats.mMismatches);
  OSMesaDestroyContext(ctx);
  return stats.matched == stats.sequences ? 0 : 1;
}
