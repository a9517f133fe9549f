//! delta_robot.fmu, encoders.fmu and joint_controller.fmu (packaged by `cargo xtask fmus`)
//! driven through the `fmi` crate's importer, against `models` driven directly with the same
//! inputs; FMU state round trips; parameter and step-size errors.

mod common;

use common::{capture_logs, fmu_path, logs};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _, InstanceCS};
use fmi::traits::{FmiImport as _, FmiInstance, FmiStatus as _};
use models::delta::{DeltaParams, DeltaState};
use models::joint_control::{JointController, JointGains};
use models::planner::{Planner, PlannerConfig};
use nalgebra::Vector3;
use std::f64::consts::PI;

const STATIC_HOLD: f64 = -3.1801433541;
const DT: f64 = 0.5e-3;

fn import(name: &str) -> Fmi2Import {
    fmi::import::from_path(fmu_path(name)).unwrap_or_else(|e| panic!("import {name}.fmu: {e}"))
}

fn vr(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variable_by_name(name)
        .unwrap_or_else(|e| panic!("no variable {name}: {e}"))
        .value_reference
}

fn vr3(import: &Fmi2Import, base: &str) -> [u32; 3] {
    [1, 2, 3].map(|i| vr(import, &format!("{base}[{i}]")))
}

fn init(inst: &mut InstanceCS) -> Result<(), fmi::fmi2::Fmi2Error> {
    FmiInstance::enter_initialization_mode(inst, None, 0.0, None)?;
    FmiInstance::exit_initialization_mode(inst).map(|_| ())
}

fn get(inst: &mut InstanceCS, vrs: &[u32]) -> Vec<f64> {
    let mut v = vec![f64::NAN; vrs.len()];
    inst.get_real(vrs, &mut v).unwrap();
    v
}

fn get_bool(inst: &mut InstanceCS, vr: u32) -> bool {
    let mut b = [0];
    inst.get_boolean(&[vr], &mut b).unwrap();
    b[0] != 0
}

fn close(a: &[f64], b: &[f64], tol: f64, what: &str) {
    assert_eq!(a.len(), b.len());
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert!((x - y).abs() <= tol, "{what}[{i}]: FMU {x} vs models {y}");
    }
}

/// The torque sequence: static hold plus a small sinusoid per joint.
fn torque(k: usize) -> [f64; 3] {
    let t = k as f64 * DT;
    [0.0, 1.0, 2.0].map(|i| STATIC_HOLD + 0.3 * (2.0 * PI * (5.0 + 3.0 * i) * t + i).sin())
}

struct Plant {
    tau: [u32; 3],
    f_ext: [u32; 3],
    /// theta, dtheta, P, dP, kappa, energy.
    reals: Vec<u32>,
    singular: u32,
}

fn plant(imp: &Fmi2Import) -> Plant {
    let mut reals = Vec::new();
    for base in ["theta", "dtheta", "P", "dP"] {
        reals.extend(vr3(imp, base));
    }
    reals.extend([vr(imp, "kappa"), vr(imp, "energy")]);
    Plant {
        tau: vr3(imp, "tau"),
        f_ext: vr3(imp, "F_ext"),
        reals,
        singular: vr(imp, "singular"),
    }
}

/// Step `inst` over steps `k0..k1` of the torque sequence, recording the real outputs.
fn drive(inst: &mut InstanceCS, p: &Plant, k0: usize, k1: usize) -> Vec<Vec<f64>> {
    (k0..k1)
        .map(|k| {
            inst.set_real(&p.tau, &torque(k)).unwrap();
            inst.do_step(k as f64 * DT, DT, true).unwrap();
            get(inst, &p.reals)
        })
        .collect()
}

