// Commands that draw: render (a picture), record (a movie of the following runs), plot (the
// history, in the terminal or as a picture). The drawing lives in the renderer layer
// (tui/outputs/media.cpp).
#include <algorithm>

#include "tui/outputs/braille_plot.hpp"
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

namespace {

void picture_file_problems(const std::string& file, std::vector<std::string>& p) {
    const std::string e = lower_extension(file);
    if (e != ".png" && e != ".jpg" && e != ".jpeg")
        p.push_back("'" + file + "' is not a picture file name (.png, or .jpg / .jpeg)");
}

void check_render_file(const Command& c, std::vector<std::string>& p) {
    if (!c.args.empty()) picture_file_problems(c.args[0].text, p);  // render FILE
}

void check_plot_file(const Command& c, std::vector<std::string>& p) {
    if (c.args.size() > 1) picture_file_problems(c.args[1].text, p);  // plot Y [FILE]
}

void check_movie_file(const Command& c, std::vector<std::string>& p) {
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

void run_render(CommandContext& ctx, const Command& c) {
    const std::string& path = c.args[0].text;
    const FramePtr f = ctx.current_frame();
    if (!f) ctx.require_config("render");
    check_writable(ctx, path, c.flag("force"), "render");
    const PictureOptions o = picture_options(c);
    // color=d2min|nonaffine compare with the frame before the current one of the run.
    FramePtr reference;
    if (o.color.against_previous) {
        const RunInfo run = ctx.run_info();
        if (run.frames == 0 || run.position < 1)
            throw InputError("render: color=" + std::string(o.color.name) +
                             " compares with the previous frame of a run: load a run file (or "
                             "run shear) and pick a frame after the first with `frame N`");
        reference = ctx.run_frame(run.position - 1);
    }
    render_png(ctx.renderer(), *f, ctx.history(), o, path, reference.get());
    ctx.print("render: wrote " + path);
}

void run_record(CommandContext& ctx, const Command& c) {
    const std::string& path = c.args[0].text;
    if (path == "stop") {
        const std::string msg = ctx.outputs().close("record");
        ctx.print(msg.empty() ? "record: no movie is being recorded" : msg);
        return;
    }
    const bool force = c.flag("force") || ctx.params().overwrite;
    const std::string format = format_from_path(path, "auto", "record");
    const bool sequence = path.find('%') != std::string::npos;
    if (!sequence && (format == "png" || format == "h5" || format == "csv"))
        throw InputError("record: '" + path +
                         "' is not a movie (.mp4, .webm, .gif) or a PNG pattern (frame_%04d.png)");
    if (!sequence) check_writable(ctx, path, force, "record");
    if (c.given("every") && c.given("frames"))
        throw InputError("record: give frames= (a budget per run) or every= (every k-th frame), "
                         "not both");
    const long every = static_cast<long>(c.integer("every"));
    const long frames = every > 1 ? 0 : static_cast<long>(c.integer("frames"));
    ctx.outputs().open_movie(path, picture_options(c), static_cast<int>(c.integer("fps")), every,
                             frames, force);
    const std::string what =
        every > 1    ? "every " + std::to_string(every) + "-th frame"
        : frames > 0 ? std::to_string(frames) + " frames per shear run, evenly in strain"
                     : "every frame";
    ctx.print("record: recording " + path + " (" + what +
              ") for every following run (`record stop` ends it)");
}

void run_plot(CommandContext& ctx, const Command& c) {
    const std::string y = c.args.empty() ? "sigma_xy" : c.args[0].text;
    const std::string log = c.str("log");
    const auto h = ctx.history();
    if (h.empty()) throw InputError("plot: no history yet (run shear, or load a run file)");
    if (c.args.size() > 1) {
        const std::string& path = c.args[1].text;
        check_writable(ctx, path, c.flag("force"), "plot");
        plot_png(ctx.renderer(), h, y, log, path);
        ctx.print("plot: wrote " + path);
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
    ctx.print(text);
}

}  // namespace

CommandSpec render_command() {
    return {.name = "render",
            .summary = "render the current state (or frame) to a PNG or JPEG",
            .args = {file_arg("picture file (.png, .jpg)")},
            .keys = style_keys(),
            .flags = {force_flag()},
            .example = "render state.png color=pressure",
            .run = &run_render,
            .check = &check_render_file};
}

CommandSpec record_command() {
    CommandSpec s{.name = "record",
                  .summary = "record a movie of every following run; `record stop` ends it",
                  .args = {file_arg("movie file (.mp4, .webm, .gif) or the word stop", {"stop"})},
                  .example = "record shear.mp4 fps=25"};
    s.keys = style_keys();
    s.keys.push_back(integer("fps", "25", "frames per second", 1, 240));
    s.keys.push_back(integer("frames", "250",
                             "frames per shear run (250 at fps=25: a 10 s movie), evenly in "
                             "applied strain and log-spaced over the schedule's log part; "
                             "0: every frame",
                             0, 1e6));
    s.keys.push_back(integer("every", "1", "use every k-th frame instead of a budget", 1));
    s.flags = {force_flag()};
    s.run = &run_record;
    s.check = &check_movie_file;
    return s;
}

CommandSpec plot_command() {
    return {.name = "plot",
            .summary = "plot a recorded quantity against the applied strain (terminal, or PNG)",
            .args = {word("Y", T::Enum, "sigma_xy", "quantity",
                          [] {
                              std::vector<std::string> words;
                              for (const PlotQuantity& q : plot_quantities())
                                  words.push_back(q.name);
                              return words;
                          }()),
                     word("FILE", T::Path, "",
                          "picture file, .png or .jpg (default: draw in the terminal)")},
            .keys = {enumeration("log", "none", "logarithmic axes", {"none", "x", "y", "xy"}),
                     integer("width", "72", "terminal: columns", 10, 1000),
                     integer("height", "16", "terminal: rows", 4, 500)},
            .flags = {force_flag()},
            .example = "plot sigma_xy log=xy",
            .run = &run_plot,
            .check = &check_plot_file};
}

}  // namespace jam::tui
