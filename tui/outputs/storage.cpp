// Files through jam_io: load, save/export, and the run file kept open by `dump`.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <type_traits>

#include "engine/errors.hpp"
#include "tui/outputs/outputs.hpp"
#include "tui/outputs/slot.hpp"
#include "tui/session/live_sink.hpp"

#if JAM_TUI_HAVE_IO
#include "storage/checkpoint.hpp"
#include "storage/csv.hpp"
#include "storage/lammps.hpp"
#include "storage/protocol_checkpoints.hpp"
#include "storage/run_reader.hpp"
#include "storage/run_writer.hpp"
#include "storage/xyz.hpp"
#endif

namespace jam::tui {

bool have_storage() { return JAM_TUI_HAVE_IO; }

std::string format_from_path(const std::string& path, const std::string& format,
                             const std::string& what) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw InputError(what + ": '" + path + "' is a directory; give a file name");
    if (format != "auto") return format;
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (ext == ".h5" || ext == ".h5md" || ext == ".hdf5") return "h5";
    if (ext == ".ckpt" || ext == ".checkpoint" || ext == ".chk") return "checkpoint";
    if (ext == ".data" || ext == ".lmp" || ext == ".lammps") return "lammps";
    if (ext == ".dump" || ext == ".lammpstrj") return "dump";
    if (ext == ".xyz" || ext == ".extxyz") return "xyz";
    if (ext == ".csv") return "csv";
    if (ext == ".png") return "png";
    if (ext == ".mp4" || ext == ".webm" || ext == ".gif" || ext == ".apng" || ext == ".mkv")
        return ext.substr(1);
    throw InputError(what + ": cannot tell the format of '" + path + "' from its extension" +
                     (ext.empty() ? "" : " '" + ext + "'") +
                     (what == "load" || what == "save" || what == "export"
                          ? "; give format= (see `help " + what + "`)"
                          : ""));
}

#if !JAM_TUI_HAVE_IO

namespace {
[[noreturn]] void no_io(const std::string& what) {
    throw InputError(what + ": this jamscope was built without the storage layer (jam_io)");
}
}  // namespace

LoadedState load_state(const std::string&, const std::string&, long, const std::string&) {
    no_io("load");
}
std::vector<std::string> save_state(const Frame&, const FrameSource*, const std::string&,
                                    const std::string&, bool, const Metadata&) {
    no_io("save");
}
void Outputs::open_run(const std::string&, long, bool, const Metadata&, bool) { no_io("dump"); }
void Outputs::append_run(const std::string&, long, long) { no_io("shear continue"); }
std::optional<Outputs::RunPosition> Outputs::run_position() const { return std::nullopt; }

namespace {
[[noreturn]] void no_storage(const std::string& what) {
    throw InputError(what + " needs the storage library (built without HDF5)");
}
}  // namespace

RunCheckpoint read_run_checkpoint(const std::string&, const std::string& where) {
    no_storage(where + ":");
}
std::function<void(const Configuration&, long, long)> shear_checkpointer(const ShearParams&,
                                                                         const std::string&,
                                                                         CheckpointStamp) {
    no_storage("shear: checkpoint=");
}
std::function<void(const Configuration&, const TrainingState&)> training_checkpointer(
    const TrainingParams&, const std::string&, CheckpointStamp, const long*) {
    no_storage("train: checkpoint=");
}
std::function<void(const sweep::ReplicaSpec&, const Configuration&, double)> trained_state_writer(
    const std::string&) {
    no_storage("sweep: states=on");
}

#else

namespace {

class RunFileFrames : public FrameSource {
  public:
    explicit RunFileFrames(std::shared_ptr<io::RunReader> r) : reader_(std::move(r)) {}
    long count() const override { return static_cast<long>(reader_->particle_rows().size()); }
    FramePtr get(long i) const override {
        if (i < 0 || i >= count())
            throw InputError("frame " + std::to_string(i) + " is out of range");
        return std::make_shared<const Frame>(reader_->read_frame(reader_->particle_rows()[i]));
    }
    std::string describe() const override {
        return reader_->path() + ": " + std::to_string(count()) + " particle frames, " +
               std::to_string(reader_->frame_count()) + " observable rows";
    }

