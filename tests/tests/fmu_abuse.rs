//! Issue 11, FMU side: a packaged FMU's binary (delta_robot.so, and first_order.so for the
//! fatal state) loaded with `libloading` and every one of its 34 fmi2* functions called with
//! NULL pointers, out-of-order calls, unknown and wrong-type value references, n = 0 and
//! absurd n, bad status kinds and garbage FMU states.
//!
//! For every case: a status comes back (the process survives), it is the expected one, and
//! every non-OK status came with a log line naming the function (unless the component is
//! NULL, so there is no logger). A call rejected in state step complete must leave the
//! instance usable. Messages are captured through fmi-sys's C logger (a Rust callback cannot
//! be variadic) and the `log` backend of `common`.

mod common;

use common::{LogLine, capture_logs, fmu_path, logs};
use fmi::fmi2::binding::logger::callback_logger_handler;
use fmi::fmi2::binding::*;
use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport as _;
use fmu_kit::export::MAX_VALUES_PER_CALL as LIMIT;
use libloading::Library;
use std::collections::BTreeSet;
use std::ffi::{CStr, CString, c_char};
use std::ptr::{null, null_mut, without_provenance_mut};
use std::sync::OnceLock;
use std::sync::atomic::{AtomicUsize, Ordering};

const OK: fmi2Status = fmi2Status_fmi2OK;
const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
const ERR: fmi2Status = fmi2Status_fmi2Error;
const FATAL: fmi2Status = fmi2Status_fmi2Fatal;
/// Returned by a case itself when the FMU wrote or applied something it must not have.
const TOUCHED: fmi2Status = 100;

/// Far more values than any array passed (~1.1e12).
const HUGE: usize = 1 << 40;
/// A sentinel an output array starts with, to see whether the FMU wrote to it.
const SENT: f64 = 12345.0;

/// delta_robot value references.
const H: u32 = 0; // fixed Real parameter
const HARD_STOPS: u32 = 15; // fixed Boolean parameter
const TAU1: u32 = 21; // Real input
const THETA1: u32 = 27; // Real output
const SINGULAR: u32 = 40; // Boolean output
const UNKNOWN: u32 = 9999;

/// A pointer into the unmapped zero page: reading or writing it crashes, so the FMU must not
/// touch it (n = 0, or a count it refuses).
fn bad<T>() -> *mut T {
    without_provenance_mut(64)
}

/// `Option<unsafe extern "C" fn ..>` (the fmi-sys typedefs) -> the function pointer type.
trait FnType {
    type F: Copy;
}
impl<F: Copy> FnType for Option<F> {
    type F = F;
}

/// Call one function of the FMU under test.
macro_rules! fmi {
    ($a:ident . $f:ident ( $($arg:expr),* $(,)? )) => {
        // SAFETY: calling the FMU under test is the point of this file. Every pointer passed
        // is NULL, valid for the count given, or (the abuse cases: `bad()`, counts above the
        // array) one the FMU must refuse before dereferencing, which is what is tested.
        unsafe { ($a.$f)($($arg),*) }
    };
}

macro_rules! api {
    ($($f:ident: $t:ident),* $(,)?) => {
        /// The 34 fmi2* functions of one loaded FMU binary.
        #[allow(non_snake_case)]
        struct Api {
            guid: CString,
            $($f: <$t as FnType>::F,)*
            /// Never dropped (the Api lives in a static): unloading a Rust cdylib that
            /// registered thread-local destructors is not safe.
            _lib: Library,
        }

        /// The names of the functions looked up, in the standard's order.
        const NAMES: &[&str] = &[$(stringify!($f)),*];

        impl Api {
            #[allow(non_snake_case)]
            fn load(fmu: &str) -> Api {
                // Unzip with the fmi crate (into a temporary directory), dlopen the binary.
                let imp: Fmi2Import = fmi::import::from_path(fmu_path(fmu))
                    .unwrap_or_else(|e| panic!("cannot unzip {fmu}.fmu: {e}"));
                let so = imp
                    .archive_path()
                    .join(imp.shared_lib_path(fmu).expect("supported platform"));
                // SAFETY: our own FMU binary; loading it runs no initialiser beyond Rust std's.
                let lib = unsafe { Library::new(&so) }
                    .unwrap_or_else(|e| panic!("dlopen {}: {e}", so.display()));
                $(
                    // SAFETY: the symbol is the FMI function of that name; the typedef is its C
                    // signature (the kit checks each export against it at compile time).
                    let sym = unsafe { lib.get::<$t>(stringify!($f).as_bytes()) };
                    let $f: $t = *sym.unwrap_or_else(|e| panic!("{fmu}: no {}: {e}", stringify!($f)));
                    let $f = $f.unwrap_or_else(|| panic!("{fmu}: {} is NULL", stringify!($f)));
                )*
                let guid = CString::new(imp.model_description().guid.clone()).expect("GUID");
                // The temporary directory goes now; the mapping of the .so stays valid.
                drop(imp);
                Api { guid, $($f,)* _lib: lib }
            }
        }
    };
}

api! {
    fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE,
    fmi2GetVersion: fmi2GetVersionTYPE,
    fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE,
    fmi2Instantiate: fmi2InstantiateTYPE,
    fmi2FreeInstance: fmi2FreeInstanceTYPE,
    fmi2SetupExperiment: fmi2SetupExperimentTYPE,
    fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE,
    fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE,
    fmi2Terminate: fmi2TerminateTYPE,
    fmi2Reset: fmi2ResetTYPE,
    fmi2GetReal: fmi2GetRealTYPE,
    fmi2GetInteger: fmi2GetIntegerTYPE,
    fmi2GetBoolean: fmi2GetBooleanTYPE,
    fmi2GetString: fmi2GetStringTYPE,
    fmi2SetReal: fmi2SetRealTYPE,
    fmi2SetInteger: fmi2SetIntegerTYPE,
    fmi2SetBoolean: fmi2SetBooleanTYPE,
    fmi2SetString: fmi2SetStringTYPE,
    fmi2GetFMUstate: fmi2GetFMUstateTYPE,
    fmi2SetFMUstate: fmi2SetFMUstateTYPE,
    fmi2FreeFMUstate: fmi2FreeFMUstateTYPE,
    fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE,
    fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE,
    fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE,
    fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE,
    fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE,
    fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE,
    fmi2DoStep: fmi2DoStepTYPE,
    fmi2CancelStep: fmi2CancelStepTYPE,
    fmi2GetStatus: fmi2GetStatusTYPE,
    fmi2GetRealStatus: fmi2GetRealStatusTYPE,
    fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE,
    fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE,
    fmi2GetStringStatus: fmi2GetStringStatusTYPE,
}

/// The importer's callbacks: fmi-sys's C logger, no memory functions (our FMUs declare
/// canNotUseMemoryManagementFunctions), no environment.
struct Callbacks(fmi2CallbackFunctions);
// SAFETY: function pointers and a NULL componentEnvironment that nobody dereferences.
unsafe impl Sync for Callbacks {}
static CALLBACKS: Callbacks = Callbacks(fmi2CallbackFunctions {
    logger: Some(callback_logger_handler),
    allocateMemory: None,
    freeMemory: None,
    stepFinished: None,
    componentEnvironment: null_mut(),
});

fn delta() -> &'static Api {
    static API: OnceLock<Api> = OnceLock::new();
    API.get_or_init(|| Api::load("delta_robot"))
}

fn first_order() -> &'static Api {
    static API: OnceLock<Api> = OnceLock::new();
    API.get_or_init(|| Api::load("first_order"))
}

/// A fresh instance name (log lines are captured per instance name).
fn unique(prefix: &str) -> String {
    static N: AtomicUsize = AtomicUsize::new(0);
    format!("{prefix}-{}", N.fetch_add(1, Ordering::Relaxed))
}

