//! The `fmi3*` symbols of `export_fmi2!` (FMI 3.0 Co-Simulation beside FMI 2.0 in one
//! library): each forwards to `export3.rs` and is checked against the typedef of the
//! official FMI 3.0 header (`fmi-sys`, feature fmi3).

/// The fmi3* entry points of `$model`; `export_fmi2!` calls this (not for FMU crates).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmu_kit_fmi3_symbols {
    () => {
        /// The generated FMI 3.0 entry points (see the `fmu-kit` crate).
        #[doc(hidden)]
        #[allow(
            non_snake_case,
            missing_docs,
            clippy::missing_safety_doc,
            clippy::too_many_arguments
        )]
        pub mod __fmu_kit_fmi3 {
            use super::__FmuKitModel as M;
            use ::std::ffi::{c_char, c_void};
            use $crate::export as e;
            use $crate::export3 as e3;
            use $crate::state::Call3;
            use $crate::sys3::*;

            const ID: &str = env!("CARGO_CRATE_NAME");

            // SAFETY (all bodies below): arguments come from an FMI 3.0 importer and are
            // forwarded unchanged; the kit checks them (null, counts, state) as far as C allows.

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetVersion() -> *const c_char {
                e3::get_version()
            }
            const _: fmi3GetVersionTYPE = Some(fmi3GetVersion);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                c: fmi3Instance,
                on: fmi3Boolean,
                n: usize,
                cats: *const fmi3String,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::set_debug_logging::<M>(c, on, n, cats) }
            }
            const _: fmi3SetDebugLoggingTYPE = Some(fmi3SetDebugLogging);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: fmi3String,
                token: fmi3String,
                _res: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                event_mode_used: fmi3Boolean,
                _early_return_allowed: fmi3Boolean,
                _required: *const fmi3ValueReference,
                _n_required: usize,
                env: fmi3InstanceEnvironment,
                log: fmi3LogMessageCallback,
                _intermediate: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::instantiate_cs::<M>(ID, name, token, event_mode_used, logging_on, env, log)
                }
            }
            const _: fmi3InstantiateCoSimulationTYPE = Some(fmi3InstantiateCoSimulation);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                _name: fmi3String,
                _token: fmi3String,
                _res: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                log: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                // SAFETY: forwarded from the importer.
                unsafe { e3::instantiate_other("fmi3InstantiateModelExchange", env, log) }
            }
            const _: fmi3InstantiateModelExchangeTYPE = Some(fmi3InstantiateModelExchange);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                name: fmi3String,
                token: fmi3String,
                _res: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                log: fmi3LogMessageCallback,
                clock_update: fmi3ClockUpdateCallback,
                lock: fmi3LockPreemptionCallback,
                unlock: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::instantiate_se::<M>(
                        ID,
                        name,
                        token,
                        logging_on,
                        env,
                        log,
                        clock_update,
                        lock,
                        unlock,
                    )
                }
            }
            const _: fmi3InstantiateScheduledExecutionTYPE =
                Some(fmi3InstantiateScheduledExecution);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
                // SAFETY: forwarded from the importer.
                unsafe { e::free_instance::<M>(c) }
            }
            const _: fmi3FreeInstanceTYPE = Some(fmi3FreeInstance);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                c: fmi3Instance,
                _tol_defined: fmi3Boolean,
                _tol: fmi3Float64,
                start: fmi3Float64,
                stop_defined: fmi3Boolean,
                stop: fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::enter_initialization_mode::<M>(c, start, stop_defined, stop) }
            }
            const _: fmi3EnterInitializationModeTYPE = Some(fmi3EnterInitializationMode);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::exit_initialization_mode::<M>(c) }
            }
            const _: fmi3ExitInitializationModeTYPE = Some(fmi3ExitInitializationMode);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::enter_event_mode::<M>(c) }
            }
            const _: fmi3EnterEventModeTYPE = Some(fmi3EnterEventMode);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::terminate::<M>(c) }
            }
            const _: fmi3TerminateTYPE = Some(fmi3Terminate);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::reset::<M>(c) }
            }
            const _: fmi3ResetTYPE = Some(fmi3Reset);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::enter_step_mode::<M>(c) }
            }
            const _: fmi3EnterStepModeTYPE = Some(fmi3EnterStepMode);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetFloat64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *mut fmi3Float64,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::get_float64::<M>(c, vr, nvr, v, nv) }
            }
            const _: fmi3GetFloat64TYPE = Some(fmi3GetFloat64);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetFloat64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *const fmi3Float64,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::set_float64::<M>(c, vr, nvr, v, nv) }
            }
            const _: fmi3SetFloat64TYPE = Some(fmi3SetFloat64);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *mut fmi3Int32,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::get_int32::<M>(c, vr, nvr, v, nv) }
            }
            const _: fmi3GetInt32TYPE = Some(fmi3GetInt32);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *const fmi3Int32,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::set_int32::<M>(c, vr, nvr, v, nv) }
            }
            const _: fmi3SetInt32TYPE = Some(fmi3SetInt32);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetBoolean(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *mut fmi3Boolean,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::get_boolean::<M>(c, vr, nvr, v, nv) }
            }
            const _: fmi3GetBooleanTYPE = Some(fmi3GetBoolean);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetBoolean(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *const fmi3Boolean,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::set_boolean::<M>(c, vr, nvr, v, nv) }
            }
            const _: fmi3SetBooleanTYPE = Some(fmi3SetBoolean);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetFloat32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *mut fmi3Float32,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::no_such_type::<M>(c, "fmi3GetFloat32", false, vr, nvr, v.is_null(), nv)
                }
            }
            const _: fmi3GetFloat32TYPE = Some(fmi3GetFloat32);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetFloat32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *const fmi3Float32,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::no_such_type::<M>(c, "fmi3SetFloat32", true, vr, nvr, v.is_null(), nv)
                }
            }
            const _: fmi3SetFloat32TYPE = Some(fmi3SetFloat32);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetInt8(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *mut fmi3Int8,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::no_such_type::<M>(c, "fmi3GetInt8", false, vr, nvr, v.is_null(), nv) }
            }
            const _: fmi3GetInt8TYPE = Some(fmi3GetInt8);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetInt8(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *const fmi3Int8,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::no_such_type::<M>(c, "fmi3SetInt8", true, vr, nvr, v.is_null(), nv) }
            }
            const _: fmi3SetInt8TYPE = Some(fmi3SetInt8);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetUInt8(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *mut fmi3UInt8,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::no_such_type::<M>(c, "fmi3GetUInt8", false, vr, nvr, v.is_null(), nv) }
            }
            const _: fmi3GetUInt8TYPE = Some(fmi3GetUInt8);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetUInt8(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *const fmi3UInt8,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::no_such_type::<M>(c, "fmi3SetUInt8", true, vr, nvr, v.is_null(), nv) }
            }
            const _: fmi3SetUInt8TYPE = Some(fmi3SetUInt8);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetInt16(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *mut fmi3Int16,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::no_such_type::<M>(c, "fmi3GetInt16", false, vr, nvr, v.is_null(), nv) }
            }
            const _: fmi3GetInt16TYPE = Some(fmi3GetInt16);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetInt16(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *const fmi3Int16,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::no_such_type::<M>(c, "fmi3SetInt16", true, vr, nvr, v.is_null(), nv) }
            }
            const _: fmi3SetInt16TYPE = Some(fmi3SetInt16);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetUInt16(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *mut fmi3UInt16,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::no_such_type::<M>(c, "fmi3GetUInt16", false, vr, nvr, v.is_null(), nv)
                }
            }
            const _: fmi3GetUInt16TYPE = Some(fmi3GetUInt16);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetUInt16(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *const fmi3UInt16,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::no_such_type::<M>(c, "fmi3SetUInt16", true, vr, nvr, v.is_null(), nv) }
            }
            const _: fmi3SetUInt16TYPE = Some(fmi3SetUInt16);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetUInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *mut fmi3UInt32,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::no_such_type::<M>(c, "fmi3GetUInt32", false, vr, nvr, v.is_null(), nv)
                }
            }
            const _: fmi3GetUInt32TYPE = Some(fmi3GetUInt32);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetUInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *const fmi3UInt32,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::no_such_type::<M>(c, "fmi3SetUInt32", true, vr, nvr, v.is_null(), nv) }
            }
            const _: fmi3SetUInt32TYPE = Some(fmi3SetUInt32);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetInt64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *mut fmi3Int64,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::no_such_type::<M>(c, "fmi3GetInt64", false, vr, nvr, v.is_null(), nv) }
            }
            const _: fmi3GetInt64TYPE = Some(fmi3GetInt64);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetInt64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *const fmi3Int64,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::no_such_type::<M>(c, "fmi3SetInt64", true, vr, nvr, v.is_null(), nv) }
            }
            const _: fmi3SetInt64TYPE = Some(fmi3SetInt64);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetUInt64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *mut fmi3UInt64,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::no_such_type::<M>(c, "fmi3GetUInt64", false, vr, nvr, v.is_null(), nv)
                }
            }
            const _: fmi3GetUInt64TYPE = Some(fmi3GetUInt64);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetUInt64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *const fmi3UInt64,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::no_such_type::<M>(c, "fmi3SetUInt64", true, vr, nvr, v.is_null(), nv) }
            }
            const _: fmi3SetUInt64TYPE = Some(fmi3SetUInt64);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetString(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *mut fmi3String,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::no_such_type::<M>(c, "fmi3GetString", false, vr, nvr, v.is_null(), nv)
                }
            }
            const _: fmi3GetStringTYPE = Some(fmi3GetString);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetString(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *const fmi3String,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::no_such_type::<M>(c, "fmi3SetString", true, vr, nvr, v.is_null(), nv) }
            }
            const _: fmi3SetStringTYPE = Some(fmi3SetString);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetBinary(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                sizes: *mut usize,
                v: *mut fmi3Binary,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::no_such_type::<M>(
                        c,
                        "fmi3GetBinary",
                        false,
                        vr,
                        nvr,
                        v.is_null() || sizes.is_null(),
                        nv,
                    )
                }
            }
            const _: fmi3GetBinaryTYPE = Some(fmi3GetBinary);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetBinary(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                sizes: *const usize,
                v: *const fmi3Binary,
                nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::no_such_type::<M>(
                        c,
                        "fmi3SetBinary",
                        true,
                        vr,
                        nvr,
                        v.is_null() || sizes.is_null(),
                        nv,
                    )
                }
            }
            const _: fmi3SetBinaryTYPE = Some(fmi3SetBinary);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetClock(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *mut fmi3Clock,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer; fmi3Clock is one byte.
                unsafe { e3::clock_access::<M>(c, false, vr, nvr, v as *mut u8) }
            }
            const _: fmi3GetClockTYPE = Some(fmi3GetClock);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetClock(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                v: *const fmi3Clock,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer; only read (a const array), one byte each.
                unsafe { e3::clock_access::<M>(c, true, vr, nvr, v as *mut u8) }
            }
            const _: fmi3SetClockTYPE = Some(fmi3SetClock);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetFMUState(
                c: fmi3Instance,
                s: *mut fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::get_fmu_state::<M>("fmi3GetFMUState", Call3::FmuState, c, s) }
            }
            const _: fmi3GetFMUStateTYPE = Some(fmi3GetFMUState);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetFMUState(
                c: fmi3Instance,
                s: fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::set_fmu_state::<M>("fmi3SetFMUState", Call3::FmuState, c, s) }
            }
            const _: fmi3SetFMUStateTYPE = Some(fmi3SetFMUState);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3FreeFMUState(
                c: fmi3Instance,
                s: *mut fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e::free_fmu_state::<M>("fmi3FreeFMUState", Call3::Free, c, s) }
            }
            const _: fmi3FreeFMUStateTYPE = Some(fmi3FreeFMUState);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                c: fmi3Instance,
                s: fmi3FMUState,
                size: *mut usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e::serialized_fmu_state_size::<M>(
                        "fmi3SerializedFMUStateSize",
                        Call3::FmuState,
                        c,
                        s,
                        size,
                    )
                }
            }
            const _: fmi3SerializedFMUStateSizeTYPE = Some(fmi3SerializedFMUStateSize);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                c: fmi3Instance,
                s: fmi3FMUState,
                buf: *mut fmi3Byte,
                size: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer (bytes either way).
                unsafe {
                    e::serialize_fmu_state::<M>(
                        "fmi3SerializeFMUState",
                        Call3::FmuState,
                        c,
                        s,
                        buf as *mut c_char,
                        size,
                    )
                }
            }
            const _: fmi3SerializeFMUStateTYPE = Some(fmi3SerializeFMUState);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                c: fmi3Instance,
                buf: *const fmi3Byte,
                size: usize,
                s: *mut fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer (bytes either way).
                unsafe {
                    e::deserialize_fmu_state::<M>(
                        "fmi3DeserializeFMUState",
                        Call3::FmuState,
                        c,
                        buf as *const c_char,
                        size,
                        s,
                    )
                }
            }
            const _: fmi3DeserializeFMUStateTYPE = Some(fmi3DeserializeFMUState);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                c: fmi3Instance,
                need_update: *mut fmi3Boolean,
                terminate: *mut fmi3Boolean,
                nominals_changed: *mut fmi3Boolean,
                values_changed: *mut fmi3Boolean,
                next_defined: *mut fmi3Boolean,
                next_time: *mut fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::update_discrete_states::<M>(
                        c,
                        need_update,
                        terminate,
                        nominals_changed,
                        values_changed,
                        next_defined,
                        next_time,
                    )
                }
            }
            const _: fmi3UpdateDiscreteStatesTYPE = Some(fmi3UpdateDiscreteStates);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3DoStep(
                c: fmi3Instance,
                t: fmi3Float64,
                h: fmi3Float64,
                _no_set_prior: fmi3Boolean,
                event_needed: *mut fmi3Boolean,
                terminate: *mut fmi3Boolean,
                early_return: *mut fmi3Boolean,
                last_time: *mut fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::do_step::<M>(c, t, h, event_needed, terminate, early_return, last_time)
                }
            }
            const _: fmi3DoStepTYPE = Some(fmi3DoStep);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                intervals: *mut fmi3Float64,
                qualifiers: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::timing::<M>(
                        c,
                        "fmi3GetIntervalDecimal",
                        e3::Timing::IntervalDecimal,
                        vr,
                        nvr,
                        intervals as *mut c_void,
                        ::std::ptr::null_mut(),
                        qualifiers,
                    )
                }
            }
            const _: fmi3GetIntervalDecimalTYPE = Some(fmi3GetIntervalDecimal);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                counters: *mut fmi3UInt64,
                resolutions: *mut fmi3UInt64,
                qualifiers: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::timing::<M>(
                        c,
                        "fmi3GetIntervalFraction",
                        e3::Timing::IntervalFraction,
                        vr,
                        nvr,
                        counters as *mut c_void,
                        resolutions,
                        qualifiers,
                    )
                }
            }
            const _: fmi3GetIntervalFractionTYPE = Some(fmi3GetIntervalFraction);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                shifts: *mut fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::timing::<M>(
                        c,
                        "fmi3GetShiftDecimal",
                        e3::Timing::ShiftDecimal,
                        vr,
                        nvr,
                        shifts as *mut c_void,
                        ::std::ptr::null_mut(),
                        ::std::ptr::null_mut(),
                    )
                }
            }
            const _: fmi3GetShiftDecimalTYPE = Some(fmi3GetShiftDecimal);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                counters: *mut fmi3UInt64,
                resolutions: *mut fmi3UInt64,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::timing::<M>(
                        c,
                        "fmi3GetShiftFraction",
                        e3::Timing::ShiftFraction,
                        vr,
                        nvr,
                        counters as *mut c_void,
                        resolutions,
                        ::std::ptr::null_mut(),
                    )
                }
            }
            const _: fmi3GetShiftFractionTYPE = Some(fmi3GetShiftFraction);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                c: fmi3Instance,
                _vr: fmi3ValueReference,
                _n: *mut usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::unsupported::<M>(
                        c,
                        "fmi3GetNumberOfVariableDependencies",
                        "the dependencies are in modelDescription.xml",
                    )
                }
            }
            const _: fmi3GetNumberOfVariableDependenciesTYPE =
                Some(fmi3GetNumberOfVariableDependencies);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                c: fmi3Instance,
                _dependent: fmi3ValueReference,
                _ei: *mut usize,
                _independents: *mut fmi3ValueReference,
                _eii: *mut usize,
                _kinds: *mut fmi3DependencyKind,
                _n: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::unsupported::<M>(
                        c,
                        "fmi3GetVariableDependencies",
                        "the dependencies are in modelDescription.xml",
                    )
                }
            }
            const _: fmi3GetVariableDependenciesTYPE = Some(fmi3GetVariableDependencies);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                c: fmi3Instance,
                _u: *const fmi3ValueReference,
                _nu: usize,
                _k: *const fmi3ValueReference,
                _nk: usize,
                _seed: *const fmi3Float64,
                _ns: usize,
                _sens: *mut fmi3Float64,
                _nsens: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::unsupported::<M>(
                        c,
                        "fmi3GetDirectionalDerivative",
                        "providesDirectionalDerivatives is false",
                    )
                }
            }
            const _: fmi3GetDirectionalDerivativeTYPE = Some(fmi3GetDirectionalDerivative);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
                c: fmi3Instance,
                _u: *const fmi3ValueReference,
                _nu: usize,
                _k: *const fmi3ValueReference,
                _nk: usize,
                _seed: *const fmi3Float64,
                _ns: usize,
                _sens: *mut fmi3Float64,
                _nsens: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::unsupported::<M>(
                        c,
                        "fmi3GetAdjointDerivative",
                        "providesAdjointDerivatives is false",
                    )
                }
            }
            const _: fmi3GetAdjointDerivativeTYPE = Some(fmi3GetAdjointDerivative);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::unsupported::<M>(
                        c,
                        "fmi3EnterConfigurationMode",
                        "this FMU has no structural parameters",
                    )
                }
            }
            const _: fmi3EnterConfigurationModeTYPE = Some(fmi3EnterConfigurationMode);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::unsupported::<M>(
                        c,
                        "fmi3ExitConfigurationMode",
                        "this FMU has no structural parameters",
                    )
                }
            }
            const _: fmi3ExitConfigurationModeTYPE = Some(fmi3ExitConfigurationMode);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n: usize,
                _i: *const fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::unsupported::<M>(
                        c,
                        "fmi3SetIntervalDecimal",
                        "the clock's interval is set by the FMU, not the importer",
                    )
                }
            }
            const _: fmi3SetIntervalDecimalTYPE = Some(fmi3SetIntervalDecimal);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n: usize,
                _counters: *const fmi3UInt64,
                _r: *const fmi3UInt64,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::unsupported::<M>(
                        c,
                        "fmi3SetIntervalFraction",
                        "the clock's interval is set by the FMU, not the importer",
                    )
                }
            }
            const _: fmi3SetIntervalFractionTYPE = Some(fmi3SetIntervalFraction);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n: usize,
                _s: *const fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::unsupported::<M>(c, "fmi3SetShiftDecimal", "the clock's shift is 0") }
            }
            const _: fmi3SetShiftDecimalTYPE = Some(fmi3SetShiftDecimal);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n: usize,
                _counters: *const fmi3UInt64,
                _r: *const fmi3UInt64,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::unsupported::<M>(c, "fmi3SetShiftFraction", "the clock's shift is 0") }
            }
            const _: fmi3SetShiftFractionTYPE = Some(fmi3SetShiftFraction);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::unsupported::<M>(
                        c,
                        "fmi3EvaluateDiscreteStates",
                        "Co-Simulation without Scheduled Execution or Model Exchange",
                    )
                }
            }
            const _: fmi3EvaluateDiscreteStatesTYPE = Some(fmi3EvaluateDiscreteStates);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: fmi3Instance) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::unsupported::<M>(
                        c,
                        "fmi3EnterContinuousTimeMode",
                        "Model Exchange is not supported",
                    )
                }
            }
            const _: fmi3EnterContinuousTimeModeTYPE = Some(fmi3EnterContinuousTimeMode);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                c: fmi3Instance,
                _nsp: fmi3Boolean,
                _enter: *mut fmi3Boolean,
                _term: *mut fmi3Boolean,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::unsupported::<M>(
                        c,
                        "fmi3CompletedIntegratorStep",
                        "Model Exchange is not supported",
                    )
                }
            }
            const _: fmi3CompletedIntegratorStepTYPE = Some(fmi3CompletedIntegratorStep);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetTime(c: fmi3Instance, _t: fmi3Float64) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::unsupported::<M>(c, "fmi3SetTime", "Model Exchange is not supported") }
            }
            const _: fmi3SetTimeTYPE = Some(fmi3SetTime);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                c: fmi3Instance,
                _x: *const fmi3Float64,
                _n: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::unsupported::<M>(
                        c,
                        "fmi3SetContinuousStates",
                        "Model Exchange is not supported",
                    )
                }
            }
            const _: fmi3SetContinuousStatesTYPE = Some(fmi3SetContinuousStates);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
                c: fmi3Instance,
                _dx: *mut fmi3Float64,
                _n: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::unsupported::<M>(
                        c,
                        "fmi3GetContinuousStateDerivatives",
                        "Model Exchange is not supported",
                    )
                }
            }
            const _: fmi3GetContinuousStateDerivativesTYPE =
                Some(fmi3GetContinuousStateDerivatives);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetEventIndicators(
                c: fmi3Instance,
                _z: *mut fmi3Float64,
                _n: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::unsupported::<M>(
                        c,
                        "fmi3GetEventIndicators",
                        "Model Exchange is not supported",
                    )
                }
            }
            const _: fmi3GetEventIndicatorsTYPE = Some(fmi3GetEventIndicators);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetContinuousStates(
                c: fmi3Instance,
                _x: *mut fmi3Float64,
                _n: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::unsupported::<M>(
                        c,
                        "fmi3GetContinuousStates",
                        "Model Exchange is not supported",
                    )
                }
            }
            const _: fmi3GetContinuousStatesTYPE = Some(fmi3GetContinuousStates);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
                c: fmi3Instance,
                _x: *mut fmi3Float64,
                _n: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::unsupported::<M>(
                        c,
                        "fmi3GetNominalsOfContinuousStates",
                        "Model Exchange is not supported",
                    )
                }
            }
            const _: fmi3GetNominalsOfContinuousStatesTYPE =
                Some(fmi3GetNominalsOfContinuousStates);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
                c: fmi3Instance,
                _n: *mut usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::unsupported::<M>(
                        c,
                        "fmi3GetNumberOfEventIndicators",
                        "Model Exchange is not supported",
                    )
                }
            }
            const _: fmi3GetNumberOfEventIndicatorsTYPE = Some(fmi3GetNumberOfEventIndicators);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
                c: fmi3Instance,
                _n: *mut usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::unsupported::<M>(
                        c,
                        "fmi3GetNumberOfContinuousStates",
                        "Model Exchange is not supported",
                    )
                }
            }
            const _: fmi3GetNumberOfContinuousStatesTYPE = Some(fmi3GetNumberOfContinuousStates);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _orders: *const fmi3Int32,
                _v: *mut fmi3Float64,
                _nv: usize,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe {
                    e3::unsupported::<M>(
                        c,
                        "fmi3GetOutputDerivatives",
                        "maxOutputDerivativeOrder is 0",
                    )
                }
            }
            const _: fmi3GetOutputDerivativesTYPE = Some(fmi3GetOutputDerivatives);

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(
                c: fmi3Instance,
                clock: fmi3ValueReference,
                t: fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: forwarded from the importer.
                unsafe { e3::activate_model_partition::<M>(c, clock, t) }
            }
            const _: fmi3ActivateModelPartitionTYPE = Some(fmi3ActivateModelPartition);

            /// The FMI 3.0 modelDescription.xml, NUL-terminated, static (packaging contract).
            #[unsafe(no_mangle)]
            pub extern "C" fn fmu_kit_model_description3() -> *const c_char {
                static TEXT: ::std::sync::OnceLock<Option<::std::ffi::CString>> =
                    ::std::sync::OnceLock::new();
                e::static_text(&TEXT, "FMI 3.0 modelDescription.xml", || {
                    $crate::xml3::model_description(
                        ID,
                        &<M as $crate::Model>::INFO,
                        <M as $crate::Model>::VARIABLES,
                    )
                })
            }
        }
    };
}
