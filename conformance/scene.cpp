// scene.cpp -- lexer, preprocessor, parser/evaluator, printer and replay storage for scene files.
#include "scene.h"

#include <GL/gl.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>

#include "scene_replay.h"

namespace glff::scene {

// ===================================================================================== types ===

const char* typeName(BaseType t) {
  switch (t) {
    case BaseType::Void: return "void";
    case BaseType::Byte: return "GLbyte";
    case BaseType::UByte: return "GLubyte";
    case BaseType::Char: return "char";
    case BaseType::Short: return "GLshort";
    case BaseType::UShort: return "GLushort";
    case BaseType::Int: return "GLint";
    case BaseType::UInt: return "GLuint";
    case BaseType::Long: return "GLintptr";
    case BaseType::Float: return "GLfloat";
    case BaseType::Double: return "GLdouble";
  }
  return "?";
}

int typeSize(BaseType t) {
  switch (t) {
    case BaseType::Void: return 1;
    case BaseType::Byte: case BaseType::UByte: case BaseType::Char: return 1;
    case BaseType::Short: case BaseType::UShort: return 2;
    case BaseType::Int: case BaseType::UInt: case BaseType::Float: return 4;
    case BaseType::Long: case BaseType::Double: return 8;
  }
  return 1;
}

static bool isFloatType(BaseType t) { return t == BaseType::Float || t == BaseType::Double; }

namespace {

struct ParamDesc {
  enum Kind : uint8_t { Scalar, Pointer, PointerToPointer } kind = Scalar;
  BaseType type = BaseType::Int;  // scalar type or pointee type
  bool constPointee = false;
  std::string text;               // "const GLfloat *params"
};

template <class>
[[maybe_unused]] inline constexpr bool kAlwaysFalse = false;  // clang -Wunused-const-variable misses the use

template <class T>
constexpr BaseType baseOf() {
  using U = std::remove_cv_t<T>;
  if constexpr (std::is_void_v<U>) return BaseType::Void;
  else if constexpr (std::is_same_v<U, float>) return BaseType::Float;
  else if constexpr (std::is_same_v<U, double>) return BaseType::Double;
  else if constexpr (std::is_same_v<U, signed char>) return BaseType::Byte;
  else if constexpr (std::is_same_v<U, unsigned char>) return BaseType::UByte;
  else if constexpr (std::is_same_v<U, char>) return BaseType::Char;
  else if constexpr (std::is_same_v<U, short>) return BaseType::Short;
  else if constexpr (std::is_same_v<U, unsigned short>) return BaseType::UShort;
  else if constexpr (std::is_same_v<U, int>) return BaseType::Int;
  else if constexpr (std::is_same_v<U, unsigned int>) return BaseType::UInt;
  else if constexpr (std::is_integral_v<U> && std::is_signed_v<U> && sizeof(U) == 8) return BaseType::Long;
  else static_assert(kAlwaysFalse<T>, "unhandled GL parameter type");
}

template <class T>
ParamDesc describe() {
  ParamDesc d;
  if constexpr (std::is_pointer_v<T>) {
    using P = std::remove_pointer_t<T>;
    if constexpr (std::is_pointer_v<P>) {
      d.kind = ParamDesc::PointerToPointer;
      d.type = BaseType::Void;
    } else {
      d.kind = ParamDesc::Pointer;
      d.type = baseOf<P>();
      d.constPointee = std::is_const_v<P>;
    }
  } else {
    d.type = baseOf<T>();
  }
  return d;
}

template <class F>
struct Sig;
template <class R, class... A>
struct Sig<R(A...)> {
  static std::vector<ParamDesc> list() { return {describe<A>()...}; }
};

struct FuncInfo {
  std::string name;  // full: "glLightfv", "gluLookAt"
  std::vector<ParamDesc> params;
  std::string sig;   // "(GLenum light, GLenum pname, const GLfloat *params)"
  bool glu = false;
  int id = 0;        // entry index or GluShape
};

std::string trim(std::string_view s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return std::string(s.substr(a, b - a));
}

void splitParamTexts(FuncInfo& f) {
  std::string inner = f.sig.substr(1, f.sig.size() - 2);
  std::vector<std::string> parts;
  size_t start = 0;
  if (!trim(inner).empty()) {
    for (size_t i = 0; i <= inner.size(); ++i)
      if (i == inner.size() || inner[i] == ',') {
        parts.push_back(trim(std::string_view(inner).substr(start, i - start)));
        start = i + 1;
      }
  }
  for (size_t i = 0; i < f.params.size() && i < parts.size(); ++i) f.params[i].text = parts[i];
}

struct Tables {
  std::vector<FuncInfo> entries;                   // by entry index
  std::vector<FuncInfo> glus;                      // by GluShape
  std::unordered_map<std::string, const FuncInfo*> funcs;  // full name -> info
  std::vector<std::string> funcNames;
  std::unordered_map<std::string, uint64_t> enums;
  std::vector<std::string> enumNames;
  uint64_t e(const char* n) const { return enums.at(n); }
};

const Tables& tables() {
  static const Tables t = [] {
    Tables t;
#define GLFF_ENTRY(ret, name, params, args) \
  t.entries.push_back(FuncInfo{"gl" #name, Sig<ret params>::list(), #params, false, 0});
#include <glff/gl_entry_points.def>
#undef GLFF_ENTRY
    for (size_t i = 0; i < t.entries.size(); ++i) {
      t.entries[i].id = static_cast<int>(i);
      splitParamTexts(t.entries[i]);
    }
    struct G { const char* name; GluShape s; const char* sig; };
    const G gl[] = {
        {"gluLookAt", GluShape::LookAt,
         "(GLdouble eyeX, GLdouble eyeY, GLdouble eyeZ, GLdouble centerX, GLdouble centerY, GLdouble centerZ, "
         "GLdouble upX, GLdouble upY, GLdouble upZ)"},
        {"gluPerspective", GluShape::Perspective, "(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar)"},
        {"gluOrtho2D", GluShape::Ortho2D, "(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top)"},
        {"glutSolidTeapot", GluShape::SolidTeapot, "(GLdouble size)"},
        {"glutSolidSphere", GluShape::SolidSphere, "(GLdouble radius, GLint slices, GLint stacks)"},
        {"glutSolidTorus", GluShape::SolidTorus,
         "(GLdouble innerRadius, GLdouble outerRadius, GLint sides, GLint rings)"},
        {"glutSolidCube", GluShape::SolidCube, "(GLdouble size)"},
        {"glutSolidCone", GluShape::SolidCone, "(GLdouble base, GLdouble height, GLint slices, GLint stacks)"},
    };
    for (const G& g : gl) {
      FuncInfo f{g.name, {}, g.sig, true, static_cast<int>(g.s)};
      size_t n = std::count(f.sig.begin(), f.sig.end(), ',') + 1;
      for (size_t i = 0; i < n; ++i) f.params.push_back(ParamDesc{});
      splitParamTexts(f);
      for (auto& p : f.params) p.type = p.text.rfind("GLint", 0) == 0 ? BaseType::Int : BaseType::Double;
      t.glus.push_back(f);
    }
    for (const auto& f : t.entries) t.funcs[f.name] = &f;
    for (const auto& f : t.glus) t.funcs[f.name] = &f;
    for (const auto& [n, f] : t.funcs) t.funcNames.push_back(n);
    std::sort(t.funcNames.begin(), t.funcNames.end());
#define GLFF_ENUM(name, value)                             \
  t.enums.emplace(#name, static_cast<uint64_t>(value)); \
  t.enumNames.push_back(#name);
#include <glff/gl_enums.def>
#undef GLFF_ENUM
    return t;
  }();
  return t;
}

}  // namespace

int entryCount() { return static_cast<int>(tables().entries.size()); }
const char* entryName(int e) { return tables().entries.at(e).name.c_str() + 2; }
int findEntry(std::string_view n) {
  auto it = tables().funcs.find("gl" + std::string(n));
  return it == tables().funcs.end() || it->second->glu ? -1 : it->second->id;
}
const char* gluName(GluShape s) { return tables().glus.at(static_cast<int>(s)).name.c_str(); }

std::string Diagnostic::to_string() const {
  std::string r = file + ":";
  if (line > 0) r += std::to_string(line) + ":" + std::to_string(column) + ":";
  return r + " error: " + message;
}

// ============================================================================ did you mean ===

namespace {

// Levenshtein distance where a substitution that only changes case costs nothing.
int editDistance(std::string_view a, std::string_view b, int limit) {
  const size_t n = a.size(), m = b.size();
  if (static_cast<int>(n > m ? n - m : m - n) > limit) return limit + 1;
  constexpr size_t kMax = 96;
  if (n >= kMax || m >= kMax) return limit + 1;
  int prev[kMax], cur[kMax];
  for (size_t j = 0; j <= m; ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= n; ++i) {
    cur[0] = static_cast<int>(i);
    int best = cur[0];
    const int ca = std::tolower(static_cast<unsigned char>(a[i - 1]));
    for (size_t j = 1; j <= m; ++j) {
      const bool same = ca == std::tolower(static_cast<unsigned char>(b[j - 1]));
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)});
      best = std::min(best, cur[j]);
    }
    if (best > limit) return limit + 1;
    std::copy(cur, cur + m + 1, prev);
  }
  return prev[m];
}

template <class Range>
void bestMatch(std::string_view name, const Range& cands, int& bestD, std::string& best) {
  const int len = static_cast<int>(name.size());
  const int limit = len <= 2 ? 0 : len <= 4 ? 1 : len <= 8 ? 2 : 3;
  for (const auto& c : cands) {
    std::string_view cv(c);
    if (cv == name) continue;
    const int d = editDistance(name, cv, std::min(limit, bestD));
    if (d <= limit && (d < bestD || (d == bestD && cv.size() == name.size() && best.size() != name.size()))) {
      bestD = d;
      best = std::string(cv);
    }
  }
}

}  // namespace

// ==================================================================================== lexer ===

namespace {

enum class TK : uint8_t { Ident, Number, String, Punct, End, Bad };

struct Token {
  TK kind = TK::End;
  std::string text;
  int line = 1, col = 1;
  int endLine = 1, endCol = 1;  // position just after the token
  size_t off = 0, end = 0;
  bool bol = false;             // first token on its (logical) line
  int logical = 0;              // logical line number (backslash-newline joins lines)
};

struct HeaderComment {
  std::string text;  // after the '@'
  int line, col;     // of the '@'
  size_t off;
};

class Diags {
 public:
  Diags(std::string file, std::vector<Diagnostic>& out) : file_(std::move(file)), out_(out) {}
  void error(int line, int col, std::string msg) {
    ++count_;
    if (count_ > kMax) return;
    if (count_ == kMax) msg = "too many errors; stopping here";
    out_.push_back({file_, line, col, std::move(msg)});
  }
  int count() const { return count_; }
  bool saturated() const { return count_ >= kMax; }

 private:
  static constexpr int kMax = 50;
  std::string file_;
  std::vector<Diagnostic>& out_;
  int count_ = 0;
};

std::string describeChar(unsigned char c) {
  char buf[16];
  if (c >= 0x20 && c < 0x7f) std::snprintf(buf, sizeof buf, "'%c'", c);
  else std::snprintf(buf, sizeof buf, "'\\x%02x'", c);
  return buf;
}

class Lexer {
 public:
  Lexer(std::string_view s, Diags& d) : s_(s), d_(d) {}

  void run(std::vector<Token>& toks, std::vector<HeaderComment>& headers) {
    for (;;) {
      skipSpace(headers);
      Token t;
      t.line = line_;
      t.col = col();
      t.off = p_;
      t.bol = bol_;
      t.logical = logical_;
      if (p_ >= s_.size()) {
        t.kind = TK::End;
        t.endLine = line_;
        t.endCol = col();
        t.end = p_;
        toks.push_back(t);
        return;
      }
      bol_ = false;
      lexToken(t);
      t.end = p_;
      t.endLine = line_;
      t.endCol = col();
      t.text = std::string(s_.substr(t.off, p_ - t.off));
      toks.push_back(std::move(t));
    }
  }

 private:
  int col() const { return static_cast<int>(p_ - lineStart_) + 1; }
  char at(size_t i) const { return i < s_.size() ? s_[i] : '\0'; }
  void newline() {  // s_[p_] == '\n'
    ++p_;
    ++line_;
    lineStart_ = p_;
  }

  void skipSpace(std::vector<HeaderComment>& headers) {
    while (p_ < s_.size()) {
      const char c = s_[p_];
      if (c == '\n') {
        newline();
        ++logical_;
        bol_ = true;
      } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
        ++p_;
      } else if (c == '\\' && (at(p_ + 1) == '\n' || (at(p_ + 1) == '\r' && at(p_ + 2) == '\n'))) {
        p_ += at(p_ + 1) == '\r' ? 2 : 1;
        newline();  // line continuation: same logical line
      } else if (c == '/' && at(p_ + 1) == '/') {
        size_t q = p_ + 2;
        while (q < s_.size() && (s_[q] == ' ' || s_[q] == '\t')) ++q;
        size_t e = s_.find('\n', p_);
        if (e == std::string_view::npos) e = s_.size();
        if (q < e && s_[q] == '@') {
          std::string text(s_.substr(q + 1, e - q - 1));
          while (!text.empty() && (text.back() == '\r' || text.back() == ' ' || text.back() == '\t')) text.pop_back();
          headers.push_back({text, line_, static_cast<int>(q - lineStart_) + 1, q});
        }
        p_ = e;
      } else if (c == '/' && at(p_ + 1) == '*') {
        const int l = line_, cl = col();
        p_ += 2;
        bool closed = false;
        while (p_ < s_.size()) {
          if (s_[p_] == '*' && at(p_ + 1) == '/') {
            p_ += 2;
            closed = true;
            break;
          }
          if (s_[p_] == '\n') newline();
          else ++p_;
        }
        if (!closed) d_.error(l, cl, "unterminated /* comment (expected '*/' before the end of the file)");
      } else {
        return;
      }
    }
  }

