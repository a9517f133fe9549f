//! The fmi3* entry points (FMI 3.0 Co-Simulation), generic over the model; `export_fmi2!`
//! wraps each in a `#[unsafe(no_mangle)] extern "C"` function checked against the typedef of
//! the FMI 3.0 header, beside the fmi2* ones (one library, both standards). The checks are
//! those of `export.rs` (null, counts, state, `catch_unwind`), whose helpers this reuses.

use crate::export::{
    catch_silently, check_count, guarded, in_slice, instance, null_args, out_slice,
    silence_panic_output, tag_of, with,
};
use crate::instance::{Boolean3, Callbacks, Instance, Integer, OK, Real, Scalar, Se, Status};
use crate::log::{self, Level, Logger, Sink};
use crate::model::Model;
use crate::state::Call3;
use crate::sys3 as s3;
use std::ffi::{CStr, CString, c_char, c_void};

/// fmi3GetVersion.
pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// fmi3InstantiateCoSimulation: checks the instantiation token and eventModeUsed (only with
/// hasEventMode, i.e. periodic models); NULL (with a log line when a logger exists) on failure.
/// earlyReturnAllowed and the intermediate-update callback are accepted and never used
/// (providesIntermediateUpdate is false, fmi3DoStep never returns early).
///
/// # Safety
/// Pointer arguments are null or valid as the FMI 3.0 standard requires.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_cs<M: Model>(
    model_identifier: &str,
    instance_name: s3::fmi3String,
    token: s3::fmi3String,
    event_mode_used: bool,
    logging_on: bool,
    env: s3::fmi3InstanceEnvironment,
    log_message: s3::fmi3LogMessageCallback,
) -> s3::fmi3Instance {
    // SAFETY: forwarded under the same contract.
    unsafe {
        instantiate3::<M>(
            model_identifier,
            instance_name,
            token,
            logging_on,
            env,
            log_message,
            Kind::Cs { event_mode_used },
        )
    }
}

/// fmi3InstantiateScheduledExecution (FMI 3.0 §5.2.1): the token as for Co-Simulation; the
/// model must have clocks (partitions, or the clock of a periodic model). The three callbacks
/// are kept in the instance; NULL lock/unlock callbacks are allowed (nothing is locked).
///
/// # Safety
/// Pointer arguments are null or valid as the FMI 3.0 standard requires.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_se<M: Model>(
    model_identifier: &str,
    instance_name: s3::fmi3String,
    token: s3::fmi3String,
    logging_on: bool,
    env: s3::fmi3InstanceEnvironment,
    log_message: s3::fmi3LogMessageCallback,
    clock_update: s3::fmi3ClockUpdateCallback,
    lock: s3::fmi3LockPreemptionCallback,
    unlock: s3::fmi3UnlockPreemptionCallback,
) -> s3::fmi3Instance {
    let callbacks = Callbacks {
        clock_update,
        lock,
        unlock,
    };
    // SAFETY: forwarded under the same contract.
    unsafe {
        instantiate3::<M>(
            model_identifier,
            instance_name,
            token,
            logging_on,
            env,
            log_message,
            Kind::Se(callbacks),
        )
    }
}

/// Which interface an FMI 3.0 instance is for.
enum Kind {
    Cs { event_mode_used: bool },
    Se(Callbacks),
}

