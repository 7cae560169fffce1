#pragma once
/** @file
OpenSim's forward tool: what `opensim-cmd run-tool SETUP.xml` does with a ForwardTool setup file
(docs/FORWARD.md). The setup names the model, the span, the integrator's settings, the
controllers the tool adds to the model (a ControlSetController with a ControlSet .xml or a .sto
controls file, and any controller the model reader takes), the initial states and the results
folder; relative paths are taken from the setup file's folder, as OpenSim does.

The run integrates with Runge-Kutta-Merson at the setup's integrator_error_tolerance, its
minimum and maximum step, from the model's default state overwritten by a row of the states
file (raw: no clamping, no equilibrium unless solve_for_equilibrium_for_auxiliary_states), and
records every integrator step, as OpenSim's Manager does. It writes `<name>_states.sto`,
`<name>_controls.sto` and `<name>_states_degrees.mot` (io/Storage.h) with OpenSim's labels.

A states file's column for a model state is found by OpenSim's rules (findStateColumn): its
full path, the path with leading components removed, and the 3.x names (`r_elbow_flex`,
`r_elbow_flex_u`, `BRA.activation`).
*/

#include "musclesim/io/OsimReader.h"
#include "musclesim/io/Storage.h"
#include "musclesim/simulation/Simulation.h"

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace musclesim::io {

/// The most rows a forward run records (a row per step): a run whose span needs more steps of
/// the largest allowed size is refused before it starts, and one that reaches it stops there
/// (its rows kept). OpenSim's longest arm runs take some 10^5 steps.
constexpr std::size_t kMaxForwardRows = 1'000'000;

/// A problem in a setup file or what it names: the message names the file (and line) and what
/// is allowed.
class ForwardSetupError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

namespace detail {
struct ForwardSetupDocument; // the parsed XML, kept for the controllers it holds
}

/// A ForwardTool setup as OpenSim reads it, with OpenSim 4.5.2's defaults for what it omits.
struct ForwardSetup {
    std::string setup_file;
    std::string name;              ///< the tool's name: the output files' prefix
    std::string model_file;        ///< from the setup's folder
    std::string results_directory; ///< from the setup's folder (OpenSim's default "./")
    int output_precision = 8;      ///< decimals written
    double initial_time_s = 0.0;
    double final_time_s = 1.0;
    bool solve_for_equilibrium = false; ///< solve_for_equilibrium_for_auxiliary_states
    /// Read and kept; OpenSim's Manager returns after every step, where the limit never acts.
    int maximum_number_of_integrator_steps = 20000;
    double maximum_step_s = 1.0;
    double minimum_step_s = 1e-8;
    double error_tolerance = 1e-5; ///< integrator_error_tolerance
    std::string states_file;       ///< from the setup's folder; "" for none
    int num_controllers = 0;       ///< the enabled controllers the tool adds to the model
    std::shared_ptr<const detail::ForwardSetupDocument> document;
};

/// Reads a setup file (any OpenSim document version; AbstractTool's 1.x/2.x renamings applied).
/// Throws ForwardSetupError with file and line for malformed XML, another tool, a value out of
/// range, and what musclesim does not run: force-set files, replace_force_set, analyses,
/// external loads, use_specified_dt.
ForwardSetup readForwardSetup(const std::string& path);

/// The index of the column of `labels` holding the model state `state_path` (e.g.
/// "/jointset/r_elbow/r_elbow_flex/value"), by OpenSim's rules in order: the path itself; the
/// path with leading components removed one at a time; for `value` the coordinate's name, for
/// `speed` the coordinate's name + `_u`, otherwise the last two components joined by a dot
/// (`BRA.fiber_length`). labels.size() if none.
std::size_t findStateColumn(const std::vector<std::string>& labels, const std::string& state_path);

struct ForwardToolOptions {
    std::vector<PropertySetting> settings; ///< applied to the model file
    /// false: a model state the states file lacks is an error naming it; true: it starts from
    /// the model's default, as OpenSim does (with a warning).
    bool allow_missing_states = false;
    /// OpenSim's own by default; another runs the same setup faster (its tolerance then means
    /// what SimulationOptions::accuracy means, calibrated to RK-Merson's).
    IntegratorKind integrator = IntegratorKind::RungeKuttaMerson;
    std::function<void(double, double)> progress; ///< (t, t_end) [s]
};

struct ForwardToolRun {
    StorageTable states;   ///< "<name>_states": time, then every state variable
    StorageTable controls; ///< "controls": time, then every actuator's control
    SimulationResult simulation;
    double initial_time_s = 0.0;             ///< the states file's row time if one was used
    std::vector<std::string> state_names;    ///< OpenSim's paths of the states
    std::vector<std::string> missing_states; ///< started from defaults (allow_missing_states)
};

/// Runs the setup. Throws ForwardSetupError / OsimError for bad input (before anything runs);
/// an integration that cannot go on ends the run early (simulation.completed false) with the
/// rows so far.
ForwardToolRun runForwardTool(const ForwardSetup& setup, const ForwardToolOptions& options = {});

/// The three files of the run in `results_directory` (created if absent), with the setup's
/// precision; returns their paths.
std::vector<std::string> writeForwardToolResults(const ForwardSetup& setup,
                                                 const ForwardToolRun& run);

} // namespace musclesim::io
