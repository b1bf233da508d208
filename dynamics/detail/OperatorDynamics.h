// Internal (not installed): the realizations Simbody's forward-dynamics operator needs, and no
// others (issue 20).
//
// System::realize(Stage::Acceleration) on a MultibodySystem realizes four subsystems (the
// system's default one, the global force accumulator, the matter, the forces) through five
// stages, and every SimbodyMatterSubsystem stage re-fetches all its cache entries through
// dynamic_cast (SBStateDigest::fillThroughStage: a third of the arm's instructions). A plant
// whose forces are known data (held inputs, the disturbance, dampers, gravity) needs only the
// matter's kinematics: SimbodyMatterSubsystem::calcAccelerationIgnoringConstraints() checks
// that the *matter* subsystem is at Stage::Dynamics (its Dynamics cache entry), not the System,
// and takes the applied forces as arguments. So: the matter subsystem alone through Time,
// Position, Velocity and Dynamics, and the whole System to Position only when a force element
// needs it there (Force::Gravity's cached body forces check the System's stage).
//
// Measured on a two-link arm evaluation (callgrind, Simbody 3.7, time fixed): realize(Stage::
// Acceleration) 71.4 k instructions and 2 heap allocations; this with the operator 43.0 k and 7
// (the operator's own temporaries: a Vector and Array_s per call); realize(Stage::Dynamics) +
// the operator 62.0 k and 7; the System to Position, the global and matter subsystems by hand
// and the matter's own Stage::Acceleration on forces written into the global force cache 61.1 k
// and 2 (and its udot is readable only through State::updUDot()). The results are bitwise those
// of realize(Stage::Acceleration) at the same forces (the operator is the one realize calls for
// a tree without constraints).
#pragma once

#include <Simbody.h>

namespace dynamics::detail {

// realizeMatter(): the System to Instance (to Position when systemToPosition), then the matter
// subsystem alone through `upTo` (Time..Dynamics). Enough for SimbodyMatterSubsystem's kinematic queries and
// operators (calcM, the residual, station Jacobians, energies), which check the matter's stage.
// realizeMatterThroughDynamics(): what the operator needs.
// Preconditions: the matter subsystem has no constraints and no prescribed motion (the operator
// ignores constraints). Each Subsystem::Guts stage is
// a no-op when the subsystem is already there, so a later System::realize() skips the matter's
// stages and realizes only the other subsystems.
inline void realizeMatter(const SimTK::System& system, const SimTK::SimbodyMatterSubsystem& matter,
                          const SimTK::State& s, SimTK::Stage upTo, bool systemToPosition) {
  // Instance: a fresh copy of a template state may be at Model (a no-op otherwise).
  system.realize(s, systemToPosition ? SimTK::Stage::Position : SimTK::Stage::Instance);
  const SimTK::SubsystemIndex m = matter.getMySubsystemIndex();
  const SimTK::Subsystem::Guts& guts = matter.getSubsystemGuts();
  if (s.getSubsystemStage(m) < SimTK::Stage::Time) guts.realizeSubsystemTime(s);
  if (upTo >= SimTK::Stage::Position && s.getSubsystemStage(m) < SimTK::Stage::Position)
    guts.realizeSubsystemPosition(s);
  if (upTo >= SimTK::Stage::Velocity && s.getSubsystemStage(m) < SimTK::Stage::Velocity)
    guts.realizeSubsystemVelocity(s);
  if (upTo >= SimTK::Stage::Dynamics && s.getSubsystemStage(m) < SimTK::Stage::Dynamics)
    guts.realizeSubsystemDynamics(s);
}

inline void realizeMatterThroughDynamics(const SimTK::System& system,
                                         const SimTK::SimbodyMatterSubsystem& matter,
                                         const SimTK::State& s, bool systemToPosition) {
  realizeMatter(system, matter, s, SimTK::Stage::Dynamics, systemToPosition);
}

}  // namespace dynamics::detail
