#include "tui/commands/keys.hpp"

#include "engine/fire.hpp"
#include "tui/outputs/outputs.hpp"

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

std::vector<ValueSpec> fire_keys() {
    return {
        pos("tolerance", "1e-14", "stop when the mean |f_j| is below this (eps/sigma_S)"),
        enumeration("algorithm", "",
                    "FIRE 2.0 (Guenole 2020) with jamscope's step (fire2) or LAMMPS' min_style "
                    "fire step (lammps), or Bitzek 2006 (default: the `set algorithm` value)",
                    FireParams::algorithms()),
        enumeration("stabilize", "none",
                    "shear: relax the box strain too, removing residual sigma_xy "
                    "(Dagois-Bohy 2012)",
                    {"none", "shear"}),
        pos("pressure", "", "relax the box area at constant pressure P0 (eps/sigma_S^2)"),
        integer("max_iterations", "20000000", "give up after this many FIRE iterations", 1),
        enumeration("minimizer", "", "fire+newton or fire (default: the `set minimizer` value)",
                    {"fire+newton", "fire"}),
    };
}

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

std::vector<ValueSpec> style_keys() {
    return {integer("width", "800", "image width in pixels", 16, 4096),
            integer("height", "800", "image height in pixels", 16, 4096),
            enumeration("color", "species",
                        "disk colouring (species: small and large; pressure: p_i; z: contacts; "
                        "fixed: one colour for every disk; rigid: rigid clusters; d2min, "
                        "nonaffine: against the previous frame); the picture's key says which",
                        [] {
                            std::vector<std::string> words;
                            for (const Coloring& k : coloring_table()) words.push_back(k.name);
                            return words;
                        }()),
            word("contacts", T::Bool, "off", "draw the contact network"),
            word("forces", T::Bool, "on",
                 "draw force chains (width ~ f/<f>); not given: on, except over the rigid, "
                 "d2min and nonaffine colourings, which they would hide"),
            word("rattlers", T::Bool, "on", "draw rattlers (grey)"),
            word("overlay", T::Bool, "on", "HUD and stress-strain panel"),
            word("images", T::Bool, "on", "periodic images (seamless picture)"),
            integer("zoom", "-1", "centre on this particle (-1: the whole box)", -1, 1e9),
            pos("zoom_width", "6", "half-width of the zoomed view (sigma_S)")};
}

}  // namespace jam::tui::keys
