// Executors that read and write files or pictures: load, save, export, dump, record, render,
// plot. The formats themselves live in jam_io and jam_viz (outputs_*.cpp).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "engine/neighbor_list.hpp"
#include "tui/braille.hpp"
#include "tui/outputs.hpp"
#include "tui/session_internal.hpp"

namespace jam::tui {

namespace {

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return ext;
}

}  // namespace

// ---- checks of the file names a command writes (before anything runs, and by --check) ----

namespace {
void picture_file_problems(const std::string& file, std::vector<std::string>& p) {
    const std::string e = lower_extension(file);
    if (e != ".png" && e != ".jpg" && e != ".jpeg")
        p.push_back("'" + file + "' is not a picture file name (.png, or .jpg / .jpeg)");
}
}  // namespace

void Session::check_render_file(const Command& c, std::vector<std::string>& p) {
    if (!c.args.empty()) picture_file_problems(c.args[0].text, p);  // render FILE
}

void Session::check_plot_file(const Command& c, std::vector<std::string>& p) {
    if (c.args.size() > 1) picture_file_problems(c.args[1].text, p);  // plot Y [FILE]
}

void Session::check_movie_file(const Command& c, std::vector<std::string>& p) {
    if (c.args.empty() || c.args[0].text == "stop") return;
    const std::string& path = c.args[0].text;
    static const std::vector<std::string> movies = {".mp4", ".webm", ".gif", ".mkv", ".apng",
                                                    ".png"};
    if (path.find('%') == std::string::npos &&
        std::find(movies.begin(), movies.end(), lower_extension(path)) == movies.end())
        p.push_back("'" + path +
                    "' is not a movie file name (.mp4, .webm, .gif, .mkv, .apng) or a PNG "
                    "frame pattern (frames/f_%04d.png)");
}

void Session::check_run_file(const Command& c, std::vector<std::string>& p) {
    if (c.args.empty() || c.args[0].text == "stop") return;
    const std::string& path = c.args[0].text;
    const std::string ext = lower_extension(path);
    if (ext != ".h5" && ext != ".h5md" && ext != ".hdf5")
        p.push_back("'" + path + "' is not a run file name (.h5, .h5md or .hdf5)");
}

void Session::check_file_format(const Command& c, std::vector<std::string>& p) {
    if (c.args.empty() || (c.has("format") && c.str("format") != "auto")) return;
    try {
        (void)format_from_path(c.args[0].text, "auto", c.name);
    } catch (const std::exception& e) {
        std::string m = e.what();
        const std::string prefix = c.name + ": ";
        p.push_back(m.rfind(prefix, 0) == 0 ? m.substr(prefix.size()) : m);
    }
}

Metadata Session::metadata() const {
    Metadata m;
    m.script = script_text_;
    // The physics settings (ParameterSpec::physics): numbers as numbers, words as words.
    for (const ParameterSpec& p : parameter_table()) {
        if (!p.physics()) continue;
        if (p.codes.empty())
            m.numbers[p.name] = p.number(params_);
        else
            m.texts[p.name] = p.show(params_);
    }
    m.texts["program"] = "jamscope " JAM_VERSION;
    std::lock_guard lock(state_mutex_);
    if (phi_j0_) m.numbers["phi_j0"] = *phi_j0_;
    return m;
}

void Session::cmd_load(const Command& c) {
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
    {
        std::lock_guard lock(state_mutex_);
        config_ = s.config;
        current_ = s.frame;
        // The loaded frame reports what the session that wrote it reported.
        strain_origin_ = s.frame ? s.frame->strain_origin : s.config.box.strain();
        last_step_ = s.frame ? s.frame->step : 0;
        last_protocol_ = s.frame ? s.frame->protocol : "state";
        last_iterations_ = s.frame ? s.frame->obs.iterations : 0;
        last_stop_reason_ = s.frame ? s.frame->obs.stop_reason : "loaded";
        history_ = std::move(s.history);
        phi_j0_.reset();
        at_phi_j0_.reset();
        // A state saved right after train/jam is the phi_J0 state itself: `prepare` can start
        // from it exactly. Any other state only tells what phi_J0 was.
        if (is_phi_j0_state) {
            phi_j0_ = s.phi_j0;
            at_phi_j0_ = s.config;
        }
        if (s.frames) {
            frames_ = std::move(s.frames);
            frame_pos_ = s.position;
            // Continue frame numbering after the loaded frame so a later dump stays monotone.
            if (s.frame) frame_counter_ = std::max(frame_counter_, s.frame->index + 1);
        }
    }
    const FramePtr f = current_frame();
    print("load: " + s.description + "; " + std::to_string(f->obs.n) + " disks, phi = " +
          format_number(f->obs.phi) + ", gamma = " + format_number(f->obs.gamma));
    if (s.phi_j0) {
        if (is_phi_j0_state)
            print("load: this is the phi_J0 state (phi_J0 = " + format_number(*s.phi_j0) +
                  "): `prepare dphi=...` starts from it");
        else
            print("load: the file records phi_J0 = " + format_number(*s.phi_j0) +
                  ", but this state is at another phi; `prepare` needs the phi_J0 state (save "
                  "right after train or jam) or a new `jam`");
    }
}

