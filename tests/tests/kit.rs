//! first_order.fmu (packaged by `cargo xtask fmus`) driven through the `fmi` crate's importer:
//! an independent importer checking what fmu-kit exports.

mod common;

use common::{capture_logs, fmu_path, logs};
use fmi::fmi2::Fmi2Error;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _, InstanceCS};
use fmi::traits::{FmiImport as _, FmiInstance, FmiStatus as _};

fn import() -> Fmi2Import {
    fmi::import::from_path(fmu_path("first_order")).expect("the fmi crate imports first_order.fmu")
}

fn vr(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variable_by_name(name)
        .unwrap_or_else(|e| panic!("no variable {name}: {e}"))
        .value_reference
}

struct Vrs {
    t_c: u32,
    y0: u32,
    u: u32,
    y: u32,
    panic_at: u32,
}

fn vrs(import: &Fmi2Import) -> Vrs {
    Vrs {
        t_c: vr(import, "T_c"),
        y0: vr(import, "y0"),
        u: vr(import, "u"),
        y: vr(import, "y"),
        panic_at: vr(import, "debug_panic_at_step"),
    }
}

fn start(inst: &mut InstanceCS, t_c: f64, y0: f64, v: &Vrs) {
    inst.set_real(&[v.t_c, v.y0], &[t_c, y0]).unwrap();
    FmiInstance::enter_initialization_mode(inst, None, 0.0, Some(10.0)).unwrap();
    FmiInstance::exit_initialization_mode(inst).unwrap();
}

fn get_y(inst: &mut InstanceCS, v: &Vrs) -> f64 {
    let mut y = [f64::NAN];
    inst.get_real(&[v.y], &mut y).unwrap();
    y[0]
}

#[test]
fn model_description_is_read_by_the_strict_importer() {
    let imp = import();
    let md = imp.model_description();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.model_name, "first_order");
    assert!(md.guid.starts_with('{') && md.guid.ends_with('}'));
    let cs = md.co_simulation.as_ref().expect("CoSimulation element");
    assert_eq!(cs.model_identifier, "first_order");
    assert_eq!(cs.can_handle_variable_communication_step_size, Some(true));
    assert_eq!(cs.can_get_and_set_fmu_state, Some(true));
    assert_eq!(cs.can_serialize_fmu_state, Some(true));
    let outs = &md.model_structure.outputs.unknowns;
    assert_eq!(outs.len(), 1);
    let y = &md.model_variables.variables[outs[0].index as usize - 1];
    assert_eq!(y.name, "y");
    assert!(
        outs[0].dependencies.is_empty(),
        "y has no direct feedthrough"
    );
}

#[test]
fn closed_form_to_1e_12() {
    let imp = import();
    let v = vrs(&imp);
    let mut a = imp.instantiate_cs("closed_form", false, true).unwrap();
    let (t_c, y0) = (0.7, 0.25);
    start(&mut a, t_c, y0, &v);
    assert_eq!(get_y(&mut a, &v), y0);
    // u piecewise constant, variable steps: y(t+h) = u + (y - u) exp(-h/T_c) per step.
    let (mut t, mut y_ref) = (0.0f64, y0);
    for k in 0..400 {
        let u = (k as f64 * 0.1).sin();
        let h = 1e-3 * (1 + k % 7) as f64;
        a.set_real(&[v.u], &[u]).unwrap();
        a.do_step(t, h, true).unwrap();
        t += h;
        y_ref = u + (y_ref - u) * (-h / t_c).exp();
        let y = get_y(&mut a, &v);
        assert!(
            (y - y_ref).abs() <= 1e-12,
            "t = {t}: y = {y}, closed form {y_ref}"
        );
    }
    // Constant u over a long run: y = u + (y0 - u) exp(-t/T_c).
    let mut b = imp.instantiate_cs("closed_form_b", false, true).unwrap();
    start(&mut b, t_c, y0, &v);
    b.set_real(&[v.u], &[1.0]).unwrap();
    for n in 0..1000 {
        b.do_step(n as f64 * 0.01, 0.01, true).unwrap();
    }
    let exact = 1.0 + (y0 - 1.0) * (-10.0f64 / t_c).exp();
    let y = get_y(&mut b, &v);
    assert!(
        (y - exact).abs() <= 1e-12,
        "y(10) = {y}, closed form {exact}"
    );
    println!("y(10) = {y:.17}, closed form {exact:.17}");
}

