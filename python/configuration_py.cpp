// jamscope.Configuration: a packing (positions, diameters, species, images, box) built from and
// read into numpy arrays. Every array given is checked whole before anything is built or changed:
// a bad one raises ValueError naming the array, the particle and what is wrong. The arrays read
// back are copies (the engine may move and wrap positions; a view would change under the reader).
#include <cmath>
#include <sstream>

#include "python/bindings.hpp"

namespace jam::python {

namespace {

[[noreturn]] void bad(const std::string& what) { throw py::value_error(what); }

std::string number_text(double v) {
    std::ostringstream os;
    os.precision(17);
    os << v;
    return os.str();
}

// obj as an ndarray of a number kind ('f' floating, 'i'/'u' integer), ndim dimensions, with
// `cols` columns when ndim == 2; n_expected < 0: any length.
py::array checked_array(const py::object& obj, const char* name, const std::string& kinds, int ndim,
                        long n_expected, const char* shape_text) {
    py::array a = py::array::ensure(obj);
    if (!a)
        bad(std::string(name) + ": not an array (give a numpy array of shape " + shape_text + ")");
    const char kind = a.dtype().kind();
    if (kinds.find(kind) == std::string::npos)
        bad(std::string(name) + ": dtype " + std::string(py::str(a.dtype())) + " is not " +
            (kinds.find('f') != std::string::npos ? "a real number type (float64 or an integer)"
                                                  : "an integer type"));
    bool shape_ok = a.ndim() == ndim && (ndim == 1 || a.shape(1) == 2);
    if (shape_ok && n_expected >= 0 && a.shape(0) != n_expected) shape_ok = false;
    if (!shape_ok) {
        std::string got = "(";
        for (py::ssize_t k = 0; k < a.ndim(); ++k)
            got += (k ? ", " : "") + std::to_string(a.shape(k));
        got += a.ndim() == 1 ? ",)" : ")";
        bad(std::string(name) + ": shape " + got + " is not " + shape_text +
            (n_expected >= 0 ? " with N = " + std::to_string(n_expected) : ""));
    }
    return a;
}

Positions positions_from(const py::object& obj, long n) {
    const py::array a = checked_array(obj, "positions", "fiu", 2, n, "(N, 2)");
    const auto v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
    const auto r = v.unchecked<2>();
    Positions p(2, r.shape(0));
    for (py::ssize_t j = 0; j < r.shape(0); ++j) {
        for (int d = 0; d < 2; ++d) {
            if (!std::isfinite(r(j, d)))
                bad("positions: particle " + std::to_string(j) + " has " + (d ? "y" : "x") + " = " +
                    number_text(r(j, d)) + " (positions must be finite)");
            p(d, j) = r(j, d);
        }
    }
    return p;
}

VecX diameters_from(const py::object& obj, long n) {
    const py::array a = checked_array(obj, "diameters", "fiu", 1, n, "(N,)");
    const auto v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
    const auto r = v.unchecked<1>();
    VecX out(r.shape(0));
    for (py::ssize_t j = 0; j < r.shape(0); ++j) {
        if (!(std::isfinite(r(j)) && r(j) > 0))
            bad("diameters: particle " + std::to_string(j) + " has diameter " + number_text(r(j)) +
                " (diameters must be finite and > 0)");
        out[j] = r(j);
    }
    return out;
}

Eigen::VectorXi species_from(const py::object& obj, long n) {
    const py::array a = checked_array(obj, "species", "iu", 1, n, "(N,)");
    const auto v = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(a);
    const auto r = v.unchecked<1>();
    Eigen::VectorXi out(r.shape(0));
    for (py::ssize_t j = 0; j < r.shape(0); ++j) {
        if (r(j) < 0 || r(j) > 1000000)
            bad("species: particle " + std::to_string(j) + " has species " + std::to_string(r(j)) +
                " (species are labels 0, 1, ...; 0 = small, 1 = large)");
        out[j] = static_cast<int>(r(j));
    }
    return out;
}

Images images_from(const py::object& obj, long n) {
    const py::array a = checked_array(obj, "images", "iu", 2, n, "(N, 2)");
    const auto v = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(a);
    const auto r = v.unchecked<2>();
    Images out(2, r.shape(0));
    for (py::ssize_t j = 0; j < r.shape(0); ++j)
        for (int d = 0; d < 2; ++d) {
            if (std::llabs(r(j, d)) > 1000000000LL)
                bad("images: particle " + std::to_string(j) + " has an image counter " +
                    std::to_string(r(j, d)) + " out of range");
            out(d, j) = static_cast<int>(r(j, d));
        }
    return out;
}

Box box_from(double lx, const py::object& ly_obj, double strain) {
    const double ly = ly_obj.is_none() ? lx : ly_obj.cast<double>();
    if (!(std::isfinite(lx) && lx > 0)) bad("lx = " + number_text(lx) + " must be finite and > 0");
    if (!(std::isfinite(ly) && ly > 0)) bad("ly = " + number_text(ly) + " must be finite and > 0");
    if (!std::isfinite(strain)) bad("strain = " + number_text(strain) + " must be finite");
    return Box(lx, ly, strain);
}

// The engine's own checks (particle count, box at least twice the largest diameter).
void check_whole(const Configuration& c) {
    const auto p = c.problems();
    if (p.empty()) return;
    std::string m = "invalid configuration: ";
    for (size_t k = 0; k < p.size(); ++k) m += (k ? "; " : "") + p[k];
    bad(m);
}

// Species when none are given: 0 for the disks of the smallest diameter, 1 for the others (the
// binary mixture's labels).
Eigen::VectorXi default_species(const VecX& d) {
    Eigen::VectorXi s(d.size());
    const double dmin = d.size() ? d.minCoeff() : 0;
    for (Eigen::Index j = 0; j < d.size(); ++j) s[j] = d[j] > dmin ? 1 : 0;
    return s;
}

Configuration make(const py::object& positions, const py::object& diameters, double lx,
                   const py::object& ly, double strain, const py::object& species,
                   const py::object& images) {
    Configuration c;
    c.positions = positions_from(positions, -1);
    const long n = c.positions.cols();
    c.diameters = diameters_from(diameters, n);
    c.species = species.is_none() ? default_species(c.diameters) : species_from(species, n);
    c.images = images.is_none() ? Images::Zero(2, n) : images_from(images, n);
    c.box = box_from(lx, ly, strain);
    check_whole(c);
    return c;
}

py::array_t<double> positions_array(const Configuration& c) {
    py::array_t<double> a({static_cast<py::ssize_t>(c.size()), py::ssize_t{2}});
    auto w = a.mutable_unchecked<2>();
    for (int j = 0; j < c.size(); ++j) w(j, 0) = c.positions(0, j), w(j, 1) = c.positions(1, j);
    return a;
}

}  // namespace

Configuration& configuration_of(py::handle c) {
    if (!py::isinstance<Configuration>(c))
        throw py::type_error("expected a jamscope.Configuration, got " +
                             std::string(py::str(py::type::of(c))));
    return c.cast<Configuration&>();
}

StateInfo state_info(py::handle conf) {
    StateInfo s;
    s.strain_origin = configuration_of(conf).box.strain();
    if (!py::hasattr(conf, "_state")) return s;
    const py::dict d = conf.attr("_state");
    s.protocol = d["protocol"].cast<std::string>();
    s.step = d["step"].cast<long>();
    s.strain_origin = d["strain_origin"].cast<double>();
    s.iterations = d["iterations"].cast<long>();
    s.stop_reason = d["stop_reason"].cast<std::string>();
    return s;
}

void set_state_info(py::handle conf, const StateInfo& s) {
    py::dict d;
    d["protocol"] = s.protocol, d["step"] = s.step, d["strain_origin"] = s.strain_origin;
    d["iterations"] = s.iterations, d["stop_reason"] = s.stop_reason;
    conf.attr("_state") = d;
}

namespace {

// A copy of the Python object conf: the configuration and what state_info() says of it.
py::object copy_of(const py::object& conf) {
    py::object out = py::cast(Configuration(configuration_of(conf)));
    if (py::hasattr(conf, "_state")) set_state_info(out, state_info(conf));
    return out;
}

}  // namespace

void bind_configuration(py::module_& m) {
    py::class_<Configuration>(m, "Configuration", py::dynamic_attr(), R"doc(
A packing of N disks in a periodic Lees-Edwards box.

Configuration(positions, diameters, *, lx, ly=None, strain=0.0, species=None, images=None)

positions: (N, 2) real array (lab frame, sigma_S); diameters: (N,) > 0; lx, ly: box edges
(ly defaults to lx); strain: the box strain gamma (Lees-Edwards offset / L_y); species: (N,)
integer labels (default: 0 for the smallest diameter, 1 for the others); images: (N, 2)
integer periodic image counters (default 0). Everything is checked before anything is built:
a ValueError names the array, the particle and what is wrong. The arrays are copied in, and
the properties return copies; setting a property checks and replaces the whole array.)doc")
        .def(py::init(&make), py::arg("positions"), py::arg("diameters"), py::kw_only(),
             py::arg("lx"), py::arg("ly") = py::none(), py::arg("strain") = 0.0,
             py::arg("species") = py::none(), py::arg("images") = py::none())
        .def_property(
            "positions", &positions_array,
            [](Configuration& c, const py::object& v) {
                c.positions = positions_from(v, c.size());
            },
            "(N, 2) float64, a copy (lab frame; may lie outside the primary cell)")
        .def_property(
            "diameters",
            [](const Configuration& c) {
                return py::array_t<double>(c.size(), c.diameters.data());
            },
            [](Configuration& c, const py::object& v) {
                Configuration t = c;  // the box check needs the new diameters
                t.diameters = diameters_from(v, c.size());
                check_whole(t);
                c = std::move(t);
            },
            "(N,) float64, a copy (sigma_S)")
        .def_property(
            "species",
            [](const Configuration& c) { return py::array_t<int>(c.size(), c.species.data()); },
            [](Configuration& c, const py::object& v) { c.species = species_from(v, c.size()); },
            "(N,) int32, a copy (0 = small, 1 = large)")
        .def_property(
            "images",
            [](const Configuration& c) {
                py::array_t<int> a({static_cast<py::ssize_t>(c.size()), py::ssize_t{2}});
                auto w = a.mutable_unchecked<2>();
                for (int j = 0; j < c.size(); ++j)
                    w(j, 0) = c.images(0, j), w(j, 1) = c.images(1, j);
                return a;
            },
            [](Configuration& c, const py::object& v) { c.images = images_from(v, c.size()); },
            "(N, 2) int32, a copy: periodic image counters")
        .def_property_readonly("n", &Configuration::size, "number of disks")
        .def_property_readonly("lx", [](const Configuration& c) { return c.box.lx(); })
        .def_property_readonly("ly", [](const Configuration& c) { return c.box.ly(); })
        .def_property(
            "strain", [](const Configuration& c) { return c.box.strain(); },
            [](Configuration& c, double g) {
                c.box = box_from(c.box.lx(), py::float_(c.box.ly()), g);
            },
            "box strain gamma (Lees-Edwards offset / L_y)")
        .def_property_readonly(
            "shift", [](const Configuration& c) { return c.box.shift(); },
            "Lees-Edwards offset: x shift of the image one cell up, gamma L_y reduced into "
            "[-L_x/2, L_x/2]")
        .def_property_readonly("phi", &Configuration::packing_fraction, "packing fraction")
        .def("wrapped", &Configuration::wrapped, "a copy with positions wrapped into the cell")
        .def("copy", &copy_of,
             "An independent copy (the arrays, the box and what measure() reports of the "
             "state's protocol, step and strain origin).")
        .def("__copy__", &copy_of)
        .def("__deepcopy__", [](const py::object& c, py::dict) { return copy_of(c); })
        .def("__len__", &Configuration::size)
        .def(
            "__eq__", [](const Configuration& a, const Configuration& b) { return a == b; },
            py::is_operator())
        .def("__repr__", [](const Configuration& c) {
            std::ostringstream os;
            os.precision(10);
            os << "jamscope.Configuration(n=" << c.size() << ", phi=" << c.packing_fraction()
               << ", lx=" << c.box.lx() << ", ly=" << c.box.ly() << ", strain=" << c.box.strain()
               << ")";
            return os.str();
        });
}

}  // namespace jam::python
