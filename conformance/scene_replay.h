// scene_replay.h -- replays a parsed Scene into any backend with GL-named methods
// (glff::Context, a Mesa forwarder, a recorder): gl.Lightfv(GLenum, GLenum, const GLfloat*), ...
#pragma once

#include <GL/gl.h>

#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

#include <glff/glu_shapes.h>

#include "scene.h"

namespace glff::scene {
namespace detail {

// Mutable copies of every array of a scene (named and inline), alive for one replay: GL may keep a
// pointer (glVertexPointer) and read it at a later call, and element assignments change it.
class ReplayStorage {
 public:
  explicit ReplayStorage(const Scene& s);
  void* ptr(int array, int offset);
  void set(int array, int index, double value);

 private:
  const Scene& scene_;
  std::vector<std::vector<double>> buf_;  // double-typed storage only for its alignment
};

template <class T>
T convertArg(const Arg& a, ReplayStorage& st) {
  if constexpr (std::is_pointer_v<T>) {
    using P = std::remove_pointer_t<T>;
    if constexpr (std::is_pointer_v<P>) {
      return nullptr;  // pointer-to-pointer parameters are rejected by the parser
    } else {
      if (a.kind != Arg::Array) return nullptr;
      return static_cast<T>(st.ptr(a.array, a.offset));
    }
  } else if constexpr (std::is_floating_point_v<T>) {
    return static_cast<T>(a.d);
  } else {
    return static_cast<T>(a.i);
  }
}

template <class F>
struct Invoker;
template <class R, class... A>
struct Invoker<R(A...)> {
  template <class Fn>
  static void call(const Arg* a, ReplayStorage& st, Fn&& fn) {
    impl(a, st, fn, std::index_sequence_for<A...>{});
  }
  template <class Fn, std::size_t... I>
  static void impl([[maybe_unused]] const Arg* a, [[maybe_unused]] ReplayStorage& st, Fn& fn,
                   std::index_sequence<I...>) {
    fn(convertArg<A>(a[I], st)...);
  }
};

template <class GL>
using CallFn = void (*)(GL&, const Arg*, ReplayStorage&);

template <class GL>
const CallFn<GL>* callTable() {
  static const CallFn<GL> table[] = {
#define GLFF_ENTRY(ret, name, params, args)                                                   \
  [](GL& gl, const Arg* a, ReplayStorage& st) {                                               \
    Invoker<ret params>::call(a, st, [&gl](auto... x) { static_cast<void>(gl.name(x...)); }); \
  },
#include <glff/gl_entry_points.def>
#undef GLFF_ENTRY
  };
  return table;
}

}  // namespace detail

template <class GL>
void replay(const Scene& s, GL& gl) {
  detail::ReplayStorage storage(s);
  const detail::CallFn<GL>* table = detail::callTable<GL>();
  for (const Statement& st : s.statements) {
    const Arg* a = st.args.data();
    switch (st.kind) {
      case Statement::Call:
        table[st.entry](gl, a, storage);
        break;
      case Statement::Assign:
        if (st.array >= 0) storage.set(st.array, st.index, st.args[0].d);
        break;
      case Statement::Glu:
        switch (static_cast<GluShape>(st.entry)) {
          case GluShape::LookAt:
            shapes::lookAt(gl, a[0].d, a[1].d, a[2].d, a[3].d, a[4].d, a[5].d, a[6].d, a[7].d, a[8].d);
            break;
          case GluShape::Perspective: shapes::perspective(gl, a[0].d, a[1].d, a[2].d, a[3].d); break;
          case GluShape::Ortho2D: shapes::ortho2D(gl, a[0].d, a[1].d, a[2].d, a[3].d); break;
          case GluShape::SolidTeapot: shapes::solidTeapot(gl, a[0].d); break;
          case GluShape::SolidSphere:
            shapes::solidSphere(gl, a[0].d, static_cast<int>(a[1].i), static_cast<int>(a[2].i));
            break;
          case GluShape::SolidTorus:
            shapes::solidTorus(gl, a[0].d, a[1].d, static_cast<int>(a[2].i), static_cast<int>(a[3].i));
            break;
          case GluShape::SolidCube: shapes::solidCube(gl, a[0].d); break;
          case GluShape::SolidCone:
            shapes::solidCone(gl, a[0].d, a[1].d, static_cast<int>(a[2].i), static_cast<int>(a[3].i));
            break;
        }
        break;
      case Statement::DeclScalar:
      case Statement::DeclArray:
        break;  // values are folded into the calls; arrays are initialised by ReplayStorage
    }
  }
}

}  // namespace glff::scene
