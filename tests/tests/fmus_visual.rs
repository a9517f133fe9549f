//! ball.fmu, camera.fmu, visual_controller.fmu and trajectory_planner.fmu (packaged by
//! `cargo xtask fmus`) driven through the `fmi` crate's importer, against `models` driven
//! directly with the same inputs; the four wired as `models::closed_loop` samples them; noise
//! seeds, FMU state round trips, step-size and parameter errors.

mod common;

use common::{capture_logs, fmu_path, logs};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _, InstanceCS};
use fmi::traits::{FmiImport as _, FmiInstance, FmiStatus as _};
use models::ball::{Ball, BallMode, BallParams, Circle};
use models::camera::{Camera, CameraParams, Frame, NoiseParams};
use models::delta::{Delta, DeltaParams};
use models::planner::{Planner, PlannerConfig};
use models::visual_control::{VcConfig, VcInput, VcOutput, VcStatus, VisualController};
use nalgebra::Vector3;

const T: f64 = 1.0 / 120.0;
const TOL: f64 = 1e-12;

/// One imported FMU and one instance of it, addressed by variable name.
struct Fmu {
    imp: Fmi2Import,
    inst: InstanceCS,
}

impl Fmu {
    fn new(name: &str, instance: &str) -> Fmu {
        let imp: Fmi2Import =
            fmi::import::from_path(fmu_path(name)).unwrap_or_else(|e| panic!("import {name}: {e}"));
        let inst = imp.instantiate_cs(instance, false, true).unwrap();
        Fmu { imp, inst }
    }
    fn vr(&self, name: &str) -> u32 {
        let md = self.imp.model_description();
        md.model_variable_by_name(name)
            .unwrap_or_else(|e| panic!("no variable {name}: {e}"))
            .value_reference
    }
    fn set(&mut self, name: &str, x: f64) {
        let vr = self.vr(name);
        self.inst.set_real(&[vr], &[x]).unwrap();
    }
    fn set3(&mut self, base: &str, x: &Vector3<f64>) {
        (0..3).for_each(|i| self.set(&format!("{base}[{}]", i + 1), x[i]));
    }
    fn set_int(&mut self, name: &str, x: i32) {
        let vr = self.vr(name);
        self.inst.set_integer(&[vr], &[x]).unwrap();
    }
    fn set_bool(&mut self, name: &str, x: bool) {
        let vr = self.vr(name);
        self.inst.set_boolean(&[vr], &[i32::from(x)]).unwrap();
    }
    fn init(&mut self) -> Result<(), fmi::fmi2::Fmi2Error> {
        FmiInstance::enter_initialization_mode(&mut self.inst, None, 0.0, None)?;
        FmiInstance::exit_initialization_mode(&mut self.inst).map(|_| ())
    }
    fn real(&mut self, name: &str) -> f64 {
        let (vr, mut x) = (self.vr(name), [f64::NAN]);
        self.inst.get_real(&[vr], &mut x).unwrap();
        x[0]
    }
    fn get3(&mut self, base: &str) -> Vector3<f64> {
        Vector3::from_fn(|i, _| self.real(&format!("{base}[{}]", i + 1)))
    }
    fn int(&mut self, name: &str) -> i32 {
        let (vr, mut x) = (self.vr(name), [0]);
        self.inst.get_integer(&[vr], &mut x).unwrap();
        x[0]
    }
    fn boolean(&mut self, name: &str) -> bool {
        let (vr, mut x) = (self.vr(name), [0]);
        self.inst.get_boolean(&[vr], &mut x).unwrap();
        x[0] != 0
    }
    fn step(&mut self, t: f64, h: f64) {
        self.inst
            .do_step(t, h, true)
            .unwrap_or_else(|e| panic!("doStep at t = {t}: {e}"));
    }
}

fn close(a: &Vector3<f64>, b: &Vector3<f64>, what: &str) {
    assert!((a - b).amax() <= TOL, "{what}: FMU {a:?} vs models {b:?}");
}

