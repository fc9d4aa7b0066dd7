#pragma once
// What the binding files share: NumPy arrays made from the engine's vectors without copying them (and
// columns of records), the wall-clock interval of a computation, and each part's registration.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "diagnostics/Regime.h"

namespace arco::python {

namespace py = pybind11;

// A 1-D array that takes over `values`: the vector moves into a capsule the array keeps alive.
template <class T>
py::array_t<T> toArray(std::vector<T>&& values)
{
    auto* owned = new std::vector<T>(std::move(values));
    py::capsule free(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
    return py::array_t<T>({owned->size()}, {sizeof(T)}, owned->data(), free);
}

// When a computation ran, on the clock of Python's time.monotonic() (CLOCK_MONOTONIC): taken with the
// GIL released, so two threads' intervals overlap when, and only when, they really ran together.
struct ComputeInterval {
    double started = 0.0, finished = 0.0;
    static double now()
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    }
    py::tuple tuple() const { return py::make_tuple(started, finished); }
};

// Runs `work` with the GIL released and records when it ran.
template <class Work>
auto computeWithoutGil(ComputeInterval& interval, Work&& work)
{
    py::gil_scoped_release release;
    interval.started = ComputeInterval::now();
    auto result = work();
    interval.finished = ComputeInterval::now();
    return result;
}



// A NumPy array of strings (regime ids, string names): numpy.array(list of str).
inline py::object toStringArray(const std::vector<std::string>& values)
{
    py::list list;
    for (const std::string& v : values)
        list.append(v);
    return py::module_::import("numpy").attr("array")(list);
}

// One field of every row as an array: numbers as numbers, flags as booleans, regimes by their ids.
template <class Row, class Field>
py::object column(const std::vector<Row>& rows, Field Row::*field)
{
    if constexpr (std::is_same_v<Field, Regime>) {
        std::vector<std::string> ids;
        for (const Row& r : rows)
            ids.emplace_back(regimeId(r.*field));
        return toStringArray(ids);
    } else {
        using Stored = std::conditional_t<std::is_same_v<Field, bool>, std::uint8_t, Field>;
        std::vector<Stored> values;
        values.reserve(rows.size());
        for (const Row& r : rows)
            values.push_back(static_cast<Stored>(r.*field));
        py::object array = toArray(std::move(values));
        return std::is_same_v<Field, bool> ? array.attr("astype")("bool") : array;
    }
}

// Each part of the module registers itself (ArcoModule.cpp calls them).
void bindSimulate(py::module_& m);
void bindPlayabilityMap(py::module_& m);
void bindEpisode(py::module_& m);
void bindRender(py::module_& m);

} // namespace arco::python
