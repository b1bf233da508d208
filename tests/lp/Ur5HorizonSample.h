// tests/lp: the first horizon LP of `lpctl ur5-circle --horizon 2` with factored inputs (the UR5
// of models/ur5.urdf at its home posture, gravity on, zoh at Δt_pred = 0.01 s), recorded from
// app::HorizonController (sample 0 of that run): x(0), the targets t(1), t(2), the affine term
// c and the input map K = (M⁻¹)⁻¹ exactly as the controller computed them (hexadecimal floats).
// K is the UR5's mass matrix (kg·m²) with the inversion's rounding noise: K(5,6) and K(6,5) are
// 3e-20 where M's entries are exactly 0, the entries that made the in-house simplex cycle
// (lp::kInputMapNoise). Φ = I + Δt_pred [0 I; 0 0] and the input basis Γ [0; I] = [Δt_pred²/2 I;
// Δt_pred I] are the zoh discretisation of the double integrator and are built by the test.
#pragma once

namespace ur5_horizon_sample {

inline constexpr int kJoints = 6;        // n = 12 states x = [q; q̇] (rad, rad/s), r = 6 torques
inline constexpr int kHorizon = 2;
inline constexpr double kDtPred = 0.01;  // s
// Torque box (N·m, the URDF's effort limits), joint bounds (rad: ±2π; rad/s: ±π), weights.
inline constexpr double kEffort[kJoints] = {150, 150, 150, 28, 28, 28};
inline constexpr double kPositionBound = 6.283185307179586;
inline constexpr double kSpeedBound = 3.141592653589793;
inline constexpr double kPositionWeight = 10.0, kSpeedWeight = 1.0;

// K (6 × 6, column-major), kg·m².
inline const double kInputMap[] = {
    0x1.0133f1dd9331ap-1, -0x1.3a29fb6fd53fp-2, 0x1.1c9aaa68cf737p-6,
    0x1.10deea3ce4523p-7, 0x1.525dd20494881p-7, -0x1.091235b0b906fp-13,
    -0x1.3a29fb6fd53f5p-2, 0x1.6a70db708145dp+0, 0x1.6a28c7593ad65p-2,
    0x1.5ddfa29d00749p-6, 0x1.28ffad8d37fa8p-12, -0x1.50800bc3252fp-18,
    0x1.1c9aaa68cf6e8p-6, 0x1.6a28c7593ad77p-2, 0x1.6631e73f12481p-1,
    0x1.2a9e325fbe952p-4, 0x1.4d4bc43fc164cp-11, -0x1.50800bc325319p-18,
    0x1.10deea3ce4505p-7, 0x1.5ddfa29d0078dp-6, 0x1.2a9e325fbe959p-4,
    0x1.29ee1487a0bb3p-6, 0x1.060f86a694e3bp-13, -0x1.50800bc32530fp-18,
    0x1.525dd20494889p-7, 0x1.28ffad8d37e26p-12, 0x1.4d4bc43fc1649p-11,
    0x1.060f86a694e42p-13, 0x1.f6f9c75d985cdp-9, 0x1.1511dffc5479dp-65,
    -0x1.091235b0b906dp-13, -0x1.50800bc32536fp-18, -0x1.50800bc32534dp-18,
    -0x1.50800bc325313p-18, 0x1.16c639ee60458p-65, 0x1.1511dffc5479dp-13,
};
// x(0) = [q; q̇] (12).
inline const double kState[] = {
    0x1.b0fab7aa38ea6p-7, -0x1.f2c704f40067bp+0, 0x1.02956fc6f414ep+1,
    -0x1.59820f05c9489p+0, -0x1.9bd797e23c888p+0, 0x0p+0,
    -0x1.71785dfd28ad4p-1, -0x1.a5c6c1cc43e73p-3, 0x1.fb8c401ad176ap-4,
    0x1.6dbb320b720efp-4, -0x1.c24cc3a515c59p-3, 0x0p+0,
};
// The targets t(1), t(2) (12 × 2, column-major).
inline const double kTargets[] = {
    0x1.885a3fa0d9badp-8, -0x1.f3498e0378dfcp+0, 0x1.02bcaded691ap+1,
    -0x1.5949749d5f0f3p+0, -0x1.9c678cbb57e3bp+0, 0x0p+0,
    -0x1.72812f38120cep-1, -0x1.8a03b9af26847p-3, 0x1.d981101188f1cp-4,
    0x1.55bcaca63704ap-4, -0x1.c1471bab58523p-3, 0x0p+0,
    -0x1.49ae64e46f58ap-10, -0x1.f3c3253ac067ap+0, 0x1.02e130f9a6f37p+1,
    -0x1.5914b753086bcp+0, -0x1.9cf71e4d429c8p+0, 0x0p+0,
    -0x1.734ac63b72efcp-1, -0x1.6de00917f7538p-3, 0x1.b746d493107b6p-4,
    0x1.3d70cfe23e01p-4, -0x1.bfe1d9f124318p-3, 0x0p+0,
};
// The affine term c = Γ g (12), g = −M⁻¹(c(q, q̇) + gravity).
inline const double kAffine[] = {
    -0x1.d828e01929ac1p-13, -0x1.4ab019090f134p-12, 0x1.aab620374265ap-10,
    -0x1.448383d1ec2bap-9, 0x1.2d98c92519e0dp-11, -0x1.0fb124f782501p-12,
    -0x1.70dfef13a88e7p-5, -0x1.0259938f13c71p-4, 0x1.4d5e492b2bdf6p-2,
    -0x1.fb0d7df801043p-2, 0x1.d73eba49f86f5p-4, -0x1.a884c9c2bb9d1p-5,
};

}  // namespace ur5_horizon_sample