type C = fmi2Component;

/// The state a case starts in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum At {
    /// No instance: the component is NULL.
    Null,
    Inst,
    Init,
    Step,
    Term,
    /// delta_robot after a step that failed in the model.
    Err,
    /// first_order after a panic in its step.
    Fatal,
}

impl Api {
    fn instantiate(&self, name: &CStr, logging_on: bool) -> C {
        fmi!(self.fmi2Instantiate(
            name.as_ptr(),
            fmi2Type_fmi2CoSimulation,
            self.guid.as_ptr(),
            null(),
            &CALLBACKS.0,
            0,
            logging_on as fmi2Boolean,
        ))
    }

    /// An instance named `name` brought to state `at`.
    fn bring(&self, name: &str, at: At) -> C {
        let cname = CString::new(name).unwrap();
        let c = self.instantiate(&cname, true);
        assert!(!c.is_null(), "{name}: fmi2Instantiate failed");
        if at == At::Inst {
            return c;
        }
        if at == At::Fatal {
            // first_order's test hook: panic inside step 1.
            assert_eq!(
                fmi!(self.fmi2SetInteger(c, [4u32].as_ptr(), 1, [1].as_ptr())),
                OK
            );
        }
        assert_eq!(fmi!(self.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0)), OK);
        assert_eq!(fmi!(self.fmi2EnterInitializationMode(c)), OK);
        if at == At::Init {
            return c;
        }
        assert_eq!(fmi!(self.fmi2ExitInitializationMode(c)), OK);
        match at {
            At::Term => assert_eq!(fmi!(self.fmi2Terminate(c)), OK),
            At::Err => {
                // Torques no motor has: the platform leaves the workspace within the step.
                let tau = [1e6; 3];
                let vrs = [TAU1, TAU1 + 1, TAU1 + 2];
                assert_eq!(fmi!(self.fmi2SetReal(c, vrs.as_ptr(), 3, tau.as_ptr())), OK);
                assert_eq!(fmi!(self.fmi2DoStep(c, 0.0, 1.0, 1)), ERR);
                assert!(
                    logs(name)
                        .iter()
                        .any(|l| l.2.contains("now in state error")),
                    "{name}: the failed step did not move the instance to state error: {:?}",
                    logs(name)
                );
            }
            At::Fatal => assert_eq!(fmi!(self.fmi2DoStep(c, 0.0, 0.1, 1)), FATAL),
            _ => {}
        }
        c
    }

    /// A new FMU state of `c`.
    fn state(&self, c: C) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi!(self.fmi2GetFMUstate(c, &mut s)), OK);
        assert!(!s.is_null());
        s
    }

    fn free_state(&self, c: C, mut s: fmi2FMUstate) {
        assert_eq!(fmi!(self.fmi2FreeFMUstate(c, &mut s)), OK);
        assert!(s.is_null(), "fmi2FreeFMUstate sets the state to NULL");
    }

    /// `c`'s current state, serialized.
    fn bytes(&self, c: C) -> Vec<u8> {
        let s = self.state(c);
        let mut n = 0usize;
        assert_eq!(fmi!(self.fmi2SerializedFMUstateSize(c, s, &mut n)), OK);
        let mut b = vec![0u8; n];
        assert_eq!(
            fmi!(self.fmi2SerializeFMUstate(c, s, b.as_mut_ptr().cast(), n)),
            OK
        );
        self.free_state(c, s);
        b
    }

    /// fmi2DeSerializeFMUstate of `c`'s serialized state after `mangle`.
    fn deser(&self, c: C, mangle: fn(&mut Vec<u8>)) -> fmi2Status {
        let mut b = self.bytes(c);
        mangle(&mut b);
        let mut s: fmi2FMUstate = null_mut();
        let r = fmi!(self.fmi2DeSerializeFMUstate(c, b.as_ptr().cast(), b.len(), &mut s));
        if !s.is_null() {
            self.free_state(c, s);
        }
        r
    }

    fn theta1(&self, c: C) -> (fmi2Status, f64) {
        let mut v = [SENT];
        let r = fmi!(self.fmi2GetReal(c, [THETA1].as_ptr(), 1, v.as_mut_ptr()));
        (r, v[0])
    }
}

/// Offset of the model-state length in a serialized state (fmu-kit's format: header of 58
/// bytes, the value slots, a has-model byte, the length).
fn model_len_at(b: &[u8]) -> usize {
    let n = u64::from_le_bytes(b[50..58].try_into().unwrap());
    let mut at = 58;
    for _ in 0..n {
        at += match b[at] {
            0 => 1,
            1 => 9,
            2 => 5,
            3 => 2,
            k => panic!("value kind {k} at offset {at}"),
        };
    }
    assert_eq!(b[at], 1, "the state has a model");
    at + 1
}

/// One case: the state it starts in, the function abused, what is done, the status expected,
/// and the call.
type Case = (
    At,
    &'static str,
    &'static str,
    fmi2Status,
    fn(&Api, C) -> fmi2Status,
);

