#include "tui/commands/keys.hpp"

#include "viz/style_keys.hpp"

namespace jam::tui::keys {

using T = ValueType;

ValueSpec num(std::string name, std::string def, std::string doc, double lo, double hi,
              bool lo_open) {
    return key::num(std::move(name), std::move(def), std::move(doc), lo, hi, lo_open);
}

ValueSpec pos(std::string name, std::string def, std::string doc) {
    return key::pos(std::move(name), std::move(def), std::move(doc));
}

ValueSpec integer(std::string name, std::string def, std::string doc, double lo, double hi) {
    return key::integer(std::move(name), std::move(def), std::move(doc), lo, hi);
}

ValueSpec word(std::string name, T type, std::string def, std::string doc,
               std::vector<std::string> choices) {
    return key::word(std::move(name), type, std::move(def), std::move(doc), std::move(choices));
}

ValueSpec enumeration(std::string name, std::string def, std::string doc,
                      std::vector<std::string> choices) {
    return key::enumeration(std::move(name), std::move(def), std::move(doc), std::move(choices));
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

ValueSpec to_value_spec(const KeySpec& k) { return ValueSpec(k); }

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
