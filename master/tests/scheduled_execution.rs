//! Issue #22: FMI 3.0 Scheduled Execution in `mrsim run`.
//!
//! - robotenis_se.ssp (the controller chain as ONE Scheduled Execution FMU, robot_controller,
//!   with two model partitions) reproduces robotenis.ssp (the chain of five Co-Simulation
//!   FMUs): every common column equal to 1e-12.
//! - What the FMU refuses (a tick off its clock's grid, partitions out of priority order, an
//!   unknown clock) is one error line and exit 1.

use std::collections::HashMap;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

#[path = "load_util.rs"]
mod util;
use util::{error_line, mrsim};

/// A CSV of `mrsim run`: column name -> values, and the time column.
fn read_csv(path: &Path) -> (Vec<String>, HashMap<String, Vec<f64>>) {
    let text = std::fs::read_to_string(path).expect("read the CSV");
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .expect("a header")
        .split(',')
        .map(|s| s.trim_matches('"').to_string())
        .collect();
    let mut cols: HashMap<String, Vec<f64>> = HashMap::new();
    for line in lines {
        for (name, cell) in header.iter().zip(line.split(',')) {
            let x: f64 = cell.parse().unwrap_or(f64::NAN);
            cols.entry(name.clone()).or_default().push(x);
        }
    }
    (header, cols)
}

/// The Co-Simulation column a Scheduled Execution column stands for: `controller.<c>.<v>` is
/// component c's v in robotenis.ssd; the plant's and the ball's keep their names.
fn cs_name(se: &str) -> String {
    se.strip_prefix("controller.").unwrap_or(se).to_string()
}

#[test]
fn robotenis_se_reproduces_the_co_simulation_chain() {
    let dir = tempfile::tempdir().expect("temp dir");
    let cs = fmu_packaging::testing::system("robotenis");
    let se = fmu_packaging::testing::system("robotenis_se");
    for (ssp, out) in [(&cs, "cs.csv"), (&se, "se.csv")] {
        let o = mrsim(
            &["run", &ssp.to_string_lossy(), "--stop", "3", "--out", out],
            dir.path(),
        );
        assert!(
            o.status.success(),
            "{}: {}",
            ssp.display(),
            String::from_utf8_lossy(&o.stderr)
        );
    }
    let (_, a) = read_csv(&dir.path().join("cs.csv"));
    let (header, b) = read_csv(&dir.path().join("se.csv"));
    // The default output interval is the shortest period: 1/2000 s in both (for the SE
    // FMU its shortest clock, not the gcd of its clocks).
    assert_eq!(a["time"], b["time"], "the same sample times");
    assert_eq!(a["time"].len(), 6001, "0..3 s every 1/2000 s");
    let mut worst = (0.0f64, String::from("(all equal)"));
    let mut compared = Vec::new();
    for name in header.iter().filter(|n| *n != "time") {
        let Some(x) = a.get(&cs_name(name)) else {
            continue;
        };
        compared.push(name.clone());
        for (i, (p, q)) in x.iter().zip(&b[name]).enumerate() {
            let d = if p.is_nan() && q.is_nan() {
                0.0
            } else {
                (p - q).abs()
            };
            let d = if d.is_nan() { f64::INFINITY } else { d };
            if d > worst.0 {
                worst = (
                    d,
                    format!("{name} at t = {} s (CS {p:e}, SE {q:e})", a["time"][i]),
                );
            }
        }
    }
    println!(
        "robotenis_se vs robotenis, mrsim run --stop 3 (every 1/2000 s): {} common columns x {} rows; \
         largest difference {:e} ({})",
        compared.len(),
        a["time"].len(),
        worst.0,
        worst.1
    );
    // The plant, the ball and every controller output of the chain are compared.
    for must in [
        "delta.theta[1]",
        "delta.P[3]",
        "ball.p[1]",
        "controller.joint_controller.tau[1]",
        "controller.planner.a_m[2]",
        "controller.visual_controller.p_f[3]",
        "controller.camera.u",
        "controller.encoders.theta_m[3]",
    ] {
        assert!(compared.iter().any(|c| c == must), "{must} compared");
    }
    assert!(
        worst.0 <= 1e-12,
        "SE differs from CS by {:e}: {}",
        worst.0,
        worst.1
    );
}

