// fuzz_driver.cpp -- a self-contained mutation fuzzer around LLVMFuzzerTestOneInput, for builds
// without libFuzzer: fuzz_driver [iterations] [seed] [--bytes] [seed files or directories...].
// Inputs: random bytes, random token soup, and mutations (byte flips, inserts, deletes, splices of
// snippets and of other corpus entries) of the seed files and of built-in valid scenes. With
// --bytes (binary targets such as fuzz_api.cpp) the scene text is left out: the seeds are the files
// alone and the snippets are edge bytes.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {
const char* const kSeeds[] = {
    "// @size 64 32\n// @tags a b\nGLfloat l[] = {1.0, 10.0, -1.0, 1.0};\nglLightfv(GL_LIGHT0, GL_POSITION, l);\n"
    "glEnable(GL_LIGHTING); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);\n",
    "#define S GL_FRONT_AND_BACK\nGLfloat a = 30;\nglRotatef(a, 0, 1, 0); a = a * 2 + 1;\nglRotatef(a/7, 1, 0, 0);\n"
    "glMaterialfv(S, GL_DIFFUSE, (GLfloat[]){1, 0.5f, 0x10, 1e-3});\nglutSolidSphere(1.0, 8, 6);\n",
    "// @tolerance max=2 pixels=5 reason=\"x\"\n/* c */ GLint v[6] = {1, 2, 3};\nv[4] = 7;\nglVertex3iv(&v[3]);\n"
    "glBegin(GL_TRIANGLES); glNormal3f(0,0,1); glVertex3f(-1,-1,0); glEnd();\ngluLookAt(0,0,5,0,0,0,0,1,0);\n",
    "GLubyte img[16] = {255, 0, 0, 255};\nglTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);\n"
    "GLdouble eq[4] = {1, 0, 0, 0.5};\nglClipPlane(GL_CLIP_PLANE0, eq); glutSolidTorus(0.2, 1, 6, 8); glutSolidCone(1, 2, 5, 3);\n"
    "glColor4ub(255, 256, -1, 3.7); glLineStipple(1, 0xF0F0); glTranslated(M_PI, -M_PI/2, sin(0.5));\n",
};
const char* const kSnippets[] = {"(", ")", "{", "}", "[", "]", ";", ",", "=", "+=", "|", "&", "<<", "-", "/", "*",
                                 "\"", "'", "/*", "*/", "//", "// @size 1 1\n", "#define X ", "\\\n", "\n", "0x",
                                 "1e", "1.5f", "GL_LIGHT0", "glLightfv", "GLfloat", "const", "&", "NULL", "M_PI",
                                 "glutSolidTeapot(", "gluPerspective(", "2147483648", "-2147483648", "1e308*10",
                                 "(GLfloat[])", "(const GLubyte *)", "#define A A A\n", "\xff", "\0", "GLdouble"};
// Edge values for binary inputs: float NaN, +Inf, 1e38, -0, INT_MIN, 0xffff.
const std::string kByteSnippets[] = {std::string("\x00\x00\xc0\x7f", 4), std::string("\x00\x00\x80\x7f", 4),
                                     std::string("\x99\x76\x96\x7e", 4), std::string("\x00\x00\x00\x80", 4),
                                     std::string("\xff\xff", 2), std::string("\x00", 1), std::string("\xff", 1),
                                     std::string("\x7f", 1), std::string("\x80", 1)};

std::string readFile(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}
}  // namespace

int main(int argc, char** argv) {
  const long iterations = argc > 1 ? std::atol(argv[1]) : 100000;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atol(argv[2])) : 1234;
  const bool bytes = argc > 3 && std::string(argv[3]) == "--bytes";
  std::vector<std::string> corpus;
  if (!bytes) corpus.assign(std::begin(kSeeds), std::end(kSeeds));
  std::vector<std::string> snippets;
  if (bytes) snippets.assign(std::begin(kByteSnippets), std::end(kByteSnippets));
  else snippets.assign(std::begin(kSnippets), std::end(kSnippets));
  for (int i = bytes ? 4 : 3; i < argc; ++i) {
    if (std::filesystem::is_directory(argv[i])) {
      std::vector<std::filesystem::path> files;  // sorted: the same corpus order everywhere
      for (const auto& e : std::filesystem::directory_iterator(argv[i]))
        if (e.is_regular_file()) files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) corpus.push_back(readFile(f));
    } else {
      corpus.push_back(readFile(argv[i]));
    }
  }
  // The seed files as they are first: a committed corpus entry (a past finding) is replayed
  // exactly, and `fuzz_driver 0 1 [--bytes] FILE` runs one input alone.
  for (const std::string& s : corpus) LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(s.data()), s.size());
  if (corpus.empty()) corpus.emplace_back();
  std::mt19937_64 rng(seed);
  auto rnd = [&](size_t n) { return n ? static_cast<size_t>(rng() % n) : 0; };
  for (long it = 0; it < iterations; ++it) {
    std::string s;
    const size_t mode = rnd(10);
    if (mode == 0) {
      s.resize(rnd(200));
      for (char& c : s) c = static_cast<char>(rng());
    } else if (mode == 1) {
      for (size_t k = rnd(40); k > 0; --k) s += snippets[rnd(snippets.size())] + (rnd(3) && !bytes ? " " : "");
    } else {
      s = corpus[rnd(corpus.size())];
      for (size_t k = 1 + rnd(6); k > 0; --k) {
        const size_t pos = rnd(s.size() + 1);
        switch (rnd(6)) {
          case 0: if (!s.empty()) s[rnd(s.size())] = static_cast<char>(rng()); break;
          case 1: s.insert(pos, 1, static_cast<char>(rng())); break;
          case 2: s.erase(pos, rnd(8)); break;
          case 3: s.insert(pos, snippets[rnd(snippets.size())]); break;
          case 4: { const std::string& o = corpus[rnd(corpus.size())]; const size_t a = rnd(o.size() + 1); s.insert(pos, o.substr(a, rnd(40))); break; }
          case 5: if (!s.empty()) { const size_t a = rnd(s.size()); s.insert(pos, s.substr(a, rnd(20))); } break;
        }
      }
    }
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(s.data()), s.size());
    if (rnd(50) == 0 && corpus.size() < 2000) corpus.push_back(s);
  }
  std::printf("fuzz_driver: %zu seed files and %ld inputs, seed %u, no crash\n", corpus.size(), iterations, seed);
  return 0;
}
