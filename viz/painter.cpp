#include "viz/painter.hpp"

#include <imgui.h>

#include <cstddef>
#include <string>

#include "engine/errors.hpp"
#include "viz_shaders.hpp"  // generated from assets/shaders by viz/CMakeLists.txt

namespace jam::viz {

namespace {

unsigned compile(const GlApi& gl, GLenum type, const char* src, const char* name) {
    const unsigned s = gl.CreateShader(type);
    gl.ShaderSource(s, 1, &src, nullptr);
    gl.CompileShader(s);
    int ok = 0;
    gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
        throw InternalError(std::string("shader ") + name + " failed to compile: " + log);
    }
    return s;
}

unsigned link(const GlApi& gl, const char* vs, const char* fs, const char* name) {
    const unsigned v = compile(gl, GL_VERTEX_SHADER, vs, name);
    const unsigned f = compile(gl, GL_FRAGMENT_SHADER, fs, name);
    const unsigned p = gl.CreateProgram();
    gl.AttachShader(p, v);
    gl.AttachShader(p, f);
    gl.LinkProgram(p);
    gl.DeleteShader(v);
    gl.DeleteShader(f);
    int ok = 0;
    gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        gl.GetProgramInfoLog(p, sizeof log, nullptr, log);
        throw InternalError(std::string("program ") + name + " failed to link: " + log);
    }
    return p;
}

void attrib(const GlApi& gl, int loc, int n, GLenum type, bool norm, int stride, std::size_t off,
            bool instanced) {
    gl.EnableVertexAttribArray(loc);
    gl.VertexAttribPointer(loc, n, type, norm ? GL_TRUE : GL_FALSE, stride,
                           reinterpret_cast<const void*>(off));
    gl.VertexAttribDivisor(loc, instanced ? 1 : 0);
}

}  // namespace

Texture::Texture(const GlApi* gl, const Image& img, bool linear) : gl_(gl) {
    gl_->GenTextures(1, &id_);
    gl_->BindTexture(GL_TEXTURE_2D, id_);
    const int filter = linear ? GL_LINEAR : GL_NEAREST;
    gl_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    gl_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    gl_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl_->PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl_->TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                    img.rgba.data());
}

Texture::~Texture() {
    if (id_) gl_->DeleteTextures(1, &id_);
}

Texture& Texture::operator=(Texture&& o) noexcept {
    if (this != &o) {
        if (id_) gl_->DeleteTextures(1, &id_);
        gl_ = o.gl_;
        id_ = o.id_;
        o.id_ = 0;
    }
    return *this;
}

Painter::Painter(GlContext& ctx) : ctx_(ctx) {
    build_pipelines();
    white_ = Texture(&gl(), Image(1, 1, Rgba{255, 255, 255, 255}), false);
    gl().check("Painter setup");
}

Painter::~Painter() {
    const GlApi& g = gl();
    for (Pipeline* p : {&disk_, &segment_, &textured_}) {
        g.DeleteProgram(p->program);
        g.DeleteVertexArrays(1, &p->vao);
        g.DeleteBuffers(1, &p->vbo);
        if (p->ebo) g.DeleteBuffers(1, &p->ebo);
    }
    if (fbo_) g.DeleteFramebuffers(1, &fbo_);
    if (color_rb_) g.DeleteRenderbuffers(1, &color_rb_);
}

