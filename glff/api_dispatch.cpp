// The public face of every GL entry point: Context::Name runs Context::exec_Name, unless a display
// list is being compiled (glNewList), in which case the call is recorded into it first the way
// Mesa's save dispatch table (main/dlist.c) does, and run as well only under
// GL_COMPILE_AND_EXECUTE. Three kinds of calls (GL 1.5 section 5.4):
//   - immediate: never compiled (glGenLists, glGet*, glReadPixels, client state, ...)
//   - self-compiled: glBegin, glVertex, glColor, glMaterial, glDrawArrays, glCallList, ... feed
//     the list's vertex nodes from their own code (display_list.cpp), and the state calls that take
//     pointers (glLightfv, glLoadMatrixf, ...) copy what they read there; they are passed straight on
//   - command: everything else, stored with copies of its arguments and replayed later
#include <string_view>
#include <type_traits>

#include "context_impl.h"
#include "display_list.h"

namespace glff {

namespace {

enum class ListKind { Immediate, SelfCompiled, Command };

constexpr bool startsWith(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }
constexpr bool endsWith(std::string_view s, std::string_view p) {
  return s.size() >= p.size() && s.substr(s.size() - p.size()) == p;
}
constexpr bool isDigit(char ch) { return ch >= '0' && ch <= '9'; }

constexpr ListKind listKind(std::string_view n) {
  // Not compiled into display lists (GL 1.5 section 5.4, and the buffer-object calls of 2.9).
  constexpr std::string_view kImmediate[] = {
      "NewList", "EndList", "GenLists", "DeleteLists", "IsList", "Flush", "Finish", "RenderMode",
      "FeedbackBuffer", "SelectBuffer", "ReadPixels", "PixelStoref", "PixelStorei", "InterleavedArrays",
      "EnableClientState", "DisableClientState", "PushClientAttrib", "PopClientAttrib", "ClientActiveTexture",
      "GenTextures", "DeleteTextures", "AreTexturesResident", "GenQueries", "DeleteQueries", "GenBuffers",
      "DeleteBuffers", "BindBuffer", "BufferData", "BufferSubData", "MapBuffer", "UnmapBuffer",
      "BeginQuery", "EndQuery"};
  for (std::string_view i : kImmediate)
    if (n == i) return ListKind::Immediate;
  if (startsWith(n, "Get") || startsWith(n, "Is") || endsWith(n, "Pointer")) return ListKind::Immediate;
  // The calls whose own code compiles them (Vertex2f, Color4ub, Normal3fv, SecondaryColor3f, Rectf, ...).
  for (std::string_view p : {"Vertex", "Color", "Normal", "SecondaryColor", "TexCoord", "MultiTexCoord"})
    if (startsWith(n, p) && n.size() > p.size() && isDigit(n[p.size()])) return ListKind::SelfCompiled;
  constexpr std::string_view kVertex[] = {
      "Begin", "End", "EdgeFlag", "EdgeFlagv", "Materialf", "Materialfv", "Materiali", "Materialiv",
      "Rectd", "Rectdv", "Rectf", "Rectfv", "Recti", "Rectiv", "Rects", "Rectsv", "ArrayElement",
      "DrawArrays", "DrawElements", "DrawRangeElements", "CallList", "CallLists",
      "Lightfv", "Lightiv", "LightModelfv", "LightModeliv", "LoadMatrixf", "LoadMatrixd", "MultMatrixf",
      "MultMatrixd", "LoadTransposeMatrixf", "LoadTransposeMatrixd", "MultTransposeMatrixf",
      "MultTransposeMatrixd", "Fogi", "Fogfv", "Fogiv", "PolygonStipple", "FogCoordf", "FogCoordfv", "FogCoordd",
      "FogCoorddv", "ShadeModel", "TexImage2D", "TexSubImage2D", "TexImage1D", "TexSubImage1D", "TexParameterfv", "TexParameteriv", "TexEnvfv",
      "TexEnviv", "TexGenfv", "TexGendv", "TexGeniv"};
  for (std::string_view v : kVertex)
    if (n == v) return ListKind::SelfCompiled;
  return ListKind::Command;
}

// Calls that Mesa compiles between glBegin and glEnd as vertex data (the ones glff does not
// implement, whose replay only reports so); any other command there is a compile-time
// GL_INVALID_OPERATION (ASSERT_OUTSIDE_SAVE_BEGIN_END_AND_FLUSH).
constexpr bool allowedInsideBeginEnd(std::string_view n) {
  for (std::string_view p : {"Index", "EvalCoord", "EvalPoint"})
    if (startsWith(n, p) && n.size() > p.size() && (isDigit(n[p.size()]) || n[p.size()] == 'f' ||
                                                    n[p.size()] == 'd' || n[p.size()] == 's' ||
                                                    n[p.size()] == 'i' || n[p.size()] == 'u'))
      return true;
  return false;
}

template <class T>
T nothing() {
  if constexpr (!std::is_void_v<T>) return T{};
}

// An argument kept by value; a pointer whose data glff does not know how to copy is dropped (only
// the entry points glff does not implement take such pointers, and their replay reports that).
template <class T>
T keep(T v) {
  if constexpr (std::is_pointer_v<T>) return nullptr;
  else return v;
}

}  // namespace

// Records a command; returns whether it runs now as well.
template <auto Fn, class... A>
bool compileCommand(ContextImpl& c, std::string_view name, A... a) {
  if (listInsideBeginEnd(c) && !allowedInsideBeginEnd(name)) {
    listCompileError(c, GL_INVALID_OPERATION);
    return false;
  }
  listRecord(c, [=](Context& x) { (x.*Fn)(keep(a)...); });
  return c.lists.executeToo();
}

#define GLFF_SPLICE(...) __VA_OPT__(, ) __VA_ARGS__
#define GLFF_ENTRY(ret, name, params, args)                                                   \
  ret Context::name params {                                                                  \
    if constexpr (listKind(#name) == ListKind::Command) {                                     \
      ContextImpl& impl = *impl_; /* no GL parameter is called impl */                       \
      if (listRecording(impl)) [[unlikely]] {                                                 \
        if (!compileCommand<&Context::exec_##name>(impl, #name GLFF_SPLICE args)) return nothing<ret>(); \
        ListInternalScope now(impl.lists);                                                    \
        return exec_##name args;                                                              \
      }                                                                                       \
    }                                                                                         \
    return exec_##name args;                                                                  \
  }
#include <glff/gl_entry_points.def>
#undef GLFF_ENTRY
#undef GLFF_SPLICE

}  // namespace glff
