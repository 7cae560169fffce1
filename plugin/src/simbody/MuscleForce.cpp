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
/// Everything computed once per state through Stage::Dynamics.
struct MuscleSolution {
    PathKinematics path;
    double excitation; ///< the source's plus the reflexes'
    double activation_derivative_per_s;
    MuscleOutputs outputs;
    std::vector<double> reflex_excitations; ///< sized when the cache entry is made: no allocation
    std::vector<double> reflex_targets;     ///< each law's output (what a lag tends to)
};
} // namespace

/// The implementation behind MuscleForce (see MuscleForce.h).
class MuscleForceImpl : public SimTK::Force::Custom::Implementation {
public:
    MuscleForceImpl(const SimTK::GeneralForceSubsystem& forces, const MillardMuscle& muscle,
                    const MusclePath& path, const ExcitationSource& excitation)
        : m_subsystem(forces.getMySubsystemIndex()), m_muscle(muscle), m_path(path),
          m_excitation(excitation.clone()) {}

    const MillardMuscle& muscle() const { return m_muscle; }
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
        MuscleSolution initial{};
        initial.reflex_excitations.assign(m_reflexes.size(), 0.0);
        initial.reflex_targets.assign(m_reflexes.size(), 0.0);
        m_solution_cache = state.allocateCacheEntryWithPrerequisites(
            m_subsystem, Stage::Velocity, Stage::Infinity, false, false, true, {}, {},
            new SimTK::Value<MuscleSolution>(initial));
    }

    double activationState(const State& state) const {
        if (!m_muscle.hasActivationState()) {
            return m_excitation->calcValue(state.getTime());
        }
        return state.getZ(m_subsystem)[activationZ()];
    }
    void setActivationState(State& state, double activation) const {
        if (m_muscle.hasActivationState()) {
            state.updZ(m_subsystem)[activationZ()] =
                m_muscle.getActivationDynamics().clampActivation(activation);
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
            state.updZ(m_subsystem)[fiberLengthZ()] =
                std::max(fiber_length_m, m_muscle.getMinimumFiberLength());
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
        s.excitation = m_excitation->calcValue(state.getTime());
        const double activation =
            m_muscle.hasActivationState() ? state.getZ(m_subsystem)[activationZ()] : s.excitation;
        const double fiber_length =
            m_muscle.hasFiberLengthState() ? state.getZ(m_subsystem)[fiberLengthZ()] : 0.0;
        m_muscle.calcOutputs(
            {activation, fiber_length, s.path.length_m, s.path.lengthening_speed_mps}, s.outputs);
        addReflexExcitations(state, s);
        s.excitation = std::clamp(s.excitation, m_excitation_low, m_excitation_high);
        s.activation_derivative_per_s =
            m_muscle.hasActivationState()
                ? m_muscle.getActivationDynamics().calcDerivative(activation, s.excitation)
                : 0.0;
        state.markCacheValueRealized(m_subsystem, m_solution_cache);
        return s;
    }

    /// Each reflex's output from this state's sensors, added to the excitation. The reflexes
    /// change only da/dt: the solution above depends on the activation state, not the excitation.
    void addReflexExcitations(const State& state, MuscleSolution& s) const {
        if (m_reflexes.empty()) {
            return;
        }
        const MillardMuscleParameters& p = m_muscle.getParameters();
        const MuscleScales scales{p.optimal_fiber_length, p.max_contraction_velocity,
                                  p.max_isometric_force};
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
                in.joint_angle_rad = reflex.joint.getOneQ(state, 0);
                in.joint_speed_radps = reflex.joint.getOneU(state, 0);
            }
            ReflexInputs delayed;
            for (const MuscleReflex::DelayedInput& d : reflex.delayed_inputs) {
                setReflexInput(delayed, d.input, d.value.getValue(state));
            }
            s.reflex_targets[k] =
                reflex.law->calcExcitation(reflex.delayed_inputs.empty() ? in : delayed, scales);
            s.reflex_excitations[k] = m_lag_z[k] < 0
                                          ? s.reflex_targets[k]
                                          : state.getZ(m_subsystem)[m_first_z + m_lag_z[k]];
            s.excitation += s.reflex_excitations[k];
        }
    }

    void calcForce(const State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
        m_path.applyTension(state, realizeSolution(state).outputs.tendon_force_N, body_forces);
    }

    void realizeDynamics(const State& state) const override {
        if (!m_muscle.hasActivationState() && !m_muscle.hasFiberLengthState()) {
            return; // (a muscle without activation dynamics has no reflexes)
        }
        const MuscleSolution& s = realizeSolution(state);
        SimTK::Vector& zdot = state.updZDot(m_subsystem);
        for (std::size_t k = 0; k < m_reflexes.size(); ++k) {
            if (m_lag_z[k] >= 0) {
                zdot[m_first_z + m_lag_z[k]] =
                    (s.reflex_targets[k] - s.reflex_excitations[k]) / m_reflexes[k].lag_s;
            }
        }
        if (m_muscle.hasActivationState()) {
            zdot[activationZ()] = s.activation_derivative_per_s;
        }
        if (m_muscle.hasFiberLengthState()) {
            zdot[fiberLengthZ()] = s.outputs.fiber_length_derivative_mps;
        }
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
    int activationZ() const { return m_first_z; }
    int fiberLengthZ() const { return m_first_z + (m_muscle.hasActivationState() ? 1 : 0); }

    SimTK::SubsystemIndex m_subsystem;
    MillardMuscle m_muscle;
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

MuscleForce::MuscleForce(SimTK::GeneralForceSubsystem& forces, const MillardMuscle& muscle,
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
const MillardMuscle& MuscleForce::getMuscle() const {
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
    const SimTK::Vector arms =
        getMuscleImpl().path().calcMomentArms(state, body.getMatterSubsystem());
    return arms[body.getFirstUIndex(state) + mobility];
}

EquilibriumResult MuscleForce::equilibrate(State& state) const {
    const MuscleForceImpl& muscle_impl = getMuscleImpl();
    const double activation = muscle_impl.activationState(state);
    const double path_length_m = muscle_impl.path().calcLength(state);
    const EquilibriumResult result =
        muscle_impl.muscle().calcInitialEquilibrium(activation, path_length_m);
    if (result.status != EquilibriumResult::Status::RigidTendon) {
        muscle_impl.setFiberLengthState(state, result.fiber_length_m);
    }
    return result;
}

} // namespace musclesim
