//! What an FMU of each kind exposes: its variable declarations, how a
//! description file builds it, and the [`SimModel`](crate::slave::SimModel)
//! adapter the FMI layer drives.

pub mod component;
pub mod machine;
pub mod unit;
