//! fmu-kit: FMI 2.0 and FMI 3.0 Co-Simulation export, written once.
//!
//! An FMU crate declares a variable table and implements [`Model`]; `export_fmi2!(MyModel);`
//! generates the 34 `fmi2*` and the 75 `fmi3*` C symbols in the same library (each checked at
//! compile time against the typedef of the official header, via `fmi-sys`) plus the packaging
//! symbols `fmu_kit_model_description()`, `fmu_kit_model_description3()` and
//! `fmu_kit_documentation_html()`.
//!
//! The kit owns: the FMI 2.0 state machine (illegal call -> fmi2Error and "fmi2X: illegal call
//! in state Y"), null-pointer, value-reference, type, causality and NaN/Inf checks,
//! `catch_unwind` on every entry (a panic -> fmi2Fatal, state fatal, the host lives), logging
//! through the importer's callback (format "%s", instance name on every call; OK-level lines
//! only with debug logging on, warnings and errors always), FMU state get/set/serialize, and the
//! modelDescription.xml / GUID / documentation generated from the table.
//!
//! Decisions worth knowing:
//! - Parameters and inputs are held by the kit ([`Values`]). The model is built by
//!   `Model::new(&values)` + `initialize` at fmi2ExitInitializationMode (earlier if an output
//!   is read in initialisation mode). A bad parameter makes fmi2ExitInitializationMode return
//!   fmi2Error with the model's message; the instance stays in initialisation mode, so the
//!   parameter can be fixed and the call repeated.
//! - Rejected calls (illegal order, bad arguments) return fmi2Error and change nothing. A model
//!   error in `step` or `outputs` moves the instance to state error (getters, fmi2SetFMUstate,
//!   fmi2Reset, fmi2Terminate and fmi2FreeInstance stay legal).
//! - Periodic FMUs accept any step size h > 0 and keep their own exact tick clock (tick k at
//!   t_start + k T from the integer k, [`TickClock`]). Each tick samples at the first
//!   communication point at or after it: fmi2DoStep(t, h) first runs, in order, every tick
//!   t_k <= t not yet run, with the inputs set for this step (within [`TICK_TOLERANCE`] of the
//!   period, so a float time such as 40000 x 0.001 reaches its tick and leaves no remainder
//!   tick). Until the next tick is due, outputs are those of the last tick as read before its
//!   update (zero-order hold); at a point where a tick is due they are live (feedthrough).
//!   A step shorter than the period with no tick due changes nothing; several ticks due at
//!   one point (a step longer than the period) run one after the other with the same inputs.
//!   A step of exactly one period from a tick is the model's single `step(t, h)` with the
//!   master's t and h, so a master on the FMU's grid (mrsim) sees the per-tick behaviour
//!   exactly. Steps other than the period are logged once per instance.
//!   Every FMU rejects a communication point other than its current time ([`TIME_TOLERANCE`]).
//!   The FMU's time after a step is `t + h` as given, never accumulated.
//! - Inputs a master has not propagated at the start: a Real input of a periodic model declared
//!   [`Variable::zero_is_unset`] (all-zero is never valid: a rotation, a duration > 0) that is
//!   exactly 0.0 in every element at the start time, before the master set any element of it
//!   non-zero, is taken as "not yet propagated" (FMPy's simulate_ssp sets every input to the
//!   FMI default 0 before its first step). The tick(s) at the start time are held: the model
//!   does not run them, the outputs stay those of initialisation mode (from the knowns then),
//!   shown until the master sets an input or steps again and held until the next tick; one
//!   warning names the input and the time (warnings are always logged, like errors). The same
//!   input at any later tick, or after a valid value, goes to the model as before (its error).
//!   A master that propagates initial values (mrsim) never triggers it.
//!
//! FMI 3.0 (docs/fmi3.md): the same table gives the FMI 3.0 description ([`xml3`]: arrays as
//! one variable whose vr is the first element's; `time` and, for periodic models, an input
//! clock with the exact period added after the largest vr). The same instance code serves
//! both standards, with FMI 3.0's event mode added:
//! - eventModeUsed = true (periodic models only, hasEventMode): the tick is FMI 3.0's clock
//!   activation. At tick k the importer calls fmi3EnterEventMode, fmi3SetClock(active), sets
//!   the inputs; outputs read now are live; fmi3UpdateDiscreteStates runs the model's tick and
//!   the outputs stay those of tick k until the next activation. fmi3DoStep only advances
//!   time (outputs held), refuses to pass a tick not activated, and sets eventHandlingNeeded
//!   when it ends on the next tick.
//! - eventModeUsed = false (FMPy's simulate_fmu, most masters): the FMI 2.0 behaviour above,
//!   ticks inside fmi3DoStep, so the FMU runs in any master.
#![warn(missing_docs)]