  static bool identStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
  static bool identChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

  void lexToken(Token& t) {
    const char c = s_[p_];
    if (identStart(c)) {
      while (p_ < s_.size() && identChar(s_[p_])) ++p_;
      t.kind = TK::Ident;
      return;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || (c == '.' && std::isdigit(static_cast<unsigned char>(at(p_ + 1))))) {
      ++p_;
      while (p_ < s_.size()) {
        const char d = s_[p_];
        if (identChar(d) || d == '.') {
          ++p_;
        } else if ((d == '+' || d == '-') && (s_[p_ - 1] == 'e' || s_[p_ - 1] == 'E' || s_[p_ - 1] == 'p' || s_[p_ - 1] == 'P')) {
          ++p_;
        } else {
          break;
        }
      }
      t.kind = TK::Number;
      return;
    }
    if (c == '"' || c == '\'') {
      ++p_;
      bool closed = false;
      while (p_ < s_.size() && s_[p_] != '\n') {
        if (s_[p_] == '\\' && p_ + 1 < s_.size() && s_[p_ + 1] != '\n') {
          p_ += 2;
          continue;
        }
        if (s_[p_] == c) {
          ++p_;
          closed = true;
          break;
        }
        ++p_;
      }
      t.kind = TK::Bad;
      if (!closed)
        d_.error(t.line, t.col, c == '"' ? "unterminated string literal (expected '\"' before the end of the line)"
                                         : "unterminated character constant");
      else if (c == '"')
        t.kind = TK::String;
      else
        d_.error(t.line, t.col, "character constants are not supported in scene files");
      return;
    }
    static const char* const kPunct[] = {"<<=", ">>=", "<<", ">>", "+=", "-=", "*=", "/=", "%=", "|=", "&=", "^=",
                                         "++",  "--",  "&&", "||", "==", "!=", "<=", ">=", "->", "##", "(", ")",
                                         "[",   "]",   "{",  "}",  ",",  ";",  "=",  "+",  "-",  "*",  "/", "%",
                                         "|",   "&",   "^",  "~",  "!",  "<",  ">",  "?",  ":",  ".",  "#"};
    for (const char* pu : kPunct) {
      const size_t n = std::strlen(pu);
      if (s_.substr(p_, n) == pu) {
        p_ += n;
        t.kind = TK::Punct;
        return;
      }
    }
    // Anything else: report a run of the same kind of junk once.
    d_.error(t.line, t.col, "unexpected character " + describeChar(static_cast<unsigned char>(c)));
    ++p_;
    t.kind = TK::Bad;
  }

  std::string_view s_;
  Diags& d_;
  size_t p_ = 0;
  int line_ = 1;
  size_t lineStart_ = 0;
  int logical_ = 1;
  bool bol_ = true;
};

// ============================================================================ preprocessor ===

struct Macro {
  std::vector<Token> body;
  int line;
};

class Preprocessor {
 public:
  Preprocessor(Diags& d) : d_(d) {}
  size_t firstStatementOff = std::numeric_limits<size_t>::max();
  std::unordered_map<std::string, Macro> macros;

  std::vector<Token> run(const std::vector<Token>& in) {
    std::vector<Token> out;
    size_t i = 0;
    while (i < in.size()) {
      const Token& t = in[i];
      if (t.kind == TK::End) break;
      if (t.kind == TK::Punct && t.text == "#" && t.bol) {
        size_t j = i + 1;
        std::vector<Token> line;
        while (j < in.size() && in[j].kind != TK::End && in[j].logical == t.logical) line.push_back(in[j++]);
        directive(t, line);
        i = j;
        continue;
      }
      if (firstStatementOff == std::numeric_limits<size_t>::max()) firstStatementOff = t.off;
      std::vector<std::string> active;
      expand(t, out, active);
      ++i;
    }
    Token end = in.empty() ? Token{} : in.back();
    end.kind = TK::End;
    end.text.clear();
    out.push_back(end);
    return out;
  }

 private:
  void directive(const Token& hash, const std::vector<Token>& line) {
    if (line.empty()) return;  // null directive
    const Token& d = line[0];
    if (d.kind != TK::Ident) {
      d_.error(d.line, d.col, "expected a preprocessor directive (#define) after '#'");
      return;
    }
    if (d.text == "include" || d.text == "pragma") return;  // pasted code: harmless
    if (d.text == "undef") {
      if (line.size() < 2 || line[1].kind != TK::Ident) {
        d_.error(d.endLine, d.endCol, "expected a macro name after #undef");
        return;
      }
      macros.erase(line[1].text);
      return;
    }
    if (d.text != "define") {
      d_.error(d.line, d.col, "unsupported preprocessor directive '#" + d.text + "' (only #define, #undef and #include are accepted)");
      return;
    }
    if (line.size() < 2 || line[1].kind != TK::Ident) {
      const Token& at = line.size() < 2 ? d : line[1];
      d_.error(line.size() < 2 ? d.endLine : at.line, line.size() < 2 ? d.endCol : at.col,
               "expected a macro name after #define");
      return;
    }
    const Token& name = line[1];
    if (line.size() > 2 && line[2].text == "(" && line[2].kind == TK::Punct && line[2].off == name.end) {
      d_.error(line[2].line, line[2].col, "function-like macros are not supported (only #define NAME tokens)");
      return;
    }
    Macro m{std::vector<Token>(line.begin() + 2, line.end()), name.line};
    auto it = macros.find(name.text);
    if (it != macros.end()) {
      bool same = it->second.body.size() == m.body.size();
      for (size_t k = 0; same && k < m.body.size(); ++k) same = it->second.body[k].text == m.body[k].text;
      if (!same) {
        d_.error(name.line, name.col, "redefinition of macro '" + name.text + "' with a different value (first defined at line " +
                                          std::to_string(it->second.line) + ")");
      }
      return;
    }
    (void)hash;
    macros.emplace(name.text, std::move(m));
  }

  void expand(const Token& t, std::vector<Token>& out, std::vector<std::string>& active) {
    if (overflow_) return;
    if (t.kind == TK::Ident) {
      auto it = macros.find(t.text);
      if (it != macros.end() && std::find(active.begin(), active.end(), t.text) == active.end()) {
        active.push_back(t.text);
        for (const Token& b : it->second.body) {
          Token c = b;
          c.bol = false;
          expand(c, out, active);
        }
        active.pop_back();
        return;
      }
    }
    if (out.size() >= kMaxTokens) {
      if (!overflow_) d_.error(t.line, t.col, "macro expansion produces too many tokens");
      overflow_ = true;
      return;
    }
    out.push_back(t);
  }

  static constexpr size_t kMaxTokens = 1 << 18;
  Diags& d_;
  bool overflow_ = false;
};

// ================================================================================== values ===

enum class VK : uint8_t { Int, UInt, Long, ULong, Float, Double };

struct Val {
  VK k = VK::Int;
  uint64_t u = 0;  // integer bits (sign-extended to 64 for signed kinds)
  double d = 0;    // Float (exactly a float) / Double
  bool bad = false;
};

bool isIntK(VK k) { return k != VK::Float && k != VK::Double; }
bool isSignedK(VK k) { return k == VK::Int || k == VK::Long; }
int rankK(VK k) { return (k == VK::Int || k == VK::UInt) ? 1 : 2; }
const char* nameK(VK k) {
  switch (k) {
    case VK::Int: return "int";
    case VK::UInt: return "unsigned int";
    case VK::Long: return "long";
    case VK::ULong: return "unsigned long";
    case VK::Float: return "float";
    case VK::Double: return "double";
  }
  return "?";
}

Val mkInt(VK k, uint64_t bits) {
  Val v;
  v.k = k;
  switch (k) {
    case VK::Int: v.u = static_cast<uint64_t>(static_cast<int64_t>(static_cast<int32_t>(static_cast<uint32_t>(bits)))); break;
    case VK::UInt: v.u = bits & 0xffffffffu; break;
    default: v.u = bits; break;
  }
  return v;
}
Val mkF(VK k, double d) {
  Val v;
  v.k = k;
  v.d = d;
  return v;
}
Val badVal() {
  Val v;
  v.bad = true;
  return v;
}

double asDouble(const Val& v) {
  if (!isIntK(v.k)) return v.d;
  return isSignedK(v.k) ? static_cast<double>(static_cast<int64_t>(v.u)) : static_cast<double>(v.u);
}
float asFloatFromInt(const Val& v) {
  return isSignedK(v.k) ? static_cast<float>(static_cast<int64_t>(v.u)) : static_cast<float>(v.u);
}

VK commonKind(VK a, VK b) {
  if (a == VK::Double || b == VK::Double) return VK::Double;
  if (a == VK::Float || b == VK::Float) return VK::Float;
  if (isSignedK(a) == isSignedK(b)) return rankK(a) >= rankK(b) ? a : b;
  const VK us = isSignedK(a) ? b : a, sg = isSignedK(a) ? a : b;
  if (rankK(us) >= rankK(sg)) return us;
  return sg;  // long can represent every unsigned int
}

// Stored value of C type t (Arg i/d) -> Val after integer promotion.
Val valOfStored(BaseType t, int64_t i, double d) {
  switch (t) {
    case BaseType::Float: return mkF(VK::Float, d);
    case BaseType::Double: return mkF(VK::Double, d);
    case BaseType::UInt: return mkInt(VK::UInt, static_cast<uint64_t>(i));
    case BaseType::Long: return mkInt(VK::Long, static_cast<uint64_t>(i));
    default: return mkInt(VK::Int, static_cast<uint64_t>(i));
  }
}

struct IntRange {
  int bits;
  bool sign;
};
IntRange rangeOf(BaseType t) {
  switch (t) {
    case BaseType::Byte: case BaseType::Char: return {8, true};
    case BaseType::UByte: return {8, false};
    case BaseType::Short: return {16, true};
    case BaseType::UShort: return {16, false};
    case BaseType::Int: return {32, true};
    case BaseType::UInt: return {32, false};
    default: return {64, true};
  }
}

std::string fmtG(double d) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, d);
  return std::string(buf, r.ptr);
}

// ================================================================================= printing ===

std::string fmtFloat(float f) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, f);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s + "f";
}
std::string fmtDouble(double d) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, d);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}
std::string fmtValue(BaseType t, int64_t i, double d) {
  if (t == BaseType::Float) return fmtFloat(static_cast<float>(d));
  if (t == BaseType::Double) return fmtDouble(d);
  if (i == std::numeric_limits<int64_t>::min()) return "(-9223372036854775807 - 1)";
  return std::to_string(i);
}

}  // namespace

// ================================================================================== parser ===