  private:
    std::shared_ptr<io::RunReader> reader_;
};

// Every number a file would hold is finite: jamscope never writes a file it cannot read back.
void refuse_non_finite(const Frame& f, const std::string& path) {
    std::string bad;
    const Observables& o = f.obs;
    if (!f.config.positions.allFinite()) bad = "positions";
    else if (!std::isfinite(o.gamma)) bad = "the box strain";
    else if (!std::isfinite(o.energy) || !std::isfinite(o.pressure) || !o.stress.allFinite())
        bad = "energy or stress";
    else
        for (const Contact& k : f.contacts)
            if (!std::isfinite(k.force) || !k.rij.allFinite()) {
                bad = "the contact " + std::to_string(k.i) + "-" + std::to_string(k.j);
                break;
            }
    if (!bad.empty())
        throw InputError("save: not writing " + path + ": " + bad +
                         " of this state is not finite (NaN or infinity), and the file could "
                         "not be read back; fix the state first (e.g. disks at one position)");
}

// "1:1.0,2:1.4" -> {1: 1.0, 2: 1.4}
std::map<int, double> parse_type_map(const std::string& s) {
    std::map<int, double> m;
    std::stringstream ss(s);
    for (std::string item; std::getline(ss, item, ',');) {
        const auto colon = item.find(':');
        try {
            if (colon == std::string::npos) throw std::invalid_argument("no colon");
            m[std::stoi(item.substr(0, colon))] = std::stod(item.substr(colon + 1));
        } catch (const std::exception&) {
            throw InputError(
                "load: diameters= expects TYPE:DIAMETER pairs like 1:1.0,2:1.4, got '" + item +
                "'");
        }
    }
    return m;
}

io::RunMetadata run_metadata(const Metadata& meta) {
    io::RunMetadata m;
    m.author = "jamscope console";
    m.script = meta.script;
    m.numbers = meta.numbers;
    m.texts = meta.texts;
    return m;
}

LoadedState load_run(const std::string& path, long frame) {
    auto reader = std::make_shared<io::RunReader>(path);
    LoadedState s;
    {
        const io::RunMetadata meta = reader->metadata();
        const auto it = meta.numbers.find("phi_j0");
        if (it != meta.numbers.end()) s.phi_j0 = it->second;
    }
    const auto& rows = reader->particle_rows();
    if (rows.empty()) throw InputError("load: " + path + " has no frame with particle data");
    if (frame < -1)
        throw InputError("load: frame=" + std::to_string(frame) + " is not a frame index (0.." +
                         std::to_string(rows.size() - 1) + ", or -1 for the last)");
    long pos = frame < 0 ? static_cast<long>(rows.size()) - 1 : -1;
    if (frame >= 0) {  // frame= counts particle frames, like `frame N`
        if (frame >= static_cast<long>(rows.size()))
            throw InputError("load: " + path + " has " + std::to_string(rows.size()) +
                             " particle frames; frame=" + std::to_string(frame) +
                             " does not exist");
        pos = frame;
    }
    auto frames = std::make_unique<RunFileFrames>(reader);
    s.frame = frames->get(pos);
    s.config = s.frame->config;
    s.position = pos;
    // The history (plots, `show history`) is the file's last run, as the session that wrote it
    // had it: the trailing rows of one shear-like protocol with one strain origin. Files
    // without shear rows give every row.
    const auto names = reader->observable_names();
    auto series = [&](const char* n) {
        return std::find(names.begin(), names.end(), n) != names.end() ? reader->series(n)
                                                                       : std::vector<double>{};
    };
    const auto g = series("gamma");
    const auto origin = series("strain_origin");  // absent in files written before it existed
    size_t first = 0;
    {
        const auto protocols = reader->text_series("protocol");
        auto shear_like = [&](size_t i) {
            return i < protocols.size() && is_shear_protocol(protocols[i]);
        };
        if (!g.empty() && shear_like(g.size() - 1)) {
            first = g.size() - 1;
            const double o = first < origin.size() ? origin[first] : 0.0;
            while (first > 0 && shear_like(first - 1) &&
                   (first - 1 < origin.size() ? origin[first - 1] : 0.0) == o)
                --first;
        }
    }
    // Every numeric record field the file has a series of (run_layout names them alike).
    std::vector<std::pair<const ShearRecordField*, std::vector<double>>> columns;
    for (const ShearRecordField& f : shear_record_fields())
        if (!std::holds_alternative<std::string ShearRecord::*>(f.member))
            if (auto v = series(f.name); !v.empty()) columns.emplace_back(&f, std::move(v));
    for (size_t i = first; i < g.size(); ++i) {
        ShearRecord r;
        for (const auto& column : columns) {
            const std::vector<double>& v = column.second;  // a named reference: clang 14 cannot
            if (i < v.size())                               // capture a structured binding
                visit_field(r, *column.first, [&](auto& x) {
                    using T = std::decay_t<decltype(x)>;
                    if constexpr (std::is_same_v<T, double>)
                        x = v[i];
                    else if constexpr (!std::is_same_v<T, std::string>)
                        if (std::isfinite(v[i])) x = static_cast<T>(v[i]);  // integer columns
                });
        }
        s.history.emplace_back(r, i < origin.size() ? origin[i] : 0.0);  // applied strain
    }
    s.description = frames->describe() + "; at particle frame " + std::to_string(pos);
    s.frames = std::move(frames);
    return s;
}

}  // namespace

