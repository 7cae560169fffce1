#include "musclesim/simbody/MuscleForce.h"

#include "musclesim/simbody/ReflexSensor.h"

#include "musclesim/support/Log.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

namespace musclesim {

using SimTK::Stage;
using SimTK::State;

namespace {
/// A muscle's readings of the State: its Z block, the coordinates its reflexes read and their
/// delayed inputs.
class StateReadings {
public:
    StateReadings(const State& state, SimTK::SubsystemIndex subsystem, SimTK::ZIndex first_z)
        : m_state(state), m_z(state.getZ(subsystem)), m_first_z(first_z) {}
    double time() const { return m_state.getTime(); }
    double z(int offset) const { return m_z[m_first_z + offset]; }
    double angle(const MuscleReflex& reflex, std::size_t) const {
        return reflex.joint.getOneQ(m_state, 0);
    }
    double speed(const MuscleReflex& reflex, std::size_t) const {
        return reflex.joint.getOneU(m_state, 0);
    }
    double delayed(const MuscleReflex::DelayedInput& input) const {
        return input.value.getValue(m_state);
    }

private:
    const State& m_state;
    const SimTK::Vector& m_z;
    SimTK::ZIndex m_first_z;
};

/// The same readings from plain arrays (MuscleForce::solve); there are no delayed inputs.
class ArrayReadings {
public:
    ArrayReadings(double time_s, const double* z, const double* angles_rad,
                  const double* speeds_radps)
        : m_time_s(time_s), m_z(z), m_angles_rad(angles_rad), m_speeds_radps(speeds_radps) {}
    double time() const { return m_time_s; }
    double z(int offset) const { return m_z[offset]; }
    double angle(const MuscleReflex&, std::size_t k) const { return m_angles_rad[k]; }
    double speed(const MuscleReflex&, std::size_t k) const { return m_speeds_radps[k]; }
    double delayed(const MuscleReflex::DelayedInput&) const { return 0.0; } // never called

private:
    double m_time_s;
    const double* m_z;
    const double* m_angles_rad;
    const double* m_speeds_radps;
};
} // namespace

/// The implementation behind MuscleForce (see MuscleForce.h).
class MuscleForceImpl : public SimTK::Force::Custom::Implementation {
public:
    MuscleForceImpl(const SimTK::GeneralForceSubsystem& forces, const MuscleModel& muscle,
                    const MusclePath& path, const ExcitationSource& excitation)
        : m_subsystem(forces.getMySubsystemIndex()), m_muscle_model(muscle.clone()),
          m_muscle(*m_muscle_model), m_path(path), m_excitation(excitation.clone()) {}

    const MuscleModel& muscle() const { return m_muscle; }
    const MusclePath& path() const { return m_path; }
    const ExcitationSource& excitation() const { return *m_excitation; }
    const std::vector<MuscleReflex>& reflexes() const { return m_reflexes; }
    bool bounded() const {
        return std::isfinite(m_excitation_low) || std::isfinite(m_excitation_high);
    }
    void setExcitationBounds(double low, double high) {
        if (!(low <= high)) {
            throw std::invalid_argument(m_muscle.getName() + ": excitation bounds [" +
                                        std::to_string(low) + ", " + std::to_string(high) +
                                        "] are empty");
        }
        m_excitation_low = low;
        m_excitation_high = high;
    }
    void addReflex(const MuscleReflex& reflex) {
        if (!m_muscle.hasActivationState()) {
            throw std::invalid_argument(m_muscle.getName() + ": reflex '" + reflex.name +
                                        "' needs activation dynamics (with "
                                        "ignore_activation_dynamics the activation is the "
                                        "excitation the reflex would change)");
        }
        m_reflexes.push_back(reflex);
    }