mod clock;
mod instance;
mod log;
mod macros3;
mod model;
mod persist;

#[doc(hidden)]
pub mod compose;
pub mod export;
#[doc(hidden)]
pub mod export3;
pub mod state;
pub mod table;
pub mod xml;
pub mod xml3;

pub use clock::{TickClock, exact_fraction};
pub use instance::{TICK_TOLERANCE, TIME_TOLERANCE, g17};
pub use model::{Model, ModelError, StateReader, StateWriter, Values, Vr, Vrs};
pub use persist::{Component, Persist};
pub use table::{
    Causality, Deps, Initial, ModelInfo, Partition, Period, Rate, Shape, Unit, Value, VarType,
    Variability, Variable,
};

/// The table entries (each part a `&[Variable]` of scalars and arrays), in order, expanded to
/// the `&'static [Variable]` of scalars that `Model::VARIABLES` is:
/// `const VARIABLES: &'static [Variable] = fmu_kit::variables![&[T_C, THETA], &block(11)];`
#[macro_export]
macro_rules! variables {
    ($($part:expr),* $(,)?) => {{
        const PARTS: &[&[$crate::Variable]] = &[$($part),*];
        &$crate::table::expand::<{ $crate::table::count(PARTS) }>(PARTS)
    }};
}

/// The variable table of an FMU crate, written once: each line declares a handle (a
/// `const` [`Variable`], scalar or array) with its value reference, and `$table` lists them
/// in order, the part that [`variables!`] expands:
///
/// ```
/// fmu_kit::table! { PART {
///     T_C = real("T_c", 0).parameter().start(1.0).unit("s").desc("Time constant (> 0)");
///     THETA = real("theta", 1).vector(3).input().start(0.0).unit("rad").desc("Joint angle {i}");
///     THETA_M = real("theta_m", 4).vector(3).sampled().depends_elementwise(&THETA).unit("rad");
/// }}
/// const VARIABLES: &[fmu_kit::Variable] = fmu_kit::variables![PART];
/// assert_eq!(VARIABLES[6].name(), "theta_m[3]");
/// assert_eq!((VARIABLES[6].vr, THETA_M.index_of(6)), (6, Some(2)));
/// assert_eq!(VARIABLES[3].description(), "Joint angle 3");
/// ```
#[macro_export]
macro_rules! table {
    ($vis:vis $table:ident {
        $($name:ident = $ctor:ident ( $($args:tt)* ) $(. $m:ident ( $($margs:tt)* ))* ;)*
    }) => {
        $($vis const $name: $crate::Variable = $crate::Variable::$ctor($($args)*) $(.$m($($margs)*))*;)*
        $vis const $table: &[$crate::Variable] = &[$($name),*];
    };
}

/// The value of output `vr` from the handle it belongs to, for `Model::get`:
/// `fmu_kit::read!(vr; THETA_M => self.theta_m, KAPPA => self.kappa(), VALID => self.valid)`
/// gives `Option<Value>`, element `vr - THETA_M.vr` of the first entry that holds `vr`
/// (row-major for a matrix, see [`Component`]); only that arm's expression is evaluated.
#[macro_export]
macro_rules! read {
    ($vr:expr; $($var:expr => $value:expr),+ $(,)?) => {{
        let vr: u32 = $vr;
        $(if let Some(k) = $var.index_of(vr) {
            $crate::Component::component(&$value, k)
        } else)+ {
            None
        }
    }};
}

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests3;

