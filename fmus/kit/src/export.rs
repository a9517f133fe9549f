//! The fmi2* entry points, generic over the model; `export_fmi2!` wraps each in a
//! `#[unsafe(no_mangle)] extern "C"` function checked against the header typedef.
//! Here live the only pointer dereferences of the kit: null checks, slices from C arrays,
//! and `catch_unwind` around every entry (a panic becomes fmi2Fatal, never an abort).

use crate::instance::{
    Boolean, DISCARD, ERROR, FATAL, Instance, Integer, OK, Real, Scalar, Snapshot, Status,
};
use crate::log::{self, Level, Logger, LoggerFn};
use crate::model::Model;
use crate::state::{Call, Legal, State};
use crate::sys;
use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic payload".to_owned())
}

/// The instance behind `c` (`None` for NULL).
///
/// # Safety
/// `c` is null or a pointer returned by `instantiate::<M>` and not yet freed.
pub(crate) unsafe fn instance<'a, M: Model>(c: sys::fmi2Component) -> Option<&'a mut Instance<M>> {
    // SAFETY: by the FMI contract a non-null `c` came from our fmi2Instantiate for model M, is
    // not freed, and calls on one instance are not concurrent.
    unsafe { (c as *mut Instance<M>).as_mut() }
}

/// Run `body` on the instance if `call` is legal in its state, catching panics.
#[inline]
pub(crate) fn guarded<M: Model>(
    inst: Option<&mut Instance<M>>,
    func: &str,
    call: impl Legal,
    body: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    // No instance, so no logger to report through.
    let Some(inst) = inst else { return ERROR };
    if !call.legal(inst.state) {
        return illegal(inst, func);
    }
    match catch_silently(|| body(&mut *inst)) {
        Ok(status) => status,
        Err(p) => panicked(inst, func, p),
    }
}

#[cold]
#[inline(never)]
fn illegal<M: Model>(inst: &Instance<M>, func: &str) -> Status {
    inst.fail(format!("{func}: illegal call in state {}", inst.state))
}

#[cold]
#[inline(never)]
fn panicked<M: Model>(
    inst: &mut Instance<M>,
    func: &str,
    p: Box<dyn std::any::Any + Send>,
) -> Status {
    inst.state = State::Fatal;
    inst.log.log(
        Level::Fatal,
        &format!(
            "{func}: panic in the FMU: {}; the instance is now in state fatal (only {}FreeInstance is legal)",
            panic_text(p.as_ref()),
            inst.api()
        ),
    );
    FATAL
}

/// [`guarded`] on the instance behind `c`.
///
/// # Safety
/// As [`instance`].
pub(crate) unsafe fn with<M: Model>(
    c: sys::fmi2Component,
    func: &str,
    call: impl Legal,
    body: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    // SAFETY: the caller's contract.
    guarded(unsafe { instance::<M>(c) }, func, call, body)
}

/// A C array as a slice; `None` when it is null but `n > 0` (or `n` is absurd).
///
/// # Safety
/// A non-null `p` points to `n` valid `T`.
pub(crate) unsafe fn in_slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        return Some(&[]);
    }
    if p.is_null() || n > isize::MAX as usize / size_of::<T>().max(1) {
        return None;
    }
    // SAFETY: non-null, and the importer promises `n` elements.
    Some(unsafe { std::slice::from_raw_parts(p, n) })
}

/// Mutable counterpart of [`in_slice`].
///
/// # Safety
/// A non-null `p` points to `n` writable `T` not aliased elsewhere.
pub(crate) unsafe fn out_slice<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        return Some(&mut []);
    }
    if p.is_null() || n > isize::MAX as usize / size_of::<T>().max(1) {
        return None;
    }
    // SAFETY: non-null, and the importer promises `n` writable elements.
    Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

#[cold]
#[inline(never)]
pub(crate) fn null_args<M: Model>(inst: &Instance<M>, func: &str) -> Status {
    inst.fail(format!(
        "{func}: NULL array for a non-zero number of values"
    ))
}

/// The most values (or log categories) one fmi2Get*/fmi2Set*/fmi2SetDebugLogging call may pass.
/// The FMU cannot know how long the importer's arrays are, so a larger count is refused with
/// fmi2Error before any array is touched (no FMU here has more than a few hundred variables).
pub const MAX_VALUES_PER_CALL: usize = 65536;

