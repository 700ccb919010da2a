// RunFile: a run file (H5MD, storage/run_reader.hpp) read as numpy: its observable series, and
// its particle frames as Configurations.
#include <pybind11/stl.h>

#include "python/bindings.hpp"
#include "storage/run_reader.hpp"

namespace jam::python {

namespace {

py::array_t<double> to_array(const std::vector<double>& v) {
    return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

}  // namespace

void bind_run_file(py::module_& m) {
    using namespace pybind11::literals;
    py::class_<io::RunReader>(m, "RunFile", R"doc(
A run file (`dump FILE.h5` in the console, or save(c, "x.h5")) opened for reading.

observables: the names of its series; series(name): one float64 value per recorded row (the
applied strain is series("gamma") - series("strain_origin")); text_series(name): protocol,
stop_reason; stress(): (rows, 2, 2); frames: how many rows have particle data; frame(k): the
k-th of them (0, 1, ...; -1: the last) as a Configuration.)doc")
        .def(py::init([](const std::string& path) {
                 py::gil_scoped_release release;
                 return io::RunReader(path);
             }),
             "path"_a)
        .def_property_readonly("path", &io::RunReader::path)
        .def_property_readonly("rows", &io::RunReader::frame_count, "recorded rows")
        .def_property_readonly(
            "frames", [](const io::RunReader& r) { return r.particle_rows().size(); },
            "rows with particle data")
        .def_property_readonly("observables", &io::RunReader::observable_names)
        .def(
            "series",
            [](const io::RunReader& r, const std::string& name) {
                const auto names = r.observable_names();
                if (name != "time" && std::find(names.begin(), names.end(), name) == names.end())
                    throw py::key_error("run file " + r.path() + " has no series '" + name + "'");
                return to_array(r.series(name));
            },
            "name"_a)
        .def("text_series", &io::RunReader::text_series, "name"_a)
        .def("stress",
             [](const io::RunReader& r) {
                 const std::vector<Mat2> s = r.stress_series();
                 py::array_t<double> a(
                     {static_cast<py::ssize_t>(s.size()), py::ssize_t{2}, py::ssize_t{2}});
                 auto w = a.mutable_unchecked<3>();
                 for (size_t k = 0; k < s.size(); ++k)
                     for (int i = 0; i < 2; ++i)
                         for (int j = 0; j < 2; ++j) w(k, i, j) = s[k](i, j);
                 return a;
             })
        .def(
            "frame",
            [](const io::RunReader& r, long k) {
                const auto& rows = r.particle_rows();
                const long n = static_cast<long>(rows.size());
                if (k < -n || k >= n)
                    throw py::index_error("run file " + r.path() + " has " + std::to_string(n) +
                                          " particle frames; frame " + std::to_string(k) +
                                          " does not exist");
                const long row = rows[k < 0 ? n + k : k];
                std::optional<Frame> f;
                {
                    py::gil_scoped_release release;
                    f.emplace(r.read_frame(row));
                }
                // With the state the frame records, as load() keeps it.
                py::object out = py::cast(f->config);
                set_state_info(out, {f->protocol, f->step, f->strain_origin, f->obs.iterations,
                                     f->obs.stop_reason});
                return out;
            },
            "k"_a = -1)
        .def("__repr__", [](const io::RunReader& r) {
            return "jamscope.RunFile('" + r.path() + "', rows=" + std::to_string(r.frame_count()) +
                   ", frames=" + std::to_string(r.particle_rows().size()) + ")";
        });
}

}  // namespace jam::python
