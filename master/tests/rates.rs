//! A component's rate and the parameter that sets its FMU's period (issue 14, item 6): the
//! built `mrsim` binary on systems written here beside a copy of the packaged camera.fmu
//! (`cargo xtask fmus`), whose modelDescription.xml says
//! `<Tool name="delta-cosim"><Rate period="1/120" ... parameter="period"/>`; and, without any
//! binary, `mrsim validate` on fake FMUs whose annotation names a parameter that is not there.

#[path = "load_util.rs"]
mod util;

use std::path::{Path, PathBuf};

use util::{fake_fmu, md, osp_hint, packaged_fmu, rate, run_mrsim, var};

/// A fresh folder with camera.fmu and `camera.ssd`: one component `camera` with these
/// annotations and ParameterBindings.
fn camera_system(annotations: &str, bindings: &str) -> (tempfile::TempDir, PathBuf) {
    let d = tempfile::tempdir().expect("tmp");
    let fmu = packaged_fmu("camera");
    let mut zip =
        zip::ZipArchive::new(std::fs::File::open(&fmu).expect("camera.fmu")).expect("zip");
    let mut md = String::new();
    std::io::Read::read_to_string(
        &mut zip
            .by_name("modelDescription.xml")
            .expect("modelDescription.xml"),
        &mut md,
    )
    .expect("utf-8");
    assert!(
        md.contains(r#"parameter="period""#),
        "{} does not name its period parameter in its delta-cosim vendor annotation: \
         rebuild it with `cargo xtask fmus`",
        fmu.display()
    );
    std::fs::copy(&fmu, d.path().join("camera.fmu")).expect("copy");
    let ssd = format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="cam"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:dc="urn:delta-cosim:ssp:rate"
    xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations">
  <ssd:System name="cam">
    <ssd:Elements>
      <ssd:Component name="camera" source="camera.fmu">{bindings}{annotations}</ssd:Component>
    </ssd:Elements>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="0.2"/>
</ssd:SystemStructureDescription>
"#
    );
    let p = d.path().join("camera.ssd");
    std::fs::write(&p, ssd).expect("ssd");
    (d, p)
}

/// `<ssd:ParameterBindings>` setting camera's period (s).
fn period_binding(seconds: &str) -> String {
    format!(
        r#"<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
             <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
               <ssv:Parameter name="period"><ssv:Real value="{seconds}"/></ssv:Parameter>
             </ssv:Parameters></ssv:ParameterSet>
           </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>"#
    )
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// The `camera:` line of `mrsim info`.
fn camera_line(info: &str) -> &str {
    info.lines()
        .find(|l| l.trim_start().starts_with("camera: "))
        .unwrap_or_else(|| panic!("no camera line in {info}"))
}

/// `mrsim info` with these arguments: the camera line and the schedule's first event lines.
fn info(dir: &Path, ssd: &Path, extra: &[&str]) -> String {
    let mut args = vec!["info", ssd.to_str().expect("utf-8")];
    args.extend(extra);
    let o = run_mrsim(dir, &args);
    assert!(o.status.success(), "{args:?}: {}", text(&o.stderr));
    text(&o.stdout)
}

#[test]
fn the_period_parameter_sets_the_scheduled_rate() {
    let (d, ssd) = camera_system("", "");
    // Its start value: 1/120 s.
    let out = info(d.path(), &ssd, &[]);
    let line = camera_line(&out);
    assert!(
        line.contains("periodic, period 1/120 s")
            && line.contains("from parameter `period` (its start value in camera.fmu)"),
        "{line}"
    );
    // --param camera.period=0.008 (a decimal) or =1/125 (a fraction): 1/125 s.
    for value in ["0.008", "1/125"] {
        let param = format!("camera.period={value}");
        let out = info(d.path(), &ssd, &["--param", &param]);
        let line = camera_line(&out);
        assert!(
            line.contains("periodic, period 1/125 s = 0.008 s")
                && line.contains(&format!("from parameter `period` (--param {param})")),
            "{line}"
        );
        assert!(out.contains("tick: 1/125 s = 0.008 s"), "{out}");
        assert!(out.contains("hyperperiod: 1/125 s = 0.008 s"), "{out}");
    }
    // An .ssd binding sets it too, and --param wins over it.
    let (d, ssd) = camera_system("", &period_binding("0.01"));
    let line = info(d.path(), &ssd, &[]);
    assert!(
        camera_line(&line).contains("period 1/100 s = 0.01 s (from parameter `period` (ssd:"),
        "{line}"
    );
    let out = info(d.path(), &ssd, &["--param", "camera.period=1/125"]);
    assert!(camera_line(&out).contains("period 1/125 s"), "{out}");

    // The run: rows every 8 ms, and the FMU's own frames 8 ms apart (t_capture = frame * T).
    let o = run_mrsim(
        d.path(),
        &[
            "run",
            ssd.to_str().expect("utf-8"),
            "--param",
            "camera.period=0.008",
            "--signals",
            "camera.frame,camera.t_capture",
            "--out",
            "out.csv",
        ],
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    let csv = std::fs::read_to_string(d.path().join("out.csv")).expect("csv");
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().expect("number")).collect())
        .collect();
    // 0 .. 0.2 s on the grid of 1/125 s.
    assert_eq!(rows.len(), 26, "{csv}");
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r[0], k as f64 / 125.0, "row {k}");
    }
    assert!(
        rows.iter().any(|r| r[1] >= 5.0),
        "frames were released: {csv}"
    );
    for r in rows.iter().filter(|r| r[1] >= 0.0) {
        assert!(
            (r[2] - r[1] * 0.008).abs() < 1e-12,
            "frame {} at {}",
            r[1],
            r[2]
        );
    }
}

