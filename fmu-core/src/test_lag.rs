//! A first-order lag `tau dy/dt = u - y`, solved exactly over each step.
//!
//! Not a product FMU: it exists so the FMI layer (call sequences, value
//! dispatch, state snapshots, fuzzing) can be tested apart from the physics.

use crate::description::{BuildError, Description};
use crate::params::{ParamReader, ParamSpec};
use crate::registry::{Registry, Values, VarSpec};
use crate::slave::{Category, Logger, ModelError, Severity, SimModel, StepOutcome};
use crate::units::u;

#[derive(Clone)]
pub struct TestLag {
    registry: std::sync::Arc<Registry>,
    values: Values,
    start: Values,
    time: f64,
    y: f64,
    s_tau: usize,
    s_y0: usize,
    s_u: usize,
    s_y: usize,
}

pub fn registry(desc: &Description) -> Result<Registry, BuildError> {
    let mut r = ParamReader::new(desc);
    let (_, tau) = r.read(&ParamSpec::new("tau", "s", "lag", "time constant").range(1e-6, 1e6));
    let (_, y0) = r.read(&ParamSpec::new("y0", "1", "lag", "initial output").range(-1e9, 1e9));
    r.check_unused();
    r.finish()?;
    let specs = vec![
        tau,
        y0,
        VarSpec::real_input("u", u("1"), 1.0)
            .describe("input")
            .range(Some(-1e9), Some(1e9)),
        VarSpec::real_output("y", u("1")).describe("output"),
    ];
    Ok(Registry::build(specs, vec![])?)
}

impl TestLag {
    pub fn new(desc: &Description) -> Result<TestLag, String> {
        let reg = registry(desc)?;
        let values = reg.start_values();
        let slot = |n: &str| {
            reg.slot(n)
                .ok_or_else(|| format!("internal: no variable {n}"))
        };
        Ok(TestLag {
            s_tau: slot("tau")?,
            s_y0: slot("y0")?,
            s_u: slot("u")?,
            s_y: slot("y")?,
            start: values.clone(),
            values,
            registry: std::sync::Arc::new(reg),
            time: 0.0,
            y: 0.0,
        })
    }
}

impl SimModel for TestLag {
    crate::slave::sim_model_basics!();
    fn setup_experiment(&mut self, _tolerance: Option<f64>, start_time: f64) {
        self.time = start_time;
    }
    fn update_initial(&mut self, _log: &mut dyn Logger) -> Result<(), ModelError> {
        self.y = self.values.reals[self.s_y0];
        self.values.reals[self.s_y] = self.y;
        Ok(())
    }
    fn exit_initialization(&mut self, log: &mut dyn Logger) -> Result<(), ModelError> {
        self.update_initial(log)
    }
    fn parameters_changed(&mut self, _log: &mut dyn Logger) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn Logger) -> Result<StepOutcome, ModelError> {
        let tau = self.values.reals[self.s_tau];
        let uu = self.values.reals[self.s_u];
        self.y = uu + (self.y - uu) * (-h / tau).exp();
        self.time = t + h;
        self.values.reals[self.s_y] = self.y;
        if !self.y.is_finite() {
            log.log(Severity::Error, Category::Error, "output y is not finite");
            return Err(ModelError("output y is not finite".into()));
        }
        Ok(StepOutcome::Ok)
    }
    fn reset(&mut self) {
        self.values = self.start.clone();
        self.time = 0.0;
        self.y = 0.0;
    }
    fn serialize_state(&self) -> Vec<u8> {
        let mut w = crate::state_bytes::Writer::new("test_lag");
        w.values(&self.values);
        w.f64(self.time);
        w.f64(self.y);
        w.finish()
    }
    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = crate::state_bytes::Reader::new(bytes, "test_lag")?;
        let values = r.checked_values(&self.registry, &self.values)?;
        let time = r.f64()?;
        let y = r.f64()?;
        r.end()?;
        self.values = values;
        self.time = time;
        self.y = y;
        Ok(())
    }
}
