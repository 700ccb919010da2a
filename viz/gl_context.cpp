#include "viz/gl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "engine/errors.hpp"

namespace jam::viz {

const char* to_string(GlBackend b) {
    switch (b) {
        case GlBackend::Auto:
            return "auto";
        case GlBackend::OsMesa:
            return "osmesa";
        case GlBackend::Egl:
            return "egl";
    }
    return "?";
}

GlBackend parse_gl_backend(const std::string& name) {
    std::string s = name;
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    if (s == "auto") return GlBackend::Auto;
    if (s == "osmesa") return GlBackend::OsMesa;
    if (s == "egl") return GlBackend::Egl;
    throw InputError("unknown GL backend '" + name + "' (expected auto, osmesa or egl)");
}

std::string GlContext::description() const {
    auto str = [&](GLenum e) {
        const auto* s = reinterpret_cast<const char*>(gl_.GetString(e));
        return std::string(s ? s : "?");
    };
    return str(GL_RENDERER) + " / " + str(GL_VERSION);
}

namespace {

// dlopen handle that is never closed: Mesa registers atexit handlers and thread-local state, and
// unloading it while another context lives (or at exit) crashes. The handle is process-wide.
void* open_library(const char* const* names, std::string& why) {
    for (const char* const* n = names; *n; ++n) {
        if (void* h = dlopen(*n, RTLD_NOW | RTLD_LOCAL)) return h;
        const char* e = dlerror();
        why += std::string(e ? e : *n) + "; ";
    }
    return nullptr;
}

template <class F>
F symbol(void* lib, const char* name) {
    void* p = dlsym(lib, name);
    if (!p) throw InputError(std::string("symbol ") + name + " missing");
    return reinterpret_cast<F>(p);
}

class OsMesaContext final : public GlContext {
  public:
    OsMesaContext() {
        static const char* const kNames[] = {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so",
                                             nullptr};
        std::string why;
        void* lib = open_library(kNames, why);
        if (!lib) throw InputError("cannot load libOSMesa: " + why);
        using CreateFn = OSMesaContext (*)(const int*, OSMesaContext);
        create_ = symbol<CreateFn>(lib, "OSMesaCreateContextAttribs");
        make_current_ = symbol<decltype(make_current_)>(lib, "OSMesaMakeCurrent");
        destroy_ = symbol<decltype(destroy_)>(lib, "OSMesaDestroyContext");
        auto get_proc = symbol<void* (*)(const char*)>(lib, "OSMesaGetProcAddress");
        const int attribs[] = {OSMESA_FORMAT,
                               OSMESA_RGBA,
                               OSMESA_DEPTH_BITS,
                               0,
                               OSMESA_STENCIL_BITS,
                               0,
                               OSMESA_PROFILE,
                               OSMESA_CORE_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION,
                               3,
                               OSMESA_CONTEXT_MINOR_VERSION,
                               3,
                               0};
        ctx_ = create_(attribs, nullptr);
        if (!ctx_) throw InputError("OSMesaCreateContextAttribs failed for a GL 3.3 core context");
        make_current();
        gl_.load([&](const char* n) { return get_proc(n); });
    }
    ~OsMesaContext() override { destroy_(ctx_); }
    void make_current() override {
        // The default framebuffer is a tiny dummy: every pass renders into a RenderTarget FBO.
        if (!make_current_(ctx_, dummy_.data(), GL_UNSIGNED_BYTE, 4, 4))
            throw InputError("OSMesaMakeCurrent failed");
    }
    GlBackend backend() const override { return GlBackend::OsMesa; }