/// The raw FMI 2.0 C types of `fmi-sys` (for the macro; FMU crates never need them).
#[doc(hidden)]
pub use fmi_sys::fmi2 as sys;

/// The raw FMI 3.0 C types of `fmi-sys` (for the macro).
#[doc(hidden)]
pub use fmi_sys::fmi3 as sys3;

/// Check `M`'s table and generated XML; `export_fmi2!` runs this as a unit test in each FMU crate.
pub fn check_model<M: Model>(model_identifier: &str) -> Result<(), String> {
    table::validate(&M::INFO, M::VARIABLES)?;
    // A model with partitions has no FMI 2.0 description (Scheduled Execution only).
    if !M::INFO.is_scheduled() {
        let description = xml::model_description(model_identifier, &M::INFO, M::VARIABLES)?;
        xml::check_model_structure(&description, M::VARIABLES)?;
    }
    xml::documentation_html(model_identifier, &M::INFO, M::VARIABLES)?;
    xml3::model_description(model_identifier, &M::INFO, M::VARIABLES)?;
    Ok(())
}

/// modelDescription.xml of `M` exported as `model_identifier` (what `export_fmi2!` packages).
pub fn model_description<M: Model>(model_identifier: &str) -> Result<String, String> {
    xml::model_description(model_identifier, &M::INFO, M::VARIABLES)
}

/// The FMI 3.0 modelDescription.xml of `M` exported as `model_identifier` (see [`xml3`]).
pub fn model_description3<M: Model>(model_identifier: &str) -> Result<String, String> {
    xml3::model_description(model_identifier, &M::INFO, M::VARIABLES)
}

/// The state of a model that is some of its own fields (types that [`Persist`]), inside
/// `impl Model`: `fmu_kit::state!(y: f64, steps: i64);` writes `type State`, `state` and
/// `restore`; `fmu_kit::state!(sample: u64; |m| m.draw());` also runs the closure after a
/// restore (to recompute what follows from the fields).
#[macro_export]
macro_rules! state {
    () => {
        type State = ();
        fn state(&self) {}
        fn restore(&mut self, (): ()) -> ::std::result::Result<(), $crate::ModelError> {
            Ok(())
        }
    };
    ($($($field:ident).+ : $ty:ty),* $(; $after:expr)?) => {
        type State = ($($ty,)*);
        fn state(&self) -> Self::State {
            ($(::std::clone::Clone::clone(&self.$($field).+),)*)
        }
        fn restore(&mut self, state: Self::State) -> ::std::result::Result<(), $crate::ModelError> {
            ($(self.$($field).+,)*) = state;
            $(($after)(self);)?
            Ok(())
        }
    };
}

