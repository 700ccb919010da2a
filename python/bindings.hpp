// What the binding units of the Python module share: their registration functions and the way a
// long engine call runs (off the GIL, stoppable by Ctrl-C).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "engine/configuration.hpp"
#include "engine/errors.hpp"
#include "engine/run_control.hpp"

namespace jam::python {

namespace py = pybind11;

void bind_configuration(py::module_& m);
void bind_protocols(py::module_& m);
void bind_files(py::module_& m);
void bind_render(py::module_& m);
void bind_analysis(py::module_& m);
void bind_run_file(py::module_& m);
void bind_sweep(py::module_& m);

// The Configuration held by a Python `Configuration` object.
Configuration& configuration_of(py::handle c);

// What the console's `show` reports of a state beside its observables: the protocol and step of
// the frame that made it, the box strain the run started from (the applied strain is gamma -
// strain_origin), and the last relaxation's iteration count and stop reason, as the console's
// session sets them when a command ends (tui/session/session.cpp, Session::commit). Kept on the
// Python object (its `_state` attribute) by the protocols; a Configuration no protocol has run
// on is a plain state: protocol "state", step 0, strain_origin its own box strain.
struct StateInfo {
    std::string protocol = "state";
    long step = 0;
    double strain_origin = 0;
    long iterations = 0;
    std::string stop_reason;
};
StateInfo state_info(py::handle conf);
void set_state_info(py::handle conf, const StateInfo& s);

// Runs body() (an engine call that touches no Python object) on a worker thread with the GIL
// released, while this thread checks Python's signals every 20 ms. A pending KeyboardInterrupt
// (or any exception a signal handler raises) stops the engine through `control` at its next safe
// point; once the worker has returned, that exception is raised. The engine's own exceptions
// are rethrown here, on the Python thread.
template <class Body>
auto run_interruptible(RunControl& control, Body&& body) {
    using Result = decltype(body());
    std::optional<Result> out;
    std::exception_ptr error;
    bool done = false, interrupted = false;
    std::mutex mutex;
    std::condition_variable cv;
    {
        py::gil_scoped_release release;
        std::thread worker([&] {
            try {
                out.emplace(body());
            } catch (...) {
                error = std::current_exception();
            }
            std::lock_guard lock(mutex);
            done = true;
            cv.notify_all();
        });
        std::unique_lock lock(mutex);
        while (!cv.wait_for(lock, std::chrono::milliseconds(20), [&] { return done; })) {
            if (interrupted) continue;
            lock.unlock();
            {
                py::gil_scoped_acquire acquire;
                if (PyErr_CheckSignals() != 0) interrupted = true;  // the exception stays set
            }
            if (interrupted) control.request_stop();
            lock.lock();
        }
        lock.unlock();
        worker.join();
    }
    if (interrupted) throw py::error_already_set();
    if (error) std::rethrow_exception(error);
    return std::move(*out);
}

}  // namespace jam::python
