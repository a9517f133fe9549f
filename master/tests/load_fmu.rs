//! Loading the kit's real first_order.fmu (built by `cargo xtask fmus`): two instances of one
//! FMU, parameters, stepping, the FMU's error message in a UnitError, and an .ssp archive.

#[path = "load_util.rs"]
mod util;

use std::path::Path;

use mrsim::load::{ParamOverride, load, validate};
use mrsim::system::{Rate, Value};
use mrsim::unit::Status;
use util::*;

fn set_params(l: &mut mrsim::load::Loaded) {
    for (ci, comp) in l.system.components.iter().enumerate() {
        for (port, value) in &comp.parameters {
            let u = &mut l.units[ci];
            match value {
                Value::Real(x) => u.set_real(&[port.vr], &[*x]).expect("set_real"),
                Value::Integer(n) => u.set_integer(&[port.vr], &[*n]).expect("set_integer"),
                Value::Boolean(b) => u.set_boolean(&[port.vr], &[*b]).expect("set_boolean"),
                Value::String(s) => u.set_string(&[port.vr], &[s]).expect("set_string"),
            }
        }
    }
}

fn two_instances_ssd(dir: &Path) -> std::path::PathBuf {
    let fmu = first_order_fmu();
    let src = fmu.to_string_lossy().into_owned();
    let xml = ssd(
        &[("a", &src, &rate("1/100")), ("b", &src, "")],
        &[("a", "y", "b", "u")],
        r#"<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
             <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
               <ssv:Parameter name="a.y0"><ssv:Real value="1"/></ssv:Parameter>
               <ssv:Parameter name="a.T_c"><ssv:Real value="5"/></ssv:Parameter>
             </ssv:Parameters></ssv:ParameterSet>
           </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>"#,
    );
    let p = dir.join("two.ssd");
    std::fs::write(&p, xml).expect("write ssd");
    p
}

#[test]
fn two_instances_step_and_read_y() {
    let dir = tempfile::tempdir().expect("tempdir");
    let ssd_path = two_instances_ssd(dir.path());
    // --param beats the .ssd binding (T_c = 5 there).
    let over: ParamOverride = "a.T_c=2".parse().expect("override");
    let mut l = load(&ssd_path, &[over]).expect("load");
    println!("warnings: {:?}", l.warnings);
    assert_eq!(l.system.components.len(), 2);
    assert_eq!(
        l.system.components[0].rate,
        Rate::Periodic(mrsim::rational::Rational::new(1, 100).expect("1/100"))
    );
    assert_eq!(l.system.components[1].rate, Rate::Continuous);
    assert_eq!(
        l.system.components[0].output_dependencies,
        vec![Some(vec![])]
    );
    assert_eq!(l.system.connections.len(), 1);
    let params = &l.system.components[0].parameters;
    assert!(
        params
            .iter()
            .any(|(p, v)| p.name == "T_c" && *v == Value::Real(2.0)),
        "{params:?}"
    );
    assert!(
        params
            .iter()
            .any(|(p, v)| p.name == "y0" && *v == Value::Real(1.0))
    );
    // Both instances share one extraction of the one FMU file.
    assert!(std::sync::Arc::ptr_eq(
        &l.components[0].fmu,
        &l.components[1].fmu
    ));
    let fmu_dir = l.components[0].fmu.dir().to_path_buf();
    assert!(fmu_dir.is_dir());

    set_params(&mut l);
    for u in &mut l.units {
        u.enter_initialization(0.0, Some(1.0)).expect("enter init");
        u.exit_initialization().expect("exit init");
    }
    let (y_vr, u_vr) = (3, 2);
    let h = 0.01;
    let mut y = [0.0];
    for k in 0..10 {
        let t = k as f64 * h;
        l.units[0].get_real(&[y_vr], &mut y).expect("get y");
        l.units[1].set_real(&[u_vr], &y).expect("set u");
        l.units[0].do_step(t, h).expect("step a");
        l.units[1].do_step(t, h).expect("step b");
    }
    l.units[0].get_real(&[y_vr], &mut y).expect("get y");
    let mut yb = [0.0];
    l.units[1].get_real(&[y_vr], &mut yb).expect("get b.y");
    println!("a.y(0.1) = {}, b.y(0.1) = {}", y[0], yb[0]);
    assert!(
        (y[0] - (-0.1f64 / 2.0).exp()).abs() < 1e-12,
        "a.y = {}",
        y[0]
    );
    assert!(yb[0] > 0.0 && yb[0] < 0.2, "b.y = {}", yb[0]);
    // Length mismatch is an error, not UB.
    let e = l.units[0]
        .get_real(&[y_vr, u_vr], &mut y)
        .expect_err("mismatch");
    assert_eq!(e.status, Status::Import);
    for u in &mut l.units {
        u.terminate().expect("terminate");
    }
    drop(l);
    assert!(!fmu_dir.exists(), "extraction folder removed on drop");
}