#[test]
fn ball_matches_models_in_every_mode() {
    let (p0, v0) = (Vector3::new(0.1, -0.05, -1.0), Vector3::new(1.0, 0.5, 2.0));
    let spin = Vector3::new(0.0, 40.0, 300.0);
    let params = BallParams {
        k_m: 0.01,
        spin,
        ..BallParams::default()
    };
    let circle = Circle {
        center: Vector3::new(0.0, 0.0, -1.15),
        radius: 0.15,
        angular_rate: 1.0 / 0.15,
        e1: Vector3::x(),
        e2: Vector3::y(),
        phase0: 0.3,
        spin_up: 0.0,
    };
    let modes = [
        BallMode::Full,
        BallMode::ConstantVelocity,
        BallMode::Circle(circle),
        BallMode::Ballistic,
    ];
    for (code, mode) in modes.into_iter().enumerate() {
        let mut f = Fmu::new("ball", &format!("ball_mode_{code}"));
        f.set_int("mode", code as i32);
        f.set3("p0", &p0);
        f.set3("v0", &v0);
        f.set3("spin", &spin);
        f.set("k_M", 0.01);
        f.set("circle_phase", 0.3);
        f.init().unwrap();
        let mut ball = Ball::new(mode, params, 0.0, p0, v0).unwrap();
        let mut ticks = 0u64;
        for k in 0..90 {
            let t = ticks as f64 / 6000.0;
            close(
                &f.get3("p"),
                &ball.position(),
                &format!("mode {code}: p at t = {t}"),
            );
            close(
                &f.get3("v"),
                &ball.velocity(),
                &format!("mode {code}: v at t = {t}"),
            );
            // Continuous: steps of 1/120 s and 1/6000 s mixed.
            let n = if k % 3 == 0 { 1 } else { 50 };
            f.step(t, n as f64 / 6000.0);
            ball.step(t, n as f64 / 6000.0).unwrap();
            ticks += n;
        }
    }
}

/// Platform and ball at visual tick k; at k = 15 the ball is above the lens (invalid frame).
fn scene(k: usize) -> (Vector3<f64>, Vector3<f64>) {
    let s = k as f64;
    let platform = Vector3::new(
        0.02 * (s / 10.0).sin(),
        0.0001 * s,
        -0.75 + 0.01 * (s / 7.0).cos(),
    );
    let cam = CameraParams::default().camera_position(&platform);
    let off = if k == 15 {
        Vector3::new(0.0, 0.0, 0.3)
    } else {
        Vector3::new(0.03 * (s / 5.0).cos(), -0.02, -0.35 - 0.001 * s)
    };
    (platform, cam + off)
}

/// The camera FMU on [`scene`] against `models::camera::Camera::capture` at the same ticks;
/// returns the FMU's (u, v, d) per tick. At k = 12 the state is saved, serialised, and the
/// run continued from the deserialised state in a second instance must match.
fn camera_run(noise: bool, seed: i32, n: usize) -> Vec<[f64; 3]> {
    let start = |name: &str| {
        let mut f = Fmu::new("camera", name);
        f.set_bool("noise", noise);
        f.set_int("seed", seed);
        f.init().unwrap();
        f
    };
    let mut f = start(&format!("camera_{noise}_{seed}"));
    let noise_params = NoiseParams {
        enabled: noise,
        seed: seed as u64,
        ..NoiseParams::default()
    };
    let mut camera = Camera::new(CameraParams {
        noise: noise_params,
        ..CameraParams::default()
    })
    .unwrap();
    let mut out = Vec::new();
    let mut saved = None;
    for k in 0..n {
        let t = k as f64 / 120.0;
        let (platform, ball) = scene(k);
        f.set3("P", &platform);
        f.set3("p_ball", &ball);
        let expected: Option<Frame> = camera.capture(t, &ball, &platform).unwrap();
        let got = [f.real("u"), f.real("v"), f.real("d")];
        let (valid, t_cap, frame) = (f.boolean("valid"), f.real("t_capture"), f.int("frame"));
        match expected {
            None => assert_eq!(
                (got, valid, frame),
                ([0.0; 3], false, -1),
                "no frame yet at k = {k}"
            ),
            Some(e) => {
                let m = e.measurement;
                assert_eq!(got, [m.u, m.v, m.d], "measurement at k = {k}");
                assert_eq!(
                    (valid, t_cap, frame as u64),
                    (m.valid, e.t_capture, e.index),
                    "frame at k = {k}"
                );
                assert_eq!(
                    (frame as usize + 2, valid),
                    (k, k != 17),
                    "latency 2 at k = {k}"
                );
            }
        }
        out.push(got);
        if k == 12 {
            let s = f.inst.get_fmu_state().unwrap();
            saved = Some(f.inst.serialize_fmu_state(&s).unwrap());
        }
        f.step(t, T);
    }
    let mut b = start(&format!("camera_{noise}_{seed}_restored"));
    let s = b.inst.deserialize_fmu_state(&saved.unwrap()).unwrap();
    b.inst.set_fmu_state(&s).ok().unwrap();
    for (k, expected) in out.iter().enumerate().skip(12) {
        let (platform, ball) = scene(k);
        b.set3("P", &platform);
        b.set3("p_ball", &ball);
        assert_eq!(
            [b.real("u"), b.real("v"), b.real("d")],
            *expected,
            "restored camera at k = {k}"
        );
        b.step(k as f64 / 120.0, T);
    }
    out
}

