#pragma once
// shockbench.judge: a snapshot file, or particles as numpy arrays, judged against a case's exact
// solution by the code `shockbench judge` runs (verification's judge module).

#include <pybind11/pybind11.h>

namespace shockbench::python {

void define_judge(pybind11::module_& m);

}  // namespace shockbench::python