#[rustfmt::skip]
fn cases() -> Vec<Case> {
    use At::*;
    vec![
        // ---- NULL component: every function, no logger to report through ----
        (Null, "fmi2SetDebugLogging", "c NULL", ERR, |a, c| fmi!(a.fmi2SetDebugLogging(c, 1, 0, null()))),
        (Null, "fmi2SetupExperiment", "c NULL", ERR, |a, c| fmi!(a.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0))),
        (Null, "fmi2EnterInitializationMode", "c NULL", ERR, |a, c| fmi!(a.fmi2EnterInitializationMode(c))),
        (Null, "fmi2ExitInitializationMode", "c NULL", ERR, |a, c| fmi!(a.fmi2ExitInitializationMode(c))),
        (Null, "fmi2Terminate", "c NULL", ERR, |a, c| fmi!(a.fmi2Terminate(c))),
        (Null, "fmi2Reset", "c NULL", ERR, |a, c| fmi!(a.fmi2Reset(c))),
        (Null, "fmi2GetReal", "c NULL", ERR, |a, c| fmi!(a.fmi2GetReal(c, [THETA1].as_ptr(), 1, [0.0].as_mut_ptr()))),
        (Null, "fmi2GetInteger", "c NULL", ERR, |a, c| fmi!(a.fmi2GetInteger(c, [H].as_ptr(), 1, [0].as_mut_ptr()))),
        (Null, "fmi2GetBoolean", "c NULL", ERR, |a, c| fmi!(a.fmi2GetBoolean(c, [SINGULAR].as_ptr(), 1, [0].as_mut_ptr()))),
        (Null, "fmi2GetString", "c NULL", ERR, |a, c| fmi!(a.fmi2GetString(c, [H].as_ptr(), 1, [null()].as_mut_ptr()))),
        (Null, "fmi2SetReal", "c NULL", ERR, |a, c| fmi!(a.fmi2SetReal(c, [TAU1].as_ptr(), 1, [0.0].as_ptr()))),
        (Null, "fmi2SetInteger", "c NULL", ERR, |a, c| fmi!(a.fmi2SetInteger(c, [H].as_ptr(), 1, [0].as_ptr()))),
        (Null, "fmi2SetBoolean", "c NULL", ERR, |a, c| fmi!(a.fmi2SetBoolean(c, [HARD_STOPS].as_ptr(), 1, [0].as_ptr()))),
        (Null, "fmi2SetString", "c NULL", ERR, |a, c| fmi!(a.fmi2SetString(c, [H].as_ptr(), 1, [c"x".as_ptr()].as_ptr()))),
        (Null, "fmi2GetFMUstate", "c NULL", ERR, |a, c| fmi!(a.fmi2GetFMUstate(c, &mut null_mut()))),
        (Null, "fmi2SetFMUstate", "c NULL", ERR, |a, c| fmi!(a.fmi2SetFMUstate(c, null_mut()))),
        (Null, "fmi2FreeFMUstate", "c NULL", ERR, |a, c| fmi!(a.fmi2FreeFMUstate(c, &mut null_mut()))),
        (Null, "fmi2SerializedFMUstateSize", "c NULL", ERR, |a, c| fmi!(a.fmi2SerializedFMUstateSize(c, null_mut(), &mut 0))),
        (Null, "fmi2SerializeFMUstate", "c NULL", ERR, |a, c| fmi!(a.fmi2SerializeFMUstate(c, null_mut(), null_mut(), 0))),
        (Null, "fmi2DeSerializeFMUstate", "c NULL", ERR, |a, c| fmi!(a.fmi2DeSerializeFMUstate(c, null(), 0, &mut null_mut()))),
        (Null, "fmi2GetDirectionalDerivative", "c NULL", ERR, |a, c| fmi!(a.fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut()))),
        (Null, "fmi2SetRealInputDerivatives", "c NULL", ERR, |a, c| fmi!(a.fmi2SetRealInputDerivatives(c, null(), 0, null(), null()))),
        (Null, "fmi2GetRealOutputDerivatives", "c NULL", ERR, |a, c| fmi!(a.fmi2GetRealOutputDerivatives(c, null(), 0, null(), null_mut()))),
        (Null, "fmi2DoStep", "c NULL", ERR, |a, c| fmi!(a.fmi2DoStep(c, 0.0, 0.1, 1))),
        (Null, "fmi2CancelStep", "c NULL", ERR, |a, c| fmi!(a.fmi2CancelStep(c))),
        (Null, "fmi2GetStatus", "c NULL", ERR, |a, c| fmi!(a.fmi2GetStatus(c, fmi2StatusKind_fmi2DoStepStatus, &mut 0))),
        (Null, "fmi2GetRealStatus", "c NULL", ERR, |a, c| fmi!(a.fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut 0.0))),
        (Null, "fmi2GetIntegerStatus", "c NULL", ERR, |a, c| fmi!(a.fmi2GetIntegerStatus(c, fmi2StatusKind_fmi2DoStepStatus, &mut 0))),
        (Null, "fmi2GetBooleanStatus", "c NULL", ERR, |a, c| fmi!(a.fmi2GetBooleanStatus(c, fmi2StatusKind_fmi2Terminated, &mut 0))),
        (Null, "fmi2GetStringStatus", "c NULL", ERR, |a, c| fmi!(a.fmi2GetStringStatus(c, fmi2StatusKind_fmi2PendingStatus, &mut null()))),
        (Null, "fmi2FreeInstance", "c NULL is ignored", OK, |a, c| { fmi!(a.fmi2FreeInstance(c)); OK }),

        // ---- out of order ----
        (Inst, "fmi2DoStep", "before initialization", ERR, |a, c| fmi!(a.fmi2DoStep(c, 0.0, 0.1, 1))),
        (Init, "fmi2DoStep", "in initialization mode", ERR, |a, c| fmi!(a.fmi2DoStep(c, 0.0, 0.1, 1))),
        (Term, "fmi2DoStep", "after terminate", ERR, |a, c| fmi!(a.fmi2DoStep(c, 0.0, 0.1, 1))),
        (Err, "fmi2DoStep", "after a model error", ERR, |a, c| fmi!(a.fmi2DoStep(c, 0.0, 0.1, 1))),
        (Fatal, "fmi2DoStep", "after fatal", ERR, |a, c| fmi!(a.fmi2DoStep(c, 0.0, 0.1, 1))),
        (Step, "fmi2SetupExperiment", "after initialization", ERR, |a, c| fmi!(a.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0))),
        (Inst, "fmi2SetupExperiment", "startTime NaN", ERR, |a, c| fmi!(a.fmi2SetupExperiment(c, 0, 0.0, f64::NAN, 0, 0.0))),
        (Inst, "fmi2SetupExperiment", "stopTime < startTime", ERR, |a, c| fmi!(a.fmi2SetupExperiment(c, 0, 0.0, 1.0, 1, 0.5))),
        (Inst, "fmi2SetupExperiment", "stopTime +Inf", ERR, |a, c| fmi!(a.fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, f64::INFINITY))),
        (Init, "fmi2EnterInitializationMode", "twice", ERR, |a, c| fmi!(a.fmi2EnterInitializationMode(c))),
        (Step, "fmi2EnterInitializationMode", "after initialization", ERR, |a, c| fmi!(a.fmi2EnterInitializationMode(c))),
        (Inst, "fmi2ExitInitializationMode", "without enter", ERR, |a, c| fmi!(a.fmi2ExitInitializationMode(c))),
        (Step, "fmi2ExitInitializationMode", "twice", ERR, |a, c| fmi!(a.fmi2ExitInitializationMode(c))),
        (Fatal, "fmi2ExitInitializationMode", "after fatal", ERR, |a, c| fmi!(a.fmi2ExitInitializationMode(c))),
        (Inst, "fmi2Terminate", "before initialization", ERR, |a, c| fmi!(a.fmi2Terminate(c))),
        (Term, "fmi2Terminate", "twice", ERR, |a, c| fmi!(a.fmi2Terminate(c))),
        (Err, "fmi2Terminate", "after a model error (legal)", OK, |a, c| fmi!(a.fmi2Terminate(c))),
        (Fatal, "fmi2Terminate", "after fatal", ERR, |a, c| fmi!(a.fmi2Terminate(c))),
        (Term, "fmi2Reset", "after terminate (legal)", OK, |a, c| fmi!(a.fmi2Reset(c))),
        (Err, "fmi2Reset", "after a model error (legal)", OK, |a, c| fmi!(a.fmi2Reset(c))),
        (Fatal, "fmi2Reset", "after fatal", ERR, |a, c| fmi!(a.fmi2Reset(c))),
        (Err, "fmi2SetDebugLogging", "after a model error (legal)", OK, |a, c| fmi!(a.fmi2SetDebugLogging(c, 1, 0, null()))),
        (Fatal, "fmi2SetDebugLogging", "after fatal", ERR, |a, c| fmi!(a.fmi2SetDebugLogging(c, 1, 0, null()))),
        (Inst, "fmi2GetReal", "before initialization", ERR, |a, c| fmi!(a.fmi2GetReal(c, [H].as_ptr(), 1, [0.0].as_mut_ptr()))),
        (Init, "fmi2GetReal", "output in initialization mode (legal)", OK, |a, c| a.theta1(c).0),
        (Term, "fmi2GetReal", "after terminate (legal)", OK, |a, c| a.theta1(c).0),
        (Err, "fmi2GetReal", "after a model error (legal)", OK, |a, c| a.theta1(c).0),
        (Fatal, "fmi2GetReal", "after fatal", ERR, |a, c| fmi!(a.fmi2GetReal(c, [3u32].as_ptr(), 1, [0.0].as_mut_ptr()))),
        (Step, "fmi2SetReal", "fixed parameter after initialization", ERR, |a, c| fmi!(a.fmi2SetReal(c, [H].as_ptr(), 1, [0.25].as_ptr()))),
        (Init, "fmi2SetReal", "fixed parameter in initialization mode (legal)", OK, |a, c| fmi!(a.fmi2SetReal(c, [H].as_ptr(), 1, [0.25].as_ptr()))),
        (Term, "fmi2SetReal", "input after terminate", ERR, |a, c| fmi!(a.fmi2SetReal(c, [TAU1].as_ptr(), 1, [1.0].as_ptr()))),
        (Err, "fmi2SetReal", "input after a model error", ERR, |a, c| fmi!(a.fmi2SetReal(c, [TAU1].as_ptr(), 1, [1.0].as_ptr()))),
        (Fatal, "fmi2SetReal", "input after fatal", ERR, |a, c| fmi!(a.fmi2SetReal(c, [2u32].as_ptr(), 1, [1.0].as_ptr()))),
        (Step, "fmi2SetBoolean", "fixed parameter after initialization", ERR, |a, c| fmi!(a.fmi2SetBoolean(c, [HARD_STOPS].as_ptr(), 1, [1].as_ptr()))),
        (Inst, "fmi2SetBoolean", "fixed parameter before initialization (legal)", OK, |a, c| fmi!(a.fmi2SetBoolean(c, [HARD_STOPS].as_ptr(), 1, [1].as_ptr()))),
        (Err, "fmi2GetFMUstate", "after a model error (legal)", OK, |a, c| { let s = a.state(c); a.free_state(c, s); OK }),
        (Fatal, "fmi2GetFMUstate", "after fatal", ERR, |a, c| fmi!(a.fmi2GetFMUstate(c, &mut null_mut()))),
        (Fatal, "fmi2FreeFMUstate", "NULL after fatal (freeing is always legal)", OK, |a, c| fmi!(a.fmi2FreeFMUstate(c, null_mut()))),
        (Fatal, "fmi2SerializedFMUstateSize", "after fatal", ERR, |a, c| fmi!(a.fmi2SerializedFMUstateSize(c, null_mut(), &mut 0))),
        (Inst, "fmi2GetStatus", "before initialization", ERR, |a, c| fmi!(a.fmi2GetStatus(c, fmi2StatusKind_fmi2DoStepStatus, &mut 0))),
        (Fatal, "fmi2GetRealStatus", "after fatal", ERR, |a, c| fmi!(a.fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut 0.0))),
        (Err, "fmi2GetRealStatus", "lastSuccessfulTime after a model error", OK, |a, c| { let mut t = SENT; let r = fmi!(a.fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t)); if t == 0.0 { r } else { TOUCHED } }),

        // ---- fmi2SetDebugLogging ----
        (Step, "fmi2SetDebugLogging", "unknown category", ERR, |a, c| fmi!(a.fmi2SetDebugLogging(c, 1, 1, [c"logNope".as_ptr()].as_ptr()))),
        (Step, "fmi2SetDebugLogging", "known then unknown category", ERR, |a, c| fmi!(a.fmi2SetDebugLogging(c, 1, 2, [c"logAll".as_ptr(), c"".as_ptr()].as_ptr()))),
        (Step, "fmi2SetDebugLogging", "known category", OK, |a, c| fmi!(a.fmi2SetDebugLogging(c, 1, 1, [c"logStatusError".as_ptr()].as_ptr()))),
        (Step, "fmi2SetDebugLogging", "off, known category", OK, |a, c| fmi!(a.fmi2SetDebugLogging(c, 0, 1, [c"logAll".as_ptr()].as_ptr()))),
        (Step, "fmi2SetDebugLogging", "categories NULL, n = 1", ERR, |a, c| fmi!(a.fmi2SetDebugLogging(c, 1, 1, null()))),
        (Step, "fmi2SetDebugLogging", "a NULL category name", ERR, |a, c| fmi!(a.fmi2SetDebugLogging(c, 1, 1, [null()].as_ptr()))),
        (Step, "fmi2SetDebugLogging", "n = 0, categories unmapped", OK, |a, c| fmi!(a.fmi2SetDebugLogging(c, 1, 0, bad()))),
        (Step, "fmi2SetDebugLogging", "n = 2^40, one category", ERR, |a, c| fmi!(a.fmi2SetDebugLogging(c, 1, HUGE, [c"logAll".as_ptr()].as_ptr()))),
        (Step, "fmi2SetDebugLogging", "n = usize::MAX, categories NULL", ERR, |a, c| fmi!(a.fmi2SetDebugLogging(c, 1, usize::MAX, null()))),

        // ---- fmi2GetReal ----
        (Step, "fmi2GetReal", "valid", OK, |a, c| a.theta1(c).0),
        (Step, "fmi2GetReal", "vr NULL, n = 1", ERR, |a, c| fmi!(a.fmi2GetReal(c, null(), 1, [0.0].as_mut_ptr()))),
        (Step, "fmi2GetReal", "value NULL, n = 1", ERR, |a, c| fmi!(a.fmi2GetReal(c, [THETA1].as_ptr(), 1, null_mut()))),
        (Step, "fmi2GetReal", "both NULL, n = 1", ERR, |a, c| fmi!(a.fmi2GetReal(c, null(), 1, null_mut()))),
        (Step, "fmi2GetReal", "both NULL, n = 0", OK, |a, c| fmi!(a.fmi2GetReal(c, null(), 0, null_mut()))),
        (Step, "fmi2GetReal", "both unmapped, n = 0", OK, |a, c| fmi!(a.fmi2GetReal(c, bad(), 0, bad()))),
        (Step, "fmi2GetReal", "n = 0 writes nothing", OK, |a, c| { let mut v = [SENT]; let r = fmi!(a.fmi2GetReal(c, [THETA1].as_ptr(), 0, v.as_mut_ptr())); if v[0] == SENT { r } else { TOUCHED } }),
        (Step, "fmi2GetReal", "unknown vr 9999", ERR, |a, c| fmi!(a.fmi2GetReal(c, [UNKNOWN].as_ptr(), 1, [0.0].as_mut_ptr()))),
        (Step, "fmi2GetReal", "vr u32::MAX", ERR, |a, c| fmi!(a.fmi2GetReal(c, [u32::MAX].as_ptr(), 1, [0.0].as_mut_ptr()))),
        (Step, "fmi2GetReal", "valid then unknown vr", ERR, |a, c| fmi!(a.fmi2GetReal(c, [THETA1, UNKNOWN].as_ptr(), 2, [0.0; 2].as_mut_ptr()))),
        (Step, "fmi2GetReal", "Boolean vr", ERR, |a, c| fmi!(a.fmi2GetReal(c, [SINGULAR].as_ptr(), 1, [0.0].as_mut_ptr()))),
        (Step, "fmi2GetReal", "n = usize::MAX, NULL arrays", ERR, |a, c| fmi!(a.fmi2GetReal(c, null(), usize::MAX, null_mut()))),
        (Step, "fmi2GetReal", "n = 1e12, NULL arrays", ERR, |a, c| fmi!(a.fmi2GetReal(c, null(), 1_000_000_000_000, null_mut()))),
        (Step, "fmi2GetReal", "n = 2^40, unmapped arrays", ERR, |a, c| fmi!(a.fmi2GetReal(c, bad(), HUGE, bad()))),
        (Step, "fmi2GetReal", "n = 2^40, arrays of 1", ERR, |a, c| fmi!(a.fmi2GetReal(c, [THETA1].as_ptr(), HUGE, [0.0].as_mut_ptr()))),
        (Step, "fmi2GetReal", "n = usize::MAX, arrays of 1", ERR, |a, c| fmi!(a.fmi2GetReal(c, [THETA1].as_ptr(), usize::MAX, [0.0].as_mut_ptr()))),
        (Step, "fmi2GetReal", "n = limit + 1, arrays of 1", ERR, |a, c| fmi!(a.fmi2GetReal(c, [THETA1].as_ptr(), LIMIT + 1, [0.0].as_mut_ptr()))),
        (Step, "fmi2GetReal", "n = limit, arrays of limit (legal)", OK, |a, c| { let mut v = vec![SENT; LIMIT]; let r = fmi!(a.fmi2GetReal(c, vec![THETA1; LIMIT].as_ptr(), LIMIT, v.as_mut_ptr())); if v.iter().all(|&x| x == v[0] && x != SENT) { r } else { TOUCHED } }),

        // ---- fmi2GetInteger (delta_robot has no Integer variables) ----
        (Step, "fmi2GetInteger", "Real vr", ERR, |a, c| fmi!(a.fmi2GetInteger(c, [H].as_ptr(), 1, [0].as_mut_ptr()))),
        (Step, "fmi2GetInteger", "unknown vr 9999", ERR, |a, c| fmi!(a.fmi2GetInteger(c, [UNKNOWN].as_ptr(), 1, [0].as_mut_ptr()))),
        (Step, "fmi2GetInteger", "value NULL, n = 1", ERR, |a, c| fmi!(a.fmi2GetInteger(c, [H].as_ptr(), 1, null_mut()))),
        (Step, "fmi2GetInteger", "n = 0, unmapped arrays", OK, |a, c| fmi!(a.fmi2GetInteger(c, bad(), 0, bad()))),
        (Step, "fmi2GetInteger", "n = 2^40, arrays of 1", ERR, |a, c| fmi!(a.fmi2GetInteger(c, [H].as_ptr(), HUGE, [0].as_mut_ptr()))),

        // ---- fmi2GetBoolean ----
        (Step, "fmi2GetBoolean", "valid", OK, |a, c| fmi!(a.fmi2GetBoolean(c, [SINGULAR].as_ptr(), 1, [7].as_mut_ptr()))),
        (Step, "fmi2GetBoolean", "Real vr", ERR, |a, c| fmi!(a.fmi2GetBoolean(c, [THETA1].as_ptr(), 1, [0].as_mut_ptr()))),
        (Step, "fmi2GetBoolean", "unknown vr 9999", ERR, |a, c| fmi!(a.fmi2GetBoolean(c, [UNKNOWN].as_ptr(), 1, [0].as_mut_ptr()))),
        (Step, "fmi2GetBoolean", "vr NULL, n = 1", ERR, |a, c| fmi!(a.fmi2GetBoolean(c, null(), 1, [0].as_mut_ptr()))),
        (Step, "fmi2GetBoolean", "n = 0, NULL arrays", OK, |a, c| fmi!(a.fmi2GetBoolean(c, null(), 0, null_mut()))),
        (Step, "fmi2GetBoolean", "n = usize::MAX, arrays of 1", ERR, |a, c| fmi!(a.fmi2GetBoolean(c, [SINGULAR].as_ptr(), usize::MAX, [0].as_mut_ptr()))),

        // ---- fmi2GetString (no String variables) ----
        (Step, "fmi2GetString", "n = 0, NULL arrays", OK, |a, c| fmi!(a.fmi2GetString(c, null(), 0, null_mut()))),
        (Step, "fmi2GetString", "Real vr", ERR, |a, c| fmi!(a.fmi2GetString(c, [H].as_ptr(), 1, [null()].as_mut_ptr()))),
        (Step, "fmi2GetString", "vr NULL, n = 1", ERR, |a, c| fmi!(a.fmi2GetString(c, null(), 1, [null()].as_mut_ptr()))),
        (Step, "fmi2GetString", "value NULL, n = 1", ERR, |a, c| fmi!(a.fmi2GetString(c, [H].as_ptr(), 1, null_mut()))),
        (Step, "fmi2GetString", "n = 2^40, arrays of 1", ERR, |a, c| fmi!(a.fmi2GetString(c, [H].as_ptr(), HUGE, [null()].as_mut_ptr()))),

        // ---- fmi2SetReal ----
        (Step, "fmi2SetReal", "input (legal)", OK, |a, c| fmi!(a.fmi2SetReal(c, [TAU1].as_ptr(), 1, [0.5].as_ptr()))),
        (Step, "fmi2SetReal", "vr NULL, n = 1", ERR, |a, c| fmi!(a.fmi2SetReal(c, null(), 1, [0.5].as_ptr()))),
        (Step, "fmi2SetReal", "value NULL, n = 1", ERR, |a, c| fmi!(a.fmi2SetReal(c, [TAU1].as_ptr(), 1, null()))),
        (Step, "fmi2SetReal", "n = 0, unmapped arrays", OK, |a, c| fmi!(a.fmi2SetReal(c, bad(), 0, bad()))),
        (Step, "fmi2SetReal", "output vr", ERR, |a, c| fmi!(a.fmi2SetReal(c, [THETA1].as_ptr(), 1, [0.5].as_ptr()))),
        (Step, "fmi2SetReal", "unknown vr 9999", ERR, |a, c| fmi!(a.fmi2SetReal(c, [UNKNOWN].as_ptr(), 1, [0.5].as_ptr()))),
        (Step, "fmi2SetReal", "Boolean vr", ERR, |a, c| fmi!(a.fmi2SetReal(c, [HARD_STOPS].as_ptr(), 1, [1.0].as_ptr()))),
        (Step, "fmi2SetReal", "NaN", ERR, |a, c| fmi!(a.fmi2SetReal(c, [TAU1].as_ptr(), 1, [f64::NAN].as_ptr()))),
        (Step, "fmi2SetReal", "+Inf", ERR, |a, c| fmi!(a.fmi2SetReal(c, [TAU1].as_ptr(), 1, [f64::INFINITY].as_ptr()))),
        (Step, "fmi2SetReal", "-Inf", ERR, |a, c| fmi!(a.fmi2SetReal(c, [TAU1].as_ptr(), 1, [f64::NEG_INFINITY].as_ptr()))),
        (Step, "fmi2SetReal", "valid then unknown vr: nothing applied", ERR, |a, c| { let r = fmi!(a.fmi2SetReal(c, [TAU1, UNKNOWN].as_ptr(), 2, [5.0, 0.0].as_ptr())); let mut v = [SENT]; fmi!(a.fmi2GetReal(c, [TAU1].as_ptr(), 1, v.as_mut_ptr())); if v[0] == 0.0 { r } else { TOUCHED } }),
        (Step, "fmi2SetReal", "n = usize::MAX, NULL arrays", ERR, |a, c| fmi!(a.fmi2SetReal(c, null(), usize::MAX, null()))),
        (Step, "fmi2SetReal", "n = 2^40, unmapped arrays", ERR, |a, c| fmi!(a.fmi2SetReal(c, bad(), HUGE, bad()))),
        (Step, "fmi2SetReal", "n = 2^40, arrays of 1", ERR, |a, c| fmi!(a.fmi2SetReal(c, [TAU1].as_ptr(), HUGE, [0.5].as_ptr()))),
        (Step, "fmi2SetReal", "n = limit + 1, arrays of 1", ERR, |a, c| fmi!(a.fmi2SetReal(c, [TAU1].as_ptr(), LIMIT + 1, [0.5].as_ptr()))),

        // ---- fmi2SetInteger ----
        (Step, "fmi2SetInteger", "Real vr", ERR, |a, c| fmi!(a.fmi2SetInteger(c, [TAU1].as_ptr(), 1, [1].as_ptr()))),
        (Step, "fmi2SetInteger", "unknown vr 9999", ERR, |a, c| fmi!(a.fmi2SetInteger(c, [UNKNOWN].as_ptr(), 1, [1].as_ptr()))),
        (Step, "fmi2SetInteger", "value NULL, n = 1", ERR, |a, c| fmi!(a.fmi2SetInteger(c, [TAU1].as_ptr(), 1, null()))),
        (Step, "fmi2SetInteger", "n = 0, NULL arrays", OK, |a, c| fmi!(a.fmi2SetInteger(c, null(), 0, null()))),
        (Step, "fmi2SetInteger", "n = 2^40, arrays of 1", ERR, |a, c| fmi!(a.fmi2SetInteger(c, [TAU1].as_ptr(), HUGE, [1].as_ptr()))),

        // ---- fmi2SetBoolean ----
        (Step, "fmi2SetBoolean", "output vr", ERR, |a, c| fmi!(a.fmi2SetBoolean(c, [SINGULAR].as_ptr(), 1, [1].as_ptr()))),
        (Step, "fmi2SetBoolean", "Real vr", ERR, |a, c| fmi!(a.fmi2SetBoolean(c, [TAU1].as_ptr(), 1, [1].as_ptr()))),
        (Step, "fmi2SetBoolean", "vr NULL, n = 1", ERR, |a, c| fmi!(a.fmi2SetBoolean(c, null(), 1, [1].as_ptr()))),
        (Step, "fmi2SetBoolean", "n = 0, unmapped arrays", OK, |a, c| fmi!(a.fmi2SetBoolean(c, bad(), 0, bad()))),
        (Step, "fmi2SetBoolean", "n = usize::MAX, arrays of 1", ERR, |a, c| fmi!(a.fmi2SetBoolean(c, [HARD_STOPS].as_ptr(), usize::MAX, [1].as_ptr()))),

        // ---- fmi2SetString ----
        (Step, "fmi2SetString", "n = 0, NULL arrays", OK, |a, c| fmi!(a.fmi2SetString(c, null(), 0, null()))),
        (Step, "fmi2SetString", "Real vr", ERR, |a, c| fmi!(a.fmi2SetString(c, [TAU1].as_ptr(), 1, [c"x".as_ptr()].as_ptr()))),
        (Step, "fmi2SetString", "value NULL, n = 1", ERR, |a, c| fmi!(a.fmi2SetString(c, [TAU1].as_ptr(), 1, null()))),
        (Step, "fmi2SetString", "n = 2^40, arrays of 1", ERR, |a, c| fmi!(a.fmi2SetString(c, [TAU1].as_ptr(), HUGE, [c"x".as_ptr()].as_ptr()))),

        // ---- FMU state ----
        (Step, "fmi2GetFMUstate", "FMUstate pointer NULL", ERR, |a, c| fmi!(a.fmi2GetFMUstate(c, null_mut()))),
        (Step, "fmi2GetFMUstate", "into an existing state (legal)", OK, |a, c| { let mut s = a.state(c); let r = fmi!(a.fmi2GetFMUstate(c, &mut s)); a.free_state(c, s); r }),
        (Step, "fmi2SetFMUstate", "FMUstate NULL", ERR, |a, c| fmi!(a.fmi2SetFMUstate(c, null_mut()))),
        (Step, "fmi2SetFMUstate", "round trip (legal)", OK, |a, c| { let s = a.state(c); let r = fmi!(a.fmi2SetFMUstate(c, s)); a.free_state(c, s); r }),
        (Step, "fmi2FreeFMUstate", "FMUstate pointer NULL", OK, |a, c| fmi!(a.fmi2FreeFMUstate(c, null_mut()))),
        (Step, "fmi2FreeFMUstate", "*FMUstate NULL", OK, |a, c| fmi!(a.fmi2FreeFMUstate(c, &mut null_mut()))),
        (Step, "fmi2SerializedFMUstateSize", "FMUstate NULL", ERR, |a, c| fmi!(a.fmi2SerializedFMUstateSize(c, null_mut(), &mut 0))),
        (Step, "fmi2SerializedFMUstateSize", "size pointer NULL", ERR, |a, c| { let s = a.state(c); let r = fmi!(a.fmi2SerializedFMUstateSize(c, s, null_mut())); a.free_state(c, s); r }),
        (Step, "fmi2SerializeFMUstate", "FMUstate NULL", ERR, |a, c| fmi!(a.fmi2SerializeFMUstate(c, null_mut(), [0; 8].as_mut_ptr(), 8))),
        (Step, "fmi2SerializeFMUstate", "buffer NULL, size 2^40", ERR, |a, c| { let s = a.state(c); let r = fmi!(a.fmi2SerializeFMUstate(c, s, null_mut(), HUGE)); a.free_state(c, s); r }),
        (Step, "fmi2SerializeFMUstate", "buffer of 8 bytes, too small", ERR, |a, c| { let s = a.state(c); let mut b = [0 as c_char; 8]; let r = fmi!(a.fmi2SerializeFMUstate(c, s, b.as_mut_ptr(), 8)); a.free_state(c, s); if b == [0; 8] { r } else { TOUCHED } }),
        (Step, "fmi2SerializeFMUstate", "size 0, buffer unmapped", ERR, |a, c| { let s = a.state(c); let r = fmi!(a.fmi2SerializeFMUstate(c, s, bad(), 0)); a.free_state(c, s); r }),
        (Step, "fmi2DeSerializeFMUstate", "round trip (legal)", OK, |a, c| a.deser(c, |_| {})),
        (Step, "fmi2DeSerializeFMUstate", "over an existing state (legal)", OK, |a, c| { let b = a.bytes(c); let mut s = a.state(c); let r = fmi!(a.fmi2DeSerializeFMUstate(c, b.as_ptr().cast(), b.len(), &mut s)); a.free_state(c, s); r }),
        (Step, "fmi2DeSerializeFMUstate", "buffer NULL, size 16", ERR, |a, c| fmi!(a.fmi2DeSerializeFMUstate(c, null(), 16, &mut null_mut()))),
        (Step, "fmi2DeSerializeFMUstate", "size 0, buffer unmapped", ERR, |a, c| fmi!(a.fmi2DeSerializeFMUstate(c, bad(), 0, &mut null_mut()))),
        (Step, "fmi2DeSerializeFMUstate", "FMUstate pointer NULL", ERR, |a, c| { let b = a.bytes(c); fmi!(a.fmi2DeSerializeFMUstate(c, b.as_ptr().cast(), b.len(), null_mut())) }),
        (Step, "fmi2DeSerializeFMUstate", "64 garbage bytes", ERR, |a, c| a.deser(c, |b| *b = (0..64).map(|i| (i * 37 + 11) as u8).collect())),
        (Step, "fmi2DeSerializeFMUstate", "all bytes 0xff", ERR, |a, c| a.deser(c, |b| b.fill(0xff))),
        (Step, "fmi2DeSerializeFMUstate", "truncated by 1 byte", ERR, |a, c| a.deser(c, |b| { b.pop(); })),
        (Step, "fmi2DeSerializeFMUstate", "truncated to 8 bytes", ERR, |a, c| a.deser(c, |b| b.truncate(8))),
        (Step, "fmi2DeSerializeFMUstate", "truncated to 3 bytes", ERR, |a, c| a.deser(c, |b| b.truncate(3))),
        (Step, "fmi2DeSerializeFMUstate", "1 trailing byte", ERR, |a, c| a.deser(c, |b| b.push(0))),
        (Step, "fmi2DeSerializeFMUstate", "magic changed", ERR, |a, c| a.deser(c, |b| b[0] ^= 1)),
        (Step, "fmi2DeSerializeFMUstate", "format changed", ERR, |a, c| a.deser(c, |b| b[8] ^= 1)),
        (Step, "fmi2DeSerializeFMUstate", "GUID tag changed", ERR, |a, c| a.deser(c, |b| b[16] ^= 1)),
        (Step, "fmi2DeSerializeFMUstate", "state byte 9", ERR, |a, c| a.deser(c, |b| b[24] = 9)),
        (Step, "fmi2DeSerializeFMUstate", "value slot count changed", ERR, |a, c| a.deser(c, |b| b[50] ^= 1)),
        (Step, "fmi2DeSerializeFMUstate", "first value kind 7", ERR, |a, c| a.deser(c, |b| b[58] = 7)),
        (Step, "fmi2DeSerializeFMUstate", "stop-time flag byte 2", ERR, |a, c| a.deser(c, |b| b[41] = 2)),
        (Step, "fmi2DeSerializeFMUstate", "model state length 2^40", ERR, |a, c| a.deser(c, |b| { let at = model_len_at(b); b[at..at + 8].copy_from_slice(&(HUGE as u64).to_le_bytes()) })),
        (Step, "fmi2DeSerializeFMUstate", "model state length u64::MAX", ERR, |a, c| a.deser(c, |b| { let at = model_len_at(b); b[at..at + 8].fill(0xff) })),
        (Step, "fmi2DeSerializeFMUstate", "model state 1 byte short", ERR, |a, c| a.deser(c, |b| { let at = model_len_at(b); let n = u64::from_le_bytes(b[at..at + 8].try_into().unwrap()); b[at..at + 8].copy_from_slice(&(n - 1).to_le_bytes()); b.pop(); })),

        // ---- optional functions we do not provide ----
        (Step, "fmi2GetDirectionalDerivative", "NULL arrays", ERR, |a, c| fmi!(a.fmi2GetDirectionalDerivative(c, null(), 1, null(), 1, null(), null_mut()))),
        (Step, "fmi2GetDirectionalDerivative", "n = 2^40, unmapped arrays", ERR, |a, c| fmi!(a.fmi2GetDirectionalDerivative(c, bad(), HUGE, bad(), HUGE, bad(), bad()))),
        (Inst, "fmi2GetDirectionalDerivative", "before initialization", ERR, |a, c| fmi!(a.fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut()))),
        (Step, "fmi2SetRealInputDerivatives", "n = 2^40, unmapped arrays", ERR, |a, c| fmi!(a.fmi2SetRealInputDerivatives(c, bad(), HUGE, bad(), bad()))),
        (Term, "fmi2SetRealInputDerivatives", "after terminate", ERR, |a, c| fmi!(a.fmi2SetRealInputDerivatives(c, null(), 0, null(), null()))),
        (Step, "fmi2GetRealOutputDerivatives", "n = 2^40, unmapped arrays", ERR, |a, c| fmi!(a.fmi2GetRealOutputDerivatives(c, bad(), HUGE, bad(), bad()))),
        (Inst, "fmi2GetRealOutputDerivatives", "before initialization", ERR, |a, c| fmi!(a.fmi2GetRealOutputDerivatives(c, null(), 0, null(), null_mut()))),
        (Step, "fmi2CancelStep", "no step pending", ERR, |a, c| fmi!(a.fmi2CancelStep(c))),
        (Inst, "fmi2CancelStep", "before initialization", ERR, |a, c| fmi!(a.fmi2CancelStep(c))),

        // ---- fmi2DoStep arguments ----
        (Step, "fmi2DoStep", "valid", OK, |a, c| fmi!(a.fmi2DoStep(c, 0.0, 0.001, 1))),
        (Step, "fmi2DoStep", "h = 0", ERR, |a, c| fmi!(a.fmi2DoStep(c, 0.0, 0.0, 1))),
        (Step, "fmi2DoStep", "h < 0", ERR, |a, c| fmi!(a.fmi2DoStep(c, 0.0, -0.001, 1))),
        (Step, "fmi2DoStep", "h NaN", ERR, |a, c| fmi!(a.fmi2DoStep(c, 0.0, f64::NAN, 1))),
        (Step, "fmi2DoStep", "h +Inf", ERR, |a, c| fmi!(a.fmi2DoStep(c, 0.0, f64::INFINITY, 1))),
        (Step, "fmi2DoStep", "t not the FMU's time", ERR, |a, c| fmi!(a.fmi2DoStep(c, 1.0, 0.001, 1))),
        (Step, "fmi2DoStep", "t NaN", ERR, |a, c| fmi!(a.fmi2DoStep(c, f64::NAN, 0.001, 1))),

        // ---- fmi2Get*Status: bad kinds, NULL values ----
        (Step, "fmi2GetStatus", "doStepStatus (none pending)", DISCARD, |a, c| fmi!(a.fmi2GetStatus(c, fmi2StatusKind_fmi2DoStepStatus, &mut 0))),
        (Step, "fmi2GetStatus", "kind 99", DISCARD, |a, c| fmi!(a.fmi2GetStatus(c, 99, &mut 0))),
        (Step, "fmi2GetStatus", "kind u32::MAX", DISCARD, |a, c| fmi!(a.fmi2GetStatus(c, u32::MAX, &mut 0))),
        (Step, "fmi2GetStatus", "value NULL", ERR, |a, c| fmi!(a.fmi2GetStatus(c, fmi2StatusKind_fmi2DoStepStatus, null_mut()))),
        (Step, "fmi2GetRealStatus", "lastSuccessfulTime (legal)", OK, |a, c| fmi!(a.fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut 0.0))),
        (Step, "fmi2GetRealStatus", "doStepStatus, wrong type", DISCARD, |a, c| fmi!(a.fmi2GetRealStatus(c, fmi2StatusKind_fmi2DoStepStatus, &mut 0.0))),
        (Step, "fmi2GetRealStatus", "kind 99", DISCARD, |a, c| fmi!(a.fmi2GetRealStatus(c, 99, &mut 0.0))),
        (Step, "fmi2GetRealStatus", "value NULL", ERR, |a, c| fmi!(a.fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, null_mut()))),
        (Step, "fmi2GetIntegerStatus", "doStepStatus", DISCARD, |a, c| fmi!(a.fmi2GetIntegerStatus(c, fmi2StatusKind_fmi2DoStepStatus, &mut 0))),
        (Step, "fmi2GetIntegerStatus", "kind 99", DISCARD, |a, c| fmi!(a.fmi2GetIntegerStatus(c, 99, &mut 0))),
        (Step, "fmi2GetIntegerStatus", "value NULL", ERR, |a, c| fmi!(a.fmi2GetIntegerStatus(c, 0, null_mut()))),
        (Step, "fmi2GetBooleanStatus", "terminated (legal)", OK, |a, c| { let mut v = 7; let r = fmi!(a.fmi2GetBooleanStatus(c, fmi2StatusKind_fmi2Terminated, &mut v)); if v == 0 { r } else { TOUCHED } }),
        (Step, "fmi2GetBooleanStatus", "kind 99", DISCARD, |a, c| fmi!(a.fmi2GetBooleanStatus(c, 99, &mut 0))),
        (Step, "fmi2GetBooleanStatus", "value NULL", ERR, |a, c| fmi!(a.fmi2GetBooleanStatus(c, fmi2StatusKind_fmi2Terminated, null_mut()))),
        (Step, "fmi2GetStringStatus", "pendingStatus (none pending)", DISCARD, |a, c| fmi!(a.fmi2GetStringStatus(c, fmi2StatusKind_fmi2PendingStatus, &mut null()))),
        (Step, "fmi2GetStringStatus", "kind u32::MAX", DISCARD, |a, c| fmi!(a.fmi2GetStringStatus(c, u32::MAX, &mut null()))),
        (Step, "fmi2GetStringStatus", "value NULL", ERR, |a, c| fmi!(a.fmi2GetStringStatus(c, fmi2StatusKind_fmi2PendingStatus, null_mut()))),

        // ---- plain life cycle, once each (legal) ----
        (Inst, "fmi2SetupExperiment", "valid", OK, |a, c| fmi!(a.fmi2SetupExperiment(c, 1, 1e-6, 0.0, 1, 1.0))),
        (Inst, "fmi2EnterInitializationMode", "valid", OK, |a, c| fmi!(a.fmi2EnterInitializationMode(c))),
        (Init, "fmi2ExitInitializationMode", "valid", OK, |a, c| fmi!(a.fmi2ExitInitializationMode(c))),
        (Step, "fmi2Terminate", "valid", OK, |a, c| fmi!(a.fmi2Terminate(c))),
        (Step, "fmi2Reset", "valid", OK, |a, c| fmi!(a.fmi2Reset(c))),
        (Step, "fmi2FreeInstance", "valid", OK, |a, c| { fmi!(a.fmi2FreeInstance(c)); OK }),
    ]
}

