#pragma once
/** @file
The one-line excitation forms of the command line (`--excitation`), of sweep run files and of
Python's `excitation=`, each an OpenSim function: `KIND:ARGUMENTS`, such as `step:T0,T1,U0,U1`
(StepFunction), `linear:T,U;T,U;...` (PiecewiseLinearFunction) or `file:CONTROLS.sto[:METHOD]` (a
controls file, read as a PrescribedController reads it). The forms are one table in
ExcitationText.cpp, from which the parser, its error messages and the help texts
(describeExcitationForms, as `musclesim run --help` shows it) are made.

Prefixed `MUSCLE=` a form sets that muscle's excitation only (`biceps=sine:0.2,6.28,0,0.5`);
otherwise every muscle's (a controls file: each muscle from its own column).
*/

#include "musclesim/model/ModelSpec.h"
#include "musclesim/physics/Excitation.h"

#include <memory>
#include <string>

namespace musclesim::io {

/// "allowed: step:T0,T1,U0,U1, constant:U, ..., each optionally prefixed MUSCLE=": what the
/// parse errors say.
std::string allowedExcitationForms();

/// Every form with what it is in OpenSim, for help texts: "step:T0,T1,U0,U1 (StepFunction),
/// constant:U (Constant), ...".
std::string describeExcitationForms();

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
