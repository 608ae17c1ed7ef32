#pragma once
// The argument checks the module's functions share: a ValueError names the function, the Python
// argument, the value given and what is allowed, before the libraries' own checks see it.

#include <charconv>
#include <cmath>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <shockbench/reference/flow_state.hpp>

namespace shockbench::python {

namespace py = pybind11;

// forcecast: lists, integers and strided arrays are accepted and read as contiguous doubles.
using Positions = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The shortest text that reads back as the same double, so a message quotes what was given.
inline std::string number(double value) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  return std::string(buffer, end);
}

// One argument check of one function: the ValueError names both, the value and what is allowed.
struct Checker {
  const char* function;

  [[noreturn]] void fail(const std::string& name, const std::string& value,
                         const std::string& allowed) const {
    throw py::value_error(std::string("shockbench.") + function + ": " + name + " = " + value
                          + " is out of range (allowed: " + allowed + ")");
  }
  void require(bool ok, const std::string& name, double value, const std::string& allowed) const {
    if (!ok) fail(name, number(value), allowed);
  }
  void gamma(double g) const { require(std::isfinite(g) && g > 1.0, "gamma", g, "finite, > 1"); }
  void positive(const char* name, double v) const {
    require(std::isfinite(v) && v > 0.0, name, v, "finite, > 0");
  }
  void time(double t, bool zero_allowed) const {
    require(std::isfinite(t) && (zero_allowed ? t >= 0.0 : t > 0.0), "t", t,
            zero_allowed ? "finite, >= 0" : "finite, > 0");
  }
  reference::Geometry geometry(const std::string& name) const {
    if (name == "planar") return reference::Geometry::planar;
    if (name == "cylindrical") return reference::Geometry::cylindrical;
    if (name == "spherical") return reference::Geometry::spherical;
    fail("geometry", "'" + name + "'", "'planar', 'cylindrical', 'spherical'");
  }
  // Every position of a sample array, by index, so that a bad one is found in a large array.
  void positions(const Positions& xs, const char* name, bool radial) const {
    const double* data = xs.data();
    for (py::ssize_t i = 0; i < xs.size(); ++i) {
      const double v = data[i];
      const bool ok = radial ? std::isfinite(v) && v >= 0.0 : !std::isnan(v);
      if (!ok) {
        fail(std::string(name) + ".flat[" + std::to_string(i) + "]", number(v),
             radial ? "finite, >= 0" : "not NaN");
      }
    }
  }
};

}  // namespace shockbench::python
