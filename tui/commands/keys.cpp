#include "tui/commands/keys.hpp"

#include "viz/style_keys.hpp"

namespace jam::tui::keys {

using T = ValueType;

ValueSpec num(std::string name, std::string def, std::string doc, double lo, double hi,
              bool lo_open) {
    ValueSpec v;
    v.name = std::move(name);
    v.type = T::Double;
    v.default_text = std::move(def);
    v.doc = std::move(doc);
    v.min = lo;
    v.max = hi;
    v.min_open = lo_open;
    return v;
}

ValueSpec pos(std::string name, std::string def, std::string doc) {
    return num(std::move(name), std::move(def), std::move(doc), 0, kInf, true);
}

ValueSpec integer(std::string name, std::string def, std::string doc, double lo, double hi) {
    ValueSpec v = num(std::move(name), std::move(def), std::move(doc), lo, hi);
    v.type = T::Int;
    return v;
}

ValueSpec word(std::string name, T type, std::string def, std::string doc,
               std::vector<std::string> choices) {
    ValueSpec v;
    v.name = std::move(name);
    v.type = type;
    v.default_text = std::move(def);
    v.doc = std::move(doc);
    v.choices = std::move(choices);
    return v;
}

ValueSpec enumeration(std::string name, std::string def, std::string doc,
                      std::vector<std::string> choices) {
    return word(std::move(name), T::Enum, std::move(def), std::move(doc), std::move(choices));
}

ValueSpec required(ValueSpec v) {
    v.required = true;
    return v;
}

ValueSpec rest(ValueSpec v) {
    v.rest = true;
    return v;
}

ValueSpec file_arg(std::string doc, std::vector<std::string> keywords) {
    return required(word("FILE", T::Path, "", std::move(doc), std::move(keywords)));
}

FlagSpec json_flag() { return {"json", "print the result as one JSON object"}; }
FlagSpec force_flag() { return {"force", "overwrite an existing file"}; }

ValueSpec to_value_spec(const KeySpec& k) {
    ValueSpec v;
    v.name = k.name;
    switch (k.type) {
        case KeyType::Double: v.type = T::Double; break;
        case KeyType::Int: v.type = T::Int; break;
        case KeyType::String: v.type = T::String; break;
        case KeyType::Path: v.type = T::Path; break;
        case KeyType::Enum: v.type = T::Enum; break;
        case KeyType::Bool: v.type = T::Bool; break;
    }
    v.default_text = k.default_text;
    v.doc = k.doc;
    v.min = k.min;
    v.max = k.max;
    v.min_open = k.min_open;
    v.required = k.required;
    v.choices = k.choices;
    return v;
}

std::vector<ValueSpec> to_value_specs(const std::vector<KeySpec>& table) {
    std::vector<ValueSpec> out;
    for (const KeySpec& k : table) out.push_back(to_value_spec(k));
    return out;
}

std::vector<ValueSpec> fire_keys() { return to_value_specs(minimize_keys()); }

std::vector<ValueSpec> checkpoint_keys(const char* every_default, const std::string& run) {
    return {
        word("checkpoint", T::Path, "", "write a checkpoint here every checkpoint_every steps"),
        integer("checkpoint_every", every_default, "steps between checkpoints", 1),
        word("continue", T::Path, "",
             "resume the " + run +
                 " saved in this checkpoint (exactly; the open run file is cut back to the "
                 "checkpoint and continued)"),
    };
}

std::vector<ValueSpec> style_keys() { return to_value_specs(viz::style_keys()); }

}  // namespace jam::tui::keys
