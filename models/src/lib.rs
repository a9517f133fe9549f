//! Physics and control of delta-cosim, written once and used by every FMU.
//!
//! Plain Rust on nalgebra: no FMI, no I/O, no global state. Every equation cites
//! `physics.md` (in `shared/design/`), and the numeric cases of its §8 are tested at
//! the bottom of the module they exercise.
#![warn(missing_docs)]

// SO(3) paddle module (physics.md §4, §11)
pub mod attitude;
pub mod observer;
pub mod optimal_gains;
pub mod rigid_body;
pub mod so3;

// Delta robot (physics.md §2, §3, §10)
pub mod delta;
pub mod tool_regulation;

// Visual servoing loop (physics.md §5, §6, §7)
pub mod ball;
pub mod camera;
pub mod closed_loop;
pub mod joint_control;
pub mod planner;
pub mod visual_control;

// Ping-pong hit (physics.md §9)
pub mod hit;
pub mod hit_control;
pub mod pingpong_loop;