#[allow(clippy::too_many_arguments)]
unsafe fn instantiate3<M: Model>(
    model_identifier: &str,
    instance_name: s3::fmi3String,
    token: s3::fmi3String,
    logging_on: bool,
    env: s3::fmi3InstanceEnvironment,
    log_message: s3::fmi3LogMessageCallback,
    kind: Kind,
) -> s3::fmi3Instance {
    silence_panic_output();
    let func = match kind {
        Kind::Cs { .. } => "fmi3InstantiateCoSimulation",
        Kind::Se(_) => "fmi3InstantiateScheduledExecution",
    };
    let result = catch_silently(|| {
        let sink = log_message.map_or(Sink::Nowhere, Sink::Fmi3);
        let name: CString = if instance_name.is_null() {
            CString::default()
        } else {
            // SAFETY: non-null and NUL-terminated (FMI contract).
            unsafe { CStr::from_ptr(instance_name) }.to_owned()
        };
        let fail = |msg: String| {
            if let Sink::Fmi3(callback) = sink {
                log::send3(callback, env, Level::Error, &format!("{func}: {msg}"));
            }
            std::ptr::null_mut()
        };
        if name.is_empty() {
            return fail("instanceName must be a non-empty string".to_owned());
        }
        let ours = match crate::xml3::instantiation_token(model_identifier, &M::INFO, M::VARIABLES)
        {
            Ok(g) => g,
            Err(e) => return fail(format!("invalid variable table: {e}")),
        };
        if token.is_null() {
            return fail(format!("instantiationToken is NULL, expected {ours}"));
        }
        // SAFETY: non-null and NUL-terminated (FMI contract).
        let theirs = unsafe { CStr::from_ptr(token) }.to_string_lossy();
        if theirs != ours {
            return fail(format!(
                "instantiationToken {theirs} does not match this binary's {ours} (modelDescription.xml from another build?)"
            ));
        }
        let periodic = matches!(M::INFO.rate, crate::Rate::Periodic(_));
        let logger = Logger::new(sink, env, name, logging_on);
        let inst = match kind {
            Kind::Cs { .. } if M::INFO.is_scheduled() => {
                return fail(
                    "this FMU has model partitions and supports Scheduled Execution only (FMI 3.0 §5); use fmi3InstantiateScheduledExecution"
                        .to_owned(),
                );
            }
            Kind::Cs { event_mode_used } if event_mode_used && !periodic => {
                return fail(
                    "eventModeUsed = true, but this FMU has no event mode (hasEventMode = false)"
                        .to_owned(),
                );
            }
            Kind::Cs { event_mode_used } => {
                let inst = Instance::<M>::new3(logger, tag_of(&ours), event_mode_used);
                inst.info(format!(
                    "{func}: {} instantiated (eventModeUsed = {event_mode_used})",
                    M::INFO.name
                ));
                inst
            }
            Kind::Se(_) if !crate::xml3::offers_scheduled_execution(&M::INFO) => {
                return fail(
                    "this FMU has no clocks, so no Scheduled Execution: it supports Co-Simulation only"
                        .to_owned(),
                );
            }
            Kind::Se(callbacks) => {
                let mut inst = Instance::<M>::new3(logger, tag_of(&ours), false);
                if let Some(f) = inst.fmi3.as_mut() {
                    f.se = Some(Box::new(Se::new::<M>(callbacks, f.extra)));
                }
                inst.info(format!(
                    "{func}: {} instantiated for Scheduled Execution",
                    M::INFO.name
                ));
                inst
            }
        };
        Box::into_raw(Box::new(inst)) as s3::fmi3Instance
    });
    result.unwrap_or(std::ptr::null_mut())
}

/// fmi3ActivateModelPartition (FMI 3.0 §5.2.2): in clock activation mode, runs the partition
/// of `clock` at tick `t` (see `instance/scheduled.rs` for the checks).
///
/// # Safety
/// `c` is null or from [`instantiate_se`] and not yet freed.
pub unsafe fn activate_model_partition<M: Model>(
    c: s3::fmi3Instance,
    clock: u32,
    t: f64,
) -> Status {
    let f = "fmi3ActivateModelPartition";
    // SAFETY: see the function's contract.
    unsafe { with::<M>(c, f, Call3::Activate, |i| i.activate(f, clock, t)) }
}

/// fmi3InstantiateModelExchange: not provided, so NULL with a log line.
///
/// # Safety
/// `env` and `log_message` as the importer passes them.
pub unsafe fn instantiate_other(
    func: &str,
    env: s3::fmi3InstanceEnvironment,
    log_message: s3::fmi3LogMessageCallback,
) -> s3::fmi3Instance {
    let _ = catch_silently(|| {
        if let Some(callback) = log_message {
            log::send3(
                callback,
                env,
                Level::Error,
                &format!("{func}: this FMU does not support Model Exchange"),
            );
        }
    });
    std::ptr::null_mut()
}

/// fmi3EnterInitializationMode: the experiment (fmi2SetupExperiment's arguments), then
/// initialisation mode.
///
/// # Safety
/// `c` is null or from [`instantiate_cs`] and not yet freed.
pub unsafe fn enter_initialization_mode<M: Model>(
    c: s3::fmi3Instance,
    start: f64,
    stop_defined: bool,
    stop: f64,
) -> Status {
    // SAFETY: see the function's contract.
    unsafe {
        with::<M>(
            c,
            "fmi3EnterInitializationMode",
            Call3::EnterInitializationMode,
            |i| match i.setup_experiment(start, stop_defined.then_some(stop)) {
                OK => i.enter_initialization_mode(),
                s => s,
            },
        )
    }
}

