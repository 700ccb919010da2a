#include "tui/frontends/repl.hpp"

#include <fcntl.h>
#include <readline/history.h>
#include <readline/readline.h>
#include <termios.h>
#include <unistd.h>

#include <sys/select.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "tui/language/parser.hpp"
#include "tui/language/command_table.hpp"
#include "tui/session/signals.hpp"

namespace jam::tui {

namespace {

std::string history_path() {
    const char* home = std::getenv("HOME");
    return std::string(home && *home ? home : ".") + "/.jamscope_history";
}

// readline's completion interface is C with global state; the candidate list lives here only
// for the duration of one completion call.
std::vector<std::string>* g_candidates = nullptr;

char* candidate_generator(const char*, int state) {
    static size_t index;
    if (state == 0) index = 0;
    if (!g_candidates || index >= g_candidates->size()) return nullptr;
    return strdup((*g_candidates)[index++].c_str());
}

char** attempt_completion(const char* text, int start, int) {
    const std::string prefix(rl_line_buffer, static_cast<size_t>(start));
    Completion c = complete(prefix + text);
    // Keys end in '=' and flags are whole words: no trailing space after "key=".
    rl_completion_append_character = ' ';
    if (c.words.size() == 1 && c.words[0].back() == '=') rl_completion_append_character = '\0';
    if (c.words.empty()) {
        rl_attempted_completion_over = c.files ? 0 : 1;  // 0: readline completes file names
        return nullptr;
    }
    static std::vector<std::string> holder;
    holder = std::move(c.words);
    g_candidates = &holder;
    rl_attempted_completion_over = 1;
    char** m = rl_completion_matches(text, candidate_generator);
    g_candidates = nullptr;
    return m;
}

// Typed lines while a command runs in the foreground. The terminal is put in non-canonical
// mode without echo (signals stay on, so Ctrl-C still raises SIGINT); keys are collected into a
// line with the usual editing keys (Backspace, Ctrl-U, Ctrl-W; arrow and function keys are
// ignored), shown after the progress line, and handed over whole on Enter. A key alone never
// acts: `pause` is read as the word.
class LineInput {
public:
    LineInput() {
        if (tcgetattr(STDIN_FILENO, &saved_) != 0) return;
        termios raw = saved_;
        raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
        raw.c_cc[VMIN] = 0;
        raw.c_cc[VTIME] = 0;
        active_ = tcsetattr(STDIN_FILENO, TCSANOW, &raw) == 0;
    }
    ~LineInput() {
        if (active_) tcsetattr(STDIN_FILENO, TCSANOW, &saved_);
    }
    LineInput(const LineInput&) = delete;
    LineInput& operator=(const LineInput&) = delete;