namespace {

struct Sync {};  // thrown after a syntax error: skip to the next ';'

struct Sym {
  bool isArray = false;
  BaseType type = BaseType::Float;
  bool isConst = false;
  int line = 0;
  int64_t i = 0;  // scalar value
  double d = 0;
  int array = -1;
  std::vector<double> cur;  // array contents now
};

struct TypeSpec {
  BaseType type = BaseType::Float;
  std::string spelling;
  bool isConst = false;
};

const std::unordered_map<std::string, BaseType>& glTypedefs() {
  static const std::unordered_map<std::string, BaseType> m = {
      {"GLfloat", BaseType::Float},    {"GLclampf", BaseType::Float},   {"GLdouble", BaseType::Double},
      {"GLclampd", BaseType::Double},  {"GLint", BaseType::Int},        {"GLsizei", BaseType::Int},
      {"GLuint", BaseType::UInt},      {"GLenum", BaseType::UInt},      {"GLbitfield", BaseType::UInt},
      {"GLshort", BaseType::Short},    {"GLushort", BaseType::UShort},  {"GLbyte", BaseType::Byte},
      {"GLubyte", BaseType::UByte},    {"GLboolean", BaseType::UByte},  {"GLvoid", BaseType::Void},
  };
  return m;
}
const std::unordered_set<std::string>& cTypeWords() {
  static const std::unordered_set<std::string> s = {"const", "static", "unsigned", "signed", "int",
                                                    "short", "char",   "float",    "double", "long", "void"};
  return s;
}

struct MathFn {
  int arity;
  bool isFloat;
  double (*f1)(double);
  double (*f2)(double, double);
  float (*g1)(float);
  float (*g2)(float, float);
};
const std::unordered_map<std::string, MathFn>& mathFns() {
  static const std::unordered_map<std::string, MathFn> m = {
      {"sin", {1, false, [](double x) { return std::sin(x); }, nullptr, nullptr, nullptr}},
      {"cos", {1, false, [](double x) { return std::cos(x); }, nullptr, nullptr, nullptr}},
      {"tan", {1, false, [](double x) { return std::tan(x); }, nullptr, nullptr, nullptr}},
      {"asin", {1, false, [](double x) { return std::asin(x); }, nullptr, nullptr, nullptr}},
      {"acos", {1, false, [](double x) { return std::acos(x); }, nullptr, nullptr, nullptr}},
      {"atan", {1, false, [](double x) { return std::atan(x); }, nullptr, nullptr, nullptr}},
      {"sqrt", {1, false, [](double x) { return std::sqrt(x); }, nullptr, nullptr, nullptr}},
      {"fabs", {1, false, [](double x) { return std::fabs(x); }, nullptr, nullptr, nullptr}},
      {"floor", {1, false, [](double x) { return std::floor(x); }, nullptr, nullptr, nullptr}},
      {"ceil", {1, false, [](double x) { return std::ceil(x); }, nullptr, nullptr, nullptr}},
      {"exp", {1, false, [](double x) { return std::exp(x); }, nullptr, nullptr, nullptr}},
      {"log", {1, false, [](double x) { return std::log(x); }, nullptr, nullptr, nullptr}},
      {"atan2", {2, false, nullptr, [](double x, double y) { return std::atan2(x, y); }, nullptr, nullptr}},
      {"pow", {2, false, nullptr, [](double x, double y) { return std::pow(x, y); }, nullptr, nullptr}},
      {"fmod", {2, false, nullptr, [](double x, double y) { return std::fmod(x, y); }, nullptr, nullptr}},
      {"sinf", {1, true, nullptr, nullptr, [](float x) { return std::sin(x); }, nullptr}},
      {"cosf", {1, true, nullptr, nullptr, [](float x) { return std::cos(x); }, nullptr}},
      {"tanf", {1, true, nullptr, nullptr, [](float x) { return std::tan(x); }, nullptr}},
      {"sqrtf", {1, true, nullptr, nullptr, [](float x) { return std::sqrt(x); }, nullptr}},
      {"fabsf", {1, true, nullptr, nullptr, [](float x) { return std::fabs(x); }, nullptr}},
      {"powf", {2, true, nullptr, nullptr, nullptr, [](float x, float y) { return std::pow(x, y); }}},
  };
  return m;
}

const std::unordered_map<std::string, double>& constants() {
  static const std::unordered_map<std::string, double> m = {
      {"M_PI", 3.14159265358979323846}, {"M_PI_2", 1.57079632679489661923}, {"M_PI_4", 0.78539816339744830962}};
  return m;
}

const char* const kWireNames[] = {"glutWireTeapot",      "glutWireSphere",      "glutWireTorus",
                                  "glutWireCube",        "glutWireCone",        "glutWireDodecahedron",
                                  "glutWireOctahedron",  "glutWireTetrahedron", "glutWireIcosahedron",
                                  "glutSolidDodecahedron", "glutSolidOctahedron", "glutSolidTetrahedron",
                                  "glutSolidIcosahedron"};

constexpr size_t kMaxArray = 1 << 20;
constexpr size_t kMaxTotalArray = 1 << 22;
constexpr int64_t kMaxShapeCount = 1000;

class Parser {
 public:
  Parser(std::vector<Token> toks, Diags& d, Scene& sc, const Preprocessor& pp)
      : t_(std::move(toks)), d_(d), sc_(sc), pp_(pp), T_(tables()) {}

  void run() {
    while (peek().kind != TK::End && !d_.saturated()) {
      const size_t startPos = pos_;
      try {
        statement();
      } catch (const Sync&) {
        while (peek().kind != TK::End && !isP(peek(), ";")) ++pos_;
        if (peek().kind != TK::End) ++pos_;
      }
      if (pos_ == startPos) ++pos_;  // always make progress
    }
  }

 private:
  // ------------------------------------------------------------------------- token helpers --
  const Token& peek(size_t k = 0) const { return t_[std::min(pos_ + k, t_.size() - 1)]; }
  const Token& prev() const { return t_[pos_ == 0 ? 0 : pos_ - 1]; }
  const Token& next() {
    const Token& t = peek();
    if (pos_ < t_.size() - 1) ++pos_;
    return t;
  }
  static bool isP(const Token& t, const char* p) { return t.kind == TK::Punct && t.text == p; }
  bool accept(const char* p) {
    if (isP(peek(), p)) {
      next();
      return true;
    }
    return false;
  }
  static std::string show(const Token& t) {
    switch (t.kind) {
      case TK::End: return "the end of the file";
      case TK::String: return "a string literal";
      default: return "'" + t.text + "'";
    }
  }
  void err(const Token& t, std::string msg) { d_.error(t.line, t.col, std::move(msg)); }
  [[noreturn]] void failAt(const Token& t, std::string msg) {
    if (t.kind != TK::Bad) err(t, std::move(msg));
    throw Sync{};
  }
  void expect(const char* p, const std::string& what) {
    if (accept(p)) return;
    const Token& t = peek();
    failAt(t, std::string("expected '") + p + "' " + what + ", found " + show(t));
  }

  // ------------------------------------------------------------------------- suggestions ----
  std::string suggestValue(const std::string& name) {
    const std::string key = "v:" + name;
    if (auto it = suggestCache_.find(key); it != suggestCache_.end()) return it->second;
    return suggestCache_[key] = suggestValueUncached(name);
  }
  std::string suggestValueUncached(const std::string& name) {
    int bestD = 1 << 20;
    std::string best;
    if (name.size() > 64) return "";
    if (T_.enums.count("GL_" + name)) return "GL_" + name;
    bestMatch(name, T_.enumNames, bestD, best);
    std::vector<std::string> local;
    for (const auto& [n, s] : syms_) local.push_back(n);
    for (const auto& [n, m] : pp_.macros) local.push_back(n);
    for (const auto& [n, v] : constants()) local.push_back(n);
    std::sort(local.begin(), local.end());
    bestMatch(name, local, bestD, best);
    return best;
  }
  std::string suggestFunc(const std::string& name) {
    const std::string key = "f:" + name;
    if (auto it = suggestCache_.find(key); it != suggestCache_.end()) return it->second;
    return suggestCache_[key] = suggestFuncUncached(name);
  }
  std::string suggestFuncUncached(const std::string& name) {
    int bestD = 1 << 20;
    std::string best;
    if (name.size() > 64) return "";
    bestMatch(name, T_.funcNames, bestD, best);
    std::vector<std::string> m;
    for (const auto& [n, f] : mathFns()) m.push_back(n);
    std::sort(m.begin(), m.end());
    bestMatch(name, m, bestD, best);
    return best;
  }
  static std::string dym(const std::string& s) { return s.empty() ? "" : "; did you mean " + s + "?"; }

  // ---------------------------------------------------------------------------- statements --
  bool isTypeWord(const Token& t) const {
    return t.kind == TK::Ident && (glTypedefs().count(t.text) || cTypeWords().count(t.text));
  }
  bool isFunc(const std::string& n) const { return T_.funcs.count(n) != 0; }

  void statement() {
    const Token& t = peek();
    if (accept(";")) return;
    if (t.kind == TK::Ident && isTypeWord(t)) {
      markFirst();
      declaration();
      return;
    }
    if (t.kind == TK::Ident) {
      markFirst();
      const Token& n1 = peek(1);
      if (isP(n1, "(")) {
        call();
        return;
      }
      static const char* const kAssign[] = {"=", "+=", "-=", "*=", "/=", "%=", "|=", "&=", "^=", "<<=", ">>="};
      bool assignLike = isP(n1, "[");
      for (const char* a : kAssign) assignLike = assignLike || isP(n1, a);
      if (assignLike) {
        assignment();
        return;
      }
      if (isFunc(t.text)) failAt(n1, "expected '(' after " + t.text + ", found " + show(n1));
      if (n1.kind == TK::Ident) {
        std::vector<std::string> types;
        for (const auto& [n, b] : glTypedefs()) types.push_back(n);
        std::sort(types.begin(), types.end());
        int bestD = 1 << 20;
        std::string best;
        bestMatch(t.text, types, bestD, best);
        failAt(t, "unknown type name '" + t.text + "'" + dym(best));
      }
      if (syms_.count(t.text)) failAt(n1, "expected '=' after '" + t.text + "', found " + show(n1));
      if (T_.enums.count(t.text)) failAt(t, "expected a statement, found the GL enum " + t.text);
      failAt(t, "use of undeclared identifier '" + t.text + "'" + dym(suggestValue(t.text)));
    }
    failAt(t, "expected a declaration, an assignment or a GL call, found " + show(t));
  }

  void markFirst() {
    if (!sawStatement_) sawStatement_ = true;
  }

  void endStatement(const std::string& what) {
    if (accept(";")) return;
    const Token& p = prev();
    const Token& t = peek();
    d_.error(p.endLine, p.endCol, "expected ';' after " + what + ", found " + show(t));
    if (t.kind == TK::End || t.line > p.endLine) return;  // next statement on a new line: go on
    throw Sync{};
  }

  TypeSpec typeSpec() {
    TypeSpec ts;
    const Token& first = peek();
    std::vector<std::string> words;
    std::string gl;
    int nUnsigned = 0, nSigned = 0, nInt = 0, nShort = 0, nChar = 0, nFloat = 0, nDouble = 0, nLong = 0, nVoid = 0;
    while (isTypeWord(peek())) {
      const std::string& w = next().text;
      if (w == "static") continue;
      if (w == "const") {
        ts.isConst = true;
        continue;
      }
      words.push_back(w);
      if (glTypedefs().count(w)) {
        if (!gl.empty()) failAt(prev(), "two type names in one declaration ('" + gl + "' and '" + w + "')");
        gl = w;
      }
      nUnsigned += w == "unsigned";
      nSigned += w == "signed";
      nInt += w == "int";
      nShort += w == "short";
      nChar += w == "char";
      nFloat += w == "float";
      nDouble += w == "double";
      nLong += w == "long";
      nVoid += w == "void";
    }
    std::string base;
    for (const auto& w : words) base += (base.empty() ? "" : " ") + w;
    ts.spelling = (ts.isConst ? "const " : "") + base;
    if (words.empty()) failAt(first, "expected a type name");
    if (nLong) failAt(first, "'long' is not supported in scene files (use GLint or GLdouble)");
    if (!gl.empty()) {
      if (words.size() != 1) failAt(first, "invalid type '" + base + "'");
      ts.type = glTypedefs().at(gl);
    } else if (nVoid) {
      ts.type = BaseType::Void;
      if (words.size() != 1) failAt(first, "invalid type '" + base + "'");
    } else if (nFloat + nDouble) {
      if (words.size() != 1) failAt(first, "invalid type '" + base + "'");
      ts.type = nFloat ? BaseType::Float : BaseType::Double;
    } else {
      if (nUnsigned + nSigned > 1 || nShort + nChar > 1 || nInt > 1 || (nChar && nInt))
        failAt(first, "invalid type '" + base + "'");
      if (nChar) ts.type = nUnsigned ? BaseType::UByte : nSigned ? BaseType::Byte : BaseType::Char;
      else if (nShort) ts.type = nUnsigned ? BaseType::UShort : BaseType::Short;
      else ts.type = nUnsigned ? BaseType::UInt : BaseType::Int;
    }
    return ts;
  }

  bool checkNewName(const Token& n) {
    if (n.kind != TK::Ident) return false;
    if (auto it = syms_.find(n.text); it != syms_.end()) {
      err(n, "redefinition of '" + n.text + "' (first declared at line " + std::to_string(it->second.line) + ")");
      return false;
    }
    if (T_.enums.count(n.text)) {
      err(n, "'" + n.text + "' is a GL enum name and cannot be declared");
      return false;
    }
    if (isFunc(n.text) || mathFns().count(n.text) || constants().count(n.text) || n.text == "NULL" || n.text == "nullptr") {
      err(n, "'" + n.text + "' is a predefined name and cannot be declared");
      return false;
    }
    return true;
  }

  void declaration() {
    const TypeSpec ts = typeSpec();
    if (ts.type == BaseType::Void) failAt(prev(), "variables cannot have type void");
    do {
      const Token& n = peek();
      if (n.kind != TK::Ident) failAt(n, "expected a variable name after '" + ts.spelling + "', found " + show(n));
      next();
      bool ok = checkNewName(n);
      bool isArray = false;
      int64_t size = -1;
      if (accept("[")) {
        isArray = true;
        if (!isP(peek(), "]")) {
          const Token& st = peek();
          Val v = expr();
          if (!v.bad) {
            if (!isIntK(v.k)) {
              err(st, "array size must be an integer, got " + std::string(nameK(v.k)));
              ok = false;
            } else if (isSignedK(v.k) && static_cast<int64_t>(v.u) <= 0) {
              err(st, "array size must be positive, got " + std::to_string(static_cast<int64_t>(v.u)));
              ok = false;
            } else if (v.u == 0 || v.u > kMaxArray) {
              err(st, "array size " + std::to_string(v.u) + " is out of range (1 to " + std::to_string(kMaxArray) + ")");
              ok = false;
            } else {
              size = static_cast<int64_t>(v.u);
            }
          } else {
            ok = false;
          }
        }
        expect("]", "after the array size");
        if (isP(peek(), "[")) failAt(peek(), "multi-dimensional arrays are not supported (use a flat array)");
      }
      std::vector<std::pair<Val, Token>> init;
      bool hasInit = false;
      if (accept("=")) {
        hasInit = true;
        if (isArray) {
          if (!isP(peek(), "{")) failAt(peek(), "expected '{' to start the initialiser of array '" + n.text + "', found " + show(peek()));
          init = initList();
        } else {
          if (isP(peek(), "{")) failAt(peek(), "'" + n.text + "' is a scalar; expected an expression, not '{'");
          const Token& st = peek();
          init.push_back({expr(), st});
        }
      }
      if (isArray && size < 0 && !hasInit && ok) {
        err(n, "array '" + n.text + "' needs a size or an initialiser");
        ok = false;
      }
      if (isArray && ok) {
        if (size < 0) {
          size = static_cast<int64_t>(init.size());
          if (size == 0) {
            err(n, "array '" + n.text + "' has zero size");
            ok = false;
          }
        } else if (static_cast<int64_t>(init.size()) > size) {
          err(init[size].second, "too many initialisers for '" + n.text + "' (declared with " + std::to_string(size) +
                                     " elements, got " + std::to_string(init.size()) + ")");
          ok = false;
        }
      }
      if (ok && isArray && totalArray_ + static_cast<size_t>(size) > kMaxTotalArray) {
        err(n, "the scene's arrays are too large (more than " + std::to_string(kMaxTotalArray) + " elements in all)");
        ok = false;
      }
      // Convert the values (reports every bad one).
      std::vector<double> vals;
      for (auto& [v, tok] : init) {
        Arg a;
        if (convert(v, ts.type, tok, "'" + n.text + "'", a)) vals.push_back(storedD(a));
        else ok = false;
      }
      if (!ok) continue;
      Sym s;
      s.isArray = isArray;
      s.type = ts.type;
      s.isConst = ts.isConst;
      s.line = n.line;
      Statement st;
      st.line = n.line;
      if (isArray) {
        vals.resize(static_cast<size_t>(size), 0.0);
        totalArray_ += static_cast<size_t>(size);
        ArrayDef ad{n.text, ts.spelling, ts.type, ts.isConst, vals};
        s.array = static_cast<int>(sc_.arrays.size());
        s.cur = vals;
        sc_.arrays.push_back(std::move(ad));
        st.kind = Statement::DeclArray;
        st.array = s.array;
      } else {
        Arg a;
        a.type = ts.type;
        if (!vals.empty()) setStored(a, vals[0]);
        s.i = a.i;
        s.d = a.d;
        st.kind = Statement::DeclScalar;
        st.name = n.text;
        st.typeSpelling = ts.spelling;
        st.type = ts.type;
        st.isConst = ts.isConst;
        st.args.push_back(a);
      }
      syms_.emplace(n.text, std::move(s));
      sc_.statements.push_back(std::move(st));
    } while (accept(","));
    endStatement("the declaration");
  }

