#include "tui/frontends/dashboard.hpp"

#define NCURSES_WIDECHAR 1
#include <ncurses.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <clocale>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <mutex>

#include "engine/errors.hpp"
#include "tui/outputs/braille_plot.hpp"
#include "tui/frontends/dashboard_text.hpp"
#include "tui/outputs/outputs.hpp"
#include "tui/outputs/terminal_image.hpp"
#include "tui/session/signals.hpp"

namespace jam::tui {

namespace {

constexpr size_t kLogLines = 2000;

struct Log {
    std::mutex mutex;
    std::deque<std::string> lines;
    void add(const std::string& text) {
        std::lock_guard lock(mutex);
        size_t b = 0;
        while (b <= text.size()) {
            const size_t e = text.find('\n', b);
            const std::string line = text.substr(b, e == std::string::npos ? e : e - b);
            if (!(e == std::string::npos && line.empty())) lines.push_back(line);
            if (e == std::string::npos) break;
            b = e + 1;
        }
        while (lines.size() > kLogLines) lines.pop_front();
    }
};

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}


class Dashboard {
public:
    Dashboard(Interpreter& interp) : interp_(interp), session_(interp.session()) {}
    int run();

private:
    struct Layout {
        bool compact = false;
        int rows = 0, cols = 0;
        int top_h = 0, log_h = 0, state_w = 0;
        int plot_c0 = 0, plot_w = 0;  // plot_w 0: not shown
        int prev_c0 = 0, prev_w = 0;  // prev_w 0: not shown
    };
    Layout layout() const;
    void draw();
    void draw_state(int r0, int c0, int rows, int cols, const FramePtr& f);
    void draw_plots(const Layout& L);
    void draw_plot(int r0, int c0, int rows, int cols, bool pressure,
                   const std::vector<HistoryPoint>& h,
                   const std::vector<std::pair<size_t, size_t>>& runs, size_t sel);
    void draw_log(const Layout& L);
    void draw_preview(const Layout& L, const FramePtr& f);
    void handle_key(int ch);
    void submit();
    bool run_logged(const std::string& statement);
    void run_pending();
    void zoom_by(double k);
    void pan(double dx, double dy);
    void full_repaint() {
        clear();
        preview_dirty_ = true;
    }

