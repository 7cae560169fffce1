#include "musclesim/model/PinTreeDynamics.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>

namespace musclesim {

using namespace SimTK;

namespace {

/// Motion cross product (ω, v) × (ω', v') (Featherstone's ×).
SpatialVec crossMotion(const SpatialVec& a, const SpatialVec& b) {
    return {a[0] % b[0], a[0] % b[1] + a[1] % b[0]};
}

/// Force cross product (ω, v) ×* (n, F).
SpatialVec crossForce(const SpatialVec& a, const SpatialVec& f) {
    return {a[0] % f[0] + a[1] % f[1], a[0] % f[1]};
}

/// A spatial inertia about Ground's origin (mass m, first moment m c, rotational inertia I_O)
/// times a motion (ω, v): the momentum or force (I_O ω + m c × v, m v − m c × ω).
SpatialVec applyInertia(double mass_kg, const Vec3& first_moment_kgm, const Mat33& inertia_O,
                        const SpatialVec& motion) {
    return {inertia_O * motion[0] + first_moment_kgm % motion[1],
            mass_kg * motion[1] - first_moment_kgm % motion[0]};
}

double dotSpatial(const SpatialVec& motion, const SpatialVec& force) {
    return ~motion[0] * force[0] + ~motion[1] * force[1];
}

/// Solves A x = b in place for a symmetric positive-definite A (row-major, n × n; its lower
/// triangle is overwritten by the Cholesky factor). Hand-written because n is the number of free
/// coordinates (1-10): SimTK::FactorLU allocates at every factorization, and Eigen would join
/// the exported package's interface for 20 lines. False if A is not positive definite.
bool choleskySolve(int n, double* a, double* b) {
    for (int j = 0; j < n; ++j) {
        double diagonal = a[j * n + j];
        for (int k = 0; k < j; ++k) {
            diagonal -= a[j * n + k] * a[j * n + k];
        }
        if (!(diagonal > 0.0)) {
            return false;
        }
        const double l_jj = std::sqrt(diagonal);
        a[j * n + j] = l_jj;
        for (int i = j + 1; i < n; ++i) {
            double sum = a[i * n + j];
            for (int k = 0; k < j; ++k) {
                sum -= a[i * n + k] * a[j * n + k];
            }
            a[i * n + j] = sum / l_jj;
        }
    }
    for (int i = 0; i < n; ++i) { // L z = b
        for (int k = 0; k < i; ++k) {
            b[i] -= a[i * n + k] * b[k];
        }
        b[i] /= a[i * n + i];
    }
    for (int i = n - 1; i >= 0; --i) { // Lᵀ x = z
        for (int k = i + 1; k < n; ++k) {
            b[i] -= a[k * n + i] * b[k];
        }
        b[i] /= a[i * n + i];
    }
    return true;
}

} // namespace

std::unique_ptr<PinTreeDynamics> PinTreeDynamics::make(const BuiltModel& model) {
    if (model.hasTimeVaryingMotion()) {
        return nullptr; // the angle follows a function of time: Simbody prescribes it
    }
    const SimbodyMatterSubsystem& matter = model.getMatter();
    State state = model.getSystem().getDefaultState();
    model.getSystem().realizeModel(state);
    const int q_start = state.getQStart() + state.getQStart(matter.getMySubsystemIndex());
    const int u_start = state.getUStart() + state.getUStart(matter.getMySubsystemIndex());

    std::unique_ptr<PinTreeDynamics> d(new PinTreeDynamics());
    d->m_nq = state.getNQ();
    d->m_nu = state.getNU();
    for (int b = 1; b < matter.getNumBodies(); ++b) {
        const MobilizedBody& body = matter.getMobilizedBody(MobilizedBodyIndex(b));
        Link link;
        link.parent = body.getParentMobilizedBody().getMobilizedBodyIndex() - 1;
        link.X_PF = body.getDefaultInboardFrame();
        link.X_MB = ~body.getDefaultOutboardFrame();
        const MassProperties& mass = body.getDefaultMassProperties();
        link.mass_kg = mass.getMass();
        link.com_M = link.X_MB * mass.getMassCenter();
        const Mat33& R_MB = link.X_MB.R().asMat33();
        link.inertia_M = R_MB * mass.calcCentralInertia().toMat33() * ~R_MB;
        if (MobilizedBody::Pin::isInstanceOf(body)) {
            link.pin = true;
            link.q_y = q_start + body.getFirstQIndex(state);
            link.u_y = u_start + body.getFirstUIndex(state);
            bool locked = false;
            for (const BuiltCoordinate& coordinate : model.getCoordinates()) {
                if (coordinate.body.getMobilizedBodyIndex() == b) {
                    locked = coordinate.locked;
                }
            }
            link.free_dof = locked ? -1 : d->m_num_free++;
        } else if (!MobilizedBody::Weld::isInstanceOf(body)) {
            return nullptr; // a mobilizer BuiltModel does not make
        }
        d->m_links.push_back(link);
    }

    int num_z = 0;
    for (const MuscleForce& force : model.getMuscles()) {
        if (force.hasDelayedReflexes()) {
            return nullptr; // its inputs are the State's history
        }
        Muscle muscle{force,
                      {},
                      state.getZStart() + force.getFirstZIndex(state),
                      {},
                      {},
                      {},
                      force.makeSolution()};
        for (const PathPoint& point : force.getPath().getPoints()) {
            if (!point.condition_pin.isEmptyHandle() || point.isMoving()) {
                return nullptr; // a conditional or moving point: the path changes with q
            }
            muscle.points.push_back({point.body.getMobilizedBodyIndex() - 1, point.p_BP});
        }
        for (int k = 0; k < force.getNumReflexes(); ++k) {
            const MobilizedBody& joint = force.getReflex(k).joint;
            muscle.reflex_links.push_back(
                joint.isEmptyHandle() ? -1 : joint.getMobilizedBodyIndex() - 1);
        }
        muscle.reflex_angles_rad.assign(muscle.reflex_links.size(), 0.0);
        muscle.reflex_speeds_radps.assign(muscle.reflex_links.size(), 0.0);
        num_z += force.getNumStates();
        d->m_muscles.push_back(std::move(muscle));
    }
    if (num_z != state.getNZ()) {
        return nullptr; // a state variable this class does not know
    }
    for (const CoordinateLimitSpec& spec : model.getSpec().coordinate_limits) {
        for (const BuiltCoordinate& coordinate : model.getCoordinates()) {
            if (coordinate.coordinate_name == spec.coordinate) {
                d->m_limits.push_back({CoordinateLimit(spec.name, spec.parameters),
                                       coordinate.body.getMobilizedBodyIndex() - 1});
            }
        }
    }
    const Vec3d& g = model.getSpec().gravity_mps2;
    d->m_gravity_mps2 = Vec3(g[0], g[1], g[2]);
    d->m_state.resize(d->m_links.size());
    // Welds from Ground (the study arm's humerus) never move: their kinematics once, here; so
    // does the F frame of a joint on them.
    for (std::size_t i = 0; i < d->m_links.size(); ++i) {
        Link& link = d->m_links[i];
        link.parent_fixed = link.parent < 0 || d->m_links[link.parent].fixed_in_ground;
        if (link.parent_fixed) {
            link.X_GF = link.parent < 0 ? link.X_PF : d->m_state[link.parent].X_GB * link.X_PF;
        }
        link.fixed_in_ground = !link.pin && link.parent_fixed;
        if (link.fixed_in_ground) {
            d->calcLinkKinematics(link, nullptr, d->m_state[i]);
        }
    }
    d->m_mass_matrix.resize(static_cast<std::size_t>(d->m_num_free) * d->m_num_free);
    d->m_rhs.resize(d->m_num_free);
    d->m_ydot.resize(state.getNY());
    d->m_computed_y.resize(state.getNY());
    return d;
}

bool PinTreeDynamics::evaluate(double t_s, const double* y, double* ydot) {
    try {
        calcDerivative(t_s, y, ydot);
        return true;
    } catch (const std::exception&) {
        return false; // as SystemEvaluator: a failed trial evaluation rejects the step
    }
}

void PinTreeDynamics::calcDerivative(double t_s, const double* y, double* ydot) {
    m_computed_valid = false;
    calcKinematics(y);
    applyMuscles(t_s, y, ydot);
    rememberComputedPoint(t_s, y);
    solveAccelerations(y, ydot + m_nq);
    for (const Link& link : m_links) {
        if (link.pin) {
            ydot[link.q_y] = y[link.u_y]; // a pin's q̇ = u
        }
    }
}

void PinTreeDynamics::calcOutputs(double t_s, const double* y) {
    if (m_computed_valid && t_s == m_computed_t_s &&
        std::equal(m_computed_y.begin(), m_computed_y.end(), y)) {
        return;
    }
    m_computed_valid = false;
    calcKinematics(y); // a sample reads no acceleration: the forward dynamics can be left out
    applyMuscles(t_s, y, m_ydot.data());
    rememberComputedPoint(t_s, y);
}

void PinTreeDynamics::rememberComputedPoint(double t_s, const double* y) {
    m_computed_t_s = t_s;
    std::copy_n(y, m_computed_y.size(), m_computed_y.begin());
    m_computed_valid = true;
}

const MuscleSolution& PinTreeDynamics::getMuscleSolution(int muscle) const {
    return m_muscles.at(static_cast<std::size_t>(muscle)).solution;
}

double PinTreeDynamics::getMomentArm(int muscle, const BuiltCoordinate& coordinate) const {
    const int joint = coordinate.body.getMobilizedBodyIndex() - 1;
    if (coordinate.welded || joint < 0 || !m_links[joint].pin) {
        throw std::invalid_argument("getMomentArm: coordinate '" + coordinate.coordinate_name +
                                    "' is not a pin");
    }
    const SpatialVec& S = m_state[joint].S;
    auto isOutboard = [&](int link) {
        for (; link >= 0; link = m_links[link].parent) {
            if (link == joint) {
                return true;
            }
        }
        return false;
    };
    // The tension's forces for T = 1 (as applyMuscles), projected on the pin's motion.
    const std::vector<Point>& points = m_muscles.at(static_cast<std::size_t>(muscle)).points;
    double arm_m = 0.0;
    Vec3 p_a = pointLocation(points[0]);
    for (std::size_t i = 1; i < points.size(); ++i) {
        const Vec3 p_b = pointLocation(points[i]);
        const Vec3 d = p_b - p_a;
        const double length_m = d.norm();
        if (length_m > 0.0 && points[i - 1].link != points[i].link) {
            const Vec3 force = d / length_m;
            if (isOutboard(points[i - 1].link)) {
                arm_m += dotSpatial(S, SpatialVec(p_a % force, force));
            }
            if (isOutboard(points[i].link)) {
                arm_m -= dotSpatial(S, SpatialVec(p_b % force, force));
            }
        }
        p_a = p_b;
    }
    return arm_m;
}

void PinTreeDynamics::calcKinematics(const double* y) {
    for (std::size_t i = 0; i < m_links.size(); ++i) {
        const Link& link = m_links[i];
        LinkState& s = m_state[i];
        if (!link.fixed_in_ground) {
            calcLinkKinematics(link, y, s);
        }
        s.f = s.weight; // the first external force
    }
}

void PinTreeDynamics::calcLinkKinematics(const Link& link, const double* y, LinkState& s) const {
    const Transform X_GF = link.parent_fixed ? link.X_GF : m_state[link.parent].X_GB * link.X_PF;
    const SpatialVec V_parent =
        link.parent_fixed ? SpatialVec(Vec3(0), Vec3(0)) : m_state[link.parent].V;
    const Vec3& axis = X_GF.R().z().asVec3();
    Transform X_GM; // the mobilizer's M frame
    if (link.pin) {
        // M = F turned by q about F's z axis: its x and y axes are F's turned in their plane.
        const double q = y[link.q_y];
        const double cos_q = std::cos(q), sin_q = std::sin(q);
        const Vec3& x_F = X_GF.R().x().asVec3();
        const Vec3& y_F = X_GF.R().y().asVec3();
        Mat33 R_GM;
        R_GM.col(0) = cos_q * x_F + sin_q * y_F;
        R_GM.col(1) = cos_q * y_F - sin_q * x_F;
        R_GM.col(2) = axis;
        X_GM = Transform(Rotation(R_GM, true), X_GF.p());
        s.S = SpatialVec(axis, X_GF.p() % axis); // rotation about the axis through F's origin
        s.V = V_parent + s.S * y[link.u_y];
    } else {
        X_GM = X_GF;
        s.S = SpatialVec(Vec3(0), Vec3(0));
        s.V = V_parent;
    }
    s.X_GB = X_GM * link.X_MB; // for the path points
    const Vec3 com_G = X_GM * link.com_M;
    const Mat33& R = X_GM.R().asMat33();
    s.mass_kg = link.mass_kg;
    s.first_moment_kgm = link.mass_kg * com_G;
    // Parallel axes: I_O = I_c + m (|c|² 1 − c cᵀ) = I_c − m [c×]².
    const Mat33 c_cross = crossMat(com_G);
    s.inertia_O = R * link.inertia_M * ~R - link.mass_kg * (c_cross * c_cross);
    const Vec3 weight_N = link.mass_kg * m_gravity_mps2; // on the mass center
    s.weight = SpatialVec(com_G % weight_N, weight_N);
}

Vec3 PinTreeDynamics::pointLocation(const Point& point) const {
    return point.link < 0 ? point.p_BP : m_state[point.link].X_GB * point.p_BP;
}

Vec3 PinTreeDynamics::pointVelocity(const Point& point, const Vec3& p_G) const {
    if (point.link < 0) {
        return Vec3(0);
    }
    const SpatialVec& V = m_state[point.link].V;
    return V[1] + V[0] % p_G;
}

void PinTreeDynamics::applyPointForce(const Point& point, const Vec3& p_G, const Vec3& force_N) {
    if (point.link >= 0) {
        m_state[point.link].f += SpatialVec(p_G % force_N, force_N);
    }
}

void PinTreeDynamics::applyMuscles(double t_s, const double* y, double* ydot) {
    for (Muscle& muscle : m_muscles) {
        PathKinematics path{0.0, 0.0};
        Vec3 p_a = pointLocation(muscle.points[0]);
        Vec3 v_a = pointVelocity(muscle.points[0], p_a);
        for (std::size_t i = 1; i < muscle.points.size(); ++i) {
            const Vec3 p_b = pointLocation(muscle.points[i]);
            const Vec3 v_b = pointVelocity(muscle.points[i], p_b);
            const Vec3 d = p_b - p_a;
            const double length_m = d.norm();
            path.length_m += length_m;
            if (length_m > 0.0) { // coincident points: no speed, no direction (as MusclePath)
                path.lengthening_speed_mps += ~(d / length_m) * (v_b - v_a);
            }
            p_a = p_b;
            v_a = v_b;
        }
        for (std::size_t k = 0; k < muscle.reflex_links.size(); ++k) {
            if (muscle.reflex_links[k] >= 0) {
                const Link& joint = m_links[muscle.reflex_links[k]];
                muscle.reflex_angles_rad[k] = y[joint.q_y];
                muscle.reflex_speeds_radps[k] = y[joint.u_y];
            }
        }
        muscle.force.solve(t_s, y + muscle.z_y, path, muscle.reflex_angles_rad.data(),
                           muscle.reflex_speeds_radps.data(), muscle.solution);
        muscle.force.calcStateDerivatives(muscle.solution, ydot + muscle.z_y);
        // The tension pulls each segment's ends toward each other (MusclePath::applyTension).
        const double tension_N = muscle.solution.outputs.tendon_force_N;
        p_a = pointLocation(muscle.points[0]);
        for (std::size_t i = 1; i < muscle.points.size(); ++i) {
            const Vec3 p_b = pointLocation(muscle.points[i]);
            const Vec3 d = p_b - p_a;
            const double length_m = d.norm();
            if (length_m > 0.0 && muscle.points[i - 1].link != muscle.points[i].link) {
                const Vec3 force_N = (tension_N / length_m) * d; // on the first, toward the next
                applyPointForce(muscle.points[i - 1], p_a, force_N);
                applyPointForce(muscle.points[i], p_b, -force_N);
            }
            p_a = p_b;
        }
    }
}

void PinTreeDynamics::solveAccelerations(const double* y, double* udot) {
    const int n = static_cast<int>(m_links.size());
    // Recursive Newton-Euler with q̈ = 0, outward: each link's acceleration is its parent's plus
    // its pin's velocity product Ṡ u = V × S u; the force its joint transmits is
    // I a + V ×* I V minus the external forces (gravity, muscles) already in f.
    // A link fixed in Ground takes no part: nothing it transmits reaches a free coordinate.
    for (int i = 0; i < n; ++i) {
        const Link& link = m_links[i];
        if (link.fixed_in_ground) {
            continue;
        }
        LinkState& s = m_state[i];
        s.a = link.parent_fixed ? SpatialVec(Vec3(0), Vec3(0)) : m_state[link.parent].a;
        if (link.pin) {
            s.a += crossMotion(s.V, s.S * y[link.u_y]);
        }
        const SpatialVec momentum = applyInertia(s.mass_kg, s.first_moment_kgm, s.inertia_O, s.V);
        s.f = applyInertia(s.mass_kg, s.first_moment_kgm, s.inertia_O, s.a) +
              crossForce(s.V, momentum) - s.f;
        s.composite_mass_kg = s.mass_kg;
        s.composite_first_moment_kgm = s.first_moment_kgm;
        s.composite_inertia_O = s.inertia_O;
    }
    // Inward: τ − C for each free coordinate, and the composite inertias.
    for (double& r : m_rhs) {
        r = 0.0;
    }
    for (const Limit& limit : m_limits) {
        const Link& link = m_links[limit.link];
        if (link.free_dof >= 0) {
            m_rhs[link.free_dof] += limit.limit.calcTorque(y[link.q_y], y[link.u_y]);
        }
    }
    for (int i = n - 1; i >= 0; --i) {
        const Link& link = m_links[i];
        const LinkState& s = m_state[i];
        if (link.free_dof >= 0) {
            m_rhs[link.free_dof] -= dotSpatial(s.S, s.f);
        }
        if (!link.parent_fixed) {
            LinkState& parent = m_state[link.parent];
            parent.f += s.f;
            parent.composite_mass_kg += s.composite_mass_kg;
            parent.composite_first_moment_kgm += s.composite_first_moment_kgm;
            parent.composite_inertia_O += s.composite_inertia_O;
        }
    }
    // Composite-rigid-body mass matrix: M_ij = S_jᵀ (I^c_i S_i) for each free j at or inboard
    // of free i (all quantities in one frame, so I^c_i S_i carries inward unchanged).
    const int m = m_num_free;
    std::fill(m_mass_matrix.begin(), m_mass_matrix.end(), 0.0); // 0 between separate branches
    for (int i = 0; i < n; ++i) {
        const Link& link = m_links[i];
        if (link.free_dof < 0) {
            continue;
        }
        const LinkState& s = m_state[i];
        const SpatialVec force = applyInertia(s.composite_mass_kg, s.composite_first_moment_kgm,
                                              s.composite_inertia_O, s.S);
        for (int j = i; j >= 0; j = m_links[j].parent) {
            const int dof = m_links[j].free_dof;
            if (dof >= 0) {
                const double entry = dotSpatial(m_state[j].S, force);
                m_mass_matrix[link.free_dof * m + dof] = entry;
                m_mass_matrix[dof * m + link.free_dof] = entry;
            }
        }
    }
    if (!choleskySolve(m, m_mass_matrix.data(), m_rhs.data())) {
        throw std::runtime_error("the mass matrix is not positive definite at this state");
    }
    for (const Link& link : m_links) {
        if (link.pin) {
            udot[link.u_y - m_nq] = link.free_dof >= 0 ? m_rhs[link.free_dof] : 0.0;
        }
    }
}

} // namespace musclesim