void Painter::build_pipelines() {
    const GlApi& g = gl();
    auto make = [&](Pipeline& p, const char* vs, const char* fs, const char* name) {
        p.program = link(g, vs, fs, name);
        p.u_view = g.GetUniformLocation(p.program, "u_view");
        p.u_px = g.GetUniformLocation(p.program, "u_px");
        p.u_tex = g.GetUniformLocation(p.program, "u_tex");
        g.GenVertexArrays(1, &p.vao);
        g.GenBuffers(1, &p.vbo);
        g.BindVertexArray(p.vao);
        g.BindBuffer(GL_ARRAY_BUFFER, p.vbo);
    };
    make(disk_, shaders::kDiskVert, shaders::kDiskFrag, "disk");
    constexpr int kD = sizeof(DiskInstance);
    attrib(g, 0, 2, GL_FLOAT, false, kD, offsetof(DiskInstance, x), true);
    attrib(g, 1, 1, GL_FLOAT, false, kD, offsetof(DiskInstance, radius), true);
    attrib(g, 2, 1, GL_FLOAT, false, kD, offsetof(DiskInstance, line_width), true);
    attrib(g, 3, 4, GL_UNSIGNED_BYTE, true, kD, offsetof(DiskInstance, fill), true);
    attrib(g, 4, 4, GL_UNSIGNED_BYTE, true, kD, offsetof(DiskInstance, line), true);

    make(segment_, shaders::kSegmentVert, shaders::kSegmentFrag, "segment");
    constexpr int kS = sizeof(SegmentInstance);
    attrib(g, 0, 2, GL_FLOAT, false, kS, offsetof(SegmentInstance, x0), true);
    attrib(g, 1, 2, GL_FLOAT, false, kS, offsetof(SegmentInstance, x1), true);
    attrib(g, 2, 1, GL_FLOAT, false, kS, offsetof(SegmentInstance, half_width), true);
    attrib(g, 3, 4, GL_UNSIGNED_BYTE, true, kS, offsetof(SegmentInstance, color), true);

    make(textured_, shaders::kTexturedVert, shaders::kTexturedFrag, "textured");
    constexpr int kT = sizeof(TexVertex);
    attrib(g, 0, 2, GL_FLOAT, false, kT, offsetof(TexVertex, x), false);
    attrib(g, 1, 2, GL_FLOAT, false, kT, offsetof(TexVertex, u), false);
    attrib(g, 2, 4, GL_UNSIGNED_BYTE, true, kT, offsetof(TexVertex, color), false);
    g.GenBuffers(1, &textured_.ebo);
    g.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, textured_.ebo);
    g.BindVertexArray(0);
    static_assert(sizeof(TexVertex) == sizeof(ImDrawVert), "TexVertex must match ImDrawVert");
    static_assert(sizeof(ImDrawIdx) == 2, "Painter::draw_imgui expects 16-bit ImGui indices");
}

void Painter::resize_target(int width, int height) {
    if (width == target_w_ && height == target_h_) return;
    const GlApi& g = gl();
    if (!fbo_) {
        g.GenFramebuffers(1, &fbo_);
        g.GenRenderbuffers(1, &color_rb_);
    }
    g.BindRenderbuffer(GL_RENDERBUFFER, color_rb_);
    g.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    g.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    g.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb_);
    if (g.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw InputError("cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                         " offscreen framebuffer");
    target_w_ = width;
    target_h_ = height;
}

void Painter::begin(int width, int height, Rgba bg) {
    if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
        throw InputError("image size " + std::to_string(width) + "x" + std::to_string(height) +
                         " outside 1.." + std::to_string(kMaxImageSide));
    ctx_.make_current();
    resize_target(width, height);
    width_ = width;
    height_ = height;
    const GlApi& g = gl();
    g.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    g.Disable(GL_SCISSOR_TEST);
    g.Viewport(0, 0, width, height);
    g.ClearColor(bg.r / 255.f, bg.g / 255.f, bg.b / 255.f, bg.a / 255.f);
    g.Clear(GL_COLOR_BUFFER_BIT);
    g.Enable(GL_BLEND);
    g.BlendEquation(GL_FUNC_ADD);
    // Straight-alpha "over" for colour; alpha accumulates coverage so an opaque background stays
    // opaque and a transparent one records what was drawn.
    g.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

void Painter::set_world_view(const Pipeline& p, const View& v) {
    const GlApi& g = gl();
    // GL viewport origin is bottom-left.
    const int gy = height_ - (v.py + v.ph);
    g.Viewport(v.px, gy, v.pw, v.ph);
    g.Enable(GL_SCISSOR_TEST);
    g.Scissor(v.px, gy, v.pw, v.ph);
    g.UseProgram(p.program);
    const double sx = 2.0 / (v.x1 - v.x0), sy = 2.0 / (v.y1 - v.y0);
    g.Uniform4f(p.u_view, float(sx), float(sy), float(-1.0 - v.x0 * sx), float(-1.0 - v.y0 * sy));
    g.Uniform1f(p.u_px, float(v.pixel_size()));
}

void Painter::draw_disks(const std::vector<DiskInstance>& disks, const View& view) {
    if (disks.empty()) return;
    const GlApi& g = gl();
    set_world_view(disk_, view);
    g.BindVertexArray(disk_.vao);
    g.BindBuffer(GL_ARRAY_BUFFER, disk_.vbo);
    g.BufferData(GL_ARRAY_BUFFER, disks.size() * sizeof(DiskInstance), disks.data(),
                 GL_STREAM_DRAW);
    g.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<int>(disks.size()));
    g.BindVertexArray(0);
}

void Painter::draw_segments(const std::vector<SegmentInstance>& segs, const View& view) {
    if (segs.empty()) return;
    const GlApi& g = gl();
    set_world_view(segment_, view);
    g.BindVertexArray(segment_.vao);
    g.BindBuffer(GL_ARRAY_BUFFER, segment_.vbo);
    g.BufferData(GL_ARRAY_BUFFER, segs.size() * sizeof(SegmentInstance), segs.data(),
                 GL_STREAM_DRAW);
    g.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<int>(segs.size()));
    g.BindVertexArray(0);
}