macro_rules! simple_entry3 {
    ($(#[$doc:meta])* $name:ident, $func:literal, $call:expr, |$i:ident| $body:expr) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `c` is null or from [`instantiate_cs`] and not yet freed.
        pub unsafe fn $name<M: Model>(c: s3::fmi3Instance) -> Status {
            // SAFETY: see the function's contract.
            unsafe { with::<M>(c, $func, $call, |$i| $body) }
        }
    };
}

simple_entry3!(/// fmi3ExitInitializationMode: to event mode (eventModeUsed) or step mode.
    exit_initialization_mode, "fmi3ExitInitializationMode", Call3::ExitInitializationMode, |i| i.exit_initialization_mode());
simple_entry3!(/// fmi3EnterEventMode.
    enter_event_mode, "fmi3EnterEventMode", Call3::EnterEventMode, |i| i.enter_event_mode("fmi3EnterEventMode"));
simple_entry3!(/// fmi3EnterStepMode.
    enter_step_mode, "fmi3EnterStepMode", Call3::EventMode, |i| i.enter_step_mode("fmi3EnterStepMode"));
simple_entry3!(/// fmi3Terminate.
    terminate, "fmi3Terminate", Call3::Terminate, |i| i.terminate());
simple_entry3!(/// fmi3Reset.
    reset, "fmi3Reset", Call3::Reset, |i| i.reset());

/// Writes `v` through each out-pointer, all checked non-null first.
fn all_non_null(ptrs: &[*const c_void]) -> bool {
    ptrs.iter().all(|p| !p.is_null())
}

/// fmi3UpdateDiscreteStates: runs the tick of an activated clock.
///
/// # Safety
/// `c` from [`instantiate_cs`]; the out-pointers null or writable.
#[allow(clippy::too_many_arguments)]
pub unsafe fn update_discrete_states<M: Model>(
    c: s3::fmi3Instance,
    need_update: *mut bool,
    terminate: *mut bool,
    nominals_changed: *mut bool,
    values_changed: *mut bool,
    next_defined: *mut bool,
    next_time: *mut f64,
) -> Status {
    let f = "fmi3UpdateDiscreteStates";
    guarded(
        // SAFETY: see the function's contract.
        unsafe { instance::<M>(c) },
        f,
        Call3::EventMode,
        |inst| {
            let ptrs = [
                need_update as *const c_void,
                terminate as _,
                nominals_changed as _,
                values_changed as _,
                next_defined as _,
                next_time as _,
            ];
            if !all_non_null(&ptrs) {
                return inst.fail(format!("{f}: NULL output argument"));
            }
            match inst.update_discrete_states(f) {
                Ok(next) => {
                    // SAFETY: checked non-null; writable by the FMI contract.
                    unsafe {
                        need_update.write(false);
                        terminate.write(false);
                        nominals_changed.write(false);
                        values_changed.write(false);
                        next_defined.write(next.is_some());
                        next_time.write(next.unwrap_or(0.0));
                    }
                    OK
                }
                Err(s) => s,
            }
        },
    )
}

/// fmi3DoStep: never returns early, never asks to terminate; lastSuccessfulTime is t + h
/// (or the FMU's time after a refused step).
///
/// # Safety
/// `c` from [`instantiate_cs`]; the out-pointers null or writable.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    c: s3::fmi3Instance,
    t: f64,
    h: f64,
    event_needed: *mut bool,
    terminate: *mut bool,
    early_return: *mut bool,
    last_time: *mut f64,
) -> Status {
    let f = "fmi3DoStep";
    guarded(
        // SAFETY: see the function's contract.
        unsafe { instance::<M>(c) },
        f,
        Call3::DoStep,
        |inst| {
            let ptrs = [
                event_needed as *const c_void,
                terminate as _,
                early_return as _,
                last_time as _,
            ];
            if !all_non_null(&ptrs) {
                return inst.fail(format!("{f}: NULL output argument"));
            }
            let (status, event) = inst.do_step3(t, h);
            // SAFETY: checked non-null; writable by the FMI contract.
            unsafe {
                event_needed.write(event);
                terminate.write(false);
                early_return.write(false);
                last_time.write(inst.last_successful_time());
            }
            status
        },
    )
}

