#pragma once
/** @file
The one-line excitation forms of the command line (`--excitation`) and of sweep run files, each
an OpenSim function:

| form | OpenSim function |
|---|---|
| `step:T0,T1,U0,U1` | StepFunction (transition start and end times [s], start and end values) |
| `constant:U` | Constant |
| `linear:T,U;T,U;...` | PiecewiseLinearFunction through the points (linear beyond them) |
| `piecewise-constant:T,U;...` | PiecewiseConstantFunction (each value held until the next time) |
| `spline:T,U;...` | SimmSpline through the points |
| `sine:AMPLITUDE,OMEGA,PHASE,OFFSET` | Sine: AMPLITUDE sin(OMEGA t + PHASE) + OFFSET, OMEGA in
rad/s | | `file:CONTROLS.sto[:METHOD]` | a controls file, a column per muscle, read as a
PrescribedController reads it (METHOD its interpolation_method: 0 piecewise constant, 1 linear
(default), 3 cubic, 5 quintic) |

Prefixed `MUSCLE=` a form sets that muscle's excitation only (`biceps=sine:0.2,6.28,0,0.5`);
otherwise every muscle's (a controls file: each muscle from its own column).
*/

#include "musclesim/model/ModelSpec.h"
#include "musclesim/physics/Excitation.h"

#include <memory>
#include <string>

namespace musclesim::io {

/// Parses one form other than `file:`; throws std::invalid_argument starting with
/// "<where> <text>: " and saying which forms are allowed (`where` names the option or file
/// position, e.g. "--excitation"). A parameter out of range throws InvalidParameterError.
std::shared_ptr<const ExcitationSource> parseExcitationText(const std::string& text,
                                                            const std::string& where);

/// Applies one `[MUSCLE=]FORM` to `spec`. A controls file is looked up from the working folder,
/// then beside `model_path`; every muscle it is to drive needs a column, and every column a
/// muscle. Throws std::invalid_argument (or io::ControlsFileError) naming what is wrong.
void applyExcitationText(ModelSpec& spec, const std::string& text, const std::string& where,
                         const std::string& model_path);

/// Checks the syntax of `[MUSCLE=]FORM` without a model: parses every form but `file:`, whose
/// file is read (and its columns matched to muscles) when applied. Throws as
/// parseExcitationText.
void checkExcitationText(const std::string& text, const std::string& where);

} // namespace musclesim::io
