// Commands that read and write files: load, save, export, dump. The formats themselves live in
// the storage layer (tui/outputs/storage.cpp).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "engine/neighbor_list.hpp"
#include "tui/commands/common.hpp"
#include "tui/commands/keys.hpp"
#include "tui/outputs/outputs.hpp"
#include "tui/session/session.hpp"

namespace jam::tui {

using namespace keys;

// Table entries use designated initialisers that leave most members at their in-class
// defaults on purpose; GCC's -Wextra would flag every entry.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
using T = ValueType;

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return ext;
}

namespace {

// load, save, export: a format the extension names (before anything runs, and by --check).
void check_file_format(const Command& c, std::vector<std::string>& p) {
    if (c.args.empty() || (c.has("format") && c.str("format") != "auto")) return;
    try {
        (void)format_from_path(c.args[0].text, "auto", c.name);
    } catch (const std::exception& e) {
        std::string m = e.what();
        const std::string prefix = c.name + ": ";
        p.push_back(m.rfind(prefix, 0) == 0 ? m.substr(prefix.size()) : m);
    }
}

void check_run_file(const Command& c, std::vector<std::string>& p) {
    if (c.args.empty() || c.args[0].text == "stop") return;
    const std::string& path = c.args[0].text;
    const std::string ext = lower_extension(path);
    if (ext != ".h5" && ext != ".h5md" && ext != ".hdf5")
        p.push_back("'" + path + "' is not a run file name (.h5, .h5md or .hdf5)");
}

// What a run file or a saved state records of the session: the script so far, the physics
// settings (ParameterSpec::physics: numbers as numbers, words as words), phi_J0, and the threads
// it ran on.
Metadata run_metadata(CommandContext& ctx) {
    Metadata m;
    m.script = ctx.script();
    for (const ParameterSpec& p : parameter_table()) {
        if (!p.physics()) continue;
        if (p.codes.empty())
            m.numbers[p.name] = p.number(ctx.params());
        else
            m.texts[p.name] = p.show(ctx.params());
    }
    m.texts["program"] = "jamscope " JAM_VERSION;
    m.numbers["threads"] = ctx.params().model.threads;  // not physics: results do not depend on it
    if (const auto j0 = ctx.phi_j0()) m.numbers["phi_j0"] = j0->phi_j0;
    return m;
}

void run_load(CommandContext& ctx, const Command& c) {
    const std::string& path = c.args[0].text;
    LoadedState s = load_state(path, c.str("format"), static_cast<long>(c.integer("frame")),
                               c.has("diameters") ? c.str("diameters") : "");
    if (const auto same = coincident_pairs(s.config); !same.empty()) {
        std::string list;
        for (const auto& [i, j] : same)
            list += (list.empty() ? "" : ", ") + std::to_string(i) + " and " + std::to_string(j);
        const bool lammps = s.description.find("LAMMPS") != std::string::npos;
        throw InputError("load: " + path + ": particles " + list + " (0-based" +
                         (lammps ? "; LAMMPS atom id = index + 1" : "") +
                         ") sit at the same position, where the pair force has no direction (a "
                         "copied line?); give every disk its own position");
    }
    const bool is_phi_j0_state =
        s.phi_j0 && std::abs(s.config.packing_fraction() - *s.phi_j0) <= 1e-12;
    NewState n;
    n.config = s.config;
    n.frame = s.frame;  // the loaded frame reports what the session that wrote it reported
    n.history = std::move(s.history);
    // A state saved right after train/jam is the phi_J0 state itself: `prepare` can start
    // from it exactly. Any other state only tells what phi_J0 was (`show`, and `prepare`'s
    // refusal, say it).
    if (s.phi_j0)
        n.phi_j0 = PhiJ0{*s.phi_j0, is_phi_j0_state ? std::optional(s.config) : std::nullopt};
    n.frames = std::move(s.frames);
    n.position = s.position;
    ctx.replace_state(std::move(n));
    const FramePtr f = ctx.current_frame();
    ctx.print("load: " + s.description + "; " + std::to_string(f->obs.n) + " disks, phi = " +
              num(f->obs.phi) + ", gamma = " + num(f->obs.gamma));
    if (is_phi_j0_state)
        ctx.print("load: this is the phi_J0 state (phi_J0 = " + num(*s.phi_j0) +
                  "): `prepare dphi=...` starts from it");
}

// save and export: one state (or, for run-wide forms, the frames of the run) to a file.
void save_or_export(CommandContext& ctx, const Command& c, bool export_form) {
    const std::string& path = c.args[0].text;
    const std::string what = export_form ? "export" : "save";
    const FramePtr f = ctx.current_frame();
    if (!f) ctx.require_config(what);
    const std::string format = format_from_path(path, c.str("format"), what);
    if (export_form && (format == "h5" || format == "checkpoint"))
        throw InputError("export: use save for run files and checkpoints");
    // Checkpoints replace the previous one by design (written to a temporary, renamed).
    const bool force = c.flag("force") || ctx.params().overwrite;
    if (format != "checkpoint") check_writable(ctx, path, force, what);
    const auto files = save_state(*f, ctx.run_frames(), path, format, force, run_metadata(ctx));
    if (files.size() == 1) {
        ctx.print(what + ": wrote " + path + " (" + format + ")");
    } else {
        std::string text = what + ": wrote " + std::to_string(files.size()) + " files:";
        for (const auto& w : files) text += "\n  " + w;
        ctx.print(text);
    }
}

void run_save(CommandContext& ctx, const Command& c) { save_or_export(ctx, c, false); }
void run_export(CommandContext& ctx, const Command& c) { save_or_export(ctx, c, true); }

void run_dump(CommandContext& ctx, const Command& c) {
    const std::string& path = c.args[0].text;
    Outputs& outputs = ctx.outputs();
    if (path == "stop") {
        const std::string msg = outputs.close("dump");
        ctx.print(msg.empty() ? "dump: no run file is open" : msg);
        return;
    }
    if (format_from_path(path, "auto", "dump") != "h5")
        throw InputError("dump: run files are HDF5 (.h5); use export for other forms");
    const bool force = c.flag("force") || ctx.params().overwrite;
    check_writable(ctx, path, force, "dump");
    outputs.open_run(path, static_cast<long>(c.integer("every")), force, run_metadata(ctx),
                     c.boolean("rigidity"));
    // The current state is the run's first frame, so the file starts where the run starts.
    if (const FramePtr f = ctx.current_frame()) {
        auto first = std::make_shared<Frame>(*f);
        first->index = ctx.take_frame_index();
        outputs.sink("dump")->consume(first);
    }
    ctx.print("dump: writing " + path + " for every following run (`dump stop` closes it)");
}

}  // namespace