/// fmi2Error if `n` exceeds [`MAX_VALUES_PER_CALL`].
#[inline]
pub(crate) fn check_count<M: Model>(
    inst: &Instance<M>,
    func: &str,
    what: &str,
    n: usize,
) -> Result<(), Status> {
    if n > MAX_VALUES_PER_CALL {
        return Err(too_many(inst, func, what, n));
    }
    Ok(())
}

#[cold]
#[inline(never)]
fn too_many<M: Model>(inst: &Instance<M>, func: &str, what: &str, n: usize) -> Status {
    inst.fail(format!(
        "{func}: {what} = {n} exceeds the limit of {MAX_VALUES_PER_CALL} values per call"
    ))
}

/// fmi2GetTypesPlatform.
pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// fmi2GetVersion.
pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// A per-model-type tag for FMU states: a hash of the GUID.
pub(crate) fn tag_of(guid: &str) -> u64 {
    guid.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ b as u64).wrapping_mul(0x100_0000_01b3)
    })
}

/// Panics inside the FMU are caught and reported through the importer's logger (fmi2Fatal);
/// the default hook would also print them on the host's stderr, where a master cannot tell
/// them from its own crashes. The hook belongs to this library's own copy of std (a cdylib
/// links std statically), so it affects only panics raised in this FMU; it is set once and
/// never changes, so it carries no state between instances.
pub(crate) fn silence_panic_output() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if !IN_FMU_CALL.with(std::cell::Cell::get) {
                previous(info);
            }
        }));
    });
}

thread_local! {
    /// True while this thread runs an FMI entry of this FMU: its panics are reported by the
    /// entry itself, panics elsewhere (e.g. a Rust host's own) keep the previous hook.
    static IN_FMU_CALL: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// `catch_unwind` with the panic hook silenced for this call.
/// One thread-local access per call (in a cdylib each access is a `__tls_get_addr` call).
#[inline]
pub(crate) fn catch_silently<R>(f: impl FnOnce() -> R) -> std::thread::Result<R> {
    IN_FMU_CALL.with(|flag| {
        let was = flag.replace(true);
        let r = catch_unwind(AssertUnwindSafe(f));
        flag.set(was);
        r
    })
}

/// fmi2Instantiate: checks fmuType, GUID and callbacks; NULL (with a log line when a logger
/// exists) on any failure.
///
/// # Safety
/// Pointer arguments are null or valid as the FMI standard requires.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: Model>(
    model_identifier: &str,
    instance_name: sys::fmi2String,
    fmu_type: sys::fmi2Type,
    guid: sys::fmi2String,
    _resource_location: sys::fmi2String,
    functions: *const sys::fmi2CallbackFunctions,
    _visible: sys::fmi2Boolean,
    logging_on: sys::fmi2Boolean,
) -> sys::fmi2Component {
    silence_panic_output();
    let result = catch_silently(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-null, points to the importer's callback struct (FMI contract).
        let functions = unsafe { &*functions };
        let Some(callback) = functions.logger else {
            return std::ptr::null_mut();
        };
        let callback: LoggerFn = callback;
        let env = functions.componentEnvironment;
        let name: CString = if instance_name.is_null() {
            CString::default()
        } else {
            // SAFETY: non-null and NUL-terminated (FMI contract).
            unsafe { CStr::from_ptr(instance_name) }.to_owned()
        };
        let fail = |msg: String| {
            log::send(
                callback,
                env,
                &name,
                Level::Error,
                &format!("fmi2Instantiate: {msg}"),
            );
            std::ptr::null_mut()
        };
        if instance_name.is_null() || name.is_empty() {
            return fail("instanceName must be a non-empty string".to_owned());
        }
        if fmu_type != sys::fmi2Type_fmi2CoSimulation {
            return fail(format!(
                "this FMU supports Co-Simulation only, but fmuType {fmu_type} was requested (fmi2CoSimulation = {})",
                sys::fmi2Type_fmi2CoSimulation
            ));
        }
        if M::INFO.is_scheduled() {
            return fail(
                "this FMU has model partitions: FMI 3.0 Scheduled Execution only (fmi3InstantiateScheduledExecution)"
                    .to_owned(),
            );
        }
        let ours = match crate::xml::guid(model_identifier, &M::INFO, M::VARIABLES) {
            Ok(g) => g,
            Err(e) => return fail(format!("invalid variable table: {e}")),
        };
        if guid.is_null() {
            return fail(format!("fmuGUID is NULL, expected {ours}"));
        }
        // SAFETY: non-null and NUL-terminated (FMI contract).
        let theirs = unsafe { CStr::from_ptr(guid) }.to_string_lossy();
        if theirs != ours {
            return fail(format!(
                "fmuGUID {theirs} does not match this binary's {ours} (modelDescription.xml from another build?)"
            ));
        }
        let logger = Logger::new(log::Sink::Fmi2(callback), env, name, logging_on != 0);
        let inst = Instance::<M>::new(logger, tag_of(&ours));
        inst.info(format!("fmi2Instantiate: {} instantiated", M::INFO.name));
        Box::into_raw(Box::new(inst)) as sys::fmi2Component
    });
    result.unwrap_or(std::ptr::null_mut())
}

