//! Delta robot: geometry, kinematics, dynamics (physics.md §2, §3).
