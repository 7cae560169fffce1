#pragma once
/** @file
The command line's reflexes (`--reflex [MUSCLE=]LAW:KEY=VALUE,...`), each a law of
physics/reflexes/ReflexLaw.h added to the muscle's excitation (without MUSCLE, to every muscle's):

| LAW | keys (default) |
|---|---|
| `toy` | `gain` (1): OpenSim's ToyReflexController |
| `tsrt` | `threshold_deg` (required): the joint angle λ where a slow stretch starts it; `stretch`
(required): `increasing` or `decreasing`, the way of the coordinate that stretches the muscle (an
elbow flexor: `decreasing`); `mu_s` (0): μ [s]; `gain_per_rad` (1); `coordinate` (the model's one
unlocked coordinate) | | `falisse` | Falisse 2018's force feedback: `force_gain` (0),
`force_threshold` (0) [F_o], `rate_gain` (0), `rate_threshold_per_s` (0) [F_o/s], `sharpness` (100)
| | `muscle` | SCONE's MuscleReflex: `C0` (0), `KL` (0), `L0` (1), `KV` (0), `V0` (0), `KF` (0),
`F0` (0), `allow_neg_L` (true), `allow_neg_V` (false), `allow_neg_F` (true) | | `spindle` | our
Hidler-Schmit-like spindle with tendon-organ inhibition: `velocity_gain` (0), `exponent` (0.5),
`length_gain` (0), `length_threshold` (1), `force_gain` (0), `force_threshold` (0) |
(docs/REFLEXES.md has the equations.)

Every law takes `delay_ms` (0): a pure transmission delay of what it senses (typically 20-40 ms),
`lag_ms` (0): a first-order lag on its output (Falisse 2018: 30 ms),
and `name` (default: the law's name, numbered if it repeats on a muscle).
*/

#include "musclesim/model/ModelSpec.h"

#include <string>

namespace musclesim::io {

/// Adds the reflex `text` describes to its muscle(s) in `spec`. Throws std::invalid_argument
/// starting "<where> <text>: " for an unknown law, key, muscle or a bad value.
void applyReflexText(ModelSpec& spec, const std::string& text, const std::string& where);

/// The law `law` ("toy", "tsrt", "muscle", "falisse", "spindle") with its keys `keys`
/// ("KEY=VALUE,...", the law's own keys only: no delay, lag or name), as the .osim's
/// MusclesimReflex gives them. Throws std::invalid_argument starting "<context>: ".
std::shared_ptr<const ReflexLaw> makeReflexLaw(const std::string& law, const std::string& keys,
                                               const ModelSpec& spec, const std::string& context);

/// The forms and keys, one paragraph, for the app's --help.
const char* reflexTextHelp();

} // namespace musclesim::io
