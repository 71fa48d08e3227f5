// scene.h -- the glff scene-file format: GL 1.x calls in C syntax, parsed into a replayable form.
//
// A scene file is a list of C statements (declarations, assignments, GL/GLU/GLUT calls) plus
// header directives in `// @key value` comments before the first statement. All expressions are
// evaluated while parsing, with C's typing rules (int / unsigned / long / float / double, the usual
// arithmetic conversions, conversion to the parameter type), so a Scene holds only constants:
// every call argument is already a value of the parameter's C type, every array its declared
// element type. Replaying (scene_replay.h) therefore calls a backend with exactly the values the
// same code compiled as C would pass.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace glff::scene {

struct Header {
  int width = 128, height = 128;
  int depthBits = 24;
  bool floatBuffer = false;
  int tolMax = 0;
  int tolPixels = 0;
  std::string tolReason, title;
  std::vector<std::string> tags;
  bool operator==(const Header&) const = default;
};

// The C types a value, an array element or a pointee can have (typedefs resolved:
// GLclampf = GLfloat, GLenum = GLbitfield = GLuint, GLsizei = GLint, GLboolean = GLubyte, ...).
enum class BaseType : uint8_t { Void, Byte, UByte, Char, Short, UShort, Int, UInt, Long, Float, Double };

const char* typeName(BaseType t);  // canonical spelling: GLfloat, GLubyte, char, GLintptr, ...
int typeSize(BaseType t);

// One argument of a call, already converted to the parameter's type.
struct Arg {
  enum Kind : uint8_t { Scalar, Array, Null } kind = Scalar;
  BaseType type = BaseType::Int;  // Scalar: the parameter type (Float/Double use d, others use i)
  int64_t i = 0;
  double d = 0;
  int array = -1;   // Array: index into Scene::arrays
  int offset = 0;   // Array: first element passed (&a[offset])
  std::string spelling;  // GL enum name the value was written as (kept for printing), or empty
};

struct ArrayDef {
  std::string name;          // empty for an inline literal ({...}, (GLfloat[]){...}, &scalar)
  std::string typeSpelling;  // as declared ("const GLfloat", "unsigned char"); empty if inline
  BaseType elem = BaseType::Float;
  bool isConst = false;
  std::vector<double> values;  // initial contents, each exactly a value of `elem`
};

enum class GluShape : uint8_t { LookAt, Perspective, Ortho2D, SolidTeapot, SolidSphere, SolidTorus, SolidCube, SolidCone };

struct Statement {
  enum Kind : uint8_t { DeclScalar, DeclArray, Assign, Call, Glu } kind = Call;
  int line = 0;          // source line (not part of equality)
  int entry = -1;        // Call: index into the entry table; Glu: a GluShape
  std::vector<Arg> args; // Call/Glu: arguments; DeclScalar/Assign: args[0] is the value
  std::string name;      // DeclScalar/Assign to a scalar: variable name
  std::string typeSpelling;  // DeclScalar
  BaseType type = BaseType::Float;  // DeclScalar
  bool isConst = false;  // DeclScalar
  int array = -1;        // DeclArray; Assign to an element: array id
  int index = -1;        // Assign to an element: element index
};

struct Scene {
  Header header;
  std::string path;
  std::vector<Statement> statements;
  std::vector<ArrayDef> arrays;
};

// Scene equality ignores `path` and statement line numbers; doubles compare by bits.
bool operator==(const Scene& a, const Scene& b);

struct Diagnostic {
  std::string file;
  int line = 0, column = 0;
  std::string message;
  std::string to_string() const;  // "file:line:column: error: message"
};

// Parses `text`; on errors returns false with every error in `errors` (parsing goes on after
// each one, recovering at the next ';'). `out` holds what parsed either way.
bool parseScene(std::string_view text, const std::string& path, Scene& out, std::vector<Diagnostic>& errors);
bool loadScene(const std::string& path, Scene& out, std::vector<Diagnostic>& errors);

// The call table (generated from gl_entry_points.def, same order as the X-macro list).
int entryCount();
const char* entryName(int entry);  // without the gl prefix: "Lightfv"
int findEntry(std::string_view nameWithoutGl);  // -1 if none
const char* gluName(GluShape s);   // "gluLookAt", "glutSolidTeapot", ...

// C source for one statement ("glLightfv(GL_LIGHT0, GL_POSITION, lpos);") / the whole scene
// (header directives, then every statement). dump() re-parses to a Scene equal to `s`.
std::string printStatement(const Scene& s, const Statement& st);
std::string dump(const Scene& s);

}  // namespace glff::scene
