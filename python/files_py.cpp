// load and save: the formats storage (jam_io) reads and writes, chosen by file extension as the
// console's `load` and `save` choose them (tui/outputs/storage.cpp, format_from_path; the table
// is copied here until it moves into storage).
#include <algorithm>
#include <filesystem>

#include <pybind11/stl.h>

#include "engine/measure.hpp"
#include "engine/model_params.hpp"
#include "python/bindings.hpp"
#include "storage/checkpoint.hpp"
#include "storage/lammps.hpp"
#include "storage/run_reader.hpp"
#include "storage/run_writer.hpp"
#include "storage/xyz.hpp"

namespace jam::python {

namespace {

std::string format_of(const std::string& path, const std::string& format, const std::string& what,
                      const std::vector<std::string>& accepted) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw InputError(what + ": '" + path + "' is a directory; give a file name");
    std::string f = format;
    if (f == "auto") {
        std::string ext = std::filesystem::path(path).extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
        if (ext == ".h5" || ext == ".h5md" || ext == ".hdf5")
            f = "h5";
        else if (ext == ".ckpt" || ext == ".checkpoint" || ext == ".chk")
            f = "checkpoint";
        else if (ext == ".data" || ext == ".lmp" || ext == ".lammps")
            f = "lammps";
        else if (ext == ".dump" || ext == ".lammpstrj")
            f = "dump";
        else if (ext == ".xyz" || ext == ".extxyz")
            f = "xyz";
        else
            throw InputError(what + ": cannot tell the format of '" + path +
                             "' from its extension" + (ext.empty() ? "" : " '" + ext + "'") +
                             "; give format=");
    }
    if (std::find(accepted.begin(), accepted.end(), f) == accepted.end()) {
        std::string words;
        for (const std::string& a : accepted) words += (words.empty() ? "" : ", ") + a;
        throw InputError(what + ": format must be one of auto, " + words + ", got '" + f + "'");
    }
    return f;
}

// What state_info() reports of a frame read from a run file: what the session that wrote it
// reported, as the console's `load` restores it (Session::replace_state).
StateInfo info_of(const Frame& f) {
    return {f.protocol, f.step, f.strain_origin, f.obs.iterations, f.obs.stop_reason};
}

// A configuration read from a file, with its frame's state when the file is a run file.
struct Loaded {
    Configuration config;
    std::optional<StateInfo> info;
};

Loaded read(const std::string& path, const std::string& format, long frame,
            const std::map<int, double>& diameters) {
    const std::string f =
        format_of(path, format, "load", {"h5", "checkpoint", "lammps", "dump", "xyz"});
    if (!std::filesystem::exists(path)) throw InputError("load: no such file '" + path + "'");
    if (frame < -1)
        throw InputError("load: frame=" + std::to_string(frame) +
                         " is not a frame index (0, 1, ..., or -1 for the last)");
    py::gil_scoped_release release;
    if (f == "h5") {
        std::optional<io::RunReader> run;
        try {
            run.emplace(path);
        } catch (const InputError& run_error) {
            // A checkpoint is HDF5 too: accept it under .h5, as the console does.
            try {
                return {io::read_checkpoint(path).config, std::nullopt};
            } catch (const InputError&) {
                throw InputError(std::string("load: ") + run_error.what());
            }
        }
        const auto& rows = run->particle_rows();
        if (rows.empty()) throw InputError("load: " + path + " has no frame with particle data");
        if (frame >= static_cast<long>(rows.size()))
            throw InputError("load: " + path + " has " + std::to_string(rows.size()) +
                             " particle frames; frame=" + std::to_string(frame) +
                             " does not exist");
        const long pos = frame < 0 ? static_cast<long>(rows.size()) - 1 : frame;
        const Frame fr = run->read_frame(rows[pos]);
        return {fr.config, info_of(fr)};
    }
    if (f == "checkpoint") return {io::read_checkpoint(path).config, std::nullopt};
    if (f == "lammps") {
        io::LammpsReadOptions o;
        o.type_diameters = diameters;
        return {io::read_lammps_data(path, o), std::nullopt};
    }
    if (f == "dump") return {io::read_lammps_dump(path, frame), std::nullopt};
    return {io::read_xyz(path), std::nullopt};
}

py::object load(const std::string& path, const std::string& format, long frame,
                const std::map<int, double>& diameters) {
    Loaded l = read(path, format, frame, diameters);
    py::object out = py::cast(std::move(l.config));
    if (l.info) set_state_info(out, *l.info);
    return out;
}

void save(py::object conf, const std::string& path, const std::string& format, bool overwrite) {
    const Configuration c = configuration_of(conf);
    const std::string f = format_of(path, format, "save", {"h5", "checkpoint", "lammps", "xyz"});
    c.validate();
    const StateInfo info = state_info(conf);
    py::gil_scoped_release release;
    if (f == "h5") {
        // The frame as measure() reports it: the last protocol's step, origin and counts.
        EnergyModel model = make_energy_model(ModelParams{});
        const std::shared_ptr<Frame> frame = build_frame(c, model, info.protocol, 0, info.step);
        frame->strain_origin = info.strain_origin;
        frame->obs.iterations = info.iterations;
        frame->obs.stop_reason = info.stop_reason;
        io::RunMetadata meta;
        meta.author = "jamscope python";
        io::RunWriterOptions o;
        o.overwrite = overwrite;
        io::RunWriter w(path, meta, o);
        w.write(*frame);
        w.finish();
    } else if (f == "checkpoint") {
        std::error_code ec;
        if (!overwrite && std::filesystem::exists(path, ec))
            throw InputError("save: '" + path + "' exists; give overwrite=True to replace it");
        io::Checkpoint ck;
        ck.config = c;
        ck.protocol = "state";
        io::write_checkpoint(path, ck);
    } else if (f == "lammps") {
        io::write_lammps_data(path, c, overwrite);
    } else {
        io::write_xyz(path, c, overwrite);
    }
}

}  // namespace

void bind_files(py::module_& m) {
    using namespace pybind11::literals;
    m.def("load", &load, "path"_a, py::kw_only(), "format"_a = "auto", "frame"_a = -1,
          "diameters"_a = std::map<int, double>{},
          "Reads a configuration: a run file's particle frame (h5; frame=-1: the last), a "
          "checkpoint, LAMMPS data (diameters={type: diameter} for atomic style) or dump, or "
          "extended XYZ. The format comes from the extension unless format= is given. A run "
          "file frame keeps its protocol, step and strain origin (measure() reports them, as "
          "the console's `show` does after `load`).");
    m.def("save", &save, "c"_a, "path"_a, py::kw_only(), "format"_a = "auto", "overwrite"_a = false,
          "Writes c as a one-frame run file (h5: with the protocol, step and strain origin "
          "measure() reports), a checkpoint (exact, .ckpt), LAMMPS data or extended XYZ. An "
          "existing file is refused unless overwrite=True.");
}

}  // namespace jam::python