/// Shared body of fmi3Get{Float64,Int32,Boolean}.
///
/// # Safety
/// `c` from [`instantiate_cs`]; `vr` valid for `nvr`, `value` for `nvalues` elements, or null.
unsafe fn get_typed<M: Model, T: Scalar>(
    c: s3::fmi3Instance,
    func: &str,
    vr: *const u32,
    nvr: usize,
    value: *mut T::C,
    nvalues: usize,
) -> Status {
    guarded(
        // SAFETY: `c` per the caller's contract.
        unsafe { instance::<M>(c) },
        func,
        Call3::Get,
        |inst| {
            if let Err(s) = check_count(inst, func, "nValueReferences", nvr)
                .and_then(|()| check_count(inst, func, "nValues", nvalues))
            {
                return s;
            }
            // SAFETY: the importer passes `nvr` value references and room for `nvalues`.
            let (Some(vrs), Some(out)) = (unsafe { in_slice(vr, nvr) }, unsafe {
                out_slice(value, nvalues)
            }) else {
                return null_args(inst, func);
            };
            match inst.expand3(func, vrs, nvalues) {
                Ok(scalars) => inst.get::<T>(func, &scalars, out),
                Err(s) => s,
            }
        },
    )
}

/// Shared body of fmi3Set{Float64,Int32,Boolean}.
///
/// # Safety
/// As [`get_typed`].
unsafe fn set_typed<M: Model, T: Scalar>(
    c: s3::fmi3Instance,
    func: &str,
    vr: *const u32,
    nvr: usize,
    value: *const T::C,
    nvalues: usize,
) -> Status {
    guarded(
        // SAFETY: `c` per the caller's contract.
        unsafe { instance::<M>(c) },
        func,
        Call3::Set,
        |inst| {
            if let Err(s) = check_count(inst, func, "nValueReferences", nvr)
                .and_then(|()| check_count(inst, func, "nValues", nvalues))
            {
                return s;
            }
            // SAFETY: the importer passes `nvr` value references and `nvalues` values.
            let (Some(vrs), Some(vals)) = (unsafe { in_slice(vr, nvr) }, unsafe {
                in_slice(value, nvalues)
            }) else {
                return null_args(inst, func);
            };
            match inst.expand3(func, vrs, nvalues) {
                Ok(scalars) => inst.set::<T>(func, &scalars, vals),
                Err(s) => s,
            }
        },
    )
}

/// fmi3GetFloat64.
///
/// # Safety
/// As [`get_typed`].
pub unsafe fn get_float64<M: Model>(
    c: s3::fmi3Instance,
    vr: *const u32,
    nvr: usize,
    v: *mut f64,
    nv: usize,
) -> Status {
    // SAFETY: see the function's contract.
    unsafe { get_typed::<M, Real>(c, "fmi3GetFloat64", vr, nvr, v, nv) }
}

/// fmi3GetInt32.
///
/// # Safety
/// As [`get_typed`].
pub unsafe fn get_int32<M: Model>(
    c: s3::fmi3Instance,
    vr: *const u32,
    nvr: usize,
    v: *mut i32,
    nv: usize,
) -> Status {
    // SAFETY: see the function's contract.
    unsafe { get_typed::<M, Integer>(c, "fmi3GetInt32", vr, nvr, v, nv) }
}

/// fmi3GetBoolean (written as bytes 0 and 1).
///
/// # Safety
/// As [`get_typed`].
pub unsafe fn get_boolean<M: Model>(
    c: s3::fmi3Instance,
    vr: *const u32,
    nvr: usize,
    v: *mut bool,
    nv: usize,
) -> Status {
    // SAFETY: see the function's contract; a bool is one byte.
    unsafe { get_typed::<M, Boolean3>(c, "fmi3GetBoolean", vr, nvr, v as *mut u8, nv) }
}

