//! fmus/systems/pingpong.ssd end to end (physics.md §9): the ball launched toward the delta
//! robot, the camera and hit_controller at 1/120 s, the planner and joint loop at 0.5 ms, the
//! paddle attitude module at 1 ms and the ball's own impact detection, in mrsim. Against
//! T-H5's pass criteria and reference values, and against the monolithic loop of the same
//! models (`models::pingpong_loop::run_pingpong`, the dynamic model).
//!
//! The co-simulation is recorded every 0.5 ms: the master's events are then the joint and
//! visual ticks, the instants at which the monolithic loop latches the paddle into the ball
//! (§9.3: the ball latches its inputs at every master event). A finer output grid adds events,
//! hence latches, and the impact moves by the latch error (≤ ½|P̈|Δ², physics.md §9.3).

mod common;

use models::ball::{Ball, BallMode, BallParams};
use models::hit_control::Infeasible;
use models::pingpong_loop::{PingPongConfig, PingPongModel, PingPongResult, run_pingpong};
use mrsim::rational::Rational;
use mrsim::recorder::MemoryRecorder;
use mrsim::schedule::Algorithm;
use mrsim::simulate::{SimulateOptions, simulate as cosimulate};
use nalgebra::{Matrix3, Vector3};

/// Landing plane z_L and point p_L (physics.md §9.1).
const P_L: [f64; 3] = [2.00, -0.20, -1.25];

const SIGNALS: &[&str] = &[
    "delta.theta[*]",
    "delta.P[*]",
    "ball.p[*]",
    "ball.v[*]",
    "ball.n_impacts",
    "ball.t_impact",
    "ball.r_t",
    "ball.v_contact",
    "ball.miss",
    "joint_controller.tau[*]",
    "joint_controller.theta_d[*]",
    "paddle.R[*]",
    "paddle.omega[*]",
    "paddle_controller.tau[*]",
    "paddle_controller.e_track_R",
    "hit_controller.phase",
    "hit_controller.no_hit",
    "hit_controller.t_hit",
    "hit_controller.u_cmd[*]",
];

fn run(stop: i64, params: &[&str]) -> MemoryRecorder {
    let options = SimulateOptions {
        stop: Some(Rational::integer(stop)),
        output_interval: Some(Rational::new(1, 2000).expect("interval")),
        algorithm: Algorithm::SampleHold,
        signals: SIGNALS.iter().map(|s| s.to_string()).collect(),
        params: params.iter().map(|p| p.parse().expect("param")).collect(),
    };
    match cosimulate(&common::system_path("pingpong"), &options) {
        Ok(s) => s.results,
        Err(e) => panic!("pingpong: {e:#}"),
    }
}

fn col<'a>(r: &'a MemoryRecorder, name: &str) -> &'a [f64] {
    r.column(name)
        .unwrap_or_else(|| panic!("{name} not recorded"))
}

fn vec3(r: &MemoryRecorder, name: &str, k: usize) -> Vector3<f64> {
    Vector3::from_fn(|i, _| col(r, &format!("{name}[{}]", i + 1))[k])
}

fn mat3(r: &MemoryRecorder, name: &str, k: usize) -> Matrix3<f64> {
    Matrix3::from_fn(|i, j| col(r, &format!("{name}[{},{}]", i + 1, j + 1))[k])
}

fn last(r: &MemoryRecorder, name: &str) -> f64 {
    *col(r, name).last().expect("rows")
}