#[test]
fn camera_matches_models_and_noise_is_seeded() {
    let exact = camera_run(false, 1, 40);
    let a = camera_run(true, 7, 40);
    assert_eq!(a, camera_run(true, 7, 40), "same seed, same noise");
    let b = camera_run(true, 8, 40);
    assert!(
        a[2..]
            .iter()
            .zip(&b[2..])
            .all(|(x, y)| x != y || *x == [0.0; 3]),
        "another seed, other noise (except the invalid frame 15, all zeros)"
    );
    let sd = (a[2..]
        .iter()
        .zip(&exact[2..])
        .map(|(x, y)| (x[0] - y[0]).powi(2))
        .sum::<f64>()
        / 38.0)
        .sqrt();
    assert!(
        sd > 0.03 && sd < 0.3,
        "u noise rms {sd} px (sigma_uv = 0.1)"
    );
}

/// The models-only loop of camera, visual controller and planner on a kinematic platform
/// (P = p_ref), the ball at constant velocity, sampled as `models::closed_loop` does.
fn models_loop(n: usize) -> Vec<(VcInput, VcOutput, Vector3<f64>)> {
    let delta = DeltaParams::default().validate().unwrap();
    let cfg = VcConfig::default();
    let (mut camera, mut vc) = (
        Camera::new(cfg.camera).unwrap(),
        VisualController::new(cfg).unwrap(),
    );
    let home = delta.params().home;
    let mut planner = Planner::new(PlannerConfig::default(), 0.0, home).unwrap();
    let p_b0 = cfg.camera.camera_position(&home)
        + cfg.camera.r_wc * cfg.p_star
        + Vector3::new(0.01, -0.005, 0.0);
    let mut ball = Ball::new(
        BallMode::ConstantVelocity,
        BallParams::default(),
        0.0,
        p_b0,
        BALL_V,
    )
    .unwrap();
    (0..n)
        .map(|k| {
            let t = k as f64 / 120.0;
            let r = planner.reference(t);
            let theta = delta.ik(&r.p).unwrap();
            let frame = camera.capture(t, &ball.position(), &r.p).unwrap();
            let input = VcInput {
                t,
                frame,
                theta,
                p_ref: r.p,
                v_ref: r.v,
                v_star: Vector3::zeros(),
            };
            let out = vc.step(&delta, &input).unwrap();
            planner.update(t, out.p_f).unwrap();
            let p_b = ball.position();
            ball.step(t, T).unwrap();
            (input, out, p_b)
        })
        .collect()
}

const BALL_V: Vector3<f64> = Vector3::new(0.3, -0.2, 0.1);

fn check_vc(f: &mut Fmu, e: &VcOutput, k: usize) {
    close(&f.get3("p_f"), &e.p_f, &format!("p_f at k = {k}"));
    close(&f.get3("u_cmd"), &e.u, &format!("u_cmd at k = {k}"));
    close(
        &f.get3("e_hat"),
        &e.e_hat.unwrap_or_default(),
        &format!("e_hat at k = {k}"),
    );
    assert_eq!(
        (f.int("n"), f.int("status")),
        (e.n as i32, e.status.code()),
        "n, status at k = {k}"
    );
    assert_eq!(
        f.boolean("hold"),
        matches!(e.status, VcStatus::Hold(_)),
        "hold at k = {k}"
    );
}

