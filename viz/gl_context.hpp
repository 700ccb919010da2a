// Offscreen OpenGL 3.3 core contexts behind one interface.
// - OSMesa (Mesa 22, llvmpipe): the default on Debian 12.
// - EGL surfaceless (EGL_MESA_platform_surfaceless, no pbuffer): the second backend, for Mesa
//   releases without OSMesa (25.1 removed it).
// Both libraries are dlopen()ed, never linked, so no binary ever links libGL with libOSMesa and
// the choice is made at run time. Rendering always goes to a framebuffer object (RenderTarget),
// so the backends differ only in how the context is made.
// A context is current on the thread that created it; create it on the thread that renders.
#pragma once

#include <memory>
#include <string>

#include "viz/gl_api.hpp"

namespace jam::viz {

enum class GlBackend { Auto, OsMesa, Egl };

const char* to_string(GlBackend b);
// "auto", "osmesa", "egl" (case-insensitive). Throws InputError for anything else.
GlBackend parse_gl_backend(const std::string& name);

class GlContext {
  public:
    virtual ~GlContext() = default;
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    // Makes the context current on the calling thread.
    virtual void make_current() = 0;
    virtual GlBackend backend() const = 0;
    const GlApi& gl() const { return gl_; }
    // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) / 4.5 (Core Profile)".
    std::string description() const;

  protected:
    GlContext() = default;
    GlApi gl_;
};

// Creates and makes current a context. Auto tries $JAM_GL_BACKEND if set, else OSMesa, then EGL.
// Throws jam::InputError saying why every backend tried failed.
std::unique_ptr<GlContext> create_gl_context(GlBackend backend = GlBackend::Auto);

}  // namespace jam::viz