/// fmi2FreeInstance (legal in every state, NULL ignored).
///
/// # Safety
/// `c` is null or from `instantiate::<M>` and not yet freed.
pub unsafe fn free_instance<M: Model>(c: sys::fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: `c` is a Box<Instance<M>> we leaked in instantiate; the importer gives up its pointer.
    let inst = unsafe { Box::from_raw(c as *mut Instance<M>) };
    // A panicking Drop of the model must not unwind into C.
    let _ = catch_silently(move || drop(inst));
}

/// fmi2SetDebugLogging.
///
/// # Safety
/// As for every entry: `c` from `instantiate::<M>`, arrays valid for their lengths.
pub unsafe fn set_debug_logging<M: Model>(
    f: &str,
    call: impl Legal,
    c: sys::fmi2Component,
    on: sys::fmi2Boolean,
    n: usize,
    categories: *const sys::fmi2String,
) -> Status {
    guarded(
        // SAFETY: see the function's contract.
        unsafe { instance::<M>(c) },
        f,
        call,
        |inst| {
            if let Err(s) = check_count(inst, f, "nCategories", n) {
                return s;
            }
            // SAFETY: the importer passes `n` category pointers.
            let Some(cats) = (unsafe { in_slice(categories, n) }) else {
                return null_args(inst, f);
            };
            let mut names = Vec::with_capacity(n);
            for &p in cats {
                if p.is_null() {
                    return inst.fail(format!("{f}: NULL category name"));
                }
                // SAFETY: non-null, NUL-terminated.
                names.push(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned());
            }
            let refs: Vec<&str> = names.iter().map(String::as_str).collect();
            match inst.log.set_debug_logging(on != 0, &refs) {
                Ok(()) => OK,
                Err(e) => inst.fail(format!("{f}: {e}")),
            }
        },
    )
}

/// fmi2SetupExperiment.
///
/// # Safety
/// `c` from `instantiate::<M>`.
pub unsafe fn setup_experiment<M: Model>(
    c: sys::fmi2Component,
    _tolerance_defined: sys::fmi2Boolean,
    _tolerance: f64,
    start: f64,
    stop_defined: sys::fmi2Boolean,
    stop: f64,
) -> Status {
    guarded(
        // SAFETY: see the function's contract.
        unsafe { instance::<M>(c) },
        "fmi2SetupExperiment",
        Call::SetupExperiment,
        |i| i.setup_experiment(start, (stop_defined != 0).then_some(stop)),
    )
}