fn non_ok_line<'a>(new: &'a [LogLine], func: &str) -> Option<&'a LogLine> {
    // fmi-sys maps fmi2OK to Info; anything else is a warning, discard (Trace) or error.
    new.iter()
        .find(|(_, level, msg)| *level != log::Level::Info && msg.contains(func))
}

#[test]
fn every_function_survives_abuse_and_logs_why() {
    capture_logs();
    let cases = cases();
    let mut failures = Vec::new();
    // The other tests of this file call these three.
    let mut called = BTreeSet::from(["fmi2Instantiate", "fmi2GetTypesPlatform", "fmi2GetVersion"]);
    for (k, &(at, func, what, want, call)) in cases.iter().enumerate() {
        assert!(
            NAMES.contains(&func),
            "case {k}: {func} is not an FMI function"
        );
        called.insert(func);
        let api = if at == At::Fatal {
            first_order()
        } else {
            delta()
        };
        let name = unique(&format!("abuse-{k}"));
        let c = if at == At::Null {
            null_mut()
        } else {
            api.bring(&name, at)
        };
        let before = logs(&name).len();
        let got = call(api, c);
        let new = logs(&name).split_off(before);
        let id = format!("case {k} ({at:?}) {func}: {what}");
        if got != want {
            failures.push(format!("{id}: status {got}, expected {want}; log: {new:?}"));
        }
        if got != OK && at != At::Null && non_ok_line(&new, func).is_none() {
            failures.push(format!(
                "{id}: status {got} without a log line naming {func}; log: {new:?}"
            ));
        }
        if at == At::Step && got == ERR {
            // A rejected call changes nothing: the instance still works.
            let (r, theta) = api.theta1(c);
            if r != OK || !theta.is_finite() {
                failures.push(format!(
                    "{id}: instance unusable afterwards (fmi2GetReal -> {r}, {theta})"
                ));
            }
        }
        if !c.is_null() && func != "fmi2FreeInstance" {
            fmi!(api.fmi2FreeInstance(c));
        }
    }
    let missing: Vec<_> = NAMES.iter().filter(|n| !called.contains(*n)).collect();
    assert!(missing.is_empty(), "functions no case calls: {missing:?}");
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}

