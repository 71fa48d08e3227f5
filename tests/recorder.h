// recorder.h -- a backend with every method of glff::Context (generated from gl_entry_points.def)
// that records the calls: name without "gl" and each argument as exact text (floats in shortest
// round-trip form with an f suffix, so string equality is bit equality). Pointer arguments are
// recorded as "null" or "ptr", or as their first N elements when peek[name] = N is set.
#pragma once

#include <GL/gl.h>

#include <charconv>
#include <cstring>
#include <map>
#include <tuple>
#include <string>
#include <type_traits>
#include <vector>

namespace glff::scene::testing {

struct RecordedCall {
  std::string name;
  std::vector<std::string> args;
  std::string str() const {
    std::string r = name + "(";
    for (size_t i = 0; i < args.size(); ++i) r += (i ? ", " : "") + args[i];
    return r + ")";
  }
};

inline std::string recFloat(float f) {
  char b[48];
  auto r = std::to_chars(b, b + sizeof b, f);
  return std::string(b, r.ptr) + "f";
}
inline std::string recDouble(double d) {
  char b[48];
  auto r = std::to_chars(b, b + sizeof b, d);
  return std::string(b, r.ptr);
}

template <class T>
T recDefault() {
  if constexpr (!std::is_void_v<T>) return T{};
}

struct Recorder {
  std::vector<RecordedCall> calls;
  std::map<std::string, int> peek;  // entry name -> how many elements of its pointer args to record
  size_t limit = static_cast<size_t>(-1);  // stop recording (not calling) after this many calls

  template <class T>
  std::string one(const T& v, int n) {
    if constexpr (std::is_pointer_v<T>) {
      using P = std::remove_cv_t<std::remove_pointer_t<T>>;
      if (!v) return "null";
      if constexpr (std::is_void_v<P> || std::is_pointer_v<P>) {
        (void)n;
        return "ptr";
      } else {
        if (n <= 0) return "ptr";
        std::string r = "{";
        for (int i = 0; i < n; ++i) r += (i ? ", " : "") + one(static_cast<P>(v[i]), 0);
        return r + "}";
      }
    } else if constexpr (std::is_same_v<T, float>) {
      return recFloat(v);
    } else if constexpr (std::is_same_v<T, double>) {
      return recDouble(v);
    } else {
      return std::to_string(v);
    }
  }

  template <class... A>
  void record(const char* name, const A&... a) {
    if (calls.size() >= limit) return;
    auto it = peek.find(name);
    const int n = it == peek.end() ? 0 : it->second;
    (void)n;
    calls.push_back({name, {one(a, n)...}});
  }

  std::vector<std::string> strings() const {
    std::vector<std::string> r;
    for (const auto& c : calls) r.push_back(c.str());
    return r;
  }

#define GLFF_ENTRY(ret, name, params, args) \
  ret name params {                         \
    recordArgs(#name, std::tuple args);     \
    return recDefault<ret>();               \
  }
  template <class Tuple>
  void recordArgs(const char* name, const Tuple& t) {
    std::apply([&](const auto&... a) { record(name, a...); }, t);
  }
#include <glff/gl_entry_points.def>
#undef GLFF_ENTRY
};

}  // namespace glff::scene::testing
