//! The shipped systems end to end: fmus/systems/*.ssd on the packaged release FMUs, through
//! mrsim's library (`mrsim::simulate`), checked against the physics of the seeds and against
//! the monolithic loop of `models::closed_loop`.

mod common;

use std::path::PathBuf;

use models::ball::{BallMode, Circle};
use models::closed_loop::{ClosedLoopConfig, Sample, TICKS_PER_SECOND, simulate};
use mrsim::rational::Rational;
use mrsim::recorder::MemoryRecorder;
use mrsim::schedule::Algorithm;
use mrsim::simulate::{SimulateOptions, simulate as cosimulate};
use nalgebra::Vector3;

/// fmus/systems/<name>.ssd, packaged with its FMUs as <name>.ssp.
fn system(name: &str) -> PathBuf {
    common::system_path(name)
}

fn run(
    name: &str,
    stop: i64,
    interval: (i64, i64),
    signals: &[&str],
    params: &[&str],
) -> MemoryRecorder {
    let options = SimulateOptions {
        stop: Some(Rational::integer(stop)),
        output_interval: Some(Rational::new(interval.0, interval.1).expect("interval")),
        algorithm: Algorithm::SampleHold,
        signals: signals.iter().map(|s| s.to_string()).collect(),
        params: params.iter().map(|p| p.parse().expect("param")).collect(),
    };
    match cosimulate(&system(name), &options) {
        Ok(s) => s.results,
        Err(e) => panic!("{name}: {e}"),
    }
}

fn col<'a>(r: &'a MemoryRecorder, name: &str) -> &'a [f64] {
    r.column(name)
        .unwrap_or_else(|| panic!("{name} not recorded"))
}

fn vec3(r: &MemoryRecorder, name: &str, k: usize) -> Vector3<f64> {
    Vector3::new(
        col(r, &format!("{name}[1]"))[k],
        col(r, &format!("{name}[2]"))[k],
        col(r, &format!("{name}[3]"))[k],
    )
}

/// The robotenis.ssd configuration as a monolithic loop: the platform starts at rest above
/// the ball's start point, the ball runs on a circle of radius 0.15 m 0.40 m below it,
/// spinning up to 1 m/s over 0.5 s, the camera target is 0.35 m in front of the lens.
fn robotenis_monolithic(stop_s: u64) -> ClosedLoopConfig {
    let mut c = ClosedLoopConfig {
        stop_tick: stop_s * TICKS_PER_SECOND,
        p0: Vector3::new(0.15, 0.0, -0.75),
        ..ClosedLoopConfig::default()
    };
    c.vc.p_star = Vector3::new(0.0, 0.0, 0.35);
    c.ball.mode = BallMode::Circle(Circle {
        center: Vector3::new(0.0, 0.0, -1.15),
        radius: 0.15,
        angular_rate: 1.0 / 0.15,
        e1: Vector3::x(),
        e2: Vector3::y(),
        phase0: 0.0,
        spin_up: 0.5,
    });
    c
}

const ROBOTENIS_SIGNALS: &[&str] = &[
    "delta.theta[*]",
    "delta.P[*]",
    "delta.kappa",
    "delta.singular",
    "ball.p[*]",
    "joint_controller.tau[*]",
    "joint_controller.saturated",
    "planner.v_ref[*]",
    "planner.a_m[*]",
    "visual_controller.n",
];

/// The same semantics give the same numbers: the co-simulation of the seven FMUs and the
/// monolithic loop agree on the joint angles at every joint tick of 3 s to 1e-9 rad.
#[test]
fn robotenis_cosimulation_equals_the_monolithic_loop() {
    let cosim = run("robotenis", 3, (1, 2000), ROBOTENIS_SIGNALS, &[]);
    let mono: Vec<Sample> = simulate(&robotenis_monolithic(3)).expect("monolithic loop");
    assert_eq!(
        cosim.time.len(),
        mono.len(),
        "one row per joint tick in both"
    );
    let mut worst: f64 = 0.0;
    for (k, s) in mono.iter().enumerate() {
        assert_eq!(cosim.time[k], s.t, "row {k}: same exact time");
        let d = (vec3(&cosim, "delta.theta", k) - s.theta).amax();
        worst = worst.max(d);
    }
    println!("max |theta_cosim - theta_monolithic| over 3 s = {worst:e} rad");
    assert!(
        worst < 1e-9,
        "co-simulation and monolithic loop differ by {worst:e} rad"
    );
}

