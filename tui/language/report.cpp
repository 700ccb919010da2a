#include "tui/language/report.hpp"

#include <cstdio>
#include <sstream>

#include "engine/errors.hpp"
#include "tui/language/json.hpp"

namespace jam::tui {

std::string format_number(double v) {
    if (v == 0) v = 0;  // -0 (a sum of tiny negative terms) prints as 0
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

namespace {

using Value = Report::Value;
using Kind = Value::Kind;

Value number(double v) {
    Value x;
    x.kind = Kind::Double;
    x.number = v;
    return x;
}

Value integer(long long v) {
    Value x;
    x.kind = Kind::Integer;
    x.integer = v;
    return x;
}

Value list(std::vector<Value> items) {
    Value x;
    x.kind = Kind::List;
    x.items = std::move(items);
    return x;
}

void write(JsonWriter& w, const Value& v) {
    switch (v.kind) {
        case Kind::Double: w.value(v.number); break;
        case Kind::Integer: w.value(v.integer); break;
        case Kind::Bool: w.value(v.boolean); break;
        case Kind::String: w.value(v.text); break;
        case Kind::List:
            w.begin_array();
            for (const Value& x : v.items) write(w, x);
            w.end_array();
            break;
        case Kind::Object:
            w.begin_object();
            for (const auto& [k, x] : v.fields) {
                w.key(k);
                write(w, x);
            }
            w.end_object();
            break;
    }
}

std::string text_form(const Value& v) {
    switch (v.kind) {
        case Kind::Double: return format_number(v.number);
        case Kind::Integer: return std::to_string(v.integer);
        case Kind::Bool: return v.boolean ? "1" : "0";
        case Kind::String: return v.text;
        case Kind::List:
        case Kind::Object: return "";
    }
    return "";
}

}  // namespace

Report& Report::push(std::string_view name, Value v) {
    fields_.push_back(Field{std::string(name), std::move(v)});
    return *this;
}

Report& Report::add(std::string_view name, double v, std::string_view unit) {
    Value x = number(v + 0.0);  // + 0.0: -0 (e.g. a pressure of no contacts) reads as 0
    x.unit = unit;
    return push(name, std::move(x));
}

Report& Report::add_integer(std::string_view name, long long v, std::string_view unit) {
    Value x = integer(v);
    x.unit = unit;
    return push(name, std::move(x));
}

Report& Report::add(std::string_view name, bool v) {
    Value x;
    x.kind = Kind::Bool;
    x.boolean = v;
    return push(name, std::move(x));
}

Report& Report::add(std::string_view name, std::string_view v) {
    Value x;
    x.kind = Kind::String;
    x.text = v;
    return push(name, std::move(x));
}

Report& Report::add(std::string_view name, const std::vector<double>& v) {
    std::vector<Value> items;
    for (double d : v) items.push_back(number(d));
    return push(name, list(std::move(items)));
}

Report& Report::add(std::string_view name, const std::vector<int>& v) {
    std::vector<Value> items;
    for (int k : v) items.push_back(integer(k));
    return push(name, list(std::move(items)));
}

Report& Report::add(std::string_view name, const Report& object) {
    Value x;
    x.kind = Kind::Object;
    x.fields = object.fields_;
    return push(name, std::move(x));
}

Report& Report::add(std::string_view name, const std::vector<Report>& objects) {
    std::vector<Value> items;
    for (const Report& r : objects) {
        Value x;
        x.kind = Kind::Object;
        x.fields = r.fields_;
        items.push_back(std::move(x));
    }
    return push(name, list(std::move(items)));
}

Report& Report::add(std::string_view name, const Mat2& m) {
    std::vector<Value> rows;
    for (int a = 0; a < 2; ++a) rows.push_back(list({number(m(a, 0)), number(m(a, 1))}));
    return push(name, list(std::move(rows)));
}

Report& Report::add(std::string_view name, const Vec2& v) {
    return push(name, list({number(v.x()), number(v.y())}));
}

Report& Report::add(std::string_view name, const std::vector<std::pair<int, int>>& pairs) {
    std::vector<Value> items;
    for (const auto& [i, j] : pairs) items.push_back(list({integer(i), integer(j)}));
    return push(name, list(std::move(items)));
}

Report& Report::merge(const Report& other) {
    fields_.insert(fields_.end(), other.fields_.begin(), other.fields_.end());
    notes_.insert(notes_.end(), other.notes_.begin(), other.notes_.end());
    text_ += other.text_;
    return *this;
}

Report& Report::note(std::string_view name, std::string text) {
    notes_.emplace_back(std::string(name), std::move(text));
    return *this;
}

const Report::Value* Report::find(std::string_view name) const {
    for (const auto& [k, v] : fields_)
        if (k == name) return &v;
    return nullptr;
}

bool Report::has(std::string_view name) const {
    if (find(name)) return true;
    for (const auto& [k, t] : notes_)
        if (k == name) return true;
    return false;
}

std::string Report::text_of(std::string_view name) const {
    for (const auto& [k, t] : notes_)
        if (k == name) return t;
    const Value* v = find(name);
    return v ? text_form(*v) : "";
}

Report& Report::text(std::string_view layout) {
    for (size_t i = 0; i < layout.size(); ++i) {
        if (layout[i] != '{') {
            text_ += layout[i];
            continue;
        }
        const size_t end = layout.find('}', i);
        JAM_ASSERT(end != std::string_view::npos, "Report::text: '{' without '}' in the layout");
        const std::string_view name = layout.substr(i + 1, end - i - 1);
        JAM_ASSERT(has(name), "Report::text: the layout names a value that was not added "
                              "before it (add it, or note it for the text alone)");
        text_ += text_of(name);
        i = end;
    }
    return *this;
}

Report& Report::text_from(const Report& other) {
    text_ += other.text_;
    return *this;
}

Report& Report::row(std::string_view label, const std::string& value, std::string_view unit) {
    char buf[160];
    const std::string l(label), u(unit);
    std::snprintf(buf, sizeof buf, "  %-13s %s%s%s\n", l.c_str(), value.c_str(),
                  u.empty() ? "" : "  ", u.c_str());
    text_ += buf;
    return *this;
}

Report& Report::row(std::string_view name) {
    const Value* v = find(name);
    JAM_ASSERT(v != nullptr, "Report::row: add the value before its row");
    std::string t = text_form(*v);
    if (v->kind == Kind::String && t.empty()) t = "-";
    return row(name, t, v->unit);
}

std::string Report::json() const {
    std::ostringstream os;
    JsonWriter w(os);
    w.begin_object();
    for (const auto& [k, v] : fields_) {
        w.key(k);
        write(w, v);
    }
    w.end_object();
    return os.str();
}

std::string Report::str() const { return text_; }

}  // namespace jam::tui
