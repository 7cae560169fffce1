#pragma once
// An excitation source that throws from a given time on, as a failing muscle solve would: for
// tests of what a simulation does when an evaluation cannot be completed.

#include "musclesim/physics/Excitation.h"

#include <memory>
#include <stdexcept>
#include <string>

namespace musclesim::test {

class FailingExcitation final : public ExcitationSource {
public:
    explicit FailingExcitation(double fail_from_s) : m_fail_from_s(fail_from_s) {}
    double calcValue(double time_s) const override {
        if (time_s >= m_fail_from_s) {
            throw std::runtime_error("excitation source failed");
        }
        return 0.5;
    }
    std::unique_ptr<ExcitationSource> clone() const override {
        return std::make_unique<FailingExcitation>(*this);
    }
    std::string describe() const override { return "failing"; }

private:
    double m_fail_from_s;
};

} // namespace musclesim::test
