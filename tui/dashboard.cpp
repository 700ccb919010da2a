#include "tui/dashboard.hpp"

#define NCURSES_WIDECHAR 1
#include <ncurses.h>

#include <clocale>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <mutex>

#include "engine/errors.hpp"
#include "tui/braille.hpp"
#include "tui/preview.hpp"

namespace jam::tui {

namespace {

constexpr size_t kLogLines = 500;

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

// Draws a braille plot of y(gamma) into the rectangle (r0, c0, rows, cols).
void draw_plot(int r0, int c0, int rows, int cols, const std::vector<HistoryPoint>& h, bool pressure,
               const std::string& log) {
    if (rows < 4 || cols < 16) return;
    std::vector<double> x, y;
    for (const auto& p : h) {
        x.push_back(p.strain);
        y.push_back(pressure ? p.pressure : p.sigma_xy);
    }
    BrailleOptions o;
    o.cols = cols - 10;
    o.rows = rows - 3;
    o.log_x = log == "x" || log == "xy";
    o.log_y = log == "y" || log == "xy";
    o.title = pressure ? "P vs gamma" : "sigma_xy vs gamma";
    const auto lines = braille_plot(x, y, o);
    for (int i = 0; i < static_cast<int>(lines.size()) && i < rows; ++i)
        mvaddstr(r0 + i, c0, lines[static_cast<size_t>(i)].c_str());
}

class Dashboard {
public:
    Dashboard(Interpreter& interp) : interp_(interp), session_(interp.session()) {}
    int run();

private:
    void draw();
    void draw_state(int r0, int c0, int rows, int cols);
    void handle_key(int ch);
    void submit();