#[test]
fn delta_robot_matches_models_rk4() {
    let imp = import("delta_robot");
    let p = plant(&imp);
    let mut inst = imp.instantiate_cs("plant", false, true).unwrap();
    let force = [0.5, -0.3, 1.0];
    inst.set_real(&p.f_ext, &force).unwrap();
    init(&mut inst).unwrap();

    let delta = DeltaParams::default().validate().unwrap();
    let mut x = DeltaState {
        theta: delta.ik(&delta.params().home).unwrap(),
        dtheta: Vector3::zeros(),
    };
    close(
        &get(&mut inst, &p.reals[..3]),
        x.theta.as_slice(),
        0.0,
        "theta(0)",
    );
    // max_step = 1/6000 s: n = ceil(0.5e-3 * 6000 - 1e-9) = 3 equal sub-steps.
    let n = (DT / (1.0 / 6000.0) - 1e-9).ceil() as usize;
    assert_eq!(n, 3);
    let f = Vector3::from(force);
    for k in 0..200 {
        let out = drive(&mut inst, &p, k, k + 1).remove(0);
        let tau = Vector3::from(torque(k));
        for _ in 0..n {
            x = delta.rk4_step(&x, &tau, &f, DT / n as f64).unwrap();
        }
        let (pos, vel) = delta.platform_motion(&x).unwrap();
        let s = delta.singularity(&x.theta, &pos).unwrap();
        let mut want: Vec<f64> = Vec::new();
        for v in [x.theta, x.dtheta, pos, vel] {
            want.extend(v.iter());
        }
        want.extend([s.kappa, delta.energy(&x).unwrap()]);
        close(&out, &want, 1e-12, &format!("step {k}"));
        assert_eq!(get_bool(&mut inst, p.singular), s.refuses_motion());
    }
    // The motion is not trivial: the sinusoid moved the joints.
    assert!((x.theta - delta.ik(&delta.params().home).unwrap()).amax() > 1e-4);
    // A variable communication step: h = 1.3 ms gives n = ceil(7.8) = 8 sub-steps.
    let h = 1.3e-3;
    inst.do_step(200.0 * DT, h, true).unwrap();
    let tau = Vector3::from(torque(199));
    for _ in 0..8 {
        x = delta.rk4_step(&x, &tau, &f, h / 8.0).unwrap();
    }
    close(
        &get(&mut inst, &p.reals[..6]),
        &[x.theta.as_slice(), x.dtheta.as_slice()].concat(),
        1e-12,
        "h = 1.3 ms",
    );
    FmiInstance::terminate(&mut inst).unwrap();
}

#[test]
fn delta_robot_state_round_trips() {
    let imp = import("delta_robot");
    let p = plant(&imp);
    let mut a = imp.instantiate_cs("state", false, true).unwrap();
    init(&mut a).unwrap();
    drive(&mut a, &p, 0, 20);
    let saved = a.get_fmu_state().unwrap();
    let at_save = get(&mut a, &p.reals);
    let first = drive(&mut a, &p, 20, 60);
    a.set_fmu_state(&saved).ok().unwrap();
    assert_eq!(get(&mut a, &p.reals), at_save);
    let again = drive(&mut a, &p, 20, 60);
    assert_eq!(first, again, "restored state steps bit-identically");

    let bytes = a.serialize_fmu_state(&saved).unwrap();
    let mut b = imp.instantiate_cs("state_copy", false, true).unwrap();
    init(&mut b).unwrap();
    let restored = b.deserialize_fmu_state(&bytes).unwrap();
    b.set_fmu_state(&restored).ok().unwrap();
    assert_eq!(get(&mut b, &p.reals), at_save);
    assert_eq!(
        drive(&mut b, &p, 20, 60),
        first,
        "deserialized copy continues identically"
    );
}

