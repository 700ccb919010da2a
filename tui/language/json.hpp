// A small streaming JSON writer for the console's machine-readable reports (`--json`). One
// object per report, on one line, so scripts can read the output line by line. Doubles are
// written with 17 significant digits (round-trip exact); non-finite values become null.
#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace jam::tui {

class JsonWriter {
public:
    explicit JsonWriter(std::ostream& os) : os_(os) {}
    JsonWriter& begin_object();
    JsonWriter& end_object();
    JsonWriter& begin_array();
    JsonWriter& end_array();
    JsonWriter& key(std::string_view k);
    JsonWriter& value(double v);
    JsonWriter& value(long long v);
    JsonWriter& value(long v) { return value(static_cast<long long>(v)); }
    JsonWriter& value(int v) { return value(static_cast<long long>(v)); }
    JsonWriter& value(bool v);
    JsonWriter& value(std::string_view s);
    JsonWriter& value(const char* s) { return value(std::string_view(s)); }
    JsonWriter& null();
    template <class V>
    JsonWriter& field(std::string_view k, const V& v) {
        key(k);
        return value(v);
    }

    static std::string escape(std::string_view s);

private:
    void separate();
    std::ostream& os_;
    std::vector<bool> first_;  // per open container: no element written yet
    bool after_key_ = false;
};

}  // namespace jam::tui
