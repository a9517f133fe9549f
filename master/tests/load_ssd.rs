//! .ssd resolution and validation against (fake) FMUs, with `validate` (no binary loaded):
//! each validation error names the file and the element; rates and parameters follow the
//! documented precedence.

#[path = "load_util.rs"]
mod util;

use std::path::{Path, PathBuf};

use mrsim::fmu::FmuError;
use mrsim::load::{LoadError, ParamOverride, Validated, validate};
use mrsim::rational::Rational;
use mrsim::system::{Rate, Value};
use util::*;

struct Fixture {
    dir: tempfile::TempDir,
}

impl Fixture {
    fn new() -> Self {
        let dir = tempfile::tempdir().expect("tmp");
        fake_fmu(dir.path(), "m.fmu", "m", &md_simple("m"));
        // Fixed-step FMU with a float step size only.
        let fixed = md(
            "p",
            r#"canHandleVariableCommunicationStepSize="false""#,
            r#"<DefaultExperiment stepSize="0.0005"/>"#,
            &[var("u", 1, "input", "Real"), var("y", 2, "output", "Real")],
            r#"<Unknown index="2"/>"#,
        );
        fake_fmu(dir.path(), "p.fmu", "p", &fixed);
        let nostep = md(
            "q",
            r#"canHandleVariableCommunicationStepSize="false""#,
            "",
            &[var("u", 1, "input", "Real")],
            "",
        );
        fake_fmu(dir.path(), "q.fmu", "q", &nostep);
        Self { dir }
    }

    fn write(&self, name: &str, xml: &str) -> PathBuf {
        let p = self.dir.path().join(name);
        std::fs::write(&p, xml).expect("write");
        p
    }

    fn check(&self, xml: &str, over: &[&str]) -> Result<Validated, LoadError> {
        let p = self.write("sys.ssd", xml);
        let over: Vec<ParamOverride> = over.iter().map(|o| o.parse().expect("override")).collect();
        validate(&p, &over)
    }

    fn fails(&self, xml: &str, over: &[&str], expect: &str) -> LoadError {
        let e = self.check(xml, over).expect_err(expect);
        println!("{e}");
        let s = e.to_string();
        assert!(s.contains("sys.ssd"), "names the file: {s}");
        assert!(s.contains(expect), "`{s}` should contain `{expect}`");
        e
    }
}

fn path(p: &Path) -> String {
    p.to_string_lossy().into_owned()
}

#[test]
fn resolves_ports_dependencies_rates_parameters() {
    let f = Fixture::new();
    let xml = ssd(
        &[
            ("a", "m.fmu", &rate("1/120")),
            ("b", "m.fmu", &osp_hint("0.008333333333333333")),
            ("c", "p.fmu", ""),
            ("d", "./m.fmu", ""),
        ],
        &[
            ("a", "y", "b", "u"),
            ("b", "m", "a", "n"),
            ("c", "y", "d", "u"),
        ],
        r#"<ssd:ParameterBindings><ssd:ParameterBinding source="params.ssv"/></ssd:ParameterBindings>"#,
    );
    f.write(
        "params.ssv",
        r#"<?xml version="1.0"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="p">
  <ssv:Parameters>
    <ssv:Parameter name="a.k"><ssv:Real value="2.5" unit="s"/></ssv:Parameter>
    <ssv:Parameter name="b.k"><ssv:Integer value="3"/></ssv:Parameter>
    <ssv:Parameter name="a.name"><ssv:String value="hello"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>"#,
    );
    let v = f.check(&xml, &["b.k=4", "d.u=1.5"]).expect("valid");
    println!("{:#?}", v.warnings);
    let s = &v.system;
    let r120 = Rational::new(1, 120).expect("r");
    assert_eq!(s.components[0].rate, Rate::Periodic(r120), "dc:Rate");
    assert_eq!(
        s.components[1].rate,
        Rate::Periodic(r120),
        "osp hint via from_f64"
    );
    assert_eq!(
        s.components[2].rate,
        Rate::Periodic(Rational::new(1, 2000).expect("r")),
        "stepSize"
    );
    assert_eq!(s.components[3].rate, Rate::Continuous);
    assert_eq!(v.components[2].rate_source, "DefaultExperiment stepSize");
    // m: inputs u, n; outputs y (depends on u), m (dependencies="").
    let a = &s.components[0];
    assert_eq!(
        a.inputs.iter().map(|p| p.name.as_str()).collect::<Vec<_>>(),
        ["u", "n"]
    );
    assert_eq!(a.output_dependencies, vec![Some(vec![0]), Some(vec![])]);
    // p: no dependencies attribute = depends on all inputs.
    assert_eq!(s.components[2].output_dependencies, vec![None]);
    assert_eq!(s.connections.len(), 3);
    assert_eq!(s.connections[1].from, (1, 1));
    assert_eq!(s.connections[1].to, (0, 1));
    assert_eq!(s.stop_time, Some(Rational::integer(1)));
    // Parameters: .ssv < --param; Integer value for a Real accepted.
    let pa: Vec<_> = a
        .parameters
        .iter()
        .map(|(p, v)| (p.name.as_str(), v.clone()))
        .collect();
    assert!(pa.contains(&("k", Value::Real(2.5))), "{pa:?}");
    assert!(
        pa.contains(&("name", Value::String("hello".into()))),
        "{pa:?}"
    );
    assert_eq!(s.components[1].parameters[0].1, Value::Real(4.0));
    assert_eq!(
        s.components[3].parameters[0].1,
        Value::Real(1.5),
        "inputs' start can be set"
    );
    // Unconnected inputs warn: a.u, b.n, c.u, d.n (a.n, b.u, d.u are connected).
    assert!(
        v.warnings
            .iter()
            .any(|w| w.contains("`b`: input `n` is not connected")),
        "{:?}",
        v.warnings
    );
    assert!(v.warnings.iter().any(|w| w.contains("`c`: input `u`")));
    assert!(!v.warnings.iter().any(|w| w.contains("`a`: input `n`")));
    assert_eq!(v.warnings.len(), 4);
    // One extraction per distinct file (a, b, d share m.fmu).
    assert!(std::sync::Arc::ptr_eq(
        &v.components[0].fmu,
        &v.components[3].fmu
    ));
}

