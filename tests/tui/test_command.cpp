// Parser unit tests: every error message the parser can give, prefixes, variables, quoting,
// completion, and that help and docs/console.md come from the one command table.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tui/outputs/braille_plot.hpp"
#include "tui/language/parser.hpp"
#include "tui/language/json.hpp"

namespace jam::tui {
namespace {

Command parse(const std::string& s) {
    const Statement st = parse_statement(s);
    EXPECT_FALSE(st.is_assignment) << s;
    return st.command;
}

// The ParseError message of `line` ("" if it parses).
std::string error_of(const std::string& line, const Variables& vars = {}) {
    try {
        parse_line(line, vars);
    } catch (const ParseError& e) {
        return e.what();
    }
    return "";
}

TEST(Parser, TypedKeysAndDefaults) {
    const Command c = parse("packing random n=400 phi=0.84 seed=7");
    EXPECT_EQ(c.name, "packing random");
    EXPECT_EQ(c.integer("n"), 400);
    EXPECT_DOUBLE_EQ(c.number("phi"), 0.84);
    EXPECT_TRUE(c.given("seed"));
    EXPECT_FALSE(c.given("ratio"));
    EXPECT_DOUBLE_EQ(c.number("ratio"), 1.4);  // default from the table
    EXPECT_DOUBLE_EQ(c.number("large_fraction"), 0.5);
    EXPECT_EQ(parse("packing random n=1e3").integer("n"), 1000);  // 1e3 is an integer
}

TEST(Parser, PrefixesOfCommandsSubcommandsKeysAndChoices) {
    EXPECT_EQ(parse("pack rand n=10").name, "packing random");
    EXPECT_EQ(parse("she to=1").name, "shear");
    EXPECT_EQ(parse("insp c 1 2").name, "inspect contact");
    EXPECT_EQ(parse("minimise").name, "minimize");  // alias
    EXPECT_EQ(parse("exit").name, "quit");
    const Command m = parse("min alg=b stab=sh");
    EXPECT_EQ(m.str("algorithm"), "bitzek");
    EXPECT_EQ(m.str("stabilize"), "shear");
    // An exact key wins over a longer one with the same prefix.
    EXPECT_DOUBLE_EQ(parse("shear to=1 dgamma=1e-3").number("dgamma"), 1e-3);
    EXPECT_EQ(parse("frame ne").args[0].text, "next");
    EXPECT_EQ(parse("frame 12").args[0].integer, 12);
    EXPECT_EQ(parse("show --js").flags.count("json"), 1u);
}

TEST(Parser, SetForms) {
    EXPECT_EQ(parse("set phi 0.85").name, "set phi");
    EXPECT_DOUBLE_EQ(parse("set phi 0.85").args[0].number, 0.85);
    const Command p = parse("set ftol 1e-12");
    EXPECT_EQ(p.name, "set");
    EXPECT_EQ(p.args[0].text, "ftol");
    EXPECT_DOUBLE_EQ(p.args[1].number, 1e-12);
    EXPECT_EQ(parse("set var x 1 2 3").args[1].text, "1 2 3");
    EXPECT_TRUE(parse("set progress off").args[1].given);
}

TEST(ParserErrors, Commands) {
    EXPECT_EQ(error_of("shaer to=1"),
              "unknown command 'shaer' (did you mean 'shear'?); type 'help' for the list");
    EXPECT_EQ(error_of("xyzzy"), "unknown command 'xyzzy'; type 'help' for the list");
    EXPECT_EQ(error_of("sh to=1"), "ambiguous command 'sh': could be shear, show");
    EXPECT_EQ(error_of("packing"), "packing: missing sub-command (expected random)");
    EXPECT_EQ(error_of("packing lattice"),
              "packing: unknown sub-command 'lattice' (expected random)");
    EXPECT_EQ(error_of("inspect pq 1"),
              "inspect: unknown sub-command 'pq' (expected particle or contact or rattlers)");
    EXPECT_EQ(error_of("set p 1"), "set: ambiguous 'p': could be phi, progress, plot_log");
    EXPECT_EQ(error_of("--json"), "a line starts with a command, not the flag '--json'");
}

TEST(ParserErrors, Keys) {
    EXPECT_EQ(error_of("shear to=1 dgama=1e-3"),
              "shear: unknown key 'dgama' (did you mean 'dgamma'?) (keys: to, dgamma, "
              "dgamma_first, gamma_switch, dgamma_max, per_decade, amplitude, cycles, pressure, "
              "frame_every, checkpoint, checkpoint_every, continue)");
    EXPECT_EQ(error_of("shear dgamma_=1"),
              "shear: ambiguous key 'dgamma_': could be dgamma_first, dgamma_max");
    EXPECT_EQ(error_of("pause x=1"), "pause: unknown key 'x' (this command takes no keys)");
    EXPECT_EQ(error_of("shear to=1 to=2"), "shear: key 'to' given twice");
    EXPECT_EQ(error_of("shear to="), "shear: key 'to' needs a value");
    EXPECT_EQ(error_of("prepare"),
              "prepare: missing key dphi= (usage: prepare dphi=X "
              "[stabilize=shear|none] [--json])");
}

TEST(ParserErrors, Values) {
    EXPECT_EQ(error_of("shear to=abc"), "shear: key 'to' expects a number, got 'abc'");
    EXPECT_EQ(error_of("shear to=nan"), "shear: key 'to' expects a number, got 'nan'");
    EXPECT_EQ(error_of("shear to=-1"), "shear: key 'to' must be > 0, got -1");
    EXPECT_EQ(error_of("packing random n=1"), "packing random: key 'n' must be [6, 1e+07], got 1");
    EXPECT_EQ(error_of("packing random n=2.5"),
              "packing random: key 'n' expects an integer, got '2.5'");
    EXPECT_EQ(
        error_of("minimize algorithm=fire3"),
        "minimize: key 'algorithm' must be one of fire2, lammps, bitzek, got 'fire3' (did you "
        "mean "
        "'fire2'?)");
    EXPECT_EQ(parse("render a.png color=p").str("color"), "pressure");
    EXPECT_EQ(error_of("save a.x format=c"),
              "save: key 'format': ambiguous 'c': could be checkpoint, csv");
    EXPECT_EQ(error_of("render a.png forces=maybe"),
              "render: key 'forces' expects on or off, got 'maybe'");
    EXPECT_EQ(error_of("set ftol abc"), "set: parameter 'ftol' expects a number, got 'abc'");
    EXPECT_EQ(error_of("set phi 0"), "set phi: argument VALUE must be (0, 4], got 0");
}

TEST(ParserErrors, ArgumentsAndFlags) {
    EXPECT_EQ(error_of("inspect particle"),
              "inspect particle: missing argument I (usage: inspect particle I [--json])");
    EXPECT_EQ(error_of("pause now"), "pause: unexpected argument 'now' (usage: pause)");
    EXPECT_EQ(error_of("frame nope"),
              "frame: argument WHICH expects an integer or next|prev|first|last, got 'nope'");
    EXPECT_EQ(error_of("frame 1.5"),
              "frame: argument WHICH expects an integer or next|prev|first|last, got '1.5'");
    EXPECT_EQ(error_of("inspect particle -1"), "inspect particle: argument I must be >= 0, got -1");
    EXPECT_EQ(error_of("show --jsn"),
              "show: unknown flag '--jsn' (did you mean '--json'?) (flags: --json)");
    EXPECT_EQ(error_of("pause --json"),
              "pause: unknown flag '--json' (this command takes no flags)");
    EXPECT_EQ(error_of("show nothing"),
              "show: argument WHAT must be one of state, params, vars, progress, run, history, "
              "got 'nothing'");
    EXPECT_EQ(error_of("set nosuch 1").rfind("set: argument PARAM must be one of ftol,", 0), 0u);
    EXPECT_EQ(error_of("demo nosuch"),
              "demo: argument NAME must be one of shear_jamming, shear_melting, teaching, quick, "
              "got 'nosuch'");
}

TEST(Parser, RecordStopIsAWordButNotAPrefix) {
    EXPECT_EQ(parse("record stop").args[0].text, "stop");
    EXPECT_EQ(parse("record s.mp4").args[0].text, "s.mp4");
    EXPECT_EQ(parse("record st").args[0].text, "st");  // a file name, not "stop"
}

TEST(Variables, ExpansionDefaultsAndErrors) {
    const Variables v = {{"phimax", "1.2"}, {"out", "my dir"}};
    EXPECT_EQ(expand_variables("train phimax=${phimax}", v), "train phimax=1.2");
    EXPECT_EQ(expand_variables("x ${n:-300} ${phimax:-9}", v), "x 300 1.2");
    EXPECT_EQ(expand_variables("echo '${phimax}'", v), "echo '${phimax}'");  // single quotes
    EXPECT_EQ(expand_variables("echo \"${phimax}\"", v), "echo \"1.2\"");
    EXPECT_EQ(expand_variables("echo # ${nope}", v), "echo # ${nope}");  // comment untouched
    EXPECT_EQ(error_of("echo ${phimx}", v),
              "undefined variable 'phimx' (did you mean 'phimax'?); define it with phimx = VALUE");
    EXPECT_EQ(error_of("echo ${a", v), "unterminated '${' at column 6");
    EXPECT_EQ(error_of("echo ${1a}", v), "bad variable name '1a' in ${...} at column 6");
}

TEST(Variables, Assignments) {
    auto st = parse_statement("phimax = 1.2");
    ASSERT_TRUE(st.is_assignment);
    EXPECT_EQ(st.assignment.name, "phimax");
    EXPECT_EQ(st.assignment.value, "1.2");
    st = parse_statement("label=a b");
    ASSERT_TRUE(st.is_assignment);
    EXPECT_EQ(st.assignment.value, "a b");
    EXPECT_EQ(error_of("1x = 3"),
              "bad variable name '1x' (letters, digits and _, not starting with a digit)");
    // Assignments are visible later on the same line.
    const auto sts = parse_line("n = 64; packing random n=${n}", {});
    ASSERT_EQ(sts.size(), 2u);
    EXPECT_EQ(sts[1].command.integer("n"), 64);
}

TEST(Lexer, CommentsSemicolonsQuotes) {
    EXPECT_EQ(split_statements("show; show --json # a comment; not a statement").size(), 2u);
    EXPECT_TRUE(split_statements("   # only a comment").empty());
    EXPECT_EQ(parse("load \"my file.h5\"").args[0].text, "my file.h5");
    EXPECT_EQ(parse("load 'a;b#c.h5'").args[0].text, "a;b#c.h5");
    EXPECT_EQ(parse("echo a=b --c").args[0].text, "a=b --c");  // rest-of-line text
    EXPECT_EQ(error_of("load \"oops"), "unterminated \" quote starting at column 6");
    EXPECT_EQ(error_of("echo 'x"), "unterminated ' quote starting at column 6");
}

TEST(Help, EveryCommandAndKeyIsDocumented) {
    const std::string all = help_text("");
    for (const CommandSpec& c : command_table()) {
        EXPECT_NE(all.find(c.name), std::string::npos) << c.name;
        const std::string h = help_text(c.name);
        EXPECT_NE(h.find("usage: " + c.name), std::string::npos) << c.name;
        for (const ValueSpec& k : c.keys) {
            EXPECT_NE(h.find(k.name + "="), std::string::npos) << c.name << " " << k.name;
            EXPECT_FALSE(k.doc.empty()) << c.name << " " << k.name;
        }
        for (const FlagSpec& f : c.flags) EXPECT_NE(h.find("--" + f.name), std::string::npos);
    }
    for (const ValueSpec& p : parameter_table())
        EXPECT_NE(help_text(p.name).find(p.doc), std::string::npos) << p.name;
    EXPECT_NE(help_text("she").find("usage: shear"), std::string::npos);         // prefix
    EXPECT_NE(help_text("inspect").find("inspect contact"), std::string::npos);  // group
    EXPECT_THROW(help_text("sh"), ParseError);
    EXPECT_EQ(help_text("\r"), help_text(""));  // fuzzer find: whitespace-only topic
    try {
        help_text("sheer");
        FAIL();
    } catch (const ParseError& e) {
        EXPECT_STREQ(e.what(), "help: no command or parameter 'sheer' (did you mean 'shear'?)");
    }
}

TEST(Help, DefaultsParseUnderTheirOwnSpec) {
    // A default that does not satisfy its own type or range would make every command fail.
    for (const CommandSpec& c : command_table())
        for (const ValueSpec& k : c.keys)
            if (!k.default_text.empty()) {
                EXPECT_NO_THROW(convert_value(k, k.default_text, c.name))
                    << c.name << " " << k.name;
            }
    for (const ValueSpec& p : parameter_table())
        EXPECT_NO_THROW(convert_value(p, p.default_text, p.name)) << p.name;
}

TEST(Docs, ConsoleReferenceIsGeneratedFromTheTable) {
    std::ifstream in(JAM_SOURCE_DIR "/docs/console.md");
    ASSERT_TRUE(in) << "docs/console.md missing";
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_EQ(ss.str(), reference_markdown())
        << "docs/console.md is stale: regenerate with jamscope --reference-markdown";
}

TEST(Completion, CommandsKeysChoicesFiles) {
    auto words = [](const std::string& s) { return complete(s).words; };
    EXPECT_EQ(words("sh"), (std::vector<std::string>{"shear", "show"}));
    EXPECT_EQ(words("packing "), (std::vector<std::string>{"random"}));
    EXPECT_EQ(words("shear dg"),
              (std::vector<std::string>{"dgamma=", "dgamma_first=", "dgamma_max="}));
    EXPECT_EQ(
        words("minimize algorithm="),
        (std::vector<std::string>{"algorithm=fire2", "algorithm=lammps", "algorithm=bitzek"}));
    EXPECT_EQ(words("show --"), (std::vector<std::string>{"--json"}));
    EXPECT_EQ(words("frame n"), (std::vector<std::string>{"next"}));
    EXPECT_TRUE(complete("load ").files);
    EXPECT_FALSE(complete("shear ").files);
    // Keys already given are not offered again.
    const auto w = words("shear to=1 t");
    EXPECT_TRUE(std::find(w.begin(), w.end(), "to=") == w.end());
}

TEST(Suggest, EditDistance) {
    EXPECT_EQ(edit_distance("shear", "shaer"), 2);
    EXPECT_EQ(edit_distance("", "abc"), 3);
    EXPECT_EQ(closest("dgama", {"dgamma", "to"}), "dgamma");
    EXPECT_EQ(closest("x", {"jam", "to"}), "");
}

TEST(Json, WriterEscapesAndNumbers) {
    std::ostringstream os;
    JsonWriter w(os);
    w.begin_object().field("s", "a\"b\\c\n").field("x", 0.1).field("n", 3);
    w.key("a").begin_array().value(1.0 / 0.0).value(true).end_array().end_object();
    EXPECT_EQ(os.str(),
              "{\"s\":\"a\\\"b\\\\c\\n\",\"x\":0.10000000000000001,\"n\":3,"
              "\"a\":[null,true]}");
}

TEST(Braille, LineFromCornerToCorner) {
    BrailleCanvas cv(2, 1);  // 4 x 4 dots
    cv.line(0, 3, 3, 0);
    // Bottom-left dot (0,3) is bit 0x40 of cell 0, top-right (3,0) bit 0x08 of cell 1.
    const std::string r = cv.row(0);
    ASSERT_EQ(r.size(), 6u);
    const unsigned c0 =
        (static_cast<unsigned char>(r[1]) & 0x3F) << 6 | (static_cast<unsigned char>(r[2]) & 0x3F);
    const unsigned c1 =
        (static_cast<unsigned char>(r[4]) & 0x3F) << 6 | (static_cast<unsigned char>(r[5]) & 0x3F);
    EXPECT_TRUE((c0 - 0x2800) & 0x40);
    EXPECT_TRUE((c1 - 0x2800) & 0x08);
    EXPECT_EQ(braille_plot({}, {}, {}).front(), "(no data)");
    BrailleOptions lo;
    lo.log_y = true;
    EXPECT_EQ(braille_plot({1, 2}, {-1, 0}, lo).front(), "(no data > 0 on a log axis)");
    EXPECT_EQ(braille_plot({1, 2, 3}, {1, 2, 3}, {}).size(), 15u + 2u);
}

}  // namespace
}  // namespace jam::tui