/// The landing of the recorded flight: the first downward crossing of z_L after the impact,
/// found on the dense output of the §6.1 model from the last row above z_L (physics.md §9.3
/// root), and its horizontal distance from p_L.
fn landing(r: &MemoryRecorder, after: f64) -> Option<(f64, Vector3<f64>, f64)> {
    let z = col(r, "ball.p[3]");
    let k = (1..z.len()).find(|&k| r.time[k] > after && z[k - 1] > P_L[2] && z[k] <= P_L[2])? - 1;
    let t = r.time[k];
    let ball = Ball::new(
        BallMode::Full,
        BallParams::default(),
        t,
        vec3(r, "ball.p", k),
        vec3(r, "ball.v", k),
    )
    .expect("ball");
    let c = ball
        .predict_crossing(t, &Vector3::z(), P_L[2], t + 1e-3)
        .expect("prediction")?;
    let miss = (c.position.xy() - Vector3::from(P_L).xy()).norm();
    Some((c.t, c.position, miss))
}

fn monolithic() -> PingPongResult {
    let config = PingPongConfig {
        model: PingPongModel::Dynamic,
        ..PingPongConfig::default()
    };
    run_pingpong(&config).expect("monolithic loop")
}

/// physics.md §9.5 T-H5 through the FMUs: one impact, |r_t| < 5 mm, landing within 1 cm of
/// p_L, max |θ_d − θ| < 5e-4 rad; and the reference values (t_c = 0.4576801545,
/// |r_t| = 4.3e-6, miss 0.321 mm, max |θ_d − θ| = 1.18e-4) to the tolerances of the model
/// test (models::pingpong_loop::tests::t_h5_full_loop).
#[test]
fn pingpong_hits_the_ball_to_the_landing_point() {
    let r = run(1, &[]);
    let n = r.time.len();
    assert_eq!(n, 2001);
    let impacts = last(&r, "ball.n_impacts");
    let (t_c, r_t, v_c) = (
        last(&r, "ball.t_impact"),
        last(&r, "ball.r_t"),
        last(&r, "ball.v_contact"),
    );
    let (t_land, p_land, miss) = landing(&r, t_c).expect("the ball lands");
    let joint_error = (0..n)
        .map(|k| (vec3(&r, "joint_controller.theta_d", k) - vec3(&r, "delta.theta", k)).amax())
        .fold(0.0, f64::max);
    let k_hit = r.time.iter().rposition(|t| *t <= t_c).expect("row");
    let attitude = col(&r, "paddle_controller.e_track_R")[k_hit];
    println!(
        "pingpong: {impacts} impact at t_c = {t_c:.10} s (ref 0.4576801545), |r_t| = {r_t:.2e} m \
         (ref 4.3e-6), paddle speed at impact |v_c| = {v_c:.6} m/s; landing at t = {t_land:.6} s, \
         ({:.6}, {:.6}), miss {:.4} mm (ref 0.321); max |theta_d - theta| = {joint_error:.3e} rad \
         (ref 1.18e-4); attitude error at the hit {attitude:.2e} rad (ref 1.1e-5)",
        p_land.x,
        p_land.y,
        miss * 1e3
    );
    // Pass criteria.
    assert_eq!(impacts, 1.0, "exactly one impact");
    assert!(r_t < 5e-3);
    assert!(miss < 1e-2);
    assert!(joint_error < 5e-4);
    // Reference values.
    assert!((t_c - 0.4576801545).abs() < 1e-7, "t_c = {t_c}");
    assert!((r_t - 4.3e-6).abs() < 5e-8, "|r_t| = {r_t}");
    assert!((miss - 0.321e-3).abs() < 5e-7, "miss = {miss}");
    assert!((joint_error - 1.18e-4).abs() < 5e-7);
    // e_track_R is the controller's last 1 ms sample before the hit, the ref the error at it.
    assert!(attitude < 1e-4, "attitude error {attitude}");
    assert_eq!(last(&r, "ball.miss"), 0.0, "no crossing without impact");
    assert_eq!(last(&r, "hit_controller.no_hit"), 0.0);
}