macro_rules! simple_entry {
    ($(#[$doc:meta])* $name:ident, $func:literal, $call:expr, $method:ident) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `c` is null or from `instantiate::<M>` and not yet freed.
        pub unsafe fn $name<M: Model>(c: sys::fmi2Component) -> Status {
            // SAFETY: see the function's contract.
            unsafe { with::<M>(c, $func, $call, |i| i.$method()) }
        }
    };
}

simple_entry!(/// fmi2EnterInitializationMode.
    enter_initialization_mode, "fmi2EnterInitializationMode", Call::EnterInitializationMode, enter_initialization_mode);
simple_entry!(/// fmi2ExitInitializationMode: builds the model from the parameters.
    exit_initialization_mode, "fmi2ExitInitializationMode", Call::ExitInitializationMode, exit_initialization_mode);
simple_entry!(/// fmi2Terminate.
    terminate, "fmi2Terminate", Call::Terminate, terminate);
simple_entry!(/// fmi2Reset.
    reset, "fmi2Reset", Call::Reset, reset);

/// Shared body of fmi2Get{Real,Integer,Boolean}.
#[inline]
unsafe fn get_typed<M: Model, T: Scalar>(
    c: sys::fmi2Component,
    func: &str,
    vr: *const sys::fmi2ValueReference,
    nvr: usize,
    value: *mut T::C,
) -> Status {
    guarded(
        // SAFETY: `c` per the caller's contract.
        unsafe { instance::<M>(c) },
        func,
        Call::Get,
        |inst| {
            if let Err(s) = check_count(inst, func, "nvr", nvr) {
                return s;
            }
            // SAFETY: the importer passes `nvr` value references and room for `nvr` values.
            let (Some(vrs), Some(out)) = (unsafe { in_slice(vr, nvr) }, unsafe {
                out_slice(value, nvr)
            }) else {
                return null_args(inst, func);
            };
            inst.get::<T>(func, vrs, out)
        },
    )
}

/// Shared body of fmi2Set{Real,Integer,Boolean}.
#[inline]
unsafe fn set_typed<M: Model, T: Scalar>(
    c: sys::fmi2Component,
    func: &str,
    vr: *const sys::fmi2ValueReference,
    nvr: usize,
    value: *const T::C,
) -> Status {
    guarded(
        // SAFETY: `c` per the caller's contract.
        unsafe { instance::<M>(c) },
        func,
        Call::Set,
        |inst| {
            if let Err(s) = check_count(inst, func, "nvr", nvr) {
                return s;
            }
            // SAFETY: the importer passes `nvr` value references and `nvr` values.
            let (Some(vrs), Some(vals)) = (unsafe { in_slice(vr, nvr) }, unsafe {
                in_slice(value, nvr)
            }) else {
                return null_args(inst, func);
            };
            inst.set::<T>(func, vrs, vals)
        },
    )
}

/// fmi2GetReal.
///
/// # Safety
/// `c` from `instantiate::<M>`; arrays valid for `nvr` elements or null.
pub unsafe fn get_real<M: Model>(
    c: sys::fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *mut f64,
) -> Status {
    // SAFETY: see the function's contract.
    unsafe { get_typed::<M, Real>(c, "fmi2GetReal", vr, nvr, value) }
}

/// fmi2GetInteger.
///
/// # Safety
/// As [`get_real`].
pub unsafe fn get_integer<M: Model>(
    c: sys::fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *mut i32,
) -> Status {
    // SAFETY: see the function's contract.
    unsafe { get_typed::<M, Integer>(c, "fmi2GetInteger", vr, nvr, value) }
}

/// fmi2GetBoolean.
///
/// # Safety
/// As [`get_real`].
pub unsafe fn get_boolean<M: Model>(
    c: sys::fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *mut sys::fmi2Boolean,
) -> Status {
    // SAFETY: see the function's contract.
    unsafe { get_typed::<M, Boolean>(c, "fmi2GetBoolean", vr, nvr, value) }
}

/// fmi2SetReal (NaN and Inf rejected).
///
/// # Safety
/// As [`get_real`].
pub unsafe fn set_real<M: Model>(
    c: sys::fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *const f64,
) -> Status {
    // SAFETY: see the function's contract.
    unsafe { set_typed::<M, Real>(c, "fmi2SetReal", vr, nvr, value) }
}

/// fmi2SetInteger.
///
/// # Safety
/// As [`get_real`].
pub unsafe fn set_integer<M: Model>(
    c: sys::fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *const i32,
) -> Status {
    // SAFETY: see the function's contract.
    unsafe { set_typed::<M, Integer>(c, "fmi2SetInteger", vr, nvr, value) }
}

/// fmi2SetBoolean (any non-zero value is true).
///
/// # Safety
/// As [`get_real`].
pub unsafe fn set_boolean<M: Model>(
    c: sys::fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *const sys::fmi2Boolean,
) -> Status {
    // SAFETY: see the function's contract.
    unsafe { set_typed::<M, Boolean>(c, "fmi2SetBoolean", vr, nvr, value) }
}

/// fmi2GetString / fmi2SetString: our FMUs have no String variables, so every value reference
/// is unknown (an empty call succeeds).
///
/// # Safety
/// As [`get_real`].
pub unsafe fn string_access<M: Model>(
    c: sys::fmi2Component,
    func: &str,
    call: Call,
    vr: *const u32,
    nvr: usize,
    value_is_null: bool,
) -> Status {
    guarded(
        // SAFETY: see the function's contract.
        unsafe { instance::<M>(c) },
        func,
        call,
        |inst| {
            if let Err(s) = check_count(inst, func, "nvr", nvr) {
                return s;
            }
            // SAFETY: the importer passes `nvr` value references.
            let Some(vrs) = (unsafe { in_slice(vr, nvr) }) else {
                return null_args(inst, func);
            };
            if nvr > 0 && value_is_null {
                return null_args(inst, func);
            }
            match vrs.first() {
                Some(vr) => inst.fail(format!(
                    "{func}: unknown value reference {vr} (this FMU has no String variables)"
                )),
                None => OK,
            }
        },
    )
}

/// fmi2GetFMUstate: a new state, or the one in `*state` overwritten.
///
/// # Safety
/// `state` is null or points to null or to a state from this function / deserialize.
pub unsafe fn get_fmu_state<M: Model>(
    f: &str,
    call: impl Legal,
    c: sys::fmi2Component,
    state: *mut sys::fmi2FMUstate,
) -> Status {
    guarded(
        // SAFETY: see the function's contract.
        unsafe { instance::<M>(c) },
        f,
        call,
        |inst| {
            if state.is_null() {
                return inst.fail(format!("{f}: FMUstate pointer is NULL"));
            }
            let snap = inst.snapshot();
            // SAFETY: non-null out-pointer from the importer.
            let slot = unsafe { &mut *state };
            if slot.is_null() {
                *slot = Box::into_raw(Box::new(snap)) as sys::fmi2FMUstate;
            } else {
                // SAFETY: a non-null *state is one we handed out for this model (FMI contract).
                unsafe { *(*slot as *mut Snapshot<M>) = snap };
            }
            OK
        },
    )
}

/// fmi2SetFMUstate.
///
/// # Safety
/// `state` is null or a live state from [`get_fmu_state`] / [`deserialize_fmu_state`].
pub unsafe fn set_fmu_state<M: Model>(
    f: &str,
    call: impl Legal,
    c: sys::fmi2Component,
    state: sys::fmi2FMUstate,
) -> Status {
    guarded(
        // SAFETY: see the function's contract.
        unsafe { instance::<M>(c) },
        f,
        call,
        |inst| {
            if state.is_null() {
                return inst.fail(format!("{f}: FMUstate is NULL"));
            }
            // SAFETY: a live state we handed out (FMI contract).
            let snap = unsafe { &*(state as *const Snapshot<M>) };
            match inst.restore(snap) {
                Ok(()) => OK,
                Err(e) => inst.fail(format!("{f}: {e}")),
            }
        },
    )
}

/// fmi2FreeFMUstate: frees `*state` and sets it to NULL (NULL is ignored).
///
/// # Safety
/// As [`set_fmu_state`], through one more pointer.
pub unsafe fn free_fmu_state<M: Model>(
    f: &str,
    call: impl Legal,
    c: sys::fmi2Component,
    state: *mut sys::fmi2FMUstate,
) -> Status {
    guarded(
        // SAFETY: see the function's contract.
        unsafe { instance::<M>(c) },
        f,
        call,
        |_| {
            if state.is_null() {
                return OK;
            }
            // SAFETY: non-null out-pointer from the importer.
            let slot = unsafe { &mut *state };
            if !slot.is_null() {
                // SAFETY: a state we leaked with Box::into_raw; the importer gives it up.
                drop(unsafe { Box::from_raw(*slot as *mut Snapshot<M>) });
                *slot = std::ptr::null_mut();
            }
            OK
        },
    )
}

/// The bytes of a state.
///
/// # Safety
/// `state` is null or a live state we handed out.
unsafe fn serialized<M: Model>(
    inst: &Instance<M>,
    f: &str,
    state: sys::fmi2FMUstate,
) -> Result<Vec<u8>, Status> {
    if state.is_null() {
        return Err(inst.fail(format!("{f}: FMUstate is NULL")));
    }
    // SAFETY: a live state we handed out (FMI contract).
    let snap = unsafe { &*(state as *const Snapshot<M>) };
    Ok(inst.serialize(snap))
}

/// fmi2SerializedFMUstateSize.
///
/// # Safety
/// As [`set_fmu_state`]; `size` null or writable.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    f: &str,
    call: impl Legal,
    c: sys::fmi2Component,
    state: sys::fmi2FMUstate,
    size: *mut usize,
) -> Status {
    guarded(
        // SAFETY: see the function's contract.
        unsafe { instance::<M>(c) },
        f,
        call,
        |inst| {
            if size.is_null() {
                return inst.fail(format!("{f}: size pointer is NULL"));
            }
            // SAFETY: `state` is null or a live state (contract above).
            match unsafe { serialized(inst, f, state) } {
                Ok(bytes) => {
                    // SAFETY: checked non-null; writable by the FMI contract.
                    unsafe { *size = bytes.len() };
                    OK
                }
                Err(s) => s,
            }
        },
    )
}

