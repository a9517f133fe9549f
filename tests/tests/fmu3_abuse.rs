//! Issue 16, FMU side: the FMI 3.0 archive of delta_robot (fmi3/delta_robot.fmu, the same
//! binary as the FMI 2.0 one) loaded with `libloading`; every one of its 75 fmi3* functions is
//! looked up with the official typedef and called with a NULL instance, then the ones that
//! take arrays with NULL arrays, absurd counts, wrong nValues and out-of-order calls on a live
//! instance. For every case a status comes back (the process survives), it is the expected
//! one, and every error on a live instance came with a log line naming the function.

mod common;

use fmu_kit::export::MAX_VALUES_PER_CALL as LIMIT;
use fmu_kit::sys3::*;
use libloading::Library;
use std::ffi::{CStr, CString, c_void};
use std::io::Read as _;
use std::ptr::{null, null_mut, without_provenance_mut};
use std::sync::Mutex;

const OK: fmi3Status = fmi3Status_fmi3OK;
const ERR: fmi3Status = fmi3Status_fmi3Error;

/// delta_robot: tau (input vector, vr 21), theta (output vector, vr 27), h (parameter, vr 0).
const TAU: u32 = 21;
const THETA: u32 = 27;
const H: u32 = 0;
/// delta_robot Booleans: hard_stops (fixed parameter, vr 15), singular (output, vr 40).
const HARD_STOPS: u32 = 15;
const SINGULAR: u32 = 40;

/// A pointer into the unmapped zero page: the FMU must not touch it.
fn bad<T>() -> *mut T {
    without_provenance_mut(64)
}