/// A newtype over a struct of another crate (a `models` state) that [`Persist`]s it field by
/// field in the order given, as the tuple of those fields: `fmu_kit::persist_fields!(pub
/// SavedState(ModelState) { x, history });` declares `pub struct SavedState(pub ModelState)`.
/// `field: Saved` writes a `Copy` field through the newtype `Saved` of another invocation.
/// Every field of the struct is listed (the struct expression in `load` checks that).
#[macro_export]
macro_rules! persist_fields {
    (@load $r:ident) => { $crate::Persist::load($r)? };
    (@load $r:ident $via:ident) => { <$via as $crate::Persist>::load($r)?.0 };
    ($(#[$meta:meta])* $vis:vis $name:ident($ty:ident) {
        $($field:ident $(: $via:ident)?),+ $(,)?
    }) => {
        $(#[$meta])*
        #[derive(Clone, Debug)]
        $vis struct $name(#[doc = "The value saved."] pub $ty);
        impl $crate::Persist for $name {
            fn save(&self, w: &mut $crate::StateWriter) {
                $($crate::Persist::save(&$($via)?(self.0.$field), w);)+
            }
            fn load(
                r: &mut $crate::StateReader<'_>,
            ) -> ::std::result::Result<Self, $crate::ModelError> {
                Ok($name($ty { $($field: $crate::persist_fields!(@load r $($via)?)),+ }))
            }
        }
    };
}

/// Export `$model` (a type implementing [`Model`]) as an FMI 2.0 and FMI 3.0 Co-Simulation FMU
/// (both symbol sets in one library) whose modelIdentifier is the crate name. Use once per
/// cdylib crate, at the crate root.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        #[doc(hidden)]
        type __FmuKitModel = $model;

        /// The generated FMI 2.0 entry points (see the `fmu-kit` crate).
        #[doc(hidden)]
        #[allow(non_snake_case, missing_docs, clippy::missing_safety_doc)]
        pub mod __fmu_kit_fmi2 {
            use super::__FmuKitModel as M;
            use ::std::ffi::c_char;
            use $crate::export as e;
            use $crate::state::Call;
            use $crate::sys::*;

            const ID: &str = env!("CARGO_CRATE_NAME");

            // Every function forwards the importer's arguments unchanged; the kit checks
            // them (null, lengths, state) as far as C allows, hence one SAFETY note for all:
            // SAFETY (all bodies below): arguments come from an FMI 2.0 importer.

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                e::get_types_platform()
            }
            const _: fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetVersion() -> *const c_char {
                e::get_version()
            }
            const _: fmi2GetVersionTYPE = Some(fmi2GetVersion);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                cats: *const fmi2String,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e::set_debug_logging::<M>(
                        "fmi2SetDebugLogging",
                        Call::SetDebugLogging,
                        c,
                        on,
                        n,
                        cats,
                    )
                }
            }
            const _: fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                ty: fmi2Type,
                guid: fmi2String,
                res: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e::instantiate::<M>(ID, name, ty, guid, res, functions, visible, logging_on)
                }
            }
            const _: fmi2InstantiateTYPE = Some(fmi2Instantiate);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                // SAFETY: forwarded from the importer.
                unsafe { e::free_instance::<M>(c) }
            }
            const _: fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tol_defined: fmi2Boolean,
                tol: fmi2Real,
                start: fmi2Real,
                stop_defined: fmi2Boolean,
                stop: fmi2Real,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::setup_experiment::<M>(c, tol_defined, tol, start, stop_defined, stop) }
            }
            const _: fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::enter_initialization_mode::<M>(c) }
            }
            const _: fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::exit_initialization_mode::<M>(c) }
            }
            const _: fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::terminate::<M>(c) }
            }
            const _: fmi2TerminateTYPE = Some(fmi2Terminate);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::reset::<M>(c) }
            }
            const _: fmi2ResetTYPE = Some(fmi2Reset);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::get_real::<M>(c, vr, n, v) }
            }
            const _: fmi2GetRealTYPE = Some(fmi2GetReal);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::get_integer::<M>(c, vr, n, v) }
            }
            const _: fmi2GetIntegerTYPE = Some(fmi2GetInteger);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::get_boolean::<M>(c, vr, n, v) }
            }
            const _: fmi2GetBooleanTYPE = Some(fmi2GetBoolean);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2String,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::string_access::<M>(c, "fmi2GetString", Call::Get, vr, n, v.is_null()) }
            }
            const _: fmi2GetStringTYPE = Some(fmi2GetString);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Real,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::set_real::<M>(c, vr, n, v) }
            }
            const _: fmi2SetRealTYPE = Some(fmi2SetReal);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::set_integer::<M>(c, vr, n, v) }
            }
            const _: fmi2SetIntegerTYPE = Some(fmi2SetInteger);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::set_boolean::<M>(c, vr, n, v) }
            }
            const _: fmi2SetBooleanTYPE = Some(fmi2SetBoolean);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2String,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::string_access::<M>(c, "fmi2SetString", Call::Set, vr, n, v.is_null()) }
            }
            const _: fmi2SetStringTYPE = Some(fmi2SetString);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::get_fmu_state::<M>("fmi2GetFMUstate", Call::FmuState, c, s) }
            }
            const _: fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::set_fmu_state::<M>("fmi2SetFMUstate", Call::FmuState, c, s) }
            }
            const _: fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::free_fmu_state::<M>("fmi2FreeFMUstate", Call::Free, c, s) }
            }
            const _: fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                s: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e::serialized_fmu_state_size::<M>(
                        "fmi2SerializedFMUstateSize",
                        Call::FmuState,
                        c,
                        s,
                        size,
                    )
                }
            }
            const _: fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
                buf: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e::serialize_fmu_state::<M>(
                        "fmi2SerializeFMUstate",
                        Call::FmuState,
                        c,
                        s,
                        buf,
                        size,
                    )
                }
            }
            const _: fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                buf: *const fmi2Byte,
                size: usize,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e::deserialize_fmu_state::<M>(
                        "fmi2DeSerializeFMUstate",
                        Call::FmuState,
                        c,
                        buf,
                        size,
                        s,
                    )
                }
            }
            const _: fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _u: *const fmi2ValueReference,
                _nu: usize,
                _k: *const fmi2ValueReference,
                _nk: usize,
                _dk: *const fmi2Real,
                _du: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e::unsupported::<M>(
                        c,
                        "fmi2GetDirectionalDerivative",
                        Call::DirectionalDerivative,
                        "providesDirectionalDerivative is false",
                    )
                }
            }
            const _: fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _order: *const fmi2Integer,
                _v: *const fmi2Real,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e::unsupported::<M>(
                        c,
                        "fmi2SetRealInputDerivatives",
                        Call::SetInputDerivatives,
                        "canInterpolateInputs is false",
                    )
                }
            }
            const _: fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _order: *const fmi2Integer,
                _v: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e::unsupported::<M>(
                        c,
                        "fmi2GetRealOutputDerivatives",
                        Call::GetOutputDerivatives,
                        "maxOutputDerivativeOrder is 0",
                    )
                }
            }
            const _: fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                no_set_prior: fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::do_step::<M>(c, t, h, no_set_prior) }
            }
            const _: fmi2DoStepTYPE = Some(fmi2DoStep);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e::unsupported::<M>(
                        c,
                        "fmi2CancelStep",
                        Call::CancelStep,
                        "fmi2DoStep never returns fmi2Pending",
                    )
                }
            }
            const _: fmi2CancelStepTYPE = Some(fmi2CancelStep);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Status,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::get_status::<M>(c, k, v) }
            }
            const _: fmi2GetStatusTYPE = Some(fmi2GetStatus);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::get_real_status::<M>(c, k, v) }
            }
            const _: fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::get_integer_status::<M>(c, k, v) }
            }
            const _: fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::get_boolean_status::<M>(c, k, v) }
            }
            const _: fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2String,
            ) -> fmi2Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::get_string_status::<M>(c, k, v) }
            }
            const _: fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);

            /// modelDescription.xml, NUL-terminated, static (packaging contract with xtask).
            #[unsafe(no_mangle)]
            pub extern "C" fn fmu_kit_model_description() -> *const c_char {
                static TEXT: ::std::sync::OnceLock<Option<::std::ffi::CString>> =
                    ::std::sync::OnceLock::new();
                e::static_text(&TEXT, "modelDescription.xml", || {
                    $crate::xml::model_description(
                        ID,
                        &<M as $crate::Model>::INFO,
                        <M as $crate::Model>::VARIABLES,
                    )
                })
            }

            /// documentation/index.html, NUL-terminated, static (packaging contract with xtask).
            #[unsafe(no_mangle)]
            pub extern "C" fn fmu_kit_documentation_html() -> *const c_char {
                static TEXT: ::std::sync::OnceLock<Option<::std::ffi::CString>> =
                    ::std::sync::OnceLock::new();
                e::static_text(&TEXT, "documentation/index.html", || {
                    $crate::xml::documentation_html(
                        ID,
                        &<M as $crate::Model>::INFO,
                        <M as $crate::Model>::VARIABLES,
                    )
                })
            }

            #[test]
            fn fmu_kit_table_is_valid() {
                if let Err(e) = $crate::check_model::<M>(ID) {
                    panic!("{e}");
                }
            }
        }

        $crate::__fmu_kit_fmi3_symbols!();
    };
}