/// fmi2SerializeFMUstate.
///
/// # Safety
/// As [`set_fmu_state`]; `buffer` valid for `size` bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    f: &str,
    call: impl Legal,
    c: sys::fmi2Component,
    state: sys::fmi2FMUstate,
    buffer: *mut sys::fmi2Byte,
    size: usize,
) -> Status {
    guarded(
        // SAFETY: see the function's contract.
        unsafe { instance::<M>(c) },
        f,
        call,
        |inst| {
            // SAFETY: `state` is null or a live state (contract above).
            let bytes = match unsafe { serialized(inst, f, state) } {
                Ok(b) => b,
                Err(s) => return s,
            };
            if size < bytes.len() {
                return inst.fail(format!(
                    "{f}: buffer of {size} bytes is too small, {} needed",
                    bytes.len()
                ));
            }
            // SAFETY: the importer passes `size` writable bytes.
            let Some(out) = (unsafe { out_slice(buffer as *mut u8, bytes.len()) }) else {
                return null_args(inst, f);
            };
            out.copy_from_slice(&bytes);
            OK
        },
    )
}

/// fmi2DeSerializeFMUstate: into a new state, or over the one in `*state`.
///
/// # Safety
/// `buffer` valid for `size` bytes; `state` as for [`get_fmu_state`].
pub unsafe fn deserialize_fmu_state<M: Model>(
    f: &str,
    call: impl Legal,
    c: sys::fmi2Component,
    buffer: *const sys::fmi2Byte,
    size: usize,
    state: *mut sys::fmi2FMUstate,
) -> Status {
    guarded(
        // SAFETY: see the function's contract.
        unsafe { instance::<M>(c) },
        f,
        call,
        |inst| {
            // SAFETY: the importer passes `size` readable bytes.
            let Some(bytes) = (unsafe { in_slice(buffer as *const u8, size) }) else {
                return null_args(inst, f);
            };
            if state.is_null() {
                return inst.fail(format!("{f}: FMUstate pointer is NULL"));
            }
            let snap = match inst.deserialize(bytes) {
                Ok(s) => s,
                Err(e) => return inst.fail(format!("{f}: {e}")),
            };
            // SAFETY: non-null out-pointer from the importer.
            let slot = unsafe { &mut *state };
            if slot.is_null() {
                *slot = Box::into_raw(Box::new(snap)) as sys::fmi2FMUstate;
            } else {
                // SAFETY: a non-null *state is one we handed out for this model.
                unsafe { *(*slot as *mut Snapshot<M>) = snap };
            }
            OK
        },
    )
}

