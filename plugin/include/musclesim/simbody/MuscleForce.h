#pragma once
/** @file
MuscleForce: a muscle model (physics/MuscleModel.h: the Millard 2012 equilibrium muscle or
Thelen 2003's, each with first-order activation dynamics) as a Simbody force element (a
SimTK::Force::Custom). It works in any MultibodySystem with any bodies.

What it adds to the system:
- continuous states (Simbody "z" variables of the GeneralForceSubsystem): the activation
  [normalized] unless activation dynamics are ignored, and the fiber length [m] unless the tendon
  is rigid;
- at every realization through Stage::Dynamics: the path kinematics and the muscle solve, done
  once and cached in the State, then the tension applied as point forces along the path and the
  state derivatives (da/dt from the excitation: the source plus any reflexes, dl/dt the solved
  fiber velocity);
- the elastic potential energy of fiber and tendon.

Typical use:
@code
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    // ... bodies ...
    MusclePath path("biceps/path", {{"origin", humerus, Vec3(0, 0.32, 0)},
                                    {"insertion", radius, Vec3(0, 0.14, 0)}});
    MuscleForce biceps(forces, MillardMuscle("biceps", parameters), path,
                       StepExcitation({0.5, 3.0, 0.3, 1.0}));
    State state = system.realizeTopology();
    system.realize(state, Stage::Velocity);
    biceps.equilibrate(state); // OpenSim's equilibrateMuscles for this muscle
@endcode

Numerical trouble follows OpenSim (docs/PHYSICS.md §10): a fiber at its minimum length is clamped
(getOutputs(state).clamped); a fiber-velocity solve that fails throws MuscleSolveError, which
Simbody's integrators treat as a failed trial step.
*/

#include "musclesim/physics/Excitation.h"
#include "musclesim/physics/MillardMuscle.h" // the two muscle models, for the callers to choose
#include "musclesim/physics/MuscleModel.h"
#include "musclesim/physics/reflexes/ReflexLaw.h"
#include "musclesim/physics/thelen/ThelenMuscle.h"
#include "musclesim/simbody/MusclePath.h"

#include <Simbody.h>

#include <memory>
#include <vector>

namespace musclesim {

class MuscleForceImpl;

/// A reflex on a muscle: its law, reading the muscle's own path and fiber and, if the law names
/// a coordinate, the angle and speed of that pin's mobilized body.
struct MuscleReflex {
    std::string name;
    std::shared_ptr<const ReflexLaw> law;
    SimTK::MobilizedBody joint; ///< a pin (one q, one u); an empty handle if the law reads none
    /// The law's inputs delayed (simbody/ReflexSensor.h: a Measure_<double>::Delay for each
    /// input the law reads), or none: the law reads the present state.
    struct DelayedInput {
        ReflexInput input;
        SimTK::Measure_<double> value;
    };
    std::vector<DelayedInput> delayed_inputs;
    /// > 0: the law's output passes through a first-order lag with this time constant [s], a
    /// continuous state e with de/dt = (law − e)/τ whose value is the reflex's excitation.
    double lag_s = 0.0;
};

/// Everything one solve of the muscle yields at one point (t, y): kept in the State's cache by
/// realizeOutputs(), or in the caller's own by solve().
struct MuscleSolution {
    PathKinematics path;
    double excitation; ///< the source's plus the reflexes', bounded (setExcitationBounds)
    double activation_derivative_per_s;
    MuscleOutputs outputs;
    std::vector<double> reflex_excitations; ///< one per reflex (makeSolution sizes them)
    std::vector<double> reflex_targets;     ///< each law's output (what a lag tends to)
};

/// Handle to the force element (no data members, as Simbody handles require).
class MuscleForce : public SimTK::Force::Custom {
public:
    /// Adds the muscle to `forces`. The muscle model and the excitation source are copied.
    MuscleForce(SimTK::GeneralForceSubsystem& forces, const MuscleModel& muscle,
                const MusclePath& path, const ExcitationSource& excitation);
    MuscleForce() = default;

    const std::string& getName() const;
    const MuscleModel& getMuscle() const;
    const MusclePath& getPath() const;
    const ExcitationSource& getExcitationSource() const;

    /// The activation state [normalized] (the excitation if activation dynamics are ignored).
    double getActivation(const SimTK::State& state) const;
    /// Stores the activation as OpenSim's muscle of the model does (MuscleModel::
    /// toActivationState); no-op without an activation state.
    void setActivation(SimTK::State& state, double activation) const;
    /// The fiber-length state [m] (for a rigid tendon, the fiber length from the path).
    double getFiberLength(const SimTK::State& state) const;
    /// Stores the fiber length as OpenSim's muscle of the model does (MuscleModel::
    /// toFiberLengthState); no-op for a rigid tendon.
    void setFiberLength(SimTK::State& state, double fiber_length_m) const;

