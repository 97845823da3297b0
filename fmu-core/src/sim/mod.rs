//! Simulation layer: the internal integrator with step control and events.
//!
//! The integrator is the L-stable Rosenbrock method of Shampine and Reichelt
//! (MATLAB's ode23s): order 2 with an order-3 error estimate, one LU
//! factorisation per step of a numerically formed Jacobian. It copes with the
//! stiff oil column of the setting chambers and with the laminar region of
//! the metering orifices. Discontinuities (end stops, stick/slip) are events:
//! a step that changes the sign of an event function is repeated with a
//! shorter step until the crossing is located in time to within
//! [`EVENT_TIME_TOL`], then the system changes mode.

pub mod coupled;
pub mod driver;
pub mod machine_piece;
pub mod rosenbrock;

pub use driver::{
    communication_step, relative_tolerance, Piecewise, StepEnd, DEFAULT_RTOL, EVENT_BUDGET,
    STEP_BUDGET,
};
pub use rosenbrock::{
    fd_column, Advance, Integrator, Matrix, OdeSystem, SimError, State, NEVENT, NMAX,
};

/// Events are located to within this time [s].
pub const EVENT_TIME_TOL: f64 = 1e-11;