#[test]
fn fmu_error_message_reaches_unit_error() {
    let fmu = first_order_fmu();
    // T_c must be > 0: the kit refuses it during initialisation and logs why.
    let mut l = load(&fmu, &["first_order.T_c=-1".parse().expect("override")]).expect("load");
    assert_eq!(l.system.components[0].name, "first_order");
    set_params(&mut l);
    let u = &mut l.units[0];
    let r = u
        .enter_initialization(0.0, None)
        .and_then(|_| u.exit_initialization())
        .and_then(|_| u.do_step(0.0, 0.1));
    let e = r.expect_err("T_c = -1 must fail");
    println!("{e}");
    assert!(matches!(e.status, Status::Error | Status::Discard), "{e:?}");
    assert_eq!(e.component, "first_order");
    assert!(!e.message.contains("logged no message"), "{e}");
    // After fmi2Error, terminate is skipped and drop frees the instance without a crash.
    u.terminate().expect("terminate after error is a no-op");
}

#[test]
fn single_fmu_validate_and_info() {
    let fmu = first_order_fmu();
    let v = validate(&fmu, &[]).expect("validate");
    let c = &v.system.components[0];
    assert_eq!(c.rate, Rate::Continuous);
    assert_eq!(c.inputs[0].name, "u");
    assert_eq!(c.outputs[0].name, "y");
    let md = &v.components[0].fmu.model;
    let tc = &md.variables[md.variable_index("T_c").expect("T_c")];
    assert_eq!(tc.unit.as_deref(), Some("s"));
    assert_eq!(
        v.system.stop_time,
        Some(mrsim::rational::Rational::integer(10))
    );
    let e = validate(&fmu, &["first_order.nope=1".parse().expect("p")]).expect_err("unknown");
    println!("{e}");
    assert!(
        e.to_string()
            .contains("unknown parameter `first_order.nope`")
    );
}

#[test]
fn ssp_archive_with_resources() {
    let dir = tempfile::tempdir().expect("tempdir");
    let fmu_bytes = std::fs::read(first_order_fmu()).expect("read fmu");
    let xml = ssd(
        &[
            (
                "a",
                "resources/first_order.fmu",
                &osp_hint("0.008333333333333333"),
            ),
            ("b", "resources/first_order.fmu", ""),
        ],
        &[("a", "y", "b", "u")],
        "",
    );
    let ssp = dir.path().join("sys.ssp");
    write_zip(
        &ssp,
        &[
            ("SystemStructure.ssd", Entry::File(xml.as_bytes())),
            ("resources/first_order.fmu", Entry::File(&fmu_bytes)),
        ],
    );
    let mut l = load(&ssp, &[]).expect("load ssp");
    assert_eq!(
        l.system.components[0].rate,
        Rate::Periodic(mrsim::rational::Rational::new(1, 120).expect("1/120"))
    );
    for u in &mut l.units {
        u.enter_initialization(0.0, None).expect("init");
        u.exit_initialization().expect("exit");
        u.do_step(0.0, 1.0 / 120.0).expect("step");
    }
    // A source that leaves the archive is refused.
    let bad = ssd(&[("a", "../first_order.fmu", "")], &[], "");
    let ssp2 = dir.path().join("bad.ssp");
    write_zip(
        &ssp2,
        &[("SystemStructure.ssd", Entry::File(bad.as_bytes()))],
    );
    let e = validate(&ssp2, &[]).expect_err("escape");
    println!("{e}");
    assert!(e.to_string().contains("leaves the archive"), "{e}");
}