    void realizeTopology(State& state) const override {
        const int num_muscle_states =
            (m_muscle.hasActivationState() ? 1 : 0) + (m_muscle.hasFiberLengthState() ? 1 : 0);
        m_lag_z.assign(m_reflexes.size(), -1);
        int num_states = num_muscle_states;
        for (std::size_t k = 0; k < m_reflexes.size(); ++k) {
            if (m_reflexes[k].lag_s > 0.0) {
                m_lag_z[k] = num_states++;
            }
        }
        if (num_states > 0) {
            SimTK::Vector initial(num_states);
            int k = 0;
            if (m_muscle.hasActivationState()) {
                initial[k++] = m_muscle.getDefaultActivationState();
            }
            if (m_muscle.hasFiberLengthState()) {
                initial[k++] = m_muscle.getDefaultFiberLengthState();
            }
            for (; k < num_states; ++k) {
                initial[k] = 0.0; // lag states; BuiltModel starts them at their steady state
            }
            m_first_z = state.allocateZ(m_subsystem, initial);
        }
        // Computable once velocities are known, so it stays valid while Dynamics is being
        // realized: calcForce() and realizeDynamics() share one solution per realization (an
        // entry whose earliest stage were Dynamics would be recomputed in each, the subsystem
        // being at Velocity until Dynamics completes). Invalidated by t, q and u through the
        // Velocity stage and by z as an explicit prerequisite.
        m_solution_cache = state.allocateCacheEntryWithPrerequisites(
            m_subsystem, Stage::Velocity, Stage::Infinity, false, false, true, {}, {},
            new SimTK::Value<MuscleSolution>(makeSolution()));
    }

    double activationState(const State& state) const {
        if (!m_muscle.hasActivationState()) {
            return m_excitation->calcValue(state.getTime());
        }
        return state.getZ(m_subsystem)[activationZ()];
    }
    void setActivationState(State& state, double activation) const {
        if (m_muscle.hasActivationState()) {
            state.updZ(m_subsystem)[activationZ()] = m_muscle.toActivationState(activation);
        }
    }
    double fiberLengthState(const State& state) const {
        if (!m_muscle.hasFiberLengthState()) {
            return realizeSolution(state).outputs.fiber_length_m;
        }
        return state.getZ(m_subsystem)[fiberLengthZ()];
    }
    void setFiberLengthState(State& state, double fiber_length_m) const {
        if (m_muscle.hasFiberLengthState()) {
            state.updZ(m_subsystem)[fiberLengthZ()] = m_muscle.toFiberLengthState(fiber_length_m);
        }
    }

    /// The solution in the cache, which realizeSolution() put there; throws if it is not.
    const MuscleSolution& getRealizedSolution(const State& state) const {
        if (!state.isCacheValueRealized(m_subsystem, m_solution_cache)) {
            throw std::logic_error(m_muscle.getName() +
                                   ": the muscle is not solved at this state; call "
                                   "realizeOutputs(state) or realize the system through "
                                   "Stage::Dynamics first");
        }
        return SimTK::Value<MuscleSolution>::downcast(
                   state.getCacheEntry(m_subsystem, m_solution_cache))
            .get();
    }

    /// Solves the muscle unless the cache holds the solution for this state already.
    const MuscleSolution& realizeSolution(const State& state) const {
        auto& entry = SimTK::Value<MuscleSolution>::updDowncast(
            state.updCacheEntry(m_subsystem, m_solution_cache));
        if (state.isCacheValueRealized(m_subsystem, m_solution_cache)) {
            return entry.get();
        }
        MuscleSolution& s = entry.upd();
        s.path = m_path.calcKinematics(state);
        solveWith(StateReadings(state, m_subsystem, m_first_z), s);
        state.markCacheValueRealized(m_subsystem, m_solution_cache);
        return s;
    }

    /// The solution at `readings` (the State's or plain arrays'), `s.path` already set.
    template <class Readings> void solveWith(const Readings& readings, MuscleSolution& s) const {
        s.excitation = m_excitation->calcValue(readings.time());
        const double activation =
            m_muscle.hasActivationState() ? readings.z(kActivationOffset) : s.excitation;
        const double fiber_length =
            m_muscle.hasFiberLengthState() ? readings.z(fiberLengthOffset()) : 0.0;
        m_muscle.calcOutputs(
            {activation, fiber_length, s.path.length_m, s.path.lengthening_speed_mps}, s.outputs);
        addReflexExcitations(readings, s);
        s.excitation = std::clamp(s.excitation, m_excitation_low, m_excitation_high);
        s.activation_derivative_per_s =
            m_muscle.hasActivationState()
                ? m_muscle.getActivationDynamics().calcDerivative(activation, s.excitation)
                : 0.0;
    }

