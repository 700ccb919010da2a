#include "viz/gl_api.hpp"

#include "engine/errors.hpp"

namespace jam::viz {

void GlApi::load(const std::function<void*(const char*)>& get_proc) {
#define JAM_GL_LOAD(name, pfn)                                       \
    name = reinterpret_cast<PFNGL##pfn##PROC>(get_proc("gl" #name)); \
    if (!name) throw InputError("OpenGL entry point gl" #name " not found (need GL 3.3)");
    JAM_GL_FUNCTIONS(JAM_GL_LOAD)
#undef JAM_GL_LOAD
}

void GlApi::check(const char* where) const {
    const GLenum err = GetError();
    if (err != GL_NO_ERROR) {
        std::ostringstream os;
        os << "OpenGL error 0x" << std::hex << err << " at " << where;
        throw InternalError(os.str());
    }
}

}  // namespace jam::viz