    Interpreter& interp_;
    Session& session_;
    Log log_;
    std::string line_;
    // The statements of a typed line after the one that runs ("a; b": b waits for a to end,
    // as in the REPL and scripts).
    std::deque<std::string> pending_;
    std::vector<std::string> history_;
    size_t history_pos_ = 0;
    bool quit_ = false;
    bool color_ = false;
    ColorDepth depth_ = ColorDepth::None;
    int tab_ = 0;     // compact layout: 0 sigma_xy, 1 P, 2 preview
    int scroll_ = 0;  // log: wrapped lines scrolled back from the newest
    int log_page_ = 5;
    long run_sel_ = -1;  // plotted run (index into split_runs), -1: the newest
    int color_mode_ = 0;
    double zoom_ = 1, cx_ = -1, cy_ = -1;  // preview view (cx_ < 0: the cell centre)
    double box_l_ = 0;
    FramePtr last_;    // last frame shown (kept while a job has not emitted one yet)
    FramePtr compared_, position_;  // the state last looked up; its run frame (or null)
    FramePtr shown_;   // frame of the preview on screen
    bool preview_dirty_ = true;
    std::string preview_escapes_;
    std::vector<std::string> ascii_;
    std::shared_ptr<Renderer> renderer_;
    std::chrono::steady_clock::time_point preview_time_{};
    long ticks_ = 0;
    bool key_seen_ = false;
};

int Dashboard::run() {
    std::setlocale(LC_ALL, "");
    if (const char* t = std::getenv("TERM"); !t || std::strcmp(t, "dumb") == 0) return 1;
    if (!newterm(nullptr, stdout, stdin)) return 1;
    cbreak();  // Ctrl-C still raises SIGINT: the app's handler stops the running command
    noecho();
    keypad(stdscr, TRUE);
    mousemask(BUTTON4_PRESSED | BUTTON5_PRESSED, nullptr);  // the wheel scrolls the log
    mouseinterval(0);
    timeout(100);
    depth_ = detect_color_depth(0);
    color_ = depth_ != ColorDepth::None && has_colors();
    if (color_) {
        start_color();
        use_default_colors();
        init_pair(1, COLOR_CYAN, -1);
        init_pair(2, COLOR_YELLOW, -1);
        init_pair(3, COLOR_RED, -1);
        init_pair(4, COLOR_GREEN, -1);
    }
    if (color_ && COLORS < 256 && depth_ == ColorDepth::Ansi256) depth_ = ColorDepth::None;
    renderer_ = make_renderer();
    session_.set_printer([this](const std::string& s) { log_.add(s); });
    session_.set_async(true);
    const auto saved_dashboard = interp_.on_dashboard;
    interp_.on_dashboard = [] { throw InputError("dashboard: already open"); };
    log_.add("jamscope dashboard: type commands below (help, demo quick, shear to=0.1 ...); "
             "pause/resume/stop act on the running command; quit or Ctrl-D leaves.");
    log_.add("keys: PgUp/PgDn (or the wheel) scroll this log, End jumps back; F2 switches "
             "sigma_xy/P/preview on small screens; F3/F4 previous/next run in the plots; preview: "
             "F5/F6 zoom in/out, Shift+arrows pan, F7 colour (" + join(preview_colorings()) +
             "), F8 whole cell.");
    // Ctrl-C stops the running command; with nothing running it leaves, as do SIGTERM and
    // SIGHUP (tui/session/signals.hpp). A terminal that is gone makes getch() fail at once
    // instead of after its 100 ms: many of those in a row and the dashboard leaves rather than
    // spin.
    int interrupts = interrupt_count(), instant_errs = 0;
    bool was_busy = session_.busy();
    while (!quit_ && !interp_.quit_requested() && !termination_signal()) {
        run_pending();
        draw();
        const auto asked = std::chrono::steady_clock::now();
        const int ch = getch();
        if (const int n = interrupt_count(); n != interrupts) {
            interrupts = n;
            if (!was_busy && !session_.busy()) break;  // Ctrl-C with nothing to stop
            if (!pending_.empty()) log_.add("(Ctrl-C: dropped the rest of the line)");
            pending_.clear();  // Ctrl-C stops the line, as `stop` does
        }
        was_busy = session_.busy();
        if (ch == ERR) {
            const bool instant = std::chrono::steady_clock::now() - asked < std::chrono::milliseconds(20);
            if (!instant) instant_errs = 0;
            else if (++instant_errs >= 50) break;
            continue;
        }
        instant_errs = 0;
        key_seen_ = true;
        handle_key(ch);
    }
    endwin();
    delscreen(nullptr);  // paired with newterm (ncurses tolerates the null screen pointer)
    session_.set_printer({});
    session_.set_async(false);
    interp_.on_dashboard = saved_dashboard;
    return 0;
}

Dashboard::Layout Dashboard::layout() const {
    Layout L;
    getmaxyx(stdscr, L.rows, L.cols);
    // Below 120 x 36 the plots and the preview share one panel (F2 switches), so that each
    // gets a usable size at 80 x 24; the log gets a third of the screen.
    L.compact = L.cols < 120 || L.rows < 36;
    // 80 x 24: a log of 6 lines leaves the State panel its 15 rows.
    L.log_h = L.compact ? std::max(4, L.rows / 4) : std::max(6, L.rows / 4);
    L.top_h = L.rows - L.log_h - 2;
    L.state_w = 24;
    const int right = L.cols - L.state_w;
    if (L.compact) {  // one panel at a time: sigma_xy, P or the preview (F2 cycles)
        if (tab_ < 2) L.plot_c0 = L.state_w, L.plot_w = right;
        else L.prev_c0 = L.state_w, L.prev_w = right;
    } else {
        // The preview is square in pixels: a cell is one pixel wide and two tall.
        L.prev_w = std::min(2 * (L.top_h - 1), right / 2);
        L.prev_c0 = L.cols - L.prev_w;
        L.plot_c0 = L.state_w;
        L.plot_w = right - L.prev_w - 1;
    }
    return L;
}

void Dashboard::draw_state(int r0, int c0, int rows, int cols, const FramePtr& f) {
    std::vector<std::string> s;
    if (f) {
        const Observables& o = f->obs;
        s = {"n          " + std::to_string(o.n),
             "phi        " + fmt("%.6f", o.phi),
             "gamma box  " + fmt("%.6g", o.gamma),
             "step       " + f->protocol + " " + std::to_string(f->step),
             "U/N        " + fmt("%.4e", o.energy),
             "P          " + fmt("%.4e", o.pressure),
             "sigma_xy   " + fmt("%.4e", o.sigma_xy),
             "z          " + fmt("%.4f", o.z),
             "rattlers   " + std::to_string(o.n_rattlers),
             "contacts   " + std::to_string(o.n_contacts),
             "mean |f|   " + fmt("%.3e", o.mean_force),
             "iterations " + std::to_string(o.iterations),
             "stop       " + (o.stop_reason.empty() ? std::string("-") : o.stop_reason)};
        if (f->protocol.find("shear") != std::string::npos || f->protocol == "cyclic")
            s.insert(s.begin() + 3, "strain     " + fmt("%.6g", o.gamma - f->strain_origin));
    } else {
        // Each line a command that runs as typed, within the panel's 23 columns.
        s = {"no configuration", "", "try:", " packing random n=256", " train phimax=1.2",
             " prepare dphi=-1e-3", " shear to=0.2", "or: demo quick"};
    }
    const bool live = session_.busy();
    if (color_) attron(COLOR_PAIR(live ? 4 : 1) | A_BOLD);
    mvaddnstr(r0, c0, live ? "State (live)" : "State", cols);
    if (color_) attroff(COLOR_PAIR(live ? 4 : 1) | A_BOLD);
    for (int i = 0; i < static_cast<int>(s.size()) && i + 1 < rows; ++i)
        mvaddnstr(r0 + 1 + i, c0, s[static_cast<size_t>(i)].c_str(), cols);
}

void Dashboard::draw_plot(int r0, int c0, int rows, int cols, bool pressure,
                          const std::vector<HistoryPoint>& h,
                          const std::vector<std::pair<size_t, size_t>>& runs, size_t sel) {
    if (rows < 5 || cols < 24) return;
    const std::string log = session_.params().plot_log;
    std::vector<BrailleSeries> series;
    auto add = [&](size_t r) {
        BrailleSeries sr;
        for (size_t i = runs[r].first; i < runs[r].second; ++i) {
            sr.x.push_back(h[i].strain);
            sr.y.push_back(pressure ? h[i].pressure : h[i].sigma_xy);
        }
        series.push_back(std::move(sr));
    };
    if (!runs.empty()) {
        add(sel);
        if (sel > 0) add(sel - 1);  // the run before, dimmed behind
    }
    BrailleOptions o;
    o.rows = rows - 4;
    o.log_x = log == "x" || log == "xy";
    o.log_y = log == "y" || log == "xy";
    o.zero_floor = zero_floor_for(pressure ? "pressure" : "sigma_xy");
    o.zero_name = pressure ? "pressure" : "sigma_xy";
    std::string title = pressure ? "P vs strain" : "sigma_xy vs strain";
    if (runs.size() > 1)
        title += "  run " + std::to_string(sel + 1) + "/" + std::to_string(runs.size()) +
                 (sel > 0 ? " (dim: run " + std::to_string(sel) + ")" : "") + " F3/F4";
    o.title = title;
    o.cols = std::max(8, cols - 11);
    const BrailleFigure fig = braille_figure(series, o);
    for (int i = 0; i < static_cast<int>(fig.lines.size()) && i < rows; ++i) {
        const int r = i - fig.canvas_line;
        if (r < 0 || r >= static_cast<int>(fig.front.size())) {
            mvaddnstr(r0 + i, c0, fig.lines[static_cast<size_t>(i)].c_str(), -1);
            continue;
        }
        // Canvas rows cell by cell: the selected run bright, the one before dim.
        const std::string& l = fig.lines[static_cast<size_t>(i)];
        mvaddnstr(r0 + i, c0, l.c_str(),
                  static_cast<int>(byte_at_column(l, static_cast<size_t>(fig.canvas_col))));
        const auto& fr = fig.front[static_cast<size_t>(r)];
        const auto& bk = fig.back[static_cast<size_t>(r)];
        for (size_t c = 0; c < fr.size(); ++c) {
            const bool back_only = fr[c] == 0 && bk[c] != 0;
            if (back_only) attron(A_DIM);
            mvaddstr(r0 + i, c0 + fig.canvas_col + static_cast<int>(c),
                     braille_cell(fr[c] ? fr[c] : bk[c]).c_str());
            if (back_only) attroff(A_DIM);
        }
    }
}

void Dashboard::draw_plots(const Layout& L) {
    if (L.plot_w <= 0) return;
    const auto h = session_.history();
    const auto runs = split_runs(h);
    size_t sel = runs.empty() ? 0 : runs.size() - 1;
    if (run_sel_ >= 0 && !runs.empty()) sel = std::min(static_cast<size_t>(run_sel_), sel);
    if (L.compact) {
        draw_plot(0, L.plot_c0, L.top_h, L.plot_w, tab_ == 1, h, runs, sel);
        return;
    }
    draw_plot(0, L.plot_c0, L.top_h / 2, L.plot_w, false, h, runs, sel);
    draw_plot(L.top_h / 2, L.plot_c0, L.top_h - L.top_h / 2, L.plot_w, true, h, runs, sel);
}

void Dashboard::draw_log(const Layout& L) {
    std::vector<std::string> wrapped;
    std::vector<bool> is_err;
    {
        std::lock_guard lock(log_.mutex);
        for (const auto& l : log_.lines) {
            const bool err = l.find("error") != std::string::npos;
            for (auto& w : wrap_line(l, L.cols)) wrapped.push_back(std::move(w)), is_err.push_back(err);
        }
    }
    const int n = static_cast<int>(wrapped.size());
    log_page_ = std::max(1, L.log_h - 1);
    scroll_ = std::clamp(scroll_, 0, std::max(0, n - L.log_h));
    const int end = n - scroll_, begin = std::max(0, end - L.log_h);
    for (int i = begin; i < end; ++i) {
        const bool err = is_err[static_cast<size_t>(i)];
        if (err && color_) attron(COLOR_PAIR(3));
        mvaddnstr(L.top_h + 1 + (i - begin), 0, wrapped[static_cast<size_t>(i)].c_str(), -1);
        if (err && color_) attroff(COLOR_PAIR(3));
    }
    if (scroll_ > 0) {
        const std::string more = " " + std::to_string(scroll_) + " more lines below (PgDn, End) ";
        if (color_) attron(COLOR_PAIR(2) | A_REVERSE);
        mvaddnstr(L.top_h + L.log_h, std::max(0, L.cols - static_cast<int>(more.size()) - 1),
                  more.c_str(), -1);
        if (color_) attroff(COLOR_PAIR(2) | A_REVERSE);
    }
}

void Dashboard::draw_preview(const Layout& L, const FramePtr& f) {
    if (L.prev_w <= 0) {
        preview_escapes_.clear();
        return;
    }
    const int prev_rows = L.top_h - 1;
    std::string title = "Preview  " + preview_colorings()[color_mode_] + " (F7)";
    if (zoom_ > 1) title += "  zoom " + fmt("%g", zoom_) + "x";
    mvaddnstr(0, L.prev_c0, title.c_str(), L.prev_w);
    if (!f || prev_rows < 2) return;
    box_l_ = std::max(f->config.box.lx(), f->config.box.ly());
    if (cx_ < 0) cx_ = 0.5 * f->config.box.lx(), cy_ = 0.5 * f->config.box.ly();
    const auto now = std::chrono::steady_clock::now();
    // While a job runs its frames arrive faster than a preview is worth redrawing.
    const bool due = !session_.busy() || now - preview_time_ > std::chrono::milliseconds(300);
    const bool changed = f != shown_ || preview_dirty_;
    if (changed && due) {
        PreviewView v;
        v.color = preview_colorings()[color_mode_];
        v.zoom = zoom_, v.cx = cx_, v.cy = cy_;
        RgbImage img;
        if (renderer_) {
            try {
                img = render_preview(*renderer_, *f, v, L.prev_w, 2 * prev_rows);
            } catch (const std::exception& e) {  // no GL here: the rasteriser from now on
                log_.add(std::string("preview: ") + e.what() +
                         " (drawing with the terminal rasteriser instead)");
                renderer_.reset();
            }
        }
        if (!renderer_) img = rasterize_preview(*f, L.prev_w, 2 * prev_rows);
        preview_time_ = now;
        preview_dirty_ = false;
        shown_ = f;
        if (depth_ == ColorDepth::None) {
            preview_escapes_.clear();
            ascii_ = ascii_preview(img);
        } else {
            preview_escapes_ = halfblock_ansi(img, 2, L.prev_c0 + 1, depth_);
        }
    }
    if (depth_ == ColorDepth::None)
        for (int i = 0; i < static_cast<int>(ascii_.size()) && i < prev_rows; ++i)
            mvaddnstr(1 + i, L.prev_c0, ascii_[static_cast<size_t>(i)].c_str(), L.prev_w);
}

void Dashboard::draw() {
    const Layout L = layout();
    erase();
    if (L.rows < 16 || L.cols < 60) {
        mvaddstr(0, 0, "terminal too small for the dashboard (need 60x16)");
        refresh();
        return;
    }
    const bool busy = session_.busy();
    FramePtr f = session_.live_frame();
    if (!f && busy) f = last_;  // a job that has not emitted a frame yet
    // Idle: the run's frame the state came from (the last frame of the job, or `frame N` of
    // a loaded run), when it is the current state: it names the run, step and applied strain,
    // which the re-measured state does not. Looked up once per state change.
    if (!busy && f) {
        if (f != compared_) {
            compared_ = f;
            const FramePtr p = session_.position_frame();
            position_ = p && p->config == f->config ? p : nullptr;
        }
        if (position_) f = position_;
    }
    if (f) last_ = f;
    draw_state(0, 0, L.top_h, L.state_w - 1, f);
    draw_plots(L);

    // Progress / status line.
    const ProgressInfo p = session_.progress();
    const bool narrow = L.cols < 100;  // short panel names leave the progress its numbers
    const int status_w = std::max(8, L.cols - 6 - (!L.compact ? 0 : narrow ? 18 : 30));
    std::string status = p.running ? p.line(static_cast<size_t>(status_w)) : "idle";
    if (color_) attron(COLOR_PAIR(p.paused ? 2 : 1));
    mvhline(L.top_h, 0, ACS_HLINE, L.cols);
    // Compact layout: which panel shows, at the right end of the status line.
    const std::string tabs = !L.compact  ? ""
                             : narrow    ? (tab_ == 0   ? " [sxy] P view F2 "
                                            : tab_ == 1 ? " sxy [P] view F2 "
                                                        : " sxy P [view] F2 ")
                             : tab_ == 0 ? " [sigma_xy] P  preview (F2) "
                             : tab_ == 1 ? " sigma_xy [P]  preview (F2) "
                                         : " sigma_xy  P [preview] (F2) ";
    const int tabs_w = static_cast<int>(tabs.size());
    mvaddnstr(L.top_h, 2, (" " + status + " ").c_str(), std::max(0, L.cols - 4 - tabs_w));
    if (!tabs.empty()) mvaddnstr(L.top_h, L.cols - tabs_w - 1, tabs.c_str(), tabs_w);
    if (color_) attroff(COLOR_PAIR(p.paused ? 2 : 1));

    draw_log(L);
    mvaddnstr(L.rows - 1, 0, ("jamscope> " + line_).c_str(), L.cols - 1);

    // Preview, drawn around ncurses: ncurses never writes those cells, so they survive.
    const bool had = !preview_escapes_.empty();
    const FramePtr before = shown_;
    draw_preview(L, f);
    const bool changed = shown_ != before || (!had && !preview_escapes_.empty());
    move(L.rows - 1, std::min(L.cols - 1, 10 + static_cast<int>(line_.size())));
    refresh();
    // Re-sent after a key too (ncurses may clear to the end of a line it redraws) and once a
    // second in case the terminal lost it (ncurses does not know it is there).
    if (!preview_escapes_.empty() && (changed || key_seen_ || ++ticks_ % 10 == 0)) {
        std::fputs("\x1b" "7", stdout);  // save cursor
        std::fputs(preview_escapes_.c_str(), stdout);
        std::fputs("\x1b" "8", stdout);  // restore cursor
        std::fflush(stdout);
    }
    key_seen_ = false;
}

void Dashboard::submit() {
    const std::string line = line_;
    line_.clear();
    if (line.find_first_not_of(" \t") == std::string::npos) return;
    history_.push_back(line);
    history_pos_ = history_.size();
    log_.add("> " + line);
    scroll_ = 0;  // a new command: back to the newest lines
    std::vector<std::string> statements;
    try {
        statements = split_statements(line);
    } catch (const std::exception& e) {
        log_.add(std::string("error: ") + e.what());
        return;
    }
    for (std::string& st : statements) {  // "a; b": b without the space after the ';'
        st.erase(0, st.find_first_not_of(" \t"));
        st.erase(st.find_last_not_of(" \t") + 1);
    }
    if (statements.empty()) return;
    // `stop` ends what the last line asked for: the command that runs and the rest of its line.
    const std::string& first = statements.front();
    if (!pending_.empty() && first.compare(0, 4, "stop") == 0 &&
        (first.size() == 4 || std::isspace(static_cast<unsigned char>(first[4])))) {
        std::string rest;
        for (const std::string& p : pending_) rest += (rest.empty() ? "" : "; ") + p;
        log_.add("(dropped the rest of the line: " + rest + ")");
        pending_.clear();
    }
    if (!run_logged(first)) return;  // an error ends the line, as in a script
    pending_.insert(pending_.end(), statements.begin() + 1, statements.end());
    run_pending();
}

// Runs one statement, its error into the log; false on an error.
bool Dashboard::run_logged(const std::string& statement) {
    bool ok = true;
    try {
        interp_.run_line(statement, {"<dashboard>", 0});
    } catch (const std::exception& e) {
        log_.add(std::string("error: ") + e.what());
        ok = false;
    }
    if (interp_.quit_requested()) quit_ = true;
    return ok;
}

// The waiting statements, in turn, while nothing runs.
void Dashboard::run_pending() {
    while (!pending_.empty() && !session_.busy() && !quit_) {
        const std::string s = pending_.front();
        pending_.pop_front();
        if (!run_logged(s)) pending_.clear();
    }
}

void Dashboard::zoom_by(double k) {
    zoom_ = std::clamp(zoom_ * k, 1.0, 64.0);
    preview_dirty_ = true;
}

void Dashboard::pan(double dx, double dy) {
    if (box_l_ <= 0) return;
    const double step = 0.25 * box_l_ / zoom_;  // a quarter of the view
    cx_ = std::clamp(cx_ + dx * step, 0.0, box_l_);
    cy_ = std::clamp(cy_ + dy * step, 0.0, box_l_);
    preview_dirty_ = true;
}

void Dashboard::handle_key(int ch) {
    switch (ch) {
        case KEY_RESIZE:
        case 12:  // Ctrl-L
            full_repaint();
            return;
        case '\n':
        case KEY_ENTER:
            submit();
            return;
        case KEY_BACKSPACE:
        case 127:
        case 8:
            if (!line_.empty()) line_.pop_back();
            return;
        case 4:  // Ctrl-D
            if (line_.empty()) quit_ = true;
            return;
        case KEY_UP:
            if (history_pos_ > 0) line_ = history_[--history_pos_];
            return;
        case KEY_DOWN:
            if (history_pos_ + 1 < history_.size()) line_ = history_[++history_pos_];
            else history_pos_ = history_.size(), line_.clear();
            return;
        case KEY_PPAGE:
            scroll_ += log_page_;
            return;
        case KEY_NPAGE:
            scroll_ = std::max(0, scroll_ - log_page_);
            return;
        case KEY_END:
            scroll_ = 0;
            return;
        case KEY_MOUSE: {
            MEVENT ev;
            if (getmouse(&ev) == OK) {
                if (ev.bstate & BUTTON4_PRESSED) scroll_ += 3;
#ifdef BUTTON5_PRESSED
                if (ev.bstate & BUTTON5_PRESSED) scroll_ = std::max(0, scroll_ - 3);
#endif
            }
            return;
        }
        case KEY_F(2):
            tab_ = (tab_ + 1) % 3;
            full_repaint();
            return;
        case KEY_F(3): {
            const auto runs = split_runs(session_.history());
            const long last = static_cast<long>(runs.size()) - 1;
            run_sel_ = std::max(0L, (run_sel_ < 0 ? last : run_sel_) - 1);
            return;
        }
        case KEY_F(4): {
            const auto runs = split_runs(session_.history());
            const long last = static_cast<long>(runs.size()) - 1;
            if (run_sel_ >= 0 && ++run_sel_ >= last) run_sel_ = -1;  // back to following the newest
            return;
        }
        case KEY_F(5):
            zoom_by(2);
            return;
        case KEY_F(6):
            zoom_by(0.5);
            return;
        case KEY_F(7):
            color_mode_ = (color_mode_ + 1) % static_cast<int>(preview_colorings().size());
            preview_dirty_ = true;
            return;
        case KEY_F(8):
            zoom_ = 1, cx_ = -1;
            preview_dirty_ = true;
            return;
        case KEY_SLEFT:
            pan(-1, 0);
            return;
        case KEY_SRIGHT:
            pan(1, 0);
            return;
        case KEY_SR:  // shift-up
            pan(0, 1);
            return;
        case KEY_SF:  // shift-down
            pan(0, -1);
            return;
        case '\t': {
            const Completion c = complete(line_);
            if (c.words.size() == 1) {
                const auto sp = line_.find_last_of(' ');
                line_ = (sp == std::string::npos ? "" : line_.substr(0, sp + 1)) + c.words[0];
                if (line_.back() != '=') line_ += ' ';
            } else if (!c.words.empty()) {
                std::string all;
                for (const auto& w : c.words) all += w + "  ";
                log_.add(all);
            }
            return;
        }
        default:
            if (ch >= 32 && ch < 256) line_ += static_cast<char>(ch);
    }
}

}  // namespace

int run_dashboard(Interpreter& interp, std::ostream& err) {
    Dashboard d(interp);
    const int rc = d.run();
    if (rc != 0) err << "dashboard: this terminal cannot show it (TERM=dumb or unknown); "
                        "use the console or a script\n";
    return rc;
}

}  // namespace jam::tui
