// The session and interpreter in-process, as the console tests drive them: run a line, read its
// last JSON report, or the reason it failed.
#pragma once

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "batch_util.hpp"
#include "json_reader.hpp"
#include "tui/language/interpreter.hpp"
#include "tui/session/session.hpp"

namespace jam::tui::test {

struct Console {
    std::ostringstream out, err;
    Session session{out, err};
    Interpreter interp{session, out};
    Console() { interp.run_line("set progress off", {}); }
    std::string run(const std::string& line) {
        out.str("");
        interp.run_line(line, {"test", 1});
        return out.str();
    }
    // The last line of output that is a JSON object.
    Json json(const std::string& line) { return last_json(run(line)); }
    // The reason `line` failed (a test failure if it did not).
    std::string error(const std::string& line) {
        try {
            run(line);
        } catch (const ScriptError& e) {
            return e.reason();
        }
        ADD_FAILURE() << "'" << line << "' should have failed";
        return {};
    }
};

}  // namespace jam::tui::test