/// An optional function this FMU does not provide: fmi2Error with a line saying so.
///
/// # Safety
/// `c` from `instantiate::<M>`.
pub unsafe fn unsupported<M: Model>(
    c: sys::fmi2Component,
    func: &str,
    call: impl Legal,
    why: &str,
) -> Status {
    // SAFETY: see the function's contract.
    unsafe {
        with::<M>(c, func, call, |inst| {
            inst.fail(format!("{func}: not supported ({why})"))
        })
    }
}

/// fmi2DoStep.
///
/// # Safety
/// `c` from `instantiate::<M>`.
pub unsafe fn do_step<M: Model>(
    c: sys::fmi2Component,
    t: f64,
    h: f64,
    _no_set_prior: sys::fmi2Boolean,
) -> Status {
    // SAFETY: see the function's contract.
    unsafe { with::<M>(c, "fmi2DoStep", Call::DoStep, |i| i.do_step(t, h)) }
}

/// Shared body of the fmi2Get*Status functions: `answer` gives the value or `None` for
/// fmi2Discard (FMI 2.0: the status is not available).
unsafe fn status<M: Model, T>(
    c: sys::fmi2Component,
    func: &str,
    kind: sys::fmi2StatusKind,
    value: *mut T,
    answer: impl FnOnce(&Instance<M>) -> Option<T>,
) -> Status {
    guarded(
        // SAFETY: `c` per the caller's contract.
        unsafe { instance::<M>(c) },
        func,
        Call::Status,
        |inst| {
            if value.is_null() {
                return inst.fail(format!("{func}: value pointer is NULL"));
            }
            match answer(inst) {
                Some(v) => {
                    // SAFETY: non-null, writable (FMI contract).
                    unsafe { value.write(v) };
                    OK
                }
                None => {
                    inst.log.log(Level::Discard, &format!("{func}: status kind {kind} is not available (this FMU never returns fmi2Pending)"));
                    DISCARD
                }
            }
        },
    )
}

