// Display lists (GL 1.5 section 5.4) as Mesa 22.3 compiles and replays them.
//
// A list is a sequence of commands. State calls become closures holding copies of their
// arguments (dlist.c's opcodes). The vertices between glBegin and glEnd, and what glDrawArrays and
// friends fetch at compile time, become vertex nodes instead (vbo_save_api.c): a node holds the
// vertices of consecutive glBegin/glEnd blocks up to the next state call, with the attributes set
// inside them; at glCallList it is drawn as one indexed multi-draw, its primitives merged as
// compile_vertex_list merges them, and its last vertex's attributes become current.
#pragma once

#include <GL/gl.h>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <unordered_map>
#include <vector>

#include "state.h"

namespace glff {

class Context;
struct ContextImpl;

// The per-vertex attributes a node can store (vbo_save's attrsz[] != 0): VertexAttribBit.

struct ListVertex {
  float pos[4] = {0, 0, 0, 1};
  float normal[3] = {0, 0, 1};
  float color[4] = {1, 1, 1, 1};
  float secondary[3] = {0, 0, 0};
  float fog = 0;
  bool edge = true;
  float tex[4] = {0, 0, 0, 1};
  float material[kMaterialAttribs][4] = {};
};

// One glBegin/glEnd block of a node (struct _mesa_prim): begin/end are false for a block cut by
// glEndList or glCallList inside glBegin/glEnd.
struct ListPrim {
  GLenum mode;
  uint32_t start, count;
  bool begin, end;
};

struct VertexNode {
  unsigned format = 0;  // VertexAttribBit: stored per vertex; the others come from the current state
  std::vector<ListVertex> vertices;
  std::vector<ListPrim> prims;
  bool noCurrentUpdate = false;  // from glDrawArrays/glDrawElements/...: current values untouched
  uint32_t wrapCount = 0;        // vertices copied from the node before, when a primitive continues
  // Replayed as immediate-mode calls (_vbo_loopback_vertex_list): the node uses an attribute
  // whose value at the start is only known at replay time, or continues a glBegin from outside.
  bool loopback = false;
  uint32_t lastVertex = 0;  // the last vertex given (playback_copy_to_current reads it)
  // compile_vertex_list's result: the index stream into `vertices` and the draws over it.
  std::vector<uint32_t> indices;
  std::vector<Primitive> draws;  // start/count index into `indices`
};

using ListCommand = std::function<void(Context&)>;

struct DisplayList {
  std::vector<ListCommand> commands;
  std::vector<std::shared_ptr<VertexNode>> nodes;
};

// The list names in use, stored or reserved by glGenLists, as disjoint half-open ranges: an absurd
// glGenLists or glDeleteLists range costs nothing.
class ListNames {
 public:
  bool contains(GLuint n) const;
  void insert(uint64_t first, uint64_t end);
  void erase(uint64_t first, uint64_t end);
  // The lowest name from which `count` names are free, 0 if there is none below 2^32 - 1.
  GLuint firstFree(uint64_t count) const;

 private:
  std::map<uint64_t, uint64_t> ranges_;  // first -> end
};

// What glNewList/glEndList and glCallList need (ctx->ListState and ctx->List in Mesa).
struct ListState {
  std::unordered_map<GLuint, std::shared_ptr<const DisplayList>> lists;  // the stored lists
  ListNames names;
  GLuint base = 0;  // glListBase
  GLuint maxKey = 0;  // the largest name ever stored (_mesa_HashTable MaxKey: glGenLists starts above it)
  // ctx->ListState.CallDepth: 1 at the top level (glCallList and glCallLists add no level), one
  // more per compiled glCallList(s) being run, which runs only below MAX_LIST_NESTING.
  int callDepth = 1;

  // The list being compiled: name 0 means none.
  GLuint name = 0;
  GLenum mode = 0;
  std::shared_ptr<DisplayList> building;
  // > 0 while commands run now on behalf of a list (glCallList's replay, or the execute half of
  // GL_COMPILE_AND_EXECUTE): their calls are not recorded again.
  int internal = 0;

