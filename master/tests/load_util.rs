//! Helpers for the load_* tests: FMU zips and .ssd files written into temp dirs (no binary
//! blobs in the repo). Included by `#[path]`; as a test target of its own it has no tests.
#![allow(dead_code)]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use zip::write::SimpleFileOptions;

/// One zip entry.
pub enum Entry<'a> {
    File(&'a [u8]),
    Dir,
    Symlink(&'a str),
}

/// Writes a zip with these entries (names stored exactly as given).
pub fn write_zip(path: &Path, entries: &[(&str, Entry<'_>)]) {
    let f = std::fs::File::create(path).expect("create zip");
    let mut z = zip::ZipWriter::new(f);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (name, e) in entries {
        match e {
            Entry::File(bytes) => {
                z.start_file(*name, opts).expect("start_file");
                z.write_all(bytes).expect("write");
            }
            Entry::Dir => z.add_directory(*name, opts).expect("dir"),
            Entry::Symlink(target) => z.add_symlink(*name, *target, opts).expect("symlink"),
        }
    }
    z.finish().expect("finish zip");
}

/// A ScalarVariable line.
pub fn var(name: &str, vr: u32, causality: &str, ty: &str) -> String {
    let extra = match causality {
        "parameter" => r#" variability="fixed" initial="exact""#,
        "output" => r#" initial="calculated""#,
        _ => "",
    };
    let start = if causality == "output" {
        String::new()
    } else {
        match ty {
            "Boolean" => r#" start="false""#.into(),
            "String" => r#" start="s""#.into(),
            _ => r#" start="0""#.into(),
        }
    };
    format!(
        r#"<ScalarVariable name="{name}" valueReference="{vr}" causality="{causality}"{extra}><{ty}{start}/></ScalarVariable>"#
    )
}

/// A modelDescription.xml: `cs_attrs` go on CoSimulation, `vars` into ModelVariables,
/// `outputs` into ModelStructure/Outputs, `extra` before ModelVariables.
pub fn md(model: &str, cs_attrs: &str, extra: &str, vars: &[String], outputs: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="{model}" guid="{{00000000-0000-0000-0000-000000000000}}">
  <CoSimulation modelIdentifier="{model}" {cs_attrs}/>
  {extra}
  <ModelVariables>
    {}
  </ModelVariables>
  <ModelStructure><Outputs>{outputs}</Outputs></ModelStructure>
</fmiModelDescription>"#,
        vars.join("\n    ")
    )
}

/// The usual test model: parameter k, input u (Real), output y depending on u.
pub fn md_simple(model: &str) -> String {
    md(
        model,
        r#"canHandleVariableCommunicationStepSize="true""#,
        "",
        &[
            var("k", 0, "parameter", "Real"),
            var("u", 1, "input", "Real"),
            var("y", 2, "output", "Real"),
            var("n", 3, "input", "Integer"),
            var("m", 4, "output", "Integer"),
            var("name", 5, "parameter", "String"),
        ],
        r#"<Unknown index="3" dependencies="2"/><Unknown index="5" dependencies=""/>"#,
    )
}

/// An FMU with this model description and an empty (unloadable) binary: enough for
/// `validate`, which does not load binaries.
pub fn fake_fmu(dir: &Path, file: &str, model_identifier: &str, md_xml: &str) -> PathBuf {
    let p = dir.join(file);
    let bin = format!("binaries/linux64/{model_identifier}.so");
    write_zip(
        &p,
        &[
            ("modelDescription.xml", Entry::File(md_xml.as_bytes())),
            (&bin, Entry::File(b"")),
        ],
    );
    p
}

/// first_order.fmu, packaged (see [`packaged_fmu`]).
pub fn first_order_fmu() -> PathBuf {
    packaged_fmu("first_order")
}

/// An .ssd with these components (name, source, annotations xml) and connections
/// (a, y, b, u) and extra system-level XML (ParameterBindings...).
pub fn ssd(
    components: &[(&str, &str, &str)],
    connections: &[(&str, &str, &str, &str)],
    extra: &str,
) -> String {
    let comps: String = components
        .iter()
        .map(|(n, s, a)| format!(r#"<ssd:Component name="{n}" source="{s}">{a}</ssd:Component>"#))
        .collect();
    let cons: String = connections
        .iter()
        .map(|(a, y, b, u)| {
            format!(r#"<ssd:Connection startElement="{a}" startConnector="{y}" endElement="{b}" endConnector="{u}"/>"#)
        })
        .collect();
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:dc="urn:delta-cosim:ssp:rate"
    xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations" version="1.0" name="sys">
  <ssd:System name="sys">
    <ssd:Elements>{comps}</ssd:Elements>
    <ssd:Connections>{cons}</ssd:Connections>
    {extra}
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1"/>
</ssd:SystemStructureDescription>"#
    )
}

/// `<ssd:Annotations>` with an exact rate.
pub fn rate(period: &str) -> String {
    format!(
        r#"<ssd:Annotations><ssc:Annotation type="org.delta-cosim.rate"><dc:Rate period="{period}"/></ssc:Annotation></ssd:Annotations>"#
    )
}

/// `<ssd:Annotations>` with libcosim's hint.
pub fn osp_hint(value: &str) -> String {
    format!(
        r#"<ssd:Annotations><ssc:Annotation type="com.opensimulationplatform"><osp:StepSizeHint value="{value}"/></ssc:Annotation></ssd:Annotations>"#
    )
}

/// A packaged FMU: built and packaged when missing or stale (in $MRSIM_TEST_FMUS when set,
/// else <target dir>/test-fmus; fmu_packaging::testing), or a panic saying why not.
pub fn packaged_fmu(name: &str) -> PathBuf {
    fmu_packaging::testing::fmu(name)
}

/// Runs the mrsim binary in `dir` with `args`.
pub fn run_mrsim(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mrsim"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the mrsim binary runs")
}

/// `mrsim ARGS` in `dir`.
pub fn mrsim(args: &[&str], dir: &Path) -> Output {
    run_mrsim(dir, args)
}

/// The `mrsim: error: ` lines a run printed.
pub fn error_lines(o: &Output) -> Vec<String> {
    String::from_utf8_lossy(&o.stderr)
        .lines()
        .filter(|l| l.starts_with("mrsim: error: "))
        .map(str::to_string)
        .collect()
}

/// The one error line of a run that failed cleanly (no panic).
pub fn error_line(o: &Output) -> String {
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!err.contains("panicked"), "{err}");
    let lines = error_lines(o);
    assert_eq!(lines.len(), 1, "one error line: {err}");
    lines[0].clone()
}

/// What a run printed on stderr.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}
