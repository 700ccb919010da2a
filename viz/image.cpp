#include "viz/image.hpp"

#include <png.h>
#include <stb/stb_image_write.h>

#include <cctype>
#include <cstdio>
#include <memory>

#include "engine/errors.hpp"

namespace jam::viz {

Image::Image(int w, int h, Rgba fill) : width(w), height(h), rgba(4 * std::size_t(w) * h) {
    for (std::size_t i = 0; i < rgba.size(); i += 4) {
        rgba[i] = fill.r;
        rgba[i + 1] = fill.g;
        rgba[i + 2] = fill.b;
        rgba[i + 3] = fill.a;
    }
}

void Image::set(int x, int y, Rgba c) {
    std::uint8_t* p = &rgba[4 * (static_cast<std::size_t>(y) * width + x)];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
    p[3] = c.a;
}

namespace {
struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;
}  // namespace

void write_png(const Image& img, const std::string& path) {
    if (img.width <= 0 || img.height <= 0 || img.rgba.size() != 4u * img.width * img.height)
        throw InputError("write_png: empty or inconsistent image for '" + path + "'");
    File f(std::fopen(path.c_str(), "wb"));
    if (!f) throw InputError("cannot open '" + path + "' for writing");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        throw InputError("libpng: out of memory writing '" + path + "'");
    }
    // libpng reports errors by longjmp; no C++ object with a destructor lives in this frame
    // between setjmp and the calls that may jump.
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        throw InputError("libpng failed writing '" + path + "'");
    }
    png_init_io(png, f.get());
    // Fast compression: frames are written at movie rates, and level 3 is much faster than the
    // default for slightly larger files.
    png_set_compression_level(png, 3);
    png_set_IHDR(png, info, img.width, img.height, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_write_info(png, info);
    for (int y = 0; y < img.height; ++y)
        png_write_row(png, img.rgba.data() + 4 * std::size_t(y) * img.width);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    if (std::fflush(f.get()) != 0) throw InputError("error writing '" + path + "'");
}

void write_jpeg(const Image& img, const std::string& path, int quality) {
    if (img.width <= 0 || img.height <= 0 || img.rgba.size() != 4u * img.width * img.height)
        throw InputError("write_jpeg: empty or inconsistent image for '" + path + "'");
    std::vector<std::uint8_t> rgb(3 * std::size_t(img.width) * img.height);
    for (std::size_t i = 0, o = 0; i < img.rgba.size(); i += 4, o += 3) {
        const unsigned a = img.rgba[i + 3];
        for (int k = 0; k < 3; ++k)
            rgb[o + k] = static_cast<std::uint8_t>((img.rgba[i + k] * a + 255u * (255u - a)) / 255u);
    }
    if (!stbi_write_jpg(path.c_str(), img.width, img.height, 3, rgb.data(), quality))
        throw InputError("cannot write JPEG '" + path + "'");
}

std::string image_format_from_path(const std::string& path, const std::string& what) {
    const auto dot = path.find_last_of('.');
    std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
    for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (ext == "png") return "png";
    if (ext == "jpg" || ext == "jpeg") return "jpeg";
    throw InputError(what + ": '" + path + "' is not a picture file name (.png, or .jpg / .jpeg)");
}

void write_image(const Image& img, const std::string& path) {
    if (image_format_from_path(path, "write") == "jpeg") write_jpeg(img, path);
    else write_png(img, path);
}

Image read_png(const std::string& path) {
    png_image pi{};
    pi.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&pi, path.c_str()))
        throw InputError("cannot read PNG '" + path + "': " + pi.message);
    pi.format = PNG_FORMAT_RGBA;
    Image img;
    img.width = static_cast<int>(pi.width);
    img.height = static_cast<int>(pi.height);
    img.rgba.resize(PNG_IMAGE_SIZE(pi));
    if (!png_image_finish_read(&pi, nullptr, img.rgba.data(), 0, nullptr))
        throw InputError("cannot decode PNG '" + path + "': " + pi.message);
    return img;
}

std::string sequence_path(const std::string& pattern, long index) {
    const auto pct = pattern.find('%');
    const bool has_conv = pct != std::string::npos;
    if (has_conv) {
        // Exactly one integer conversion: "%d" or "%0Nd" (the pattern becomes a format string).
        std::size_t k = pct + 1;
        while (k < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[k]))) ++k;
        if (k >= pattern.size() || pattern[k] != 'd' || pattern.find('%', k) != std::string::npos)
            throw InputError("image sequence pattern '" + pattern +
                             "' needs exactly one %d or %0Nd conversion");
    }
    const std::string fmt = has_conv ? pattern : pattern + "_%06ld.png";
    char buf[4096];
    int n = 0;
    if (has_conv) {
        // The caller's pattern uses an int conversion (%d, %05d).
        n = std::snprintf(buf, sizeof buf, fmt.c_str(), static_cast<int>(index));
    } else {
        n = std::snprintf(buf, sizeof buf, fmt.c_str(), index);
    }
    if (n < 0 || n >= static_cast<int>(sizeof buf))
        throw InputError("bad image sequence pattern '" + pattern + "'");
    return buf;
}

}  // namespace jam::viz