  std::vector<std::pair<Val, Token>> initList() {
    std::vector<std::pair<Val, Token>> out;
    expect("{", "");
    while (!isP(peek(), "}")) {
      if (isP(peek(), "{")) failAt(peek(), "nested initialiser lists are not supported (multi-dimensional arrays; use a flat array)");
      const Token& st = peek();
      if (out.size() >= kMaxArray) failAt(st, "initialiser list is too long");
      out.push_back({expr(), st});
      if (!accept(",")) {
        if (!isP(peek(), "}")) failAt(peek(), "expected ',' or '}' in the initialiser list, found " + show(peek()));
      }
    }
    next();  // '}'
    return out;
  }

  void assignment() {
    const Token& n = next();
    auto it = syms_.find(n.text);
    Sym* s = nullptr;
    if (it == syms_.end()) {
      if (T_.enums.count(n.text)) err(n, "cannot assign to the GL enum " + n.text);
      else err(n, "use of undeclared identifier '" + n.text + "'" + dym(suggestValue(n.text)));
    } else {
      s = &it->second;
    }
    int64_t index = -1;
    if (accept("[")) {
      const Token& it2 = peek();
      Val v = expr();
      expect("]", "after the array index");
      if (s && !s->isArray) {
        err(it2, "'" + n.text + "' is not an array");
        s = nullptr;
      } else if (s) {
        index = checkIndex(v, *s, n.text, it2);
        if (index < 0) s = nullptr;
      }
    } else if (s && s->isArray) {
      err(n, "cannot assign to array '" + n.text + "'; assign its elements (" + n.text + "[0] = ...)");
      s = nullptr;
    }
    const Token& op = peek();
    static const char* const kOps[] = {"=", "+=", "-=", "*=", "/=", "%=", "|=", "&=", "^=", "<<=", ">>="};
    bool isOp = false;
    for (const char* o : kOps) isOp = isOp || isP(op, o);
    if (!isOp) failAt(op, "expected '=' after '" + n.text + (index >= 0 ? "[...]" : "") + "', found " + show(op));
    next();
    const Token& rt = peek();
    Val r = expr();
    if (s && s->isConst) {
      err(n, "cannot assign to '" + n.text + "', which is const");
      s = nullptr;
    }
    if (s && !r.bad) {
      if (op.text != "=") {
        Val curV = s->isArray ? valOfStored(s->type, static_cast<int64_t>(s->cur[index]), s->cur[index])
                              : valOfStored(s->type, s->i, s->d);
        r = binop(op.text.substr(0, op.text.size() - 1), curV, r, op);
      }
      Arg a;
      if (!r.bad && convert(r, s->type, rt, "'" + n.text + "'", a)) {
        Statement st;
        st.kind = Statement::Assign;
        st.line = n.line;
        if (s->isArray) {
          st.array = s->array;
          st.index = static_cast<int>(index);
          s->cur[index] = storedD(a);
          a.d = storedD(a);  // replay stores element values as doubles
          a.i = isFloatType(a.type) ? 0 : a.i;
        } else {
          st.name = n.text;
          s->i = a.i;
          s->d = a.d;
        }
        st.args.push_back(a);
        sc_.statements.push_back(std::move(st));
      }
    }
    endStatement("the assignment");
  }

  int64_t checkIndex(const Val& v, const Sym& s, const std::string& name, const Token& at) {
    if (v.bad) return -1;
    if (!isIntK(v.k)) {
      err(at, "array index must be an integer, got " + std::string(nameK(v.k)));
      return -1;
    }
    const int64_t n = static_cast<int64_t>(s.cur.size());
    const bool neg = isSignedK(v.k) && static_cast<int64_t>(v.u) < 0;
    if (neg || v.u >= static_cast<uint64_t>(n)) {
      err(at, "array index " + (neg ? std::to_string(static_cast<int64_t>(v.u)) : std::to_string(v.u)) +
                  " is out of range for '" + name + "' (" + std::to_string(n) + " elements)");
      return -1;
    }
    return static_cast<int64_t>(v.u);
  }

  // ---------------------------------------------------------------------------------- calls --
  struct ArgR {
    Arg a;
    bool ok = true;
    std::string desc;  // for count errors: "'p'", "the array literal"
    Token tok;
  };

  void call() {
    const Token nameTok = next();
    next();  // '('
    const std::string& name = nameTok.text;
    auto fit = T_.funcs.find(name);
    const FuncInfo* f = fit == T_.funcs.end() ? nullptr : fit->second;
    if (!f) {
      for (const char* w : kWireNames)
        if (name == w) failAt(nameTok, name + " is not supported yet (only glutSolidTeapot, glutSolidSphere, glutSolidTorus, glutSolidCube and glutSolidCone)");
      if (mathFns().count(name)) failAt(nameTok, "the result of " + name + " is unused; expected a GL call");
      if (syms_.count(name)) failAt(nameTok, "'" + name + "' is a variable, not a function");
      failAt(nameTok, "unknown function '" + name + "'" + dym(suggestFunc(name)));
    }
    std::vector<ArgR> args;
    bool ok = true;
    if (!isP(peek(), ")")) {
      for (;;) {
        const size_t k = args.size();
        const ParamDesc* p = k < f->params.size() ? &f->params[k] : nullptr;
        ArgR r = argument(*f, p, static_cast<int>(k));
        ok = ok && r.ok;
        args.push_back(std::move(r));
        if (accept(",")) continue;
        if (isP(peek(), ")")) break;
        failAt(peek(), "expected ',' or ')' in the arguments of " + name + ", found " + show(peek()));
      }
    }
    next();  // ')'
    if (args.size() != f->params.size()) {
      const size_t n = f->params.size();
      err(nameTok, name + " expects " + (n == 0 ? std::string("no arguments") : std::to_string(n) + (n == 1 ? " argument " : " arguments ") + f->sig) +
                       ", got " + std::to_string(args.size()));
      ok = false;
    }
    for (size_t k = 0; k < f->params.size() && ok; ++k)
      if (f->params[k].kind == ParamDesc::PointerToPointer) {
        err(nameTok, name + " is not supported in scene files (argument " + std::to_string(k + 1) + " (" + f->params[k].text + ") is a pointer to pointers)");
        ok = false;
      }
    std::vector<Arg> vals;
    for (auto& r : args) vals.push_back(r.a);
    if (ok && !f->glu) ok = checkSizes(*f, args, vals);
    if (ok && f->glu) ok = checkGlu(*f, nameTok, vals);
    if (ok) {
      Statement st;
      st.kind = f->glu ? Statement::Glu : Statement::Call;
      st.line = nameTok.line;
      st.entry = f->id;
      st.args = std::move(vals);
      trackPixelStore(*f, st.args);
      sc_.statements.push_back(std::move(st));
    }
    endStatement("the call to " + name);
  }

  std::string argWhere(const FuncInfo& f, const ParamDesc* p, int k) const {
    return "argument " + std::to_string(k + 1) + " of " + f.name + (p ? " (" + p->text + ")" : "");
  }

  ArgR argument(const FuncInfo& f, const ParamDesc* p, int k) {
    ArgR r;
    r.tok = peek();
    if (p && p->kind != ParamDesc::Scalar) return pointerArg(f, *p, k);
    const Token& t = peek();
    if (!p) {  // excess argument: parse it for errors only
      if (isP(t, "{")) initList();
      else if (isP(t, "&")) { next(); expr(); }
      else if (t.kind == TK::Ident && isArrayName(t.text) && (isP(peek(1), ",") || isP(peek(1), ")"))) next();
      else expr();
      r.ok = false;
      return r;
    }
    if (isP(t, "{")) {
      err(t, argWhere(f, p, k) + " expects a number, got an array literal");
      initList();
      r.ok = false;
      return r;
    }
    if (t.kind == TK::Ident && isArrayName(t.text) && (isP(peek(1), ",") || isP(peek(1), ")"))) {
      std::string hint;
      if (!f.glu && T_.funcs.count(f.name + "v")) hint = "; did you mean " + f.name + "v?";
      err(t, argWhere(f, p, k) + " expects a number, got array '" + t.text + "'" + hint);
      next();
      r.ok = false;
      return r;
    }
    const size_t start = pos_;
    Val v = expr();
    if (v.bad) {
      r.ok = false;
      return r;
    }
    r.ok = convert(v, p->type, t, argWhere(f, p, k), r.a);
    if (pos_ == start + 1 && t.kind == TK::Ident && T_.enums.count(t.text)) r.a.spelling = t.text;
    return r;
  }

  bool isArrayName(const std::string& n) const {
    auto it = syms_.find(n);
    return it != syms_.end() && it->second.isArray;
  }

  // Pointer argument: array name, &x, &a[i], {...}, (T[]){...}, (T*)operand, NULL/0.
  ArgR pointerArg(const FuncInfo& f, const ParamDesc& p, int k) {
    ArgR r;
    r.tok = peek();
    r.a.kind = Arg::Array;
    r.a.type = p.type;
    const std::string where = argWhere(f, &p, k);
    bool relaxed = false;
    // pointer casts: (const GLubyte *) x
    while (isP(peek(), "(") && isTypeWord(peek(1))) {
      const size_t save = pos_;
      next();
      TypeSpec ts = typeSpec();
      if (accept("*")) {
        if (accept("*")) failAt(prev(), "pointer-to-pointer casts are not supported");
        expect(")", "after the pointer cast");
        relaxed = true;
        continue;
      }
      if (isP(peek(), "[")) {
        // compound literal (T[]){...} / (T[N]){...}
        next();
        int64_t n = -1;
        if (!isP(peek(), "]")) {
          const Token& st = peek();
          Val v = expr();
          if (v.bad) throw Sync{};
          if (!isIntK(v.k) || (isSignedK(v.k) && static_cast<int64_t>(v.u) <= 0) || v.u == 0 || v.u > kMaxArray)
            failAt(st, "array size must be a positive integer (at most " + std::to_string(kMaxArray) + ")");
          n = static_cast<int64_t>(v.u);
        }
        expect("]", "in the compound literal");
        expect(")", "after the compound literal's type");
        if (!isP(peek(), "{")) failAt(peek(), "expected '{' after '(" + ts.spelling + "[])', found " + show(peek()));
        if (ts.type == BaseType::Void) failAt(r.tok, "an array literal cannot have type void");
        if (!relaxed && p.type != BaseType::Void && ts.type != p.type) {
          err(r.tok, where + " expects an array of " + typeName(p.type) + ", got an array literal of " + ts.spelling);
          initList();
          r.ok = false;
          return r;
        }
        return literalArg(ts.type, n, where, r);
      }
      pos_ = save;  // a scalar cast: parsed below as an expression
      break;
    }
    const Token& t = peek();
    if (isP(t, "{")) {
      if (p.type == BaseType::Void) {
        err(t, where + " has no element type; write the literal as (GLubyte[]){...} or (GLfloat[]){...}");
        initList();
        r.ok = false;
        return r;
      }
      return literalArg(p.type, -1, where, r);
    }
    if (t.kind == TK::Ident && (t.text == "NULL" || t.text == "nullptr") && (isP(peek(1), ",") || isP(peek(1), ")"))) {
      next();
      r.a.kind = Arg::Null;
      r.a.type = p.type;
      return r;
    }
    if (t.kind == TK::Number && t.text == "0" && (isP(peek(1), ",") || isP(peek(1), ")"))) {
      next();
      r.a.kind = Arg::Null;
      return r;
    }
    if (isP(t, "&")) {
      next();
      const Token& n = peek();
      if (n.kind != TK::Ident) failAt(n, "expected a variable name after '&', found " + show(n));
      next();
      auto it = syms_.find(n.text);
      if (it == syms_.end()) {
        err(n, "use of undeclared identifier '" + n.text + "'" + dym(suggestValue(n.text)));
        if (accept("[")) { expr(); expect("]", "after the array index"); }
        r.ok = false;
        return r;
      }
      Sym& s = it->second;
      if (s.isArray) {
        int64_t idx = 0;
        if (accept("[")) {
          const Token& it2 = peek();
          Val v = expr();
          expect("]", "after the array index");
          // &a[size] (one past the end) is valid C; it provides no elements.
          Sym probe = s;
          probe.cur.push_back(0);
          idx = checkIndex(v, probe, n.text, it2);
          if (idx < 0) {
            r.ok = false;
            return r;
          }
        }
        r.a.array = s.array;
        r.a.offset = static_cast<int>(idx);
        r.desc = idx ? "'&" + n.text + "[" + std::to_string(idx) + "]'" : "'" + n.text + "'";
        return checkArrayType(s.type, s.isConst, p, relaxed, where, n.text, r);
      }
      if (isP(peek(), "[")) failAt(peek(), "'" + n.text + "' is not an array");
      // &scalar: a one-element snapshot of the scalar's current value.
      r.desc = "'&" + n.text + "'";
      if (!checkArrayType(s.type, s.isConst, p, relaxed, where, n.text, r).ok) return r;
      r.a.array = newInline(s.type, {storedD(s.type, s.i, s.d)});
      return r;
    }
    if (t.kind == TK::Ident && isArrayName(t.text) && !isP(peek(1), "[")) {
      next();
      Sym& s = syms_.at(t.text);
      if (!isP(peek(), ",") && !isP(peek(), ")")) failAt(peek(), "pointer arithmetic is not supported; write &" + t.text + "[i]");
      r.a.array = s.array;
      r.desc = "'" + t.text + "'";
      return checkArrayType(s.type, s.isConst, p, relaxed, where, t.text, r);
    }
    // Something else: parse it as an expression for its errors, then complain.
    const bool scalarName = t.kind == TK::Ident && syms_.count(t.text) && !isArrayName(t.text);
    Val v = expr();
    r.ok = false;
    if (v.bad) return r;
    std::string msg = where + " expects an array of " + typeName(p.type == BaseType::Void ? BaseType::UByte : p.type);
    if (p.type == BaseType::Void) msg = where + " expects an array";
    if (scalarName && (isP(peek(), ",") || isP(peek(), ")")) && prev().off == t.off)
      msg += ", got scalar '" + t.text + "' (write &" + t.text + " to pass its address)";
    else
      msg += ", got a number";
    err(t, msg);
    return r;
  }