LoadedState load_state(const std::string& path, const std::string& format_in, long frame,
                       const std::string& diameters) {
    if (!std::filesystem::exists(path)) throw InputError("load: no such file '" + path + "'");
    const std::string format = format_from_path(path, format_in, "load");
    LoadedState s;
    if (format == "h5") {
        try {
            return load_run(path, frame);
        } catch (const InputError& run_error) {
            // A checkpoint is also HDF5: accept it under .h5 too, but report the run-file
            // problem if it is neither.
            try {
                const io::Checkpoint ck = io::read_checkpoint(path);
                s.config = ck.config;
                s.description = path + " (checkpoint)";
                if (const auto it = ck.numbers.find("phi_j0"); it != ck.numbers.end())
                    s.phi_j0 = it->second;
                return s;
            } catch (const InputError&) {
                // The run file's problem, named once ("load: ..." from load_run stays as it is).
                const std::string what = run_error.what();
                throw InputError(what.rfind("load: ", 0) == 0 ? what : "load: " + what);
            }
        }
    }
    if (format == "checkpoint") {
        const io::Checkpoint ck = io::read_checkpoint(path);
        s.config = ck.config;
        s.description = path + " (checkpoint of " + ck.protocol + ")";
        if (const auto it = ck.numbers.find("phi_j0"); it != ck.numbers.end())
            s.phi_j0 = it->second;
    } else if (format == "lammps") {
        io::LammpsReadOptions o;
        if (!diameters.empty()) o.type_diameters = parse_type_map(diameters);
        s.config = io::read_lammps_data(path, o);
        s.description = path + " (LAMMPS data)";
    } else if (format == "xyz") {
        s.config = io::read_xyz(path);
        s.description = path + " (extended XYZ)";
    } else if (format == "dump") {
        long frames = 0;
        s.config = io::read_lammps_dump(path, frame, &frames);
        s.description = path + " (LAMMPS dump, frame " +
                        std::to_string(frame < 0 ? frames - 1 : frame) + " of 0.." +
                        std::to_string(frames - 1) + "; contacts recomputed from the positions)";
    } else {
        throw InputError("load: cannot read format '" + format + "'");
    }
    return s;
}

