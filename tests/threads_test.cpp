// glff from several application threads, through the OSMesa drop-in as a legacy program uses it:
// each thread with a context of its own at once, and one context made current in one thread after
// another. Every image must be byte for byte the one the same calls give on a single thread.
// `./run tsan` runs this under ThreadSanitizer; ctest runs it twice, once with every draw sent
// through the raster threads (GLFF_THREAD_MIN_VERTICES=0), so that the application threads, the
// contexts' raster workers and the shared tables (warnings, kernels, ISA choice) all meet.
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace {

constexpr int kW = 96, kH = 72;

// A lit sphere of slices x stacks quads as one indexed triangle list (positions = normals).
struct Sphere {
  std::vector<GLfloat> xyz;
  std::vector<GLuint> index;
  Sphere(int slices, int stacks) {
    for (int i = 0; i <= stacks; ++i)
      for (int j = 0; j <= slices; ++j) {
        const double t = M_PI * i / stacks, p = 2 * M_PI * j / slices;
        xyz.insert(xyz.end(), {GLfloat(std::sin(t) * std::cos(p)), GLfloat(std::cos(t)), GLfloat(std::sin(t) * std::sin(p))});
      }
    for (int i = 0; i < stacks; ++i)
      for (int j = 0; j < slices; ++j) {
        const GLuint a = i * (slices + 1) + j, b = a + slices + 1;
        index.insert(index.end(), {a, b, a + 1, a + 1, b, b + 1});
      }
  }
};

const Sphere& sphere() {
  static const Sphere s(48, 32);  // 9216 indices: past the threaded-draw threshold
  return s;
}

// Part `part` of scene `k`: state set in one part is used by the later ones, so a context handed
// from thread to thread must carry it.
void scenePart(int k, int part) {
  switch (part) {
    case 0: {
      glViewport(0, 0, kW, kH);
      glClearColor(0.1f, 0.1f * k, 0.2f, 1);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      glEnable(GL_DEPTH_TEST);
      glMatrixMode(GL_PROJECTION);
      glLoadIdentity();
      glFrustum(-0.8, 0.8, -0.6, 0.6, 1, 10);
      glMatrixMode(GL_MODELVIEW);
      glLoadIdentity();
      glTranslatef(0, 0, -3);
      glEnable(GL_LIGHTING);
      glEnable(GL_LIGHT0);
      glEnable(GL_LIGHT1);
      const GLfloat p0[] = {1, 1, 2, 0}, p1[] = {-2, 0.5f, 1, 1}, d1[] = {0.2f, 0.9f, 0.3f * k, 1};
      glLightfv(GL_LIGHT0, GL_POSITION, p0);
      glLightfv(GL_LIGHT1, GL_POSITION, p1);
      glLightfv(GL_LIGHT1, GL_DIFFUSE, d1);
      glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.3f);
      const GLfloat spec[] = {1, 1, 1, 1};
      glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
      glMaterialf(GL_FRONT, GL_SHININESS, 10.0f + 20 * k);
      break;
    }
    case 1: {  // client arrays, indexed
      glPushMatrix();
      glRotatef(17.0f * k, 0.3f, 1, 0);
      glEnableClientState(GL_VERTEX_ARRAY);
      glEnableClientState(GL_NORMAL_ARRAY);
      glVertexPointer(3, GL_FLOAT, 0, sphere().xyz.data());
      glNormalPointer(GL_FLOAT, 0, sphere().xyz.data());
      glDrawElements(GL_TRIANGLES, GLsizei(sphere().index.size()), GL_UNSIGNED_INT, sphere().index.data());
      glPopMatrix();
      break;
    }
    case 2: {  // immediate mode with colour material, a colour changed mid-primitive
      glEnable(GL_COLOR_MATERIAL);
      glTranslatef(0.9f, -0.4f, 0.5f);
      glScalef(0.4f, 0.4f, 0.4f);
      const Sphere& s = sphere();
      glBegin(GL_TRIANGLES);
      for (size_t i = 0; i < s.index.size(); ++i) {
        if (i % 600 == 0) glColor3f(float(i % 7) / 7, 0.5f, float(k) / 4);
        const GLfloat* v = &s.xyz[3 * s.index[i]];
        glNormal3fv(v);
        glVertex3fv(v);
      }
      glEnd();
      glDisable(GL_COLOR_MATERIAL);
      break;
    }
    default: {  // a display list, called twice, and glDrawArrays of a strip
      const GLuint list = glGenLists(1);
      glNewList(list, GL_COMPILE);
      glBegin(GL_QUADS);
      glNormal3f(0, 0, 1);
      glVertex3f(-0.3f, -0.3f, 0);
      glVertex3f(0.3f, -0.3f, 0);
      glVertex3f(0.3f, 0.3f, 0);
      glVertex3f(-0.3f, 0.3f, 0);
      glEnd();
      glEndList();
      glTranslatef(-2.2f, 0.4f, 0);
      glCallList(list);
      glTranslatef(0.2f, -1.2f, 0);
      glCallList(list);
      glDeleteLists(list, 1);
      glDisableClientState(GL_NORMAL_ARRAY);
      glVertexPointer(3, GL_FLOAT, 0, sphere().xyz.data());
      glDrawArrays(GL_TRIANGLE_STRIP, 0, 40);
      glDisableClientState(GL_VERTEX_ARRAY);
      break;
    }
  }
}