  ArgR& checkArrayType(BaseType elem, bool isConst, const ParamDesc& p, bool relaxed, const std::string& where,
                       const std::string& name, ArgR& r) {
    if (!relaxed && p.type != BaseType::Void && elem != p.type) {
      const auto it = syms_.find(name);
      const std::string spell = it != syms_.end() && it->second.array >= 0 ? sc_.arrays[it->second.array].typeSpelling
                                                                         : std::string(typeName(elem));
      err(r.tok, where + " expects an array of " + typeName(p.type) + ", got '" + name + "', " +
                     (it != syms_.end() && it->second.isArray ? "an array of " + spell : "a " + spell));
      r.ok = false;
    } else if (isConst && !p.constPointee) {
      err(r.tok, where + " writes to '" + name + "', which is const");
      r.ok = false;
    }
    return r;
  }

  ArgR literalArg(BaseType elem, int64_t n, const std::string& where, ArgR& r) {
    auto init = initList();
    std::vector<double> vals;
    bool ok = true;
    for (auto& [v, tok] : init) {
      Arg a;
      if (convert(v, elem, tok, where, a)) vals.push_back(storedD(a));
      else ok = false;
    }
    if (n >= 0 && static_cast<int64_t>(vals.size()) > n) {
      err(init[n].second, "too many initialisers for the array literal (declared with " + std::to_string(n) +
                              " elements, got " + std::to_string(vals.size()) + ")");
      ok = false;
    }
    if (n >= 0) vals.resize(static_cast<size_t>(n), 0.0);
    if (totalArray_ + vals.size() > kMaxTotalArray) {
      err(r.tok, "the scene's arrays are too large");
      ok = false;
    }
    r.ok = ok;
    if (!ok) return r;
    r.a.array = newInline(elem, std::move(vals));
    r.desc = "the array literal";
    return r;
  }

  int newInline(BaseType elem, std::vector<double> vals) {
    totalArray_ += vals.size();
    ArrayDef ad;
    ad.elem = elem;
    ad.values = std::move(vals);
    sc_.arrays.push_back(std::move(ad));
    return static_cast<int>(sc_.arrays.size()) - 1;
  }

  // ------------------------------------------------------------------- sizes read/written --
  int64_t I(const std::vector<Arg>& a, size_t k) const { return k < a.size() && a[k].kind == Arg::Scalar ? a[k].i : 0; }

  int64_t pixelBytes(int64_t w, int64_t h, int64_t format, int64_t type, bool pack) const {
    if (w <= 0 || h <= 0) return 0;
    if ((pack ? packSpecial_ : unpackSpecial_)) return -1;
    w = std::min<int64_t>(w, 1 << 24);
    h = std::min<int64_t>(h, 1 << 24);
    const auto& E = T_;
    int comps = -1;
    const std::pair<const char*, int> fm[] = {{"GL_RGBA", 4}, {"GL_BGRA", 4}, {"GL_RGB", 3}, {"GL_BGR", 3},
                                              {"GL_LUMINANCE_ALPHA", 2}, {"GL_RED", 1}, {"GL_GREEN", 1},
                                              {"GL_BLUE", 1}, {"GL_ALPHA", 1}, {"GL_LUMINANCE", 1},
                                              {"GL_COLOR_INDEX", 1}, {"GL_STENCIL_INDEX", 1},
                                              {"GL_DEPTH_COMPONENT", 1}};
    for (const auto& [n, c] : fm)
      if (E.enums.count(n) && static_cast<int64_t>(E.e(n)) == format) comps = c;
    if (comps < 0) return -1;
    int64_t bpp = -1;
    int elemSize = 0;
    const std::pair<const char*, int> ty[] = {{"GL_UNSIGNED_BYTE", 1}, {"GL_BYTE", 1}, {"GL_UNSIGNED_SHORT", 2},
                                              {"GL_SHORT", 2}, {"GL_UNSIGNED_INT", 4}, {"GL_INT", 4}, {"GL_FLOAT", 4}};
    for (const auto& [n, s] : ty)
      if (E.enums.count(n) && static_cast<int64_t>(E.e(n)) == type) {
        bpp = comps * s;
        elemSize = s;
      }
    const std::pair<const char*, int> packed[] = {
        {"GL_UNSIGNED_BYTE_3_3_2", 1}, {"GL_UNSIGNED_BYTE_2_3_3_REV", 1}, {"GL_UNSIGNED_SHORT_5_6_5", 2},
        {"GL_UNSIGNED_SHORT_5_6_5_REV", 2}, {"GL_UNSIGNED_SHORT_4_4_4_4", 2}, {"GL_UNSIGNED_SHORT_4_4_4_4_REV", 2},
        {"GL_UNSIGNED_SHORT_5_5_5_1", 2}, {"GL_UNSIGNED_SHORT_1_5_5_5_REV", 2}, {"GL_UNSIGNED_INT_8_8_8_8", 4},
        {"GL_UNSIGNED_INT_8_8_8_8_REV", 4}, {"GL_UNSIGNED_INT_10_10_10_2", 4}, {"GL_UNSIGNED_INT_2_10_10_10_REV", 4}};
    for (const auto& [n, s] : packed)
      if (E.enums.count(n) && static_cast<int64_t>(E.e(n)) == type) {
        bpp = s;
        elemSize = s;
      }
    if (bpp < 0) return -1;
    const int64_t row = w * bpp;
    const int64_t align = pack ? packAlign_ : unpackAlign_;
    const int64_t stride = elemSize >= align ? row : (row + align - 1) / align * align;
    return (h - 1) * stride + row;
  }

  int64_t listBytes(int64_t n, int64_t type) const {
    if (n <= 0) return 0;
    const std::pair<const char*, int> ty[] = {{"GL_UNSIGNED_BYTE", 1}, {"GL_BYTE", 1}, {"GL_UNSIGNED_SHORT", 2},
                                              {"GL_SHORT", 2}, {"GL_2_BYTES", 2}, {"GL_3_BYTES", 3},
                                              {"GL_4_BYTES", 4}, {"GL_UNSIGNED_INT", 4}, {"GL_INT", 4}, {"GL_FLOAT", 4}};
    for (const auto& [nm, s] : ty)
      if (T_.enums.count(nm) && static_cast<int64_t>(T_.e(nm)) == type) return std::min<int64_t>(n, 1 << 30) * s;
    return -1;
  }

  // Elements (bytes for void pointers) the call reads/writes through parameter k; -1 = unknown.
  int64_t need(const std::string& fn, size_t k, const std::vector<Arg>& a) const {
    const std::string n = fn.substr(2);
    auto is = [&](std::initializer_list<const char*> names) {
      for (const char* x : names) if (n == x) return true;
      return false;
    };
    auto E = [&](const char* e) { return static_cast<int64_t>(T_.e(e)); };
    // glVertex3fv, glColor4ubv, glNormal3bv, glRectfv, glMultiTexCoord2fv, glEdgeFlagv, ...
    static const char* const kVec[] = {"Vertex", "Color", "Normal", "TexCoord", "RasterPos", "Index", "EdgeFlag",
                                       "EvalCoord", "MultiTexCoord", "SecondaryColor", "FogCoord", "WindowPos", "Rect"};
    if (!n.empty() && n.back() == 'v') {
      for (const char* pre : kVec) {
        const size_t pl = std::strlen(pre);
        if (n.compare(0, pl, pre) != 0) continue;
        std::string rest = n.substr(pl, n.size() - pl - 1);
        int digit = 1;
        if (!rest.empty() && std::isdigit(static_cast<unsigned char>(rest[0]))) {
          digit = rest[0] - '0';
          rest.erase(0, 1);
        }
        if (rest.find_first_not_of("bsifdu") != std::string::npos) continue;
        return std::strcmp(pre, "Rect") == 0 ? 2 : digit;
      }
    }
    if (is({"LoadMatrixf", "LoadMatrixd", "MultMatrixf", "MultMatrixd", "LoadTransposeMatrixf", "LoadTransposeMatrixd",
            "MultTransposeMatrixf", "MultTransposeMatrixd"}))
      return 16;
    if (is({"Lightfv", "Lightiv", "GetLightfv", "GetLightiv"})) {
      const int64_t p = I(a, 1);
      if (p == E("GL_AMBIENT") || p == E("GL_DIFFUSE") || p == E("GL_SPECULAR") || p == E("GL_POSITION")) return 4;
      return p == E("GL_SPOT_DIRECTION") ? 3 : 1;
    }
    if (is({"Materialfv", "Materialiv", "GetMaterialfv", "GetMaterialiv"})) {
      const int64_t p = I(a, 1);
      if (p == E("GL_AMBIENT") || p == E("GL_DIFFUSE") || p == E("GL_SPECULAR") || p == E("GL_EMISSION") ||
          p == E("GL_AMBIENT_AND_DIFFUSE"))
        return 4;
      return p == E("GL_COLOR_INDEXES") ? 3 : 1;
    }
    if (is({"LightModelfv", "LightModeliv"})) return I(a, 0) == E("GL_LIGHT_MODEL_AMBIENT") ? 4 : 1;
    if (is({"Fogfv", "Fogiv"})) return I(a, 0) == E("GL_FOG_COLOR") ? 4 : 1;
    if (is({"TexEnvfv", "TexEnviv", "GetTexEnvfv", "GetTexEnviv"})) return I(a, 1) == E("GL_TEXTURE_ENV_COLOR") ? 4 : 1;
    if (is({"TexParameterfv", "TexParameteriv", "GetTexParameterfv", "GetTexParameteriv"}))
      return I(a, 1) == E("GL_TEXTURE_BORDER_COLOR") ? 4 : 1;
    if (is({"TexGendv", "TexGenfv", "TexGeniv", "GetTexGendv", "GetTexGenfv", "GetTexGeniv"}))
      return (I(a, 1) == E("GL_OBJECT_PLANE") || I(a, 1) == E("GL_EYE_PLANE")) ? 4 : 1;
    if (is({"ClipPlane", "GetClipPlane"})) return 4;
    if (is({"PolygonStipple", "GetPolygonStipple"})) return 128;
    if (is({"GetBooleanv", "GetIntegerv", "GetFloatv", "GetDoublev"})) return 16;
    if (is({"GetTexLevelParameterfv", "GetTexLevelParameteriv", "GetQueryiv", "GetQueryObjectiv", "GetQueryObjectuiv",
            "GetBufferParameteriv"}))
      return 1;
    if (is({"GetColorTableParameterfv", "GetColorTableParameteriv", "GetHistogramParameterfv", "GetHistogramParameteriv",
            "GetMinmaxParameterfv", "GetMinmaxParameteriv", "GetConvolutionParameterfv", "GetConvolutionParameteriv"}))
      return 4;
    if (is({"PixelMapfv", "PixelMapuiv", "PixelMapusv"})) return std::max<int64_t>(0, I(a, 1));
    if (is({"GenTextures", "DeleteTextures", "GenBuffers", "DeleteBuffers", "GenQueries", "DeleteQueries",
            "PrioritizeTextures", "AreTexturesResident", "SelectBuffer"}))
      return std::max<int64_t>(0, I(a, 0));
    if (is({"FeedbackBuffer"})) return std::max<int64_t>(0, I(a, 0));
    if (is({"MultiDrawArrays"})) return std::max<int64_t>(0, I(a, 3));
    if (is({"CallLists"})) return listBytes(I(a, 0), I(a, 1));
    if (is({"DrawPixels"})) return pixelBytes(I(a, 0), I(a, 1), I(a, 2), I(a, 3), false);
    if (is({"ReadPixels"})) return pixelBytes(I(a, 2), I(a, 3), I(a, 4), I(a, 5), true);
    if (is({"TexImage1D"})) return pixelBytes(I(a, 3), 1, I(a, 5), I(a, 6), false);
    if (is({"TexImage2D"})) return pixelBytes(I(a, 3), I(a, 4), I(a, 6), I(a, 7), false);
    if (is({"TexSubImage1D"})) return pixelBytes(I(a, 3), 1, I(a, 4), I(a, 5), false);
    if (is({"TexSubImage2D"})) return pixelBytes(I(a, 4), I(a, 5), I(a, 6), I(a, 7), false);
    if (is({"TexImage3D"})) return pixelBytes(I(a, 3), std::min<int64_t>(I(a, 4), 1 << 12) * std::min<int64_t>(I(a, 5), 1 << 12), I(a, 7), I(a, 8), false);
    if (is({"TexSubImage3D"})) return pixelBytes(I(a, 5), std::min<int64_t>(I(a, 6), 1 << 12) * std::min<int64_t>(I(a, 7), 1 << 12), I(a, 8), I(a, 9), false);
    if (is({"Bitmap"})) {
      const int64_t w = I(a, 0), h = I(a, 1);
      if (w <= 0 || h <= 0) return 0;
      if (unpackSpecial_) return -1;
      const int64_t row = (std::min<int64_t>(w, 1 << 24) + 7) / 8;
      const int64_t stride = (row + unpackAlign_ - 1) / unpackAlign_ * unpackAlign_;
      return (std::min<int64_t>(h, 1 << 24) - 1) * stride + row;
    }
    if (is({"BufferData"})) return std::max<int64_t>(0, I(a, 1));
    if (is({"BufferSubData", "GetBufferSubData"})) return std::max<int64_t>(0, I(a, 2));
    if (n.rfind("CompressedTex", 0) == 0 && k > 0) return std::max<int64_t>(0, I(a, k - 1));
    return -1;
  }