void Painter::draw_triangles(const TexVertex* vtx, int n_vtx, const std::uint16_t* idx, int n_idx,
                             unsigned texture, const float clip[4]) {
    if (n_idx <= 0) return;
    const GlApi& g = gl();
    g.Viewport(0, 0, width_, height_);
    g.UseProgram(textured_.program);
    g.Uniform4f(textured_.u_view, 2.f / width_, -2.f / height_, -1.f, 1.f);
    g.Uniform1i(textured_.u_tex, 0);
    g.ActiveTexture(GL_TEXTURE0);
    g.BindTexture(GL_TEXTURE_2D, texture ? texture : white_.id());
    g.Enable(GL_SCISSOR_TEST);
    const int x0 = static_cast<int>(clip[0]), y0 = static_cast<int>(clip[1]);
    const int x1 = static_cast<int>(clip[2] + 0.999f), y1 = static_cast<int>(clip[3] + 0.999f);
    g.Scissor(x0, height_ - y1, x1 - x0, y1 - y0);
    g.BindVertexArray(textured_.vao);
    g.BindBuffer(GL_ARRAY_BUFFER, textured_.vbo);
    g.BufferData(GL_ARRAY_BUFFER, n_vtx * sizeof(TexVertex), vtx, GL_STREAM_DRAW);
    g.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, textured_.ebo);
    g.BufferData(GL_ELEMENT_ARRAY_BUFFER, n_idx * sizeof(std::uint16_t), idx, GL_STREAM_DRAW);
    g.DrawElementsBaseVertex(GL_TRIANGLES, n_idx, GL_UNSIGNED_SHORT, nullptr, 0);
    g.BindVertexArray(0);
}

void Painter::draw_texture(unsigned texture, float x0, float y0, float x1, float y1) {
    const std::uint32_t w = 0xffffffffu;
    const TexVertex v[4] = {
        {x0, y0, 0, 0, w}, {x1, y0, 1, 0, w}, {x1, y1, 1, 1, w}, {x0, y1, 0, 1, w}};
    const std::uint16_t idx[6] = {0, 1, 2, 0, 2, 3};
    const float clip[4] = {0, 0, float(width_), float(height_)};
    draw_triangles(v, 4, idx, 6, texture, clip);
}

