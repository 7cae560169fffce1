#pragma once
/** @file
PinTreeDynamics: the derivative ẏ = f(t, y) of a BuiltModel as plain code, for the class of system
BuiltModel makes (a tree of pins and welds, gravity, muscles on straight-segment paths,
coordinate limits), without Simbody's realization.

Why: Simbody's realize() is general (any mobilizer, constraints, events, per-stage caches and
their bookkeeping). A derivative evaluation of the study's arm costs ~19,000 instructions through
it, of which the muscle's own equations are ~3,000: the rest is kinematics and bookkeeping that a
pin tree does not need. musclesim's integrators spend nearly all their time in evaluations whose
State nobody reads, so they call this instead (integrators/ExplicitDerivative.h) and leave
Simbody's realization to the states that are reported.

The equations (Featherstone, Rigid Body Dynamics Algorithms, 2008, ch. 5-6), with every spatial
quantity expressed in Ground and taken about Ground's origin, so no frame changes are needed
between bodies:
- each pin's motion subspace is S = (h, o × h), h its axis and o a point on it, in Ground;
  V_body = V_parent + S u; a weld adds nothing;
- the bias forces C(q, u) (velocity products, gravity, the muscles' and limits' forces) by the
  recursive Newton-Euler algorithm with q̈ = 0, the mass matrix M(q) by the composite-rigid-body
  algorithm, and q̈ from M q̈ = τ − C over the free coordinates by a Cholesky factorization
  (a locked pin kept for a reflex or a limit has q̈ = 0, as its Motion::Steady prescribes);
- q̇ = u (Simbody's pin), and each muscle's ż from MuscleForce::solve with its path's length and
  speed from the same body kinematics.

It agrees with Simbody's realization to rounding (tests/model/PinTreeDynamicsTest.cpp). make()
refuses (returns null) what it does not do: a time-varying prescribed angle, a delayed reflex (its
inputs live in the State's history), a conditional or moving path point (its path changes with the
state), or a state variable it does not know.
*/

#include "musclesim/integrators/ExplicitDerivative.h"
#include "musclesim/model/BuiltModel.h"
#include "musclesim/physics/CoordinateLimit.h"

#include <Simbody.h>

#include <memory>
#include <vector>

namespace musclesim {

class PinTreeDynamics final : public ExplicitDerivative {
public:
    /// The model's derivative, or null if it has something this class does not compute (the
    /// file's comment). The result keeps handles to the model's muscles: `model` must outlive
    /// it.
    static std::unique_ptr<PinTreeDynamics> make(const BuiltModel& model);

    bool evaluate(double t_s, const double* y, double* ydot) override;

    /// As evaluate(), but throws what the muscles throw (MuscleSolveError) instead of
    /// returning false.
    void calcDerivative(double t_s, const double* y, double* ydot);

    int getNumFreeCoordinates() const { return m_num_free; }