  bool checkSizes(const FuncInfo& f, const std::vector<ArgR>& args, const std::vector<Arg>& vals) {
    bool ok = true;
    for (size_t k = 0; k < f.params.size(); ++k) {
      const ParamDesc& p = f.params[k];
      if (p.kind != ParamDesc::Pointer) continue;
      const Arg& a = vals[k];
      const int64_t needed = need(f.name, k, vals);
      const bool isVoid = p.type == BaseType::Void;
      const std::string where = argWhere(f, &p, static_cast<int>(k));
      if (needed < 0 && !p.constPointee) {
        err(args[k].tok, f.name + " writes an amount of data scene files cannot check through " + where.substr(0, where.find(" of ")) +
                             " (" + p.text + "); it is not supported");
        ok = false;
        continue;
      }
      if (a.kind == Arg::Null) {
        const bool nullOk = needed <= 0 || f.name.find("TexImage") != std::string::npos ||
                            f.name == "glBufferData" || f.name.rfind("glCompressedTexImage", 0) == 0;
        if (!nullOk) {
          err(args[k].tok, where + " must be an array, not NULL");
          ok = false;
        }
        continue;
      }
      if (needed <= 0 || a.kind != Arg::Array) continue;
      const ArrayDef& ad = sc_.arrays[a.array];
      const int64_t availElems = static_cast<int64_t>(ad.values.size()) - a.offset;
      if (isVoid) {
        const int64_t bytes = availElems * typeSize(ad.elem);
        if (bytes < needed) {
          err(args[k].tok, f.name + (p.constPointee ? " reads " : " writes ") + std::to_string(needed) + " bytes through argument " +
                               std::to_string(k + 1) + " (" + p.text + "), but " + args[k].desc + " has only " + std::to_string(bytes));
          ok = false;
        }
      } else {
        // A cast may make the element size differ from the pointee's.
        const int64_t availP = availElems * typeSize(ad.elem) / typeSize(p.type);
        if (availP < needed) {
          err(args[k].tok, f.name + (p.constPointee ? " reads " : " writes ") + std::to_string(needed) + " " + typeName(p.type) +
                               (needed == 1 ? " value" : " values") + " through argument " + std::to_string(k + 1) + " (" + p.text +
                               "), but " + args[k].desc + " has only " + std::to_string(availP));
          ok = false;
        }
      }
    }
    return ok;
  }

  bool checkGlu(const FuncInfo& f, const Token& at, const std::vector<Arg>& vals) {
    bool ok = true;
    for (size_t k = 0; k < f.params.size(); ++k)
      if (f.params[k].type == BaseType::Int && vals[k].i > kMaxShapeCount) {
        err(at, f.name + ": " + f.params[k].text.substr(6) + " = " + std::to_string(vals[k].i) + " is too large (at most " +
                    std::to_string(kMaxShapeCount) + ")");
        ok = false;
      }
    return ok;
  }

  void trackPixelStore(const FuncInfo& f, const std::vector<Arg>& a) {
    if (f.name != "glPixelStorei" && f.name != "glPixelStoref") return;
    const int64_t pname = I(a, 0);
    const int64_t v = a[1].type == BaseType::Float ? static_cast<int64_t>(std::clamp(a[1].d, -1e9, 1e9)) : a[1].i;
    auto E = [&](const char* e) { return static_cast<int64_t>(T_.e(e)); };
    if (pname == E("GL_UNPACK_ALIGNMENT") && (v == 1 || v == 2 || v == 4 || v == 8)) unpackAlign_ = static_cast<int>(v);
    if (pname == E("GL_PACK_ALIGNMENT") && (v == 1 || v == 2 || v == 4 || v == 8)) packAlign_ = static_cast<int>(v);
    if (pname == E("GL_UNPACK_ROW_LENGTH") || pname == E("GL_UNPACK_SKIP_ROWS") || pname == E("GL_UNPACK_SKIP_PIXELS") ||
        pname == E("GL_UNPACK_SWAP_BYTES") || pname == E("GL_UNPACK_LSB_FIRST"))
      unpackSpecial_ = unpackSpecial_ || v != 0;
    if (pname == E("GL_PACK_ROW_LENGTH") || pname == E("GL_PACK_SKIP_ROWS") || pname == E("GL_PACK_SKIP_PIXELS"))
      packSpecial_ = packSpecial_ || v != 0;
  }

  // ----------------------------------------------------------------------------- conversion --
  static double storedD(const Arg& a) { return isFloatType(a.type) ? a.d : static_cast<double>(a.i); }
  static double storedD(BaseType t, int64_t i, double d) { return isFloatType(t) ? d : static_cast<double>(i); }
  static void setStored(Arg& a, double v) {
    if (isFloatType(a.type)) a.d = v;
    else a.i = static_cast<int64_t>(v);
  }

  // C's implicit conversion of v to type t (out-of-range float->int conversions are errors: UB in C).
  bool convert(const Val& v, BaseType t, const Token& at, const std::string& what, Arg& out) {
    if (v.bad) return false;
    out = Arg{};
    out.kind = Arg::Scalar;
    out.type = t;
    if (t == BaseType::Void) {
      err(at, what + ": cannot convert to void");
      return false;
    }
    if (t == BaseType::Float) {
      if (isIntK(v.k)) {
        out.d = asFloatFromInt(v);
      } else {
        if (std::fabs(v.d) > std::numeric_limits<float>::max()) {
          err(at, "value " + fmtG(v.d) + " is out of range for GLfloat (" + what + ")");
          return false;
        }
        out.d = static_cast<float>(v.d);
      }
      return true;
    }
    if (t == BaseType::Double) {
      out.d = asDouble(v);
      return true;
    }
    const IntRange r = rangeOf(t);
    if (isIntK(v.k)) {
      uint64_t bits = v.u;
      if (r.bits < 64) {
        bits &= (uint64_t{1} << r.bits) - 1;
        if (r.sign && (bits >> (r.bits - 1)) & 1) bits |= ~((uint64_t{1} << r.bits) - 1);
      }
      out.i = static_cast<int64_t>(bits);
      return true;
    }
    const double tr = std::trunc(v.d);
    const double lo = r.sign ? -std::ldexp(1.0, r.bits - 1) : 0.0;
    const double hi = r.sign ? std::ldexp(1.0, r.bits - 1) : std::ldexp(1.0, r.bits);  // exclusive
    if (!(tr >= lo && tr < hi)) {
      err(at, "value " + fmtG(v.d) + " is out of range for " + typeName(t) + " (" + what + ")");
      return false;
    }
    out.i = static_cast<int64_t>(tr);
    return true;
  }

  // ----------------------------------------------------------------------------- expressions --
  struct DepthGuard {
    Parser& p;
    explicit DepthGuard(Parser& q) : p(q) {
      if (++p.depth_ > kMaxDepth) {
        --p.depth_;
        p.failAt(p.peek(), "expression nested too deeply (more than " + std::to_string(kMaxDepth) + " levels)");
      }
    }
    ~DepthGuard() { --p.depth_; }
  };
  static constexpr int kMaxDepth = 256;

  Val expr() { return bitOr(); }

  Val bitOr() {
    Val l = bitXor();
    while (isP(peek(), "|")) {
      const Token op = next();
      l = binop("|", l, bitXor(), op);
    }
    return l;
  }
  Val bitXor() {
    Val l = bitAnd();
    while (isP(peek(), "^")) {
      const Token op = next();
      l = binop("^", l, bitAnd(), op);
    }
    return l;
  }
  Val bitAnd() {
    Val l = shift();
    while (isP(peek(), "&")) {
      const Token op = next();
      l = binop("&", l, shift(), op);
    }
    return l;
  }
  Val shift() {
    Val l = additive();
    while (isP(peek(), "<<") || isP(peek(), ">>")) {
      const Token op = next();
      l = binop(op.text, l, additive(), op);
    }
    return l;
  }
  Val additive() {
    Val l = multiplicative();
    while (isP(peek(), "+") || isP(peek(), "-")) {
      const Token op = next();
      l = binop(op.text, l, multiplicative(), op);
    }
    return l;
  }
  Val multiplicative() {
    Val l = unary();
    while (isP(peek(), "*") || isP(peek(), "/") || isP(peek(), "%")) {
      const Token op = next();
      l = binop(op.text, l, unary(), op);
    }
    return l;
  }

  Val finiteCheck(Val v, const Token& at) {
    if (!isIntK(v.k) && !std::isfinite(v.d)) {
      err(at, v.d != v.d ? "floating-point result is not a number" : "floating-point overflow (the result is infinite)");
      return badVal();
    }
    return v;
  }

  Val binop(const std::string& op, Val a, Val b, const Token& at) {
    if (a.bad || b.bad) return badVal();
    const VK k = commonKind(a.k, b.k);
    const bool intOp = op == "|" || op == "&" || op == "^" || op == "%" || op == "<<" || op == ">>";
    if (intOp && (!isIntK(a.k) || !isIntK(b.k))) {
      err(at, "operator '" + op + "' needs integer operands, got " + nameK(a.k) + " and " + nameK(b.k));
      return badVal();
    }
    if (op == "<<" || op == ">>") {
      const VK lk = a.k;
      const int width = rankK(lk) == 1 ? 32 : 64;
      const bool neg = isSignedK(b.k) && static_cast<int64_t>(b.u) < 0;
      if (neg || b.u >= static_cast<uint64_t>(width)) {
        err(at, "shift count " + (neg ? std::to_string(static_cast<int64_t>(b.u)) : std::to_string(b.u)) + " is out of range for " + nameK(lk));
        return badVal();
      }
      if (op == "<<") return mkInt(lk, a.u << b.u);
      if (isSignedK(lk)) return mkInt(lk, static_cast<uint64_t>(static_cast<int64_t>(a.u) >> b.u));
      return mkInt(lk, a.u >> b.u);
    }
    if (k == VK::Float) {
      const float x = isIntK(a.k) ? asFloatFromInt(a) : static_cast<float>(a.d);
      const float y = isIntK(b.k) ? asFloatFromInt(b) : static_cast<float>(b.d);
      float r = 0;
      if (op == "+") r = x + y;
      else if (op == "-") r = x - y;
      else if (op == "*") r = x * y;
      else {
        if (y == 0) { err(at, "division by zero"); return badVal(); }
        r = x / y;
      }
      return finiteCheck(mkF(VK::Float, r), at);
    }
    if (k == VK::Double) {
      const double x = asDouble(a), y = asDouble(b);
      double r = 0;
      if (op == "+") r = x + y;
      else if (op == "-") r = x - y;
      else if (op == "*") r = x * y;
      else {
        if (y == 0) { err(at, "division by zero"); return badVal(); }
        r = x / y;
      }
      return finiteCheck(mkF(VK::Double, r), at);
    }
    // Integers: convert both to k (bit patterns), compute, truncate.
    const uint64_t x = mkInt(k, a.u).u, y = mkInt(k, b.u).u;
    if (op == "+") return mkInt(k, x + y);
    if (op == "-") return mkInt(k, x - y);
    if (op == "*") return mkInt(k, x * y);
    if (op == "|") return mkInt(k, x | y);
    if (op == "&") return mkInt(k, x & y);
    if (op == "^") return mkInt(k, x ^ y);
    if (y == 0) {
      err(at, op == "/" ? "division by zero" : "remainder by zero");
      return badVal();
    }
    if (isSignedK(k)) {
      const int64_t sx = static_cast<int64_t>(x), sy = static_cast<int64_t>(y);
      if (sx == std::numeric_limits<int64_t>::min() && sy == -1) return mkInt(k, op == "/" ? x : 0);
      return mkInt(k, static_cast<uint64_t>(op == "/" ? sx / sy : sx % sy));
    }
    return mkInt(k, op == "/" ? x / y : x % y);
  }

