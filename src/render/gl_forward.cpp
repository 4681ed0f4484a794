// OpenGL entry points defined by the executable so that one binary can render both into
// an OSMesa context (headless frames) and into a GLX window (the GUI).
//
// Debian's VTK is a GLX build: its libraries call the GL 1.x functions below straight
// from glvnd's libOpenGL, and GLEW resolves everything else through
// glXGetProcAddressARB. Neither reaches an OSMesa context. Symbols of an executable
// that exports them win over every shared library, so each function here picks its
// target at run time: OSMesa's implementation while an OSMesa context is current on
// the calling thread, otherwise glvnd's.
//
// The list is exactly the undefined gl* symbols of the VTK OpenGL2 libraries:
//   for f in /usr/lib/x86_64-linux-gnu/libvtkRendering{,Context,Volume,GL2PS}OpenGL2-9.1.so.9.1.0
//   do nm -D $f | grep -E " U gl[A-Z]" | grep -v " U glX"; done | sort -u
// plus the three GLX functions GLEW itself imports (glXGetProcAddressARB,
// glXQueryVersion, glXGetClientString). Rerun it after a VTK upgrade.
#include "render/gl_forward.hpp"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstring>
#include <initializer_list>

namespace {

// The next definition must come from glvnd explicitly: RTLD_NEXT from the executable
// would find libOSMesa first (it is a direct dependency, loaded before VTK pulls in
// libOpenGL), and libOSMesa exports every gl* symbol too, as no-ops without its context.
void* glvndSymbol(const char* name) {
  static void* const gl = [] {
    for (const char* lib : {"libOpenGL.so.0", "libGL.so.1"})
      if (void* h = dlopen(lib, RTLD_LAZY | RTLD_NOLOAD)) return h;
    return static_cast<void*>(nullptr);
  }();
  static void* const glx = [] {
    for (const char* lib : {"libGLX.so.0", "libGL.so.1"})
      if (void* h = dlopen(lib, RTLD_LAZY | RTLD_NOLOAD)) return h;
    return static_cast<void*>(nullptr);
  }();
  void* handle = std::strncmp(name, "glX", 3) == 0 ? glx : gl;
  if (handle)
    if (void* f = dlsym(handle, name)) return f;
  return dlsym(RTLD_NEXT, name);
}

template <class Fn>
Fn fromOSMesa(const char* name) {
  return reinterpret_cast<Fn>(OSMesaGetProcAddress(name));
}
template <class Fn>
Fn fromGlvnd(const char* name) {
  return reinterpret_cast<Fn>(glvndSymbol(name));
}

// GLEW's glxewInit needs a current display and a GLX version; while OSMesa is current
// these stand in for them. The address of `fake_display` is the display's identity.
char fake_display = 0;
void* fakeGetCurrentDisplay() { return &fake_display; }

}  // namespace