/// robot_controller.fmu with its modelDescription.xml changed by `edit`, in `dir`.
fn edited_controller(dir: &Path, edit: impl Fn(&str) -> String) -> PathBuf {
    edited_fmu3(dir, "robot_controller", edit)
}

/// `fmi3/<id>.fmu` with its modelDescription.xml changed by `edit`, in `dir`.
fn edited_fmu3(dir: &Path, id: &str, edit: impl Fn(&str) -> String) -> PathBuf {
    let src = fmu_packaging::testing::fmu3(id);
    let mut zin = zip::ZipArchive::new(std::fs::File::open(&src).expect("open")).expect("zip");
    let out = dir.join(format!("{id}.fmu"));
    let mut zout = zip::ZipWriter::new(std::fs::File::create(&out).expect("create"));
    for i in 0..zin.len() {
        let mut entry = zin.by_index(i).expect("entry");
        let name = entry.name().to_string();
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).expect("read entry");
        if name == "modelDescription.xml" {
            let xml = String::from_utf8(bytes).expect("utf-8");
            let changed = edit(&xml);
            assert_ne!(changed, xml, "the edit changes the description");
            bytes = changed.into_bytes();
        }
        zout.start_file(name, zip::write::SimpleFileOptions::default())
            .expect("start entry");
        zout.write_all(&bytes).expect("write entry");
    }
    zout.finish().expect("finish zip");
    out
}

/// The `<Clock .../>` line named `name` of `xml`.
fn clock_line<'a>(xml: &'a str, name: &str) -> &'a str {
    xml.lines()
        .find(|l| l.contains("<Clock ") && l.contains(&format!("name=\"{name}\"")))
        .unwrap_or_else(|| panic!("clock {name} in the description"))
}

fn run_fails(fmu: &Path, dir: &Path, parts: &[&str]) {
    let o = mrsim(
        &[
            "run",
            &fmu.to_string_lossy(),
            "--stop",
            "0.05",
            "--out",
            "r.csv",
        ],
        dir,
    );
    let line = error_line(&o);
    println!("{line}");
    assert_eq!(o.status.code(), Some(1), "{line}");
    for p in parts {
        assert!(line.contains(p), "`{p}` not in: {line}");
    }
}