#[test]
fn bad_parameters_fail_at_exit_initialization_mode() {
    capture_logs();
    for (fmu, name, value) in [
        ("delta_robot", "b", -0.8),
        ("delta_robot", "b", 0.0),
        ("delta_robot", "m_p", -1.0),
        ("delta_robot", "b", 0.2), // too short to reach P0 = (0, 0, -0.75)
        ("joint_controller", "b", 0.0),
        ("joint_controller", "m_a", -0.4),
    ] {
        let imp = import(fmu);
        let instance = format!("bad_{fmu}_{name}_{value}");
        let mut inst = imp.instantiate_cs(&instance, false, true).unwrap();
        inst.set_real(&[vr(&imp, name)], &[value]).unwrap();
        FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
        assert!(
            FmiInstance::exit_initialization_mode(&mut inst).is_err(),
            "{fmu}: {name} = {value} must be rejected"
        );
        let said: Vec<String> = logs(&instance).into_iter().map(|l| l.2).collect();
        assert!(
            said.iter()
                .any(|m| m.contains("fmi2ExitInitializationMode")),
            "{fmu} {name} = {value}: {said:?}"
        );
        println!("{fmu} {name} = {value}: {said:?}");
    }
}

#[test]
fn encoders_quantise_and_sample_on_their_own_clock() {
    let imp = import("encoders");
    let (theta, dtheta) = (vr3(&imp, "theta"), vr3(&imp, "dtheta"));
    let (theta_m, dtheta_m) = (vr3(&imp, "theta_m"), vr3(&imp, "dtheta_m"));
    let mut inst = imp.instantiate_cs("enc", false, true).unwrap();
    let counts = 1 << 16;
    inst.set_integer(&[vr(&imp, "counts_per_rev")], &[counts])
        .unwrap();
    init(&mut inst).unwrap();
    let q = 2.0 * PI / f64::from(counts);
    let mut quantised = 0;
    for k in 0..100 {
        let t = k as f64 / 2000.0;
        let th = [0.0, 1.0, 2.0].map(|i| 0.27 + 0.5 * (7.0 * t + i).sin() + 1e-5 * k as f64);
        let dth = [0.0, 1.0, 2.0].map(|i| 3.0 * (11.0 * t + i).cos());
        inst.set_real(&theta, &th).unwrap();
        inst.set_real(&dtheta, &dth).unwrap();
        // Feedthrough: the outputs at t are the inputs just set, quantised.
        let want = th.map(|x| (x / q).round() * q);
        let got = get(&mut inst, &theta_m);
        close(&got, &want, 1e-12, &format!("theta_m at tick {k}"));
        close(&get(&mut inst, &dtheta_m), &dth, 0.0, "dtheta_m");
        quantised += got.iter().zip(&th).filter(|(m, x)| m != x).count();
        assert!(
            got.iter()
                .zip(&th)
                .all(|(m, x)| (m - x).abs() <= q / 2.0 + 1e-15)
        );
        inst.do_step(t, 1.0 / 2000.0, true).unwrap();
    }
    assert!(quantised > 250, "quantisation changed the angles");
    // A 1 ms step (not the period) is accepted: the FMU samples on its own 0.5 ms clock.
    // At 0.051 s tick 102 is due, so the outputs are live: the inputs just set, quantised.
    inst.do_step(0.05, 1e-3, true)
        .expect("a step other than the period is accepted");
    let th = [0.3, 0.4, 0.5];
    inst.set_real(&theta, &th).unwrap();
    let want = th.map(|x| (x / q).round() * q);
    close(&get(&mut inst, &theta_m), &want, 0.0, "theta_m at 0.051 s");
    // Between ticks (0.05125 s) the sample of tick 102 is held whatever the input does.
    inst.do_step(0.051, 2.5e-4, true).unwrap();
    inst.set_real(&theta, &[1.0, 1.0, 1.0]).unwrap();
    close(
        &get(&mut inst, &theta_m),
        &want,
        0.0,
        "theta_m held at 0.05125 s",
    );

    let mut bad = imp.instantiate_cs("enc_bad", false, true).unwrap();
    bad.set_integer(&[vr(&imp, "counts_per_rev")], &[-1])
        .unwrap();
    FmiInstance::enter_initialization_mode(&mut bad, None, 0.0, None).unwrap();
    assert!(FmiInstance::exit_initialization_mode(&mut bad).is_err());
}

