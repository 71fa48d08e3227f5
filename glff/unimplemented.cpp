// Every GL 1.0-1.5 entry point has a Context method. This file gives each one a weak definition
// that records GL_INVALID_OPERATION and warns once, naming the call; the stage files' real
// definitions are strong and replace these at link time. So an entry point glff does not
// implement yet still links and says so, and none can drift out of the list (gl_entry_points.def).
#include <type_traits>

#include "context_impl.h"

#pragma GCC diagnostic ignored "-Wunused-parameter"

namespace glff {

namespace {

template <class T>
T nothing() {
  if constexpr (!std::is_void_v<T>) return T{};
}

}  // namespace

#define GLFF_ENTRY(ret, name, params, args)     \
  __attribute__((weak)) ret Context::exec_##name params { \
    warnUnimplemented("gl" #name);               \
    impl_->setError(GL_INVALID_OPERATION);       \
    return nothing<ret>();                       \
  }
#include <glff/gl_entry_points.def>
#undef GLFF_ENTRY

}  // namespace glff