void Painter::draw_imgui(const ImDrawData& data) {
    const GlApi& g = gl();
    g.Viewport(0, 0, width_, height_);
    g.UseProgram(textured_.program);
    g.Uniform4f(textured_.u_view, 2.f / width_, -2.f / height_, -1.f, 1.f);
    g.Uniform1i(textured_.u_tex, 0);
    g.ActiveTexture(GL_TEXTURE0);
    g.Enable(GL_SCISSOR_TEST);
    g.BindVertexArray(textured_.vao);
    for (int n = 0; n < data.CmdListsCount; ++n) {
        const ImDrawList* list = data.CmdLists[n];
        g.BindBuffer(GL_ARRAY_BUFFER, textured_.vbo);
        g.BufferData(GL_ARRAY_BUFFER, list->VtxBuffer.Size * sizeof(ImDrawVert),
                     list->VtxBuffer.Data, GL_STREAM_DRAW);
        g.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, textured_.ebo);
        g.BufferData(GL_ELEMENT_ARRAY_BUFFER, list->IdxBuffer.Size * sizeof(ImDrawIdx),
                     list->IdxBuffer.Data, GL_STREAM_DRAW);
        for (const ImDrawCmd& cmd : list->CmdBuffer) {
            if (cmd.UserCallback || cmd.ElemCount == 0) continue;
            const float cx0 = cmd.ClipRect.x - data.DisplayPos.x;
            const float cy0 = cmd.ClipRect.y - data.DisplayPos.y;
            const float cx1 = cmd.ClipRect.z - data.DisplayPos.x;
            const float cy1 = cmd.ClipRect.w - data.DisplayPos.y;
            if (cx1 <= cx0 || cy1 <= cy0) continue;
            g.Scissor(int(cx0), int(height_ - cy1), int(cx1 - cx0), int(cy1 - cy0));
            const auto tex = static_cast<unsigned>(reinterpret_cast<std::uintptr_t>(cmd.TextureId));
            g.BindTexture(GL_TEXTURE_2D, tex ? tex : white_.id());
            g.DrawElementsBaseVertex(
                GL_TRIANGLES, static_cast<int>(cmd.ElemCount), GL_UNSIGNED_SHORT,
                reinterpret_cast<const void*>(cmd.IdxOffset * sizeof(ImDrawIdx)),
                static_cast<int>(cmd.VtxOffset));
        }
    }
    g.BindVertexArray(0);
}

void Painter::fill_rect(int x0, int y0, int x1, int y1, Rgba c) {
    const GlApi& g = gl();
    g.Enable(GL_SCISSOR_TEST);
    g.Scissor(x0, height_ - y1, x1 - x0, y1 - y0);
    g.ClearColor(c.r / 255.f, c.g / 255.f, c.b / 255.f, c.a / 255.f);
    g.Clear(GL_COLOR_BUFFER_BIT);
}

Image Painter::read() {
    Image img;
    read(img);
    return img;
}

void Painter::read(Image& img) {
    const GlApi& g = gl();
    g.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    g.PixelStorei(GL_PACK_ALIGNMENT, 1);
    // Buffers are reused: a fresh frame-sized allocation would cost page faults on every read.
    const std::size_t bytes = 4 * std::size_t(width_) * height_;
    img.width = width_;
    img.height = height_;
    if (img.rgba.size() != bytes) img.rgba.resize(bytes);
    if (raw_.size() != bytes) raw_.resize(bytes);
    std::vector<std::uint8_t>& raw = raw_;
    // BGRA is llvmpipe's native layout: reading GL_RGBA takes a generic conversion path, an
    // order of magnitude slower (bench_render prints the ms per frame). Swizzle while flipping
    // the rows instead.
    g.ReadPixels(0, 0, width_, height_, GL_BGRA, GL_UNSIGNED_BYTE, raw.data());
    gl().check("Painter::read");
    const std::size_t row = 4 * std::size_t(width_);
    for (int y = 0; y < height_; ++y) {
        const std::uint8_t* in = raw.data() + (height_ - 1 - y) * row;
        std::uint8_t* out = img.rgba.data() + y * row;
        for (std::size_t k = 0; k < row; k += 4) {
            out[k] = in[k + 2];
            out[k + 1] = in[k + 1];
            out[k + 2] = in[k];
            out[k + 3] = in[k + 3];
        }
    }
}

}  // namespace jam::viz