// Each cache is a function-local static: initialised once, thread-safe, and only when
// that path is first taken (glvnd's table may not exist in a purely headless run).
#define THERMOSED_GL_FORWARD(ret, name, params, args)                 \
  extern "C" ret name params {                                        \
    using Fn = ret(GLAPIENTRY*) params;                               \
    if (OSMesaGetCurrentContext()) {                                  \
      static const Fn osmesa = fromOSMesa<Fn>(#name);                 \
      return osmesa args;                                             \
    }                                                                 \
    static const Fn next = fromGlvnd<Fn>(#name);                      \
    return next args;                                                 \
  }

#define THERMOSED_GL_FUNCTIONS(X)                                                                          \
  X(void, glBindTexture, (GLenum target, GLuint texture), (target, texture))                               \
  X(void, glClear, (GLbitfield mask), (mask))                                                              \
  X(void, glClearColor, (GLclampf r, GLclampf g, GLclampf b, GLclampf a), (r, g, b, a))                    \
  X(void, glClearDepth, (GLclampd depth), (depth))                                                         \
  X(void, glClearStencil, (GLint s), (s))                                                                  \
  X(void, glColorMask, (GLboolean r, GLboolean g, GLboolean b, GLboolean a), (r, g, b, a))                 \
  X(void, glCopyTexImage2D,                                                                                \
    (GLenum target, GLint level, GLenum format, GLint x, GLint y, GLsizei w, GLsizei h, GLint border),     \
    (target, level, format, x, y, w, h, border))                                                           \
  X(void, glCullFace, (GLenum mode), (mode))                                                               \
  X(void, glDeleteTextures, (GLsizei n, const GLuint* textures), (n, textures))                            \
  X(void, glDepthFunc, (GLenum func), (func))                                                              \
  X(void, glDepthMask, (GLboolean flag), (flag))                                                           \
  X(void, glDisable, (GLenum cap), (cap))                                                                  \
  X(void, glDrawArrays, (GLenum mode, GLint first, GLsizei count), (mode, first, count))                   \
  X(void, glDrawElements, (GLenum mode, GLsizei count, GLenum type, const GLvoid* indices),                \
    (mode, count, type, indices))                                                                          \
  X(void, glEnable, (GLenum cap), (cap))                                                                   \
  X(void, glFinish, (void), ())                                                                            \
  X(void, glFlush, (void), ())                                                                             \
  X(void, glGenTextures, (GLsizei n, GLuint * textures), (n, textures))                                    \
  X(void, glGetBooleanv, (GLenum pname, GLboolean * params), (pname, params))                              \
  X(void, glGetDoublev, (GLenum pname, GLdouble * params), (pname, params))                                \
  X(GLenum, glGetError, (void), ())                                                                        \
  X(void, glGetFloatv, (GLenum pname, GLfloat * params), (pname, params))                                  \
  X(void, glGetIntegerv, (GLenum pname, GLint * params), (pname, params))                                  \
  X(const GLubyte*, glGetString, (GLenum name), (name))                                                    \
  X(void, glGetTexImage, (GLenum target, GLint level, GLenum format, GLenum type, GLvoid * pixels),        \
    (target, level, format, type, pixels))                                                                 \
  X(void, glGetTexLevelParameteriv, (GLenum target, GLint level, GLenum pname, GLint * params),            \
    (target, level, pname, params))                                                                        \
  X(GLboolean, glIsEnabled, (GLenum cap), (cap))                                                           \
  X(void, glLineWidth, (GLfloat width), (width))                                                           \
  X(void, glPixelStorei, (GLenum pname, GLint param), (pname, param))                                      \
  X(void, glPointSize, (GLfloat size), (size))                                                             \
  X(void, glReadBuffer, (GLenum mode), (mode))                                                             \
  X(void, glReadPixels,                                                                                    \
    (GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, GLvoid * pixels),                 \
    (x, y, w, h, format, type, pixels))                                                                    \
  X(void, glScissor, (GLint x, GLint y, GLsizei w, GLsizei h), (x, y, w, h))                               \
  X(void, glTexEnvi, (GLenum target, GLenum pname, GLint param), (target, pname, param))                   \
  X(void, glTexImage1D,                                                                                    \
    (GLenum target, GLint level, GLint internal, GLsizei w, GLint border, GLenum format, GLenum type,      \
     const GLvoid* pixels),                                                                                \
    (target, level, internal, w, border, format, type, pixels))                                            \
  X(void, glTexImage2D,                                                                                    \
    (GLenum target, GLint level, GLint internal, GLsizei w, GLsizei h, GLint border, GLenum format,        \
     GLenum type, const GLvoid* pixels),                                                                   \
    (target, level, internal, w, h, border, format, type, pixels))                                         \
  /* not called by VTK: FieldPixelsProp refills its texture in place */                                    \
  X(void, glTexSubImage2D,                                                                                 \
    (GLenum target, GLint level, GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type,       \
     const GLvoid* pixels),                                                                                \
    (target, level, x, y, w, h, format, type, pixels))                                                     \
  X(void, glTexParameterf, (GLenum target, GLenum pname, GLfloat param), (target, pname, param))           \
  X(void, glTexParameterfv, (GLenum target, GLenum pname, const GLfloat* params), (target, pname, params)) \
  X(void, glTexParameteri, (GLenum target, GLenum pname, GLint param), (target, pname, param))             \
  X(void, glViewport, (GLint x, GLint y, GLsizei w, GLsizei h), (x, y, w, h))

THERMOSED_GL_FUNCTIONS(THERMOSED_GL_FORWARD)

// GLX, declared here with opaque types: including <GL/glx.h> would drag in Xlib.
extern "C" {

int glXQueryVersion(void* display, int* major, int* minor) {
  if (display == &fake_display) {
    if (major) *major = 1;
    if (minor) *minor = 4;
    return 1;
  }
  using Fn = int (*)(void*, int*, int*);
  static const Fn next = fromGlvnd<Fn>("glXQueryVersion");
  return next ? next(display, major, minor) : 0;
}

const char* glXGetClientString(void* display, int name) {
  if (display == &fake_display) return "";
  using Fn = const char* (*)(void*, int);
  static const Fn next = fromGlvnd<Fn>("glXGetClientString");
  return next ? next(display, name) : nullptr;
}

using GLXProc = void (*)();
GLXProc glXGetProcAddressARB(const GLubyte* name) {
  const char* n = reinterpret_cast<const char*>(name);
  if (OSMesaGetCurrentContext()) {
    if (std::strcmp(n, "glXGetCurrentDisplay") == 0) return reinterpret_cast<GLXProc>(&fakeGetCurrentDisplay);
    if (std::strcmp(n, "glXQueryVersion") == 0) return reinterpret_cast<GLXProc>(&glXQueryVersion);
    if (std::strcmp(n, "glXGetClientString") == 0) return reinterpret_cast<GLXProc>(&glXGetClientString);
    // No other GLX exists in OSMesa mode; GLEW then reports those extensions absent.
    if (std::strncmp(n, "glX", 3) == 0) return nullptr;
    return reinterpret_cast<GLXProc>(OSMesaGetProcAddress(n));
  }
  using Fn = GLXProc (*)(const GLubyte*);
  static const Fn next = fromGlvnd<Fn>("glXGetProcAddressARB");
  return next ? next(name) : nullptr;
}

}  // extern "C"

namespace thermosed::gl {

bool forwardingActive() {
  // What VTK's libraries bind to is whatever the global scope resolves first.
  return dlsym(RTLD_DEFAULT, "glClear") == reinterpret_cast<void*>(&::glClear) &&
         dlsym(RTLD_DEFAULT, "glXGetProcAddressARB") == reinterpret_cast<void*>(&::glXGetProcAddressARB);
}

std::string fallbackLibrary(const char* name) {
  Dl_info info{};
  void* f = glvndSymbol(name);
  if (!f || !dladdr(f, &info) || !info.dli_fname) return {};
  return info.dli_fname;
}

int forwardedFunctionCount() {
#define THERMOSED_GL_COUNT(ret, name, params, args) +1
  return 3 + (0 THERMOSED_GL_FUNCTIONS(THERMOSED_GL_COUNT));
#undef THERMOSED_GL_COUNT
}

}  // namespace thermosed::gl
