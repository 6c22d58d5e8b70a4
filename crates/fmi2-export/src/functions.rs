//! The 34 functions of FMI 2.0 Co-Simulation, written once.
//!
//! [`fmi2_functions!`](crate::fmi2_functions) holds the table: for each function its C
//! name, the name of its Rust implementation in [`crate::entry`] and its C signature. From
//! that one table come
//! - the `fmi2…TYPE` function-pointer types (`fmi2FunctionTypes.h`), below;
//! - [`Fmi2Functions`], the resolved functions of a loaded binary, for importers and ABI
//!   tests;
//! - the exported `extern "C"` functions of an FMU ([`export_fmi2!`](crate::export_fmi2)).

#![allow(non_camel_case_types, non_snake_case)]

use std::ffi::{c_void, CStr};

/// The table of the 34 FMI 2.0 CS functions, expanded in a mode: `types` (the `TYPE`
/// aliases), `functions` (the [`Fmi2Functions`] struct) or `export Slave` (the exported
/// functions of an FMU). Use [`export_fmi2!`](crate::export_fmi2) rather than this macro.
#[macro_export]
#[doc(hidden)]
macro_rules! fmi2_functions {
    (@list types [] $($name:ident $rust:ident $ty:ident ($($arg:ident : $aty:ty),*) -> $ret:ty;)*) => {
        $(
            #[doc = concat!("`", stringify!($ty), "` of `fmi2FunctionTypes.h`.")]
            pub type $ty = unsafe extern "C" fn($($arg: $aty),*) -> $ret;
        )*
        /// The C names of the 34 functions, in the standard's order.
        pub const NAMES: [&str; 34] = [$(stringify!($name)),*];
    };
    (@list functions [] $($name:ident $rust:ident $ty:ident ($($arg:ident : $aty:ty),*) -> $ret:ty;)*) => {
        /// The 34 functions of a loaded FMI 2.0 CS binary.
        #[derive(Clone, Copy)]
        pub struct Fmi2Functions {
            $(
                #[doc = concat!("`", stringify!($name), "`.")]
                pub $name: $ty,
            )*
        }
        impl Fmi2Functions {
            /// Resolves every function through `lookup` (the symbol's address for a
            /// zero-terminated name, or `None`); the error names the first one missing.
            ///
            /// # Safety
            /// Each address `lookup` returns must be the function of that name with the
            /// signature of FMI 2.0, valid for as long as the result is used.
            pub unsafe fn load(
                mut lookup: impl FnMut(&CStr) -> Option<*const c_void>,
            ) -> Result<Self, &'static str> {
                Ok(Self {
                    $(
                        $name: {
                            let name = concat!(stringify!($name), "\0");
                            let c = CStr::from_bytes_with_nul(name.as_bytes())
                                .map_err(|_| stringify!($name))?;
                            let p = lookup(c)
                                .filter(|p| !p.is_null())
                                .ok_or(stringify!($name))?;
                            // SAFETY: the caller guarantees that `p` is this function
                            // with this signature; a function pointer and a data
                            // pointer have the same size on every FMI platform
                            unsafe { std::mem::transmute::<*const c_void, $ty>(p) }
                        },
                    )*
                })
            }
        }
    };
    (@list export [$slave:ty] $($name:ident $rust:ident $ty:ident ($($arg:ident : $aty:ty),*) -> $ret:ty;)*) => {
        $(
            #[doc = concat!("`", stringify!($name), "`: see [`", stringify!($crate), "::entry::", stringify!($rust), "`].")]
            ///
            /// # Safety
            /// Pointers must be NULL or valid as the FMI 2.0 standard describes for this
            /// function.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $name($($arg: $aty),*) -> $ret {
                // SAFETY: the arguments come from the host under the FMI 2.0 contract,
                // which is the contract of the entry function
                unsafe { $crate::entry::$rust::<$slave>($($arg),*) }
            }
            const _: $crate::functions::$ty = $name;
        )*
    };
    ($mode:ident $($args:tt)*) => {
        $crate::fmi2_functions! { @list $mode [$($args)*]
            fmi2GetTypesPlatform get_types_platform fmi2GetTypesPlatformTYPE () -> *const $crate::ffi::c_char;
            fmi2GetVersion get_version fmi2GetVersionTYPE () -> *const $crate::ffi::c_char;
            fmi2SetDebugLogging set_debug_logging fmi2SetDebugLoggingTYPE (c: $crate::ffi::fmi2Component, loggingOn: $crate::ffi::fmi2Boolean, nCategories: usize, categories: *const $crate::ffi::fmi2String) -> $crate::ffi::fmi2Status;
            fmi2Instantiate instantiate fmi2InstantiateTYPE (instanceName: $crate::ffi::fmi2String, fmuType: $crate::ffi::fmi2Type, fmuGUID: $crate::ffi::fmi2String, fmuResourceLocation: $crate::ffi::fmi2String, functions: *const $crate::ffi::fmi2CallbackFunctions, visible: $crate::ffi::fmi2Boolean, loggingOn: $crate::ffi::fmi2Boolean) -> $crate::ffi::fmi2Component;
            fmi2FreeInstance free_instance fmi2FreeInstanceTYPE (c: $crate::ffi::fmi2Component) -> ();
            fmi2SetupExperiment setup_experiment fmi2SetupExperimentTYPE (c: $crate::ffi::fmi2Component, toleranceDefined: $crate::ffi::fmi2Boolean, tolerance: $crate::ffi::fmi2Real, startTime: $crate::ffi::fmi2Real, stopTimeDefined: $crate::ffi::fmi2Boolean, stopTime: $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status;
            fmi2EnterInitializationMode enter_initialization_mode fmi2EnterInitializationModeTYPE (c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status;
            fmi2ExitInitializationMode exit_initialization_mode fmi2ExitInitializationModeTYPE (c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status;
            fmi2Terminate terminate fmi2TerminateTYPE (c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status;
            fmi2Reset reset fmi2ResetTYPE (c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status;
            fmi2GetReal get_real fmi2GetRealTYPE (c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *mut $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status;
            fmi2GetInteger get_integer fmi2GetIntegerTYPE (c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *mut $crate::ffi::fmi2Integer) -> $crate::ffi::fmi2Status;
            fmi2GetBoolean get_boolean fmi2GetBooleanTYPE (c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *mut $crate::ffi::fmi2Boolean) -> $crate::ffi::fmi2Status;
            fmi2GetString get_string fmi2GetStringTYPE (c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *mut $crate::ffi::fmi2String) -> $crate::ffi::fmi2Status;
            fmi2SetReal set_real fmi2SetRealTYPE (c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *const $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status;
            fmi2SetInteger set_integer fmi2SetIntegerTYPE (c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *const $crate::ffi::fmi2Integer) -> $crate::ffi::fmi2Status;
            fmi2SetBoolean set_boolean fmi2SetBooleanTYPE (c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *const $crate::ffi::fmi2Boolean) -> $crate::ffi::fmi2Status;
            fmi2SetString set_string fmi2SetStringTYPE (c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *const $crate::ffi::fmi2String) -> $crate::ffi::fmi2Status;
            fmi2GetFMUstate get_fmu_state fmi2GetFMUstateTYPE (c: $crate::ffi::fmi2Component, FMUstate: *mut $crate::ffi::fmi2FMUstate) -> $crate::ffi::fmi2Status;
            fmi2SetFMUstate set_fmu_state fmi2SetFMUstateTYPE (c: $crate::ffi::fmi2Component, FMUstate: $crate::ffi::fmi2FMUstate) -> $crate::ffi::fmi2Status;
            fmi2FreeFMUstate free_fmu_state fmi2FreeFMUstateTYPE (c: $crate::ffi::fmi2Component, FMUstate: *mut $crate::ffi::fmi2FMUstate) -> $crate::ffi::fmi2Status;
            fmi2SerializedFMUstateSize serialized_fmu_state_size fmi2SerializedFMUstateSizeTYPE (c: $crate::ffi::fmi2Component, FMUstate: $crate::ffi::fmi2FMUstate, size: *mut usize) -> $crate::ffi::fmi2Status;
            fmi2SerializeFMUstate serialize_fmu_state fmi2SerializeFMUstateTYPE (c: $crate::ffi::fmi2Component, FMUstate: $crate::ffi::fmi2FMUstate, serializedState: *mut $crate::ffi::fmi2Byte, size: usize) -> $crate::ffi::fmi2Status;
            fmi2DeSerializeFMUstate deserialize_fmu_state fmi2DeSerializeFMUstateTYPE (c: $crate::ffi::fmi2Component, serializedState: *const $crate::ffi::fmi2Byte, size: usize, FMUstate: *mut $crate::ffi::fmi2FMUstate) -> $crate::ffi::fmi2Status;
            fmi2GetDirectionalDerivative get_directional_derivative fmi2GetDirectionalDerivativeTYPE (c: $crate::ffi::fmi2Component, vUnknown_ref: *const $crate::ffi::fmi2ValueReference, nUnknown: usize, vKnown_ref: *const $crate::ffi::fmi2ValueReference, nKnown: usize, dvKnown: *const $crate::ffi::fmi2Real, dvUnknown: *mut $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status;
            fmi2SetRealInputDerivatives set_real_input_derivatives fmi2SetRealInputDerivativesTYPE (c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, order: *const $crate::ffi::fmi2Integer, value: *const $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status;
            fmi2GetRealOutputDerivatives get_real_output_derivatives fmi2GetRealOutputDerivativesTYPE (c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, order: *const $crate::ffi::fmi2Integer, value: *mut $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status;
            fmi2DoStep do_step fmi2DoStepTYPE (c: $crate::ffi::fmi2Component, currentCommunicationPoint: $crate::ffi::fmi2Real, communicationStepSize: $crate::ffi::fmi2Real, noSetFMUStatePriorToCurrentPoint: $crate::ffi::fmi2Boolean) -> $crate::ffi::fmi2Status;
            fmi2CancelStep cancel_step fmi2CancelStepTYPE (c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status;
            fmi2GetStatus get_status fmi2GetStatusTYPE (c: $crate::ffi::fmi2Component, s: $crate::ffi::fmi2StatusKind, value: *mut $crate::ffi::fmi2Status) -> $crate::ffi::fmi2Status;
            fmi2GetRealStatus get_real_status fmi2GetRealStatusTYPE (c: $crate::ffi::fmi2Component, s: $crate::ffi::fmi2StatusKind, value: *mut $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status;
            fmi2GetIntegerStatus get_integer_status fmi2GetIntegerStatusTYPE (c: $crate::ffi::fmi2Component, s: $crate::ffi::fmi2StatusKind, value: *mut $crate::ffi::fmi2Integer) -> $crate::ffi::fmi2Status;
            fmi2GetBooleanStatus get_boolean_status fmi2GetBooleanStatusTYPE (c: $crate::ffi::fmi2Component, s: $crate::ffi::fmi2StatusKind, value: *mut $crate::ffi::fmi2Boolean) -> $crate::ffi::fmi2Status;
            fmi2GetStringStatus get_string_status fmi2GetStringStatusTYPE (c: $crate::ffi::fmi2Component, s: $crate::ffi::fmi2StatusKind, value: *mut $crate::ffi::fmi2String) -> $crate::ffi::fmi2Status;
        }
    };
}

crate::fmi2_functions!(types);
crate::fmi2_functions!(functions);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_has_the_34_functions_once() {
        let mut names = NAMES.to_vec();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), 34);
        assert!(NAMES.iter().all(|n| n.starts_with("fmi2")));
    }

    #[test]
    fn load_names_the_first_missing_function() {
        // SAFETY: the lookup returns nothing, so no pointer is ever used
        let r = unsafe { Fmi2Functions::load(|_| None) };
        assert_eq!(r.err(), Some("fmi2GetTypesPlatform"));
    }
}