fn set_vc_inputs(f: &mut Fmu, i: &VcInput) {
    let m = i.frame.map(|fr| fr.measurement);
    f.set("u", m.map_or(0.0, |m| m.u));
    f.set("v", m.map_or(0.0, |m| m.v));
    f.set("d", m.map_or(0.0, |m| m.d));
    f.set_bool("valid", m.is_some_and(|m| m.valid));
    f.set("t_capture", i.frame.map_or(0.0, |fr| fr.t_capture));
    f.set3("theta", &i.theta);
    f.set3("p_ref", &i.p_ref);
    f.set3("v_ref", &i.v_ref);
}

#[test]
fn visual_controller_matches_models_and_round_trips() {
    let reference = models_loop(60);
    let statuses: Vec<i32> = reference.iter().map(|(_, o, _)| o.status.code()).collect();
    assert_eq!(
        &statuses[..4],
        &[0, 0, 0, 1],
        "waiting for two frames, then tracking"
    );
    let mut f = Fmu::new("visual_controller", "vc_vs_models");
    f.init().unwrap();
    let mut saved = None;
    for (k, (input, expected, _)) in reference.iter().enumerate() {
        set_vc_inputs(&mut f, input);
        check_vc(&mut f, expected, k);
        if k == 20 {
            let s = f.inst.get_fmu_state().unwrap();
            saved = Some(f.inst.serialize_fmu_state(&s).unwrap());
        }
        f.step(input.t, T);
        // Read before the new inputs are set (FMPy does): no error, the last outputs.
        close(
            &f.get3("p_f"),
            &expected.p_f,
            &format!("p_f read after the step at k = {k}"),
        );
    }
    let mut b = Fmu::new("visual_controller", "vc_restored");
    b.init().unwrap();
    let s = b.inst.deserialize_fmu_state(&saved.unwrap()).unwrap();
    b.inst.set_fmu_state(&s).ok().unwrap();
    for (k, (input, expected, _)) in reference.iter().enumerate().skip(20) {
        set_vc_inputs(&mut b, input);
        check_vc(&mut b, expected, k);
        b.step(input.t, T);
    }
}

#[test]
fn trajectory_planner_matches_models() {
    let p_meas = Vector3::new(0.01, -0.02, -0.7);
    let mut f = Fmu::new("trajectory_planner", "planner_vs_models");
    f.init().unwrap();
    // The master sets P_meas after initialisation, at t_0: the initial reference follows it.
    f.set3("P_meas", &p_meas);
    let mut planner = Planner::new(PlannerConfig::default(), 0.0, p_meas).unwrap();
    let mut saturated = 0;
    for k in 0..40 {
        let t = k as f64 / 120.0;
        // Small steps, then a 5 cm jump at k = 10 that saturates (MAS).
        let p_f = p_meas + Vector3::new(0.002 * k as f64, -0.001, if k >= 10 { 0.05 } else { 0.0 });
        f.set3("p_f", &p_f);
        let r = planner.reference(t);
        close(&f.get3("p_ref"), &r.p, &format!("p_ref at k = {k}"));
        close(&f.get3("v_ref"), &r.v, &format!("v_ref at k = {k}"));
        let planned = *planner.update(t, p_f).unwrap();
        let s = planned.segment;
        assert_eq!(
            (f.real("t0"), f.real("duration")),
            (s.t0, s.duration),
            "timing at k = {k}"
        );
        close(&f.get3("p_i"), &s.p_i, &format!("p_i at k = {k}"));
        close(&f.get3("v_i"), &s.v_i, &format!("v_i at k = {k}"));
        close(&f.get3("a_m"), &s.a_m, &format!("a_m at k = {k}"));
        assert_eq!(
            f.boolean("saturated"),
            planned.any_saturated(),
            "saturated at k = {k}"
        );
        saturated += usize::from(planned.any_saturated());
        f.step(t, T);
    }
    assert!(saturated > 0, "the jump must saturate");
}