    /// Each reflex's output from these readings, added to the excitation. The reflexes change
    /// only da/dt: the solution above depends on the activation state, not the excitation.
    template <class Readings>
    void addReflexExcitations(const Readings& readings, MuscleSolution& s) const {
        if (m_reflexes.empty()) {
            return;
        }
        const MuscleScales scales = m_muscle.getScales();
        ReflexInputs in;
        in.mtu_length_m = s.path.length_m;
        in.mtu_lengthening_speed_mps = s.path.lengthening_speed_mps;
        in.fiber_length_m = s.outputs.fiber_length_m;
        in.fiber_velocity_mps = s.outputs.fiber_velocity_mps;
        in.tendon_force_N = s.outputs.tendon_force_N;
        in.tendon_force_rate_Nps = calcTendonForceRate(s.outputs);
        for (std::size_t k = 0; k < m_reflexes.size(); ++k) {
            const MuscleReflex& reflex = m_reflexes[k];
            if (!reflex.joint.isEmptyHandle()) {
                in.joint_angle_rad = readings.angle(reflex, k);
                in.joint_speed_radps = readings.speed(reflex, k);
            }
            ReflexInputs delayed;
            for (const MuscleReflex::DelayedInput& d : reflex.delayed_inputs) {
                setReflexInput(delayed, d.input, readings.delayed(d));
            }
            s.reflex_targets[k] =
                reflex.law->calcExcitation(reflex.delayed_inputs.empty() ? in : delayed, scales);
            s.reflex_excitations[k] = m_lag_z[k] < 0 ? s.reflex_targets[k] : readings.z(m_lag_z[k]);
            s.excitation += s.reflex_excitations[k];
        }
    }

    /// The time derivatives of the muscle's states at `s`, at their offsets from `zdot`.
    template <class Derivatives>
    void writeDerivatives(const MuscleSolution& s, Derivatives&& zdot) const {
        for (std::size_t k = 0; k < m_reflexes.size(); ++k) {
            if (m_lag_z[k] >= 0) {
                zdot(m_lag_z[k]) =
                    (s.reflex_targets[k] - s.reflex_excitations[k]) / m_reflexes[k].lag_s;
            }
        }
        if (m_muscle.hasActivationState()) {
            zdot(kActivationOffset) = s.activation_derivative_per_s;
        }
        if (m_muscle.hasFiberLengthState()) {
            zdot(fiberLengthOffset()) = s.outputs.fiber_length_derivative_mps;
        }
    }

    bool hasDelayedReflexes() const {
        return std::any_of(m_reflexes.begin(), m_reflexes.end(),
                           [](const MuscleReflex& r) { return !r.delayed_inputs.empty(); });
    }
    int numStates() const {
        return (m_muscle.hasActivationState() ? 1 : 0) + (m_muscle.hasFiberLengthState() ? 1 : 0) +
               static_cast<int>(
                   std::count_if(m_lag_z.begin(), m_lag_z.end(), [](int z) { return z >= 0; }));
    }
    SimTK::ZIndex firstZ() const { return m_first_z; }
    MuscleSolution makeSolution() const {
        MuscleSolution s{};
        s.reflex_excitations.assign(m_reflexes.size(), 0.0);
        s.reflex_targets.assign(m_reflexes.size(), 0.0);
        return s;
    }

    void calcForce(const State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility_forces) const override {
        m_path.applyTension(state, realizeSolution(state).outputs.tendon_force_N, body_forces,
                            &mobility_forces);
    }

    void realizeDynamics(const State& state) const override {
        if (!m_muscle.hasActivationState() && !m_muscle.hasFiberLengthState()) {
            return; // (a muscle without activation dynamics has no reflexes)
        }
        SimTK::Vector& zdot = state.updZDot(m_subsystem);
        writeDerivatives(realizeSolution(state),
                         [&](int offset) -> double& { return zdot[m_first_z + offset]; });
    }

    SimTK::Real calcPotentialEnergy(const State& state) const override {
        const double fiber_length =
            m_muscle.hasFiberLengthState() ? state.getZ(m_subsystem)[fiberLengthZ()] : 0.0;
        return m_muscle.calcPotentialEnergy(fiber_length, m_path.calcLength(state));
    }

    SimTK::SubsystemIndex subsystem() const { return m_subsystem; }

