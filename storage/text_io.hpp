// Shared plumbing for the text formats (LAMMPS, XYZ, CSV). Internal to jam_io.
//
// TextOut never overwrites an existing file unless asked: a new file is opened exclusively and
// removed again if writing fails; an existing regular file (overwrite = true) is replaced
// through a temporary in the same directory, so a failed export keeps the old content; a
// non-regular target (a device such as /dev/full, a FIFO) is written directly. close() checks
// every write, so a full disk is an InputError naming the file.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace jam::io::text {

class TextOut {
public:
    TextOut(const std::string& path, bool overwrite);
    ~TextOut();  // abandons (and removes a partial new file) unless close() succeeded
    TextOut(const TextOut&) = delete;
    TextOut& operator=(const TextOut&) = delete;

    void printf(const char* fmt, ...) __attribute__((format(printf, 2, 3)));
    void put(std::string_view s);
    // Flushes, syncs and closes; throws InputError if anything failed.
    void close();
    const std::string& path() const { return path_; }

private:
    std::string path_, tmp_;
    std::FILE* f_ = nullptr;
    bool created_ = false, failed_ = false;
};

// "%.17g": the shortest printf form that always reads back to the same double.
std::string fmt17(double v);

// Line-oriented reader with 1-based line numbers for messages "file:line: problem".
class LineReader {
public:
    explicit LineReader(const std::string& path);
    bool next(std::string& line);  // false at end of file
    long line_no() const { return line_no_; }
    const std::string& path() const { return path_; }
    [[noreturn]] void fail(const std::string& what) const;

private:
    std::string path_, data_;
    size_t pos_ = 0;
    long line_no_ = 0;
};

// Whitespace tokens of a line (a '#' starts a comment unless keep_comment).
std::vector<std::string> split(const std::string& line, bool keep_comment = false);
// Full-token number parsers: reject trailing junk, overflow and non-finite values.
double parse_double(const std::string& tok, const LineReader& where, const char* what);
long parse_long(const std::string& tok, const LineReader& where, const char* what);

}  // namespace jam::io::text
