// The compiled part of the Python package jamscope (jamscope._core); python/jamscope/__init__.py
// is its public face. Engine input errors become jamscope.InputError (a ValueError) with the
// engine's message; a protocol failure becomes jamscope.ProtocolError (a RuntimeError).
#include "engine/errors.hpp"
#include "engine/protocols/protocol.hpp"
#include "python/bindings.hpp"

PYBIND11_MODULE(_core, m) {
    namespace py = pybind11;
    m.doc() = "jamscope engine, storage and renderer bindings";
    m.attr("version") = JAM_VERSION;
    py::register_exception<jam::InputError>(m, "InputError", PyExc_ValueError)
        .attr("__doc__") = "Bad input to the engine or a file (a ValueError): the console's "
                           "message, naming what was wrong and where.";
    py::register_exception<jam::ProtocolError>(m, "ProtocolError", PyExc_RuntimeError)
        .attr("__doc__") = "A protocol failed in a way that makes its result meaningless (a "
                           "RuntimeError), e.g. non-finite forces in a relaxation.";
    jam::python::bind_configuration(m);
    jam::python::bind_protocols(m);
    jam::python::bind_files(m);
    jam::python::bind_render(m);
    jam::python::bind_analysis(m);
    jam::python::bind_run_file(m);
    jam::python::bind_sweep(m);
}