std::vector<std::string> save_state(const Frame& frame, const FrameSource* run,
                                    const std::string& path, const std::string& format_in,
                                    bool overwrite, const Metadata& meta) {
    std::vector<std::string> written = {path};
    const std::string format = format_from_path(path, format_in, "save");
    refuse_non_finite(frame, path);
    if (format == "h5") {
        io::RunWriterOptions o;
        o.overwrite = overwrite;
        io::RunWriter w(path, run_metadata(meta), o);
        w.write(frame);
        w.finish();
    } else if (format == "checkpoint") {
        io::Checkpoint ck;
        ck.config = frame.config;
        ck.protocol = frame.protocol;
        if (const auto it = meta.numbers.find("phi_j0"); it != meta.numbers.end())
            ck.numbers["phi_j0"] = it->second;
        io::write_checkpoint(path, ck);
    } else if (format == "lammps") {
        io::write_lammps_data(path, frame.config, overwrite);
    } else if (format == "xyz") {
        io::write_xyz(path, frame.config, overwrite);
    } else if (format == "dump" || format == "contacts") {
        // dump: a LAMMPS dump of every frame of the run (or this frame), with a `dump local`
        // contact file beside it that OVITO reads as bonds; contacts: that contact file alone,
        // at the path given.
        const bool only_contacts = format == "contacts";
        std::string contacts = path;
        if (!only_contacts) {
            const auto dot = contacts.rfind('.');
            contacts =
                (dot == std::string::npos ? contacts : contacts.substr(0, dot)) + ".contacts.dump";
        }
        io::LammpsDumpWriter w(only_contacts ? std::string() : path, contacts, overwrite);
        long frames = 0;
        if (run && run->count() > 0)
            for (long i = 0; i < run->count(); ++i, ++frames) w.write(*run->get(i));
        else
            w.write(frame), frames = 1;
        w.finish();
        const std::string n = std::to_string(frames) + (frames == 1 ? " frame" : " frames");
        written = {contacts + " (LAMMPS `dump local` of the contacts with forces, " + n +
                   "; OVITO reads it as bonds)"};
        if (!only_contacts) written.insert(written.begin(), path + " (LAMMPS dump of the disks, " + n + ")");
    } else if (format == "csv") {
        std::vector<Frame> frames;
        if (run && run->count() > 0)
            for (long i = 0; i < run->count(); ++i) frames.push_back(*run->get(i));
        else
            frames.push_back(frame);
        io::write_observables_csv(path, frames, overwrite);
    } else {
        throw InputError("save: cannot write format '" + format + "' here");
    }
    return written;
}

void Outputs::open_run(const std::string& path, long every, bool overwrite, const Metadata& meta,
                       bool rigidity) {
    io::RunWriterOptions o;
    o.overwrite = overwrite;
    o.rigidity = rigidity;
    o.schedule = every <= 1 ? io::Schedule::every_frame() : io::Schedule::every_kth(every);
    auto slot = std::make_unique<Slot>();
    slot->kind = "dump";
    slot->path = path;
    auto* w = new io::RunWriter(path, run_metadata(meta), o);
    slot->sink.reset(w);
    slot->summary = [w] {
        return std::to_string(w->frames_written()) + " observable rows, " +
               std::to_string(w->particle_frames_written()) + " particle frames";
    };
    slot->every = every;
    slot->frames = [w] { return w->frames_written(); };
    close("dump");
    slots_.push_back(std::move(slot));
}

void Outputs::append_run(const std::string& path, long keep_frames, long every) {
    io::RunWriterOptions o;
    o.schedule = every <= 1 ? io::Schedule::every_frame() : io::Schedule::every_kth(every);
    close("dump");
    auto slot = std::make_unique<Slot>();
    slot->kind = "dump";
    slot->path = path;
    std::unique_ptr<io::RunWriter> w = io::RunWriter::append(path, keep_frames, o);
    io::RunWriter* raw = w.get();
    slot->sink = std::move(w);
    slot->every = every;
    slot->frames = [raw] { return raw->frames_written(); };
    slot->summary = [raw] {
        return std::to_string(raw->frames_written()) + " observable rows, " +
               std::to_string(raw->particle_frames_written()) + " particle frames";
    };
    slots_.push_back(std::move(slot));
}