/// The same semantics give the same numbers: the ten FMUs in mrsim and the monolithic loop
/// agree at every joint tick of 1 s to 1e-9 on θ, P, the ball, the paddle and both torques,
/// and on the impact and the landing.
#[test]
fn pingpong_cosimulation_equals_the_monolithic_loop() {
    let cosim = run(1, &[]);
    let mono = monolithic();
    assert_eq!(
        cosim.time.len(),
        mono.samples.len(),
        "one row per joint tick"
    );
    let mut worst = [0.0f64; 7];
    for (k, s) in mono.samples.iter().enumerate() {
        assert_eq!(cosim.time[k], s.t, "row {k}: same exact time");
        let d = [
            (vec3(&cosim, "delta.theta", k) - s.theta).amax(),
            (vec3(&cosim, "delta.P", k) - s.platform).amax(),
            (vec3(&cosim, "ball.p", k) - s.ball_p).amax(),
            (vec3(&cosim, "ball.v", k) - s.ball_v).amax(),
            (mat3(&cosim, "paddle.R", k) - s.paddle_attitude).amax()
                + (vec3(&cosim, "paddle.omega", k) - s.paddle_omega).amax(),
            (vec3(&cosim, "joint_controller.tau", k) - s.tau).amax(),
            (vec3(&cosim, "paddle_controller.tau", k) - s.paddle_torque).amax(),
        ];
        for (w, d) in worst.iter_mut().zip(d) {
            *w = w.max(if d.is_nan() { f64::INFINITY } else { d });
        }
    }
    let impacts: Vec<_> = mono.impacts().collect();
    assert_eq!(impacts.len(), 1);
    let c = impacts[0];
    let t_c = last(&cosim, "ball.t_impact");
    let r_t = last(&cosim, "ball.r_t");
    let (t_land, p_land, _) = landing(&cosim, t_c).expect("lands");
    let (t_land_mono, p_land_mono) = mono.landing.expect("the monolithic ball lands");
    let impact = [
        (t_c - c.t).abs(),
        (r_t - c.r_t.norm()).abs(),
        (t_land - t_land_mono).abs(),
        (p_land - p_land_mono).amax(),
    ];
    println!(
        "pingpong: max |cosim - monolithic|: theta {:e} rad, P {:e} m, ball p {:e} m, ball v {:e} m/s, \
         paddle R + omega {:e}, tau {:e} N.m, paddle tau {:e} N.m; t_c {:e} s, |r_t| {:e} m, \
         landing t {:e} s, landing point {:e} m",
        worst[0],
        worst[1],
        worst[2],
        worst[3],
        worst[4],
        worst[5],
        worst[6],
        impact[0],
        impact[1],
        impact[2],
        impact[3]
    );
    assert!(worst.iter().chain(&impact).all(|d| *d < 1e-9));
}

