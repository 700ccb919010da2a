#include "viz/movie.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cstring>
#include <exception>

#include "engine/errors.hpp"

namespace jam::viz {

namespace {

std::string av_error(int err) {
    char buf[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(err, buf, sizeof buf);
    return buf;
}

bool is_yuv(MovieCodec c) {
    return c == MovieCodec::H264 || c == MovieCodec::Mpeg4 || c == MovieCodec::Vp9;
}

// 6 x 7 x 6 = 252-colour palette (more green levels: the eye resolves green best), ordered
// (4x4 Bayer) dithering. Deterministic and fast, unlike a per-frame adaptive palette.
constexpr int kLr = 6, kLg = 7, kLb = 6;
constexpr int kBayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

void fill_palette(std::uint32_t* pal) {
    for (int i = 0; i < 256; ++i) pal[i] = 0xff000000u;
    for (int r = 0; r < kLr; ++r)
        for (int g = 0; g < kLg; ++g)
            for (int b = 0; b < kLb; ++b) {
                const std::uint32_t R = r * 255 / (kLr - 1), G = g * 255 / (kLg - 1),
                                    B = b * 255 / (kLb - 1);
                pal[(r * kLg + g) * kLb + b] = 0xff000000u | (R << 16) | (G << 8) | B;
            }
}

std::uint8_t quantize(int v, int levels, int threshold) {
    // threshold in [0, 16): dither offset within one quantisation step.
    const int q = (v * (levels - 1) * 16 + threshold * 255) / (255 * 16);
    return static_cast<std::uint8_t>(std::min(q, levels - 1));
}

}  // namespace

const char* to_string(MovieCodec c) {
    switch (c) {
        case MovieCodec::H264:
            return "h264";
        case MovieCodec::Mpeg4:
            return "mpeg4";
        case MovieCodec::Vp9:
            return "vp9";
        case MovieCodec::Gif:
            return "gif";
        case MovieCodec::Apng:
            return "apng";
    }
    return "?";
}

MovieCodec codec_for_path(const std::string& path) {
    auto ends = [&](const char* e) {
        const std::size_t n = std::strlen(e);
        return path.size() >= n && path.compare(path.size() - n, n, e) == 0;
    };
    if (ends(".mp4") || ends(".m4v") || ends(".mov")) return MovieCodec::H264;
    if (ends(".webm") || ends(".mkv")) return MovieCodec::Vp9;
    if (ends(".gif")) return MovieCodec::Gif;
    if (ends(".apng") || ends(".png")) return MovieCodec::Apng;
    throw InputError("cannot tell the movie format of '" + path +
                     "' (use .mp4, .webm, .gif or .apng)");
}

std::vector<std::string> MovieParams::problems() const {
    std::vector<std::string> p;
    if (path.empty()) p.push_back("movie path is empty");
    if (width < 2 || height < 2 || width > kMaxImageSide || height > kMaxImageSide)
        p.push_back("movie size " + std::to_string(width) + "x" + std::to_string(height) +
                    " outside 2.." + std::to_string(kMaxImageSide));
    if (is_yuv(codec) && (width % 2 || height % 2))
        p.push_back("movie size " + std::to_string(width) + "x" + std::to_string(height) +
                    " must be even for " + to_string(codec) + " (yuv420p)");
    if (fps < 1 || fps > 240) p.push_back("fps " + std::to_string(fps) + " outside 1..240");
    if (crf < 0 || crf > 63) p.push_back("crf " + std::to_string(crf) + " outside 0..63");
    return p;
}

struct MovieEncoder::Impl {
    MovieParams params;
    AVFormatContext* fmt = nullptr;
    AVCodecContext* enc = nullptr;
    AVStream* stream = nullptr;
    SwsContext* sws = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    long frames = 0;
    bool finished = false;
    std::string encoder;

