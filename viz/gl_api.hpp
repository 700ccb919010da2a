// GL entry points as a per-context table, loaded through the backend's GetProcAddress.
// Why not link libGL or libOSMesa: jamscope must never put libGL and libOSMesa in one binary, and
// it selects OSMesa or EGL at run time; both are dlopen()ed (gl_context.cpp), so every GL call
// goes through this table. Only the GL 3.3 core subset the renderer uses is listed.
#pragma once

#include <GL/glcorearb.h>

#include <functional>
#include <string>

namespace jam::viz {

// X(name without "gl", PFN infix): glClear -> X(Clear, CLEAR).
#define JAM_GL_FUNCTIONS(X)                                                                        \
    X(Clear, CLEAR)                                                                                \
    X(ClearColor, CLEARCOLOR) X(Viewport, VIEWPORT) X(Enable, ENABLE) X(Disable, DISABLE) X(       \
        BlendFuncSeparate, BLENDFUNCSEPARATE) X(BlendEquation, BLENDEQUATION) X(Scissor, SCISSOR)  \
        X(GetError, GETERROR) X(GetString, GETSTRING) X(GetIntegerv, GETINTEGERV) X(               \
            ReadPixels, READPIXELS) X(PixelStorei, PIXELSTOREI) X(Finish, FINISH)                  \
            X(CreateShader, CREATESHADER) X(ShaderSource, SHADERSOURCE) X(                         \
                CompileShader, COMPILESHADER) X(GetShaderiv, GETSHADERIV) X(GetShaderInfoLog,      \
                                                                            GETSHADERINFOLOG)      \
                X(CreateProgram, CREATEPROGRAM) X(AttachShader, ATTACHSHADER) X(                   \
                    LinkProgram, LINKPROGRAM) X(GetProgramiv, GETPROGRAMIV) X(GetProgramInfoLog,   \
                                                                              GETPROGRAMINFOLOG)   \
                    X(DeleteShader, DELETESHADER) X(DeleteProgram, DELETEPROGRAM) X(               \
                        UseProgram, USEPROGRAM) X(GetUniformLocation,                              \
                                                  GETUNIFORMLOCATION) X(Uniform1i, UNIFORM1I)      \
                        X(Uniform1f, UNIFORM1F) X(Uniform2f, UNIFORM2F) X(Uniform4f, UNIFORM4F) X( \
                            GenBuffers, GENBUFFERS) X(BindBuffer, BINDBUFFER) X(BufferData,        \
                                                                                BUFFERDATA)        \
                            X(DeleteBuffers, DELETEBUFFERS) X(GenVertexArrays, GENVERTEXARRAYS) X( \
                                BindVertexArray,                                                   \
                                BINDVERTEXARRAY) X(DeleteVertexArrays, DELETEVERTEXARRAYS)         \
                                X(EnableVertexAttribArray, ENABLEVERTEXATTRIBARRAY) X(             \
                                    VertexAttribPointer,                                           \
                                    VERTEXATTRIBPOINTER) X(VertexAttribDivisor,                    \
                                                           VERTEXATTRIBDIVISOR)                    \
                                    X(DrawArraysInstanced,                                         \
                                      DRAWARRAYSINSTANCED) X(DrawArrays, DRAWARRAYS)               \
                                        X(DrawElementsBaseVertex, DRAWELEMENTSBASEVERTEX) X(       \
                                            GenTextures, GENTEXTURES) X(BindTexture, BINDTEXTURE)  \
                                            X(TexImage2D, TEXIMAGE2D) X(                           \
                                                TexParameteri,                                     \
                                                TEXPARAMETERI) X(DeleteTextures, DELETETEXTURES)   \
                                                X(ActiveTexture, ACTIVETEXTURE) X(GenFramebuffers, \
                                                                                  GENFRAMEBUFFERS) \
                                                    X(BindFramebuffer, BINDFRAMEBUFFER) X(         \
                                                        FramebufferRenderbuffer,                   \
                                                        FRAMEBUFFERRENDERBUFFER)                   \
                                                        X(CheckFramebufferStatus,                  \
                                                          CHECKFRAMEBUFFERSTATUS)                  \
                                                            X(DeleteFramebuffers,                  \
                                                              DELETEFRAMEBUFFERS)                  \
                                                                X(GenRenderbuffers,                \
                                                                  GENRENDERBUFFERS)                \
                                                                    X(BindRenderbuffer,            \
                                                                      BINDRENDERBUFFER)            \
                                                                        X(RenderbufferStorage,     \
                                                                          RENDERBUFFERSTORAGE)     \
                                                                            X(DeleteRenderbuffers, \
                                                                              DELETERENDERBUFFERS)

struct GlApi {
#define JAM_GL_MEMBER(name, pfn) PFNGL##pfn##PROC name = nullptr;
    JAM_GL_FUNCTIONS(JAM_GL_MEMBER)
#undef JAM_GL_MEMBER

    // Fills every entry through `get_proc` ("glClear" -> address). Throws jam::InputError naming
    // the first missing entry point.
    void load(const std::function<void*(const char*)>& get_proc);
    // Throws jam::InternalError with `where` if glGetError() reports an error.
    void check(const char* where) const;
};

}  // namespace jam::viz