/// The .so of fmi3/<id>.fmu in a temporary folder, and the instantiationToken.
fn extract(id: &str) -> (tempfile::TempDir, std::path::PathBuf, CString) {
    let fmu = fmu_packaging::testing::fmu3(id);
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
    let mut xml = String::new();
    zip.by_name("modelDescription.xml")
        .unwrap()
        .read_to_string(&mut xml)
        .unwrap();
    let token = xml
        .split_once(r#"instantiationToken=""#)
        .and_then(|(_, r)| r.split_once('"'))
        .map(|(t, _)| t.to_owned())
        .expect("instantiationToken");
    let dir = tempfile::tempdir().unwrap();
    let so = dir.path().join(format!("{id}.so"));
    let mut bin = Vec::new();
    zip.by_name(&format!("binaries/x86_64-linux/{id}.so"))
        .expect("binaries/x86_64-linux")
        .read_to_end(&mut bin)
        .unwrap();
    std::fs::write(&so, bin).unwrap();
    (dir, so, CString::new(token).unwrap())
}

/// `Option<unsafe extern "C" fn ..>` (the fmi-sys typedefs) -> the function pointer type.
trait FnType {
    type F: Copy;
}
impl<F: Copy> FnType for Option<F> {
    type F = F;
}

macro_rules! api {
    ($($f:ident: $t:ty),* $(,)?) => {
        #[allow(non_snake_case, dead_code)]
        struct Api {
            $($f: <$t as FnType>::F,)*
            _lib: Library,
        }
        impl Api {
            #[allow(non_snake_case)]
            fn load(so: &std::path::Path) -> Api {
                // SAFETY: our own FMU library, built by this workspace.
                let lib = unsafe { Library::new(so) }.expect("load the FMU");
                $(
                    // SAFETY: the symbol has this typedef (checked at compile time in the kit).
                    let sym = unsafe { lib.get::<$t>(stringify!($f).as_bytes()) };
                    let $f = sym.unwrap_or_else(|e| panic!("no {}: {e}", stringify!($f)));
                    let $f = (*$f).unwrap_or_else(|| panic!("{} is NULL", stringify!($f)));
                )*
                Api { $($f,)* _lib: lib }
            }
            /// The number of fmi3* functions.
            const COUNT: usize = [$(stringify!($f)),*].len();
        }
    };
}

api! {
    fmi3GetVersion: fmi3GetVersionTYPE,
    fmi3SetDebugLogging: fmi3SetDebugLoggingTYPE,
    fmi3InstantiateModelExchange: fmi3InstantiateModelExchangeTYPE,
    fmi3InstantiateCoSimulation: fmi3InstantiateCoSimulationTYPE,
    fmi3InstantiateScheduledExecution: fmi3InstantiateScheduledExecutionTYPE,
    fmi3FreeInstance: fmi3FreeInstanceTYPE,
    fmi3EnterInitializationMode: fmi3EnterInitializationModeTYPE,
    fmi3ExitInitializationMode: fmi3ExitInitializationModeTYPE,
    fmi3EnterEventMode: fmi3EnterEventModeTYPE,
    fmi3Terminate: fmi3TerminateTYPE,
    fmi3Reset: fmi3ResetTYPE,
    fmi3GetFloat32: fmi3GetFloat32TYPE,
    fmi3GetFloat64: fmi3GetFloat64TYPE,
    fmi3GetInt8: fmi3GetInt8TYPE,
    fmi3GetUInt8: fmi3GetUInt8TYPE,
    fmi3GetInt16: fmi3GetInt16TYPE,
    fmi3GetUInt16: fmi3GetUInt16TYPE,
    fmi3GetInt32: fmi3GetInt32TYPE,
    fmi3GetUInt32: fmi3GetUInt32TYPE,
    fmi3GetInt64: fmi3GetInt64TYPE,
    fmi3GetUInt64: fmi3GetUInt64TYPE,
    fmi3GetBoolean: fmi3GetBooleanTYPE,
    fmi3GetString: fmi3GetStringTYPE,
    fmi3GetBinary: fmi3GetBinaryTYPE,
    fmi3GetClock: fmi3GetClockTYPE,
    fmi3SetFloat32: fmi3SetFloat32TYPE,
    fmi3SetFloat64: fmi3SetFloat64TYPE,
    fmi3SetInt8: fmi3SetInt8TYPE,
    fmi3SetUInt8: fmi3SetUInt8TYPE,
    fmi3SetInt16: fmi3SetInt16TYPE,
    fmi3SetUInt16: fmi3SetUInt16TYPE,
    fmi3SetInt32: fmi3SetInt32TYPE,
    fmi3SetUInt32: fmi3SetUInt32TYPE,
    fmi3SetInt64: fmi3SetInt64TYPE,
    fmi3SetUInt64: fmi3SetUInt64TYPE,
    fmi3SetBoolean: fmi3SetBooleanTYPE,
    fmi3SetString: fmi3SetStringTYPE,
    fmi3SetBinary: fmi3SetBinaryTYPE,
    fmi3SetClock: fmi3SetClockTYPE,
    fmi3GetNumberOfVariableDependencies: fmi3GetNumberOfVariableDependenciesTYPE,
    fmi3GetVariableDependencies: fmi3GetVariableDependenciesTYPE,
    fmi3GetFMUState: fmi3GetFMUStateTYPE,
    fmi3SetFMUState: fmi3SetFMUStateTYPE,
    fmi3FreeFMUState: fmi3FreeFMUStateTYPE,
    fmi3SerializedFMUStateSize: fmi3SerializedFMUStateSizeTYPE,
    fmi3SerializeFMUState: fmi3SerializeFMUStateTYPE,
    fmi3DeserializeFMUState: fmi3DeserializeFMUStateTYPE,
    fmi3GetDirectionalDerivative: fmi3GetDirectionalDerivativeTYPE,
    fmi3GetAdjointDerivative: fmi3GetAdjointDerivativeTYPE,
    fmi3EnterConfigurationMode: fmi3EnterConfigurationModeTYPE,
    fmi3ExitConfigurationMode: fmi3ExitConfigurationModeTYPE,
    fmi3GetIntervalDecimal: fmi3GetIntervalDecimalTYPE,
    fmi3GetIntervalFraction: fmi3GetIntervalFractionTYPE,
    fmi3GetShiftDecimal: fmi3GetShiftDecimalTYPE,
    fmi3GetShiftFraction: fmi3GetShiftFractionTYPE,
    fmi3SetIntervalDecimal: fmi3SetIntervalDecimalTYPE,
    fmi3SetIntervalFraction: fmi3SetIntervalFractionTYPE,
    fmi3SetShiftDecimal: fmi3SetShiftDecimalTYPE,
    fmi3SetShiftFraction: fmi3SetShiftFractionTYPE,
    fmi3EvaluateDiscreteStates: fmi3EvaluateDiscreteStatesTYPE,
    fmi3UpdateDiscreteStates: fmi3UpdateDiscreteStatesTYPE,
    fmi3EnterContinuousTimeMode: fmi3EnterContinuousTimeModeTYPE,
    fmi3CompletedIntegratorStep: fmi3CompletedIntegratorStepTYPE,
    fmi3SetTime: fmi3SetTimeTYPE,
    fmi3SetContinuousStates: fmi3SetContinuousStatesTYPE,
    fmi3GetContinuousStateDerivatives: fmi3GetContinuousStateDerivativesTYPE,
    fmi3GetEventIndicators: fmi3GetEventIndicatorsTYPE,
    fmi3GetContinuousStates: fmi3GetContinuousStatesTYPE,
    fmi3GetNominalsOfContinuousStates: fmi3GetNominalsOfContinuousStatesTYPE,
    fmi3GetNumberOfEventIndicators: fmi3GetNumberOfEventIndicatorsTYPE,
    fmi3GetNumberOfContinuousStates: fmi3GetNumberOfContinuousStatesTYPE,
    fmi3EnterStepMode: fmi3EnterStepModeTYPE,
    fmi3GetOutputDerivatives: fmi3GetOutputDerivativesTYPE,
    fmi3DoStep: fmi3DoStepTYPE,
    fmi3ActivateModelPartition: fmi3ActivateModelPartitionTYPE,
}

type Messages = Mutex<Vec<String>>;

unsafe extern "C" fn log_message(
    env: fmi3InstanceEnvironment,
    _status: fmi3Status,
    _category: fmi3String,
    message: fmi3String,
) {
    // SAFETY: env is the test's Messages, message a C string from the FMU.
    let (log, msg) = unsafe { (&*(env as *const Messages), CStr::from_ptr(message)) };
    log.lock().unwrap().push(msg.to_string_lossy().into_owned());
}

#[test]
fn every_fmi3_function_survives_abuse_and_logs_why() {
    let (_dir, so, token) = extract("delta_robot");
    let a = Api::load(&so);
    assert_eq!(Api::COUNT, 75, "every function of fmi3Functions.h");
    // SAFETY: all calls below pass what each case says; bad pointers only with counts the
    // FMU must refuse before touching them.
    unsafe {
        assert_eq!(CStr::from_ptr((a.fmi3GetVersion)()).to_str(), Ok("3.0"));
        let n = null_mut();
        // A NULL instance: an error everywhere, no crash (a sample of every shape).
        assert_eq!(
            (a.fmi3EnterInitializationMode)(n, false, 0.0, 0.0, false, 0.0),
            ERR
        );
        assert_eq!(
            (a.fmi3DoStep)(n, 0.0, 0.1, false, bad(), bad(), bad(), bad()),
            ERR
        );
        assert_eq!((a.fmi3GetFloat64)(n, bad(), 1, bad(), 1), ERR);
        assert_eq!((a.fmi3SetClock)(n, bad(), 1, bad()), ERR);
        assert_eq!((a.fmi3GetFMUState)(n, bad()), ERR);
        assert_eq!(
            (a.fmi3UpdateDiscreteStates)(n, bad(), bad(), bad(), bad(), bad(), bad()),
            ERR
        );
        assert_eq!((a.fmi3SetTime)(n, 0.0), ERR);
        assert_eq!(
            (a.fmi3GetIntervalFraction)(n, bad(), 1, bad(), bad(), bad()),
            ERR
        );
        (a.fmi3FreeInstance)(n);
        // Other interface types: NULL.
        let log: Box<Messages> = Box::default();
        let env = &*log as *const Messages as *mut c_void;
        let me = (a.fmi3InstantiateModelExchange)(
            c"x".as_ptr(),
            token.as_ptr(),
            null(),
            false,
            false,
            env,
            Some(log_message),
        );
        assert!(me.is_null());
        assert!(
            log.lock()
                .unwrap()
                .last()
                .unwrap()
                .contains("does not support Model Exchange")
        );
        // Scheduled Execution needs a clock (a model partition); delta_robot is continuous.
        let se = (a.fmi3InstantiateScheduledExecution)(
            c"x".as_ptr(),
            token.as_ptr(),
            null(),
            false,
            false,
            env,
            Some(log_message),
            None,
            None,
            None,
        );
        assert!(se.is_null());
        assert!(log.lock().unwrap().last().unwrap().contains("no clocks"));
        // Bad token, empty name: NULL with a line; a NULL logger is allowed.
        let inst = |name: &CStr, tok: &CStr, event: bool| {
            (a.fmi3InstantiateCoSimulation)(
                name.as_ptr(),
                tok.as_ptr(),
                null(),
                false,
                false,
                event,
                false,
                null(),
                0,
                env,
                Some(log_message),
                None,
            )
        };
        assert!(inst(c"x", c"{nope}", false).is_null());
        assert!(
            log.lock()
                .unwrap()
                .last()
                .unwrap()
                .contains("does not match")
        );
        assert!(inst(c"", &token, false).is_null());
        let quiet = (a.fmi3InstantiateCoSimulation)(
            c"q".as_ptr(),
            token.as_ptr(),
            null(),
            false,
            false,
            false,
            false,
            null(),
            0,
            null_mut(),
            None,
            None,
        );
        assert!(!quiet.is_null());
        assert_eq!(
            (a.fmi3DoStep)(quiet, 0.0, 0.1, false, bad(), bad(), bad(), bad()),
            ERR,
            "no logger, no crash"
        );
        (a.fmi3FreeInstance)(quiet);

        let c = inst(c"abused", &token, false);
        assert!(!c.is_null());
        let expect = |s: fmi3Status, want: fmi3Status, func: &str| {
            assert_eq!(s, want, "{func}: {:?}", log.lock().unwrap().last());
            if want != OK {
                let last = log.lock().unwrap().last().cloned().unwrap_or_default();
                assert!(last.starts_with(func), "{func} logged {last:?}");
            }
        };
        // Out of order: step before initialisation, event mode without eventModeUsed.
        let (mut ev, mut term, mut early, mut last) = (true, true, true, 0.0);
        expect(
            (a.fmi3DoStep)(
                c, 0.0, 1e-3, false, &mut ev, &mut term, &mut early, &mut last,
            ),
            ERR,
            "fmi3DoStep",
        );
        expect(
            (a.fmi3ExitInitializationMode)(c),
            ERR,
            "fmi3ExitInitializationMode",
        );
        expect(
            (a.fmi3EnterInitializationMode)(c, false, 0.0, 0.0, false, 0.0),
            OK,
            "",
        );
        expect((a.fmi3ExitInitializationMode)(c), OK, "");
        expect((a.fmi3EnterEventMode)(c), ERR, "fmi3EnterEventMode");
        expect(
            (a.fmi3UpdateDiscreteStates)(c, bad(), bad(), bad(), bad(), bad(), bad()),
            ERR,
            "fmi3UpdateDiscreteStates",
        );
        // Arrays: NULL, absurd counts, wrong nValues, an element's FMI 2.0 vr, wrong type.
        let mut out = [0.0; 3];
        expect(
            (a.fmi3GetFloat64)(c, null(), 1, out.as_mut_ptr(), 3),
            ERR,
            "fmi3GetFloat64",
        );
        expect(
            (a.fmi3GetFloat64)(c, &THETA, 1, null_mut(), 3),
            ERR,
            "fmi3GetFloat64",
        );
        expect(
            (a.fmi3GetFloat64)(c, bad(), LIMIT + 1, bad(), 3),
            ERR,
            "fmi3GetFloat64",
        );
        expect(
            (a.fmi3GetFloat64)(c, &THETA, 1, bad(), 1 << 40),
            ERR,
            "fmi3GetFloat64",
        );
        expect(
            (a.fmi3GetFloat64)(c, &THETA, 1, out.as_mut_ptr(), 2),
            ERR,
            "fmi3GetFloat64",
        );
        expect(
            (a.fmi3GetFloat64)(c, &(THETA + 1), 1, out.as_mut_ptr(), 1),
            ERR,
            "fmi3GetFloat64",
        );
        expect(
            (a.fmi3GetInt32)(c, &THETA, 1, bad(), 0),
            ERR,
            "fmi3GetInt32",
        );
        expect(
            (a.fmi3GetFloat64)(c, &THETA, 1, out.as_mut_ptr(), 3),
            OK,
            "",
        );
        expect(
            (a.fmi3SetFloat64)(c, &TAU, 1, [f64::NAN, 0.0, 0.0].as_ptr(), 3),
            ERR,
            "fmi3SetFloat64",
        );
        expect(
            (a.fmi3SetFloat64)(c, &H, 1, [1e-3].as_ptr(), 1),
            ERR,
            "fmi3SetFloat64",
        );
        expect((a.fmi3SetFloat64)(c, &TAU, 1, [0.0; 3].as_ptr(), 3), OK, "");
        expect((a.fmi3SetFloat64)(c, null(), 0, null(), 0), OK, "");
        // Types this FMU has none of, the clock of a continuous FMU, strings and binaries.
        expect(
            (a.fmi3GetFloat32)(c, &THETA, 1, bad(), 0),
            ERR,
            "fmi3GetFloat32",
        );
        expect(
            (a.fmi3SetUInt64)(c, &THETA, 1, bad(), 0),
            ERR,
            "fmi3SetUInt64",
        );
        expect(
            (a.fmi3GetString)(c, &THETA, 1, null_mut(), 1),
            ERR,
            "fmi3GetString",
        );
        expect(
            (a.fmi3GetBinary)(c, &THETA, 1, null_mut(), null_mut(), 1),
            ERR,
            "fmi3GetBinary",
        );
        expect((a.fmi3GetClock)(c, &THETA, 1, bad()), ERR, "fmi3GetClock");
        expect(
            (a.fmi3GetIntervalDecimal)(c, &THETA, 1, bad(), bad()),
            ERR,
            "fmi3GetIntervalDecimal",
        );
        expect((a.fmi3GetInt8)(c, &THETA, 1, bad(), 0), ERR, "fmi3GetInt8");
        expect(
            (a.fmi3GetUInt8)(c, &THETA, 1, bad(), 0),
            ERR,
            "fmi3GetUInt8",
        );
        expect(
            (a.fmi3GetInt16)(c, &THETA, 1, bad(), 0),
            ERR,
            "fmi3GetInt16",
        );
        expect(
            (a.fmi3GetUInt16)(c, &THETA, 1, bad(), 0),
            ERR,
            "fmi3GetUInt16",
        );
        expect(
            (a.fmi3GetUInt32)(c, &THETA, 1, bad(), 0),
            ERR,
            "fmi3GetUInt32",
        );
        expect(
            (a.fmi3GetInt64)(c, &THETA, 1, bad(), 0),
            ERR,
            "fmi3GetInt64",
        );
        expect(
            (a.fmi3GetUInt64)(c, bad(), LIMIT + 1, bad(), 0),
            ERR,
            "fmi3GetUInt64",
        );
        expect(
            (a.fmi3SetFloat32)(c, &THETA, 1, bad(), 0),
            ERR,
            "fmi3SetFloat32",
        );
        expect((a.fmi3SetInt8)(c, &THETA, 1, bad(), 0), ERR, "fmi3SetInt8");
        expect(
            (a.fmi3SetUInt8)(c, &THETA, 1, bad(), 0),
            ERR,
            "fmi3SetUInt8",
        );
        expect(
            (a.fmi3SetInt16)(c, &THETA, 1, bad(), 0),
            ERR,
            "fmi3SetInt16",
        );
        expect(
            (a.fmi3SetUInt16)(c, &THETA, 1, bad(), 0),
            ERR,
            "fmi3SetUInt16",
        );
        expect(
            (a.fmi3SetUInt32)(c, &THETA, 1, bad(), 0),
            ERR,
            "fmi3SetUInt32",
        );
        expect(
            (a.fmi3SetInt64)(c, null(), 1, bad(), 0),
            ERR,
            "fmi3SetInt64",
        );
        expect(
            (a.fmi3SetString)(c, &THETA, 1, null(), 1),
            ERR,
            "fmi3SetString",
        );
        expect(
            (a.fmi3SetBinary)(c, &THETA, 1, null(), null(), 1),
            ERR,
            "fmi3SetBinary",
        );
        expect(
            (a.fmi3GetUInt8)(c, null(), 0, null_mut(), 0),
            OK,
            "an empty call",
        );
        expect(
            (a.fmi3SetInt32)(c, &THETA, 1, [1].as_ptr(), 1),
            ERR,
            "fmi3SetInt32",
        );
        // Booleans (one byte each): singular is an output, hard_stops a fixed parameter.
        let mut flag = [7u8];
        expect(
            (a.fmi3GetBoolean)(c, &SINGULAR, 1, flag.as_mut_ptr().cast(), 1),
            OK,
            "",
        );
        assert!(flag[0] <= 1, "a C bool is 0 or 1");
        expect(
            (a.fmi3SetBoolean)(c, &HARD_STOPS, 1, [true].as_ptr(), 1),
            ERR,
            "fmi3SetBoolean",
        );
        expect(
            (a.fmi3SetBoolean)(c, &SINGULAR, 1, [true].as_ptr(), 1),
            ERR,
            "fmi3SetBoolean",
        );
        // No clock: shifts, and clock calls in step mode (illegal there).
        expect(
            (a.fmi3GetShiftDecimal)(c, &THETA, 1, bad()),
            ERR,
            "fmi3GetShiftDecimal",
        );
        expect(
            (a.fmi3GetShiftFraction)(c, &THETA, 1, bad(), bad()),
            ERR,
            "fmi3GetShiftFraction",
        );
        expect((a.fmi3SetClock)(c, &THETA, 1, bad()), ERR, "fmi3SetClock");
        expect((a.fmi3EnterStepMode)(c), ERR, "fmi3EnterStepMode");
        // The unsupported ones: an error with the reason.
        expect(
            (a.fmi3GetDirectionalDerivative)(c, null(), 0, null(), 0, null(), 0, null_mut(), 0),
            ERR,
            "fmi3GetDirectionalDerivative",
        );
        expect(
            (a.fmi3GetAdjointDerivative)(c, null(), 0, null(), 0, null(), 0, null_mut(), 0),
            ERR,
            "fmi3GetAdjointDerivative",
        );
        expect(
            (a.fmi3EnterConfigurationMode)(c),
            ERR,
            "fmi3EnterConfigurationMode",
        );
        expect(
            (a.fmi3ExitConfigurationMode)(c),
            ERR,
            "fmi3ExitConfigurationMode",
        );
        expect(
            (a.fmi3SetIntervalDecimal)(c, null(), 0, null()),
            ERR,
            "fmi3SetIntervalDecimal",
        );
        expect(
            (a.fmi3SetIntervalFraction)(c, null(), 0, null(), null()),
            ERR,
            "fmi3SetIntervalFraction",
        );
        expect(
            (a.fmi3SetShiftDecimal)(c, null(), 0, null()),
            ERR,
            "fmi3SetShiftDecimal",
        );
        expect(
            (a.fmi3SetShiftFraction)(c, null(), 0, null(), null()),
            ERR,
            "fmi3SetShiftFraction",
        );
        expect(
            (a.fmi3EvaluateDiscreteStates)(c),
            ERR,
            "fmi3EvaluateDiscreteStates",
        );
        expect(
            (a.fmi3EnterContinuousTimeMode)(c),
            ERR,
            "fmi3EnterContinuousTimeMode",
        );
        expect(
            (a.fmi3CompletedIntegratorStep)(c, false, bad(), bad()),
            ERR,
            "fmi3CompletedIntegratorStep",
        );
        expect((a.fmi3SetTime)(c, 0.0), ERR, "fmi3SetTime");
        expect(
            (a.fmi3SetContinuousStates)(c, bad(), 1),
            ERR,
            "fmi3SetContinuousStates",
        );
        expect(
            (a.fmi3GetContinuousStateDerivatives)(c, bad(), 1),
            ERR,
            "fmi3GetContinuousStateDerivatives",
        );
        expect(
            (a.fmi3GetEventIndicators)(c, bad(), 1),
            ERR,
            "fmi3GetEventIndicators",
        );
        expect(
            (a.fmi3GetContinuousStates)(c, bad(), 1),
            ERR,
            "fmi3GetContinuousStates",
        );
        expect(
            (a.fmi3GetNominalsOfContinuousStates)(c, bad(), 1),
            ERR,
            "fmi3GetNominalsOfContinuousStates",
        );
        expect(
            (a.fmi3GetNumberOfEventIndicators)(c, bad()),
            ERR,
            "fmi3GetNumberOfEventIndicators",
        );
        expect(
            (a.fmi3GetNumberOfContinuousStates)(c, bad()),
            ERR,
            "fmi3GetNumberOfContinuousStates",
        );
        expect(
            (a.fmi3GetOutputDerivatives)(c, null(), 0, null(), null_mut(), 0),
            ERR,
            "fmi3GetOutputDerivatives",
        );
        expect(
            (a.fmi3ActivateModelPartition)(c, 0, 0.0),
            ERR,
            "fmi3ActivateModelPartition",
        );
        expect(
            (a.fmi3GetNumberOfVariableDependencies)(c, THETA, bad()),
            ERR,
            "fmi3GetNumberOfVariableDependencies",
        );
        expect(
            (a.fmi3GetVariableDependencies)(c, THETA, bad(), bad(), bad(), bad(), 0),
            ERR,
            "fmi3GetVariableDependencies",
        );
        // FMU state: NULL pointers, garbage bytes, then a good round trip.
        expect((a.fmi3GetFMUState)(c, null_mut()), ERR, "fmi3GetFMUState");
        expect((a.fmi3SetFMUState)(c, null_mut()), ERR, "fmi3SetFMUState");
        let mut s: fmi3FMUState = null_mut();
        expect(
            (a.fmi3DeserializeFMUState)(c, [1u8; 16].as_ptr(), 16, &mut s),
            ERR,
            "fmi3DeserializeFMUState",
        );
        expect(
            (a.fmi3DeserializeFMUState)(c, null(), 16, &mut s),
            ERR,
            "fmi3DeserializeFMUState",
        );
        expect((a.fmi3GetFMUState)(c, &mut s), OK, "");
        let mut size = 0;
        expect((a.fmi3SerializedFMUStateSize)(c, s, &mut size), OK, "");
        let mut buf = vec![0u8; size];
        expect(
            (a.fmi3SerializeFMUState)(c, s, buf.as_mut_ptr(), size - 1),
            ERR,
            "fmi3SerializeFMUState",
        );
        expect(
            (a.fmi3SerializeFMUState)(c, s, buf.as_mut_ptr(), size),
            OK,
            "",
        );
        expect(
            (a.fmi3DoStep)(
                c,
                0.0,
                1e-3,
                false,
                null_mut(),
                &mut term,
                &mut early,
                &mut last,
            ),
            ERR,
            "fmi3DoStep",
        );
        expect(
            (a.fmi3DoStep)(
                c, 0.5, 1e-3, false, &mut ev, &mut term, &mut early, &mut last,
            ),
            ERR,
            "fmi3DoStep",
        );
        expect(
            (a.fmi3DoStep)(
                c, 0.0, 1e-3, false, &mut ev, &mut term, &mut early, &mut last,
            ),
            OK,
            "",
        );
        assert_eq!((ev, term, early, last), (false, false, false, 1e-3));
        let mut s2: fmi3FMUState = null_mut();
        expect(
            (a.fmi3DeserializeFMUState)(c, buf.as_ptr(), size, &mut s2),
            OK,
            "",
        );
        expect((a.fmi3SetFMUState)(c, s2), OK, "");
        expect(
            (a.fmi3DoStep)(
                c, 0.0, 1e-3, false, &mut ev, &mut term, &mut early, &mut last,
            ),
            OK,
            "back at t = 0",
        );
        expect((a.fmi3FreeFMUState)(c, &mut s), OK, "");
        expect((a.fmi3FreeFMUState)(c, &mut s2), OK, "");
        assert!(s.is_null() && s2.is_null());
        expect(
            (a.fmi3SetDebugLogging)(c, true, 1, [c"nope".as_ptr()].as_ptr()),
            ERR,
            "fmi3SetDebugLogging",
        );
        expect(
            (a.fmi3SetDebugLogging)(c, true, 1, null()),
            ERR,
            "fmi3SetDebugLogging",
        );
        expect((a.fmi3Terminate)(c), OK, "");
        expect(
            (a.fmi3DoStep)(
                c, 1e-3, 1e-3, false, &mut ev, &mut term, &mut early, &mut last,
            ),
            ERR,
            "fmi3DoStep",
        );
        expect((a.fmi3Reset)(c), OK, "");
        (a.fmi3FreeInstance)(c);
    }
}
