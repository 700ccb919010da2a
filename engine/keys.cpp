#include "engine/keys.hpp"

#include "engine/fire.hpp"

namespace jam {

namespace key {

namespace {
using T = KeyType;
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

KeySpec num(std::string name, std::string def, std::string doc, double lo, double hi,
            bool lo_open) {
    KeySpec v;
    v.name = std::move(name);
    v.type = T::Double;
    v.default_text = std::move(def);
    v.doc = std::move(doc);
    v.min = lo;
    v.max = hi;
    v.min_open = lo_open;
    return v;
}

KeySpec pos(std::string name, std::string def, std::string doc) {  // > 0
    return num(std::move(name), std::move(def), std::move(doc), 0, kInf, true);
}

KeySpec integer(std::string name, std::string def, std::string doc, double lo, double hi) {
    KeySpec v = num(std::move(name), std::move(def), std::move(doc), lo, hi);
    v.type = T::Int;
    return v;
}

KeySpec word(std::string name, KeyType type, std::string def, std::string doc,
             std::vector<std::string> choices) {
    KeySpec v;
    v.name = std::move(name);
    v.type = type;
    v.default_text = std::move(def);
    v.doc = std::move(doc);
    v.choices = std::move(choices);
    return v;
}

KeySpec enumeration(std::string name, std::string def, std::string doc,
                    std::vector<std::string> choices) {
    return word(std::move(name), T::Enum, std::move(def), std::move(doc), std::move(choices));
}

KeySpec required(KeySpec v) {
    v.required = true;
    return v;
}

}  // namespace key

namespace {

using T = KeyType;
using key::enumeration, key::integer, key::num, key::pos, key::required, key::word;

// The decompression keys of train and jam; train adds dphi_up in front.
std::vector<KeySpec> decompression_keys() {
    return {
        pos("dphi_down", "1e-4", "decompression step while U > u_fine"),
        pos("dphi_fine", "1e-6", "decompression step once U < u_fine"),
        pos("u_fine", "1e-8", "energy per particle below which fine steps start (eps)"),
        pos("u_jam", "1e-16", "phi_J0 is the first phi with U below this (eps)"),
        enumeration("stabilize", "shear", "shear-stabilised relaxation at every step",
                    {"shear", "none"}),
        integer("frame_every", "0", "emit a frame every k steps (0: end points only)", 0),
    };
}

}  // namespace

const KeySpec* find_key(const std::vector<KeySpec>& table, const std::string& name) {
    for (const KeySpec& k : table)
        if (k.name == name) return &k;
    return nullptr;
}

std::vector<KeySpec> packing_keys() {
    return {integer("n", "1156",
                    "number of disks (the box side must be at least twice the largest "
                    "diameter: n >= 6 at phi = 0.84)",
                    6, 1e7),
            num("phi", "0.8395", "packing fraction", 0, 4, true),
            integer("seed", "1", "random seed (same seed, same packing)", 0, 9.0e18),
            num("ratio", "1.4", "diameter ratio sigma_L / sigma_S", 1, 100),
            num("large_fraction", "0.5", "fraction of large disks", 0, 1),
            pos("aspect", "1", "box aspect ratio L_y / L_x")};
}

std::vector<KeySpec> minimize_keys() {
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

std::vector<KeySpec> shear_keys() {
    return {
        pos("to", "", "applied strain of the run (required unless cyclic)"),
        pos("dgamma", "", "constant strain step (default: the paper's log-spaced schedule)"),
        pos("dgamma_first", "1e-7", "first strain point of the log schedule (paper: 1e-7, 1e-9)"),
        pos("gamma_switch", "1e-3", "end of the log-spaced part"),
        pos("dgamma_max", "1e-3", "constant step after gamma_switch"),
        integer("per_decade", "10", "log-spaced strain points per decade", 1, 1000),
        pos("amplitude", "", "cyclic shear: strain amplitude (0 -> +A -> -A -> 0)"),
        integer("cycles", "1", "cyclic shear: number of cycles", 1, 1e6),
        pos("pressure", "", "constant-pressure AQS at P0 (box area relaxed)"),
        integer("frame_every", "1", "emit a frame every k steps (observables every step)", 1),
    };
}

std::vector<KeySpec> train_keys() {
    std::vector<KeySpec> keys = {num("phimax", "1.2", "training depth phi_MAX", 0, 4, true),
                                 pos("dphi_up", "1e-4", "compression step in phi")};
    for (KeySpec& k : decompression_keys()) keys.push_back(std::move(k));
    return keys;
}

std::vector<KeySpec> jam_keys() { return decompression_keys(); }

std::vector<KeySpec> prepare_keys() {
    return {required(num("dphi", "", "phi - phi_J0; negative: below jamming", -0.5, 0.5)),
            enumeration("stabilize", "shear", "shear-stabilised relaxation", {"shear", "none"})};
}

std::vector<KeySpec> phij_keys() {
    return {pos("dphi", "1e-4", "coarse step in phi"),
            pos("dphi_fine", "1e-6", "fine step near the transition"),
            pos("u_fine", "1e-8", "energy per particle that starts fine steps"),
            pos("u_jam", "1e-16", "jamming threshold on U per particle")};
}

std::vector<KeySpec> rigidity_keys() {
    return {num("min_force", "1e-10",
                "leave out contacts with force <= this (eps/sigma_S; 0: every overlap)", 0)};
}

std::vector<KeySpec> d2min_keys() {
    return {integer("from", "", "reference frame (default: the one before `to`)", 0, 1e12),
            integer("to", "", "deformed frame (default: the current frame)", 0, 1e12),
            pos("radius", "2.5", "neighbourhood radius (sigma_S)"),
            integer("top", "10", "list the disks with the largest D2_min", 0, 1e6)};
}

std::vector<KeySpec> force_keys() {
    return {integer("bins", "20", "histogram bins", 1, 10000),
            num("max_ratio", "0", "histogram range in f/<f> (0: up to the largest)", 0)};
}

std::vector<KeySpec> picture_keys(const std::vector<std::string>& colorings) {
    return {integer("width", "800", "image width in pixels", 16, 4096),
            integer("height", "800", "image height in pixels", 16, 4096),
            enumeration("color", "species",
                        "disk colouring (species: small and large; pressure: p_i; z: contacts; "
                        "fixed: one colour for every disk; rigid: rigid clusters; d2min, "
                        "nonaffine: against the previous frame); the picture's key says which",
                        colorings),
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

}  // namespace jam