CommandSpec load_command() {
    return {.name = "load",
            .summary =
                "read a configuration (run file frame, checkpoint, LAMMPS data or dump, XYZ)",
            .args = {file_arg("file to read")},
            .keys = {enumeration("format", "auto", "file format (auto: from the extension)",
                                 {"auto", "h5", "checkpoint", "lammps", "dump", "xyz"}),
                     integer("frame", "-1",
                             "run files and LAMMPS dumps: the frame number, as `frame N` "
                             "counts (0, 1, ...; -1: the last)",
                             -1, 1e12),
                     word("diameters", T::String, "",
                          "LAMMPS: type-to-diameter map, e.g. 1:1.0,2:1.4")},
            .details = "A file saved right after `train` or `jam` holds the phi_J0 state:\n"
                       "loading it lets `prepare` start from it without training again.",
            .example = "load run.h5 frame=10",
            .run = &run_load,
            .check = &check_file_format};
}

CommandSpec save_command() {
    return {.name = "save",
            .summary = "write the current state (run file, checkpoint, LAMMPS data, XYZ, CSV)",
            .args = {file_arg("file to write")},
            .keys = {enumeration("format", "auto", "file format (auto: from the extension)",
                                 {"auto", "h5", "checkpoint", "lammps", "xyz", "csv"})},
            .flags = {force_flag()},
            .example = "save jammed.h5",
            .run = &run_save,
            .check = &check_file_format};
}

CommandSpec export_command() {
    return {.name = "export",
            .summary = "write LAMMPS/OVITO (data, dump, contact bonds) or CSV forms",
            .args = {file_arg("file to write")},
            .keys = {enumeration("format", "auto",
                                 "auto: .data/.lmp LAMMPS data, .dump dump (disks, and the "
                                 "contacts in FILE.contacts.dump), .xyz, .csv observables; "
                                 "contacts: the contacts with forces alone (LAMMPS dump local)",
                                 {"auto", "lammps", "dump", "contacts", "xyz", "csv"})},
            .flags = {force_flag()},
            .example = "export state.dump",
            .run = &run_export,
            .check = &check_file_format};
}

CommandSpec dump_command() {
    return {.name = "dump",
            .summary = "write a run file (H5MD) of every following run; `dump stop` closes it",
            .args = {file_arg("run file (.h5) or the word stop", {"stop"})},
            .keys = {integer("every", "1", "keep every k-th frame (observables always)", 1),
                     word("rigidity", T::Bool, "off",
                          "also a per-frame rigidity series (largest cluster fraction, "
                          "percolates, floppy modes)")},
            .flags = {force_flag()},
            .example = "dump shear.h5",
            .run = &run_dump,
            .check = &check_run_file};
}

}  // namespace jam::tui
