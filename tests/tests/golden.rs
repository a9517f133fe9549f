//! The demo's CSV files, byte for byte: `cargo xtask demo`'s runs of robotenis, observers,
//! paddle and pingpong (same stop times,
//! output intervals and signals as xtask/src/demo.rs) through mrsim's CLI, each file's
//! SHA-256 compared with tests/golden/demo_csv.sha256. A change to the kit, an FMU or mrsim
//! that moves one bit of a result fails here; a deliberate change regenerates the file with
//! `DELTA_COSIM_BLESS=1 cargo test -p tests --test golden` and says why in its commit.

mod common;

use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

use sha2::{Digest, Sha256};

/// (system, stop, output interval, signals): the demo's runs.
const RUNS: &[(&str, &str, &str, &str)] = &[
    (
        "robotenis",
        "3",
        "1/2000",
        "delta.P[*],ball.p[*],joint_controller.tau[*],delta.kappa,\
         visual_controller.e_hat[*],planner.v_ref[*],planner.a_m[*],\
         joint_controller.saturated,planner.saturated,delta.singular",
    ),
    (
        "observers",
        "40",
        "1/100",
        "luenberger.e_R,riemannian.e_R,luenberger.omega_hat[*],riemannian.omega_hat[*],\
         body.omega[*]",
    ),
    (
        "paddle",
        "5",
        "1/1000",
        "paddle_controller.e_track_R,paddle_controller.e_track_omega,paddle.omega[*]",
    ),
    (
        "pingpong",
        "1",
        "1/2000",
        "delta.P[*],ball.p[*],ball.v[*],ball.n_impacts,ball.t_impact,ball.r_t,\
         ball.v_contact,joint_controller.tau[*],paddle_controller.e_track_R,\
         hit_controller.phase,hit_controller.no_hit,hit_controller.t_hit,delta.theta[*],\
         joint_controller.theta_d[*]",
    ),
];

fn golden_file() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("golden/demo_csv.sha256")
}

/// Runs one demo system through the CLI and returns the SHA-256 of its CSV, in hex.
fn digest(system: &str, stop: &str, interval: &str, signals: &str) -> String {
    // The .ssp `cargo xtask demo` runs: fmus/systems/<system>.ssd with its FMUs.
    let ssp = common::system_path(system);
    let dir = tempfile::tempdir().expect("temp dir");
    let csv = dir.path().join(format!("{system}.csv"));
    let args = [
        "mrsim",
        "run",
        ssp.to_str().expect("utf-8 path"),
        "--stop",
        stop,
        "--output-interval",
        interval,
        "--signals",
        signals,
        "--out",
        csv.to_str().expect("utf-8 path"),
    ];
    let code = mrsim::cli::main_with_args(args.iter().map(Into::into));
    assert_eq!(code, ExitCode::SUCCESS, "mrsim run {system} failed");
    let bytes = std::fs::read(&csv).expect("the CSV was written");
    Sha256::digest(&bytes)
        .iter()
        .fold(String::new(), |mut s, b| {
            let _ = write!(s, "{b:02x}");
            s
        })
}

#[test]
fn demo_csvs_are_byte_identical_to_the_golden_digests() {
    let got: String = RUNS
        .iter()
        .map(|&(system, stop, interval, signals)| {
            format!(
                "{}  {system}.csv\n",
                digest(system, stop, interval, signals)
            )
        })
        .collect();
    if std::env::var_os("DELTA_COSIM_BLESS").is_some() {
        std::fs::write(golden_file(), &got).expect("write the golden digests");
        return;
    }
    let want = std::fs::read_to_string(golden_file()).expect("tests/golden/demo_csv.sha256");
    assert_eq!(got, want, "a demo CSV changed (digest, file)");
}
