//! Swivel inertia: end stops and Karnopp static friction as a hybrid system,
//! with friction levels from the operating point (bearing load, seals).
//!
//! Modes: free (moving; Coulomb friction opposes the direction of motion
//! `dir`), stuck (held by stiction: friction equals minus the active torque,
//! `|friction| <= stiction`), at the min or max stop (held by the stop: the
//! stop reaction equals minus the active torque). Transitions are events
//! located in time by the integrator:
//! - free -> stop when the angle reaches a stop (inelastic impact: the
//!   velocity drops to zero; the angle is set onto the stop, penetration before
//!   that is below [`STOP_TOLERANCE`]);
//! - free -> stuck when the velocity reaches zero, or enters the stick band
//!   (decelerating, Karnopp; located like every event, so the instant does
//!   not depend on the communication step), and the active torque is within
//!   the stiction;
//! - stuck -> free when the active torque exceeds the stiction;
//! - stop -> free/stuck when the active torque pulls away from the stop.

/// Largest penetration of an end stop before the angle is set onto it [rad].
pub const STOP_TOLERANCE: f64 = 1e-9;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SwivelMode {
    /// Moving; `dir` = +1 or -1 is the direction of motion.
    Free {
        dir: f64,
    },
    Stuck,
    AtMin,
    AtMax,
}

impl SwivelMode {
    /// Integer code published as the `swivel_state` output.
    pub fn code(self) -> i32 {
        match self {
            SwivelMode::Free { .. } => 0,
            SwivelMode::Stuck => 1,
            SwivelMode::AtMin => 2,
            SwivelMode::AtMax => 3,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            SwivelMode::Free { .. } => "moving",
            SwivelMode::Stuck => "stuck (stiction)",
            SwivelMode::AtMin => "at min stop",
            SwivelMode::AtMax => "at max stop",
        }
    }
}

/// Friction parameters of the swivel bearing and the setting pistons' seals.
///
/// The bearing's Coulomb and stiction torques grow with its load
/// (`T = T_0 + mu r_b |F_bearing|`, see [`Friction::levels`]); the seals'
/// forces act on the setting pistons and reach the swivel through each
/// mechanism's lever `dx/dbeta` (virtual work). Piston and swivel move as
/// one body, so their friction forms one stick-slip mode.
#[derive(Debug, Clone, Copy, Default)]
pub struct Friction {
    /// Viscous coefficient of the bearing [N.m.s/rad].
    pub viscous: f64,
    /// Coulomb torque of the unloaded bearing [N.m].
    pub coulomb: f64,
    /// Stiction (breakaway) torque of the unloaded bearing [N.m].
    pub stiction: f64,
    /// Karnopp stick band [rad/s].
    pub stick_band: f64,
    /// Stribeck speed [rad/s]: moving, the friction falls from stiction to
    /// Coulomb as `exp(-(v/v_s)^2)`; 0: no Stribeck curve (Coulomb at once).
    pub stribeck_speed: f64,
    /// Bearing friction radius `r_b` [m].
    pub bearing_radius: f64,
    /// Coulomb and static friction coefficients of the bearing [1].
    pub mu_coulomb: f64,
    pub mu_stiction: f64,
    /// Distance between the two swivel bearings [m]: a side moment `Mx`
    /// loads each with `|Mx| / span`.
    pub bearing_span: f64,
}

/// Friction of one setting piston's seal and guide (forces on the piston).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SealFriction {
    /// Coulomb force [N] and stiction force [N] at zero pressure.
    pub coulomb: f64,
    pub stiction: f64,
    /// Viscous coefficient [N.s/m].
    pub viscous: f64,
    /// Growth of Coulomb and stiction force with the pressure the seal
    /// holds (piston pressure minus case) [N/Pa].
    pub pressure: f64,
}

/// The friction on the swivel at one operating point: bearing and seals
/// combined, in swivel coordinates.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FrictionLevels {
    /// Viscous coefficient [N.m.s/rad].
    pub viscous: f64,
    /// Coulomb torque [N.m].
    pub coulomb: f64,
    /// Stiction torque [N.m] (never below the Coulomb torque).
    pub stiction: f64,
    /// Stribeck speed [rad/s] (0: off).
    pub stribeck_speed: f64,
}

impl Friction {
    /// The levels at bearing load `load` [N] with the seals' contributions
    /// `seals` (each `(seal, |p - p_case|, dx/dbeta)`).
    pub fn levels(&self, load: f64, seals: &[(SealFriction, f64, f64)]) -> FrictionLevels {
        let rb_f = self.bearing_radius * load.abs();
        let mut l = FrictionLevels {
            viscous: self.viscous,
            coulomb: self.coulomb + self.mu_coulomb * rb_f,
            stiction: self.stiction + self.mu_stiction * rb_f,
            stribeck_speed: self.stribeck_speed,
        };
        for (s, dp, lever) in seals {
            let grow = s.pressure * dp.abs();
            l.viscous += s.viscous * lever * lever;
            l.coulomb += (s.coulomb + grow) * lever.abs();
            l.stiction += (s.stiction + grow) * lever.abs();
        }
        l.stiction = l.stiction.max(l.coulomb);
        l
    }
}

impl FrictionLevels {
    /// Friction torque [N.m] on a swivel moving in direction `dir` at rate
    /// `dbeta`: viscous plus the Stribeck curve from stiction to Coulomb.
    pub fn moving(&self, dir: f64, dbeta: f64) -> f64 {
        let dry = if self.stribeck_speed > 0.0 {
            let r = dbeta / self.stribeck_speed;
            self.coulomb + (self.stiction - self.coulomb) * (-r * r).exp()
        } else {
            self.coulomb
        };
        -self.viscous * dbeta - dry * dir
    }
}

/// Mode of a swivel at rest at `beta` under active torque `t_active`.
pub fn at_rest_mode(
    beta: f64,
    beta_min: f64,
    beta_max: f64,
    t_active: f64,
    f: &FrictionLevels,
) -> SwivelMode {
    if beta >= beta_max - STOP_TOLERANCE && t_active >= 0.0 {
        SwivelMode::AtMax
    } else if beta <= beta_min + STOP_TOLERANCE && t_active <= 0.0 {
        SwivelMode::AtMin
    } else if t_active.abs() <= f.stiction {
        SwivelMode::Stuck
    } else {
        SwivelMode::Free {
            dir: t_active.signum(),
        }
    }
}

/// Friction and stop reaction [N.m] in a mode, for the active torque and
/// swivel velocity.
pub fn reactions(mode: SwivelMode, t_active: f64, dbeta: f64, f: &FrictionLevels) -> (f64, f64) {
    match mode {
        SwivelMode::Free { dir } => (f.moving(dir, dbeta), 0.0),
        SwivelMode::Stuck => (-t_active, 0.0),
        SwivelMode::AtMin | SwivelMode::AtMax => (0.0, -t_active),
    }
}
