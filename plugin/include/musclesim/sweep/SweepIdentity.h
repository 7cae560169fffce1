#pragma once
/** @file
The identity of a sweep: a hash of everything that decides its results (the model file's bytes,
the sweep's definition (its listed runs and grids, so every run), the simulation settings, the
default excitation and activation formulation, what is saved). Shards of one sweep carry the same
hash, so merging can refuse outputs of different sweeps; the thread count, shard, output folder and
--resume do not enter it (they change no result).

The hash is 64-bit FNV-1a written as 16 hexadecimal digits: it guards against mixing outputs by
accident, not against forgery, for which 64 bits and a simple function suffice.
*/

#include "musclesim/sweep/SweepPlan.h"
#include "musclesim/sweep/SweepRunner.h"

#include <string>
#include <vector>

namespace musclesim::sweep {

/// `model_text` is the model file's content.
std::string computeSweepHash(const std::string& model_text, const SweepDefinition& sweep,
                             const SweepOptions& options);

} // namespace musclesim::sweep