/// fmi2GetStatus: not available (doStep never returns fmi2Pending).
///
/// # Safety
/// `c` from `instantiate::<M>`; `value` null or writable.
pub unsafe fn get_status<M: Model>(
    c: sys::fmi2Component,
    kind: sys::fmi2StatusKind,
    value: *mut sys::fmi2Status,
) -> Status {
    // SAFETY: see the function's contract.
    unsafe { status::<M, _>(c, "fmi2GetStatus", kind, value, |_| None) }
}

/// fmi2GetRealStatus: fmi2LastSuccessfulTime is the FMU's current time.
///
/// # Safety
/// As [`get_status`].
pub unsafe fn get_real_status<M: Model>(
    c: sys::fmi2Component,
    kind: sys::fmi2StatusKind,
    value: *mut f64,
) -> Status {
    let last = kind == sys::fmi2StatusKind_fmi2LastSuccessfulTime;
    // SAFETY: see the function's contract.
    unsafe {
        status::<M, _>(c, "fmi2GetRealStatus", kind, value, |i| {
            last.then(|| i.last_successful_time())
        })
    }
}

/// fmi2GetIntegerStatus: no integer status kinds exist.
///
/// # Safety
/// As [`get_status`].
pub unsafe fn get_integer_status<M: Model>(
    c: sys::fmi2Component,
    kind: sys::fmi2StatusKind,
    value: *mut i32,
) -> Status {
    // SAFETY: see the function's contract.
    unsafe { status::<M, _>(c, "fmi2GetIntegerStatus", kind, value, |_| None) }
}

/// fmi2GetBooleanStatus: fmi2Terminated is always false (the FMU never asks to stop).
///
/// # Safety
/// As [`get_status`].
pub unsafe fn get_boolean_status<M: Model>(
    c: sys::fmi2Component,
    kind: sys::fmi2StatusKind,
    value: *mut sys::fmi2Boolean,
) -> Status {
    let term = kind == sys::fmi2StatusKind_fmi2Terminated;
    // SAFETY: see the function's contract.
    unsafe {
        status::<M, _>(c, "fmi2GetBooleanStatus", kind, value, |_| {
            term.then_some(0)
        })
    }
}

/// fmi2GetStringStatus: fmi2PendingStatus is not available.
///
/// # Safety
/// As [`get_status`].
pub unsafe fn get_string_status<M: Model>(
    c: sys::fmi2Component,
    kind: sys::fmi2StatusKind,
    value: *mut sys::fmi2String,
) -> Status {
    // SAFETY: see the function's contract.
    unsafe { status::<M, _>(c, "fmi2GetStringStatus", kind, value, |_| None) }
}

/// Text for the packaging symbols: built once, NULL (and a line on stderr) if the table is bad.
pub fn static_text(
    cell: &'static std::sync::OnceLock<Option<CString>>,
    what: &str,
    build: impl FnOnce() -> Result<String, String>,
) -> *const c_char {
    let text = cell.get_or_init(|| match catch_unwind(AssertUnwindSafe(build)) {
        Ok(Ok(s)) => CString::new(s).ok(),
        Ok(Err(e)) => {
            eprintln!("fmu-kit: cannot generate {what}: {e}");
            None
        }
        Err(_) => None,
    });
    text.as_ref().map_or(std::ptr::null(), |s| s.as_ptr())
}
