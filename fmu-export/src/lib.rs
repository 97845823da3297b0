//! The packer: description files (`machines/*.json`) to FMI 2.0
//! Co-Simulation FMUs.
//!
//! For one description file it builds the variable registry through
//! `axial_piston_fmu::models::registry_for` (the same registry the shared library
//! dispatches through), writes `modelDescription.xml` and
//! `documentation/index.html` from it, and zips them with the shared library
//! and the description file itself into `<modelIdentifier>.fmu`.
//!
//! - [`model_description_xml`]: the XML for a registry;
//! - [`documentation_html`]: the documentation page;
//! - [`build_fmu`]: read, check, pack and write one FMU atomically;
//! - [`model_description_for_file`]: the XML of a description file, and
//!   [`snapshots`] for the committed copies in `modelDescription/`.

pub mod binaries;
pub mod datasheet;
pub mod docs;
pub mod fmt;
pub mod pack;
pub mod snapshots;
pub mod ssp;
pub mod ssp_variant;
pub mod xml;

pub use docs::documentation_html;
pub use pack::{
    add_datasheets, build_fmu, fmu_bytes, fmu_bytes_with, model_description_for_file, prepare,
    read_library, write_atomically, write_fmu, write_fmu_with, Prepared,
};
pub use xml::model_description_xml;

#[cfg(test)]
mod tests;