void Session::save_or_export(const Command& c, bool export_form) {
    const std::string& path = c.args[0].text;
    const std::string what = export_form ? "export" : "save";
    const FramePtr f = current_frame();
    if (!f) require_config(what);
    const std::string format = format_from_path(path, c.str("format"), what);
    if (export_form && (format == "h5" || format == "checkpoint"))
        throw InputError("export: use save for run files and checkpoints");
    // Checkpoints replace the previous one by design (written to a temporary, renamed).
    const bool force = c.flag("force") || params_.overwrite;
    if (format != "checkpoint") check_writable(path, force, what);
    const auto files = save_state(*f, frames_.get(), path, format, force, metadata());
    if (files.size() == 1) {
        print(what + ": wrote " + path + " (" + format + ")");
    } else {
        std::string text = what + ": wrote " + std::to_string(files.size()) + " files:";
        for (const auto& w : files) text += "\n  " + w;
        print(text);
    }
}

void Session::cmd_dump(const Command& c) {
    const std::string& path = c.args[0].text;
    if (path == "stop") {
        const std::string msg = outputs_->close("dump");
        print(msg.empty() ? "dump: no run file is open" : msg);
        return;
    }
    if (format_from_path(path, "auto", "dump") != "h5")
        throw InputError("dump: run files are HDF5 (.h5); use export for other forms");
    const bool force = c.flag("force") || params_.overwrite;
    check_writable(path, force, "dump");
    outputs_->open_run(path, static_cast<long>(c.integer("every")), force, metadata(),
                       c.boolean("rigidity"));
    // The current state is the run's first frame, so the file starts where the run starts.
    if (const FramePtr f = current_frame()) {
        auto first = std::make_shared<Frame>(*f);
        first->index = frame_counter_++;
        outputs_->sink("dump")->consume(first);
    }
    print("dump: writing " + path + " for every following run (`dump stop` closes it)");
}

void Session::cmd_record(const Command& c) {
    const std::string& path = c.args[0].text;
    if (path == "stop") {
        const std::string msg = outputs_->close("record");
        print(msg.empty() ? "record: no movie is being recorded" : msg);
        return;
    }
    const bool force = c.flag("force") || params_.overwrite;
    const std::string format = format_from_path(path, "auto", "record");
    const bool sequence = path.find('%') != std::string::npos;
    if (!sequence && (format == "png" || format == "h5" || format == "csv"))
        throw InputError("record: '" + path +
                         "' is not a movie (.mp4, .webm, .gif) or a PNG pattern (frame_%04d.png)");
    if (!sequence) check_writable(path, force, "record");
    if (c.given("every") && c.given("frames"))
        throw InputError("record: give frames= (a budget per run) or every= (every k-th frame), "
                         "not both");
    const long every = static_cast<long>(c.integer("every"));
    const long frames = every > 1 ? 0 : static_cast<long>(c.integer("frames"));
    outputs_->open_movie(path, picture_options(c), static_cast<int>(c.integer("fps")), every,
                         frames, force);
    const std::string what =
        every > 1    ? "every " + std::to_string(every) + "-th frame"
        : frames > 0 ? std::to_string(frames) + " frames per shear run, evenly in strain"
                     : "every frame";
    print("record: recording " + path + " (" + what +
          ") for every following run (`record stop` ends it)");
}

void Session::cmd_render(const Command& c) {
    const std::string& path = c.args[0].text;
    const FramePtr f = current_frame();
    if (!f) require_config("render");
    check_writable(path, c.flag("force"), "render");
    const PictureOptions o = picture_options(c);
    // color=d2min|nonaffine compare with the frame before the current one of the run.
    FramePtr reference;
    if (o.color.against_previous) {
        std::lock_guard lock(state_mutex_);
        if (!frames_ || frame_pos_ < 1)
            throw InputError("render: color=" + std::string(o.color.name) +
                             " compares with the previous frame of a run: load a run file (or "
                             "run shear) and pick a frame after the first with `frame N`");
        reference = frames_->get(frame_pos_ - 1);
    }
    if (!renderer_) renderer_ = make_renderer();
    render_png(*renderer_, *f, history(), o, path, reference.get());
    print("render: wrote " + path);
}

void Session::cmd_plot(const Command& c) {
    const std::string y = c.args.empty() ? "sigma_xy" : c.args[0].text;
    const std::string log = c.str("log");
    const auto h = history();
    if (h.empty())
        throw InputError("plot: no history yet (run shear, or load a run file)");
    if (c.args.size() > 1) {
        const std::string& path = c.args[1].text;
        check_writable(path, c.flag("force"), "plot");
        if (!renderer_) renderer_ = make_renderer();
        plot_png(*renderer_, h, y, log, path);
        print("plot: wrote " + path);
        return;
    }
    std::vector<double> xs, ys;
    for (const auto& p : h) {
        xs.push_back(p.strain);
        ys.push_back(plot_value(p, y));
    }
    BrailleOptions o;
    o.cols = static_cast<int>(c.integer("width"));
    o.rows = static_cast<int>(c.integer("height"));
    o.log_x = log == "x" || log == "xy";
    o.log_y = log == "y" || log == "xy";
    o.zero_floor = zero_floor_for(y);  // noise drawn as 0, with a note when all of it is noise
    o.zero_name = y;
    o.title = y + " vs applied strain (" + std::to_string(h.size()) + " points)";
    std::string text;
    for (const auto& line : braille_plot(xs, ys, o)) text += line + "\n";
    print(text);
}

}  // namespace jam::tui
