// PNG, movies (decoded back through libav) and the threaded sinks.
#include <gtest/gtest.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <filesystem>

#include "engine/errors.hpp"
#include "viz/movie.hpp"
#include "viz/sinks.hpp"
#include "viz_fixtures.hpp"

namespace jam::viz {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
    const fs::path p = fs::temp_directory_path() / ("jam_viz_" + name);
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

struct Decoded {
    long frames = 0;
    int width = 0, height = 0;
    AVCodecID codec = AV_CODEC_ID_NONE;
    AVColorSpace colorspace = AVCOL_SPC_UNSPECIFIED;
};

// Opens the file with libavformat and decodes every video frame.
Decoded decode(const std::string& path) {
    Decoded d;
    AVFormatContext* fmt = nullptr;
    if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) return d;
    avformat_find_stream_info(fmt, nullptr);
    const int si = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (si < 0) {
        avformat_close_input(&fmt);
        return d;
    }
    const AVCodecParameters* par = fmt->streams[si]->codecpar;
    d.codec = par->codec_id;
    d.width = par->width;
    d.height = par->height;
    d.colorspace = par->color_space;
    const AVCodec* codec = avcodec_find_decoder(par->codec_id);
    AVCodecContext* dec = avcodec_alloc_context3(codec);
    avcodec_parameters_to_context(dec, par);
    avcodec_open2(dec, codec, nullptr);
    AVPacket* pkt = av_packet_alloc();
    AVFrame* frame = av_frame_alloc();
    auto drain = [&] {
        while (avcodec_receive_frame(dec, frame) >= 0) ++d.frames;
    };
    while (av_read_frame(fmt, pkt) >= 0) {
        if (pkt->stream_index == si && avcodec_send_packet(dec, pkt) >= 0) drain();
        av_packet_unref(pkt);
    }
    avcodec_send_packet(dec, nullptr);
    drain();
    av_frame_free(&frame);
    av_packet_free(&pkt);
    avcodec_free_context(&dec);
    avformat_close_input(&fmt);
    return d;
}

Image test_pattern(int w, int h, int k) {
    Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            img.set(x, y,
                    Rgba{std::uint8_t((x + 3 * k) & 255), std::uint8_t(y & 255),
                         std::uint8_t((x * y + k) & 255), 255});
    return img;
}

TEST(Output, PngRoundTrip) {
    const fs::path dir = temp_dir("png");
    Image img = test_pattern(123, 45, 1);
    img.set(5, 6, Rgba{1, 2, 3, 4});  // alpha survives
    const std::string path = (dir / "a.png").string();
    write_png(img, path);
    EXPECT_TRUE(read_png(path) == img);
    EXPECT_THROW(read_png((dir / "missing.png").string()), InputError);
    EXPECT_EQ(sequence_path((dir / "f_%04d.png").string(), 7), (dir / "f_0007.png").string());
    EXPECT_EQ(sequence_path("out/run", 12), "out/run_000012.png");
    EXPECT_THROW(sequence_path("out/%s_%d.png", 1), InputError);
}

TEST(Output, MoviesDecodeBackWithFrameCountSizeAndCodec) {
    const fs::path dir = temp_dir("movie");
    struct Case {
        const char* file;
        MovieCodec codec;
        AVCodecID id;
    };
    for (const Case& c : {Case{"m.mp4", MovieCodec::H264, AV_CODEC_ID_H264},
                          Case{"m.webm", MovieCodec::Vp9, AV_CODEC_ID_VP9},
                          Case{"m.gif", MovieCodec::Gif, AV_CODEC_ID_GIF},
                          Case{"m.apng", MovieCodec::Apng, AV_CODEC_ID_APNG}}) {
        const std::string path = (dir / c.file).string();
        EXPECT_EQ(codec_for_path(path), c.codec);
        {
            MovieParams p;
            p.path = path;
            p.width = 160;
            p.height = 96;
            p.fps = 10;
            p.codec = c.codec;
            MovieEncoder enc(p);
            for (int k = 0; k < 17; ++k) enc.add(test_pattern(160, 96, k));
            EXPECT_THROW(enc.add(test_pattern(100, 96, 0)), InputError);
        }  // destructor flushes and writes the trailer
        const Decoded d = decode(path);
        EXPECT_EQ(d.codec, c.id) << c.file;
        EXPECT_EQ(d.frames, 17) << c.file;
        EXPECT_EQ(d.width, 160) << c.file;
        EXPECT_EQ(d.height, 96) << c.file;
        if (c.codec == MovieCodec::H264) {
            EXPECT_EQ(d.colorspace, AVCOL_SPC_BT709);
        }
    }
}

TEST(Output, MovieStoppedByAnExceptionIsStillValid) {
    const fs::path dir = temp_dir("early");
    const std::string path = (dir / "early.mp4").string();
    try {
        MovieParams p;
        p.path = path;
        p.width = 128;
        p.height = 72;
        MovieEncoder enc(p);
        for (int k = 0; k < 9; ++k) enc.add(test_pattern(128, 72, k));
        throw std::runtime_error("run aborted");
    } catch (const std::runtime_error&) {
    }
    const Decoded d = decode(path);
    EXPECT_EQ(d.frames, 9);
    EXPECT_EQ(d.codec, AV_CODEC_ID_H264);
}

TEST(Output, OddSizesAreRejectedForYuvCodecs) {
    MovieParams p;
    p.path = (temp_dir("odd") / "odd.mp4").string();
    p.width = 101;
    p.height = 80;
    EXPECT_THROW(MovieEncoder{p}, InputError);
}

TEST(Output, SinksRenderOnTheirWorkerThread) {
    const fs::path dir = temp_dir("sinks");
    RenderSinkParams rp;
    rp.style.width = 320;
    rp.style.height = 180;
    rp.style.contacts = ContactMode::ForceChains;
    rp.reference = ReferenceFrame::First;
    auto base = std::make_shared<Frame>(test::relaxed_frame(120, 0.86));
    {
        MovieSink movie(MovieParams{(dir / "run.mp4").string()}, rp);
        PngSequenceSink pngs((dir / "f_%03d.png").string(), rp);
        for (int k = 0; k < 6; ++k) {
            auto f = std::make_shared<Frame>(*base);
            f->index = k;
            f->step = k;
            f->obs.gamma = 0.01 * k;
            f->obs.sigma_xy = 1e-4 * k;
            movie.consume(f);
            pngs.consume(f);
        }
        movie.finish();
        EXPECT_EQ(movie.frames_written(), 6);
    }  // pngs finishes in its destructor
    const Decoded d = decode((dir / "run.mp4").string());
    EXPECT_EQ(d.frames, 6);
    EXPECT_EQ(d.width, 320);
    for (int k = 0; k < 6; ++k)
        EXPECT_TRUE(fs::exists(sequence_path((dir / "f_%03d.png").string(), k)));
    EXPECT_EQ(read_png(sequence_path((dir / "f_%03d.png").string(), 5)).width, 320);
}

}  // namespace
}  // namespace jam::viz
