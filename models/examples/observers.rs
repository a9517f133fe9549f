//! Reproduces \[S1\] Figs. 1 and 15 (physics.md §4.7): the seed body (I = diag(2, 2, 8), k_s = 1)
//! with a Luenberger and a Riemannian observer, all stepped together in one RKMK4 scheme
//! (h = 1 ms, 40 s). Writes t, e_R and e_ω of both observers every 10 ms to a CSV file.
//!
//! Usage: `cargo run -p models --example observers [out.csv]` (default `target/observers.csv`).

use models::observer::{Observer, ObserverDynamics, ObserverKind, attitude_error};
use models::rigid_body::{BodyState, RigidBody, SeedReading, StepConfig, integrate_coupled};
use nalgebra::Vector3;
use std::fmt::Write as _;
use std::process::ExitCode;

const STEP: f64 = 1e-3;
const STEPS: usize = 40_000;
/// Steps between CSV rows (10 ms).
const OUTPUT_EVERY: usize = 10;

fn row(out: &mut String, t: f64, s: &[BodyState; 3]) {
    let errors = |estimate: &BodyState| {
        (
            attitude_error(&s[0].attitude, &estimate.attitude),
            (s[0].angular_velocity - estimate.angular_velocity).norm(),
        )
    };
    let (l_r, l_w) = errors(&s[1]);
    let (r_r, r_w) = errors(&s[2]);
    // Writing to a String cannot fail.
    let _ = writeln!(out, "{t:.3},{l_r:.9e},{l_w:.9e},{r_r:.9e},{r_w:.9e}");
}

fn main() -> ExitCode {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "target/observers.csv".to_owned());
    let plant = match RigidBody::seed(1.0) {
        Ok(plant) => plant,
        Err(error) => {
            eprintln!("error: {error}");
            return ExitCode::FAILURE;
        }
    };
    let luenberger = ObserverDynamics::new(plant, ObserverKind::Luenberger);
    let riemannian = ObserverDynamics::new(plant, ObserverKind::Riemannian);
    let estimate0 = Observer::seed_initial_state(SeedReading::Primary);
    let mut states = [
        RigidBody::seed_initial_state(SeedReading::Primary),
        estimate0,
        estimate0,
    ];
    let mut csv =
        String::from("t,e_R_luenberger,e_omega_luenberger,e_R_riemannian,e_omega_riemannian\n");
    row(&mut csv, 0.0, &states);
    let zero = Vector3::zeros();
    integrate_coupled(
        &mut states,
        0.0,
        STEP,
        STEPS,
        StepConfig::default(),
        |_, s| {
            [
                plant.rate(&s[0], &zero),
                luenberger.rate(&s[1], &s[0].attitude, &zero),
                riemannian.rate(&s[2], &s[0].attitude, &zero),
            ]
        },
        |n, t, s| {
            if n % OUTPUT_EVERY == 0 {
                row(&mut csv, t, s);
            }
        },
    );
    let parent = std::path::Path::new(&path)
        .parent()
        .filter(|p| !p.as_os_str().is_empty());
    if let Some(Err(error)) = parent.map(std::fs::create_dir_all) {
        eprintln!("error: cannot create the folder of {path}: {error}");
        return ExitCode::FAILURE;
    }
    if let Err(error) = std::fs::write(&path, csv) {
        eprintln!("error: cannot write {path}: {error}");
        return ExitCode::FAILURE;
    }
    let final_l = attitude_error(&states[0].attitude, &states[1].attitude);
    let final_r = attitude_error(&states[0].attitude, &states[2].attitude);
    println!("wrote {path}: e_R(40) Luenberger {final_l:.5}, Riemannian {final_r:.5}");
    ExitCode::SUCCESS
}
