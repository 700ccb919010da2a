#include "storage/text_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdarg>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/errors.hpp"

namespace jam::io::text {

namespace fs = std::filesystem;

TextOut::TextOut(const std::string& path, bool overwrite) : path_(path) {
    struct stat st {};
    const bool exists = ::stat(path.c_str(), &st) == 0;
    if (exists && !overwrite)
        throw InputError(path + ": file exists (refusing to overwrite it; pass overwrite to "
                                "replace it)");
    if (exists && S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory");
    std::string target = path;
    if (exists && S_ISREG(st.st_mode)) {
        tmp_ = path + ".tmp-" + std::to_string(::getpid());
        target = tmp_;
    }
    if (!exists || !tmp_.empty()) {
        // Exclusive create: no race with another writer of the same name.
        const int fd = ::open(target.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
        if (fd < 0)
            throw InputError(path + ": cannot create file: " + std::strerror(errno));
        f_ = ::fdopen(fd, "w");
        created_ = tmp_.empty();
    } else {
        f_ = std::fopen(target.c_str(), "w");
    }
    if (!f_) throw InputError(path + ": cannot open for writing: " + std::strerror(errno));
}

TextOut::~TextOut() {
    if (!f_) return;
    std::fclose(f_);
    std::error_code ec;
    if (!tmp_.empty()) fs::remove(tmp_, ec);
    if (created_) fs::remove(path_, ec);
}

void TextOut::printf(const char* fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    if (std::vfprintf(f_, fmt, ap) < 0) failed_ = true;
    va_end(ap);
}

void TextOut::put(std::string_view s) {
    if (std::fwrite(s.data(), 1, s.size(), f_) != s.size()) failed_ = true;
}

void TextOut::close() {
    if (!f_) return;
    int err = 0;
    if (std::fflush(f_) != 0 || std::ferror(f_) || failed_) err = errno ? errno : EIO;
    if (!err && !tmp_.empty() && ::fsync(::fileno(f_)) != 0) err = errno;
    std::FILE* f = f_;
    f_ = nullptr;
    if (std::fclose(f) != 0 && !err) err = errno;
    std::error_code ec;
    if (err) {
        if (!tmp_.empty()) fs::remove(tmp_, ec);
        if (created_) fs::remove(path_, ec);
        throw InputError(path_ + ": write failed: " + std::strerror(err));
    }
    if (!tmp_.empty() && std::rename(tmp_.c_str(), path_.c_str()) != 0) {
        err = errno;
        fs::remove(tmp_, ec);
        throw InputError(path_ + ": cannot replace file: " + std::strerror(err));
    }
}

std::string fmt17(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

LineReader::LineReader(const std::string& path) : path_(path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError(path + ": no such file");
    if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open for reading");
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw InputError(path + ": read error");
    data_ = ss.str();
    if (data_.find('\0') != std::string::npos)
        throw InputError(path + ": contains NUL bytes (binary or corrupt file?)");
}

bool LineReader::next(std::string& line) {
    if (pos_ >= data_.size()) return false;
    size_t end = data_.find('\n', pos_);
    if (end == std::string::npos) end = data_.size();
    line.assign(data_, pos_, end - pos_);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos_ = end + 1;
    ++line_no_;
    return true;
}

void LineReader::fail(const std::string& what) const {
    throw InputError(path_ + ":" + std::to_string(line_no_) + ": " + what);
}

std::vector<std::string> split(const std::string& line, bool keep_comment) {
    std::vector<std::string> out;
    std::string cur;
    for (char ch : line) {
        if (ch == '#' && !keep_comment) break;
        if (ch == ' ' || ch == '\t') {
            if (!cur.empty()) out.push_back(std::move(cur));
            cur.clear();
        } else {
            cur += ch;
        }
    }
    if (!cur.empty()) out.push_back(std::move(cur));
    return out;
}

double parse_double(const std::string& tok, const LineReader& where, const char* what) {
    double v = 0;
    const char* b = tok.data();
    const char* e = b + tok.size();
    if (b != e && *b == '+') ++b;
    const auto [p, ec] = std::from_chars(b, e, v);
    if (ec != std::errc() || p != e)
        where.fail(std::string("bad number '") + tok + "' for " + what);
    if (!std::isfinite(v)) where.fail(std::string("non-finite ") + what + " '" + tok + "'");
    return v;
}

long parse_long(const std::string& tok, const LineReader& where, const char* what) {
    long v = 0;
    const char* b = tok.data();
    const char* e = b + tok.size();
    if (b != e && *b == '+') ++b;
    const auto [p, ec] = std::from_chars(b, e, v);
    if (ec != std::errc() || p != e)
        where.fail(std::string("bad integer '") + tok + "' for " + what);
    return v;
}

}  // namespace jam::io::text
