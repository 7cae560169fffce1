#pragma once
// The integrators behind the sampling loop, behind one interface: Simbody's (through its
// Integrator) and musclesim's own. Internal to the simulation library.

#include "musclesim/integrators/ExplicitDerivative.h"
#include "musclesim/simulation/Simulation.h"

#include <Simbody.h>

#include <functional>
#include <memory>

namespace musclesim::detail {

/// One integration, possibly in segments: an input that jumps (a piecewise-constant excitation)
/// ends a segment, and the next starts afresh just after the jump so that no step's stages
/// straddle it (an explicit method's first stage would otherwise use the value before the jump
/// for a step that lies after it).
class Stepper {
public:
    virtual ~Stepper() = default;
    /// Starts from `state`; no step passes t_stop_s (the run's end, or the next jump).
    void start(const SimTK::State& state, double t_stop_s) { initialize(state, t_stop_s); }
    /// Starts a new segment from `state` (the current one, at a jump), keeping the counts so far.
    void restart(const SimTK::State& state, double t_stop_s);
    /// Steps until `t_report_s` is reached, calling `after_step` with every accepted state.
    virtual void advanceTo(double t_report_s,
                           const std::function<void(const SimTK::State&)>& after_step) = 0;
    virtual const SimTK::State& getState() const = 0;
    /// Steps, attempts and evaluations over all segments.
    IntegratorStatistics getStatistics() const;

protected:
    virtual void initialize(const SimTK::State& state, double t_stop_s) = 0;
    /// The counts of the current segment.
    virtual IntegratorStatistics getSegmentStatistics() const = 0;

private:
    IntegratorStatistics m_earlier_segments;
};

/// What the stepper must know of the system besides its options.
struct SystemTraits {
    /// The state carries auto-update discrete variables (delayed sensors) that a report
    /// interpolated inside a step must read as the integrator has them.
    bool state_has_history = false;
    /// Every prescribed motion is Motion::Steady (locked coordinates), so musclesim's own
    /// integrators need not re-prescribe q and u at each evaluation.
    bool motion_is_steady = true;
    /// The stage every reported state is read at (getSampleStage): a state interpolated
    /// inside a step is realized only that far.
    SimTK::Stage report_stage = SimTK::Stage::Acceleration;
    /// Non-null: musclesim's integrators evaluate ẏ with it (not owned).
    ExplicitDerivative* derivative = nullptr;
};

std::unique_ptr<Stepper> makeStepper(const SimTK::System& system, const SimulationOptions& options,
                                     const SystemTraits& traits);

} // namespace musclesim::detail