    void setLagsToSteadyState(State& state) const {
        if (std::none_of(m_lag_z.begin(), m_lag_z.end(), [](int z) { return z >= 0; })) {
            return; // nothing to set: leave the state unsolved
        }
        const MuscleSolution& s = realizeSolution(state);
        std::vector<double> targets = s.reflex_targets; // copied: updZ invalidates the cache
        for (std::size_t k = 0; k < m_reflexes.size(); ++k) {
            if (m_lag_z[k] >= 0) {
                state.updZ(m_subsystem)[m_first_z + m_lag_z[k]] = targets[k];
            }
        }
    }

private:
    // Offsets in the muscle's Z block: activation, fiber length, then the reflexes' lags.
    static constexpr int kActivationOffset = 0;
    int fiberLengthOffset() const { return m_muscle.hasActivationState() ? 1 : 0; }
    int activationZ() const { return m_first_z + kActivationOffset; }
    int fiberLengthZ() const { return m_first_z + fiberLengthOffset(); }

    SimTK::SubsystemIndex m_subsystem;
    std::unique_ptr<const MuscleModel> m_muscle_model;
    const MuscleModel& m_muscle; ///< *m_muscle_model
    MusclePath m_path;
    std::unique_ptr<ExcitationSource> m_excitation;
    std::vector<MuscleReflex> m_reflexes;
    double m_excitation_low = -std::numeric_limits<double>::infinity();
    double m_excitation_high = std::numeric_limits<double>::infinity();
    // Set in realizeTopology (const by Simbody's design; the same for every State of the system).
    mutable SimTK::ZIndex m_first_z{0};
    mutable std::vector<int> m_lag_z; ///< per reflex: its lag state's offset from m_first_z, or −1
    mutable SimTK::CacheEntryIndex m_solution_cache;
};

MuscleForce::MuscleForce(SimTK::GeneralForceSubsystem& forces, const MuscleModel& muscle,
                         const MusclePath& path, const ExcitationSource& excitation)
    : SimTK::Force::Custom(forces, new MuscleForceImpl(forces, muscle, path, excitation)) {
    // The physics core reports what it resolved or suspects; joining a system is where it is
    // said, once per muscle.
    for (const ConfigurationNote& note : muscle.getConfigurationNotes()) {
        logMessage(note.overrides_explicit_value ? LogLevel::Warning : LogLevel::Info,
                   note.message);
    }
    for (const std::string& warning : excitation.getWarnings()) {
        logMessage(LogLevel::Warning, muscle.getName() + ": " + warning);
    }
}

const MuscleForceImpl& MuscleForce::getMuscleImpl() const {
    return static_cast<const MuscleForceImpl&>(getImplementation());
}

const std::string& MuscleForce::getName() const {
    return getMuscleImpl().muscle().getName();
}
const MuscleModel& MuscleForce::getMuscle() const {
    return getMuscleImpl().muscle();
}
const MusclePath& MuscleForce::getPath() const {
    return getMuscleImpl().path();
}
const ExcitationSource& MuscleForce::getExcitationSource() const {
    return getMuscleImpl().excitation();
}

double MuscleForce::getActivation(const State& state) const {
    return getMuscleImpl().activationState(state);
}
void MuscleForce::setActivation(State& state, double activation) const {
    getMuscleImpl().setActivationState(state, activation);
}
double MuscleForce::getFiberLength(const State& state) const {
    return getMuscleImpl().fiberLengthState(state);
}
void MuscleForce::setFiberLength(State& state, double fiber_length_m) const {
    getMuscleImpl().setFiberLengthState(state, fiber_length_m);
}
void MuscleForce::addReflex(const MuscleReflex& reflex) {
    static_cast<MuscleForceImpl&>(updImplementation()).addReflex(reflex);
}
void MuscleForce::setExcitationBounds(double low, double high) {
    static_cast<MuscleForceImpl&>(updImplementation()).setExcitationBounds(low, high);
}
int MuscleForce::getNumReflexes() const {
    return static_cast<int>(getMuscleImpl().reflexes().size());
}
const MuscleReflex& MuscleForce::getReflex(int index) const {
    return getMuscleImpl().reflexes().at(static_cast<std::size_t>(index));
}
double MuscleForce::calcExcitation(const State& state) const {
    if (getMuscleImpl().reflexes().empty() && !getMuscleImpl().bounded()) {
        return getMuscleImpl().excitation().calcValue(state.getTime());
    }
    return getMuscleImpl().realizeSolution(state).excitation;
}
void MuscleForce::setReflexLagsToSteadyState(State& state) const {
    getMuscleImpl().setLagsToSteadyState(state);
}
double MuscleForce::getReflexExcitation(const State& state, int index) const {
    return getMuscleImpl().getRealizedSolution(state).reflex_excitations.at(
        static_cast<std::size_t>(index));
}
void MuscleForce::realizeOutputs(const State& state) const {
    getMuscleImpl().realizeSolution(state);
}
const MuscleSolution& MuscleForce::getSolution(const State& state) const {
    return getMuscleImpl().realizeSolution(state);
}
const MuscleOutputs& MuscleForce::getOutputs(const State& state) const {
    return getMuscleImpl().getRealizedSolution(state).outputs;
}
const PathKinematics& MuscleForce::getPathKinematics(const State& state) const {
    return getMuscleImpl().getRealizedSolution(state).path;
}
double MuscleForce::getActivationDerivative(const State& state) const {
    return getMuscleImpl().getRealizedSolution(state).activation_derivative_per_s;
}

double MuscleForce::calcMomentArm(const State& state, const SimTK::MobilizedBody& body,
                                  int mobility) const {
    const int mobilities = body.getNumU(state);
    if (mobility < 0 || mobility >= mobilities) {
        throw std::out_of_range(
            getName() + ": calcMomentArm about mobility " + std::to_string(mobility) + " of body " +
            std::to_string(body.getMobilizedBodyIndex()) + ", whose mobilizer has " +
            std::to_string(mobilities) + " (allowed: 0 to " + std::to_string(mobilities - 1) + ")");
    }
    if (SimTK::MobilizedBody::Pin::isInstanceOf(body)) {
        return getMuscleImpl().path().calcMomentArmAboutPin(
            state, SimTK::MobilizedBody::Pin::downcast(body));
    }
    const SimTK::Vector arms =
        getMuscleImpl().path().calcMomentArms(state, body.getMatterSubsystem());
    return arms[body.getFirstUIndex(state) + mobility];
}

int MuscleForce::getNumStates() const {
    return getMuscleImpl().numStates();
}
SimTK::SystemZIndex MuscleForce::getFirstZIndex(const State& state) const {
    return SimTK::SystemZIndex(state.getZStart(getMuscleImpl().subsystem()) +
                               getMuscleImpl().firstZ());
}
bool MuscleForce::hasDelayedReflexes() const {
    return getMuscleImpl().hasDelayedReflexes();
}
MuscleSolution MuscleForce::makeSolution() const {
    return getMuscleImpl().makeSolution();
}
void MuscleForce::solve(double t_s, const double* z, const PathKinematics& path,
                        const double* reflex_angles_rad, const double* reflex_speeds_radps,
                        MuscleSolution& solution) const {
    const MuscleForceImpl& muscle_impl = getMuscleImpl();
    if (muscle_impl.hasDelayedReflexes()) {
        throw std::logic_error(getName() +
                               ": solve() cannot read delayed reflex inputs (they live in the "
                               "State's history); realize the State instead");
    }
    solution.path = path;
    muscle_impl.solveWith(ArrayReadings(t_s, z, reflex_angles_rad, reflex_speeds_radps), solution);
}
void MuscleForce::calcStateDerivatives(const MuscleSolution& solution, double* zdot) const {
    getMuscleImpl().writeDerivatives(solution, [&](int offset) -> double& { return zdot[offset]; });
}
bool MuscleForce::mayBeClamped(const State& state) const {
    const MuscleModel& muscle = getMuscleImpl().muscle();
    return !muscle.hasFiberLengthState() || getFiberLength(state) <= muscle.getMinimumFiberLength();
}

EquilibriumResult MuscleForce::equilibrate(State& state) const {
    const MuscleForceImpl& muscle_impl = getMuscleImpl();
    const double activation = muscle_impl.activationState(state);
    const PathKinematics path = muscle_impl.path().calcKinematics(state);
    const EquilibriumResult result =
        muscle_impl.muscle().calcEquilibrium(activation, path.length_m, path.lengthening_speed_mps);
    if (result.status != EquilibriumResult::Status::RigidTendon) {
        muscle_impl.setFiberLengthState(state, result.fiber_length_m);
    }
    return result;
}

} // namespace musclesim
