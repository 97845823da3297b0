//! The functions this FMU does not provide: directional and input/output
//! derivatives, and every Model Exchange function. Each logs why and returns
//! `fmi2Error` (after the usual state check).

use super::with_instance;
use crate::fmi2::instance::mask;
use crate::fmi2::types::*;

/// A function this FMU does not provide: `why` is the error message.
unsafe fn not_provided(
    c: Fmi2Component,
    name: &'static str,
    allowed: u32,
    args: impl FnOnce() -> String,
    why: &'static str,
) -> Fmi2Status {
    with_instance(c, name, allowed, args, |_| Err(why.into()))
}

/// A Model Exchange function: the mask lets every live state through, so the
/// importer learns "not supported" rather than "illegal call sequence".
unsafe fn model_exchange(
    c: Fmi2Component,
    name: &'static str,
    args: impl FnOnce() -> String,
) -> Fmi2Status {
    not_provided(c, name, mask::MODEL_EXCHANGE, args, NO_ME)
}

// ----- not provided ---------------------------------------------------------------

/// `fmi2GetDirectionalDerivative`: not provided
/// (`providesDirectionalDerivative="false"`).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    _v_unknown_ref: *const Fmi2ValueReference,
    n_unknown: usize,
    _v_known_ref: *const Fmi2ValueReference,
    n_known: usize,
    _dv_known: *const Fmi2Real,
    _dv_unknown: *mut Fmi2Real,
) -> Fmi2Status {
    not_provided(
        c,
        "fmi2GetDirectionalDerivative",
        mask::GET_DIRECTIONAL_DERIVATIVE,
        || format!("nUnknown={n_unknown}, nKnown={n_known}"),
        "not supported by this FMU (providesDirectionalDerivative=\"false\")",
    )
}

/// `fmi2SetRealInputDerivatives`: not provided (`canInterpolateInputs="false"`;
/// inputs are held over a step).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    nvr: usize,
    _order: *const Fmi2Integer,
    _value: *const Fmi2Real,
) -> Fmi2Status {
    not_provided(
        c,
        "fmi2SetRealInputDerivatives",
        mask::SET_REAL_INPUT_DERIVATIVES,
        || format!("nvr={nvr}"),
        "not supported by this FMU (canInterpolateInputs=\"false\"; inputs are held constant over a step)",
    )
}

/// `fmi2GetRealOutputDerivatives`: not provided (`maxOutputDerivativeOrder="0"`).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    nvr: usize,
    _order: *const Fmi2Integer,
    _value: *mut Fmi2Real,
) -> Fmi2Status {
    not_provided(
        c,
        "fmi2GetRealOutputDerivatives",
        mask::GET_REAL_OUTPUT_DERIVATIVES,
        || format!("nvr={nvr}"),
        "not supported by this FMU (maxOutputDerivativeOrder=\"0\")",
    )
}

// ----- Model Exchange: not supported ------------------------------------------------

const NO_ME: &str = "Model Exchange is not supported; this FMU is Co-Simulation only";

/// `fmi2EnterEventMode`: Model Exchange, not supported.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: Fmi2Component) -> Fmi2Status {
    model_exchange(c, "fmi2EnterEventMode", String::new)
}

/// `fmi2NewDiscreteStates`: Model Exchange, not supported.
#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: Fmi2Component,
    _event_info: *mut Fmi2EventInfo,
) -> Fmi2Status {
    model_exchange(c, "fmi2NewDiscreteStates", String::new)
}

/// `fmi2EnterContinuousTimeMode`: Model Exchange, not supported.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Fmi2Status {
    model_exchange(c, "fmi2EnterContinuousTimeMode", String::new)
}

/// `fmi2CompletedIntegratorStep`: Model Exchange, not supported.
#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: Fmi2Component,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
    _enter_event_mode: *mut Fmi2Boolean,
    _terminate_simulation: *mut Fmi2Boolean,
) -> Fmi2Status {
    model_exchange(c, "fmi2CompletedIntegratorStep", String::new)
}

/// `fmi2SetTime`: Model Exchange, not supported.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: Fmi2Component, time: Fmi2Real) -> Fmi2Status {
    model_exchange(c, "fmi2SetTime", || format!("time={time}"))
}

/// `fmi2SetContinuousStates`: Model Exchange, not supported.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: Fmi2Component,
    _x: *const Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    model_exchange(c, "fmi2SetContinuousStates", || format!("nx={nx}"))
}

/// `fmi2GetDerivatives`: Model Exchange, not supported.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: Fmi2Component,
    _derivatives: *mut Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    model_exchange(c, "fmi2GetDerivatives", || format!("nx={nx}"))
}

/// `fmi2GetEventIndicators`: Model Exchange, not supported.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: Fmi2Component,
    _event_indicators: *mut Fmi2Real,
    ni: usize,
) -> Fmi2Status {
    model_exchange(c, "fmi2GetEventIndicators", || format!("ni={ni}"))
}

/// `fmi2GetContinuousStates`: Model Exchange, not supported.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: Fmi2Component,
    _x: *mut Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    model_exchange(c, "fmi2GetContinuousStates", || format!("nx={nx}"))
}

/// `fmi2GetNominalsOfContinuousStates`: Model Exchange, not supported.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: Fmi2Component,
    _x_nominal: *mut Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    model_exchange(c, "fmi2GetNominalsOfContinuousStates", || {
        format!("nx={nx}")
    })
}