#[test]
fn inline_parameter_set_on_a_component_and_prefix() {
    let f = Fixture::new();
    let comp = r#"<ssd:ParameterBindings><ssd:ParameterBinding prefix="">
        <ssd:ParameterValues><ssv:ParameterSet version="1.0" name="x"><ssv:Parameters>
          <ssv:Parameter name="k"><ssv:Real value="7"/></ssv:Parameter>
        </ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues>
      </ssd:ParameterBinding></ssd:ParameterBindings>"#;
    let v = f
        .check(&ssd(&[("a", "m.fmu", comp)], &[], ""), &[])
        .expect("valid");
    assert_eq!(v.system.components[0].parameters[0].1, Value::Real(7.0));
    let bad = comp.replace(r#"name="k""#, r#"name="kk""#);
    f.fails(
        &ssd(&[("a", "m.fmu", &bad)], &[], ""),
        &[],
        "unknown parameter `a.kk`",
    );
    let bad = comp.replace(r#"<ssv:Real value="7"/>"#, r#"<ssv:Boolean value="true"/>"#);
    f.fails(
        &ssd(&[("a", "m.fmu", &bad)], &[], ""),
        &[],
        "a Boolean value for a Real variable",
    );
}

#[test]
fn plain_ssp_without_namespace_prefixes_or_annotations() {
    let f = Fixture::new();
    let xml = r#"<?xml version="1.0"?>
<SystemStructureDescription xmlns="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="plain">
  <System name="plain">
    <Elements>
      <Component name="a" source="m.fmu"><Connectors><Connector name="y" kind="output"><Real xmlns="http://ssp-standard.org/SSP1/SystemStructureCommon"/></Connector></Connectors></Component>
      <Component name="b" source="file:m.fmu"/>
    </Elements>
    <Connections><Connection startElement="a" startConnector="y" endElement="b" endConnector="u"/></Connections>
  </System>
</SystemStructureDescription>"#;
    let v = f.check(xml, &[]).expect("plain SSP");
    assert_eq!(v.system.name, "plain");
    assert_eq!(v.system.connections.len(), 1);
    assert_eq!(v.system.stop_time, None);
}

#[test]
fn validation_errors() {
    let f = Fixture::new();
    let two = |cons: &[(&str, &str, &str, &str)]| {
        ssd(&[("a", "m.fmu", ""), ("b", "m.fmu", "")], cons, "")
    };
    let e = f.fails(
        &two(&[("a", "y", "zz", "u")]),
        &[],
        "unknown component `zz`",
    );
    assert!(matches!(e, LoadError::UnknownComponent { .. }));
    assert!(e.to_string().contains("ssd:Connection 1 (a.y -> zz.u)"));
    f.fails(
        &two(&[("a", "nope", "b", "u")]),
        &[],
        "component `a` has no variable `nope`",
    );
    let e = f.fails(&two(&[("a", "u", "b", "u")]), &[], "causality mismatch");
    assert!(e.to_string().contains("`a.u` is input"), "{e}");
    f.fails(&two(&[("a", "y", "b", "y")]), &[], "`b.y` is output");
    f.fails(
        &two(&[("a", "y", "b", "n")]),
        &[],
        "type mismatch: Real output to Integer input",
    );
    let e = f.fails(
        &two(&[("a", "y", "b", "u"), ("b", "y", "b", "u")]),
        &[],
        "input `b.u` already has a source",
    );
    assert!(
        e.to_string().contains("ssd:Connection 1 (a.y -> b.u)"),
        "names the first: {e}"
    );
    f.fails(
        &ssd(&[("a", "m.fmu", &rate("0"))], &[], ""),
        &[],
        "period 0 s (dc:Rate annotation) is not positive",
    );
    f.fails(
        &ssd(&[("a", "m.fmu", &rate("-1/100"))], &[], ""),
        &[],
        "is not positive",
    );
    f.fails(
        &ssd(&[("a", "m.fmu", &rate("fast"))], &[], ""),
        &[],
        "dc:Rate period",
    );
    f.fails(
        &ssd(&[("a", "m.fmu", &osp_hint("-0.1"))], &[], ""),
        &[],
        "osp:StepSizeHint -0.1 is not positive",
    );
    f.fails(
        &ssd(&[("a", "q.fmu", "")], &[], ""),
        &[],
        "declares no DefaultExperiment stepSize",
    );
    let stop = ssd(&[("a", "m.fmu", "")], &[], "").replace(
        r#"startTime="0" stopTime="1""#,
        r#"startTime="2" stopTime="1""#,
    );
    f.fails(&stop, &[], "stop time 1 s is before start time 2 s");
    f.fails(
        &ssd(&[("a", "m.fmu", "")], &[], ""),
        &["a.zz=1"],
        "unknown parameter `a.zz`",
    );
    f.fails(
        &ssd(&[("a", "m.fmu", "")], &[], ""),
        &["x.k=1"],
        "unknown parameter `x.k`",
    );
    f.fails(
        &ssd(&[("a", "m.fmu", "")], &[], ""),
        &["a.k=abc"],
        "`abc` is not a finite real number",
    );
    f.fails(
        &ssd(&[("a", "m.fmu", "")], &[], ""),
        &["a.y=1"],
        "causality is output",
    );
    let sys_con = two(&[]).replace(
        "<ssd:Connections>",
        r#"<ssd:Connections><ssd:Connection startConnector="in" endElement="a" endConnector="u"/>"#,
    );
    f.fails(&sys_con, &[], "system-level connectors are not supported");
    f.fails(
        &ssd(&[("a", "m.fmu", ""), ("a", "m.fmu", "")], &[], ""),
        &[],
        "duplicate component name",
    );
    f.fails(
        &ssd(&[("a", "missing.fmu", "")], &[], ""),
        &[],
        "source `missing.fmu`",
    );
    let conn = r#"<ssd:Connectors><ssd:Connector name="ghost" kind="input"><ssc:Real/></ssd:Connector></ssd:Connectors>"#;
    f.fails(
        &ssd(&[("a", "m.fmu", conn)], &[], ""),
        &[],
        "component `a` has no variable `ghost`",
    );
    let sub = two(&[]).replace(
        "<ssd:Elements>",
        r#"<ssd:Elements><ssd:System name="inner"/>"#,
    );
    f.fails(&sub, &[], "nested systems are not supported");
    f.fails("<ssd:SystemStructureDescription", &[], "malformed XML");
    let bad: Result<ParamOverride, _> = "novalue".parse();
    assert!(bad.is_err());
}

#[test]
fn only_once_per_process() {
    let f = Fixture::new();
    let once = md_simple("o").replace(
        r#"canHandleVariableCommunicationStepSize="true""#,
        r#"canHandleVariableCommunicationStepSize="true" canBeInstantiatedOnlyOncePerProcess="true""#,
    );
    fake_fmu(f.dir.path(), "o.fmu", "o", &once);
    f.check(&ssd(&[("a", "o.fmu", "")], &[], ""), &[])
        .expect("one instance is fine");
    f.fails(
        &ssd(&[("a", "o.fmu", ""), ("b", "o.fmu", "")], &[], ""),
        &[],
        "canBeInstantiatedOnlyOncePerProcess",
    );
}

#[test]
fn missing_binary_and_unloadable_binary() {
    let f = Fixture::new();
    let p = f.dir.path().join("nobin.fmu");
    write_zip(
        &p,
        &[(
            "modelDescription.xml",
            Entry::File(md_simple("nobin").as_bytes()),
        )],
    );
    let e = validate(&p, &[]).expect_err("no binary");
    println!("{e}");
    assert!(
        e.to_string()
            .contains("binaries/linux64/nobin.so is missing"),
        "{e}"
    );
    // The fake FMU's binary is an empty file: validate passes, load fails naming it.
    let m = f.dir.path().join("m.fmu");
    validate(&m, &[]).expect("validate does not load binaries");
    let e = mrsim::load::load(&m, &[]).expect_err("empty .so");
    println!("{e}");
    assert!(
        matches!(e, LoadError::Fmu(FmuError::Library { .. })),
        "{e:?}"
    );
    assert!(e.to_string().contains("m.so"));
    let _ = path(&m);
}