#[test]
fn the_controller_alone_runs_with_its_inputs_at_their_start_values() {
    let dir = tempfile::tempdir().expect("temp dir");
    let fmu = fmu_packaging::testing::fmu3("robot_controller");
    let o = mrsim(
        &[
            "run",
            &fmu.to_string_lossy(),
            "--stop",
            "0.05",
            "--out",
            "r.csv",
        ],
        dir.path(),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (_, cols) = read_csv(&dir.path().join("r.csv"));
    // Frames are released at 1/120 s: by 0.05 s frame 6 - r = 4 (latency 2).
    assert_eq!(cols["robot_controller.camera.frame"].last(), Some(&4.0));
}

#[test]
fn a_tick_off_the_clocks_grid_is_refused_by_the_fmu() {
    let dir = tempfile::tempdir().expect("temp dir");
    // mrsim is told the joint clock ticks every 1/3000 s; the FMU's ticks are 1/2000 s apart.
    let fmu = edited_controller(dir.path(), |xml| {
        let line = clock_line(xml, "joint_clock");
        let wrong = line
            .replace(
                r#"intervalDecimal="0.0005""#,
                r#"intervalDecimal="0.0003333333333333333""#,
            )
            .replace(r#"resolution="2000""#, r#"resolution="3000""#);
        xml.replace(line, &wrong)
    });
    run_fails(
        &fmu,
        dir.path(),
        &[
            "component `robot_controller`",
            "fmi3ActivateModelPartition",
            "not a tick of clock joint_clock",
            "interval 1/2000 s",
        ],
    );
}

#[test]
fn partitions_activated_out_of_priority_order_are_refused() {
    let dir = tempfile::tempdir().expect("temp dir");
    // The description swaps the priorities, so mrsim runs the joint partition first at t = 0.
    let fmu = edited_controller(dir.path(), |xml| {
        let (v, j) = (
            clock_line(xml, "visual_clock"),
            clock_line(xml, "joint_clock"),
        );
        let v2 = v.replace(r#"priority="0""#, r#"priority="1""#);
        let j2 = j.replace(r#"priority="1""#, r#"priority="0""#);
        xml.replace(v, &v2).replace(j, &j2)
    });
    run_fails(
        &fmu,
        dir.path(),
        &[
            "fmi3ActivateModelPartition",
            "clock visual_clock (priority 0)",
            "after clock joint_clock (priority 1) at the same instant",
        ],
    );
}

#[test]
fn an_unknown_clock_is_refused() {
    let dir = tempfile::tempdir().expect("temp dir");
    // The joint clock's value reference, everywhere, becomes one the binary does not have.
    let fmu = edited_controller(dir.path(), |xml| {
        let line = clock_line(xml, "joint_clock");
        let vr = line
            .split("valueReference=\"")
            .nth(1)
            .and_then(|s| s.split('"').next())
            .expect("a valueReference");
        xml.replace(
            &format!("valueReference=\"{vr}\""),
            "valueReference=\"9999\"",
        )
        .replace(&format!("clocks=\"{vr}\""), "clocks=\"9999\"")
    });
    run_fails(
        &fmu,
        dir.path(),
        &[
            "fmi3ActivateModelPartition",
            "value reference 9999 is not an input clock of this FMU",
        ],
    );
}

/// fmus/systems/robotenis_se.ssd with each component's source an absolute path: the plant
/// from its FMI 3.0 Co-Simulation archive, the ball FMI 2.0, the controller Scheduled
/// Execution: all three interfaces in one system.
fn mixed_ssd(dir: &Path) -> PathBuf {
    let ssd = Path::new(env!("CARGO_MANIFEST_DIR")).join("../fmus/systems/robotenis_se.ssd");
    let text = std::fs::read_to_string(ssd).expect("read robotenis_se.ssd");
    let src = |id: &str| format!("source=\"../../target/fmus/{id}.fmu\"");
    let abs = |p: PathBuf| format!("source=\"{}\"", p.display());
    let text = text
        .replace(
            &src("delta_robot"),
            &abs(fmu_packaging::testing::fmu3("delta_robot")),
        )
        .replace(&src("ball"), &abs(fmu_packaging::testing::fmu("ball")))
        .replace(
            &src("robot_controller"),
            &abs(fmu_packaging::testing::fmu("robot_controller")),
        );
    assert!(
        !text.contains("../../target/fmus/"),
        "every source replaced"
    );
    let out = dir.join("robotenis_mixed.ssd");
    std::fs::write(&out, text).expect("write the .ssd");
    out
}

#[test]
fn scheduled_execution_co_simulation_3_and_2_mix_in_one_system() {
    let dir = tempfile::tempdir().expect("temp dir");
    let ssd = mixed_ssd(dir.path());
    let cs = fmu_packaging::testing::system("robotenis");
    for (file, out) in [(ssd, "mixed.csv"), (cs, "cs.csv")] {
        let o = mrsim(
            &[
                "run",
                &file.to_string_lossy(),
                "--stop",
                "0.5",
                "--output-interval",
                "1/2000",
                "--out",
                out,
            ],
            dir.path(),
        );
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let o = mrsim(&["info", "robotenis_mixed.ssd"], dir.path());
    let info = String::from_utf8_lossy(&o.stdout);
    assert!(
        info.contains("FMI 3.0 Scheduled Execution, model partitions `visual_clock`"),
        "{info}"
    );
    let (_, a) = read_csv(&dir.path().join("cs.csv"));
    let (header, b) = read_csv(&dir.path().join("mixed.csv"));
    assert_eq!(a["time"], b["time"], "the same sample times");
    let mut n = 0;
    for name in header.iter().filter(|n| *n != "time") {
        if let Some(x) = a.get(&cs_name(name)) {
            assert_eq!(x, &b[name], "{name}");
            n += 1;
        }
    }
    println!(
        "robotenis with FMI 3.0 CS plant, FMI 2.0 ball, SE controller: {n} columns equal to robotenis"
    );
    assert!(n >= 78, "{n} columns compared");
}

/// fmus/systems/robotenis.ssd written into `dir` with every component from its FMI 3.0
/// archive (`fmi3/<name>.fmu`, which offers Co-Simulation and, for the periodic FMUs,
/// Scheduled Execution), as tests/tests/fmi3_systems.rs points them.
fn robotenis3(dir: &Path) -> PathBuf {
    let ssd = Path::new(env!("CARGO_MANIFEST_DIR")).join("../fmus/systems/robotenis.ssd");
    let mut text = std::fs::read_to_string(ssd).expect("read robotenis.ssd");
    for id in [
        "delta_robot",
        "ball",
        "encoders",
        "camera",
        "visual_controller",
        "trajectory_planner",
        "joint_controller",
    ] {
        text = text.replace(
            &format!("source=\"../../target/fmus/{id}.fmu\""),
            &format!("source=\"{}\"", fmu_packaging::testing::fmu3(id).display()),
        );
    }
    assert!(
        !text.contains("../../target/fmus/"),
        "every source replaced"
    );
    let out = dir.join("robotenis3.ssd");
    std::fs::write(&out, text).expect("write the .ssd");
    out
}

/// `mrsim run robotenis3.ssd --stop 3` with `extra` arguments, into `out`; its stderr.
fn run_robotenis3(dir: &Path, out: &str, extra: &[&str]) -> String {
    let mut args = vec!["run", "robotenis3.ssd", "--stop", "3", "--out", out];
    args.extend_from_slice(extra);
    let o = mrsim(&args, dir);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(o.status.success(), "{args:?}: {err}");
    err
}

/// The largest difference between two CSVs of the same columns and times, and where.
fn largest_difference(a: &Path, b: &Path) -> (f64, String) {
    let (header, x) = read_csv(a);
    let (header_b, y) = read_csv(b);
    assert_eq!(header, header_b, "the same columns");
    assert_eq!(x["time"], y["time"], "the same sample times");
    let mut worst = (0.0f64, String::from("(all equal)"));
    for name in header.iter().filter(|n| *n != "time") {
        for (i, (p, q)) in x[name].iter().zip(&y[name]).enumerate() {
            let d = if p.is_nan() && q.is_nan() {
                0.0
            } else {
                (p - q).abs()
            };
            let d = if d.is_nan() { f64::INFINITY } else { d };
            if d > worst.0 {
                worst = (
                    d,
                    format!("{name} at t = {} s (CS {p:e}, SE {q:e})", x["time"][i]),
                );
            }
        }
    }
    worst
}

/// `--interface` for each of `components`, as Scheduled Execution.
fn as_se(components: &[&str]) -> Vec<String> {
    components
        .iter()
        .flat_map(|c| {
            [
                "--interface".to_string(),
                format!("{c}=scheduled-execution"),
            ]
        })
        .collect()
}

/// Every periodic FMU but the planner: the planner in Scheduled Execution closes a loop
/// (next test).
const SE_EXACT: [&str; 4] = [
    "encoders",
    "camera",
    "visual_controller",
    "joint_controller",
];

#[test]
fn periodic_fmus_chosen_as_scheduled_execution_reproduce_co_simulation() {
    let dir = tempfile::tempdir().expect("temp dir");
    robotenis3(dir.path());
    let se = as_se(&SE_EXACT);
    let se: Vec<&str> = se.iter().map(String::as_str).collect();
    for param in [None, Some("camera.period=1/60")] {
        let p: Vec<&str> = param.map_or(vec![], |p| vec!["--param", p]);
        run_robotenis3(dir.path(), "cs.csv", &p);
        let mut args = p.clone();
        args.extend_from_slice(&se);
        run_robotenis3(dir.path(), "se.csv", &args);
        let (d, at) = largest_difference(&dir.path().join("cs.csv"), &dir.path().join("se.csv"));
        println!(
            "robotenis (FMI 3.0 archives), {} as Scheduled Execution vs all Co-Simulation, 3 s \
             every 1/2000 s{}: largest difference {d:e} ({at})",
            SE_EXACT.join(", "),
            param.map_or(String::new(), |p| format!(", --param {p}"))
        );
        assert!(d <= 1e-12, "SE differs from CS by {d:e}: {at}");
    }
    // The camera really runs as SE on the parameter's clock: frames every 1/60 s.
    let o = mrsim(
        &[
            &["info", "robotenis3.ssd", "--param", "camera.period=1/60"][..],
            &se,
        ]
        .concat(),
        dir.path(),
    );
    let info = String::from_utf8_lossy(&o.stdout);
    let camera = info
        .lines()
        .find(|l| l.trim_start().starts_with("camera:"))
        .expect("camera in info");
    assert!(camera.contains("period 1/60 s"), "{camera}");
    assert!(
        camera.contains("camera.fmu, FMI 3.0 Scheduled Execution)"),
        "{camera}"
    );
    let planner = info
        .lines()
        .find(|l| l.trim_start().starts_with("planner:"))
        .expect("planner in info");
    assert!(
        planner.contains("FMI 3.0 Co-Simulation, Event Mode)"),
        "{planner}"
    );
}

#[test]
fn all_five_periodic_fmus_as_scheduled_execution_delay_the_planner_loop() {
    let dir = tempfile::tempdir().expect("temp dir");
    robotenis3(dir.path());
    run_robotenis3(dir.path(), "cs.csv", &[]);
    let five = as_se(&[
        "encoders",
        "camera",
        "visual_controller",
        "planner",
        "joint_controller",
    ]);
    let five: Vec<&str> = five.iter().map(String::as_str).collect();
    let err = run_robotenis3(dir.path(), "se.csv", &five);
    // One activation computes the planner's p_ref and consumes p_f: the loop through the
    // visual controller, resolved within the instant in Co-Simulation, is cut.
    let warning = err
        .lines()
        .find(|l| l.contains("loop components visual_controller, planner"))
        .unwrap_or_else(|| panic!("the loop warning: {err}"));
    assert!(
        warning.contains("cut at planner.p_ref[1] -> visual_controller.p_ref[1]"),
        "{warning}"
    );
    let (d, at) = largest_difference(&dir.path().join("cs.csv"), &dir.path().join("se.csv"));
    println!(
        "robotenis (FMI 3.0 archives), all five periodic FMUs as Scheduled Execution vs \
         Co-Simulation, 3 s: largest difference {d:e} ({at})"
    );
    // That connection now carries one camera period of delay, which shows.
    assert!(d > 1e-6, "largest difference {d:e}");
}

#[test]
fn a_bad_interface_choice_is_one_line_and_exit_2() {
    let dir = tempfile::tempdir().expect("temp dir");
    robotenis3(dir.path());
    let fmi2 = fmu_packaging::testing::system("robotenis");
    let se = fmu_packaging::testing::system("robotenis_se");
    let (fmi2, se) = (fmi2.to_string_lossy(), se.to_string_lossy());
    let cases: [(&str, &str, &str, &[&str]); 7] = [
        (
            "run",
            "robotenis3.ssd",
            "robot=scheduled-execution",
            &[
                "--interface `robot=scheduled-execution`",
                "no component `robot`",
                "camera",
            ],
        ),
        (
            "validate",
            &se,
            "controller=co-simulation",
            &[
                "component `controller`",
                "offers Scheduled Execution only, not Co-Simulation",
            ],
        ),
        (
            "info",
            &fmi2,
            "camera=scheduled-execution",
            &["component `camera`", "FMI 2.0", "offers Co-Simulation only"],
        ),
        (
            "run",
            "robotenis3.ssd",
            "delta=scheduled-execution",
            &[
                "component `delta`",
                "offers Co-Simulation only, not Scheduled Execution",
            ],
        ),
        (
            "run",
            "robotenis3.ssd",
            "camera=realtime",
            &[
                "--interface `camera=realtime`",
                "`realtime` is no interface",
            ],
        ),
        (
            "validate",
            "robotenis3.ssd",
            "camera",
            &[
                "--interface `camera`",
                "expected component=scheduled-execution",
            ],
        ),
        (
            "run",
            "robotenis3.ssd",
            "=co-simulation",
            &["empty component name"],
        ),
    ];
    for (command, file, choice, parts) in cases {
        let o = mrsim(
            &[command, file, "--interface", choice, "--stop", "0.01"],
            dir.path(),
        );
        let line = error_line(&o);
        println!("{command} --interface {choice}: {line}");
        assert_eq!(o.status.code(), Some(2), "{line}");
        for p in parts {
            assert!(line.contains(p), "`{p}` not in: {line}");
        }
    }
    // Two different choices for one component.
    let o = mrsim(
        &[
            "validate",
            "robotenis3.ssd",
            "--interface",
            "camera=scheduled-execution",
            "--interface",
            "camera=co-simulation",
        ],
        dir.path(),
    );
    let line = error_line(&o);
    assert_eq!(o.status.code(), Some(2), "{line}");
    assert!(
        line.contains("also chosen as scheduled-execution"),
        "{line}"
    );
    assert!(!dir.path().join("results.csv").exists(), "nothing run");
}

#[test]
fn the_builder_chooses_the_interface_per_component() {
    use mrsim::fmu::Interface;
    let dir = tempfile::tempdir().expect("temp dir");
    let ssd = robotenis3(dir.path());
    let checked = mrsim::Simulation::builder(&ssd)
        .interface("encoders", Interface::ScheduledExecution)
        .interface_text("camera=co-simulation")
        .check()
        .expect("check");
    let scheduled: Vec<(&str, bool)> = checked
        .validated
        .components
        .iter()
        .filter_map(|c| Some((c.name.as_str(), c.fmu.model.fmi3.as_ref()?.scheduled)))
        .collect();
    for (name, se) in &scheduled {
        assert_eq!(*se, *name == "encoders", "{name}: {scheduled:?}");
    }
    let e = mrsim::Simulation::builder(&ssd)
        .interface("nobody", Interface::CoSimulation)
        .check()
        .expect_err("an unknown component");
    assert_eq!(e.exit_code(), 2, "{e}");
    assert!(e.to_string().contains("no component `nobody`"), "{e}");
}

#[test]
fn a_fixed_clock_is_checked_against_the_fmu_in_scheduled_execution_too() {
    let dir = tempfile::tempdir().expect("temp dir");
    // The description says sigma_d (0.2) sets the clock; the FMU's clock follows `period`.
    let fmu = edited_fmu3(dir.path(), "camera", |xml| {
        xml.replace(
            r#"<Interval parameter="period"/>"#,
            r#"<Interval parameter="sigma_d"/>"#,
        )
    });
    for interface in ["scheduled-execution", "co-simulation"] {
        let o = mrsim(
            &[
                "run",
                &fmu.to_string_lossy(),
                "--interface",
                &format!("camera={interface}"),
                "--stop",
                "0.5",
                "--out",
                "r.csv",
            ],
            dir.path(),
        );
        let line = error_line(&o);
        println!("{interface}: {line}");
        assert_eq!(o.status.code(), Some(1), "{line}");
        for p in [
            "clock `clock`",
            "fmi3GetIntervalFraction gives 1/120 s",
            "every 1/5 s from parameter `sigma_d`",
        ] {
            assert!(line.contains(p), "`{p}` not in: {line}");
        }
    }
    // With --param the schedule follows the parameter's effective value, and so does the FMU.
    let o = mrsim(
        &[
            "run",
            &fmu3_path("camera"),
            "--interface",
            "camera=scheduled-execution",
            "--param",
            "camera.period=1/60",
            "--stop",
            "0.1",
            "--out",
            "ok.csv",
        ],
        dir.path(),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (_, cols) = read_csv(&dir.path().join("ok.csv"));
    let t = &cols["time"];
    assert_eq!(t[1] - t[0], 1.0 / 60.0, "recorded every 1/60 s: {t:?}");
}

fn fmu3_path(id: &str) -> String {
    fmu_packaging::testing::fmu3(id)
        .to_string_lossy()
        .into_owned()
}
