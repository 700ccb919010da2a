// Both offscreen backends behind one interface.
#include <gtest/gtest.h>

#include "engine/errors.hpp"
#include "viz/gl_context.hpp"
#include "viz_fixtures.hpp"

namespace jam::viz {
namespace {

TEST(Context, BackendNamesParse) {
    EXPECT_EQ(parse_gl_backend("OSMesa"), GlBackend::OsMesa);
    EXPECT_EQ(parse_gl_backend("egl"), GlBackend::Egl);
    EXPECT_EQ(parse_gl_backend("auto"), GlBackend::Auto);
    EXPECT_THROW(parse_gl_backend("glx"), InputError);
}

TEST(Context, OsMesaAndEglRenderTheSameFrame) {
    const Frame f = test::relaxed_frame(150, 0.86, 0.1);
    RenderStyle s;
    s.width = 640;
    s.height = 360;
    s.contacts = ContactMode::ForceChains;
    Image first;
    int made = 0;
    for (GlBackend b : {GlBackend::OsMesa, GlBackend::Egl}) {
        std::unique_ptr<Renderer> r;
        try {
            r = std::make_unique<Renderer>(b);
        } catch (const InputError& e) {
            std::printf("backend %s unavailable here: %s\n", to_string(b), e.what());
            continue;
        }
        EXPECT_EQ(r->context().backend(), b);
        const Image img = r->render(f, s);
        if (made++ == 0)
            first = img;
        else
            EXPECT_TRUE(img == first) << "backends differ";  // same llvmpipe underneath
    }
    EXPECT_GE(made, 1) << "no offscreen GL backend works";
}

}  // namespace
}  // namespace jam::viz