    /// Adds a reflex: its output is added to the excitation source's, as OpenSim sums
    /// controllers (no clamp). Before the system's topology is realized. Throws
    /// std::invalid_argument if the muscle has no activation state (its activation would be the
    /// excitation the reflex reads the muscle to make).
    void addReflex(const MuscleReflex& reflex);
    int getNumReflexes() const;
    /// Bounds the summed excitation to [low, high] before it drives the activation dynamics
    /// (default: unbounded, as OpenSim). Before the system's topology is realized.
    void setExcitationBounds(double low, double high);
    const MuscleReflex& getReflex(int index) const;

    /// The excitation [normalized] at this state: the source's u(t) plus every reflex's output.
    /// Solves the muscle if the state's cache does not hold it (a reflex reads the solution).
    double calcExcitation(const SimTK::State& state) const;
    /// Reflex `index`'s part of that excitation (read from the cache like getOutputs).
    double getReflexExcitation(const SimTK::State& state, int index) const;
    /// Sets every lagged reflex's state to its law's present output (as if it had held), at a
    /// state realized to Velocity.
    void setReflexLagsToSteadyState(SimTK::State& state) const;

    /// Solves the muscle at this state (realized to Stage::Velocity at least) and keeps the
    /// solution in the state's cache; nothing to do if it holds the solution already. Realizing
    /// the system through Stage::Dynamics does this too (the force needs it). Throws
    /// MuscleSolveError if the solve fails.
    void realizeOutputs(const SimTK::State& state) const;
    /// The getters below read the solution from the cache and never solve: they require
    /// realizeOutputs (or the system realized through Dynamics) since the state last changed,
    /// and throw std::logic_error otherwise.
    ///
    /// Everything the muscle reports at this state.
    const MuscleOutputs& getOutputs(const SimTK::State& state) const;
    /// The whole solution at this state (outputs, path, excitation, reflexes), solved first
    /// unless the cache holds it (as realizeOutputs).
    const MuscleSolution& getSolution(const SimTK::State& state) const;
    /// L and dL/dt of the path at this state.
    const PathKinematics& getPathKinematics(const SimTK::State& state) const;
    /// da/dt [1/s] at this state; 0 without an activation state.
    double getActivationDerivative(const SimTK::State& state) const;
    /// The moment arm [m per rad for a pin] about generalized speed `mobility` of `body`'s
    /// mobilizer: r = −∂L/∂q (Stage::Position).
    double calcMomentArm(const SimTK::State& state, const SimTK::MobilizedBody& body,
                         int mobility = 0) const;

    /// Solves the initial fiber equilibrium at the state's activation, path length and
    /// lengthening speed and stores it (OpenSim's equilibrateMuscles for this muscle,
    /// MuscleModel::calcEquilibrium). The state must be realized to Stage::Velocity. Throws
    /// MuscleCannotEquilibrateError if it fails.
    EquilibriumResult equilibrate(SimTK::State& state) const;

    /// The muscle's equations without a State, for an evaluator that computes the system's
    /// derivative by itself (model/PinTreeDynamics.h). Its states are getNumStates() values
    /// from getFirstZIndex(): the activation (if any), the fiber length (if any), then each
    /// lagged reflex's state.
    int getNumStates() const;
    /// The system's Z index of the muscle's first state; the topology must be realized.
    SimTK::SystemZIndex getFirstZIndex(const SimTK::State& state) const;
    /// Whether some reflex reads a delayed input (the State's history: solve() cannot).
    bool hasDelayedReflexes() const;
    /// A solution sized for this muscle's reflexes (solve() then allocates nothing).
    MuscleSolution makeSolution() const;
    /// Solves the muscle at time `t_s` with its states `z`, its path's kinematics `path`, and
    /// the angle [rad] and speed [rad/s] of the coordinate each reflex reads (entry k for reflex
    /// k; unused for one that reads none): what realizeOutputs() computes from a State, into
    /// `solution` (from makeSolution()). Throws MuscleSolveError as the realization does, and
    /// std::logic_error if a reflex is delayed.
    void solve(double t_s, const double* z, const PathKinematics& path,
               const double* reflex_angles_rad, const double* reflex_speeds_radps,
               MuscleSolution& solution) const;
    /// The time derivatives of the muscle's states at `solution`, into zdot[0 … getNumStates()).
    void calcStateDerivatives(const MuscleSolution& solution, double* zdot) const;
    /// False only if the fiber cannot be clamped at this state (an elastic tendon whose
    /// fiber-length state is above the minimum fiber length): what a clamp check may skip
    /// without solving.
    bool mayBeClamped(const SimTK::State& state) const;

private:
    const MuscleForceImpl& getMuscleImpl() const;
};

} // namespace musclesim
