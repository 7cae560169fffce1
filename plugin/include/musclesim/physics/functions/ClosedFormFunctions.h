#pragma once
/** @file
OpenSim's closed-form functions of time as excitation sources, with OpenSim's property names,
defaults and operation order (docs/EXCITATIONS.md). Constant and StepFunction are in
Excitation.h.
*/

#include "musclesim/physics/Excitation.h"

#include <memory>
#include <vector>

namespace musclesim {

/// OpenSim's LinearFunction: u = slope t + intercept, coefficients "slope intercept"
/// (default "1 0").
class LinearFunction final : public ExcitationSource {
public:
    LinearFunction() : LinearFunction({1.0, 0.0}) {}
    /// Exactly two finite coefficients (OpenSim's release builds silently ignore more; musclesim
    /// refuses them). Throws InvalidParameterError naming `coefficients`.
    explicit LinearFunction(std::vector<double> coefficients);
    double calcValue(double time_s) const override;
    double calcDerivative(double) const override { return m_coefficients[0]; }
    double calcSecondDerivative(double) const override { return 0.0; }
    std::unique_ptr<ExcitationSource> clone() const override {
        return std::make_unique<LinearFunction>(*this);
    }
    std::string describe() const override;
    const std::vector<double>& getCoefficients() const { return m_coefficients; }

private:
    std::vector<double> m_coefficients;
};

/// OpenSim's PolynomialFunction: coefficients c_0 ... c_N, highest power first (default "1"),
/// evaluated by Horner's rule.
class PolynomialFunction final : public ExcitationSource {
public:
    PolynomialFunction() : PolynomialFunction({1.0}) {}
    /// At least one coefficient, all finite. Throws InvalidParameterError naming `coefficients`.
    explicit PolynomialFunction(std::vector<double> coefficients);
    double calcValue(double time_s) const override;
    double calcDerivative(double time_s) const override;
    double calcSecondDerivative(double time_s) const override;
    std::unique_ptr<ExcitationSource> clone() const override {
        return std::make_unique<PolynomialFunction>(*this);
    }
    std::string describe() const override;
    const std::vector<double>& getCoefficients() const { return m_coefficients; }

private:
    std::vector<double> m_coefficients;
};

/// OpenSim's Sine: u = amplitude sin(omega t + phase) + offset.
class SineFunction final : public ExcitationSource {
public:
    struct Parameters {
        double amplitude = 1.0; ///< [normalized]
        double omega = 1.0;     ///< [rad/s]
        double phase = 0.0;     ///< [rad]
        double offset = 0.0;    ///< [normalized]
    };
    SineFunction() : SineFunction(Parameters{}) {}
    /// Throws InvalidParameterError for a non-finite parameter.
    explicit SineFunction(const Parameters& parameters);
    double calcValue(double time_s) const override;
    double calcDerivative(double time_s) const override;
    double calcSecondDerivative(double time_s) const override;
    std::unique_ptr<ExcitationSource> clone() const override {
        return std::make_unique<SineFunction>(*this);
    }
    std::string describe() const override;
    const Parameters& getParameters() const { return m_parameters; }

private:
    Parameters m_parameters;
};

/// OpenSim's MultiplierFunction: another function times `scale` (default 1).
class MultiplierFunction final : public ExcitationSource {
public:
    /// Throws InvalidParameterError for a missing function or a non-finite scale.
    MultiplierFunction(std::shared_ptr<const ExcitationSource> function, double scale);
    double calcValue(double time_s) const override;
    double calcDerivative(double time_s) const override;
    double calcSecondDerivative(double time_s) const override;
    std::vector<double> getDiscontinuityTimes() const override;
    std::unique_ptr<ExcitationSource> clone() const override {
        return std::make_unique<MultiplierFunction>(*this);
    }
    std::string describe() const override;
    std::vector<std::string> getWarnings() const override { return m_function->getWarnings(); }

private:
    std::shared_ptr<const ExcitationSource> m_function; // immutable, so copies may share it
    double m_scale;
};

} // namespace musclesim
