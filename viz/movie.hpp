// MovieEncoder: RAII over libavformat/libavcodec/libswscale (FFmpeg 5.1).
// - H264: MP4 with libx264 (Debian's libavcodec has it); falls back to the native mpeg4 encoder
//   if libx264 is missing. yuv420p, so width and height must be even.
// - Vp9: WebM with libvpx-vp9 (realtime deadline, row multithreading), yuv420p.
// - Gif: animated GIF, a fixed 6x7x6 palette with ordered dithering (looping forever).
// - Apng: animated PNG, lossless RGB (good for slides).
// YUV output is tagged BT.709, limited range, and converted with BT.709 coefficients.
// finish() flushes the encoder and writes the trailer; the destructor calls it too, so a movie
// stopped early (exception, Ctrl-C handled by the caller) is still a valid, playable file.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "viz/image.hpp"

namespace jam::viz {

enum class MovieCodec { H264, Mpeg4, Vp9, Gif, Apng };

const char* to_string(MovieCodec c);
// From the file extension: .mp4 -> H264, .webm -> Vp9, .gif -> Gif, .apng/.png -> Apng.
MovieCodec codec_for_path(const std::string& path);

struct MovieParams {
    std::string path;
    int width = 1920, height = 1080;  // pixels; even for H264/Mpeg4/Vp9
    int fps = 30;
    MovieCodec codec = MovieCodec::H264;
    int crf = 20;                     // quality (x264: 0-51, lower is better; vp9: 0-63)
    std::string preset = "veryfast";  // x264 speed preset: "ultrafast" ... "veryslow"
    int threads = 0;                  // encoder threads; 0: the encoder chooses
    std::vector<std::string> problems() const;
};

class MovieEncoder {
  public:
    // Opens the file and writes the header. Throws InputError (bad parameters, no encoder,
    // cannot open the file).
    explicit MovieEncoder(const MovieParams& params);
    ~MovieEncoder();
    MovieEncoder(const MovieEncoder&) = delete;
    MovieEncoder& operator=(const MovieEncoder&) = delete;

    // Appends one frame; its size must be the movie's.
    void add(const Image& image);
    // Flushes, writes the trailer, closes the file. Idempotent.
    void finish();

    long frames() const;
    // Encoder actually used, e.g. "libx264" or "mpeg4" (the H264 fallback).
    std::string encoder_name() const;
    const MovieParams& params() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace jam::viz
