// The Python module `arco` (docs/python.md). The engine's and the command line's errors are turned
// into Python's: a bad argument (std::invalid_argument, whose message names the command's option,
// "--beta must lie in ...") becomes a ValueError naming the keyword argument ("beta must lie in ...").

#include <regex>
#include <stdexcept>
#include <string>

#include "Bindings.h"

namespace arco::python {

namespace {

// "--frog-force must be ..." -> "frog_force must be ...": the option as the keyword that carries it.
std::string keywordNames(const std::string& message)
{
    static const std::regex option("--([a-z][a-z0-9-]*)");
    std::string out;
    auto last = message.cbegin();
    for (std::sregex_iterator it(message.begin(), message.end(), option), end; it != end; ++it) {
        out.append(last, (*it)[0].first);
        std::string name = (*it)[1].str();
        for (char& c : name)
            if (c == '-')
                c = '_';
        out += name;
        last = (*it)[0].second;
    }
    out.append(last, message.cend());
    return out;
}

} // namespace

} // namespace arco::python

PYBIND11_MODULE(arco, m)
{
    using namespace arco::python;
    m.doc() = "Arco, a physically modelled bowed violin: the string, its diagnostics, the paper's experiments "
              "and the instrument, from Python (docs/python.md)";
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p)
                std::rethrow_exception(p);
        } catch (const std::invalid_argument& e) {
            PyErr_SetString(PyExc_ValueError, keywordNames(e.what()).c_str());
        }
    });
    // Every call returns NumPy arrays: an interpreter without NumPy is told so now, with the one the
    // module was built for, rather than at the first call.
    try {
        py::module_::import("numpy");
    } catch (const py::error_already_set&) {
        const std::string executable = py::module_::import("sys").attr("executable").cast<std::string>();
        throw py::import_error("arco returns NumPy arrays, and this Python (" + executable +
                               ") has no numpy: use the interpreter arco was built for (" ARCO_PYTHON_EXECUTABLE
                               ") or install numpy (Debian: python3-numpy)");
    }
    bindSimulate(m);
    bindPlayabilityMap(m);
    bindEpisode(m);
    bindRender(m);
}
