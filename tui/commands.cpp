// The command and parameter tables: the one registry. Each command entry names its executor and
// its value checks, which live beside the other executors of their group (session_*.cpp,
// interpreter.cpp); each parameter entry its assignment. Defaults are the paper's (Kawasaki &
// Miyazaki) unless a comment says otherwise. Users' scripts depend on these names: add, alias,
// but do not rename.
#include "tui/command_table.hpp"

#include <algorithm>

#include "engine/newton.hpp"
#include "tui/interpreter.hpp"
#include "tui/outputs.hpp"
#include "tui/session_internal.hpp"

// The table uses designated initialisers that leave most members at their in-class defaults on
// purpose; GCC's -Wextra would flag every entry.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace jam::tui {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using T = ValueType;

ValueSpec num(std::string name, std::string def, std::string doc, double lo = -kInf,
              double hi = kInf, bool lo_open = false) {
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
ValueSpec pos(std::string name, std::string def, std::string doc) {  // > 0
    return num(std::move(name), std::move(def), std::move(doc), 0, kInf, true);
}
ValueSpec integer(std::string name, std::string def, std::string doc, double lo = -kInf,
                  double hi = kInf) {
    ValueSpec v = num(std::move(name), std::move(def), std::move(doc), lo, hi);
    v.type = T::Int;
    return v;
}
ValueSpec word(std::string name, T type, std::string def, std::string doc,
               std::vector<std::string> choices = {}) {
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
ValueSpec file_arg(std::string doc, std::vector<std::string> keywords = {}) {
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

std::vector<ValueSpec> training_keys() {
    return {
        pos("dphi_up", "1e-4", "compression step in phi"),
        pos("dphi_down", "1e-4", "decompression step while U > u_fine"),
        pos("dphi_fine", "1e-6", "decompression step once U < u_fine"),
        pos("u_fine", "1e-8", "energy per particle below which fine steps start (eps)"),
        pos("u_jam", "1e-16", "phi_J0 is the first phi with U below this (eps)"),
        enumeration("stabilize", "shear", "shear-stabilised relaxation at every step",
                    {"shear", "none"}),
        integer("frame_every", "0", "emit a frame every k steps (0: end points only)", 0),
    };
}

// checkpoint=, checkpoint_every= and continue= of a long protocol (train, shear).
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

std::vector<ValueSpec> schedule_keys() {
    return {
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

}  // namespace

std::vector<CommandSpec> CommandTableBuilder::commands() {
    std::vector<CommandSpec> c;
    auto add = [&](CommandSpec s) { c.push_back(std::move(s)); };

    // ---- state ----
    add({.name = "packing random",
         .summary = "a random binary packing (overlaps allowed; minimise or train next)",
         .keys = {integer("n", "1156",
                          "number of disks (the box side must be at least twice the largest "
                          "diameter: n >= 6 at phi = 0.84)",
                          6, 1e7),
                  num("phi", "0.8395", "packing fraction", 0, 4, true),
                  integer("seed", "1", "random seed (same seed, same packing)", 0, 9.0e18),
                  num("ratio", "1.4", "diameter ratio sigma_L / sigma_S", 1, 100),
                  num("large_fraction", "0.5", "fraction of large disks", 0, 1),
                  pos("aspect", "1", "box aspect ratio L_y / L_x")},
         .example = "packing random n=400 phi=0.84 seed=7",
         .run = &Session::cmd_packing});
    add({.name = "load",
         .summary = "read a configuration (run file frame, checkpoint, LAMMPS data or dump, XYZ)",
         .args = {file_arg("file to read")},
         .keys = {enumeration("format", "auto", "file format (auto: from the extension)",
                              {"auto", "h5", "checkpoint", "lammps", "dump", "xyz"}),
                  integer("frame", "-1",
                          "run files and LAMMPS dumps: frame index (0, 1, ...; -1: the last)", -1,
                          1e12),
                  word("diameters", T::String, "",
                       "LAMMPS: type-to-diameter map, e.g. 1:1.0,2:1.4")},
         .details = "A file saved right after `train` or `jam` holds the phi_J0 state:\n"
                    "loading it lets `prepare` start from it without training again.",
         .example = "load run.h5 frame=10",
         .run = &Session::cmd_load,
         .check = &Session::check_file_format});
    add({.name = "save",
         .summary = "write the current state (run file, checkpoint, LAMMPS data, XYZ, CSV)",
         .args = {file_arg("file to write")},
         .keys = {enumeration("format", "auto", "file format (auto: from the extension)",
                              {"auto", "h5", "checkpoint", "lammps", "xyz", "csv"})},
         .flags = {force_flag()},
         .example = "save jammed.h5",
         .run = &Session::cmd_save,
         .check = &Session::check_file_format});
    add({.name = "export",
         .summary = "write LAMMPS/OVITO (data, dump, contact bonds) or CSV forms",
         .args = {file_arg("file to write")},
         .keys = {enumeration("format", "auto",
                              "auto: .data/.lmp LAMMPS data, .dump dump, .xyz, .csv observables",
                              {"auto", "lammps", "dump", "contacts", "xyz", "csv"})},
         .flags = {force_flag()},
         .example = "export state.dump",
         .run = &Session::cmd_export,
         .check = &Session::check_file_format});

    // ---- protocols ----
    add({.name = "minimize",
         .aliases = {"minimise", "relax"},
         .summary = "relax the current state with FIRE",
         .keys = fire_keys(),
         .flags = {json_flag()},
         .long_running = true,
         .example = "minimize stabilize=shear",
         .run = &Session::cmd_minimize});
    add({.name = "set phi",
         .summary = "affinely rescale to packing fraction VALUE, then minimise",
         .args = {required(num("VALUE", "", "target packing fraction", 0, 4, true))},
         .keys = {enumeration("stabilize", "shear", "shear-stabilised relaxation",
                              {"shear", "none"})},
         .long_running = true,
         .example = "set phi 0.85",
         .run = &Session::cmd_set_phi});
    {
        CommandSpec s{.name = "train",
                      .summary = "mechanical training: compress to phimax, decompress to phi_J0",
                      .long_running = true,
                      .details =
                          "Starts from the current state (usually `packing random` at "
                          "phi = 0.8395) and ends at phi_J0,\nthe first phi on the way "
                          "down with U < u_jam.",
                      .example = "train phimax=1.2"};
        s.keys = training_keys();
        s.keys.insert(s.keys.begin(), num("phimax", "1.2", "training depth phi_MAX", 0, 4, true));
        for (ValueSpec& k : checkpoint_keys("200", "training")) s.keys.push_back(std::move(k));
        s.flags = {json_flag()};
        s.run = &Session::cmd_train;
        s.results = {"phi_j0", "train_steps"};
        add(std::move(s));
    }
    {
        CommandSpec s{.name = "jam",
                      .summary = "find phi_J0 of the current (jammed) state by decompression",
                      .long_running = true,
                      .example = "jam"};
        s.keys = training_keys();
        s.keys.erase(s.keys.begin());  // no compression leg: dphi_up does not apply
        s.flags = {json_flag()};
        s.run = &Session::cmd_jam;
        s.results = {"phi_j0", "train_steps"};
        add(std::move(s));
    }
    add({.name = "prepare",
         .summary = "the state at phi_J0 + dphi (phi_J0 of the last train or jam), relaxed",
         .keys = {required(num("dphi", "", "phi - phi_J0; negative: below jamming", -0.5, 0.5)),
                  enumeration("stabilize", "shear", "shear-stabilised relaxation",
                              {"shear", "none"})},
         .flags = {json_flag()},
         .long_running = true,
         .details = "Starts from the configuration that train/jam found at phi_J0, so repeated "
                    "prepares with\ndifferent dphi all start from the same state.",
         .example = "prepare dphi=1e-3",
         .run = &Session::cmd_prepare});
    {
        CommandSpec s{.name = "shear",
                      .summary = "athermal quasi-static simple shear",
                      .args = {word("MODE", T::Enum, "", "cyclic: oscillatory shear", {"cyclic"})},
                      .long_running = true,
                      .details =
                          "Default schedule (paper): strain points log-spaced from "
                          "dgamma_first up to gamma_switch,\nthen steps of dgamma_max. "
                          "`to` is the applied strain of the run (the paper's gamma), counted\n"
                          "from the state the run starts at; reports, plots and the HUD call "
                          "it `strain`.\n`gamma` is the box strain (the Lees-Edwards offset "
                          "over L_y), which shear-stabilised\nrelaxations also move.",
                      .example = "shear to=1 checkpoint=run.ckpt"};
        s.keys = schedule_keys();
        s.keys.insert(s.keys.begin(),
                      pos("to", "", "applied strain of the run (required unless cyclic)"));
        for (ValueSpec& k : checkpoint_keys("100", "shear run")) s.keys.push_back(std::move(k));
        s.flags = {json_flag(), {"cyclic", "same as the MODE word cyclic"}};
        s.run = &Session::cmd_shear;
        s.check = &Session::check_shear;
        s.results = {"g_slope", "yield_stress", "sigma_xy", "pressure", "gamma", "strain"};
        add(std::move(s));
    }
    add({.name = "phij",
         .summary = "phi_J(gamma) of the current sheared state at fixed strain (Fig. 5a)",
         .keys = {pos("dphi", "1e-4", "coarse step in phi"),
                  pos("dphi_fine", "1e-6", "fine step near the transition"),
                  pos("u_fine", "1e-8", "energy per particle that starts fine steps"),
                  pos("u_jam", "1e-16", "jamming threshold on U per particle")},
         .flags = {json_flag()},
         .long_running = true,
         .run = &Session::cmd_phij,
         .results = {"phi_j_gamma"}});
    add({.name = "modulus",
         .summary = "linear-response shear and bulk moduli from the Hessian",
         .flags = {json_flag()},
         .long_running = true,
         .run = &Session::cmd_modulus,
         .results = {"g", "bulk"}});
    add({.name = "sweep",
         .summary = "ensemble: seeds x phimax x dphi: train, prepare, moduli, shear; mean +- error",
         .keys = {integer("seeds", "4", "replicas (seeds) per point", 1, 100000),
                  integer("seed", "1", "base seed (replica seeds derive from it)", 0, 9.0e18),
                  integer("first_seed", "0", "first seed index (split a sweep across runs)", 0,
                          1e9),
                  integer("n", "256", "disks per replica", 2, 1e7),
                  word("phimax", T::String, "1.2", "comma-separated phi_MAX values"),
                  word("dphi", T::String, "1e-3", "comma-separated phi - phi_J0 values"),
                  word("moduli", T::Bool, "on", "G and K from the Hessian at each state"),
                  num("to", "0", "AQS shear of each state to this strain (0: no shear)", 0),
                  pos("dgamma", "", "sweep shear: constant step (default: paper schedule)"),
                  integer("threads", "0", "worker threads (0: all cores)", 0, 1024),
                  word("phij", T::String, "",
                       "phi_J(gamma) at these comma-separated strains (Fig. 5a)"),
                  pos("phij_phi", "0.843", "the state phi_J(gamma) starts from"),
                  pos("np", "",
                      "shear at constant pressure P0 (to strain `to`) instead of volume (Fig. 5b)"),
                  word("out", T::Path, "",
                       "directory for aggregate.csv, replicas.csv, shear.csv, phij.csv, ..."),
                  word("states", T::Bool, "off",
                       "save each replica's phi_J0 state to OUT/states/phimax-X_seed-K.ckpt "
                       "(`load` it, then `prepare`)"),
                  word("trained", T::Path, "",
                       "start each replica from the phi_J0 state of its seed and phimax in this "
                       "directory (another sweep's OUT/states or OUT/progress) instead of "
                       "training it again; every file is checked first"),
                  word("resume", T::Bool, "off",
                       "continue a sweep cut short in OUT with the same parameters: finished "
                       "replicas are read back, the others go on after their last finished "
                       "stage (each replica's progress is kept in OUT/progress)")},
         .flags = {json_flag()},
         .long_running = true,
         .example = "sweep seeds=8 phimax=0.8415,1.2 dphi=1e-3,1e-2 n=256 out=sweep1",
         .run = &Session::cmd_sweep,
         .results = {"phi_j0"}});

    // ---- reports ----
    add({.name = "show",
         .summary = "observables of the current state (or params, vars, progress, run)",
         .args = {word("WHAT", T::Enum, "state", "what to show",
                       {"state", "params", "vars", "progress", "run", "history"})},
         .flags = {json_flag()},
         .example = "show --json",
         .run = &Session::cmd_show,
         .builtin = &Interpreter::run_show,
         .while_busy = true});
    add({.name = "inspect particle",
         .summary = "one particle: position, diameter, contacts, forces, rattler",
         .args = {required(integer("I", "", "particle index (0-based)", 0))},
         .flags = {json_flag()},
         .run = &Session::cmd_inspect});
    add({.name = "inspect contact",
         .summary = "the contact between particles I and J: overlap, force, branch vector",
         .args = {required(integer("I", "", "first particle", 0)),
                  required(integer("J", "", "second particle", 0))},
         .flags = {json_flag()},
         .run = &Session::cmd_inspect,
         .check = &Session::check_inspect_contact});
    // ---- contact-network analyses (engine/analysis; tui/session_analysis.cpp) ----
    add({.name = "analyze rigidity",
         .summary = "rigid clusters (pebble game): largest cluster, percolation, floppy modes",
         .keys = {num("min_force", "1e-10",
                      "leave out contacts with force <= this (eps/sigma_S; 0: every overlap)", 0)},
         .flags = {json_flag()},
         .details =
             "The current state or frame. Rattlers removed; counted on the fixed periodic box\n"
             "(Ross matroid): floppy_modes excludes the 2 global translations; clusters of\n"
             ">= 3 disks count, and percolate when they wrap the box.",
         .example = "analyze rigidity --json",
         .run = &Session::cmd_analyze});
    add({.name = "analyze d2min",
         .summary = "D2_min (Falk & Langer) and non-affine displacements between two frames",
         .keys = {integer("from", "", "reference frame (default: the one before `to`)", 0, 1e12),
                  integer("to", "", "deformed frame (default: the current frame)", 0, 1e12),
                  pos("radius", "2.5", "neighbourhood radius (sigma_S)"),
                  integer("top", "10", "list the disks with the largest D2_min", 0, 1e6)},
         .flags = {json_flag()},
         .details =
             "Frames are those `frame N` moves through (a loaded run file, or the last run).",
         .example = "analyze d2min from=10 to=11 radius=2.5",
         .run = &Session::cmd_analyze});
    add({.name = "analyze forces",
         .summary = "contact forces: P(f/<f>), tail, strong/weak network, fabric anisotropy",
         .keys = {integer("bins", "20", "histogram bins", 1, 10000),
                  num("max_ratio", "0", "histogram range in f/<f> (0: up to the largest)", 0),
                  word("plot", T::Path, "", "also write the histogram as a PNG"),
                  enumeration("log", "y", "terminal and PNG plot axes", {"none", "y"}),
                  integer("width", "60", "terminal: columns", 10, 1000),
                  integer("height", "12", "terminal: rows", 4, 500)},
         .flags = {json_flag(), force_flag()},
         .example = "analyze forces plot=forces.png",
         .run = &Session::cmd_analyze});
    add({.name = "frame",
         .summary = "move through the frames of the loaded or last run",
         .args = {required(word("WHICH", T::Int, "", "frame index or next|prev|first|last",
                                {"next", "prev", "first", "last"}))},
         .flags = {json_flag()},
         .example = "frame next",
         .run = &Session::cmd_frame});

    // ---- pictures and files ----
    const std::vector<ValueSpec> style = {
        integer("width", "800", "image width in pixels", 16, 4096),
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
             "draw force chains (width ~ f/<f>); not given: on, except over the rigid, d2min "
             "and nonaffine colourings, which they would hide"),
        word("rattlers", T::Bool, "on", "draw rattlers (grey)"),
        word("overlay", T::Bool, "on", "HUD and stress-strain panel"),
        word("images", T::Bool, "on", "periodic images (seamless picture)"),
        integer("zoom", "-1", "centre on this particle (-1: the whole box)", -1, 1e9),
        pos("zoom_width", "6", "half-width of the zoomed view (sigma_S)")};
    add({.name = "render",
         .summary = "render the current state (or frame) to a PNG or JPEG",
         .args = {file_arg("picture file (.png, .jpg)")},
         .keys = style,
         .flags = {force_flag()},
         .example = "render state.png color=pressure",
         .run = &Session::cmd_render,
         .check = &Session::check_render_file});
    {
        CommandSpec s{
            .name = "record",
            .summary = "record a movie of every following run; `record stop` ends it",
            .args = {file_arg("movie file (.mp4, .webm, .gif) or the word stop", {"stop"})},
            .example = "record shear.mp4 fps=25"};
        s.keys = style;
        s.keys.push_back(integer("fps", "25", "frames per second", 1, 240));
        s.keys.push_back(integer("frames", "250",
                                 "frames per shear run (250 at fps=25: a 10 s movie), evenly in "
                                 "applied strain and log-spaced over the schedule's log part; "
                                 "0: every frame",
                                 0, 1e6));
        s.keys.push_back(integer("every", "1", "use every k-th frame instead of a budget", 1));
        s.flags = {force_flag()};
        s.run = &Session::cmd_record;
        s.check = &Session::check_movie_file;
        add(std::move(s));
    }
    add({.name = "dump",
         .summary = "write a run file (H5MD) of every following run; `dump stop` closes it",
         .args = {file_arg("run file (.h5) or the word stop", {"stop"})},
         .keys = {integer("every", "1", "keep every k-th frame (observables always)", 1),
                  word("rigidity", T::Bool, "off",
                       "also a per-frame rigidity series (largest cluster fraction, percolates, "
                       "floppy modes)")},
         .flags = {force_flag()},
         .example = "dump shear.h5",
         .run = &Session::cmd_dump,
         .check = &Session::check_run_file});
    add({.name = "plot",
         .summary = "plot a recorded quantity against the applied strain (terminal, or PNG)",
         .args = {word("Y", T::Enum, "sigma_xy", "quantity",
                       [] {
                           std::vector<std::string> words;
                           for (const PlotQuantity& q : plot_quantities()) words.push_back(q.name);
                           return words;
                       }()),
                  word("FILE", T::Path, "",
                       "picture file, .png or .jpg (default: draw in the terminal)")},
         .keys = {enumeration("log", "none", "logarithmic axes", {"none", "x", "y", "xy"}),
                  integer("width", "72", "terminal: columns", 10, 1000),
                  integer("height", "16", "terminal: rows", 4, 500)},
         .flags = {force_flag()},
         .example = "plot sigma_xy log=xy",
         .run = &Session::cmd_plot,
         .check = &Session::check_plot_file});

    // ---- job control ----
    add({.name = "pause",
         .summary = "pause the running command",
         .run = &Session::cmd_pause,
         .while_busy = true});
    add({.name = "resume",
         .summary = "resume a paused command",
         .run = &Session::cmd_resume,
         .while_busy = true});
    add({.name = "stop",
         .summary = "stop the running command (files stay valid)",
         .run = &Session::cmd_stop,
         .while_busy = true});
    add({.name = "wait",
         .summary = "wait until the running command ends",
         .run = &Session::cmd_wait,
         .while_busy = true});
    add({.name = "status",
         .summary = "what is running, progress and ETA",
         .flags = {json_flag()},
         .run = &Session::cmd_status,
         .while_busy = true});

    // ---- language ----
    add({.name = "set var",
         .summary = "define a variable, used as ${NAME} (also: NAME = VALUE)",
         .args = {required(word("NAME", T::String, "", "variable name")),
                  [] {
                      ValueSpec v = required(word("VALUE", T::String, "", "text (rest of line)"));
                      v.rest = true;
                      return v;
                  }()},
         .example = "set var phimax 1.2",
         .builtin = &Interpreter::run_set_var,
         .check = &Interpreter::check_set_var});
    {
        CommandSpec s{.name = "set",
                      .summary = "set a session parameter (see `show params`)",
                      .example = "set ftol 1e-12"};
        ValueSpec p = required(word("PARAM", T::Enum, "", "parameter name"));
        for (const ValueSpec& q : parameter_table()) p.choices.push_back(q.name);
        s.args = {p, required(word("VALUE", T::String, "", "new value"))};
        s.run = &Session::cmd_set_param;
        add(std::move(s));
    }
    add({.name = "include",
         .summary = "run the commands of another script",
         .args = {file_arg("script")},
         .builtin = &Interpreter::run_include});
    add({.name = "check",
         .summary = "parse a script without running it; one message per mistake",
         .args = {file_arg("script")},
         .builtin = &Interpreter::run_check});
    add({.name = "echo",
         .summary = "print text (after ${VAR} expansion)",
         .args = {[] {
             ValueSpec v = word("TEXT", T::String, "", "words to print");
             v.rest = true;
             return v;
         }()},
         .builtin = &Interpreter::run_echo});
    add({.name = "help",
         .summary = "list commands, or explain one command and its keys",
         .args = {[] {
             ValueSpec v = word("COMMAND", T::String, "", "command or parameter name");
             v.rest = true;
             return v;
         }()},
         .builtin = &Interpreter::run_help});
    add({.name = "demo",
         .summary = "run a demo (default: shear_jamming) into ./jamscope-demo/",
         .args = {word("NAME", T::Enum, "shear_jamming", "which demo",
                       {"shear_jamming", "shear_melting", "teaching", "quick"})},
         .keys = {word("out", T::Path, "jamscope-demo", "output directory"),
                  integer("n", "", "override the number of disks", 16, 1e6)},
         .builtin = &Interpreter::run_demo});
    add({.name = "dashboard",
         .summary = "open the full-screen dashboard (interactive only)",
         .builtin = &Interpreter::run_dashboard});
    add({.name = "quit",
         .aliases = {"exit"},
         .summary = "leave jamscope (stops a running job)",
         .run = &Session::cmd_quit,
         .builtin = &Interpreter::run_quit,
         .while_busy = true});
    return c;
}

namespace {

// What a parameter is part of beyond the session: a run's physics (ParameterSpec::exact or
// codes) and the energy model.
struct Physics {
    double (*exact)(const SessionParams&) = nullptr;
    std::vector<std::string> codes;
    bool energy_model = false;
};

// One entry per parameter: its spec, how `set` stores it and how `show params` reads it back.
ParameterSpec param(ValueSpec v, void (*assign)(SessionParams&, const Value&),
                    std::string (*show)(const SessionParams&), Physics physics = {}) {
    ParameterSpec p;
    static_cast<ValueSpec&>(p) = std::move(v);
    p.assign = assign;
    p.show = show;
    p.exact = physics.exact;
    p.codes = std::move(physics.codes);
    p.energy_model = physics.energy_model;
    return p;
}

std::string on_off(bool b) { return b ? "on" : "off"; }

}  // namespace

double ParameterSpec::number(const SessionParams& s) const {
    if (exact) return exact(s);
    const auto it = std::find(codes.begin(), codes.end(), show(s));
    return it == codes.end() ? -1 : static_cast<double>(it - codes.begin());
}

std::string ParameterSpec::text(double v) const {
    if (codes.empty()) return format_number(v);
    for (size_t k = 0; k < codes.size(); ++k)
        if (v == static_cast<double>(k)) return codes[k];
    return "?";
}

void ParameterSpec::set_number(SessionParams& s, double v) const {
    Value x;
    x.type = type;
    x.given = true;
    if (codes.empty()) {
        x.number = v;
        x.integer = static_cast<long long>(v);
    } else {
        x.text = text(v);
        if (x.text == "?")
            throw InputError("setting " + name + " = " + format_number(v) +
                             " is not a code this jamscope knows");
    }
    assign(s, x);
}

std::vector<ParameterSpec> CommandTableBuilder::parameters() {
    using P = SessionParams;
    using V = const Value&;
    return {
        param(
            pos("ftol", "1e-14", "default FIRE tolerance on mean |f_j| (eps/sigma_S)"),
            [](P& p, V v) { p.fire.ftol = v.number; },
            [](const P& p) { return format_number(p.fire.ftol); },
            {.exact = [](const P& p) { return p.fire.ftol; }}),
        param(
            pos("box_tol", "1e-14", "tolerance on |sigma_xy| and |P - P0| with box dofs"),
            [](P& p, V v) { p.fire.box_tol = v.number; },
            [](const P& p) { return format_number(p.fire.box_tol); },
            {.exact = [](const P& p) { return p.fire.box_tol; }}),
        param(
            enumeration("algorithm", "fire2",
                        "default minimiser: FIRE 2.0 with jamscope's step (fire2), FIRE 2.0 step "
                        "for step as LAMMPS' min_style fire (lammps), or Bitzek 2006 (bitzek)",
                        FireParams::algorithms()),
            [](P& p, V v) { p.fire.set_algorithm(v.text); },
            [](const P& p) { return p.fire.algorithm(); },
            // 0 fire2 and 1 bitzek from before "lammps" was added: old checkpoints stay readable.
            {.codes = {"fire2", "bitzek", "lammps"}}),
        param(
            enumeration("minimizer", "fire+newton",
                        "every relaxation: FIRE, then a Newton finish once FIRE has chosen the "
                        "basin (fire+newton: the same minima in 0.75-1x the time), or FIRE "
                        "alone (fire; see README)",
                        {"fire+newton", "fire"}),
            [](P& p, V v) { p.newton.enabled = v.text == "fire+newton"; },
            [](const P& p) { return minimizer_name(p.newton); },
            {.codes = {"fire", "fire+newton"}}),  // a run is exact only with its minimiser
        param(
            integer("max_iterations", "20000000", "default FIRE iteration cap", 1),
            [](P& p, V v) { p.fire.max_iterations = v.integer; },
            [](const P& p) { return std::to_string(p.fire.max_iterations); },
            {.exact = [](const P& p) { return static_cast<double>(p.fire.max_iterations); }}),
        param(
            num("alpha", "2", "pair exponent: U = eps/alpha (1 - r/s)^alpha (2.5: Hertz)", 1, 10),
            [](P& p, V v) { p.model.alpha = v.number; },
            [](const P& p) { return format_number(p.model.alpha); },
            {.exact = [](const P& p) { return p.model.alpha; }, .energy_model = true}),
        param(
            pos("eps", "1", "energy scale eps"), [](P& p, V v) { p.model.eps = v.number; },
            [](const P& p) { return format_number(p.model.eps); },
            {.exact = [](const P& p) { return p.model.eps; }, .energy_model = true}),
        param(
            pos("skin", "0.2",
                "Verlet skin (sigma_S); 0.4 minimised 1e4-1e5 random disks ~20% faster"),
            [](P& p, V v) { p.model.skin = v.number; },
            [](const P& p) { return format_number(p.model.skin); },
            {.exact = [](const P& p) { return p.model.skin; }, .energy_model = true}),
        param(
            word("progress", T::Bool, "on", "print progress lines with ETA"),
            [](P& p, V v) { p.progress = v.boolean; },
            [](const P& p) { return on_off(p.progress); }),
        param(
            word("overwrite", T::Bool, "off", "allow writing over existing files without --force"),
            [](P& p, V v) { p.overwrite = v.boolean; },
            [](const P& p) { return on_off(p.overwrite); }),
        param(
            enumeration("color", "auto", "colour in the terminal", {"auto", "on", "off"}),
            [](P& p, V v) { p.color = v.text; }, [](const P& p) { return p.color; }),
        param(
            enumeration("plot_log", "none", "dashboard plots: logarithmic axes",
                        {"none", "x", "y", "xy"}),
            [](P& p, V v) { p.plot_log = v.text; }, [](const P& p) { return p.plot_log; }),
        param(
            enumeration("follow", "none",
                        "analysis printed again after every `frame` move (frame next|prev "
                        "walks)",
                        {"none", "rigidity", "d2min", "forces"}),
            [](P& p, V v) { p.follow = v.text; }, [](const P& p) { return p.follow; }),
    };
}

const std::vector<ParameterSpec>& parameter_table() {
    static const std::vector<ParameterSpec> table = CommandTableBuilder::parameters();
    return table;
}

const std::vector<CommandSpec>& command_table() {
    static const std::vector<CommandSpec> table = CommandTableBuilder::commands();
    return table;
}

const std::vector<std::string>& result_variable_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> v;
        for (const CommandSpec& c : command_table())
            for (const std::string& r : c.results)
                if (std::find(v.begin(), v.end(), r) == v.end()) v.push_back(r);
        return v;
    }();
    return names;
}

}  // namespace jam::tui