/// Tracking a ball on a circle (radius rho = 0.15 m, speed v = 1 m/s after a 0.5 s spin-up).
///
/// Bound, from physics.md §6.6. With the first-difference velocity estimate and the r = 2
/// frame delay, a ball of constant acceleration a gives |rho_d| = a T (r+1)(1 + lambda T r/2)
/// and a steady error |rho_d|/lambda = a T^2 (r+1)(n + r/2). On the circle a = v^2/rho =
/// 6.67 m/s^2 and its direction turns by omega T = 0.056 rad per frame, so over the few frames
/// of lag it is constant to within 1 %. The §6.5 interface adds one term: the planner reaches
/// the commanded velocity u only at the end of each segment, so the platform moves T(v_i + u)/2
/// instead of T u per frame, a shortfall of a T^2/2 per frame that the loop's static gain 1/n
/// turns into n a T^2/2. Hence e_ss = a T^2 [(r+1)(n + r/2) + n/2] = 3.01 mm for n = 1 (the
/// limits never bind here, so the n selection keeps n = 1). The joint loop (max joint error
/// ~1e-4 rad, ~0.04 mm at the platform) is below that by two orders. The test asserts the
/// steady error (t >= 1 s) within 10 % of e_ss, max and RMS.
#[test]
fn robotenis_tracks_the_circle_within_the_lyapunov_bound() {
    let r = run("robotenis", 3, (1, 2000), ROBOTENIS_SIGNALS, &[]);
    let p_star = Vector3::new(0.0, 0.0, 0.35);
    let camera_offset = Vector3::new(0.0, 0.0, -0.05);
    let r_cw = nalgebra::Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, -1.0));
    let (a, t_v, delay) = (1.0 / 0.15, 1.0 / 120.0, 2.0);
    let n = 1.0;
    let e_ss = a * t_v * t_v * ((delay + 1.0) * (n + delay / 2.0) + n / 2.0);
    let (mut max_e, mut sum2, mut count) = (0.0f64, 0.0, 0);
    for k in 0..r.time.len() {
        let cam = vec3(&r, "delta.P", k) + camera_offset;
        let e = p_star - r_cw * (vec3(&r, "ball.p", k) - cam);
        if r.time[k] >= 1.0 {
            assert_eq!(
                col(&r, "visual_controller.n")[k],
                n,
                "n at t = {}",
                r.time[k]
            );
            max_e = max_e.max(e.norm());
            sum2 += e.norm_squared();
            count += 1;
        }
    }
    let rms = (sum2 / count as f64).sqrt();
    println!("circle: e_ss = {e_ss:e} m; after 1 s max |e| = {max_e:e} m, RMS = {rms:e} m");
    assert!(
        max_e <= 1.1 * e_ss,
        "max |e| = {max_e} m exceeds 1.1 e_ss = {}",
        1.1 * e_ss
    );
    assert!(
        rms >= 0.9 * e_ss,
        "RMS {rms} m is below 0.9 e_ss = {}",
        0.9 * e_ss
    );

    // No torque saturation, no singular flag, planner limits hold.
    assert!(
        col(&r, "joint_controller.saturated")
            .iter()
            .all(|&s| s == 0.0)
    );
    assert!(col(&r, "delta.singular").iter().all(|&s| s == 0.0));
    for k in 0..r.time.len() {
        assert!(vec3(&r, "planner.v_ref", k).amax() <= 4.0 + 1e-12);
        // a(tau) peaks at a_m (physics.md §5, eq. 56).
        assert!(vec3(&r, "planner.a_m", k).amax() <= 20.0 + 1e-12);
    }
}