  // vbo_save's state while compiling.
  enum class SavePrim { Outside, Inside, Unknown } savePrim = SavePrim::Outside;
  std::shared_ptr<VertexNode> node;  // the open node, or null
  ListVertex vtx;                    // the attributes of the next vertex
  // The attribute values the compiler last saw (ListState.CurrentAttrib) and which of them a
  // command in this list set (ActiveAttribSize != 0): a primitive continued in a new node takes
  // them for an attribute it did not store before, or is replayed in immediate mode.
  ListVertex seen;
  unsigned known = 0;
  // glMaterial calls outside glBegin/glEnd that repeat the value compiled last are dropped
  // (save_Materialfv); glCallList forgets what was compiled (invalidate_saved_current_state).
  float material[12][4] = {};
  int materialSize[12] = {};
  // The same for glShadeModel (ListState.Current.ShadeModel; 0: not known).
  GLenum shadeModel = 0;
  bool useLoopback = false;

  bool compiling() const { return name != 0; }
  bool executeToo() const { return mode == GL_COMPILE_AND_EXECUTE; }
};

// Hooks for the calls that feed vertex nodes (api_vertex.cpp, api_state.cpp, api_arrays.cpp).
// listRecording: a list is being compiled and this call is the application's, not a replay.
bool listRecording(const ContextImpl& c);
// Appends a command to the list being compiled, after ending the open vertex node.
void listRecord(ContextImpl& c, ListCommand command);
// glBegin/glEnd while compiling; they return whether the call also runs now (COMPILE_AND_EXECUTE).
bool listBegin(ContextImpl& c, GLenum mode, bool noCurrentUpdate);
bool listEnd(ContextImpl& c);
// Inside a glBegin/glEnd being compiled: attributes and vertices go into the node.
bool listInsideBeginEnd(const ContextImpl& c);
void listAttrib(ContextImpl& c, unsigned bit, const float* v);
// An attribute set by a command of the list: the compiler now knows its value (save_Attr*).
void listSeen(ContextImpl& c, unsigned bit, const float* v);
void listVertex(ContextImpl& c, const float pos[4]);
// glMaterial while compiling: per-vertex material inside glBegin/glEnd, else a command. Returns
// whether the call goes on to run now (only after a compile-time error under
// GL_COMPILE_AND_EXECUTE: outside glBegin/glEnd it has run already, before the open node).
bool listMaterial(ContextImpl& c, GLenum face, GLenum pname, const float* params);
// glShadeModel while compiling (save_ShadeModel): under GL_COMPILE_AND_EXECUTE it runs first, as
// glMaterial does, before the open vertex node is compiled and run.
void listShadeModel(ContextImpl& c, GLenum mode);
// The compile-time error of a call (_mesa_compile_error): stored in the list, raised when it runs
// (and now as well under GL_COMPILE_AND_EXECUTE).
void listCompileError(ContextImpl& c, GLenum error);
bool listExecuteToo(const ContextImpl& c);

// Calls made while it lives run now and are not recorded (a replay, or the execute half of
// GL_COMPILE_AND_EXECUTE).
struct ListInternalScope {
  ListState& l;
  explicit ListInternalScope(ListState& s) : l(s) { ++l.internal; }
  ~ListInternalScope() { --l.internal; }
  ListInternalScope(const ListInternalScope&) = delete;
  ListInternalScope& operator=(const ListInternalScope&) = delete;
};

// A vertex attribute call while compiling: into the open node inside glBegin/glEnd, else a command
// (`replay`, which holds the converted values). Returns whether the call goes on to run now.
template <class Replay>
bool listCompileAttrib(ContextImpl& c, unsigned bit, const float* v, Replay replay) {
  if (!listRecording(c)) return true;
  if (listInsideBeginEnd(c)) {
    listAttrib(c, bit, v);
    return false;  // runs with its node
  } else {
    listSeen(c, bit, v);
    listRecord(c, std::move(replay));
  }
  return listExecuteToo(c);
}

// A state call that takes a pointer, while compiling: `replay` holds copies of the values the call
// reads. Inside glBegin/glEnd it is a compile-time GL_INVALID_OPERATION instead. Returns whether
// the call goes on to run now.
template <class Replay>
bool listCompileState(ContextImpl& c, Replay replay) {
  if (!listRecording(c)) return true;
  if (listInsideBeginEnd(c)) {
    listCompileError(c, GL_INVALID_OPERATION);
    return false;
  }
  listRecord(c, std::move(replay));
  return listExecuteToo(c);
}

}  // namespace glff
