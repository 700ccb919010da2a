// Image: an RGBA8 picture read back from the renderer, rows top to bottom (the GL read-back is
// flipped once, in Painter::read). A plain comparable value.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace jam::viz {

struct Rgba {
    std::uint8_t r = 0, g = 0, b = 0, a = 255;
    bool operator==(const Rgba&) const = default;
};

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // 4 * width * height bytes, row 0 = top

    Image() = default;
    Image(int w, int h, Rgba fill = {});
    Rgba at(int x, int y) const {
        const std::uint8_t* p = &rgba[4 * (static_cast<std::size_t>(y) * width + x)];
        return {p[0], p[1], p[2], p[3]};
    }
    void set(int x, int y, Rgba c);
    bool operator==(const Image&) const = default;
};

// Largest image the renderer accepts (4K UHD fits: 3840 x 2160).
constexpr int kMaxImageSide = 4096;

// Writes an 8-bit RGBA PNG (libpng). Throws InputError naming the path on failure.
void write_png(const Image& img, const std::string& path);
// Writes a baseline JPEG (stb_image_write, quality 0-100), alpha composited onto white.
void write_jpeg(const Image& img, const std::string& path, int quality = 92);
// The picture format a file name asks for: "png" (.png) or "jpeg" (.jpg, .jpeg), any case.
// Throws InputError naming the extensions it takes for anything else.
std::string image_format_from_path(const std::string& path, const std::string& what);
// write_png or write_jpeg, by image_format_from_path.
void write_image(const Image& img, const std::string& path);
// Reads any PNG libpng understands, converted to RGBA8.
Image read_png(const std::string& path);

// Path of frame `index` of a numbered sequence. `pattern` is either a printf pattern with one
// integer conversion ("out/frame_%05d.png") or a prefix, which gets "_%06d.png" appended.
std::string sequence_path(const std::string& pattern, long index);

}  // namespace jam::viz