/// physics.md §8 T-V1/T-V2 in the co-simulation: a ball at constant velocity, noise off,
/// n fixed at 4. With the ideal kinematic camera the error contracts by (1 - 1/n) per frame;
/// through the planner's §6.5 interface the recursion is e(k+1) = e(k) - (e(k) + e(k-1))/2n,
/// whose dominant pole for n = 4 is 0.695194 (T-V2). The co-simulation, with the real plant and
/// joint loop in between, shows that ratio frame after frame once the start-up is over.
#[test]
fn robotenis_constant_velocity_error_contracts() {
    let r = run(
        "robotenis",
        1,
        (1, 120),
        &["delta.P[*]", "ball.p[*]", "visual_controller.n"],
        &[
            "ball.mode=1",
            "ball.p0[1]=0.15",
            "ball.p0[2]=0.0",
            "ball.p0[3]=-1.15",
            "ball.v0[1]=-0.2",
            "ball.v0[2]=0.1",
            "ball.v0[3]=0.05",
            "visual_controller.n_min=4",
            "visual_controller.n_max=4",
        ],
    );
    let p_star = Vector3::new(0.0, 0.0, 0.35);
    let r_cw = nalgebra::Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, -1.0));
    let e: Vec<f64> = (0..r.time.len())
        .map(|k| {
            let cam = vec3(&r, "delta.P", k) + Vector3::new(0.0, 0.0, -0.05);
            (p_star - r_cw * (vec3(&r, "ball.p", k) - cam)).norm()
        })
        .collect();
    assert!(
        col(&r, "visual_controller.n")[20..]
            .iter()
            .all(|&n| n == 4.0)
    );
    let ratios: Vec<f64> = (10..22).map(|k| e[k + 1] / e[k]).collect();
    println!("constant velocity, n = 4: |e(k+1)|/|e(k)| for k = 10..21: {ratios:.4?}");
    for (k, q) in ratios.iter().enumerate() {
        assert!(
            (0.66..0.73).contains(q),
            "frame {}: ratio {q}, expected about 0.695",
            k + 10
        );
    }
    assert!(
        e[e.len() - 1] < 1e-4 * e[10],
        "error did not contract: {} m",
        e[e.len() - 1]
    );
}

/// Seed 000 Figures 1 and 15 through the FMUs: two attitude_controller instances observe the
/// same sampled body; the Riemannian observer converges, the Luenberger one does not.
#[test]
fn observers_reproduce_figures_1_and_15() {
    let r = run(
        "observers",
        40,
        (1, 10),
        &["luenberger.e_R", "riemannian.e_R"],
        &[],
    );
    let idx = |t: f64| {
        r.time
            .iter()
            .position(|&x| (x - t).abs() < 1e-9)
            .expect("sample")
    };
    let luen = col(&r, "luenberger.e_R");
    let riem = col(&r, "riemannian.e_R");
    let (i30, i40) = (idx(30.0), idx(40.0));
    let luen_max = luen[i30..=i40].iter().copied().fold(0.0, f64::max);
    let riem_max = riem[i30..=i40].iter().copied().fold(0.0, f64::max);
    println!(
        "observers: Luenberger max e_R [30,40] = {luen_max:.4}, Riemannian e_R(40) = {:.5}",
        riem[i40]
    );
    assert!(
        luen_max > 0.5,
        "Luenberger should fail (max e_R {luen_max})"
    );
    assert!(
        riem[i40] < 0.02,
        "Riemannian should converge (e_R(40) = {})",
        riem[i40]
    );
    assert!(riem_max < 0.02);
}

/// The paddle module tracks omega_ref(t) with geometric PD + feed-forward beside the robot.
#[test]
fn paddle_tracks_its_reference() {
    let r = run(
        "paddle",
        20,
        (1, 100),
        &["paddle_controller.e_track_R", "joint_controller.saturated"],
        &[],
    );
    let e = col(&r, "paddle_controller.e_track_R");
    println!("paddle: |e_R(20)| = {:e}", e[e.len() - 1]);
    assert!(e[e.len() - 1] < 0.02);
}

/// Two runs of the same system give the same numbers, bit for bit.
#[test]
fn runs_are_deterministic() {
    let a = run("robotenis", 1, (1, 120), &["delta.theta[*]"], &[]);
    let b = run("robotenis", 1, (1, 120), &["delta.theta[*]"], &[]);
    assert_eq!(a.columns, b.columns);
}
