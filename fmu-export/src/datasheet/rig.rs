//! The test rig: one machine FMU's model (`MachineModel`, the `SimModel` the
//! FMI functions call) driven through its registry by variable name, as an
//! importer would set and read it.

use std::path::Path;

use axial_piston_fmu::description::Description;
use axial_piston_fmu::fmu::machine::MachineModel;
use axial_piston_fmu::slave::{NullLogger, SimModel, StepOutcome};

use super::efficiency::P_LOW;
use super::Operation;

/// `module.pulsation` items (1-based, as in the Enumeration type).
pub const PULSATION_OFF: i32 = 1;
/// `module.pulsation = pistons`: every displacement chamber a state.
pub const PULSATION_PISTONS: i32 = 4;

/// A machine model set up once; every run starts from a clone of it, so a
/// description (and its pulsation tables) is read and assembled only once.
#[derive(Clone)]
pub struct Rig {
    base: MachineModel,
}

/// One instance in Initialization or Step Mode.
pub struct Run {
    m: MachineModel,
    t: f64,
}

impl Rig {
    /// Build the model of a machine description; the error names the cause.
    pub fn new(desc: &Description, res_dir: &Path) -> Result<Rig, String> {
        let base = MachineModel::new(desc, Some(res_dir))?;
        Ok(Rig { base })
    }

    /// The start value of a real variable (SI).
    pub fn start(&self, name: &str) -> Result<f64, String> {
        let slot = real_slot(&self.base, name)?;
        Ok(self.base.values().reals[slot])
    }

    /// The start value of an integer or enumeration variable.
    pub fn start_int(&self, name: &str) -> Result<i32, String> {
        let slot = self
            .base
            .registry()
            .by_name(name)
            .map(|v| v.slot)
            .ok_or_else(|| format!("the machine has no variable '{name}'"))?;
        Ok(self.base.values().integers[slot])
    }

    /// A fresh instance (Initialization Mode) with the given real values
    /// (parameters and inputs, SI) and `module.pulsation` item.
    pub fn instance(&self, reals: &[(&str, f64)], pulsation: i32) -> Result<Run, String> {
        let mut m = self.base.clone();
        for (name, v) in reals {
            let slot = real_slot(&m, name)?;
            m.values_mut().reals[slot] = *v;
        }
        let slot = m
            .registry()
            .by_name("module.pulsation")
            .map(|v| v.slot)
            .ok_or("the machine has no module.pulsation")?;
        m.values_mut().integers[slot] = pulsation;
        Ok(Run { m, t: 0.0 })
    }
}

impl Rig {
    /// A fresh instance at an operating point: pressure difference `dp`
    /// [Pa] over the low pressure `P_LOW` (a pump takes in at A and
    /// delivers at B, a motor is fed at A; the case and setting chamber at
    /// the low pressure), shaft speed `speed` [rad/s], swivel angle `beta`
    /// [rad] and `module.pulsation` item `pulsation`.
    pub fn operating_point(
        &self,
        op: Operation,
        (dp, speed, beta): (f64, f64, f64),
        pulsation: i32,
    ) -> Result<Run, String> {
        let (pa, pb) = match op {
            Operation::Pump => (P_LOW, P_LOW + dp),
            Operation::Motor => (P_LOW + dp, P_LOW),
        };
        let reals = [
            ("swivel.beta_start", beta),
            ("shaft_speed", speed),
            ("p_A", pa),
            ("p_B", pb),
            ("p_case", P_LOW),
            ("chamber_A.p_measured", P_LOW),
        ];
        self.instance(&reals, pulsation)
    }
}

fn real_slot(m: &MachineModel, name: &str) -> Result<usize, String> {
    m.registry()
        .by_name(name)
        .map(|v| v.slot)
        .ok_or_else(|| format!("the machine has no variable '{name}'"))
}

impl Run {
    /// `fmi2SetupExperiment` with relative tolerance `rtol` and
    /// `fmi2ExitInitializationMode`: the outputs are those at t = 0 with the
    /// swivel at rest at `swivel.beta_start`.
    pub fn initialize(&mut self, rtol: f64) -> Result<(), String> {
        self.m.setup_experiment(Some(rtol), 0.0);
        self.m
            .exit_initialization(&mut NullLogger)
            .map_err(|e| format!("initialization failed: {}", e.0))
    }

    /// Set a real input (SI).
    pub fn set(&mut self, name: &str, v: f64) -> Result<(), String> {
        let slot = real_slot(&self.m, name)?;
        self.m.values_mut().reals[slot] = v;
        Ok(())
    }

    /// Read a real output (SI).
    pub fn get(&self, name: &str) -> Result<f64, String> {
        let slot = real_slot(&self.m, name)?;
        Ok(self.m.values().reals[slot])
    }

    /// Read an integer output.
    pub fn get_int(&self, name: &str) -> Result<i32, String> {
        let slot = self
            .m
            .registry()
            .by_name(name)
            .map(|v| v.slot)
            .ok_or_else(|| format!("the machine has no variable '{name}'"))?;
        Ok(self.m.values().integers[slot])
    }

    /// One communication step of `h` seconds; a discarded step is an error.
    pub fn step(&mut self, h: f64) -> Result<(), String> {
        match self.m.do_step(self.t, h, &mut NullLogger) {
            Ok(StepOutcome::Ok | StepOutcome::Warning) => {
                self.t += h;
                Ok(())
            }
            Ok(StepOutcome::Discard {
                last_successful_time,
            }) => Err(format!(
                "the step from t = {} s was discarded at t = {last_successful_time} s",
                self.t
            )),
            Err(e) => Err(format!("step at t = {} s failed: {}", self.t, e.0)),
        }
    }

    /// Simulated time [s].
    pub fn time(&self) -> f64 {
        self.t
    }
}