#[test]
fn types_platform_and_version() {
    for api in [delta(), first_order()] {
        let p = fmi!(api.fmi2GetTypesPlatform());
        let v = fmi!(api.fmi2GetVersion());
        assert!(!p.is_null() && !v.is_null());
        // SAFETY: non-null, NUL-terminated static strings (FMI 2.0 §2.1.4).
        let (ps, vs) = unsafe { (CStr::from_ptr(p), CStr::from_ptr(v)) };
        assert_eq!(ps, c"default");
        assert_eq!(vs, c"2.0");
        assert_eq!(
            p,
            fmi!(api.fmi2GetTypesPlatform()),
            "a static string, the same every call"
        );
        assert_eq!(v, fmi!(api.fmi2GetVersion()));
    }
}

/// (what, instance name (None = NULL), fmuType, GUID (None = NULL), callbacks, accepted,
/// log line expected under that name)
type InstantiateCase<'a> = (
    &'static str,
    Option<&'static str>,
    fmi2Type,
    Option<&'a CStr>,
    *const fmi2CallbackFunctions,
    bool,
    bool,
);

/// fmi2Instantiate with bad arguments: NULL (never a crash), and a log line naming
/// fmi2Instantiate whenever there is a logger to send it to.
#[test]
fn instantiate_rejects_bad_arguments() {
    capture_logs();
    let a = delta();
    let no_logger = fmi2CallbackFunctions {
        logger: None,
        ..CALLBACKS.0
    };
    let wrong_guid = c"{00000000-0000-0000-0000-000000000000}";
    #[rustfmt::skip]
    let cases: [InstantiateCase; 9] = [
        ("callbacks NULL", Some("inst-a"), fmi2Type_fmi2CoSimulation, Some(&a.guid), null(), false, false),
        ("logger NULL", Some("inst-b"), fmi2Type_fmi2CoSimulation, Some(&a.guid), &no_logger, false, false),
        ("instanceName NULL", None, fmi2Type_fmi2CoSimulation, Some(&a.guid), &CALLBACKS.0, false, true),
        ("instanceName empty", Some(""), fmi2Type_fmi2CoSimulation, Some(&a.guid), &CALLBACKS.0, false, true),
        ("Model Exchange", Some("inst-c"), fmi2Type_fmi2ModelExchange, Some(&a.guid), &CALLBACKS.0, false, true),
        ("fmuType 7", Some("inst-d"), 7, Some(&a.guid), &CALLBACKS.0, false, true),
        ("GUID NULL", Some("inst-e"), fmi2Type_fmi2CoSimulation, None, &CALLBACKS.0, false, true),
        ("GUID of another FMU", Some("inst-f"), fmi2Type_fmi2CoSimulation, Some(wrong_guid), &CALLBACKS.0, false, true),
        ("valid, resourceLocation NULL", Some("inst-g"), fmi2Type_fmi2CoSimulation, Some(&a.guid), &CALLBACKS.0, true, false),
    ];
    let mut failures = Vec::new();
    for (what, name, ty, guid, functions, accepted, logged) in cases {
        // NULL and "" both reach the logger as "" (empty names are not unique: count lines).
        let name = name.map(|n| {
            if n.is_empty() {
                String::new()
            } else {
                unique(n)
            }
        });
        let cname = name.as_deref().map(|n| CString::new(n).unwrap());
        let key = name.clone().unwrap_or_default();
        let before = logs(&key).len();
        let c = fmi!(a.fmi2Instantiate(
            cname.as_ref().map_or(null(), |n| n.as_ptr()),
            ty,
            guid.map_or(null(), CStr::as_ptr),
            null(),
            functions,
            1,
            0,
        ));
        let new = logs(&key).split_off(before);
        if c.is_null() == accepted {
            failures.push(format!(
                "{what}: accepted = {}, expected {accepted}",
                !c.is_null()
            ));
        }
        if logged && non_ok_line(&new, "fmi2Instantiate").is_none() {
            failures.push(format!(
                "{what}: no log line naming fmi2Instantiate: {new:?}"
            ));
        }
        if !c.is_null() {
            fmi!(a.fmi2FreeInstance(c));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// With loggingOn = fmi2False, errors are still reported (the categories only gate the rest).
#[test]
fn errors_are_logged_with_logging_off() {
    capture_logs();
    let a = delta();
    let name = unique("quiet");
    let c = a.instantiate(&CString::new(name.clone()).unwrap(), false);
    assert!(!c.is_null());
    assert_eq!(fmi!(a.fmi2DoStep(c, 0.0, 0.1, 1)), ERR);
    assert_eq!(
        fmi!(a.fmi2SetReal(c, [TAU1].as_ptr(), LIMIT + 1, [0.0].as_ptr())),
        ERR
    );
    let lines = logs(&name);
    assert!(non_ok_line(&lines, "fmi2DoStep").is_some(), "{lines:?}");
    assert!(
        lines.iter().any(|l| l
            .2
            .contains(&format!("exceeds the limit of {LIMIT} values per call"))),
        "{lines:?}"
    );
    fmi!(a.fmi2FreeInstance(c));
}
