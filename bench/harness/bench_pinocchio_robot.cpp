// Native timing of pinocchio's rnea, crba, nonLinearEffects, aba and computeRNEADerivatives for a
// serial chain read from a parameter file written by bench/bench_serial_robots.py:
//   line 1: nq gx gy gz
//   then per joint: prismatic(0/1) R00..R22 px py pz ax ay az mass cx cy cz I00..I22 armature
// Header-only build (-O3 -march=native -DNDEBUG -ffp-contract=fast). Joints along +x, +y or +z
// get pinocchio's specialised RX / RY / RZ / PX / PY / PZ models, as pinocchio's URDF parser
// chooses them; other axes the Unaligned ones. Times are per-thread CPU time (a loaded machine
// preempts the loop; wall time would count that). Prints {"name": ..., "ns_per_call": ...} lines.
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>

#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

static double cpu_ns()
{
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) * 1e9 + double(ts.tv_nsec);
}

// pinocchio's specialised joint for a unit axis (index 0, 1, 2 for +x, +y, +z), else -1.
static int unit_axis(const Eigen::Vector3d &axis)
{
    for (int k = 0; k < 3; ++k)
        if (axis == Eigen::Vector3d::Unit(k)) return k;
    return -1;
}

template <class RX, class RY, class RZ, class Unaligned>
static pinocchio::JointIndex add_joint(pinocchio::Model &model, pinocchio::JointIndex parent, const Eigen::Vector3d &axis,
                                       const pinocchio::SE3 &placement, const std::string &name)
{
    switch (unit_axis(axis)) {
    case 0: return model.addJoint(parent, RX(), placement, name);
    case 1: return model.addJoint(parent, RY(), placement, name);
    case 2: return model.addJoint(parent, RZ(), placement, name);
    default: return model.addJoint(parent, Unaligned(axis), placement, name);
    }
}

static double best_of(long calls, const std::function<double(int)> &call)
{
    double best = 1e300, sink = 0.0;
    for (int round = 0; round < 5; ++round) {
        const double t0 = cpu_ns();
        for (long k = 0; k < calls; ++k) sink += call(int(k & 1023));
        const double ns = (cpu_ns() - t0) / double(calls);
        if (ns < best) best = ns;
    }
    std::fprintf(stderr, "checksum %g\n", sink);
    return best;
}

int main(int argc, char **argv)
{
    if (argc < 2) { std::fprintf(stderr, "usage: bench_pinocchio_robot PARAMS [CALLS]\n"); return 2; }
    const long calls = argc > 2 ? std::atol(argv[2]) : 100000L;
    std::ifstream in(argv[1]);
    int nq; double gx, gy, gz;
    in >> nq >> gx >> gy >> gz;
    pinocchio::Model model;
    model.gravity.linear(Eigen::Vector3d(gx, gy, gz));
    pinocchio::JointIndex parent = 0;
    std::vector<double> armature(nq);
    for (int j = 0; j < nq; ++j) {
        int prismatic; Eigen::Matrix3d R, inertia; Eigen::Vector3d p, axis, com; double mass;
        in >> prismatic;
        for (int r = 0; r < 3; ++r) for (int c = 0; c < 3; ++c) in >> R(r, c);
        in >> p[0] >> p[1] >> p[2] >> axis[0] >> axis[1] >> axis[2] >> mass >> com[0] >> com[1] >> com[2];
        for (int r = 0; r < 3; ++r) for (int c = 0; c < 3; ++c) in >> inertia(r, c);
        in >> armature[j];
        const pinocchio::SE3 placement(R, p);
        const std::string name = "j" + std::to_string(j);
        if (prismatic)
            parent = add_joint<pinocchio::JointModelPX, pinocchio::JointModelPY, pinocchio::JointModelPZ,
                               pinocchio::JointModelPrismaticUnaligned>(model, parent, axis, placement, name);
        else
            parent = add_joint<pinocchio::JointModelRX, pinocchio::JointModelRY, pinocchio::JointModelRZ,
                               pinocchio::JointModelRevoluteUnaligned>(model, parent, axis, placement, name);
        model.appendBodyToJoint(parent, pinocchio::Inertia(mass, com, inertia), pinocchio::SE3::Identity());
    }
    for (int j = 0; j < nq; ++j) model.armature[j] = armature[j];
    pinocchio::Data data(model);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-4.0, 4.0), acc(-20.0, 20.0);
    std::vector<Eigen::VectorXd> qs(1024, Eigen::VectorXd(nq)), vs(qs), as(qs);
    for (int s = 0; s < 1024; ++s)
        for (int j = 0; j < nq; ++j) { qs[s][j] = angle(rng); vs[s][j] = rate(rng); as[s][j] = acc(rng); }
    Eigen::MatrixXd dq(nq, nq), dv(nq, nq), da(nq, nq);
    const double rnea = best_of(calls, [&](int s) { return pinocchio::rnea(model, data, qs[s], vs[s], as[s])[0]; });
    const double crba = best_of(calls, [&](int s) { return pinocchio::crba(model, data, qs[s])(0, 0); });
    const double nle = best_of(calls, [&](int s) { return pinocchio::nonLinearEffects(model, data, qs[s], vs[s])[0]; });
    const double aba = best_of(calls, [&](int s) { return pinocchio::aba(model, data, qs[s], vs[s], as[s])[0]; });
    const double drnea = best_of(calls, [&](int s) {
        pinocchio::computeRNEADerivatives(model, data, qs[s], vs[s], as[s], dq, dv, da);
        return dq(0, 0) + dv(0, 0);
    });
    std::printf("{\"name\": \"inverse_dynamics\", \"ns_per_call\": %.3f}\n", rnea);
    std::printf("{\"name\": \"mass_matrix\", \"ns_per_call\": %.3f}\n", crba);
    std::printf("{\"name\": \"bias\", \"ns_per_call\": %.3f}\n", nle);
    std::printf("{\"name\": \"forward_dynamics\", \"ns_per_call\": %.3f}\n", aba);
    std::printf("{\"name\": \"inverse_dynamics_derivatives\", \"ns_per_call\": %.3f}\n", drnea);
    return 0;
}