    // Reads what was typed since the last call; returns the lines completed by Enter.
    std::vector<std::string> poll() {
        std::vector<std::string> lines;
        unsigned char buf[256];
        ssize_t n;
        while (active_ && (n = read(STDIN_FILENO, buf, sizeof buf)) > 0)
            for (ssize_t i = 0; i < n; ++i) key(buf[i], lines);
        return lines;
    }
    const std::string& typed() const { return line_; }
    // Hands over the unfinished line (for the next prompt) and forgets it.
    std::string take_typed() { return std::exchange(line_, std::string()); }

private:
    void key(unsigned char ch, std::vector<std::string>& lines) {
        // Escape sequences (arrows, function keys): ESC [ params final, ESC O x, or ESC x.
        if (escape_ == 1) {
            escape_ = ch == '[' ? 2 : ch == 'O' ? 3 : 0;
            return;
        }
        if (escape_ == 2) {
            if (ch >= 0x40 && ch <= 0x7e) escape_ = 0;
            return;
        }
        if (escape_ == 3) {
            escape_ = 0;
            return;
        }
        switch (ch) {
            case 0x1b: escape_ = 1; return;
            case '\r':
            case '\n': lines.push_back(take_typed()); return;
            case 127:
            case 8:  // Backspace: one character (a UTF-8 sequence as a whole)
                while (!line_.empty() && (static_cast<unsigned char>(line_.back()) & 0xc0) == 0x80)
                    line_.pop_back();
                if (!line_.empty()) line_.pop_back();
                return;
            case 21: line_.clear(); return;  // Ctrl-U
            case 23: {                       // Ctrl-W: the last word
                const auto end = line_.find_last_not_of(' ');
                const auto sp = end == std::string::npos ? end : line_.find_last_of(' ', end);
                line_.resize(sp == std::string::npos ? 0 : sp + 1);
                return;
            }
            default:
                if (ch == '\t') ch = ' ';
                if (ch >= 32) line_ += static_cast<char>(ch);
        }
    }
    termios saved_{};
    bool active_ = false;
    int escape_ = 0;  // 0 none, 1 after ESC, 2 in ESC [ ..., 3 after ESC O
    std::string line_;
};

// Whether a line typed while `running` runs in the foreground may run now: job control, show,
// status, help, echo, variables; not `wait` (the console is waiting already) nor anything that
// needs the state or runs other commands. Empty: it may; else the refusal.
std::string refusal_while_running(const std::string& line, const std::string& running) {
    std::vector<std::string> stmts;
    try {
        stmts = split_statements(line);
    } catch (const std::exception&) {
        return "";  // the interpreter reports the syntax error
    }
    for (const std::string& text : stmts) {
        Statement st;
        try {
            st = parse_statement(text);
        } catch (const std::exception&) {
            continue;  // likewise (or a ${variable} that only the interpreter expands)
        }
        if (st.is_assignment) continue;
        const CommandSpec& spec = *st.command.spec;
        if (spec.name == "wait")
            return "wait: already waiting for '" + running +
                   "', which runs in the foreground (stop or Ctrl-C ends it now)";
        const bool language = spec.builtin != nullptr && spec.run == nullptr &&
                              spec.name != "include" && spec.name != "demo" &&
                              spec.name != "dashboard";
        if (!spec.while_busy && !language)
            return spec.name + ": '" + running +
                   "' is running in the foreground; while it runs, type pause, resume, stop, "
                   "show or status (or press Ctrl-C to stop it), then run this when it ends. "
                   "A line that ends in '&' runs in the background and keeps the prompt";
    }
    return "";
}

// Background output while the prompt is up. Session::print() may be called from the worker
// thread at any time; readline is not thread-safe, so a message is queued and the console
// thread is woken through a pipe; it then erases the prompt and the half-typed line, prints the
// message and redraws both (readline's callback interface keeps the line across this).
class AsyncPrinter {
public:
    explicit AsyncPrinter(std::ostream& out) : out_(out) {
        if (pipe(fds_) == 0) {
            fcntl(fds_[0], F_SETFL, O_NONBLOCK);
            fcntl(fds_[1], F_SETFL, O_NONBLOCK);
        } else {
            fds_[0] = fds_[1] = -1;
        }
    }
    ~AsyncPrinter() {
        for (int fd : fds_)
            if (fd >= 0) close(fd);
    }
    int wake_fd() const { return fds_[0]; }
    // While the prompt is up, messages are queued; otherwise they go straight out.
    void set_prompt_active(bool on) {
        std::lock_guard lock(mutex_);
        prompt_active_ = on;
    }
    void print(const std::string& text) {
        std::lock_guard lock(mutex_);
        if (!prompt_active_ || fds_[1] < 0) {
            write_out(text);
            return;
        }
        pending_.push_back(text);
        const char c = 'x';
        (void)!write(fds_[1], &c, 1);
    }
    // On the console thread, with the readline callback handler installed.
    void flush_pending() {
        char buf[64];
        while (fds_[0] >= 0 && read(fds_[0], buf, sizeof buf) > 0) {
        }
        std::vector<std::string> msgs;
        {
            std::lock_guard lock(mutex_);
            msgs.swap(pending_);
        }
        if (msgs.empty()) return;
        rl_clear_visible_line();
        for (const auto& m : msgs) write_out(m);
        rl_forced_update_display();
    }

private:
    void write_out(const std::string& text) {
        if (text.empty()) return;
        out_ << text;
        if (text.back() != '\n') out_ << '\n';
        out_.flush();
    }
    std::ostream& out_;
    std::mutex mutex_;
    bool prompt_active_ = false;
    std::vector<std::string> pending_;
    int fds_[2] = {-1, -1};
};

// The line readline's callback interface hands over (one at a time).
struct LineSlot {
    bool ready = false, eof = false;
    std::string text;
};
LineSlot* g_line = nullptr;

extern "C" void on_line(char* raw) {
    // Removed here, inside the handler: left installed, readline draws the prompt for the next
    // line as soon as this returns, and what the command prints lands on top of it
    // ("pausedpe>").
    rl_callback_handler_remove();
    if (!g_line) return;
    g_line->ready = true;
    if (!raw) {
        g_line->eof = true;
        return;
    }
    g_line->text = raw;
    std::free(raw);
}

}  // namespace

int run_repl(Interpreter& interp, std::ostream& out, std::ostream& err) {
    Session& s = interp.session();
    const std::string hist = history_path();
    using_history();
    stifle_history(2000);
    read_history(hist.c_str());
    rl_readline_name = "jamscope";
    rl_attempted_completion_function = attempt_completion;
    rl_basic_word_break_characters = const_cast<char*>(" \t\n;");

    out << "jamscope " JAM_VERSION " -- soft-disk jamming under AQS shear. "
           "Type help, or demo; Tab completes.\n"
           "While a command runs, type pause, resume, stop, show or status (and Enter); "
           "Ctrl-C stops it. End a line with & to run it in the background.\n";
    out.flush();
    AsyncPrinter printer(out);
    s.set_printer([&](const std::string& text) { printer.print(text); });
    std::unique_ptr<LineInput> typing;
    std::string carried;  // typed during a foreground run, not yet entered: the next prompt's
    s.set_foreground_poll([&]() -> std::string {
        if (!typing) return {};
        for (const std::string& line : typing->poll()) {
            if (line.find_first_not_of(" \t") == std::string::npos) continue;
            const std::string running = s.progress().command;
            s.print("jamscope (" + running + ")> " + line);
            add_history(line.c_str());
            try {
                if (const std::string no = refusal_while_running(line, running); !no.empty())
                    err << "error: " << no << "\n";
                else
                    interp.run_line(line, {"<console>", 0});
            } catch (const std::exception& e) {
                err << "error: " << e.what() << "\n";
            }
        }
        return typing->typed();
    });
    LineSlot slot;
    g_line = &slot;
    const char* prompt = "jamscope> ";
    while (!interp.quit_requested() && !termination_signal()) {
        s.set_printer([&](const std::string& text) { printer.print(text); });  // again after `dashboard`
        slot = LineSlot{};
        rl_callback_handler_install(prompt, on_line);
        if (!carried.empty()) {  // typed during the last run and not entered: still there
            rl_insert_text(carried.c_str());
            rl_redisplay();
            carried.clear();
        }
        printer.set_prompt_active(true);
        printer.flush_pending();  // messages that came while the last command ran
        while (!slot.ready) {
            fd_set fds;
            FD_ZERO(&fds);
            FD_SET(STDIN_FILENO, &fds);
            int maxfd = STDIN_FILENO;
            if (printer.wake_fd() >= 0) {
                FD_SET(printer.wake_fd(), &fds);
                maxfd = std::max(maxfd, printer.wake_fd());
            }
            const int r = select(maxfd + 1, &fds, nullptr, nullptr, nullptr);
            if (r < 0) {
                if (errno != EINTR || termination_signal()) break;
                // Ctrl-C at the prompt (the app's handler requested a stop): with nothing
                // running, drop the half-typed line and start a fresh prompt, as a shell does.
                // With a background job running, the stop request stops it.
                if (s.control().stop_requested() && !s.busy()) {
                    s.control().reset();
                    rl_free_line_state();
                    rl_replace_line("", 0);
                    rl_crlf();
                    rl_on_new_line();
                    rl_redisplay();
                }
                continue;
            }
            if (printer.wake_fd() >= 0 && FD_ISSET(printer.wake_fd(), &fds))
                printer.flush_pending();
            if (FD_ISSET(STDIN_FILENO, &fds)) rl_callback_read_char();
        }
        printer.set_prompt_active(false);
        if (!slot.ready) rl_callback_handler_remove();  // on_line removed it otherwise
        if (termination_signal()) {  // SIGTERM or SIGHUP: leave; the app closes the files
            out << "\n";
            break;
        }
        if (!slot.ready || slot.eof) {  // Ctrl-D (or stdin gone)
            out << "\n";
            break;
        }
        std::string line = slot.text;
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        add_history(line.c_str());
        bool background = false;
        const auto last = line.find_last_not_of(" \t");
        if (line[last] == '&') {
            background = true;
            line.resize(last);
        }
        s.set_async(background);
        // A Ctrl-C at the idle prompt must not stop the next command; but a paused (or
        // stopping) background job keeps its state across typed lines until resume/stop.
        if (!s.busy()) s.control().reset();
        try {
            typing = background ? nullptr : std::make_unique<LineInput>();
            interp.run_line(line, {"<console>", 0});
        } catch (const std::exception& e) {
            err << "error: " << e.what() << "\n";
        }
        if (typing) carried = typing->take_typed();
        typing.reset();
        s.set_async(false);
        out.flush();
    }
    g_line = nullptr;
    s.set_foreground_poll({});
    s.set_printer({});
    write_history(hist.c_str());
    return 0;  // interactive errors were reported; leaving the console is success
}

}  // namespace jam::tui
