//! Status queries, the functions this FMU does not provide, and calls with
//! a NULL component.

use std::ptr;

use axial_piston_fmu::fmi2::*;

use crate::harness::{or_null_mut, status_ok, Harness};

impl Harness {
    /// One of the five `fmi2Get*Status` with a kind in or out of range; an
    /// OK `fmi2GetRealStatus` must give a finite time.
    pub fn status(&mut self, slot: u8, which: u8, kind: i32, null: bool) {
        let Some((i, c, _)) = self.slot(slot) else {
            return;
        };
        let kind = if kind.unsigned_abs() < 1000 {
            kind % 6
        } else {
            kind
        };
        let s = unsafe {
            match which % 5 {
                0 => {
                    let mut v = Fmi2Status::Ok;
                    fmi2GetStatus(c, kind, or_null_mut(null, &mut v))
                }
                1 => {
                    let mut v = 0.0;
                    let s = fmi2GetRealStatus(c, kind, or_null_mut(null, &mut v));
                    if s == Fmi2Status::Ok {
                        assert!(v.is_finite(), "fmi2GetRealStatus gave {v}");
                    }
                    s
                }
                2 => {
                    let mut v = 0;
                    fmi2GetIntegerStatus(c, kind, or_null_mut(null, &mut v))
                }
                3 => {
                    let mut v = 0;
                    fmi2GetBooleanStatus(c, kind, or_null_mut(null, &mut v))
                }
                _ => {
                    let mut v: Fmi2String = ptr::null();
                    fmi2GetStringStatus(c, kind, or_null_mut(null, &mut v))
                }
            }
        };
        self.after(i, "fmi2Get*Status", s);
    }

    /// A function this FMU does not provide: always fmi2Error.
    pub fn unsupported(&mut self, slot: u8, which: u8, n: u8) {
        let Some((i, c, _)) = self.slot(slot) else {
            return;
        };
        let s = call_unsupported(c, which, n as usize % 4);
        self.after(i, "an unsupported function", s);
        assert_eq!(
            s,
            Fmi2Status::Error,
            "unsupported function {which} did not return fmi2Error"
        );
    }

    /// An unsupported and a common function with a NULL component: both
    /// fmi2Error.
    pub fn null_component(which: u8) {
        let s = call_unsupported(ptr::null_mut(), which, 1);
        status_ok("a function with a NULL component", s);
        assert_eq!(s, Fmi2Status::Error);
        let s = null_common(which);
        assert_eq!(
            s,
            Fmi2Status::Error,
            "function {which} with a NULL component"
        );
    }
}

/// The functions this FMU does not provide (all must give fmi2Error).
fn call_unsupported(c: Fmi2Component, which: u8, n: usize) -> Fmi2Status {
    let vr = [0u32; 4];
    let mut x = [0.0f64; 4];
    let order = [1i32; 4];
    let mut b = [0i32; 4];
    let mut ei = Fmi2EventInfo {
        new_discrete_states_needed: 0,
        terminate_simulation: 0,
        nominals_of_continuous_states_changed: 0,
        values_of_continuous_states_changed: 0,
        next_event_time_defined: 0,
        next_event_time: 0.0,
    };
    unsafe {
        match which % 14 {
            0 => fmi2GetDirectionalDerivative(
                c,
                vr.as_ptr(),
                n,
                vr.as_ptr(),
                n,
                x.as_ptr(),
                x.as_mut_ptr(),
            ),
            1 => fmi2SetRealInputDerivatives(c, vr.as_ptr(), n, order.as_ptr(), x.as_ptr()),
            2 => fmi2GetRealOutputDerivatives(c, vr.as_ptr(), n, order.as_ptr(), x.as_mut_ptr()),
            3 => fmi2CancelStep(c),
            4 => fmi2EnterEventMode(c),
            5 => fmi2NewDiscreteStates(c, &mut ei),
            6 => fmi2EnterContinuousTimeMode(c),
            7 => {
                let (p, q) = b.split_at_mut(1);
                fmi2CompletedIntegratorStep(c, 1, p.as_mut_ptr(), q.as_mut_ptr())
            }
            8 => fmi2SetTime(c, x[0]),
            9 => fmi2SetContinuousStates(c, x.as_ptr(), n),
            10 => fmi2GetDerivatives(c, x.as_mut_ptr(), n),
            11 => fmi2GetEventIndicators(c, x.as_mut_ptr(), n),
            12 => fmi2GetContinuousStates(c, x.as_mut_ptr(), n),
            _ => fmi2GetNominalsOfContinuousStates(c, x.as_mut_ptr(), n),
        }
    }
}

/// A common function with a NULL component.
fn null_common(which: u8) -> Fmi2Status {
    let c: Fmi2Component = ptr::null_mut();
    let vr = 0u32;
    let mut x = 0.0;
    let mut i = 0;
    let mut st: Fmi2FmuState = ptr::null_mut();
    unsafe {
        match which % 12 {
            0 => fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            1 => fmi2EnterInitializationMode(c),
            2 => fmi2ExitInitializationMode(c),
            3 => fmi2Terminate(c),
            4 => fmi2Reset(c),
            5 => fmi2GetReal(c, &vr, 1, &mut x),
            6 => fmi2SetInteger(c, &vr, 1, &i),
            7 => fmi2GetInteger(c, &vr, 1, &mut i),
            8 => fmi2DoStep(c, 0.0, 1e-4, 1),
            9 => fmi2GetFMUstate(c, &mut st),
            10 => fmi2SetDebugLogging(c, 1, 0, ptr::null()),
            _ => fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut x),
        }
    }
}