/// fmi3SetFloat64 (NaN and Inf rejected).
///
/// # Safety
/// As [`get_typed`].
pub unsafe fn set_float64<M: Model>(
    c: s3::fmi3Instance,
    vr: *const u32,
    nvr: usize,
    v: *const f64,
    nv: usize,
) -> Status {
    // SAFETY: see the function's contract.
    unsafe { set_typed::<M, Real>(c, "fmi3SetFloat64", vr, nvr, v, nv) }
}

/// fmi3SetInt32.
///
/// # Safety
/// As [`get_typed`].
pub unsafe fn set_int32<M: Model>(
    c: s3::fmi3Instance,
    vr: *const u32,
    nvr: usize,
    v: *const i32,
    nv: usize,
) -> Status {
    // SAFETY: see the function's contract.
    unsafe { set_typed::<M, Integer>(c, "fmi3SetInt32", vr, nvr, v, nv) }
}

/// fmi3SetBoolean (read as bytes: any non-zero byte is true).
///
/// # Safety
/// As [`get_typed`].
pub unsafe fn set_boolean<M: Model>(
    c: s3::fmi3Instance,
    vr: *const u32,
    nvr: usize,
    v: *const bool,
    nv: usize,
) -> Status {
    // SAFETY: see the function's contract; a bool is one byte.
    unsafe { set_typed::<M, Boolean3>(c, "fmi3SetBoolean", vr, nvr, v as *const u8, nv) }
}

/// The getters and setters of types this FMU has no variable of (Float32, the other integer
/// widths, String, Binary): every value reference is unknown, an empty call succeeds.
///
/// # Safety
/// `c` from [`instantiate_cs`]; `vr` valid for `nvr` elements or null.
pub unsafe fn no_such_type<M: Model>(
    c: s3::fmi3Instance,
    func: &str,
    set: bool,
    vr: *const u32,
    nvr: usize,
    values_null: bool,
    nvalues: usize,
) -> Status {
    let call = if set { Call3::Set } else { Call3::Get };
    guarded(
        // SAFETY: see the function's contract.
        unsafe { instance::<M>(c) },
        func,
        call,
        |inst| {
            if let Err(s) = check_count(inst, func, "nValueReferences", nvr)
                .and_then(|()| check_count(inst, func, "nValues", nvalues))
            {
                return s;
            }
            // SAFETY: the importer passes `nvr` value references.
            let Some(vrs) = (unsafe { in_slice(vr, nvr) }) else {
                return null_args(inst, func);
            };
            if nvalues > 0 && values_null {
                return null_args(inst, func);
            }
            let ty = func
                .trim_start_matches("fmi3Get")
                .trim_start_matches("fmi3Set");
            match vrs.first() {
                Some(vr) => inst.fail(format!(
                    "{func}: unknown value reference {vr} (this FMU has no {ty} variables)"
                )),
                None if nvalues > 0 => inst.fail(format!(
                    "{func}: nValues = {nvalues} for no value references"
                )),
                None => OK,
            }
        },
    )
}

/// fmi3GetClock / fmi3SetClock of the input clock (bytes, as fmi3Clock is a C `bool`).
///
/// # Safety
/// `c` from [`instantiate_cs`]; arrays valid for `nvr` elements or null.
pub unsafe fn clock_access<M: Model>(
    c: s3::fmi3Instance,
    set: bool,
    vr: *const u32,
    nvr: usize,
    values: *mut u8,
) -> Status {
    let func = if set { "fmi3SetClock" } else { "fmi3GetClock" };
    guarded(
        // SAFETY: see the function's contract.
        unsafe { instance::<M>(c) },
        func,
        Call3::Clock,
        |inst| {
            if let Err(s) = check_count(inst, func, "nValueReferences", nvr) {
                return s;
            }
            // SAFETY: the importer passes `nvr` value references and `nvr` clock values.
            let (Some(vrs), Some(vals)) = (unsafe { in_slice(vr, nvr) }, unsafe {
                out_slice(values, nvr)
            }) else {
                return null_args(inst, func);
            };
            if set {
                inst.set_clock(func, vrs, vals)
            } else {
                inst.get_clock(func, vrs, vals)
            }
        },
    )
}

/// What fmi3GetInterval*/fmi3GetShift* write.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Timing {
    /// fmi3GetIntervalDecimal: intervals, qualifiers.
    IntervalDecimal,
    /// fmi3GetIntervalFraction: counters, resolutions, qualifiers.
    IntervalFraction,
    /// fmi3GetShiftDecimal: shifts (0: the first tick is at the start time).
    ShiftDecimal,
    /// fmi3GetShiftFraction: counters (0), resolutions.
    ShiftFraction,
}

