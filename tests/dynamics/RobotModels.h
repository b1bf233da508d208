// Robot descriptions written in code for the MultibodyPlant tests (until the URDF reader lands),
// and an independent forward-kinematics / mass-matrix model of any RobotDescription that shares
// nothing with Simbody: Eigen transforms, geometric Jacobians, M = Σ m Jvᵀ Jv + Jωᵀ I Jω.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "dynamics/robot/RobotDescription.h"

namespace robottest {

using dynamics::RobotBody;
using dynamics::RobotDescription;
using dynamics::RobotFrame;
using dynamics::RobotJoint;
using dynamics::RobotJointType;

// Fixed-axis roll, pitch, yaw: Rz(y) Ry(p) Rx(r).
inline Eigen::Matrix3d rpy(double r, double p, double y) {
  return (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

inline Eigen::Isometry3d pose(const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

// A body whose principal inertia `principal` is about axes rotated by R from the body axes (the
// URDF <inertial><origin rpy> case): I = R diag(principal) Rᵀ.
inline RobotBody body(double mass, const Eigen::Vector3d& com, const Eigen::Vector3d& principal,
                      const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  RobotBody b;
  b.mass = mass;
  b.com = com;
  b.inertiaAboutCom = R * principal.asDiagonal() * R.transpose();
  return b;
}

inline RobotJoint joint(const std::string& name, RobotJointType type, int parent,
                        const Eigen::Isometry3d& X_PJ, const Eigen::Vector3d& axis,
                        const std::string& child) {
  RobotJoint j;
  j.name = name;
  j.type = type;
  j.parentBody = parent;
  j.X_PJ = X_PJ;
  j.axis = axis.normalized();
  j.childLink = child;
  return j;
}

// Appends one link frame per body (named after the child links), the base first.
inline void addLinkFrames(RobotDescription* d) {
  d->frames.push_back({d->rootLink, -1, Eigen::Isometry3d::Identity(), -1});
  for (size_t b = 0; b < d->joints.size(); ++b) {
    const int parent = d->joints[b].parentBody;  // frame index of a body = body + 1
    d->frames.push_back({d->joints[b].childLink, static_cast<int>(b),
                         Eigen::Isometry3d::Identity(), parent + 1});
  }
}

// A spatial 4-joint robot: joint offsets and rotated joint frames, axes off the coordinate
// axes, a prismatic joint whose body is massless (it carries massive links), full (rotated)
// inertia tensors, and a massless tool frame "tool" off the last link.
inline RobotDescription spatialRobot() {
  RobotDescription d;
  d.name = "spatial-test";
  d.source = "tests/dynamics/RobotModels.h";
  d.rootLink = "base";
  d.joints = {
      joint("yaw", RobotJointType::kRevolute, -1,
            pose({0.1, -0.05, 0.3}, rpy(0.3, 0, 0)), {0.6, 0, 0.8}, "turret"),
      joint("slide", RobotJointType::kPrismatic, 0, pose({0.2, 0, 0.1}, rpy(0.1, 0.5, -0.3)),
            {1, 2, 2}, "carriage"),
      joint("elbow", RobotJointType::kRevolute, 1, pose({0, 0.15, -0.05}, rpy(0, 0.4, 0)),
            {0, 1, 0}, "forearm"),
      joint("wrist", RobotJointType::kContinuous, 2, pose({0.6, 0, 0}, rpy(0, 0, -0.2)),
            {0, 0.6, -0.8}, "hand"),
  };
  d.bodies = {
      body(2.0, {0.05, 0.02, 0.15}, {0.04, 0.05, 0.03}, rpy(0.2, -0.4, 0.7)),
      body(0.0, {0, 0, 0}, {0, 0, 0}),  // massless carriage
      body(1.5, {0.3, 0, 0.02}, {0.002, 0.03, 0.031}, rpy(-0.5, 0.1, 0.3)),
      body(0.5, {0.05, 0.01, 0.0}, {0.001, 0.002, 0.0025}, rpy(0.9, 0.2, -1.1)),
  };
  addLinkFrames(&d);
  d.frames.push_back({"tool", 3, pose({0.12, 0, 0.03}, rpy(0, 1.2, 0)), 4});
  return d;
}

// A UR5-like 6-joint arm in round numbers of the UR5's DH table (d1 = 0.089, a2 = −0.425,
// a3 = −0.392, d4 = 0.109, d5 = 0.095, d6 = 0.082 m; α = π/2, 0, 0, π/2, −π/2, 0) and of its
// link masses (3.7, 8.4, 2.3, 1.2, 1.2, 0.19 kg), link inertias as solid cylinders/boxes of
// plausible size. Joint i rotates about z of its DH frame; body i's frame is that frame after
// the rotation; the next joint sits at Tz(d_i) Tx(a_i) Rx(α_i) in it. Tip frame "tool0".
inline RobotDescription ur5LikeRobot() {
  const double d[6] = {0.089, 0, 0, 0.109, 0.095, 0.082};
  const double a[6] = {0, -0.425, -0.392, 0, 0, 0};
  const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  const double mass[6] = {3.7, 8.4, 2.3, 1.2, 1.2, 0.19};
  const char* names[6] = {"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2",
                          "wrist_3"};
  const char* links[6] = {"shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link",
                          "wrist_2_link", "wrist_3_link"};
  const auto dh = [&](int i) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translate(Eigen::Vector3d(0, 0, d[i]));
    X.translate(Eigen::Vector3d(a[i], 0, 0));
    X.rotate(Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX()));
    return X;
  };
  RobotDescription r;
  r.name = "ur5-like";
  r.source = "tests/dynamics/RobotModels.h";
  r.rootLink = "base_link";
  for (int i = 0; i < 6; ++i) {
    const Eigen::Isometry3d X_PJ = i == 0 ? Eigen::Isometry3d::Identity() : dh(i - 1);
    RobotJoint j = joint(names[i], RobotJointType::kRevolute, i - 1, X_PJ, {0, 0, 1}, links[i]);
    j.limits.effort = i < 3 ? 150 : 28;
    r.joints.push_back(j);
    // Centre of mass halfway to the next joint (in this body's frame), inertia of a rod of the
    // link's length along that direction plus a radius-0.05 m core.
    const Eigen::Vector3d next = dh(i).translation();
    const double len = std::max(0.06, next.norm());
    const Eigen::Vector3d com = next / 2;
    const double m = mass[i];
    r.bodies.push_back(body(m, com,
                            {m * (3 * 0.05 * 0.05 + len * len) / 12,
                             m * (3 * 0.05 * 0.05 + len * len) / 12, m * 0.05 * 0.05 / 2},
                            rpy(0.3 * i, 0.1, -0.2 * i)));
  }
  addLinkFrames(&r);
  r.frames.push_back({"tool0", 5, dh(5), 6});
  return r;
}

// ---- Independent kinematics and dynamics (no Simbody) ----

struct Kinematics {
  std::vector<Eigen::Isometry3d> X_GB;  // each body's frame in ground
  Eigen::MatrixXd M;                    // Σ m Jvᵀ Jv + Jωᵀ I_G Jω
  std::vector<Eigen::MatrixXd> Jv, Jw;  // per body: centre-of-mass velocity and angular
                                        // velocity Jacobians (3 × n)
};

inline Eigen::Isometry3d jointMotion(const RobotJoint& j, double q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (j.type == RobotJointType::kPrismatic) {
    X.translation() = j.axis * q;
  } else {
    X.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
  }
  return X;
}

// Frame of body b in ground at q (recursion over the parents).
inline Eigen::Isometry3d bodyPose(const RobotDescription& d, const Eigen::VectorXd& q, int b) {
  if (b < 0) return Eigen::Isometry3d::Identity();
  const RobotJoint& j = d.joints[static_cast<size_t>(b)];
  return bodyPose(d, q, j.parentBody) * j.X_PJ * jointMotion(j, q[b]);
}

inline bool isAncestorOrSelf(const RobotDescription& d, int k, int b) {
  for (int x = b; x >= 0; x = d.joints[static_cast<size_t>(x)].parentBody)
    if (x == k) return true;
  return false;
}

// Geometric Jacobian columns of a point p (in ground) on body b, and of b's angular velocity.
inline void pointJacobian(const RobotDescription& d, const std::vector<Eigen::Isometry3d>& X_GB,
                          int b, const Eigen::Vector3d& p, Eigen::MatrixXd* Jv,
                          Eigen::MatrixXd* Jw) {
  const int n = d.numJoints();
  Jv->setZero(3, n);
  Jw->setZero(3, n);
  for (int k = 0; k < n; ++k) {
    if (b < 0 || !isAncestorOrSelf(d, k, b)) continue;
    const RobotJoint& j = d.joints[static_cast<size_t>(k)];
    // The axis is fixed in the joint frame and in the child body's frame alike.
    const Eigen::Vector3d a = X_GB[static_cast<size_t>(k)].linear() * j.axis;
    if (j.type == RobotJointType::kPrismatic) {
      Jv->col(k) = a;
    } else {
      Jv->col(k) = a.cross(p - X_GB[static_cast<size_t>(k)].translation());
      Jw->col(k) = a;
    }
  }
}

inline Kinematics kinematics(const RobotDescription& d, const Eigen::VectorXd& q) {
  const int n = d.numJoints();
  Kinematics k;
  for (int b = 0; b < n; ++b) k.X_GB.push_back(bodyPose(d, q, b));
  k.M.setZero(n, n);
  for (int b = 0; b < n; ++b) {
    const RobotBody& body = d.bodies[static_cast<size_t>(b)];
    const Eigen::Isometry3d& X = k.X_GB[static_cast<size_t>(b)];
    Eigen::MatrixXd Jv, Jw;
    pointJacobian(d, k.X_GB, b, X * body.com, &Jv, &Jw);
    const Eigen::Matrix3d I_G = X.linear() * body.inertiaAboutCom * X.linear().transpose();
    k.M += body.mass * Jv.transpose() * Jv + Jw.transpose() * I_G * Jw;
    k.Jv.push_back(Jv);
    k.Jw.push_back(Jw);
  }
  return k;
}

// Origin of frame f in ground.
inline Eigen::Vector3d framePosition(const RobotDescription& d, const Eigen::VectorXd& q, int f) {
  const RobotFrame& F = d.frames[static_cast<size_t>(f)];
  return (bodyPose(d, q, F.body) * F.X_BF).translation();
}

// Bias c(q, q̇) = Ṁ q̇ − ½ ∂(q̇ᵀ M q̇)/∂q from the Lagrangian, with ∂M/∂q_k by central differences
// of the independent M (step h: truncation ~h², rounding ~1e-16/h).
inline Eigen::VectorXd lagrangeBias(const RobotDescription& d, const Eigen::VectorXd& q,
                                    const Eigen::VectorXd& qd, double h = 1e-5) {
  const int n = d.numJoints();
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    const Eigen::MatrixXd dM = (kinematics(d, qp).M - kinematics(d, qm).M) / (2 * h);
    c += dM * qd * qd[k];               // Ṁ q̇ = Σ_k ∂M/∂q_k q̇_k q̇
    c[k] -= 0.5 * qd.dot(dM * qd);      // −½ q̇ᵀ ∂M/∂q_k q̇
  }
  return c;
}

// Generalized gravity force G (M q̈ + c + G = τ): −Σ m Jvᵀ g.
inline Eigen::VectorXd gravityForces(const RobotDescription& d, const Eigen::VectorXd& q,
                                     const Eigen::Vector3d& g) {
  const Kinematics k = kinematics(d, q);
  Eigen::VectorXd G = Eigen::VectorXd::Zero(d.numJoints());
  for (int b = 0; b < d.numJoints(); ++b)
    G -= d.bodies[static_cast<size_t>(b)].mass * k.Jv[static_cast<size_t>(b)].transpose() * g;
  return G;
}

}  // namespace robottest