/// A launch that never reaches the workspace (v_0 = (−0.5, 0, 2.6) m/s: the ball falls short
/// of the hit plane x = 0.30 m) is the hit_controller's "no hit" status with its reason,
/// code 1 = no crossing of Π_h, at every tick with an estimate; no plan, no motion, no impact,
/// nothing NaN.
#[test]
fn pingpong_unhittable_launch_reports_no_hit() {
    let r = run(1, &["ball.v0[1]=-0.5", "ball.v0[2]=0"]);
    let no_hit = col(&r, "hit_controller.no_hit");
    let reported: Vec<f64> = no_hit.iter().copied().filter(|c| *c != 0.0).collect();
    let first = no_hit.iter().position(|c| *c != 0.0).expect("reported");
    println!(
        "unhittable launch: no_hit = {} (Infeasible::NoCrossing) from t = {} s in {} rows; phase {}, t_hit {}",
        reported[0],
        r.time[first],
        reported.len(),
        last(&r, "hit_controller.phase"),
        last(&r, "hit_controller.t_hit")
    );
    assert_eq!(f64::from(Infeasible::NoCrossing.code()), 1.0);
    assert!(reported.iter().all(|c| *c == 1.0));
    // From the first estimate (frames 0 and 1 released at ticks 2 and 3); then at every
    // visual tick with an estimate, as in the monolithic loop (held between ticks).
    assert!(r.time[first] <= 3.0 / 120.0 + 1e-12);
    let config = PingPongConfig {
        ball_v0: Vector3::new(-0.5, 0.0, 2.6),
        model: PingPongModel::Dynamic,
        stop_tick: 6000,
        ..PingPongConfig::default()
    };
    let mono = run_pingpong(&config).expect("monolithic loop");
    for (j, code) in no_hit.iter().enumerate() {
        let v = &mono.visual[j * 120 / 2000];
        let want = v.infeasible.as_ref().map_or(0, Infeasible::code);
        assert_eq!(*code, f64::from(want), "row {j} (visual tick {})", v.k);
    }
    assert!(mono.crossings.is_empty());
    assert!(col(&r, "hit_controller.phase").iter().all(|p| *p == 0.0));
    assert!(col(&r, "hit_controller.t_hit").iter().all(|t| *t == -1.0));
    assert!(col(&r, "hit_controller.u_cmd[1]").iter().all(|u| *u == 0.0));
    assert_eq!(last(&r, "ball.n_impacts"), 0.0);
    for (s, c) in r.signals.iter().zip(&r.columns) {
        assert!(c.iter().all(|x| x.is_finite()), "{}", s.name);
    }
}

/// A camera mounting that is not a rotation stops the run at initialisation, named.
#[test]
fn pingpong_refuses_a_camera_mounting_that_is_not_a_rotation() {
    let options = SimulateOptions {
        stop: Some(Rational::new(1, 100).expect("stop")),
        params: vec!["camera.R_WC[1,3]=2".parse().expect("param")],
        ..SimulateOptions::default()
    };
    let said = match cosimulate(&common::system_path("pingpong"), &options) {
        Ok(_) => panic!("R_WC[1,3] = 2 was accepted"),
        Err(e) => format!("{e:#}"),
    };
    println!("{said}");
    assert!(said.contains("R_WC") && said.contains("rotation"), "{said}");
}

/// The shipped form (docs/compatibility.md, "one form for every master"): no annotations
/// inside a component, the OMSimulator and libcosim step annotations, and exactly the
/// connected inputs listed, each fed by one connection.
#[test]
fn pingpong_ssd_has_the_shipped_form() {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../fmus/systems/pingpong.ssd");
    let ssd = std::fs::read_to_string(&path).expect("pingpong.ssd");
    let attr = |line: &str, key: &str| -> String {
        let from = line.find(&format!("{key}=\"")).expect(key) + key.len() + 2;
        line[from..from + line[from..].find('"').expect("quote")].to_string()
    };
    let (mut component, mut inputs, mut fed) = (String::new(), Vec::new(), Vec::new());
    for line in ssd.lines().map(str::trim) {
        if line.starts_with("<ssd:Component ") {
            component = attr(line, "name");
        } else if line.starts_with("</ssd:Component>") {
            component.clear();
        } else if line.starts_with("<ssd:Annotations") {
            assert!(
                component.is_empty(),
                "annotations inside component {component}"
            );
        } else if line.starts_with("<ssd:Connector ") && line.contains("kind=\"input\"") {
            inputs.push(format!("{component}.{}", attr(line, "name")));
        } else if line.starts_with("<ssd:Connection ") {
            fed.push(format!(
                "{}.{}",
                attr(line, "endElement"),
                attr(line, "endConnector")
            ));
        }
    }
    inputs.sort();
    fed.sort();
    assert_eq!(inputs, fed, "listed inputs = connection ends, each once");
    assert_eq!(inputs.len(), 106);
    assert!(ssd.contains("<oms:FixedStepMaster description=\"oms-ma\" stepSize=\"0.0005\"/>"));
    assert!(ssd.contains("<osp:FixedStepAlgorithm baseStepSize=\"0.0005\"/>"));
}