    Interpreter& interp_;
    Session& session_;
    Log log_;
    std::string line_;
    std::vector<std::string> history_;
    size_t history_pos_ = 0;
    bool quit_ = false;
    bool color_ = false;
    ColorDepth depth_ = ColorDepth::None;
    FramePtr shown_;          // frame of the preview on screen
    bool preview_dirty_ = true;
    std::string preview_escapes_;
    long ticks_ = 0;
};

int Dashboard::run() {
    std::setlocale(LC_ALL, "");
    if (const char* t = std::getenv("TERM"); !t || std::strcmp(t, "dumb") == 0) return 1;
    if (!newterm(nullptr, stdout, stdin)) return 1;
    cbreak();  // Ctrl-C still raises SIGINT: the app's handler stops the running command
    noecho();
    keypad(stdscr, TRUE);
    timeout(100);
    depth_ = detect_color_depth(0);
    color_ = depth_ != ColorDepth::None && has_colors();
    if (color_) {
        start_color();
        use_default_colors();
        init_pair(1, COLOR_CYAN, -1);
        init_pair(2, COLOR_YELLOW, -1);
        init_pair(3, COLOR_RED, -1);
    }
    if (color_ && COLORS < 256 && depth_ == ColorDepth::Ansi256) depth_ = ColorDepth::None;
    session_.set_printer([this](const std::string& s) { log_.add(s); });
    session_.set_async(true);
    const auto saved_dashboard = interp_.on_dashboard;
    interp_.on_dashboard = [] { throw InputError("dashboard: already open"); };
    log_.add("jamscope dashboard: type commands below (help, demo quick, shear to=0.1 ...); "
             "pause/resume/stop act on the running command; quit or Ctrl-D leaves.");
    while (!quit_ && !interp_.quit_requested()) {
        draw();
        const int ch = getch();
        if (ch == ERR) continue;
        handle_key(ch);
    }
    endwin();
    delscreen(nullptr);  // paired with newterm (ncurses tolerates the null screen pointer)
    session_.set_printer({});
    session_.set_async(false);
    interp_.on_dashboard = saved_dashboard;
    return 0;
}

void Dashboard::draw_state(int r0, int c0, int rows, int cols) {
    const FramePtr f = session_.live_frame();
    std::vector<std::string> s;
    if (f) {
        const Observables& o = f->obs;
        s = {"n          " + std::to_string(o.n),
             "phi        " + fmt("%.6f", o.phi),
             "gamma      " + fmt("%.6g", o.gamma),
             "U/N        " + fmt("%.4e", o.energy),
             "P          " + fmt("%.4e", o.pressure),
             "sigma_xy   " + fmt("%.4e", o.sigma_xy),
             "z          " + fmt("%.4f", o.z),
             "rattlers   " + std::to_string(o.n_rattlers),
             "contacts   " + std::to_string(o.n_contacts),
             "mean |f|   " + fmt("%.3e", o.mean_force),
             "iterations " + std::to_string(o.iterations),
             "stop       " + (o.stop_reason.empty() ? std::string("-") : o.stop_reason)};
    } else {
        s = {"no configuration", "", "try: packing random n=256", "     train phimax=1.2",
             "     shear to=0.2", "or:  demo quick"};
    }
    if (color_) attron(COLOR_PAIR(1) | A_BOLD);
    mvaddnstr(r0, c0, "State", cols);
    if (color_) attroff(COLOR_PAIR(1) | A_BOLD);
    for (int i = 0; i < static_cast<int>(s.size()) && i + 1 < rows; ++i)
        mvaddnstr(r0 + 1 + i, c0, s[static_cast<size_t>(i)].c_str(), cols);
}

void Dashboard::draw() {
    int rows, cols;
    getmaxyx(stdscr, rows, cols);
    erase();
    if (rows < 12 || cols < 50) {
        mvaddstr(0, 0, "terminal too small for the dashboard (need 50x12)");
        refresh();
        return;
    }
    const int log_h = std::max(5, rows / 4);
    const int top_h = rows - log_h - 2;
    const int state_w = 26;
    // Preview: square-ish in pixels; a cell is two pixels tall and about half as wide as tall.
    const int prev_w = std::min(top_h * 2, std::max(10, (cols - state_w) / 3));
    const int plot_w = cols - state_w - prev_w - 2;
    draw_state(0, 0, top_h, state_w - 1);
    const auto h = session_.history();
    const std::string log = session_.params().plot_log;
    draw_plot(0, state_w, top_h / 2, plot_w, h, false, log);
    draw_plot(top_h / 2, state_w, top_h - top_h / 2, plot_w, h, true, log);

    // Progress / status line.
    const ProgressInfo p = session_.progress();
    std::string status = p.running ? p.line() : "idle";
    if (color_) attron(COLOR_PAIR(p.paused ? 2 : 1));
    mvhline(top_h, 0, ACS_HLINE, cols);
    mvaddnstr(top_h, 2, (" " + status + " ").c_str(), cols - 4);
    if (color_) attroff(COLOR_PAIR(p.paused ? 2 : 1));

    // Log pane.
    {
        std::lock_guard lock(log_.mutex);
        const int n = static_cast<int>(log_.lines.size());
        for (int i = 0; i < log_h && i < n; ++i) {
            const std::string& l = log_.lines[static_cast<size_t>(n - std::min(n, log_h) + i)];
            const bool err = l.find("error") != std::string::npos;
            if (err && color_) attron(COLOR_PAIR(3));
            mvaddnstr(top_h + 1 + i, 0, l.c_str(), cols);
            if (err && color_) attroff(COLOR_PAIR(3));
        }
    }
    mvaddnstr(rows - 1, 0, ("jamscope> " + line_).c_str(), cols - 1);

    // Preview, drawn around ncurses: ncurses never writes those cells, so they survive.
    const FramePtr f = session_.live_frame();
    const int prev_rows = top_h - 1, prev_col0 = cols - prev_w;
    const bool changed = f && (f != shown_ || preview_dirty_);
    if (changed) {
        const RgbImage img = rasterize_preview(*f, prev_w, 2 * prev_rows);
        if (depth_ == ColorDepth::None) {
            preview_escapes_.clear();
            const auto lines = ascii_preview(img);
            for (int i = 0; i < static_cast<int>(lines.size()); ++i)
                mvaddnstr(1 + i, prev_col0, lines[static_cast<size_t>(i)].c_str(), prev_w);
        } else {
            preview_escapes_ = halfblock_ansi(img, 2, prev_col0 + 1, depth_);
        }
        shown_ = f;
    } else if (f && depth_ == ColorDepth::None) {
        const auto lines = ascii_preview(rasterize_preview(*f, prev_w, 2 * prev_rows));
        for (int i = 0; i < static_cast<int>(lines.size()); ++i)
            mvaddnstr(1 + i, prev_col0, lines[static_cast<size_t>(i)].c_str(), prev_w);
    }
    mvaddnstr(0, prev_col0, "Preview", prev_w);
    move(rows - 1, std::min(cols - 1, 10 + static_cast<int>(line_.size())));
    refresh();
    if (!preview_escapes_.empty() && (changed || ++ticks_ % 10 == 0)) {
        // Re-sent once a second too, in case the terminal lost it (ncurses does not know it).
        std::fputs("\x1b" "7", stdout);  // save cursor
        std::fputs(preview_escapes_.c_str(), stdout);
        std::fputs("\x1b" "8", stdout);  // restore cursor
        std::fflush(stdout);
    }
    preview_dirty_ = false;
}

void Dashboard::submit() {
    const std::string line = line_;
    line_.clear();
    if (line.find_first_not_of(" \t") == std::string::npos) return;
    history_.push_back(line);
    history_pos_ = history_.size();
    log_.add("> " + line);
    try {
        interp_.run_line(line, {"<dashboard>", 0});
    } catch (const std::exception& e) {
        log_.add(std::string("error: ") + e.what());
    }
    if (interp_.quit_requested()) quit_ = true;
}

void Dashboard::handle_key(int ch) {
    switch (ch) {
        case KEY_RESIZE:
            clear();
            preview_dirty_ = true;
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
        case 12:  // Ctrl-L
            clear();
            preview_dirty_ = true;
            return;
        case KEY_UP:
            if (history_pos_ > 0) line_ = history_[--history_pos_];
            return;
        case KEY_DOWN:
            if (history_pos_ + 1 < history_.size()) line_ = history_[++history_pos_];
            else history_pos_ = history_.size(), line_.clear();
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