  Val unary() {
    DepthGuard g(*this);
    const Token& t = peek();
    if (isP(t, "-") || isP(t, "+") || isP(t, "~")) {
      const Token op = next();
      Val v = unary();
      if (v.bad) return v;
      if (op.text == "+") return isIntK(v.k) && rankK(v.k) == 1 ? v : v;
      if (op.text == "-") return isIntK(v.k) ? mkInt(v.k, uint64_t{0} - v.u) : mkF(v.k, -v.d);
      if (!isIntK(v.k)) {
        err(op, std::string("operator '~' needs an integer operand, got ") + nameK(v.k));
        return badVal();
      }
      return mkInt(v.k, ~v.u);
    }
    if (isP(t, "&")) failAt(t, "'&' (address-of) is only allowed in a pointer argument of a GL call");
    if (isP(t, "!") || isP(t, "++") || isP(t, "--")) failAt(t, "operator '" + t.text + "' is not supported in scene files");
    if (isP(t, "(") && isTypeWord(peek(1))) {
      const Token open = next();
      TypeSpec ts = typeSpec();
      if (isP(peek(), "*") || isP(peek(), "[")) failAt(peek(), "an array or pointer is not allowed here, expected a number");
      expect(")", "after the cast's type");
      const Token& st = peek();
      Val v = unary();
      if (v.bad) return v;
      if (ts.type == BaseType::Void) failAt(open, "cannot cast to void here");
      Arg a;
      if (!convert(v, ts.type, st, "cast to " + ts.spelling, a)) return badVal();
      return valOfStored(ts.type, a.i, a.d);
    }
    return postfix();
  }

  Val postfix() {
    const Token t = next();
    switch (t.kind) {
      case TK::Number: return number(t);
      case TK::Bad: throw Sync{};
      case TK::String: failAt(t, "string literals are not allowed here, expected a number");
      case TK::End: failAt(t, "expected an expression, found the end of the file");
      case TK::Punct:
        if (t.text == "(") {
          Val v = expr();
          expect(")", "to close '('");
          return v;
        }
        if (t.text == "{")
          failAt(t, "unexpected '{': an array literal is only allowed as an array initialiser or a pointer argument");
        failAt(t, "expected an expression, found " + show(t));
      case TK::Ident: break;
    }
    const std::string& n = t.text;
    if (isP(peek(), "(")) {
      auto mf = mathFns().find(n);
      if (mf != mathFns().end()) return mathCall(t, mf->second);
      if (isFunc(n)) failAt(t, "the result of " + n + " cannot be used in a scene file expression");
      failAt(t, "unknown function '" + n + "'" + dym(suggestFunc(n)));
    }
    if (auto it = syms_.find(n); it != syms_.end()) {
      const Sym& s = it->second;
      if (!s.isArray) return valOfStored(s.type, s.i, s.d);
      if (!isP(peek(), "[")) {
        err(t, "'" + n + "' is an array; expected a number (write " + n + "[i] for an element)");
        return badVal();
      }
      next();
      const Token& it2 = peek();
      Val iv = expr();
      expect("]", "after the array index");
      const int64_t idx = checkIndex(iv, s, n, it2);
      if (idx < 0) return badVal();
      const double e = s.cur[idx];
      return valOfStored(s.type, isFloatType(s.type) ? 0 : static_cast<int64_t>(e), e);
    }
    if (auto it = T_.enums.find(n); it != T_.enums.end())
      return it->second <= 0x7fffffffu ? mkInt(VK::Int, it->second) : mkInt(it->second <= 0xffffffffu ? VK::UInt : VK::ULong, it->second);
    if (auto it = constants().find(n); it != constants().end()) return mkF(VK::Double, it->second);
    if (n == "NULL" || n == "nullptr") {
      err(t, n + " is only allowed as a pointer argument");
      return badVal();
    }
    if (isTypeWord(t)) failAt(t, "unexpected type name '" + n + "', expected an expression");
    if (isP(peek(), "[")) {  // skip the index so the error is reported once
      err(t, "use of undeclared identifier '" + n + "'" + dym(suggestValue(n)));
      next();
      expr();
      expect("]", "after the array index");
      return badVal();
    }
    err(t, "use of undeclared identifier '" + n + "'" + dym(suggestValue(n)));
    return badVal();
  }

  Val mathCall(const Token& t, const MathFn& f) {
    next();  // '('
    std::vector<Val> a;
    if (!isP(peek(), ")")) {
      for (;;) {
        a.push_back(expr());
        if (accept(",")) continue;
        break;
      }
    }
    expect(")", "after the arguments of " + t.text);
    if (static_cast<int>(a.size()) != f.arity) {
      err(t, t.text + " expects " + std::to_string(f.arity) + (f.arity == 1 ? " argument" : " arguments") + ", got " + std::to_string(a.size()));
      return badVal();
    }
    for (const Val& v : a)
      if (v.bad) return badVal();
    Val r;
    if (f.isFloat) {
      std::vector<float> x;
      for (const Val& v : a) {
        Arg c;
        if (!convert(v, BaseType::Float, t, t.text, c)) return badVal();
        x.push_back(static_cast<float>(c.d));
      }
      r = mkF(VK::Float, f.arity == 1 ? f.g1(x[0]) : f.g2(x[0], x[1]));
    } else {
      r = mkF(VK::Double, f.arity == 1 ? f.f1(asDouble(a[0])) : f.f2(asDouble(a[0]), asDouble(a[1])));
    }
    return finiteCheck(r, t);
  }

  Val number(const Token& t) {
    const std::string& s = t.text;
    auto bad = [&](const std::string& m) {
      err(t, m);
      return badVal();
    };
    const bool hex = s.size() >= 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X');
    size_t i = hex ? 2 : 0;
    auto isD = [&](char c) { return hex ? std::isxdigit(static_cast<unsigned char>(c)) != 0 : std::isdigit(static_cast<unsigned char>(c)) != 0; };
    const size_t intStart = i;
    while (i < s.size() && isD(s[i])) ++i;
    const size_t intEnd = i;
    bool isFloat = false;
    size_t fracDigits = 0;
    if (i < s.size() && s[i] == '.') {
      isFloat = true;
      ++i;
      while (i < s.size() && isD(s[i])) ++i, ++fracDigits;
    }
    const char expCh = hex ? 'p' : 'e';
    if (i < s.size() && std::tolower(static_cast<unsigned char>(s[i])) == expCh) {
      isFloat = true;
      ++i;
      if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
      size_t ed = 0;
      while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++ed;
      if (ed == 0) return bad("invalid number '" + s + "': the exponent has no digits");
    } else if (hex && isFloat) {
      return bad("invalid number '" + s + "': a hexadecimal floating constant needs a 'p' exponent");
    }
    if (intEnd == intStart && fracDigits == 0)
      return bad(hex ? "invalid number '" + s + "': the hexadecimal constant has no digits" : "invalid number '" + s + "'");
    std::string suffix = s.substr(i);
    if (isFloat) {
      std::string lower = suffix;
      for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (!lower.empty() && lower != "f") {
        if (lower == "l") return bad("long double constants are not supported ('" + s + "')");
        if (suffix.find('.') != std::string::npos) return bad("invalid number '" + s + "'");
        return bad("invalid suffix '" + suffix + "' on floating constant '" + s + "'");
      }
      const char* b = s.data() + (hex ? 2 : 0);
      const char* e = s.data() + i;
      const auto fmt = hex ? std::chars_format::hex : std::chars_format::general;
      if (lower == "f") {
        float f = 0;
        auto r = std::from_chars(b, e, f, fmt);
        if (r.ec == std::errc::result_out_of_range || (r.ec == std::errc() && !std::isfinite(f)))
          return bad("floating constant '" + s + "' is out of range for float");
        if (r.ec != std::errc() || r.ptr != e) return bad("invalid number '" + s + "'");
        return mkF(VK::Float, f);
      }
      double d = 0;
      auto r = std::from_chars(b, e, d, fmt);
      if (r.ec == std::errc::result_out_of_range || (r.ec == std::errc() && !std::isfinite(d)))
        return bad("floating constant '" + s + "' is out of range");
      if (r.ec != std::errc() || r.ptr != e) return bad("invalid number '" + s + "'");
      return mkF(VK::Double, d);
    }
    // Integer.
    std::string lower = suffix;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const bool u = lower == "u" || lower == "ul" || lower == "lu" || lower == "ull" || lower == "llu";
    const bool l = lower == "l" || lower == "ll" || lower == "ul" || lower == "lu" || lower == "ull" || lower == "llu";
    if (!lower.empty() && !u && !l) {
      if (suffix.find('.') != std::string::npos) return bad("invalid number '" + s + "'");
      if (lower == "f") return bad("invalid suffix 'f' on integer constant '" + s + "' (write " + s.substr(0, i) + ".0f)");
      return bad("invalid suffix '" + suffix + "' on integer constant '" + s + "'");
    }
    const bool octal = !hex && s.size() > 1 && s[0] == '0' && intEnd > 1;
    int base = hex ? 16 : octal ? 8 : 10;
    if (octal)
      for (size_t k = 1; k < intEnd; ++k)
        if (s[k] > '7') return bad(std::string("invalid digit '") + s[k] + "' in octal constant '" + s + "'");
    uint64_t v = 0;
    auto r = std::from_chars(s.data() + intStart, s.data() + intEnd, v, base);
    if (r.ec == std::errc::result_out_of_range) return bad("integer constant '" + s + "' is too large");
    if (r.ec != std::errc()) return bad("invalid number '" + s + "'");
    const bool decimal = base == 10;
    if (u) return v <= 0xffffffffu && !l ? mkInt(VK::UInt, v) : mkInt(VK::ULong, v);
    if (!l && v <= 0x7fffffffu) return mkInt(VK::Int, v);
    if (!l && !decimal && v <= 0xffffffffu) return mkInt(VK::UInt, v);
    if (v <= static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) return mkInt(VK::Long, v);
    if (!decimal) return mkInt(VK::ULong, v);
    return bad("integer constant '" + s + "' is too large");
  }

  std::vector<Token> t_;
  size_t pos_ = 0;
  Diags& d_;
  Scene& sc_;
  const Preprocessor& pp_;
  const Tables& T_;
  std::unordered_map<std::string, Sym> syms_;
  bool sawStatement_ = false;
  int depth_ = 0;
  std::unordered_map<std::string, std::string> suggestCache_;
  size_t totalArray_ = 0;
  int unpackAlign_ = 4, packAlign_ = 4;
  bool unpackSpecial_ = false, packSpecial_ = false;
};

// ================================================================================== header ===

struct HWord {
  std::string text;
  int col;
  bool quoted = false;
};

class HeaderParser {
 public:
  HeaderParser(Diags& d, Header& h) : d_(d), h_(h) {}

