//! Model factory: description file -> registry and model instance.

use std::path::Path;

use crate::description::{BuildError, Description};
use crate::registry::Registry;
use crate::slave::SimModel;

/// The registry of the FMU a description builds (used by the packer and by
/// the shared library, so both see the same variables).
pub fn registry_for(
    desc: &Description,
    resource_dir: Option<&Path>,
) -> Result<Registry, BuildError> {
    match desc.kind.as_str() {
        "machine" => crate::fmu::machine::registry(desc, resource_dir).map_err(BuildError::other),
        "test_lag" => crate::test_lag::registry(desc),
        k if crate::components::KINDS.contains(&k) => crate::components::registry(desc, resource_dir),
        other => Err(BuildError::other(format!(
            "field 'kind': '{other}' is not a model kind; allowed: machine, test_lag, or a component kind"
        ))),
    }
}

/// A fresh model instance with start values.
pub fn instantiate(
    desc: &Description,
    resource_dir: Option<&Path>,
) -> Result<Box<dyn SimModel>, String> {
    match desc.kind.as_str() {
        "machine" => Ok(Box::new(crate::fmu::machine::MachineModel::new(
            desc,
            resource_dir,
        )?)),
        "test_lag" => Ok(Box::new(crate::test_lag::TestLag::new(desc)?)),
        k if crate::components::KINDS.contains(&k) => crate::components::instantiate(desc, resource_dir),
        other => Err(format!(
            "field 'kind': '{other}' is not a model kind; allowed: machine, test_lag, or a component kind"
        )),
    }
}

/// Model-specific documentation for the FMU's `documentation/index.html`:
/// an HTML fragment with the equations and, for machines, an SVG diagram of
/// each mechanism drawn from the parameters.
pub fn documentation_html(
    desc: &Description,
    resource_dir: Option<&Path>,
) -> Result<String, String> {
    match desc.kind.as_str() {
        "machine" => crate::fmu::machine::documentation_html(desc, resource_dir),
        "test_lag" => {
            Ok("<h2>Equations</h2><p>tau dy/dt = u - y, solved exactly over each step.</p>".into())
        }
        k if crate::components::KINDS.contains(&k) => crate::components::documentation_html(desc, resource_dir),
        other => Err(format!(
            "field 'kind': '{other}' is not a model kind; allowed: machine, test_lag, or a component kind"
        )),
    }
}