#[test]
fn two_instances_in_one_process_stay_independent() {
    let imp = import();
    let v = vrs(&imp);
    let mut fast = imp.instantiate_cs("fast", false, true).unwrap();
    let mut slow = imp.instantiate_cs("slow", false, true).unwrap();
    start(&mut fast, 0.5, 0.0, &v);
    start(&mut slow, 2.0, 0.0, &v);
    fast.set_real(&[v.u], &[1.0]).unwrap();
    slow.set_real(&[v.u], &[1.0]).unwrap();
    for n in 0..100 {
        let t = n as f64 * 0.01;
        fast.do_step(t, 0.01, true).unwrap();
        slow.do_step(t, 0.01, true).unwrap();
    }
    let (yf, ys) = (get_y(&mut fast, &v), get_y(&mut slow, &v));
    assert!(
        (yf - (1.0 - (-1.0f64 / 0.5).exp())).abs() < 1e-12,
        "fast {yf}"
    );
    assert!(
        (ys - (1.0 - (-1.0f64 / 2.0).exp())).abs() < 1e-12,
        "slow {ys}"
    );
    let mut tc = [0.0];
    fast.get_real(&[v.t_c], &mut tc).unwrap();
    assert_eq!(tc[0], 0.5);
    slow.get_real(&[v.t_c], &mut tc).unwrap();
    assert_eq!(tc[0], 2.0);
}

#[test]
fn out_of_order_calls_get_an_error_and_a_log_line() {
    capture_logs();
    let imp = import();
    let v = vrs(&imp);
    let mut a = imp.instantiate_cs("out_of_order", false, false).unwrap();
    assert!(matches!(a.do_step(0.0, 0.1, true), Err(Fmi2Error::Error)));
    let mut y = [0.0];
    assert!(matches!(a.get_real(&[v.y], &mut y), Err(Fmi2Error::Error)));
    assert!(matches!(
        FmiInstance::exit_initialization_mode(&mut a),
        Err(Fmi2Error::Error)
    ));
    let lines: Vec<String> = logs("out_of_order")
        .into_iter()
        .map(|(_, l, m)| {
            assert_eq!(l, log::Level::Error);
            m
        })
        .collect();
    assert_eq!(
        lines,
        [
            "fmi2DoStep: illegal call in state instantiated",
            "fmi2GetReal: illegal call in state instantiated",
            "fmi2ExitInitializationMode: illegal call in state instantiated",
        ]
    );
    // Bad input after initialisation.
    start(&mut a, 1.0, 0.0, &v);
    assert!(a.set_real(&[v.t_c], &[2.0]).is_err());
    assert!(a.set_real(&[v.u], &[f64::NAN]).is_err());
    assert!(a.set_real(&[v.y], &[1.0]).is_err());
    assert!(a.do_step(0.5, 0.1, true).is_err());
    let lines: Vec<String> = logs("out_of_order")
        .into_iter()
        .skip(3)
        .map(|(_, _, m)| m)
        .collect();
    assert_eq!(
        lines,
        [
            "fmi2SetReal: variable T_c (vr 0) is a fixed parameter and cannot be set after initialization (value 2)",
            "fmi2SetReal: variable u (vr 2): value NaN is not finite",
            "fmi2SetReal: variable y (vr 3) is an output and cannot be set",
            "fmi2DoStep: communication point 0.5 is not the current time 0 of the FMU",
        ]
    );
    for l in &lines {
        println!("logged: {l}");
    }
}

#[test]
fn bad_parameter_fails_initialization_with_a_message() {
    capture_logs();
    let imp = import();
    let v = vrs(&imp);
    let mut a = imp.instantiate_cs("bad_tc", false, false).unwrap();
    a.set_real(&[v.t_c], &[-1.0]).unwrap();
    FmiInstance::enter_initialization_mode(&mut a, None, 0.0, None).unwrap();
    assert!(matches!(
        FmiInstance::exit_initialization_mode(&mut a),
        Err(Fmi2Error::Error)
    ));
    let last = logs("bad_tc").pop().expect("a log line").2;
    assert_eq!(
        last,
        "fmi2ExitInitializationMode: T_c must be > 0 and finite, but was -1"
    );
}

#[test]
fn panic_inside_step_gives_fatal_and_the_process_lives() {
    capture_logs();
    let imp = import();
    let v = vrs(&imp);
    let mut a = imp.instantiate_cs("panicky", false, false).unwrap();
    a.set_integer(&[v.panic_at], &[3]).unwrap();
    start(&mut a, 1.0, 0.0, &v);
    a.do_step(0.0, 0.1, true).unwrap();
    a.do_step(0.1, 0.1, true).unwrap();
    assert!(matches!(a.do_step(0.2, 0.1, true), Err(Fmi2Error::Fatal)));
    let (_, level, msg) = logs("panicky").pop().expect("a log line");
    assert_eq!(level, log::Level::Error);
    assert!(
        msg.starts_with("fmi2DoStep: panic in the FMU: debug_panic_at_step = 3 reached at t = 0.2"),
        "{msg}"
    );
    println!("logged: {msg}");
    // Everything but freeing is refused now; the process is still here.
    let mut y = [0.0];
    assert!(a.get_real(&[v.y], &mut y).is_err());
    drop(a);
    // And a fresh instance of the same library works.
    let mut b = imp.instantiate_cs("after_panic", false, false).unwrap();
    start(&mut b, 1.0, 0.0, &v);
    b.do_step(0.0, 0.1, true).unwrap();
}

