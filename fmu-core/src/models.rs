//! Model factory: description file -> registry and model instance.

use std::path::Path;

use crate::description::{BuildError, Description};
use crate::registry::Registry;
use crate::slave::SimModel;

/// The model kinds a description's `kind` can name.
enum Kind {
    Machine,
    TestLag,
    Component,
    Unit,
}

fn kind_of(desc: &Description) -> Result<Kind, String> {
    match desc.kind.as_str() {
        "machine" => Ok(Kind::Machine),
        "test_lag" => Ok(Kind::TestLag),
        "unit" => Ok(Kind::Unit),
        k if crate::components::KINDS.contains(&k) => Ok(Kind::Component),
        other => Err(format!(
            "field 'kind': '{other}' is not a model kind; allowed: machine, unit, test_lag, or a component kind"
        )),
    }
}

/// The registry of the FMU a description builds (used by the packer and by
/// the shared library, so both see the same variables).
pub fn registry_for(
    desc: &Description,
    resource_dir: Option<&Path>,
) -> Result<Registry, BuildError> {
    match kind_of(desc).map_err(BuildError::other)? {
        Kind::Machine => crate::fmu::machine::registry(desc, resource_dir),
        Kind::TestLag => crate::test_lag::registry(desc),
        Kind::Component => crate::components::registry(desc, resource_dir),
        Kind::Unit => crate::fmu::unit::assemble(desc, resource_dir).map(|a| a.registry),
    }
}

/// [`registry_for`] with the warnings about a description that builds but
/// looks wrong (a machine whose displacement at the largest swivel angle is
/// above its catalogue displacement); each names the parameters at fault.
pub fn registry_and_warnings(
    desc: &Description,
    resource_dir: Option<&Path>,
) -> Result<(Registry, Vec<String>), BuildError> {
    match kind_of(desc).map_err(BuildError::other)? {
        Kind::Machine => crate::fmu::machine::registry_and_warnings(desc, resource_dir),
        _ => registry_for(desc, resource_dir).map(|r| (r, Vec::new())),
    }
}

/// A fresh model instance with start values.
pub fn instantiate(
    desc: &Description,
    resource_dir: Option<&Path>,
) -> Result<Box<dyn SimModel>, String> {
    Ok(match kind_of(desc)? {
        Kind::Machine => Box::new(crate::fmu::machine::MachineModel::new(desc, resource_dir)?),
        Kind::TestLag => Box::new(crate::test_lag::TestLag::new(desc)?),
        Kind::Component => crate::components::instantiate(desc, resource_dir)?,
        Kind::Unit => Box::new(crate::fmu::unit::UnitModel::new(desc, resource_dir)?),
    })
}

/// Model-specific documentation for the FMU's `documentation/index.html`:
/// an HTML fragment with the equations and, for machines, an SVG diagram of
/// each mechanism drawn from the parameters.
pub fn documentation_html(
    desc: &Description,
    resource_dir: Option<&Path>,
) -> Result<String, String> {
    match kind_of(desc)? {
        Kind::Machine => crate::fmu::machine::documentation_html(desc, resource_dir),
        Kind::TestLag => {
            Ok("<h2>Equations</h2><p>tau dy/dt = u - y, solved exactly over each step.</p>".into())
        }
        Kind::Component => crate::components::documentation_html(desc, resource_dir),
        Kind::Unit => crate::fmu::unit::docs::documentation_html(desc, resource_dir),
    }
}

/// The pulsation tables a machine description's piston model gives:
/// `(file name, file text)` for each table file the description lists (see
/// `model::pulsation_derive`); `command` goes into the file headers.
pub fn derived_pulsation_tables(
    desc: &Description,
    resource_dir: &Path,
    command: &str,
) -> Result<Vec<(String, String)>, BuildError> {
    match kind_of(desc).map_err(BuildError::other)? {
        Kind::Machine => crate::fmu::machine::build::derived_tables(desc, resource_dir, command),
        _ => Err(BuildError::other(
            "pulsation tables belong to machines: this description is not a machine",
        )),
    }
}

/// One revolution of a machine's steady pump (or motor) cycle at its rated
/// point as CSV: piston pressure, opening areas, port flows, shaft torque and
/// swivel moment from the pistons, the table's moment.
pub fn rated_cycle_csv(
    desc: &Description,
    resource_dir: &Path,
    motor: bool,
) -> Result<String, BuildError> {
    match kind_of(desc).map_err(BuildError::other)? {
        Kind::Machine => crate::fmu::machine::build::rated_cycle_csv(desc, resource_dir, motor),
        _ => Err(BuildError::other("not a machine")),
    }
}
