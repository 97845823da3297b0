//! `Probe`: a model with every variable type that can be told to discard,
//! warn, fail, panic or output NaN, placed in an [`Instance`] directly, and
//! [`probe_in`], which brings it into any reachable state.

use std::any::Any;

use super::kit::*;
use crate::fmi2::instance::{Instance, State};
use crate::fmi2::logger::FmiLogger;
use crate::fmi2::*;
use crate::registry::{
    Causality, EnumType, Initial, Registry, Values, VarSpec, VarType, Variability,
};
use crate::slave::{Category, Logger, ModelError, Severity, SimModel, StepOutcome};
use crate::units::u;

// ----- the Probe model ------------------------------------------------------------

pub mod pvr {
    pub const TAU: u32 = 0;
    pub const GAIN: u32 = 1;
    pub const U: u32 = 2;
    pub const Y: u32 = 3;
    pub const N: u32 = 4;
    pub const MODE: u32 = 5;
    pub const FLAG: u32 = 6;
    pub const LABEL: u32 = 7;
    pub const K2: u32 = 8;
    pub const C0: u32 = 9;
    pub const FAULT: u32 = 10;
}

/// What `Probe::do_step` does, by the `fault` input.
pub const FAULT_DISCARD: i32 = 1;
pub const FAULT_PANIC: i32 = 2;
pub const FAULT_NAN: i32 = 3;
pub const FAULT_ERROR: i32 = 4;
pub const FAULT_WARNING: i32 = 5;

/// `tau y' = gain u - y`, exact per step, with variables of every kind.
#[derive(Clone)]
pub struct Probe {
    pub reg: std::sync::Arc<Registry>,
    pub start: Values,
    pub values: Values,
    pub y: f64,
    pub changed: u32,
    pub updates: u32,
}

pub fn probe_registry() -> Registry {
    let mut k2 = VarSpec::real_parameter("k2", u("s"), 0.0, Variability::Fixed);
    k2.causality = Causality::CalculatedParameter;
    k2.initial = Some(Initial::Calculated);
    k2.start = None;
    let mut c0 = VarSpec::real_parameter("c0", u("1"), 7.0, Variability::Fixed);
    c0.causality = Causality::Local;
    c0.variability = Variability::Constant;
    c0.initial = Some(Initial::Exact);
    let mut label = VarSpec::string_parameter("label", "abc");
    label.causality = Causality::Input;
    label.variability = Variability::Discrete;
    label.initial = None;
    let mut flag = VarSpec::integer_parameter("flag", 0, Variability::Fixed);
    flag.var_type = VarType::Boolean;
    flag.causality = Causality::Input;
    flag.variability = Variability::Discrete;
    flag.initial = None;
    flag.start = Some(crate::registry::Start::Boolean(true));
    let mut fault = VarSpec::integer_parameter("fault", 0, Variability::Fixed);
    fault.causality = Causality::Input;
    fault.variability = Variability::Discrete;
    fault.initial = None;
    fault.min = Some(0.0);
    fault.max = Some(5.0);
    let specs = vec![
        VarSpec::real_parameter("tau", u("s"), 0.1, Variability::Fixed)
            .range(Some(1e-6), Some(1e6)),
        VarSpec::real_parameter("gain", u("1"), 1.0, Variability::Tunable)
            .range(Some(0.0), Some(10.0)),
        VarSpec::real_input("u", u("1"), 1.0).range(Some(-100.0), Some(100.0)),
        VarSpec::real_output("y", u("1")),
        VarSpec::integer_parameter("n", 3, Variability::Fixed).range(Some(1.0), Some(10.0)),
        VarSpec::enum_parameter("mode", 0, 1),
        flag,
        label,
        k2,
        c0,
        fault,
        VarSpec::integer_output("ok"),
    ];
    let modes = EnumType {
        name: "Mode".into(),
        description: "test choice".into(),
        items: vec![
            ("a".into(), "".into()),
            ("b".into(), "".into()),
            ("c".into(), "".into()),
        ],
    };
    Registry::build(specs, vec![modes]).unwrap()
}

impl Probe {
    fn new() -> Probe {
        let reg = probe_registry();
        let start = reg.start_values();
        Probe {
            reg: std::sync::Arc::new(reg),
            values: start.clone(),
            start,
            y: 0.0,
            changed: 0,
            updates: 0,
        }
    }
    fn r(&self, vr: u32) -> f64 {
        self.values.reals[self.reg.by_vr(vr).unwrap().slot]
    }
    fn set_y(&mut self, y: f64) {
        self.y = y;
        let s = self.reg.by_vr(pvr::Y).unwrap().slot;
        self.values.reals[s] = y;
    }
}

