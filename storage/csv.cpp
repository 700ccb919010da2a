#include "storage/csv.hpp"

#include "storage/run_layout.hpp"
#include "storage/run_reader.hpp"
#include "storage/text_io.hpp"

namespace jam::io {

std::vector<std::string> observables_csv_columns() {
    // time and gamma: the box strain; strain: the applied strain of the frame's run (gamma -
    // strain_origin, the paper's gamma).
    std::vector<std::string> c = {"step", "time", "strain"};
    for (const auto& s : layout::scalars()) c.emplace_back(s.name);
    for (const char* s : {"stress_xx", "stress_xy", "stress_yx", "stress_yy", "stop_reason",
                          "protocol"})
        c.emplace_back(s);
    return c;
}

namespace {

// Text fields are quoted when they hold a separator or a quote (RFC 4180).
std::string csv_text(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return q + "\"";
}

void header(text::TextOut& out) {
    const auto cols = observables_csv_columns();
    for (size_t k = 0; k < cols.size(); ++k) out.printf("%s%s", k ? "," : "", cols[k].c_str());
    out.put("\n");
}

void row(text::TextOut& out, const Frame& f) {
    out.printf("%ld,%s,%s", f.index, text::fmt17(f.config.box.strain()).c_str(),
               text::fmt17(f.obs.gamma - f.strain_origin).c_str());
    for (const auto& s : layout::scalars()) {
        const double v = s.get(f);
        if (s.kind == layout::Scalar::F64) out.printf(",%s", text::fmt17(v).c_str());
        else out.printf(",%lld", static_cast<long long>(v));
    }
    const Mat2& m = f.obs.stress;
    for (double v : {m(0, 0), m(0, 1), m(1, 0), m(1, 1)}) out.printf(",%s", text::fmt17(v).c_str());
    out.printf(",%s,%s\n", csv_text(f.obs.stop_reason).c_str(), csv_text(f.protocol).c_str());
}

}  // namespace

void write_observables_csv(const std::string& path, const std::vector<Frame>& frames,
                           bool overwrite) {
    text::TextOut out(path, overwrite);
    header(out);
    for (const Frame& f : frames) row(out, f);
    out.close();
}

void write_observables_csv(const std::string& path, const RunReader& run, bool overwrite) {
    text::TextOut out(path, overwrite);
    header(out);
    const auto time = run.series("time");
    for (long r = 0; r < run.frame_count(); ++r) {
        Frame f = run.read_observables(r);
        f.config.box.set_strain(time[static_cast<size_t>(r)]);
        row(out, f);
    }
    out.close();
}

}  // namespace jam::io
