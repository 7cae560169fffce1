#include "musclesim/sweep/SweepIdentity.h"

#include "musclesim/simulation/AccuracyCalibration.h"

#include "musclesim/base/NumberText.h"

#include <cstdint>
#include <cstdio>

namespace musclesim::sweep {

namespace {

/// 64-bit FNV-1a over everything fed to it, each field followed by a separator byte that no
/// field contains, so ("ab", "c") and ("a", "bc") differ.
class Fnv1a {
public:
    void add(const std::string& field) {
        for (const char c : field) {
            mix(static_cast<unsigned char>(c));
        }
        mix(0x1f); // ASCII unit separator
    }
    void add(double value) { add(formatNumber(value, 17)); }
    std::string hex() const {
        char text[17];
        std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(m_hash));
        return text;
    }

private:
    void mix(unsigned char byte) {
        m_hash ^= byte;
        m_hash *= 0x100000001b3ULL; // the FNV 64-bit prime
    }
    std::uint64_t m_hash = 0xcbf29ce484222325ULL; // the FNV 64-bit offset basis
};

} // namespace

std::string computeSweepHash(const std::string& model_text, const SweepDefinition& sweep,
                             const SweepOptions& options) {
    Fnv1a hash;
    hash.add("musclesim sweep 2");
    hash.add(model_text);
    const SimulationOptions& s = options.simulation;
    hash.add(s.t_end_s);
    hash.add(s.output_interval_s);
    hash.add(s.accuracy);
    hash.add(toString(s.integrator));
    // What the integrator actually runs with: a sweep recorded before the accuracy setting was
    // calibrated (or under another calibration) is another sweep, not one to resume.
    SimulationOptions resolved = s;
    resolved.integrator = resolveIntegrator(s.integrator, s.accuracy);
    hash.add(toString(resolved.integrator));
    hash.add(calcRunTolerance(resolved));
    hash.add(s.equilibrate ? "equilibrate" : "no-equilibrate");
    hash.add(s.interpolate_outputs ? "interpolate" : "step-to-samples");
    hash.add(s.max_step_s);
    hash.add(options.excitation.value_or(""));
    hash.add(options.activation_formulation ? toString(*options.activation_formulation) : "");
    hash.add(toString(options.save));
    for (const std::string& column : options.columns) {
        hash.add(column);
    }
    hash.add("rows " + std::to_string(sweep.getRows().size()));
    for (const SweepRun& row : sweep.getRows()) {
        for (const auto& [name, value] : row.settings) {
            hash.add(name);
            hash.add(value);
        }
        hash.add(row.excitation ? "excitation " + *row.excitation : "");
        hash.add(row.t_end_s ? formatNumber(*row.t_end_s, 17) : "");
    }
    for (const SweepGrid& grid : sweep.getGrids()) {
        hash.add("grid " + grid.name + " " + std::to_string(grid.values.size()));
        for (const std::string& value : grid.values) {
            hash.add(value);
        }
    }
    return hash.hex();
}

} // namespace musclesim::sweep