#[test]
fn joint_controller_matches_models() {
    let imp = import("joint_controller");
    let seg = |base: &str| vr3(&imp, base);
    let (p_i, v_i, a_m) = (seg("p_i"), seg("v_i"), seg("a_m"));
    let (theta_m, dtheta_m) = (seg("theta_m"), seg("dtheta_m"));
    let mut outs: Vec<u32> = Vec::new();
    for base in ["tau", "P_d", "theta_d"] {
        outs.extend(vr3(&imp, base));
    }
    let (t0, duration, saturated) = (vr(&imp, "t0"), vr(&imp, "duration"), vr(&imp, "saturated"));
    let mut inst = imp.instantiate_cs("ctrl", false, true).unwrap();
    init(&mut inst).unwrap();

    let delta = DeltaParams::default().validate().unwrap();
    let ctrl = JointController::new(JointGains::default()).unwrap();
    let home = delta.params().home;
    let mut planner = Planner::new(PlannerConfig::default(), 0.0, home).unwrap();
    let mut k = 0;
    let mut any_saturated = false;
    for j in 0..120u32 {
        let t = f64::from(j) / 2000.0;
        while 50 * k <= 3 * j {
            let tk = f64::from(k) / 120.0;
            planner
                .update(
                    tk,
                    home + Vector3::new(0.02, -0.01, 0.015) * f64::from(k + 1),
                )
                .unwrap();
            k += 1;
        }
        let s = *planner.segment();
        inst.set_real(&[t0, duration], &[s.t0, s.duration]).unwrap();
        inst.set_real(&p_i, s.p_i.as_slice()).unwrap();
        inst.set_real(&v_i, s.v_i.as_slice()).unwrap();
        inst.set_real(&a_m, s.a_m.as_slice()).unwrap();
        // Measured joints: the reference plus an error, large at tick 60 to saturate.
        let err = if j == 60 {
            0.2
        } else {
            1e-3 * (0.3 * f64::from(j)).sin()
        };
        let theta = delta.ik(&s.eval(t).p).unwrap() + Vector3::new(err, -err, 0.5 * err);
        let dtheta = Vector3::new(0.1, -0.2, 0.05) * (0.1 * f64::from(j)).cos();
        inst.set_real(&theta_m, theta.as_slice()).unwrap();
        inst.set_real(&dtheta_m, dtheta.as_slice()).unwrap();

        let cmd = ctrl.evaluate(&delta, &s, t, &theta, &dtheta).unwrap();
        let mut want: Vec<f64> = Vec::new();
        for v in [cmd.tau, cmd.reference.p, cmd.theta_d] {
            want.extend(v.iter());
        }
        close(&get(&mut inst, &outs), &want, 1e-12, &format!("tick {j}"));
        assert_eq!(
            get_bool(&mut inst, saturated),
            cmd.any_saturated(),
            "tick {j}"
        );
        any_saturated |= cmd.any_saturated();
        inst.do_step(t, 1.0 / 2000.0, true).unwrap();
    }
    assert!(any_saturated, "the large error at tick 60 saturates");
}

#[test]
fn joint_controller_rejects_an_unreachable_reference() {
    capture_logs();
    let imp = import("joint_controller");
    let mut inst = imp.instantiate_cs("ctrl_far", false, true).unwrap();
    init(&mut inst).unwrap();
    let tau = vr3(&imp, "tau");
    // At rest at home with theta_m = IK(home): the static hold torque.
    close(
        &get(&mut inst, &tau),
        &[STATIC_HOLD; 3],
        1e-9,
        "tau at home",
    );
    inst.set_real(&vr3(&imp, "p_i"), &[0.0, 0.0, -0.4]).unwrap();
    let mut v = [0.0; 3];
    assert!(inst.get_real(&tau, &mut v).is_err());
    let said: Vec<String> = logs("ctrl_far").into_iter().map(|l| l.2).collect();
    assert!(said.iter().any(|m| m.contains("P_d")), "{said:?}");
}
