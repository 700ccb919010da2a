#include "tui/repl.hpp"

#include <fcntl.h>
#include <readline/history.h>
#include <readline/readline.h>
#include <termios.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "tui/command.hpp"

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

// Non-canonical, non-blocking stdin while a foreground command runs, for p/r/s keys.
class KeyPoll {
public:
    KeyPoll() {
        if (tcgetattr(STDIN_FILENO, &saved_) != 0) return;
        termios raw = saved_;
        raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
        raw.c_cc[VMIN] = 0;
        raw.c_cc[VTIME] = 0;
        active_ = tcsetattr(STDIN_FILENO, TCSANOW, &raw) == 0;
    }
    ~KeyPoll() {
        if (active_) tcsetattr(STDIN_FILENO, TCSANOW, &saved_);
    }
    int key() const {
        unsigned char ch;
        return active_ && read(STDIN_FILENO, &ch, 1) == 1 ? ch : -1;
    }

private:
    termios saved_{};
    bool active_ = false;
};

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
           "While a command runs: p pauses, r resumes, s or Ctrl-C stops. "
           "End a line with & to run it in the background.\n";
    out.flush();
    std::unique_ptr<KeyPoll> keys;
    s.set_foreground_poll([&] {
        if (!keys) return;
        for (int k; (k = keys->key()) >= 0;) {
            if (k == 'p') s.control().pause(), err << "\r[paused: r resumes, s stops]\x1b[K\n";
            if (k == 'r') s.control().resume(), err << "\r[resumed]\x1b[K\n";
            if (k == 's' || k == 'q') s.control().request_stop(), err << "\r[stopping]\x1b[K\n";
        }
    });
    int code = 0;
    while (!interp.quit_requested()) {
        char* raw = readline("jamscope> ");
        if (!raw) {  // Ctrl-D
            out << "\n";
            break;
        }
        std::string line(raw);
        std::free(raw);
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        add_history(line.c_str());
        bool background = false;
        const auto last = line.find_last_not_of(" \t");
        if (line[last] == '&') {
            background = true;
            line.resize(last);
        }
        s.set_async(background);
        s.control().reset();  // a Ctrl-C at the idle prompt must not stop the next command
        try {
            keys = background ? nullptr : std::make_unique<KeyPoll>();
            interp.run_line(line, {"<console>", 0});
        } catch (const std::exception& e) {
            err << "error: " << e.what() << "\n";
            code = 1;
        }
        keys.reset();
        s.set_async(false);
        out.flush();
    }
    s.set_foreground_poll({});
    write_history(hist.c_str());
    (void)code;  // interactive errors were reported; leaving the console is success
    return 0;
}

}  // namespace jam::tui