/// fmi3GetIntervalDecimal/Fraction and fmi3GetShiftDecimal/Fraction of the clock. `a` is the
/// first output array (f64 for decimals, u64 counters for fractions), `b` the resolutions,
/// `q` the qualifiers (each null where the function has none).
///
/// # Safety
/// `c` from [`instantiate_cs`]; arrays valid for `nvr` elements or null.
#[allow(clippy::too_many_arguments)]
pub unsafe fn timing<M: Model>(
    c: s3::fmi3Instance,
    func: &str,
    what: Timing,
    vr: *const u32,
    nvr: usize,
    a: *mut c_void,
    b: *mut u64,
    q: *mut s3::fmi3IntervalQualifier,
) -> Status {
    guarded(
        // SAFETY: see the function's contract.
        unsafe { instance::<M>(c) },
        func,
        Call3::Interval,
        |inst| {
            if let Err(s) = check_count(inst, func, "nValueReferences", nvr) {
                return s;
            }
            // SAFETY: the importer passes `nvr` value references.
            let Some(vrs) = (unsafe { in_slice(vr, nvr) }) else {
                return null_args(inst, func);
            };
            let needs_b = matches!(what, Timing::IntervalFraction | Timing::ShiftFraction);
            let needs_q = matches!(what, Timing::IntervalDecimal | Timing::IntervalFraction);
            if nvr > 0 && (a.is_null() || (needs_b && b.is_null()) || (needs_q && q.is_null())) {
                return null_args(inst, func);
            }
            if nvr == 0
                && let Err(s) = inst.interval(func, vrs)
            {
                return s;
            }
            for k in 0..nvr {
                let (seconds, fraction, changed) = match inst.interval(func, &vrs[k..=k]) {
                    Ok(x) => x,
                    Err(s) => return s,
                };
                let (num, den) = match (what, fraction) {
                    (Timing::IntervalFraction, None) => {
                        return inst.fail(format!(
                            "{func}: the interval {} s is no fraction with a resolution up to 10^6; use fmi3GetIntervalDecimal",
                            crate::g17(seconds)
                        ));
                    }
                    (_, f) => f.unwrap_or((0, 1)),
                };
                let qualifier = if changed {
                    s3::fmi3IntervalQualifier_fmi3IntervalChanged
                } else {
                    s3::fmi3IntervalQualifier_fmi3IntervalUnchanged
                };
                // SAFETY: each array was checked non-null above and holds `nvr` elements.
                unsafe {
                    match what {
                        Timing::IntervalDecimal => (a as *mut f64).add(k).write(seconds),
                        Timing::IntervalFraction => {
                            (a as *mut u64).add(k).write(num);
                            b.add(k).write(den);
                        }
                        Timing::ShiftDecimal => (a as *mut f64).add(k).write(0.0),
                        Timing::ShiftFraction => {
                            (a as *mut u64).add(k).write(0);
                            b.add(k).write(den);
                        }
                    }
                    if needs_q {
                        q.add(k).write(qualifier);
                    }
                }
            }
            OK
        },
    )
}

/// A function of FMI 3.0 this FMU does not provide: fmi3Error with a line saying why.
///
/// # Safety
/// `c` is null or from [`instantiate_cs`] and not yet freed.
pub unsafe fn unsupported<M: Model>(c: s3::fmi3Instance, func: &str, why: &str) -> Status {
    // SAFETY: see the function's contract.
    unsafe { crate::export::unsupported::<M>(c, func, Call3::Unsupported, why) }
}

/// fmi3SetDebugLogging.
///
/// # Safety
/// `c` from [`instantiate_cs`]; `categories` valid for `n` elements or null.
pub unsafe fn set_debug_logging<M: Model>(
    c: s3::fmi3Instance,
    on: bool,
    n: usize,
    categories: *const s3::fmi3String,
) -> Status {
    // SAFETY: forwarded; fmi3String and fmi2String are both `const char*`.
    unsafe {
        crate::export::set_debug_logging::<M>(
            "fmi3SetDebugLogging",
            Call3::SetDebugLogging,
            c,
            on as i32,
            n,
            categories,
        )
    }
}