impl SimModel for Probe {
    fn registry(&self) -> &Registry {
        &self.reg
    }
    fn values(&self) -> &Values {
        &self.values
    }
    fn values_mut(&mut self) -> &mut Values {
        &mut self.values
    }
    fn setup_experiment(&mut self, _: Option<f64>, _: f64) {}
    fn update_initial(&mut self, _: &mut dyn Logger) -> Result<(), ModelError> {
        self.updates += 1;
        let k2 = 2.0 * self.r(pvr::TAU);
        let s = self.reg.by_vr(pvr::K2).unwrap().slot;
        self.values.reals[s] = k2;
        self.set_y(0.0);
        Ok(())
    }
    fn exit_initialization(&mut self, log: &mut dyn Logger) -> Result<(), ModelError> {
        self.update_initial(log)
    }
    fn parameters_changed(&mut self, _: &mut dyn Logger) -> Result<(), ModelError> {
        self.changed += 1;
        Ok(())
    }
    fn do_step(
        &mut self,
        _t: f64,
        h: f64,
        log: &mut dyn Logger,
    ) -> Result<StepOutcome, ModelError> {
        let fault = self.values.integers[self.reg.by_vr(pvr::FAULT).unwrap().slot];
        let target = self.r(pvr::GAIN) * self.r(pvr::U);
        let tau = self.r(pvr::TAU);
        let advance = |y: f64, dt: f64| target + (y - target) * (-dt / tau).exp();
        match fault {
            FAULT_DISCARD => {
                self.set_y(advance(self.y, h / 2.0));
                log.log(Severity::Info, Category::Events, "probe: stopping half way");
                Ok(StepOutcome::Discard {
                    last_successful_time: _t + h / 2.0,
                })
            }
            FAULT_PANIC => panic!("probe panics on purpose"),
            FAULT_NAN => {
                self.set_y(f64::NAN);
                Ok(StepOutcome::Ok)
            }
            FAULT_ERROR => Err(ModelError("probe refuses: 100% broken".into())),
            FAULT_WARNING => {
                self.set_y(advance(self.y, h));
                log.log(Severity::Warning, Category::Warning, "probe: rough step");
                Ok(StepOutcome::Warning)
            }
            _ => {
                // FAULT_NONE (0)
                self.set_y(advance(self.y, h));
                Ok(StepOutcome::Ok)
            }
        }
    }
    fn reset(&mut self) {
        self.values = self.start.clone();
        self.y = 0.0;
    }
    fn snapshot(&self) -> Box<dyn SimModel> {
        Box::new(self.clone())
    }
    fn restore(&mut self, from: &dyn SimModel) -> Result<(), ModelError> {
        let m = from
            .as_any()
            .downcast_ref::<Probe>()
            .ok_or_else(|| ModelError("not a probe".into()))?;
        *self = m.clone();
        Ok(())
    }
    fn serialize_state(&self) -> Vec<u8> {
        let mut w = crate::state_bytes::Writer::new("probe");
        w.values(&self.values);
        w.f64(self.y);
        w.finish()
    }
    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = crate::state_bytes::Reader::new(bytes, "probe")?;
        let values = r.values(&self.values)?;
        let y = r.f64()?;
        r.end()?;
        self.values = values;
        self.y = y;
        Ok(())
    }
    fn as_any(&self) -> &dyn Any {
        self
    }
}

pub const PROBE_GUID: &str = "{probe-guid}";

pub fn probe() -> H {
    let sink = Box::<Sink>::default();
    let log = FmiLogger::new(Some(logger_fn()), env_of(&sink), "probe", false);
    let inst = Instance::new(Box::new(Probe::new()), PROBE_GUID.into(), log);
    H {
        c: Box::into_raw(Box::new(inst)) as Fmi2Component,
        sink,
    }
}

pub fn probe_model(h: &H) -> &Probe {
    h.inst().model.as_any().downcast_ref::<Probe>().unwrap()
}

/// A probe instance brought into `state` the way an importer would.
pub fn probe_in(state: State) -> H {
    let h = probe();
    match state {
        State::Instantiated => {}
        State::InitializationMode => {
            assert_eq!(h.setup(), Fmi2Status::Ok);
            assert_eq!(h.enter(), Fmi2Status::Ok);
        }
        State::StepComplete => h.init(),
        State::StepFailed => {
            h.init();
            assert_eq!(h.si(pvr::FAULT, FAULT_DISCARD), Fmi2Status::Ok);
            assert_eq!(h.step(0.01), Fmi2Status::Discard);
        }
        State::Terminated => {
            h.init();
            assert_eq!(h.step(0.01), Fmi2Status::Ok);
            assert_eq!(unsafe { fmi2Terminate(h.c) }, Fmi2Status::Ok);
        }
        State::Error => {
            h.init();
            assert_eq!(
                unsafe { fmi2DoStep(h.c, 5.0, 0.01, FMI2_TRUE) },
                Fmi2Status::Error
            );
        }
        State::Fatal => {
            h.init();
            assert_eq!(h.si(pvr::FAULT, FAULT_PANIC), Fmi2Status::Ok);
            assert_eq!(h.step(0.01), Fmi2Status::Fatal);
        }
        State::StepInProgress | State::StepCanceled => unreachable!("never entered"),
    }
    assert_eq!(h.state(), state, "{:?}", h.msgs());
    h.clear();
    h
}