#[test]
fn fmu_state_round_trips() {
    let imp = import();
    let v = vrs(&imp);
    let mut a = imp.instantiate_cs("state", false, false).unwrap();
    start(&mut a, 0.3, 1.0, &v);
    a.set_real(&[v.u], &[-1.0]).unwrap();
    a.do_step(0.0, 0.05, true).unwrap();
    let saved = a.get_fmu_state().unwrap();
    let y_saved = get_y(&mut a, &v);
    a.do_step(0.05, 0.05, true).unwrap();
    a.set_real(&[v.u], &[5.0]).unwrap();
    assert_ne!(get_y(&mut a, &v), y_saved);
    a.set_fmu_state(&saved).ok().unwrap();
    assert_eq!(get_y(&mut a, &v).to_bits(), y_saved.to_bits());
    let mut u = [0.0];
    a.get_real(&[v.u], &mut u).unwrap();
    assert_eq!(u[0], -1.0, "inputs are part of the FMU state");

    // Serialized into another instance: both continue bit-identically.
    let bytes = a.serialize_fmu_state(&saved).unwrap();
    let mut b = imp.instantiate_cs("state_copy", false, false).unwrap();
    let restored = b.deserialize_fmu_state(&bytes).unwrap();
    b.set_fmu_state(&restored).ok().unwrap();
    for n in 1..20 {
        let t = n as f64 * 0.05;
        a.do_step(t, 0.05, true).unwrap();
        b.do_step(t, 0.05, true).unwrap();
    }
    assert_eq!(get_y(&mut a, &v).to_bits(), get_y(&mut b, &v).to_bits());
    println!("serialized state: {} bytes", bytes.len());
}

/// Every kind of variable the kit can write, periodic (VendorAnnotations): the strict reader
/// of the `fmi` crate must accept the XML, and see what the table says.
#[test]
fn strict_reader_accepts_every_variable_kind_and_a_periodic_model() {
    use fmu_kit::{ModelInfo, Variability, Variable};
    use std::str::FromStr as _;
    let info = ModelInfo::periodic("every_kind", "all kinds", 1, 120).stop_time(1.0);
    const THETA1: Variable = Variable::real("theta[1]", 3).input().start(0.0).unit("rad");
    let vars = [
        Variable::real("k", 0).tunable().start(2.0).unit("N.m/rad"),
        Variable::integer("n", 1).parameter().start_int(3),
        Variable::boolean("b", 2).parameter().start_bool(true),
        THETA1,
        Variable::integer("mode", 4).input().start_int(0),
        Variable::real("tau[1]", 5)
            .output()
            .variability(Variability::Discrete)
            .depends_on(&[THETA1])
            .unit("N.m"),
        Variable::boolean("valid", 6).output().no_feedthrough(),
        Variable::real("R[1,2]", 7).output(),
        Variable::real("cp", 8).calculated_parameter(),
        Variable::real("l", 9).local(),
        Variable::real("time", 10).independent().unit("s"),
    ];
    let xml = fmu_kit::xml::model_description("every_kind", &info, &vars).unwrap();
    let md = fmi::fmi2::schema::Fmi2ModelDescription::from_str(&xml)
        .unwrap_or_else(|e| panic!("fmi rejects the kit's XML: {e:?}\n{xml}"));
    assert_eq!(md.model_variables.variables.len(), vars.len());
    for (sv, v) in md.model_variables.variables.iter().zip(&vars) {
        assert_eq!(sv.name, v.name());
        assert_eq!(sv.value_reference, v.vr);
    }
    let cs = md.co_simulation.as_ref().unwrap();
    // Periodic models accept any step (they sample on their own clock).
    assert_eq!(cs.can_handle_variable_communication_step_size, Some(true));
    let de = md.default_experiment.as_ref().unwrap();
    assert_eq!(de.step_size, Some(1.0 / 120.0));
    let outs = &md.model_structure.outputs.unknowns;
    assert_eq!(outs.iter().map(|u| u.index).collect::<Vec<_>>(), [6, 7, 8]);
    assert_eq!(outs[0].dependencies, [4]);
    let init: Vec<u32> = md
        .model_structure
        .initial_unknowns
        .unknowns
        .iter()
        .map(|u| u.index)
        .collect();
    assert_eq!(init, [6, 7, 8, 9]);
    // The importer reads the initial unknowns' dependencies: tau[1] on theta[1] (index 4)
    // and on the parameters; R[1,2], declared on nothing, on every known (no attribute).
    let deps = &md.model_structure.initial_unknowns.unknowns[0].dependencies;
    assert!(deps.contains(&4) && deps.len() > 1, "{deps:?}");
    assert!(
        md.model_structure.initial_unknowns.unknowns[2]
            .dependencies
            .is_empty()
    );
}