  private:
    OSMesaContext (*create_)(const int*, OSMesaContext) = nullptr;
    GLboolean (*make_current_)(OSMesaContext, void*, GLenum, GLsizei, GLsizei) = nullptr;
    void (*destroy_)(OSMesaContext) = nullptr;
    OSMesaContext ctx_ = nullptr;
    std::vector<unsigned char> dummy_ = std::vector<unsigned char>(4 * 4 * 4);
};

class EglContext final : public GlContext {
  public:
    EglContext() {
        static const char* const kNames[] = {"libEGL.so.1", "libEGL.so", nullptr};
        std::string why;
        void* lib = open_library(kNames, why);
        if (!lib) throw InputError("cannot load libEGL: " + why);
        auto get_proc = symbol<PFNEGLGETPROCADDRESSPROC>(lib, "eglGetProcAddress");
        auto query = symbol<PFNEGLQUERYSTRINGPROC>(lib, "eglQueryString");
        auto initialize = symbol<PFNEGLINITIALIZEPROC>(lib, "eglInitialize");
        auto bind_api = symbol<PFNEGLBINDAPIPROC>(lib, "eglBindAPI");
        auto choose = symbol<PFNEGLCHOOSECONFIGPROC>(lib, "eglChooseConfig");
        auto create = symbol<PFNEGLCREATECONTEXTPROC>(lib, "eglCreateContext");
        make_current_ = symbol<PFNEGLMAKECURRENTPROC>(lib, "eglMakeCurrent");
        destroy_ = symbol<PFNEGLDESTROYCONTEXTPROC>(lib, "eglDestroyContext");
        terminate_ = symbol<PFNEGLTERMINATEPROC>(lib, "eglTerminate");

        const char* client_ext = query(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        if (!client_ext || !std::strstr(client_ext, "EGL_MESA_platform_surfaceless"))
            throw InputError("EGL client lacks EGL_MESA_platform_surfaceless");
        auto get_display =
            reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(get_proc("eglGetPlatformDisplayEXT"));
        if (!get_display) throw InputError("eglGetPlatformDisplayEXT missing");
        dpy_ = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        EGLint major = 0, minor = 0;
        if (dpy_ == EGL_NO_DISPLAY || !initialize(dpy_, &major, &minor))
            throw InputError("eglInitialize failed on the surfaceless platform");
        const char* ext = query(dpy_, EGL_EXTENSIONS);
        if (!ext || !std::strstr(ext, "EGL_KHR_surfaceless_context"))
            throw InputError("EGL display lacks EGL_KHR_surfaceless_context");
        if (!bind_api(EGL_OPENGL_API)) throw InputError("eglBindAPI(EGL_OPENGL_API) failed");
        const EGLint cfg_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                      EGL_OPENGL_BIT,   EGL_RED_SIZE,    8,
                                      EGL_NONE};
        EGLConfig cfg = nullptr;
        EGLint n = 0;
        if (!choose(dpy_, cfg_attribs, &cfg, 1, &n) || n < 1) {
            const EGLint any[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
            if (!choose(dpy_, any, &cfg, 1, &n) || n < 1)
                throw InputError("no EGL config with EGL_OPENGL_BIT");
        }
        const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      3,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
        ctx_ = create(dpy_, cfg, EGL_NO_CONTEXT, ctx_attribs);
        if (ctx_ == EGL_NO_CONTEXT) throw InputError("eglCreateContext (GL 3.3 core) failed");
        make_current();
        gl_.load([&](const char* name) { return reinterpret_cast<void*>(get_proc(name)); });
    }
    ~EglContext() override {
        make_current_(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        destroy_(dpy_, ctx_);
        // eglTerminate is not called: the display is shared by every context in the process.
        (void)terminate_;
    }
    void make_current() override {
        if (!make_current_(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_))
            throw InputError("eglMakeCurrent (surfaceless) failed");
    }
    GlBackend backend() const override { return GlBackend::Egl; }

  private:
    PFNEGLMAKECURRENTPROC make_current_ = nullptr;
    PFNEGLDESTROYCONTEXTPROC destroy_ = nullptr;
    PFNEGLTERMINATEPROC terminate_ = nullptr;
    EGLDisplay dpy_ = EGL_NO_DISPLAY;
    EGLContext ctx_ = EGL_NO_CONTEXT;
};

std::unique_ptr<GlContext> make(GlBackend b) {
    if (b == GlBackend::OsMesa) return std::make_unique<OsMesaContext>();
    return std::make_unique<EglContext>();
}

}  // namespace

std::unique_ptr<GlContext> create_gl_context(GlBackend backend) {
    if (backend == GlBackend::Auto) {
        if (const char* env = std::getenv("JAM_GL_BACKEND"); env && *env)
            backend = parse_gl_backend(env);
    }
    std::vector<GlBackend> order;
    if (backend == GlBackend::Auto)
        order = {GlBackend::OsMesa, GlBackend::Egl};
    else
        order = {backend};
    std::string why;
    for (GlBackend b : order) {
        try {
            return make(b);
        } catch (const InputError& e) {
            why += std::string(to_string(b)) + ": " + e.what() + ". ";
        }
    }
    throw InputError("no offscreen OpenGL 3.3 context could be created. " + why +
                     "Install libosmesa6 (OSMesa) or libegl1 + libegl-mesa0 (EGL surfaceless).");
}

}  // namespace jam::viz