  void parse(const HeaderComment& hc, bool afterFirst) {
    const std::string& s = hc.text;
    size_t i = 0;
    while (i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_')) ++i;
    const std::string key = s.substr(0, i);
    static const std::vector<std::string> kKeys = {"size", "depth", "format", "tolerance", "title", "tags"};
    const bool known = std::find(kKeys.begin(), kKeys.end(), key) != kKeys.end();
    if (afterFirst) {
      if (known) d_.error(hc.line, hc.col, "header directive @" + key + " must come before the first statement");
      return;
    }
    if (!known) {
      int bestD = 1 << 20;
      std::string best;
      bestMatch(key, kKeys, bestD, best);
      d_.error(hc.line, hc.col, "unknown header directive '@" + key + "'" + (best.empty() ? std::string(" (expected @size, @depth, @format, @tolerance, @title or @tags)") : "; did you mean @" + best + "?"));
      return;
    }
    if (auto it = seen_.find(key); it != seen_.end()) {
      d_.error(hc.line, hc.col, "duplicate @" + key + " (first given at line " + std::to_string(it->second) + ")");
      return;
    }
    seen_[key] = hc.line;
    std::vector<HWord> w;
    if (!split(hc, i, w)) return;
    const int line = hc.line;
    auto colOf = [&](size_t k) { return k < w.size() ? w[k].col : hc.col; };
    if (key == "size") {
      int a = 0, b = 0;
      if (w.size() != 2 || !intIn(w[0], 1, 8192, a) || !intIn(w[1], 1, 8192, b)) {
        d_.error(line, colOf(0), "@size expects two integers from 1 to 8192: @size WIDTH HEIGHT");
        return;
      }
      h_.width = a;
      h_.height = b;
    } else if (key == "depth") {
      int a = -1;
      if (w.size() != 1 || !intIn(w[0], 0, 24, a) || (a != 0 && a != 16 && a != 24)) {
        d_.error(line, colOf(0), "@depth expects 0, 16 or 24 (depth buffer bits)");
        return;
      }
      h_.depthBits = a;
    } else if (key == "format") {
      if (w.size() != 1 || w[0].quoted || (w[0].text != "rgba8" && w[0].text != "float")) {
        d_.error(line, colOf(0), "@format expects rgba8 or float" + (w.empty() ? std::string() : ", got '" + w[0].text + "'"));
        return;
      }
      h_.floatBuffer = w[0].text == "float";
    } else if (key == "title") {
      if (w.size() != 1 || !w[0].quoted) {
        // Unquoted: the rest of the line is the title.
        std::string t = trim(std::string_view(s).substr(i));
        if (t.empty() || t.find('"') != std::string::npos) {
          d_.error(line, colOf(0), "@title expects a quoted string: @title \"...\"");
          return;
        }
        h_.title = t;
      } else {
        h_.title = w[0].text;
      }
    } else if (key == "tags") {
      if (w.empty()) {
        d_.error(line, hc.col, "@tags expects at least one tag");
        return;
      }
      for (const HWord& x : w) {
        bool okTag = !x.quoted && !x.text.empty();
        for (char c : x.text) okTag = okTag && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.');
        if (!okTag) {
          d_.error(line, x.col, "invalid tag '" + x.text + "' (letters, digits, '_', '-' and '.' only)");
          return;
        }
      }
      for (const HWord& x : w) h_.tags.push_back(x.text);
    } else if (key == "tolerance") {
      tolerance(hc, w);
    }
  }

 private:
  // Splits into words; "quoted strings" (with \" and \\ escapes) are single words; key="v" stays one word.
  bool split(const HeaderComment& hc, size_t i, std::vector<HWord>& out) {
    const std::string& s = hc.text;
    while (i < s.size()) {
      if (s[i] == ' ' || s[i] == '\t') {
        ++i;
        continue;
      }
      HWord w;
      w.col = hc.col + 1 + static_cast<int>(i);
      while (i < s.size() && s[i] != ' ' && s[i] != '\t') {
        if (s[i] == '"') {
          const int qcol = hc.col + 1 + static_cast<int>(i);
          ++i;
          bool closed = false;
          while (i < s.size()) {
            if (s[i] == '\\' && i + 1 < s.size()) {
              w.text += s[i + 1];
              i += 2;
              continue;
            }
            if (s[i] == '"') {
              closed = true;
              ++i;
              break;
            }
            w.text += s[i++];
          }
          if (!closed) {
            d_.error(hc.line, qcol, "unterminated string in @" + hc.text.substr(0, hc.text.find_first_of(" \t")) + " (expected '\"')");
            return false;
          }
          w.quoted = true;
        } else {
          w.text += s[i++];
        }
      }
      out.push_back(std::move(w));
    }
    return true;
  }

  static bool intIn(const HWord& w, int lo, int hi, int& out) {
    if (w.quoted || w.text.empty() || w.text.size() > 9) return false;
    for (char c : w.text)
      if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    const int v = std::stoi(w.text);
    if (v < lo || v > hi) return false;
    out = v;
    return true;
  }

  void tolerance(const HeaderComment& hc, const std::vector<HWord>& w) {
    bool haveReason = false;
    int mx = 0, px = 0;
    std::string reason;
    for (const HWord& x : w) {
      const size_t eq = x.text.find('=');
      const std::string k = x.text.substr(0, eq);
      const std::string v = eq == std::string::npos ? "" : x.text.substr(eq + 1);
      if (eq == std::string::npos || (x.quoted && k.empty())) {
        d_.error(hc.line, x.col, "expected key=value in @tolerance (max=N pixels=M reason=\"...\"), got '" + x.text + "'");
        return;
      }
      if (k == "max" || k == "pixels") {
        HWord vw{v, x.col, false};
        int n = 0;
        if (!intIn(vw, 0, k == "max" ? 1000000 : 100000000, n)) {
          d_.error(hc.line, x.col, "@tolerance " + k + "= expects a non-negative integer, got '" + v + "'");
          return;
        }
        (k == "max" ? mx : px) = n;
      } else if (k == "reason") {
        if (!x.quoted) {
          d_.error(hc.line, x.col, "@tolerance reason= expects a quoted string: reason=\"...\"");
          return;
        }
        reason = v;
        haveReason = true;
      } else {
        int bestD = 1 << 20;
        std::string best;
        bestMatch(k, std::vector<std::string>{"max", "pixels", "reason"}, bestD, best);
        d_.error(hc.line, x.col, "unknown @tolerance field '" + k + "'" + (best.empty() ? std::string(" (expected max, pixels or reason)") : "; did you mean " + best + "?"));
        return;
      }
    }
    if (!haveReason || trim(reason).empty()) {
      d_.error(hc.line, hc.col, "@tolerance needs reason=\"...\" saying why the difference is acceptable");
      return;
    }
    h_.tolMax = mx;
    h_.tolPixels = px;
    h_.tolReason = reason;
  }

  Diags& d_;
  Header& h_;
  std::unordered_map<std::string, int> seen_;
};

}  // namespace

bool parseScene(std::string_view text, const std::string& path, Scene& out, std::vector<Diagnostic>& errors) {
  out = Scene{};
  out.path = path;
  const size_t before = errors.size();
  Diags d(path, errors);
  std::vector<Token> toks;
  std::vector<HeaderComment> headers;
  Lexer(text, d).run(toks, headers);
  Preprocessor pp(d);
  std::vector<Token> expanded = pp.run(toks);
  HeaderParser hp(d, out.header);
  for (const HeaderComment& hc : headers) hp.parse(hc, hc.off > pp.firstStatementOff);
  Parser(std::move(expanded), d, out, pp).run();
  // Keep diagnostics in source order (header errors were found after lexer errors).
  std::stable_sort(errors.begin() + static_cast<std::ptrdiff_t>(before), errors.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return a.line != b.line ? a.line < b.line : a.column < b.column;
  });
  return d.count() == 0;
}

bool loadScene(const std::string& path, Scene& out, std::vector<Diagnostic>& errors) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    errors.push_back({path, 0, 0, "cannot open the scene file"});
    out = Scene{};
    out.path = path;
    return false;
  }
  std::stringstream ss;
  ss << f.rdbuf();
  return parseScene(ss.str(), path, out, errors);
}

// ================================================================================ printing ===

namespace {

std::string quote(const std::string& s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    r += c;
  }
  return r + "\"";
}

std::string printArray(const ArrayDef& ad) {
  std::string r = "{";
  for (size_t k = 0; k < ad.values.size(); ++k) {
    if (k) r += ", ";
    r += fmtValue(ad.elem, isFloatType(ad.elem) ? 0 : static_cast<int64_t>(ad.values[k]), ad.values[k]);
  }
  return r + "}";
}

std::string printArg(const Scene& s, const Arg& a, const ParamDesc* p) {
  if (a.kind == Arg::Null) return "NULL";
  if (a.kind == Arg::Scalar) return a.spelling.empty() ? fmtValue(a.type, a.i, a.d) : a.spelling;
  if (a.array < 0 || a.array >= static_cast<int>(s.arrays.size())) return "NULL";
  const ArrayDef& ad = s.arrays[a.array];
  std::string r;
  if (p && p->type != BaseType::Void && p->type != ad.elem)
    r = std::string("(") + (p->constPointee ? "const " : "") + typeName(p->type) + " *)";
  if (!ad.name.empty()) return r + (a.offset ? "&" + ad.name + "[" + std::to_string(a.offset) + "]" : ad.name);
  return r + "(" + typeName(ad.elem) + "[]){" + printArray(ad).substr(1);
}

}  // namespace

std::string printStatement(const Scene& s, const Statement& st) {
  const Tables& T = tables();
  switch (st.kind) {
    case Statement::DeclScalar:
      return st.typeSpelling + " " + st.name + " = " + printArg(s, st.args.at(0), nullptr) + ";";
    case Statement::DeclArray: {
      const ArrayDef& ad = s.arrays.at(st.array);
      return ad.typeSpelling + " " + ad.name + "[" + std::to_string(ad.values.size()) + "] = " + printArray(ad) + ";";
    }
    case Statement::Assign:
      if (st.array >= 0) return s.arrays.at(st.array).name + "[" + std::to_string(st.index) + "] = " + printArg(s, st.args.at(0), nullptr) + ";";
      return st.name + " = " + printArg(s, st.args.at(0), nullptr) + ";";
    case Statement::Call:
    case Statement::Glu: {
      const FuncInfo& f = st.kind == Statement::Call ? T.entries.at(st.entry) : T.glus.at(st.entry);
      std::string r = f.name + "(";
      for (size_t k = 0; k < st.args.size(); ++k) {
        if (k) r += ", ";
        r += printArg(s, st.args[k], k < f.params.size() ? &f.params[k] : nullptr);
      }
      return r + ");";
    }
  }
  return "";
}

std::string dump(const Scene& s) {
  const Header& h = s.header;
  std::string r = "// @size " + std::to_string(h.width) + " " + std::to_string(h.height) + "\n";
  if (h.depthBits != 24) r += "// @depth " + std::to_string(h.depthBits) + "\n";
  if (h.floatBuffer) r += "// @format float\n";
  if (h.tolMax || h.tolPixels || !h.tolReason.empty())
    r += "// @tolerance max=" + std::to_string(h.tolMax) + " pixels=" + std::to_string(h.tolPixels) + " reason=" + quote(h.tolReason) + "\n";
  if (!h.title.empty()) r += "// @title " + quote(h.title) + "\n";
  if (!h.tags.empty()) {
    r += "// @tags";
    for (const auto& t : h.tags) r += " " + t;
    r += "\n";
  }
  for (const Statement& st : s.statements) r += printStatement(s, st) + "\n";
  return r;
}

// ================================================================================ equality ===

namespace {
bool sameD(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool sameArg(const Arg& a, const Arg& b) {
  return a.kind == b.kind && a.type == b.type && a.i == b.i && sameD(a.d, b.d) && a.array == b.array && a.offset == b.offset &&
         a.spelling == b.spelling;
}
}  // namespace

bool operator==(const Scene& a, const Scene& b) {
  if (!(a.header == b.header) || a.arrays.size() != b.arrays.size() || a.statements.size() != b.statements.size()) return false;
  for (size_t k = 0; k < a.arrays.size(); ++k) {
    const ArrayDef &x = a.arrays[k], &y = b.arrays[k];
    if (x.name != y.name || x.typeSpelling != y.typeSpelling || x.elem != y.elem || x.isConst != y.isConst ||
        x.values.size() != y.values.size())
      return false;
    for (size_t j = 0; j < x.values.size(); ++j)
      if (!sameD(x.values[j], y.values[j])) return false;
  }
  for (size_t k = 0; k < a.statements.size(); ++k) {
    const Statement &x = a.statements[k], &y = b.statements[k];
    if (x.kind != y.kind || x.entry != y.entry || x.name != y.name || x.typeSpelling != y.typeSpelling || x.type != y.type ||
        x.isConst != y.isConst || x.array != y.array || x.index != y.index || x.args.size() != y.args.size())
      return false;
    for (size_t j = 0; j < x.args.size(); ++j)
      if (!sameArg(x.args[j], y.args[j])) return false;
  }
  return true;
}

// ========================================================================== replay storage ===

namespace detail {

ReplayStorage::ReplayStorage(const Scene& s) : scene_(s) {
  buf_.resize(s.arrays.size());
  for (size_t k = 0; k < s.arrays.size(); ++k) {
    const ArrayDef& ad = s.arrays[k];
    const size_t bytes = std::max<size_t>(1, ad.values.size()) * typeSize(ad.elem);
    buf_[k].assign((bytes + sizeof(double) - 1) / sizeof(double), 0.0);
    for (size_t j = 0; j < ad.values.size(); ++j) set(static_cast<int>(k), static_cast<int>(j), ad.values[j]);
  }
}

void* ReplayStorage::ptr(int array, int offset) {
  if (array < 0 || array >= static_cast<int>(buf_.size())) return nullptr;
  auto* base = reinterpret_cast<unsigned char*>(buf_[array].data());
  return base + static_cast<size_t>(offset) * typeSize(scene_.arrays[array].elem);
}

void ReplayStorage::set(int array, int index, double v) {
  if (array < 0 || array >= static_cast<int>(buf_.size())) return;
  const ArrayDef& ad = scene_.arrays[array];
  if (index < 0 || static_cast<size_t>(index) >= std::max<size_t>(1, ad.values.size())) return;
  auto* p = reinterpret_cast<unsigned char*>(buf_[array].data()) + static_cast<size_t>(index) * typeSize(ad.elem);
  auto put = [&](auto x) { std::memcpy(p, &x, sizeof x); };
  // Values are exact values of the element type (checked when parsed).
  switch (ad.elem) {
    case BaseType::Float: put(static_cast<float>(v)); break;
    case BaseType::Double: put(v); break;
    case BaseType::Byte: case BaseType::Char: put(static_cast<int8_t>(v)); break;
    case BaseType::UByte: put(static_cast<uint8_t>(v)); break;
    case BaseType::Short: put(static_cast<int16_t>(v)); break;
    case BaseType::UShort: put(static_cast<uint16_t>(v)); break;
    case BaseType::Int: put(static_cast<int32_t>(v)); break;
    case BaseType::UInt: put(static_cast<uint32_t>(v)); break;
    case BaseType::Long: put(static_cast<int64_t>(v)); break;
    case BaseType::Void: break;
  }
}

}  // namespace detail

}  // namespace glff::scene