std::optional<Outputs::RunPosition> Outputs::run_position() const {
    for (const auto& s : slots_)
        if (s->kind == "dump" && s->frames) return RunPosition{s->path, s->frames(), s->every};
    return std::nullopt;
}

// ---- checkpoints of the long runs ----

namespace {

// The physics settings (ParameterSpec::physics) as "setting.NAME", and where the open run
// file is (path, cadence, rows written), so a continue can cut it back and append to it.
void stamp(const CheckpointStamp& st, io::Checkpoint& ck) {
    for (const auto& [name, v] : st.settings) ck.numbers["setting." + name] = v;
    ck.texts["minimizer"] = st.minimizer;
    if (!st.outputs) return;
    if (const auto pos = st.outputs->run_position()) {
        ck.texts["run_path"] = pos->path;
        ck.integers["run_every"] = pos->every;
        ck.run_frames = pos->frames;
    }
}

}  // namespace

RunCheckpoint read_run_checkpoint(const std::string& path, const std::string& where) {
    const io::Checkpoint ck = io::read_checkpoint(path);
    RunCheckpoint r;
    r.protocol = ck.protocol;
    r.config = ck.config;
    const std::string prefix = "setting.";
    for (const auto& [k, v] : ck.numbers)
        if (k.rfind(prefix, 0) == 0) r.settings[k.substr(prefix.size())] = v;
    if (const auto fc = ck.integers.find("frame_counter"); fc != ck.integers.end())
        r.frame_counter = fc->second;
    if (const auto run = ck.texts.find("run_path"); run != ck.texts.end()) {
        r.run_path = run->second;
        r.run_frames = ck.run_frames;
        const auto every = ck.integers.find("run_every");
        r.run_every = every == ck.integers.end() ? 1 : every->second;
    }
    const std::string named = where + ": checkpoint " + path;
    if (ck.protocol == "train") r.training = io::get_training(ck, named);
    if (ck.protocol == "shear") r.shear = io::get_shear(ck, named);
    return r;
}

std::function<void(const Configuration&, long, long)> shear_checkpointer(
    const ShearParams& params, const std::string& path, CheckpointStamp st) {
    ShearParams p = params;
    p.on_checkpoint = nullptr;
    return [p, path, st](const Configuration& conf, long steps, long next_frame) {
        io::Checkpoint ck;
        ck.config = conf;
        io::put_shear(p, steps, ck);
        stamp(st, ck);
        ck.integers["frame_counter"] = next_frame;
        io::write_checkpoint(path, ck);
    };
}

std::function<void(const Configuration&, const TrainingState&)> training_checkpointer(
    const TrainingParams& params, const std::string& path, CheckpointStamp st,
    const long* frame_counter) {
    TrainingParams p = params;
    p.on_checkpoint = nullptr;
    p.resume.reset();
    return [p, path, st, frame_counter](const Configuration& conf, const TrainingState& state) {
        io::Checkpoint ck;
        ck.config = conf;
        io::put_training(p, state, ck);
        stamp(st, ck);
        ck.integers["frame_counter"] = *frame_counter;
        io::write_checkpoint(path, ck);
    };
}

std::function<void(const sweep::ReplicaSpec&, const Configuration&, double)> trained_state_writer(
    const std::string& dir) {
    return [dir](const sweep::ReplicaSpec& r, const Configuration& conf, double phi_j0) {
        io::write_trained_state(dir, r.phi_max, r.seed_index, r.seed, conf, phi_j0);
    };
}

#endif

}  // namespace jam::tui