constexpr int kParts = 4;

using Image = std::vector<uint8_t>;

// The whole scene k on the calling thread, in a fresh context.
Image renderAlone(int k) {
  Image buf(size_t(kW) * kH * 4, 0);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  EXPECT_NE(ctx, nullptr);
  EXPECT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH));
  for (int part = 0; part < kParts; ++part) scenePart(k, part);
  glFinish();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  return buf;
}

int differingBytes(const Image& a, const Image& b) {
  if (a.size() != b.size()) return -1;
  int n = 0;
  for (size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return n;
}

TEST(Threads, TheScenesDiffer) {
  // Otherwise a thread that rendered another thread's scene could pass unseen.
  const Image a = renderAlone(0), b = renderAlone(1);
  EXPECT_GT(differingBytes(a, b), 1000);
}

TEST(Threads, EachThreadItsOwnContext) {
  constexpr int kScenes = 4;
  std::vector<Image> expected;
  for (int k = 0; k < kScenes; ++k) expected.push_back(renderAlone(k));
  for (int round = 0; round < 2; ++round) {
    std::vector<Image> got(kScenes);
    std::vector<std::thread> threads;
    for (int k = 0; k < kScenes; ++k) threads.emplace_back([k, &got] { got[k] = renderAlone(k); });
    for (std::thread& t : threads) t.join();
    for (int k = 0; k < kScenes; ++k) EXPECT_EQ(differingBytes(got[k], expected[k]), 0) << "scene " << k << " round " << round;
  }
}

TEST(Threads, OneContextFromThreadToThread) {
  const int k = 2;
  const Image expected = renderAlone(k);
  // Created on this thread; each part on a thread of its own, started only after the previous one
  // released the context; read back and destroyed here.
  Image buf(size_t(kW) * kH * 4, 0);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  ASSERT_NE(ctx, nullptr);
  for (int part = 0; part < kParts; ++part) {
    std::thread t([&, part] {
      EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);  // current is per thread
      EXPECT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH));
      scenePart(k, part);
      if (part == kParts - 1) glFinish();
      OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    });
    t.join();
  }
  EXPECT_EQ(differingBytes(buf, expected), 0);
  OSMesaDestroyContext(ctx);
}

TEST(Threads, ContextsAliveInSeveralThreadsAtOnce) {
  // Two contexts current at the same time in two threads, each drawing its parts in turn with the
  // other thread's draws interleaved in time (a barrier between parts).
  const Image e0 = renderAlone(0), e3 = renderAlone(3);
  Image b0(size_t(kW) * kH * 4, 0), b3(size_t(kW) * kH * 4, 0);
  std::atomic<int> arrived{0};
  auto barrier = [&](int generation) {
    arrived.fetch_add(1);
    while (arrived.load() < 2 * generation) std::this_thread::yield();
  };
  auto run = [&](int k, Image& buf) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    EXPECT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH));
    for (int part = 0; part < kParts; ++part) {
      scenePart(k, part);
      glFlush();
      barrier(part + 1);
      EXPECT_EQ(OSMesaGetCurrentContext(), ctx);
    }
    glFinish();
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  };
  std::thread t0(run, 0, std::ref(b0)), t3(run, 3, std::ref(b3));
  t0.join();
  t3.join();
  EXPECT_EQ(differingBytes(b0, e0), 0);
  EXPECT_EQ(differingBytes(b3, e3), 0);
}

}  // namespace
