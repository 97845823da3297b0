//! The boundary between the FMI layer and the models.
//!
//! The FMI layer (`fmi2/`) knows only this trait: value access through the
//! registry, the initialization hooks, `do_step`, reset and state snapshots.
//! Every FMU kind (machine, controller, circuit component) implements it.

pub use crate::error::{Category, Logger, ModelError, NullLogger, Severity, VecLogger};
use crate::registry::{Registry, Values};

/// Outcome of a successful or partially successful step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepOutcome {
    /// Reached t + h.
    Ok,
    /// Reached t + h, with warnings logged.
    Warning,
    /// Stopped early at the given time; outputs are valid at that time.
    Discard { last_successful_time: f64 },
}

/// One simulation model behind an FMU instance.
pub trait SimModel: Send {
    /// The FMU's variables.
    fn registry(&self) -> &Registry;
    /// Current values (parameters, inputs, outputs).
    fn values(&self) -> &Values;
    /// Mutable values; the FMI layer writes parameters and inputs here after
    /// checking causality, variability and range against the registry.
    fn values_mut(&mut self) -> &mut Values;

    /// `fmi2SetupExperiment`: relative tolerance (None: the model's default),
    /// start time.
    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64);

    /// Recompute calculated parameters and outputs from the current parameters
    /// and inputs, without advancing time. Called on entering initialization
    /// mode and before getters in initialization mode, so that outputs are
    /// consistent with what the importer has set.
    fn update_initial(&mut self, log: &mut dyn Logger) -> Result<(), ModelError>;

    /// `fmi2ExitInitializationMode`: fix the parameters, build the
    /// simulation state, compute outputs at the start time.
    fn exit_initialization(&mut self, log: &mut dyn Logger) -> Result<(), ModelError>;

    /// Called when a tunable parameter was set after initialization.
    fn parameters_changed(&mut self, log: &mut dyn Logger) -> Result<(), ModelError>;

    /// Recompute the outputs at the current time after inputs changed (direct
    /// feed-through), without advancing time. Default: nothing to do.
    fn update_outputs(&mut self, _log: &mut dyn Logger) -> Result<(), ModelError> {
        Ok(())
    }

    /// Advance from `t` by `h > 0` with inputs held at their current values.
    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn Logger) -> Result<StepOutcome, ModelError>;

    /// Back to the state after instantiation: start values, time reset.
    fn reset(&mut self);

    /// Full copy of the instance state (values and internal state).
    fn snapshot(&self) -> Box<dyn SimModel>;

    /// Restore from a snapshot taken from a model of the same FMU.
    fn restore(&mut self, from: &dyn SimModel) -> Result<(), ModelError>;

    /// Serialize the state into bytes (self-describing, versioned).
    fn serialize_state(&self) -> Vec<u8>;

    /// Restore from `serialize_state` bytes; errors on foreign or corrupt data.
    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<(), ModelError>;

    /// Dynamic-typing hook so `restore` can downcast.
    fn as_any(&self) -> &dyn std::any::Any;
}
