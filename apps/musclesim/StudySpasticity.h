#pragma once
// The spasticity section of `musclesim study`: the study's simulation 1 with a healthy and with a
// spastic biceps, side by side (tables, a figure, a Markdown section), and the virtual stretch test
// of the spastic biceps on the study's arm (StretchReport.h).
//
// The two biceps differ only in their tonic stretch reflex threshold (TSRT, Levin and Feldman's λ
// model; Calota, Feldman and Levin 2008), each a TSRT law with μ = 0.25 s (stroke subjects' mean),
// gain 1 per rad, a 30 ms transmission delay, the summed excitation clamped to [0, 1]:
// - spastic: λ = 85° of elbow flexion, at the severe end of the stroke range 33-88° (simulation
//   1's arm never extends below 79°, so a milder threshold would never act in it): stretching
//   the elbow past it, or quickly towards it, excites the biceps;
// - healthy: λ = −20°, outside the joint's range, as healthy subjects' TSRT lies beyond the
//   biomechanical range; only a very fast extension near the straight arm would reach it.

#include "StudyCommand.h"

#include "musclesim/model/ModelSpec.h"

#include <filesystem>
#include <string>
#include <vector>

namespace musclesim::app {

struct SpasticityReport {
    std::string markdown;             ///< the section for study_summary.md
    std::vector<std::string> written; ///< the files, by name
    bool completed = true;            ///< every run reached its end
};

SpasticityReport runStudySpasticity(const ModelSpec& arm, const StudyOptions& options,
                                    const std::filesystem::path& directory);

} // namespace musclesim::app
