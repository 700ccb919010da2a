// sweep: the engine's ensemble runner (sweep/ensemble.hpp) on the worker thread.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "sweep/records.hpp"
#include "mpi/mpi_sweep.hpp"
#include "sweep/progress_store.hpp"
#include "tui/commands/common.hpp"
#include "tui/commands/keys.hpp"
#include "tui/outputs/outputs.hpp"
#include "tui/session/session.hpp"

namespace jam::tui {

using namespace keys;
using namespace jam::sweep;

// Table entries use designated initialisers that leave most members at their in-class
// defaults on purpose; GCC's -Wextra would flag every entry.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
using T = ValueType;

namespace {

std::vector<double> parse_list(const std::string& text, const std::string& what) {
    std::vector<double> out;
    std::stringstream ss(text);
    for (std::string item; std::getline(ss, item, ',');) {
        ValueSpec v;
        v.type = ValueType::Double;
        out.push_back(convert_value(v, item, "sweep: " + what + " list item").number);
    }
    if (out.empty()) throw InputError("sweep: " + what + "= needs at least one value");
    return out;
}

}  // namespace

namespace {

void run_sweep(CommandContext& ctx, const Command& c) {
    SweepParams p;
    p.packing.n = static_cast<int>(c.integer("n"));
    p.packing.seed = static_cast<std::uint64_t>(c.integer("seed"));
    p.fire = ctx.params().fire;
    p.newton = ctx.params().newton;
    p.model = ctx.params().model;  // the session's whole pair model, as the single commands use it
    p.phi_maxes = parse_list(c.str("phimax"), "phimax");
    p.dphis = parse_list(c.str("dphi"), "dphi");
    p.seeds = static_cast<int>(c.integer("seeds"));
    p.first_seed = static_cast<int>(c.integer("first_seed"));
    p.linear_response = c.boolean("moduli");
    p.do_shear = c.number("to") > 0;
    p.shear.schedule.gamma_max = p.do_shear ? c.number("to") : 1.0;
    if (c.has("dgamma")) p.shear.schedule.fixed_dgamma = c.number("dgamma");
    if (c.has("phij") && !c.str("phij").empty()) p.phij_gammas = parse_list(c.str("phij"), "phij");
    p.phij_phi = c.number("phij_phi");
    if (c.has("np")) {
        p.np_pressure = c.number("np");
        if (!p.do_shear) throw InputError("sweep: np= shears at constant pressure: give to=GAMMA");
        p.do_shear = false;  // np= replaces the constant-volume shear of each state
    }
    throw_if_problems(p.problems(), "sweep");
    // Checked before anything is written, and before the progress: the trained states' source
    // is part of its signature.
    if (c.has("trained") && !c.str("trained").empty()) {
        if (!sweep::sweep_progress_available())
            throw InputError("sweep: trained= needs the storage library (built without HDF5)");
        try {
            sweep::attach_trained_states(p, c.str("trained"), sweep_replicas(p));
        } catch (const InputError& e) {
            throw InputError(std::string("sweep: ") + e.what());
        }
    }
    const std::string out_dir = c.has("out") ? c.str("out") : "";
    if (!out_dir.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(out_dir, ec);
        if (ec) throw InputError("sweep: cannot create '" + out_dir + "': " + ec.message());
    }
    if (c.boolean("states")) {
        if (out_dir.empty())
            throw InputError("sweep: states=on saves into OUT/states: give out=DIR as well");
        if (!have_storage())
            throw InputError("sweep: states=on needs the storage library (built without HDF5)");
        const std::string dir = (std::filesystem::path(out_dir) / "states").string();
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        if (ec) throw InputError("sweep: cannot create '" + dir + "': " + ec.message());
        p.on_trained = trained_state_writer(dir);
    }
    // Each replica's progress goes to OUT/progress, so `resume=on` can continue the sweep.
    const bool resume = c.boolean("resume");
    if (resume && out_dir.empty())
        throw InputError("sweep: resume=on continues the sweep in OUT: give out=DIR as well");
    if (resume && !sweep::sweep_progress_available())
        throw InputError("sweep: resume=on needs the storage library (built without HDF5)");
    if (!out_dir.empty() && sweep::sweep_progress_available())
        sweep::attach_sweep_progress(p, std::filesystem::path(out_dir) / "progress", resume,
                                   sweep_replicas(p));
    int threads = static_cast<int>(c.integer("threads"));
    if (threads == 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    // The cores go to replicas first; when there are more cores than replicas, each replica's
    // pair model gets the rest (same bits on any count; serial below its size threshold).
    const int replicas = static_cast<int>(sweep_replicas(p).size());
    const int workers = std::max(1, std::min(threads, replicas));
    p.model.threads = std::max(1, threads / workers);
    ctx.launch(
        c,
        [c, sp = p, workers, out_dir](Job& job) mutable {
            const size_t total = sweep_replicas(sp).size();
            size_t done = 0;
            // The progress fraction counts finished stages (training, each state, ...) of the
            // replicas still running, so a long replica moves the bar as it goes.
            std::mutex mu;
            std::map<int, double> share;  // replica -> fraction of it done
            auto fraction = [&] {
                double sum = 0;
                for (const auto& [r, f] : share) sum += f;
                return sum / static_cast<double>(total);
            };
            const int stages = ReplicaProgress::last_stage(sp) + 1;
            sp.save_progress = [&, save = sp.save_progress](const ReplicaSpec& r,
                                                         const ReplicaProgress& g) {
                if (save) save(r, g);
                const std::lock_guard lock(mu);
                share[r.replica] = static_cast<double>(g.stage + 1) / stages;
                char buf[128];
                std::snprintf(buf, sizeof buf, "replica %d (phimax %.5g): stage %d of %d done",
                              r.replica, r.phi_max, g.stage + 1, stages);
                job.ctx.report({"sweep", static_cast<long>(done), fraction(), buf});
            };
            const auto on_done = [&](const ReplicaResult& r) {
                const std::lock_guard lock(mu);
                ++done;
                share[r.replica] = 1.0;
                char buf[128];
                std::snprintf(buf, sizeof buf, "replica %d (phimax %.5g): phi_J0 = %.6f", r.replica,
                              r.phi_max, r.phi_j0);
                job.ctx.report({"sweep", static_cast<long>(done), fraction(), buf});
            };
            job.ctx.report({"sweep", 0, 0.0,
                            std::to_string(total) + " replicas on " + std::to_string(workers) +
                                (workers == 1 ? " worker" : " workers") + " x " +
                                std::to_string(sp.model.threads) +
                                (sp.model.threads == 1 ? " thread" : " threads")});
            // Threads here, and replicas dealt across ranks under mpirun (jam_par); rank 0
            // gathers and writes the merged tables (aggregate.csv, replicas.csv, training.csv,
            // timing.csv, shear.csv, phij.csv, np_shear.csv), other ranks their rank-K.csv.
            const par::SweepOutput so = par::run_sweep_distributed(
                sp, workers, job.ctx.control, std::filesystem::path(out_dir),
                on_done);
            const auto& results = so.results;
            const auto agg = aggregate(results);
            job.protocol = "sweep";
            job.stopped = job.ctx.control && job.ctx.control->stop_requested();
            if (!so.root()) return;  // rank 0 reports for everyone
            if (!agg.empty()) job.results["phi_j0"] = agg.front().phi_j0.mean;
            Report t;
            t.add("command", "sweep").add("replicas", static_cast<long>(total));
            t.add("workers", workers).add("threads_per_replica", sp.model.threads);
            t.add("stopped", job.stopped);
            t.note("replica_word", total == 1 ? "replica" : "replicas");
            t.note("worker_word", workers == 1 ? "worker" : "workers");
            t.note("thread_word", sp.model.threads == 1 ? "thread" : "threads");
            t.text("sweep: {replicas} {replica_word} on {workers} {worker_word} x "
                   "{threads_per_replica} {thread_word}\n"
                   "  phimax     dphi       count  phi_J0              P                   G\n");
            std::vector<Report> points;
            for (const Aggregate& a : agg) {
                // The point's keys and estimates that have a JSON name (records.hpp).
                Report q;
                for (const AggregateKeyField& f : aggregate_key_fields())
                    if (f.json) visit_record(a, f, [&](const auto& v) { q.add(f.json, v); });
                for (const AggregateField& f : aggregate_fields())
                    if (f.json)
                        q.add(f.json, (a.*f.member).mean)
                            .add(std::string(f.json) + "_err", (a.*f.member).err);
                points.push_back(std::move(q));
                // mean+-error; with one replica there is no error: "(n=1)" says so.
                auto cell = [](const Estimate& e, const char* mean_format) {
                    char m[64], out[96];
                    std::snprintf(m, sizeof m, mean_format, e.mean);
                    if (e.count > 1 && std::isfinite(e.err))
                        std::snprintf(out, sizeof out, "%s+-%.1e", m, e.err);
                    else
                        std::snprintf(out, sizeof out, "%s (n=%d)", m, e.count);
                    return std::string(out);
                };
                char buf[240];
                std::snprintf(buf, sizeof buf, "  %-10.5g %-10.3g %-6d %-19s %-19s %s\n",
                              a.phi_max, a.dphi, a.count, cell(a.phi_j0, "%.6f").c_str(),
                              cell(a.pressure, "%.4e").c_str(), cell(a.g_hessian, "%.4e").c_str());
                t.text(buf);
            }
            t.add("points", points);
            if (!out_dir.empty()) t.note("out", out_dir).text("  tables in {out}/\n");
            // Failed replicas first: the table's counts leave them out.
            for (const auto& r : results)
                if (!r.failure.empty())
                    job.report << "sweep: replica " << r.replica << ": " << r.failure << "\n";
            put_report(job.report, t, c.flag("json"));
        },
        /*needs_config=*/false);
}

}  // namespace

CommandSpec sweep_command() {
    return {.name = "sweep",
            .summary =
                "ensemble: seeds x phimax x dphi: train, prepare, moduli, shear; mean +- error",
            .keys = {integer("seeds", "4", "replicas (seeds) per point", 1, 100000),
                     integer("seed", "1", "base seed (replica seeds derive from it)", 0, 9.0e18),
                     integer("first_seed", "0", "first seed index (split a sweep across runs)",
                             0, 1e9),
                     integer("n", "256", "disks per replica", 2, 1e7),
                     word("phimax", T::String, "1.2", "comma-separated phi_MAX values"),
                     word("dphi", T::String, "1e-3", "comma-separated phi - phi_J0 values"),
                     word("moduli", T::Bool, "on", "G and K from the Hessian at each state"),
                     num("to", "0", "AQS shear of each state to this strain (0: no shear)", 0),
                     pos("dgamma", "", "sweep shear: constant step (default: paper schedule)"),
                     integer("threads", "0",
                             "cores to use (0: all): replicas run side by side, one per core; "
                             "cores beyond the replica count go to each replica's force pass",
                             0, 1024),
                     word("phij", T::String, "",
                          "phi_J(gamma) at these comma-separated strains (Fig. 5a)"),
                     pos("phij_phi", "0.843", "the state phi_J(gamma) starts from"),
                     pos("np", "",
                         "shear at constant pressure P0 (to strain `to`) instead of volume "
                         "(Fig. 5b)"),
                     word("out", T::Path, "",
                          "directory for aggregate.csv, replicas.csv, shear.csv, phij.csv, ..."),
                     word("states", T::Bool, "off",
                          "save each replica's phi_J0 state to OUT/states/phimax-X_seed-K.ckpt "
                          "(`load` it, then `prepare`)"),
                     word("trained", T::Path, "",
                          "start each replica from the phi_J0 state of its seed and phimax in "
                          "this directory (another sweep's OUT/states or OUT/progress) instead "
                          "of training it again; every file is checked first"),
                     word("resume", T::Bool, "off",
                          "continue a sweep cut short in OUT with the same parameters: finished "
                          "replicas are read back, the others go on after their last finished "
                          "stage (each replica's progress is kept in OUT/progress)")},
            .flags = {json_flag()},
            .long_running = true,
            .example = "sweep seeds=8 phimax=0.8415,1.2 dphi=1e-3,1e-2 n=256 out=sweep1",
            .run = &run_sweep,
            .results = {"phi_j0"}};
}

}  // namespace jam::tui
