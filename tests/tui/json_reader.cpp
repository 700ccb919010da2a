#include "json_reader.hpp"

#include <cctype>
#include <cstdlib>

namespace jam::tui::test {

namespace {

struct P {
    const std::string& s;
    size_t i = 0;
    [[noreturn]] void fail(const char* what) {
        throw std::runtime_error(std::string("json: ") + what + " at offset " + std::to_string(i));
    }
    void ws() {
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    }
    bool lit(const char* w) {
        const std::string t(w);
        if (s.compare(i, t.size(), t) == 0) {
            i += t.size();
            return true;
        }
        return false;
    }
    std::string str() {
        if (s[i] != '"') fail("expected string");
        ++i;
        std::string out;
        while (i < s.size() && s[i] != '"') {
            if (s[i] == '\\') {
                ++i;
                if (i >= s.size()) fail("bad escape");
                const char e = s[i];
                if (e == 'n') out += '\n';
                else if (e == 't') out += '\t';
                else if (e == 'r') out += '\r';
                else if (e == 'u') {
                    out += static_cast<char>(std::strtol(s.substr(i + 1, 4).c_str(), nullptr, 16));
                    i += 4;
                } else out += e;
                ++i;
            } else {
                out += s[i++];
            }
        }
        if (i >= s.size()) fail("unterminated string");
        ++i;
        return out;
    }
    Json value() {
        ws();
        if (i >= s.size()) fail("unexpected end");
        Json j;
        const char c = s[i];
        if (c == '{') {
            j.kind = Json::Kind::Object;
            ++i;
            ws();
            if (s[i] == '}') return ++i, j;
            for (;;) {
                ws();
                const std::string k = str();
                ws();
                if (s[i++] != ':') fail("expected ':'");
                j.object[k] = value();
                ws();
                if (s[i] == ',') { ++i; continue; }
                if (s[i] == '}') { ++i; return j; }
                fail("expected ',' or '}'");
            }
        }
        if (c == '[') {
            j.kind = Json::Kind::Array;
            ++i;
            ws();
            if (s[i] == ']') return ++i, j;
            for (;;) {
                j.array.push_back(value());
                ws();
                if (s[i] == ',') { ++i; continue; }
                if (s[i] == ']') { ++i; return j; }
                fail("expected ',' or ']'");
            }
        }
        if (c == '"') {
            j.kind = Json::Kind::String;
            j.string = str();
            return j;
        }
        if (lit("true")) return j.kind = Json::Kind::Bool, j.boolean = true, j;
        if (lit("false")) return j.kind = Json::Kind::Bool, j;
        if (lit("null")) return j;
        char* end = nullptr;
        j.number = std::strtod(s.c_str() + i, &end);
        if (end == s.c_str() + i) fail("unexpected character");
        i = static_cast<size_t>(end - s.c_str());
        j.kind = Json::Kind::Number;
        return j;
    }
};

}  // namespace

Json parse_json(const std::string& text) {
    P p{text};
    Json j = p.value();
    p.ws();
    if (p.i != text.size()) p.fail("trailing characters");
    return j;
}

}  // namespace jam::tui::test
