#pragma once
/** @file
The numeric constants OpenSim and Simbody use for tolerances and guards (docs/PHYSICS.md §11). Using
the same values keeps musclesim's branch decisions identical to OpenSim's.
*/

#include <limits>

namespace musclesim {

/// ε = 2^-52, the spacing of doubles at 1.
inline constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
/// √ε = 2^-26 ≈ 1.49e-8 (Simbody's SqrtEps).
inline constexpr double kSqrtEpsilon = 1.4901161193847656e-8;
/// ε^0.875 ≈ 2.01e-14 (Simbody's SignificantReal): the smallest value treated as non-zero.
inline constexpr double kSignificantReal = 2.0097183471152322e-14;

} // namespace musclesim