#[test]
fn an_explicit_ssd_rate_must_agree_with_the_period_parameter() {
    // Agreeing: accepted, and `mrsim info` says both.
    let (d, ssd) = camera_system(&rate("1/120"), "");
    let out = info(d.path(), &ssd, &[]);
    assert!(
        camera_line(&out).contains(
            "(from dc:Rate annotation, agreeing with parameter `period` (its start value in \
             camera.fmu)"
        ),
        "{out}"
    );
    // Disagreeing: exit 2 before anything runs, from `run` and `validate`, one error line
    // naming the component, the parameter, both values and where each came from.
    let cases = [
        (
            rate("1/120"),
            "dc:Rate annotation",
            "1/120 s = 0.008333333333333333 s",
        ),
        (
            osp_hint("0.008333333333333333"),
            "osp:StepSizeHint",
            "1/120 s = 0.008333333333333333 s",
        ),
    ];
    for (annotation, source, explicit) in cases {
        let (d, ssd) = camera_system(&annotation, "");
        let file = ssd.to_str().expect("utf-8");
        for command in ["run", "validate"] {
            let mut args = vec![command, file, "--param", "camera.period=0.008"];
            if command == "run" {
                args.extend(["--out", "out.csv"]);
            }
            let o = run_mrsim(d.path(), &args);
            let err = text(&o.stderr);
            assert_eq!(o.status.code(), Some(2), "{command}: {err}");
            let errors: Vec<&str> = err
                .lines()
                .filter(|l| l.starts_with("mrsim: error:"))
                .collect();
            let [line] = errors.as_slice() else {
                panic!("{command}: one error line expected: {err}")
            };
            for word in [
                "camera.ssd",
                "component `camera`",
                &format!("the .ssd's {source} gives period {explicit}"),
                "parameter `period` (--param camera.period=0.008)",
                "to 1/125 s = 0.008 s",
            ] {
                assert!(
                    line.contains(word),
                    "{command}: `{word}` missing from: {line}"
                );
            }
            assert!(
                !d.path().join("out.csv").exists(),
                "{command}: nothing may run"
            );
        }
    }
}

