// tests/lp: the first horizon LP of the two-link arm under a Taylor prediction model, recorded
// from app::HorizonController (sample 0 of `lpctl robot --urdf models/two-link-arm.urdf --umax 50
// --gravity 0,0,0 --path circle:1,0,0,0.5 --linearization taylor --horizon 20`, factored inputs
// u = K a): Φ, the input basis, K, x(0), the targets t(1..20) and the affine term c exactly as
// the controller computed them (hexadecimal floats). Φ's first column holds rounding noise where
// the true entries are 0 (6.7e-17, -3.3e-15, 1.3e-14: without gravity q1 does not enter the
// dynamics), the entries whose geometric scaling made the in-house simplex cycle
// (lp::detail::kScalingNegligibleGap).
#pragma once

namespace taylor_arm_horizon_sample {

inline constexpr int kStates = 4;   // x = [q1, q2, q̇1, q̇2] (rad, rad/s)
inline constexpr int kInputs = 2;   // torques (N·m)
inline constexpr int kHorizon = 20;
inline constexpr double kEffort = 50.0;  // N·m, --umax
// Tracking weights on q (rad⁻¹) and q̇ (s/rad); no terminal weight, no input or rate weight,
// no state bounds.
inline constexpr double kWeights[kStates] = {10.0, 10.0, 1.0, 1.0};

// Φ (4 × 4, column-major, every entry in the controller's pattern).
inline const double kPhi[] = {
    0x1p+0, 0x1.32ca39595ea73p-54, -0x1.dd9c558b52756p-49, 0x1.df63d8f76355bp-47,
    -0x1.a526988f2cc03p-19, 0x1.00006b0ad4a57p+0, -0x1.48e8789a1c08p-11, 0x1.4eb5e0670c4e1p-10,
    0x1.482a5ec14ee26p-7, -0x1.1a12cb1bcd656p-14, 0x1.00c1eea5a3a1dp+0, -0x1.b8bd404eba6dfp-7,
    0x1.a37a9efb9b2a8p-17, 0x1.4731462e70fc7p-7, 0x1.479497bb01298p-9, 0x1.fe79b7f9f73e2p-1,
};
// The input basis Γ (4 × 2, column-major): Δ = Γ K⁻¹.
inline const double kInputBasis[] = {
    0x1.a3d8513e3289fp-15, -0x1.e167cdbbae189p-23, 0x1.482a5ec14ee27p-7, -0x1.1a12cb1bcd657p-14,
    0x1.6607ccf9a0c05p-25, 0x1.a303b7a3df353p-15, 0x1.a37a9efb9b2aap-17, 0x1.4731462e70fc8p-7,
};
// K (2 × 2, column-major), the arm's mass matrix, kg·m².
inline const double kInputMap[] = {
    0x1.caaaaaaaaaaadp+0, 0x1.9555555555558p-2,
    0x1.955555555555ep-2, 0x1.5555555555556p-2,
};
// x(0) = [q; q̇] (4).
inline const double kState[] = {
    -0x1.720a392c1d953p-1, 0x1.720a392c1d953p+0, 0x1.5555555555554p-2, 0x0p+0,
};
// The targets t(1..20) (4 × 20, column-major).
inline const double kTargets[] = {
    -0x1.7056f838c9c13p-1, 0x1.720bdfea0b999p+0, 0x1.52bfd5b0d883ap-2, 0x1.4a438b3ab6b8p-8,
    -0x1.6ea70730c1683p-1, 0x1.7210d416f3b2dp+0, 0x1.50287906873a2p-2, 0x1.4a3e83056316p-7,
    -0x1.6cfa6869cce2ep-1, 0x1.7219158c31accp+0, 0x1.4d8f5354d28ffp-2, 0x1.ef5130a75a4fp-7,
    -0x1.6b511e202d878p-1, 0x1.7224a40964011p+0, 0x1.4af4787fce359p-2, 0x1.4a2a641dbdedp-6,
    -0x1.69ab2a76c110cp-1, 0x1.72337f3474107p+0, 0x1.4857fc4e9c34cp-2, 0x1.9ca222b377164p-6,
    -0x1.68088f77284f8p-1, 0x1.7245a699a19fdp+0, 0x1.45b9f268d96ffp-2, 0x1.ef0d532f8af44p-6,
    -0x1.66694f11f1293p-1, 0x1.725b19ab9199fp+0, 0x1.431a6e540bba6p-2, 0x1.20b4bb230407p-5,
    -0x1.64cd6b1ec3de5p-1, 0x1.7273d7c3600c1p+0, 0x1.407983711257ap-2, 0x1.49da074a880f4p-5,
    -0x1.6334e55c93953p-1, 0x1.728fe020b55b1p+0, 0x1.3dd744f999b72p-2, 0x1.72f5507a772f6p-5,
    -0x1.619fbf71d226ep-1, 0x1.72af31e9dea9p+0, 0x1.3b33c5fd9336p-2, 0x1.9c055a63b9d28p-5,
    -0x1.600dfaeca724fp-1, 0x1.72d1cc2be9632p+0, 0x1.388f1960b1b35p-2, 0x1.c508ea233f2a2p-5,
    -0x1.5e7f99432a152p-1, 0x1.72f7addac1ef6p+0, 0x1.35e951d7ebba3p-2, 0x1.edfec668caecap-5,
    -0x1.5cf49bd39fd79p-1, 0x1.7320d5d1556ecp+0, 0x1.334281e704046p-2, 0x1.0b72dbcea029dp-4,
    -0x1.5b6d03e4bb33p-1, 0x1.734d42d1b68c3p+0, 0x1.309abbde1913dp-2, 0x1.1fde44042f4c5p-4,
    -0x1.59e8d2a5e0789p-1, 0x1.737cf38545471p+0, 0x1.2df211d73c96cp-2, 0x1.344101faf1939p-4,
    -0x1.5868092f6c3b5p-1, 0x1.73afe67cd9b3ep+0, 0x1.2b4895b4134b4p-2, 0x1.489a7ced03385p-4,
    -0x1.56eaa882fd079p-1, 0x1.73e61a30f19c6p+0, 0x1.289e591b7e0d1p-2, 0x1.5cea1d3aa4132p-4,
    -0x1.5570b18bc0174p-1, 0x1.741f8d01e0f9cp+0, 0x1.25f36d774cb3ap-2, 0x1.712f4c7bc0477p-4,
    -0x1.53fa251ec0ee3p-1, 0x1.745c3d3805322p+0, 0x1.2347e3f1fb5ebp-2, 0x1.8569759116512p-4,
    -0x1.528703fb3bd6dp-1, 0x1.749c2903fb0e2p+0, 0x1.209bcd747acb6p-2, 0x1.999804b4f59e1p-4,
};
// The affine term c (4).
inline const double kAffine[] = {
    0x1.1551de4010435p-19, 0x1.0a94cde44fe7bp-19, 0x1.b1b332a6023acp-12, 0x1.9f5b10e4a3856p-12,
};

}  // namespace taylor_arm_horizon_sample
