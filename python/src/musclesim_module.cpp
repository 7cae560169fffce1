// The musclesim Python module: a model file read as `musclesim run` reads it (same --set names,
// same excitation and reflex forms, same messages), simulated with the GIL released, its result as
// NumPy arrays that view the C++ table without copying. Each part is bound in its own file
// (Bindings.h, Result.h).

#include "Bindings.h"
#include "Result.h"

PYBIND11_MODULE(musclesim, m) {
    using namespace musclesim::python;
    m.doc() = "musclesim: Millard 2012 equilibrium muscles with first-order activation dynamics on "
              "Simbody, matching OpenSim 4.5.2 (the musclesim app's physics, from Python).";
    bindErrors(m);
    bindResult(m);
    bindModel(m);
    bindSweep(m);
    bindClinicalTests(m);
    bindForward(m);
}