#[test]
fn a_period_parameter_that_is_not_a_positive_finite_period_is_bad_input() {
    let (d, ssd) = camera_system("", "");
    let file = ssd.to_str().expect("utf-8");
    for (value, words) in [
        (
            "-0.008",
            &["`period` = -0.008 s", "not a positive finite"][..],
        ),
        ("0", &["`period` = 0 s", "not a positive finite"][..]),
        (
            "-1/125",
            &["`period` = -0.008 s", "not a positive finite"][..],
        ),
        (
            "1e-300",
            &["`period` = 1e-300 s", "write it as a fraction"][..],
        ),
    ] {
        let param = format!("camera.period={value}");
        for command in ["run", "validate"] {
            let o = run_mrsim(d.path(), &[command, file, "--param", &param]);
            let err = text(&o.stderr);
            assert_eq!(o.status.code(), Some(2), "{param}: {err}");
            let line = err
                .lines()
                .find(|l| l.starts_with("mrsim: error:"))
                .unwrap_or_else(|| panic!("no error line: {err}"));
            for w in words
                .iter()
                .chain(&["component `camera`", &format!("--param {param}")])
            {
                assert!(line.contains(w), "`{w}` missing from: {line}");
            }
        }
    }
}

#[test]
fn the_annotation_must_name_a_real_parameter() {
    let d = tempfile::tempdir().expect("tmp");
    for (attr, what) in [
        ("nope", "no such variable"),
        ("n", "an Integer parameter"),
        ("u", "an input"),
    ] {
        let annotation = format!(
            r#"<VendorAnnotations><Tool name="delta-cosim"><Rate period="1/100" parameter="{attr}"/></Tool></VendorAnnotations>"#
        );
        let xml = md(
            "m",
            r#"canHandleVariableCommunicationStepSize="true""#,
            &annotation,
            &[
                var("period", 0, "parameter", "Real"),
                var("u", 1, "input", "Real"),
                var("n", 2, "parameter", "Integer"),
            ],
            "",
        );
        let fmu = fake_fmu(d.path(), "m.fmu", "m", &xml);
        let o = run_mrsim(d.path(), &["validate", fmu.to_str().expect("utf-8")]);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{what}: {err}");
        assert!(
            err.contains(&format!(
                "m.fmu/modelDescription.xml: VendorAnnotations/Tool[@name=\"delta-cosim\"]: \
                 parameter=\"{attr}\" does not name a Real variable with causality=\"parameter\""
            )),
            "{what}: {err}"
        );
    }
    // A Real parameter: its start value (0 in this fake) is the period, and 0 is refused.
    let annotation = r#"<VendorAnnotations><Tool name="delta-cosim"><Rate period="1/100" parameter="period"/></Tool></VendorAnnotations>"#;
    let xml = md(
        "m",
        r#"canHandleVariableCommunicationStepSize="true""#,
        annotation,
        &[var("period", 0, "parameter", "Real")],
        "",
    );
    let fmu = fake_fmu(d.path(), "p.fmu", "m", &xml);
    let o = run_mrsim(d.path(), &["validate", fmu.to_str().expect("utf-8")]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("component `m`: parameter `period` = 0 s (its start value in p.fmu)"),
        "{err}"
    );
    let o = run_mrsim(
        d.path(),
        &[
            "validate",
            fmu.to_str().expect("utf-8"),
            "--param",
            "m.period=1/250",
        ],
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(
        text(&o.stdout).contains("tick 1/250 s"),
        "{}",
        text(&o.stdout)
    );
}

#[test]
fn a_communication_step_runs_every_component_on_one_grid() {
    let (d, ssd) = camera_system("", "");
    let file = ssd.to_str().expect("utf-8");
    let out = d.path().join("one-step.csv");
    let o = run_mrsim(
        d.path(),
        &[
            "run",
            file,
            "--communication-step",
            "1/2000",
            "--out",
            out.to_str().expect("utf-8"),
        ],
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    // The output interval follows the step (the shortest period): 0.2 s in 400 steps.
    let csv = std::fs::read_to_string(&out).expect("csv");
    assert_eq!(
        csv.lines().count(),
        1 + 401,
        "{}",
        &csv[..200.min(csv.len())]
    );
    for step in ["0", "-1/2000"] {
        let arg = format!("--communication-step={step}");
        let o = run_mrsim(d.path(), &["run", file, &arg]);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{step}: {err}");
        assert!(
            err.contains(&format!("communication step {} s is not positive", step)),
            "{err}"
        );
    }
}
