#include "Stepper.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/integrators/BogackiShampineIntegrator.h"
#include "musclesim/integrators/BogackiShampineRosenbrockIntegrator.h"
#include "musclesim/simulation/AccuracyCalibration.h"

#include <cmath>
#include <stdexcept>

namespace musclesim::detail {

using namespace SimTK;

void Stepper::restart(const State& state, double t_stop_s) {
    const IntegratorStatistics segment = getSegmentStatistics();
    m_earlier_segments.steps_taken += segment.steps_taken;
    m_earlier_segments.steps_attempted += segment.steps_attempted;
    m_earlier_segments.derivative_evaluations += segment.derivative_evaluations;
    initialize(state, t_stop_s);
}

IntegratorStatistics Stepper::getStatistics() const {
    IntegratorStatistics s = getSegmentStatistics();
    s.steps_taken += m_earlier_segments.steps_taken;
    s.steps_attempted += m_earlier_segments.steps_attempted;
    s.derivative_evaluations += m_earlier_segments.derivative_evaluations;
    return s;
}

namespace {

class SimbodyStepper final : public Stepper {
public:
    SimbodyStepper(IntegratorKind kind, const System& system, const SimulationOptions& options)
        : m_integrator(make(kind, system)) {
        m_integrator->setAccuracy(calcRunTolerance(options));
        // Simbody 3.7's CPodes without interpolation stops one sample short of the final time
        // and reports it reached (EndOfSimulation at t_end - interval): it always interpolates.
        m_integrator->setAllowInterpolation(options.interpolate_outputs ||
                                            kind == IntegratorKind::CPodes);
        m_integrator->setReturnEveryInternalStep(true);
        if (kind == IntegratorKind::CPodes) {
            // Where every evaluation fails (a model that cannot go on), CPodes retries its step
            // without end once the step has shrunk to nothing, where Simbody's Runge-Kutta
            // integrators stop. A minimum step far below any an accurate run takes stops it.
            m_integrator->setMinimumStepSize(1e-14);
        }
        if (std::isfinite(options.max_step_s)) {
            m_integrator->setMaximumStepSize(options.max_step_s);
        }
        if (options.min_step_s > 0.0) {
            m_integrator->setMinimumStepSize(options.min_step_s);
        }
    }
    void advanceTo(double t_report_s,
                   const std::function<void(const State&)>& after_step) override {
        for (;;) {
            const Integrator::SuccessfulStepStatus status = m_integrator->stepTo(t_report_s);
            // The first return after initialize() takes no step: it hands back the start.
            if (status != Integrator::StartOfContinuousInterval) {
                after_step(m_integrator->getState());
            }
            if (status == Integrator::ReachedReportTime || status == Integrator::EndOfSimulation ||
                m_integrator->getTime() >= t_report_s) {
                break;
            }
        }
        if (m_integrator->isSimulationOver() &&
            m_integrator->getTerminationReason() != Integrator::ReachedFinalTime) {
            throw std::runtime_error(
                Integrator::getTerminationReasonString(m_integrator->getTerminationReason()));
        }
        if (m_integrator->getTime() < t_report_s) {
            throw std::runtime_error("the integrator ended before the report time " +
                                     formatNumber(t_report_s) + " s");
        }
    }
    const State& getState() const override { return m_integrator->getState(); }

protected:
    void initialize(const State& state, double t_stop_s) override {
        m_integrator->setFinalTime(t_stop_s);
        // Simbody keeps some counts across initialize(); each segment reports its own.
        m_integrator->resetAllStatistics();
        m_initialized = false;
        m_integrator->initialize(state);
        m_initialized = true;
    }
    IntegratorStatistics getSegmentStatistics() const override {
        IntegratorStatistics s;
        if (!m_initialized) {
            return s; // its first evaluation failed: no counts to ask for (CPodes asserts)
        }
        s.steps_taken = m_integrator->getNumStepsTaken();
        s.steps_attempted = m_integrator->getNumStepsAttempted();
        s.derivative_evaluations = m_integrator->getNumRealizations();
        return s;
    }

private:
    static std::unique_ptr<Integrator> make(IntegratorKind kind, const System& system) {
        switch (kind) {
        case IntegratorKind::RungeKuttaMerson:
            return std::make_unique<RungeKuttaMersonIntegrator>(system);
        case IntegratorKind::RungeKuttaFeldberg:
            return std::make_unique<RungeKuttaFeldbergIntegrator>(system);
        case IntegratorKind::RungeKutta3:
            return std::make_unique<RungeKutta3Integrator>(system);
        case IntegratorKind::CPodes:
            return std::make_unique<CPodesIntegrator>(system);
        case IntegratorKind::BogackiShampine:
        case IntegratorKind::BogackiShampineRosenbrock:
        case IntegratorKind::Automatic: // resolved before a stepper is made
            break;
        }
        throw std::invalid_argument("not one of Simbody's integrators");
    }
    std::unique_ptr<Integrator> m_integrator;
    bool m_initialized = false; ///< the last initialize() returned (did not throw)
};

/// The step and evaluation counts of one of musclesim's own integrators.
template <class OwnIntegrator> IntegratorStatistics countsOf(const OwnIntegrator& integrator) {
    IntegratorStatistics s;
    s.steps_taken = integrator.getNumStepsTaken();
    s.steps_attempted = integrator.getNumStepsAttempted();
    s.derivative_evaluations = integrator.getNumRealizations();
    return s;
}

/// What musclesim's own integrators share of the run's settings: the tolerance, whether
/// prescribed motion needs re-prescribing, the plain-code derivative and the largest step.
template <class OwnIntegrator>
void configureOwnIntegrator(OwnIntegrator& integrator, const SimulationOptions& options,
                            const SystemTraits& traits) {
    integrator.setAccuracy(calcRunTolerance(options));
    integrator.setPrescribedMotionIsSteady(traits.motion_is_steady);
    integrator.setExplicitDerivative(traits.derivative);
    if (std::isfinite(options.max_step_s)) {
        integrator.setMaximumStepSize(options.max_step_s);
    }
}

class BogackiShampineStepper final : public Stepper {
public:
    BogackiShampineStepper(const System& system, const SimulationOptions& options,
                           const SystemTraits& traits)
        : m_integrator(system) {
        configureOwnIntegrator(m_integrator, options, traits);
    }
    void advanceTo(double t_report_s,
                   const std::function<void(const State&)>& after_step) override {
        while (m_integrator.getTime() < t_report_s) {
            m_integrator.step(t_report_s);
            after_step(m_integrator.getState());
        }
    }
    const State& getState() const override { return m_integrator.getState(); }

protected:
    // Its steps never pass the report time, so a stop time adds nothing.
    void initialize(const State& state, double) override { m_integrator.initialize(state); }
    IntegratorStatistics getSegmentStatistics() const override { return countsOf(m_integrator); }

private:
    BogackiShampineIntegrator m_integrator;
};

class BogackiShampineRosenbrockStepper final : public Stepper {
public:
    BogackiShampineRosenbrockStepper(const System& system, const SimulationOptions& options,
                                     const SystemTraits& traits)
        : m_integrator(system) {
        configureOwnIntegrator(m_integrator, options, traits);
        m_integrator.setStateHasHistory(traits.state_has_history);
        m_integrator.setReportStage(traits.report_stage);
    }
    void advanceTo(double t_report_s,
                   const std::function<void(const State&)>& after_step) override {
        m_integrator.advanceTo(t_report_s, after_step);
    }
    const State& getState() const override { return m_integrator.getState(); }

protected:
    void initialize(const State& state, double t_stop_s) override {
        m_integrator.setFinalTime(t_stop_s); // W steps run freely, but not past a jump
        m_integrator.initialize(state);
    }
    IntegratorStatistics getSegmentStatistics() const override { return countsOf(m_integrator); }

private:
    BogackiShampineRosenbrockIntegrator m_integrator;
};

} // namespace

std::unique_ptr<Stepper> makeStepper(const System& system, const SimulationOptions& options,
                                     const SystemTraits& traits) {
    if (options.integrator == IntegratorKind::BogackiShampine) {
        return std::make_unique<BogackiShampineStepper>(system, options, traits);
    }
    if (options.integrator == IntegratorKind::BogackiShampineRosenbrock) {
        return std::make_unique<BogackiShampineRosenbrockStepper>(system, options, traits);
    }
    return std::make_unique<SimbodyStepper>(options.integrator, system, options);
}

} // namespace musclesim::detail