    void open();
    void send(AVFrame* f);
    void release();
};

void MovieEncoder::Impl::open() {
    const MovieCodec c = params.codec;
    const char* muxer = c == MovieCodec::Vp9    ? "webm"
                        : c == MovieCodec::Gif  ? "gif"
                        : c == MovieCodec::Apng ? "apng"
                                                : "mp4";
    int err = avformat_alloc_output_context2(&fmt, nullptr, muxer, params.path.c_str());
    if (err < 0 || !fmt)
        throw InputError("cannot set up " + std::string(muxer) + " output: " + av_error(err));
    const AVCodec* codec = nullptr;
    switch (c) {
        case MovieCodec::H264:
            codec = avcodec_find_encoder_by_name("libx264");
            if (!codec) codec = avcodec_find_encoder(AV_CODEC_ID_MPEG4);  // documented fallback
            break;
        case MovieCodec::Mpeg4:
            codec = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
            break;
        case MovieCodec::Vp9:
            codec = avcodec_find_encoder_by_name("libvpx-vp9");
            break;
        case MovieCodec::Gif:
            codec = avcodec_find_encoder(AV_CODEC_ID_GIF);
            break;
        case MovieCodec::Apng:
            codec = avcodec_find_encoder(AV_CODEC_ID_APNG);
            break;
    }
    if (!codec)
        throw InputError(std::string("no encoder for ") + to_string(c) + " in this libavcodec");
    encoder = codec->name;
    enc = avcodec_alloc_context3(codec);
    enc->width = params.width;
    enc->height = params.height;
    enc->time_base = AVRational{1, params.fps};
    enc->framerate = AVRational{params.fps, 1};
    enc->thread_count = params.threads;
    enc->gop_size = 2 * params.fps;  // a key frame every 2 s: seekable movies
    if (is_yuv(c)) {
        enc->pix_fmt = AV_PIX_FMT_YUV420P;
        enc->color_range = AVCOL_RANGE_MPEG;
        enc->colorspace = AVCOL_SPC_BT709;
        enc->color_primaries = AVCOL_PRI_BT709;
        enc->color_trc = AVCOL_TRC_BT709;
    } else {
        enc->pix_fmt = c == MovieCodec::Gif ? AV_PIX_FMT_PAL8 : AV_PIX_FMT_RGB24;
        enc->color_trc = AVCOL_TRC_IEC61966_2_1;  // sRGB
    }
    if (encoder == "libx264") {
        av_opt_set(enc->priv_data, "preset", params.preset.c_str(), 0);
        av_opt_set_int(enc->priv_data, "crf", params.crf, 0);
    } else if (encoder == "libvpx-vp9") {
        av_opt_set(enc->priv_data, "deadline", "realtime", 0);
        av_opt_set_int(enc->priv_data, "cpu-used", 8, 0);
        av_opt_set_int(enc->priv_data, "row-mt", 1, 0);
        av_opt_set_int(enc->priv_data, "crf", std::min(params.crf + 12, 63), 0);
        enc->bit_rate = 0;
    } else if (encoder == "mpeg4") {
        enc->bit_rate = 8'000'000;
        enc->max_b_frames = 0;
    }
    if (fmt->oformat->flags & AVFMT_GLOBALHEADER) enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    if ((err = avcodec_open2(enc, codec, nullptr)) < 0)
        throw InputError("cannot open encoder " + encoder + ": " + av_error(err));
    stream = avformat_new_stream(fmt, nullptr);
    avcodec_parameters_from_context(stream->codecpar, enc);
    stream->time_base = enc->time_base;
    if ((err = avio_open(&fmt->pb, params.path.c_str(), AVIO_FLAG_WRITE)) < 0)
        throw InputError("cannot open '" + params.path + "' for writing: " + av_error(err));
    // MP4 in fragments, one per key frame (every 2 s), each written out at once: a movie whose
    // writer is killed before its trailer still plays up to the last whole fragment (a plain
    // MP4 keeps its index at the end and would not play at all). WebM, GIF and APNG are read
    // front to back anyway.
    AVDictionary* opts = nullptr;
    if (std::string(muxer) == "mp4") {
        av_dict_set(&opts, "movflags", "frag_keyframe+empty_moov+default_base_moof", 0);
        fmt->flags |= AVFMT_FLAG_FLUSH_PACKETS;
    }
    err = avformat_write_header(fmt, &opts);
    av_dict_free(&opts);
    if (err < 0)
        throw InputError("cannot write the header of '" + params.path + "': " + av_error(err));
    frame = av_frame_alloc();
    frame->format = enc->pix_fmt;
    frame->width = enc->width;
    frame->height = enc->height;
    if ((err = av_frame_get_buffer(frame, 0)) < 0)
        throw InputError("cannot allocate a video frame: " + av_error(err));
    packet = av_packet_alloc();
    if (c != MovieCodec::Gif) {
        const AVPixelFormat dst = enc->pix_fmt;
        sws = sws_getContext(params.width, params.height, AV_PIX_FMT_RGBA, params.width,
                             params.height, dst, SWS_BILINEAR, nullptr, nullptr, nullptr);
        if (!sws) throw InputError("cannot create the colour converter");
        if (is_yuv(c)) {
            // Source full-range RGB; destination BT.709 limited range, as tagged above.
            sws_setColorspaceDetails(sws, sws_getCoefficients(SWS_CS_ITU709), 1,
                                     sws_getCoefficients(SWS_CS_ITU709), 0, 0, 1 << 16, 1 << 16);
        }
    }
}

void MovieEncoder::Impl::send(AVFrame* f) {
    int err = avcodec_send_frame(enc, f);
    if (err < 0) throw InputError("encoding failed (" + encoder + "): " + av_error(err));
    while ((err = avcodec_receive_packet(enc, packet)) >= 0) {
        // One frame per tick. Without a duration the MP4 edit list ends at the last frame's
        // start and players drop that frame.
        if (packet->duration <= 0) packet->duration = 1;
        av_packet_rescale_ts(packet, enc->time_base, stream->time_base);
        packet->stream_index = stream->index;
        err = av_interleaved_write_frame(fmt, packet);
        if (err < 0) throw InputError("writing '" + params.path + "' failed: " + av_error(err));
    }
    if (err != AVERROR(EAGAIN) && err != AVERROR_EOF)
        throw InputError("encoding failed (" + encoder + "): " + av_error(err));
}

void MovieEncoder::Impl::release() {
    if (fmt && fmt->pb) avio_closep(&fmt->pb);
    if (fmt) avformat_free_context(fmt);
    fmt = nullptr;
    avcodec_free_context(&enc);
    av_frame_free(&frame);
    av_packet_free(&packet);
    sws_freeContext(sws);
    sws = nullptr;
}

MovieEncoder::MovieEncoder(const MovieParams& params) : impl_(std::make_unique<Impl>()) {
    // libx264/libvpx print per-run statistics at AV_LOG_INFO; keep the console for errors unless
    // the process chose a level itself (AV_LOG_INFO is libav's default).
    if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_ERROR);
    throw_if_problems(params.problems(), "movie parameters");
    impl_->params = params;
    try {
        impl_->open();
    } catch (...) {
        impl_->release();
        impl_->finished = true;
        throw;
    }
}

MovieEncoder::~MovieEncoder() {
    try {
        finish();
    } catch (...) {
        // A destructor must not throw; the file is as complete as it could be made.
    }
}

void MovieEncoder::add(const Image& img) {
    Impl& m = *impl_;
    if (m.finished) throw InputError("movie '" + m.params.path + "' is already finished");
    if (img.width != m.params.width || img.height != m.params.height)
        throw InputError("frame " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                         " does not match the movie's " + std::to_string(m.params.width) + "x" +
                         std::to_string(m.params.height));
    int err = av_frame_make_writable(m.frame);
    if (err < 0) throw InputError("cannot reuse the video frame: " + av_error(err));
    if (m.params.codec == MovieCodec::Gif) {
        fill_palette(reinterpret_cast<std::uint32_t*>(m.frame->data[1]));
        for (int y = 0; y < img.height; ++y) {
            std::uint8_t* out = m.frame->data[0] + y * m.frame->linesize[0];
            const std::uint8_t* in = img.rgba.data() + 4 * std::size_t(y) * img.width;
            for (int x = 0; x < img.width; ++x, in += 4) {
                const int t = kBayer[y & 3][x & 3];
                out[x] = static_cast<std::uint8_t>(
                    (quantize(in[0], kLr, t) * kLg + quantize(in[1], kLg, t)) * kLb +
                    quantize(in[2], kLb, t));
            }
        }
    } else {
        const std::uint8_t* src[1] = {img.rgba.data()};
        const int stride[1] = {4 * img.width};
        sws_scale(m.sws, src, stride, 0, img.height, m.frame->data, m.frame->linesize);
    }
    m.frame->pts = m.frames++;
    m.send(m.frame);
}

void MovieEncoder::finish() {
    Impl& m = *impl_;
    if (m.finished) return;
    m.finished = true;
    // Write the trailer even if draining failed, so what was encoded stays playable.
    std::exception_ptr drain_error;
    try {
        m.send(nullptr);  // drain delayed frames
    } catch (...) {
        drain_error = std::current_exception();
    }
    const int err = av_write_trailer(m.fmt);
    m.release();
    if (drain_error) std::rethrow_exception(drain_error);
    if (err < 0)
        throw InputError("cannot write the trailer of '" + m.params.path + "': " + av_error(err));
}

long MovieEncoder::frames() const { return impl_->frames; }
std::string MovieEncoder::encoder_name() const { return impl_->encoder; }
const MovieParams& MovieEncoder::params() const { return impl_->params; }

}  // namespace jam::viz