/// ball -> camera -> visual_controller -> trajectory_planner, sampled and held as
/// `models::closed_loop` does (platform kinematic on the planner reference), against
/// [`models_loop`].
#[test]
fn four_fmus_wired_reproduce_the_models_loop() {
    let reference = models_loop(60);
    let delta = Delta::new(DeltaParams::default()).unwrap();
    let (mut ball, mut cam, mut vc, mut plan) = (
        Fmu::new("ball", "chain_ball"),
        Fmu::new("camera", "chain_camera"),
        Fmu::new("visual_controller", "chain_vc"),
        Fmu::new("trajectory_planner", "chain_planner"),
    );
    ball.set_int("mode", 1);
    ball.set3("p0", &reference[0].2);
    ball.set3("v0", &BALL_V);
    [&mut ball, &mut cam, &mut vc, &mut plan]
        .into_iter()
        .for_each(|f| f.init().unwrap());
    plan.set3("P_meas", &delta.params().home);
    for (k, (input, expected, p_b)) in reference.iter().enumerate() {
        let t = k as f64 / 120.0;
        // Outputs in feedthrough order: ball, camera (state); planner p_ref (no p_f needed).
        let p_ball = ball.get3("p");
        close(&p_ball, p_b, &format!("ball at k = {k}"));
        let (p_ref, v_ref) = (plan.get3("p_ref"), plan.get3("v_ref"));
        close(&p_ref, &input.p_ref, &format!("p_ref at k = {k}"));
        let theta = delta.ik(&p_ref).unwrap();
        for name in ["u", "v", "d", "t_capture"] {
            let x = cam.real(name);
            vc.set(name, x);
        }
        let valid = cam.boolean("valid");
        vc.set_bool("valid", valid);
        vc.set3("theta", &theta);
        vc.set3("p_ref", &p_ref);
        vc.set3("v_ref", &v_ref);
        check_vc(&mut vc, expected, k);
        let p_f = vc.get3("p_f");
        plan.set3("p_f", &p_f);
        cam.set3("P", &p_ref);
        cam.set3("p_ball", &p_ball);
        [&mut ball, &mut cam, &mut vc, &mut plan]
            .into_iter()
            .for_each(|f| f.step(t, T));
    }
    let last = &reference.last().unwrap().1;
    assert_eq!(last.status, VcStatus::Tracking);
}

#[test]
fn periodic_fmus_reject_another_step_size() {
    capture_logs();
    for name in ["camera", "visual_controller", "trajectory_planner"] {
        let inst = format!("{name}_wrong_step");
        let mut f = Fmu::new(name, &inst);
        f.init().unwrap();
        assert!(
            f.inst.do_step(0.0, 1.0 / 100.0, true).is_err(),
            "{name}: h = 1/100 s accepted"
        );
        let text: Vec<String> = logs(&inst).into_iter().map(|l| l.2).collect();
        assert!(
            text.iter().any(|l| l.contains("differs from the period")),
            "{name}: {text:?}"
        );
        f.step(0.0, T);
    }
}

#[test]
fn bad_parameters_fail_at_exit_initialization() {
    capture_logs();
    let cases: [(&str, &str, f64, &str); 5] = [
        ("camera", "f", 0.0, "parameter f = 0"),
        (
            "camera",
            "ball_radius",
            -0.02,
            "parameter ball_radius = -0.02",
        ),
        ("trajectory_planner", "v_max", 0.0, "v_max"),
        ("visual_controller", "v_max", -1.0, "parameter v_max = -1"),
        ("visual_controller", "f", 0.0, "parameter f = 0"),
    ];
    for (name, var, value, message) in cases {
        let inst = format!("{name}_bad_{var}");
        let mut f = Fmu::new(name, &inst);
        f.set(var, value);
        assert!(f.init().is_err(), "{name}: {var} = {value} accepted");
        let text: Vec<String> = logs(&inst).into_iter().map(|l| l.2).collect();
        assert!(text.iter().any(|l| l.contains(message)), "{name}: {text:?}");
    }
    let mut f = Fmu::new("camera", "camera_bad_latency");
    f.set_int("latency", 0);
    assert!(f.init().is_err(), "latency 0 accepted");
    let mut f = Fmu::new("ball", "ball_bad_mode");
    f.set_int("mode", 4);
    assert!(f.init().is_err(), "mode 4 accepted");
}
