// Report: what a command prints, written once. Named values (numbers with their units, words,
// lists, nested reports) in the order the JSON form lists them, and a text layout that refers
// to them by name, so the text and the JSON form of a report cannot drift apart.
//
//   Report r;
//   r.add("g", res.g).add("bulk", res.bulk).add("n_rattlers", res.n_rattlers);
//   r.text("modulus: G = {g}, K = {bulk}; {n_rattlers} rattlers\n");
//   print(r.render(json));   // the text, or {"g":...,"bulk":...,"n_rattlers":...}
//
// In the layout, {name} is the value's text form: a number as format_number writes it (10
// significant digits), an integer in full, a word as it is; a list or nested report has none.
// Values the text names but the JSON does not carry are notes (note()). JSON writes doubles
// round-trip exact (json.hpp).
#pragma once

#include <concepts>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/math.hpp"

namespace jam::tui {

class JsonWriter;

// A double as the console's text prints it: 10 significant digits, -0 as 0.
std::string format_number(double v);

class Report {
public:
    struct Field;
    // One value: a number, an integer, a truth value, a word, a list, or an object.
    struct Value {
        enum class Kind { Double, Integer, Bool, String, List, Object } kind = Kind::Double;
        double number = 0;
        long long integer = 0;
        bool boolean = false;
        std::string text;  // String: the word
        std::string unit;  // what row() prints after a number
        std::vector<Value> items;                           // List
        std::vector<Field> fields;  // Object
    };
    // A named value of an object. Not std::pair: a pair may not be instantiated with the
    // incomplete Value inside Value's own definition (clang refuses; GCC lets it pass).
    struct Field {
        std::string name;
        Value value;
    };

    // ---- values (JSON fields, in this order) ----
    Report& add(std::string_view name, double v, std::string_view unit = "");
    template <std::integral I>
        requires(!std::same_as<I, bool>)
    Report& add(std::string_view name, I v, std::string_view unit = "") {
        return add_integer(name, static_cast<long long>(v), unit);
    }
    Report& add(std::string_view name, bool v);
    Report& add(std::string_view name, std::string_view v);
    Report& add(std::string_view name, const char* v) { return add(name, std::string_view(v)); }
    Report& add(std::string_view name, const std::string& v) {
        return add(name, std::string_view(v));
    }
    Report& add(std::string_view name, const std::vector<double>& v);
    Report& add(std::string_view name, const std::vector<int>& v);
    Report& add(std::string_view name, const Report& object);
    Report& add(std::string_view name, const std::vector<Report>& objects);
    Report& add(std::string_view name, const Mat2& m);  // [[xx, xy], [yx, yy]]
    Report& add(std::string_view name, const Vec2& v);  // [x, y]
    // Pairs (i, j) as a list of two-element lists.
    Report& add(std::string_view name, const std::vector<std::pair<int, int>>& pairs);
    // Every value of `other`, appended (a shared block such as the observables of a frame).
    Report& merge(const Report& other);

    // ---- text ----
    // Appends `layout` to the text form, {name} replaced by the value's (or note's) text.
    Report& text(std::string_view layout);
    // The text form of `other` appended as it is (an item of a list, laid out in its turn).
    Report& text_from(const Report& other);
    // A text-only value for the layout.
    Report& note(std::string_view name, std::string text);
    // A row "  NAME         VALUE  UNIT" of the value `name` (a word that is empty prints '-').
    Report& row(std::string_view name);
    // A row of text the JSON form does not carry.
    Report& row(std::string_view label, const std::string& value, std::string_view unit);

    // ---- output ----
    std::string json() const;       // one object, one line, no newline
    std::string str() const;        // the text form
    std::string render(bool as_json) const { return as_json ? json() : str(); }
    bool has(std::string_view name) const;
    // The text form of a value or note ("" if there is none).
    std::string text_of(std::string_view name) const;

private:
    Report& add_integer(std::string_view name, long long v, std::string_view unit);
    Report& push(std::string_view name, Value v);
    const Value* find(std::string_view name) const;

    std::vector<Field> fields_;
    std::vector<std::pair<std::string, std::string>> notes_;
    std::string text_;
};

}  // namespace jam::tui
