//! Every FMU's modelDescription.xml, byte for byte: rendered from the crate's table (the same
//! function `export_fmi2!` packages) and compared with tests/golden/model_descriptions/<id>.xml.
//! The GUID is a hash of the rest of the text, so it is compared too. A deliberate change
//! regenerates the files with `DELTA_COSIM_BLESS=1 cargo test -p tests --test model_descriptions`
//! and says why in its commit. The FMI 3.0 descriptions (`model_description3`, from the same
//! tables) are in tests/golden/model_descriptions_fmi3/<id>.xml, checked the same way.

use std::path::PathBuf;

use fmu_kit::{Model, model_description, model_description3};

fn check<M: Model>(id: &str, failures: &mut Vec<String>) {
    compare(
        id,
        "model_descriptions",
        model_description::<M>(id),
        failures,
    );
    compare(
        id,
        "model_descriptions_fmi3",
        model_description3::<M>(id),
        failures,
    );
}

fn compare(id: &str, folder: &str, got: Result<String, String>, failures: &mut Vec<String>) {
    let got = got.unwrap_or_else(|e| panic!("{id}: {e}"));
    let file = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("golden")
        .join(folder)
        .join(format!("{id}.xml"));
    if std::env::var_os("DELTA_COSIM_BLESS").is_some() {
        std::fs::write(&file, &got).expect("write the golden model description");
        return;
    }
    let want = std::fs::read_to_string(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
    if got != want {
        let line = got
            .lines()
            .zip(want.lines())
            .position(|(g, w)| g != w)
            .map_or(got.lines().count().min(want.lines().count()), |i| i);
        failures.push(format!(
            "{id}: differs from {} at line {}:\n  got:  {}\n  want: {}",
            file.display(),
            line + 1,
            got.lines().nth(line).unwrap_or("<end>"),
            want.lines().nth(line).unwrap_or("<end>"),
        ));
    }
}

#[test]
fn model_descriptions_are_byte_identical_to_the_golden_files() {
    let mut failures = Vec::new();
    let f = &mut failures;
    check::<attitude_controller::AttitudeController>("attitude_controller", f);
    check::<attitude_sensor::AttitudeSensor>("attitude_sensor", f);
    check::<ball::BallFmu>("ball", f);
    check::<camera::CameraFmu>("camera", f);
    check::<delta_robot::DeltaRobot>("delta_robot", f);
    check::<encoders::Encoders>("encoders", f);
    check::<first_order::FirstOrder>("first_order", f);
    check::<hit_controller::HitControllerFmu>("hit_controller", f);
    check::<joint_controller::JointControl>("joint_controller", f);
    check::<rigid_body::RigidBodyFmu>("rigid_body", f);
    check::<summing_lag::SummingLag>("summing_lag", f);
    check::<tool_regulator::ToolRegulatorFmu>("tool_regulator", f);
    check::<trajectory_planner::TrajectoryPlanner>("trajectory_planner", f);
    check::<visual_controller::VisualControllerFmu>("visual_controller", f);
    // Scheduled Execution only: no FMI 2.0 description.
    let id = "robot_controller";
    let md3 = model_description3::<robot_controller::RobotController>(id);
    compare(id, "model_descriptions_fmi3", md3, f);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
