#pragma once
/** @file
Stretch-reflex laws: the excitation a reflex adds to its muscle's control, from what its sensors
read (docs/REFLEXES.md). A law is plain arithmetic on sensed values; the Simbody side
(simbody/MuscleForce) reads the sensors from the state, delays them if asked, and adds each
law's output to the prescribed control, as OpenSim sums its controllers (no clamp).

Sign conventions, for every law: lengths in metres, speeds positive when the muscle (or the
muscle-tendon unit) lengthens, forces in newtons, the joint angle in radians as its coordinate
measures it.
*/

#include <memory>
#include <string>

namespace musclesim {

/// What a reflex senses of its muscle at one instant (or, delayed, at t − d).
struct ReflexInputs {
    double mtu_length_m = 0.0;              ///< musculotendon path length L
    double mtu_lengthening_speed_mps = 0.0; ///< dL/dt, positive lengthening
    double fiber_length_m = 0.0;            ///< l
    double fiber_velocity_mps = 0.0;        ///< dl/dt, positive lengthening
    double tendon_force_N = 0.0;            ///< T
    double tendon_force_rate_Nps = 0.0;     ///< dT/dt (0 for a rigid tendon: not sensed)
    double joint_angle_rad = 0.0;           ///< the law's coordinate (0 if it reads none)
    double joint_speed_radps = 0.0;
};

/// One field of ReflexInputs: what a sensor reads, and what a law says it reads (so a delayed
/// reflex gets delay lines for those only).
enum class ReflexInput {
    MtuLength,
    MtuLengtheningSpeed,
    FiberLength,
    FiberVelocity,
    TendonForce,
    TendonForceRate,
    JointAngle,
    JointSpeed,
};
constexpr int kNumReflexInputs = 8;

/// Sets the field of `inputs` that `input` names.
void setReflexInput(ReflexInputs& inputs, ReflexInput input, double value);

/// The muscle's own scales the laws normalize by.
struct MuscleScales {
    double optimal_fiber_length_m;   ///< l_o
    double max_contraction_velocity; ///< v_max [optimal fiber lengths per second]
    double max_isometric_force_N;    ///< F_o
};

class ReflexLaw {
public:
    virtual ~ReflexLaw() = default;
    /// The excitation this reflex adds [normalized; may be negative where the law allows].
    /// Called in every derivative evaluation: no allocation.
    virtual double calcExcitation(const ReflexInputs& inputs, const MuscleScales& scales) const = 0;
    virtual std::unique_ptr<ReflexLaw> clone() const = 0;
    /// One line for logs and listings, e.g. "ToyReflexController gain 2".
    virtual std::string describe() const = 0;
    /// The coordinate whose angle and speed the law reads, "" if none.
    virtual const std::string& getCoordinate() const;
    /// Whether the law's output depends on `input` (dT/dt, for one, a rigid tendon lacks).
    virtual bool readsInput(ReflexInput input) const = 0;
};

/// OpenSim 4.5.2's example ToyReflexController (opensim-core
/// OpenSim/ExampleComponents/ToyReflexController.cpp): gain × the
/// musculotendon lengthening speed, shortening ignored, normalized by l_o·v_max:
/// u = gain · max(0, dL/dt) / (l_o v_max). No threshold, no delay.
class ToyReflexLaw : public ReflexLaw {
public:
    struct Parameters {
        /// [normalized excitation per l_o·v_max of lengthening speed], finite, >= 0 (OpenSim's
        /// default 1).
        double gain = 1.0;
    };
    ToyReflexLaw(); ///< with the default gain
    explicit ToyReflexLaw(const Parameters& parameters);
    double calcExcitation(const ReflexInputs& inputs, const MuscleScales& scales) const override;
    std::unique_ptr<ReflexLaw> clone() const override;
    std::string describe() const override;
    bool readsInput(ReflexInput input) const override;
    double getGain() const { return m_gain; }

private:
    double m_gain;
};

/// The tonic stretch reflex threshold (TSRT, λ model) of Feldman and Levin (Levin and
/// Feldman 1994, Brain Res 657:23): activation grows with how far the stretch exceeds the dynamic
/// threshold λ − μ·ẋ, u = g · max(0, x − λ + μ·ẋ), with x the joint angle measured in the direction
/// that stretches the muscle. Here λ is the coordinate's own angle at which a slow stretch starts
/// the reflex and s = `stretch_sign` says which way stretches (+1: increasing q, −1: decreasing q,
/// as for an elbow flexor whose q is flexion): u = g · max(0, s·(q − λ) + μ·s·q̇). The inputs are
/// delayed by the caller.
class StretchThresholdLaw : public ReflexLaw {
public:
    struct Parameters {
        std::string coordinate;     ///< the joint coordinate x is measured on
        double stretch_sign = -1.0; ///< +1 or −1: the direction of q that stretches the muscle
        double gain = 1.0;          ///< g [normalized excitation per rad], >= 0
        double threshold_rad = 0.0; ///< λ, the coordinate's angle where the reflex starts
        double velocity_sensitivity_s = 0.0; ///< μ [s], >= 0
    };
    explicit StretchThresholdLaw(const Parameters& parameters);
    double calcExcitation(const ReflexInputs& inputs, const MuscleScales& scales) const override;
    std::unique_ptr<ReflexLaw> clone() const override;
    std::string describe() const override;
    const std::string& getCoordinate() const override { return m_p.coordinate; }
    bool readsInput(ReflexInput input) const override;
    const Parameters& getParameters() const { return m_p; }

private:
    Parameters m_p;
};

/// SCONE's MuscleReflex (tgeijten/scone-core MuscleReflex.cpp), its length,
/// velocity and force terms: u = C0 + KL·P(L − L0) + KV·P(V − V0) + KF·P(F − F0), with L the fiber
/// length / l_o, V the fiber velocity / l_o [1/s, lengthening positive; not divided by v_max], F
/// the tendon force / F_o; P(z) = z where the term may be negative, max(0, z) where not. SCONE's
/// defaults: L0 = 1 and F0 = 0 may be negative, V0 = 0 may not.
class MuscleReflexLaw : public ReflexLaw {
public:
    struct Parameters {
        double C0 = 0.0;
        double KL = 0.0, L0 = 1.0;
        bool allow_neg_L = true;
        double KV = 0.0, V0 = 0.0;
        bool allow_neg_V = false;
        double KF = 0.0, F0 = 0.0;
        bool allow_neg_F = true;
    };
    explicit MuscleReflexLaw(const Parameters& parameters);
    double calcExcitation(const ReflexInputs& inputs, const MuscleScales& scales) const override;
    std::unique_ptr<ReflexLaw> clone() const override;
    std::string describe() const override;
    bool readsInput(ReflexInput input) const override; ///< a term's input if its gain is not 0
    const Parameters& getParameters() const { return m_p; }

private:
    Parameters m_p;
};

/// Force and force-rate feedback, Falisse et al. 2018 (PLoS ONE
/// 13:e0208811): u = g_F·F̃·H(F̃ − θ_F) + g_dF·(dF̃/dt)·H(dF̃/dt − θ_dF), F̃ the tendon force / F_o,
/// H(z) = ½ tanh(b z) + ½ their smooth switch. They pass it through a first-order lag of 30 ms
/// (ReflexSpec::lag_s), which is how their code realizes its "delay".
class ForceFeedbackLaw : public ReflexLaw {
public:
    struct Parameters {
        double force_gain = 0.0;           ///< g_F, >= 0 (fitted 0-1)
        double force_threshold = 0.0;      ///< θ_F [normalized force]
        double rate_gain = 0.0;            ///< g_dF [per normalized force per s], >= 0 (0-15)
        double rate_threshold_per_s = 0.0; ///< θ_dF [normalized force / s] (Falisse: 0)
        double switch_sharpness = 100.0;   ///< b [1/normalized unit], > 0 (our default)
    };
    explicit ForceFeedbackLaw(const Parameters& parameters);
    double calcExcitation(const ReflexInputs& inputs, const MuscleScales& scales) const override;
    std::unique_ptr<ReflexLaw> clone() const override;
    std::string describe() const override;
    bool readsInput(ReflexInput input) const override; ///< a term's input if its gain is not 0
    const Parameters& getParameters() const { return m_p; }

private:
    Parameters m_p;
};

/// Spindle excitation with Golgi-tendon-organ inhibition: a Hidler-Schmit-like law, OUR
/// RECONSTRUCTION. Hidler & Schmit 2004 (IEEE Trans Neural Syst Rehabil Eng
/// 12:166) explained the force plateau of spastic elbow flexors by an inhibitory force-feedback
/// pathway beside the spindle's stretch reflex; their equations are not available, so this is a
/// form with the properties they describe, not theirs:
///     u = clamp[0,1]( g_v·max(0, v̂)^p + g_l·max(0, l̂ − l₀) − g_F·max(0, F̂ − F₀) )
/// v̂ the fiber's lengthening speed / (l_o·v_max), l̂ the fiber length / l_o, F̂ the tendon force
/// / F_o. The spindle's drive grows as a fractional power p of the stretch speed (their
/// observation); the inhibition grows with force, so the force settles where drive and
/// inhibition balance, at a plateau that rises with speed where without it (g_F = 0) the force
/// keeps rising.
class SpindleTendonOrganLaw : public ReflexLaw {
public:
    struct Parameters {
        double velocity_gain = 0.0;     ///< g_v [normalized excitation], >= 0
        double velocity_exponent = 0.5; ///< p, in (0, 1] (our default)
        double length_gain = 0.0;       ///< g_l [per optimal fiber length], >= 0
        double length_threshold = 1.0;  ///< l₀ [optimal fiber lengths]
        double force_gain = 0.0;        ///< g_F [per max isometric force], >= 0
        double force_threshold = 0.0;   ///< F₀ [max isometric forces], >= 0
    };
    explicit SpindleTendonOrganLaw(const Parameters& parameters);
    double calcExcitation(const ReflexInputs& inputs, const MuscleScales& scales) const override;
    std::unique_ptr<ReflexLaw> clone() const override;
    std::string describe() const override;
    bool readsInput(ReflexInput input) const override; ///< a term's input if its gain is not 0
    const Parameters& getParameters() const { return m_p; }

private:
    Parameters m_p;
};

} // namespace musclesim
