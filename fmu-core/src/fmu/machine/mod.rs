//! A machine FMU: what it declares (`declarations`), how a description
//! builds it (`build`), the [`SimModel`](crate::slave::SimModel) adapter
//! over the physics of [`crate::model::machine`] (`adapter`), and its
//! documentation (`docs`).

pub mod adapter;
pub mod build;
pub mod declarations;
pub mod docs;

pub use adapter::{MachineModel, LOW_PRESSURE_WARNING};
pub use build::{registry, registry_and_warnings};
pub use declarations::{parameter_specs, parameter_specs_for, Choice};
pub use docs::documentation_html;