    /// What a reported sample reads, by plain code: the kinematics and muscles of
    /// calcDerivative at (t, y) (not the accelerations), after which getMuscleSolution and
    /// getMomentArm describe that point. Throws as calcDerivative. Nothing is recomputed when
    /// the last evaluation was at exactly this (t, y), as at a step that ended on a sample
    /// time (its last evaluation is its end): they are functions of (t, y) alone.
    void calcOutputs(double t_s, const double* y);
    /// Muscle `muscle`'s solution (model order) at the last calcOutputs or evaluation.
    const MuscleSolution& getMuscleSolution(int muscle) const;
    /// Its moment arm r = −∂L/∂q [m/rad] about `coordinate`'s pin (one of the model's
    /// unwelded coordinates) at the last calcOutputs: the generalized force of unit tension.
    double getMomentArm(int muscle, const BuiltCoordinate& coordinate) const;

private:
    /// One mobilized body and the joint that moves it. Its mass properties are held in its
    /// mobilizer's M frame (which a pin turns about F's z axis), so its inertia follows from
    /// one turn of F; its path points stay in its body frame B, as Simbody holds them, so
    /// their positions round as Simbody's do.
    struct Link {
        int parent = -1; ///< index in m_links, −1 for Ground
        SimTK::Transform X_PF, X_MB;
        bool pin = false;             ///< a pin (else a weld)
        bool fixed_in_ground = false; ///< welded to Ground through welds only: never moves
        /// The parent never moves (Ground or fixed in Ground): F's pose X_GF is then constant.
        bool parent_fixed = false;
        SimTK::Transform X_GF; ///< F in Ground, when parent_fixed
        int q_y = -1;          ///< the pin's q in y
        int u_y = -1;          ///< the pin's u in y
        int free_dof = -1;     ///< its row in the mass matrix, −1 if welded or locked
        double mass_kg = 0.0;
        SimTK::Vec3 com_M;      ///< mass center in M [m]
        SimTK::Mat33 inertia_M; ///< about the mass center, in M's axes [kg m²]
    };
    /// A path point resolved to its link.
    struct Point {
        int link; ///< −1 for Ground
        SimTK::Vec3 p_BP;
    };
    struct Muscle {
        MuscleForce force;
        std::vector<Point> points;
        int z_y = -1;                  ///< its first state in y
        std::vector<int> reflex_links; ///< per reflex: the link of the pin it reads, −1 if none
        std::vector<double> reflex_angles_rad, reflex_speeds_radps;
        MuscleSolution solution;
    };
    struct Limit {
        CoordinateLimit limit;
        int link;
    };
    /// A link's kinematics and forces at the present point (Ground frame, about its origin).
    struct LinkState {
        SimTK::Transform X_GB;
        SimTK::SpatialVec S; ///< the pin's motion subspace (0 for a weld)
        SimTK::SpatialVec V; ///< spatial velocity (ω, velocity of the point at Ground's origin)
        SimTK::SpatialVec a; ///< spatial acceleration with q̈ = 0 (velocity products only)
        SimTK::SpatialVec weight; ///< gravity's force on the link (moment about the origin)
        /// First the external forces on the link (gravity, muscles), then the force (moment
        /// about the origin, force) its joint transmits to it.
        SimTK::SpatialVec f;
        // Spatial inertia about Ground's origin: mass, first moment m c, rotational inertia.
        double mass_kg = 0.0;
        SimTK::Vec3 first_moment_kgm;
        SimTK::Mat33 inertia_O;
        // The same summed over the link and everything outboard of it (composite body).
        double composite_mass_kg = 0.0;
        SimTK::Vec3 composite_first_moment_kgm;
        SimTK::Mat33 composite_inertia_O;
    };

    PinTreeDynamics() = default;
    void calcKinematics(const double* y);
    void calcLinkKinematics(const Link& link, const double* y, LinkState& s) const;
    void applyMuscles(double t_s, const double* y, double* ydot);
    SimTK::Vec3 pointLocation(const Point& point) const;
    SimTK::Vec3 pointVelocity(const Point& point, const SimTK::Vec3& p_G) const;
    void applyPointForce(const Point& point, const SimTK::Vec3& p_G, const SimTK::Vec3& force_N);
    void solveAccelerations(const double* y, double* udot);
    void rememberComputedPoint(double t_s, const double* y);

    SimTK::Vec3 m_gravity_mps2;
    int m_nq = 0, m_nu = 0, m_num_free = 0;
    std::vector<Link> m_links;
    std::vector<Muscle> m_muscles;
    std::vector<Limit> m_limits;
    // Working storage, sized once.
    std::vector<LinkState> m_state;
    std::vector<double> m_mass_matrix; ///< m_num_free², row-major, then its Cholesky factor
    std::vector<double> m_rhs;         ///< τ − C over the free coordinates, then q̈
    std::vector<double> m_ydot;        ///< calcOutputs' muscle-state derivatives (unused)
    /// The (t, y) the kinematics and muscle solutions describe; valid only after a computation
    /// that did not throw.
    bool m_computed_valid = false;
    double m_computed_t_s = 0.0;
    std::vector<double> m_computed_y;
};

} // namespace musclesim
