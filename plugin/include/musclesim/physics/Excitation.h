#pragma once
/** @file
Excitation sources: the muscle's neural command u(t) [normalized, 0 = none, 1 = full] as a
function of time. musclesim evaluates the source at the state's time and uses the value raw, as
OpenSim's PrescribedController does (docs/PHYSICS.md §2, §9): no clamping.

Implement ExcitationSource to drive a muscle with anything else (a feedback controller reads the
state through MuscleForce instead).
*/

#include <memory>
#include <string>
#include <vector>

namespace musclesim {

class ExcitationSource {
public:
    virtual ~ExcitationSource() = default;
    /// u(t) [normalized] at time t [s].
    virtual double calcValue(double time_s) const = 0;
    /// A copy, so a model can be built many times from one description.
    virtual std::unique_ptr<ExcitationSource> clone() const = 0;
    /// One line for logs and reports, e.g. "step 0.3 -> 1 over [0.5, 3] s".
    virtual std::string describe() const = 0;
    /// du/dt [1/s] at time t [s]; NaN when the source does not provide it (the default).
    virtual double calcDerivative(double time_s) const;
    /// d²u/dt² at t; NaN when the source does not provide it (the default). What a function
    /// needs to drive a joint's spatial transform (its mobilizer's velocity-map derivative).
    virtual double calcSecondDerivative(double time_s) const;
    /// Times [s] at which u jumps (e.g. a piecewise-constant function's knots), ascending. A
    /// simulation ends an integrator step at each so no step straddles a jump. Empty by default.
    virtual std::vector<double> getDiscontinuityTimes() const { return {}; }
    /// What is valid but probably not meant (e.g. a reversed step), one message each, for the
    /// caller to report (the physics core logs nothing; MuscleForce logs these when the source
    /// joins a system). Empty by default.
    virtual std::vector<std::string> getWarnings() const { return {}; }
};

/// Another source under a description of where it came from (e.g. "..., column 'biceps' of
/// controls.sto"), for logs and reports; it evaluates exactly as the source.
class DescribedExcitation final : public ExcitationSource {
public:
    DescribedExcitation(std::shared_ptr<const ExcitationSource> source, std::string description)
        : m_source(std::move(source)), m_description(std::move(description)) {}
    double calcValue(double time_s) const override { return m_source->calcValue(time_s); }
    double calcDerivative(double time_s) const override { return m_source->calcDerivative(time_s); }
    double calcSecondDerivative(double time_s) const override {
        return m_source->calcSecondDerivative(time_s);
    }
    std::vector<double> getDiscontinuityTimes() const override {
        return m_source->getDiscontinuityTimes();
    }
    std::unique_ptr<ExcitationSource> clone() const override {
        return std::make_unique<DescribedExcitation>(*this);
    }
    std::string describe() const override { return m_description; }
    std::vector<std::string> getWarnings() const override { return m_source->getWarnings(); }

private:
    std::shared_ptr<const ExcitationSource> m_source; // immutable, so copies may share it
    std::string m_description;
};

/// A constant excitation (OpenSim's Constant).
class ConstantExcitation final : public ExcitationSource {
public:
    /// Throws InvalidParameterError if `value` is not finite (a NaN excitation would run to the
    /// end and poison every output).
    explicit ConstantExcitation(double value);
    double calcValue(double) const override { return m_value; }
    double calcDerivative(double) const override { return 0.0; }
    double calcSecondDerivative(double) const override { return 0.0; }
    std::unique_ptr<ExcitationSource> clone() const override {
        return std::make_unique<ConstantExcitation>(*this);
    }
    std::string describe() const override;
    double getValue() const { return m_value; }

private:
    double m_value;
};

/// OpenSim's StepFunction (Simbody's Function::Step): start_value before transition_start_time,
/// end_value after transition_end_time, and between them the quintic smooth step
/// S(ξ) = 10ξ³ − 15ξ⁴ + 6ξ⁵ of ξ = (t − t0)/(t1 − t0), whose first and second derivatives vanish at
/// both ends (docs/PHYSICS.md §9). Defaults are OpenSim's.
class StepExcitation final : public ExcitationSource {
public:
    struct Parameters {
        double transition_start_time_s = 0.99; ///< t0 [s]
        double transition_end_time_s = 1.01;   ///< t1 [s], != t0 (t1 < t0 steps backward in time)
        double start_value = 0.0;              ///< u before t0 [normalized]
        double end_value = 1.0;                ///< u after t1 [normalized]
    };
    StepExcitation() : StepExcitation(Parameters{}) {}
    /// Throws InvalidParameterError if t0 == t1 or a value is not finite. t1 < t0 is a reversed
    /// step, valid in OpenSim but often a slip in a hand-edited file: getWarnings() says so.
    explicit StepExcitation(const Parameters& parameters);

    double calcValue(double time_s) const override;
    double calcDerivative(double time_s) const override;
    std::unique_ptr<ExcitationSource> clone() const override {
        return std::make_unique<StepExcitation>(*this);
    }
    std::string describe() const override;
    std::vector<std::string> getWarnings() const override;
    const Parameters& getParameters() const { return m_parameters; }

private:
    Parameters m_parameters;
    double m_inverse_duration_per_s; // 1 / (t1 − t0), multiplied rather than divided, as Simbody
};

} // namespace musclesim
