//! The generic machine's physics: the assembled machine (setting pistons,
//! setting chambers, servo spring, pumping group, losses), the torques on
//! the swivel and the chamber flows at a state, the port flows and the
//! shaft torque.
//!
//! Nothing here knows a machine series: a series is a choice of modules
//! (`modules` in the description, catalogue in `modules.rs`) plus parameter
//! values. A machine has one or two setting pistons (A, B); piston A is fed by
//! setting chamber A, piston B by its own chamber B or by system pressure.
//!
//! Pure physics: construction from a description and the registry is in
//! `fmu/machine/build.rs`, the ODE piece in `sim/machine_piece.rs`, the FMU
//! adapter in `fmu/machine/adapter.rs`.

use std::sync::Arc;

use crate::model::chamber::orifice_flow;
use crate::model::fluid::Fluid;
use crate::model::losses::{LossModel, PortResult};
use crate::model::mechanism::Mechanism;
use crate::model::modules::Spring;
use crate::model::piston_bank::{PistonBank, PistonSums};
use crate::model::pulsation::{derived_difference, MadeFor, PulsationMode, PulsationTable};
use crate::model::pulsation_derive::TableInputs;
use crate::model::pulsation_grid::GridSlice;
use crate::model::pumping_group::PumpingGroup;
use crate::model::swivel::{Friction, FrictionLevels, SealFriction};
use crate::model::valve_plate::ValvePlate;

/// Pulsation tables for pump and motor operation (the same table when the
/// machine gives one).
#[derive(Debug, Clone, Default)]
pub struct Tables {
    pub pump: Option<Arc<PulsationTable>>,
    pub motor: Option<Arc<PulsationTable>>,
}

impl Tables {
    /// The tables matched to `group`'s piston count, piston diameter and
    /// valve-plate radius ([`PulsationTable::for_group`]: kept, regenerated
    /// or refused). Why: the torque scales only with the pressure, so a
    /// table of another machine would carry that machine's moment.
    pub fn for_group(&self, group: &dyn PumpingGroup) -> Result<Tables, String> {
        let want = MadeFor {
            z: group.pistons(),
            d_piston: (4.0 * group.piston_area() / std::f64::consts::PI).sqrt(),
            rb: group.valve_plate_radius(),
        };
        let fit = |t: &Option<Arc<PulsationTable>>| {
            t.as_ref()
                .map(|t| PulsationTable::for_group(t, &want))
                .transpose()
        };
        Ok(Tables {
            pump: fit(&self.pump)?,
            motor: fit(&self.motor)?,
        })
    }

    /// The tables for machine `m`: a table derived from the piston model
    /// ([`crate::model::pulsation_derive`]) is kept when it records `m`'s
    /// own inputs and derived anew from them otherwise; any other table is
    /// matched as in [`Tables::for_group`].
    pub fn for_machine(&self, m: &Machine) -> Result<Tables, String> {
        let inputs = m.table_inputs();
        let want = inputs.fingerprint();
        let fit = |t: &Option<Arc<PulsationTable>>, motor: bool| -> Result<_, String> {
            let Some(t) = t else { return Ok(None) };
            match &t.derived_from {
                Some(have) if derived_difference(have, &want).is_none() => Ok(Some(t.clone())),
                Some(_) => inputs
                    .derive(motor)
                    .map(|d| Some(Arc::new(d)))
                    .map_err(|e| format!("{}: deriving the table for this machine: {e}", t.origin)),
                None => Tables {
                    pump: Some(t.clone()),
                    motor: None,
                }
                .for_group(m.group.as_ref())
                .map(|x| x.pump),
            }
        };
        // the motor table is the pump table when the machine gives one
        let same = match (&self.pump, &self.motor) {
            (Some(p), Some(q)) => Arc::ptr_eq(p, q),
            _ => false,
        };
        let pump = fit(&self.pump, false)?;
        let motor = if same {
            pump.clone()
        } else {
            fit(&self.motor, true)?
        };
        Ok(Tables { pump, motor })
    }
}

/// Where a setting piston's pressure comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PistonPressure {
    /// Setting chamber with this index (0: A, 1: B).
    Chamber(usize),
    /// System pressure (port B).
    PortB,
}

/// Where the bias faces' pressure comes from (and that of a setting piston
/// under system pressure).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BiasPressure {
    /// Port B.
    PortB,
    /// The higher port through a shuttle valve, selected smoothly over
    /// about `dp` [Pa]: `(p_A + p_B)/2 + sqrt((p_A - p_B)^2 + dp^2)/2`, so
    /// that `p_A ~ p_B` (over centre, deadhead) gives no chatter; above the
    /// higher port by at most `dp/2`.
    HigherPort { dp: f64 },
}

impl BiasPressure {
    /// The bias pressure [Pa] at port pressures `pa`, `pb`.
    #[inline]
    pub fn at(self, pa: f64, pb: f64) -> f64 {
        match self {
            BiasPressure::PortB => pb,
            BiasPressure::HigherPort { dp } => 0.5 * (pa + pb) + 0.5 * (pa - pb).hypot(dp),
        }
    }
}

/// One setting piston.
#[derive(Debug, Clone)]
pub struct SettingPiston {
    pub name: &'static str,
    pub mechanism: Arc<dyn Mechanism>,
    /// Piston and link mass [kg].
    pub mass: f64,
    /// Area under the piston's own pressure [m2].
    pub a_control: f64,
    /// Opposing area under system pressure [m2].
    pub a_bias: f64,
    pub pressure: PistonPressure,
    /// Friction of the piston's seal and guide.
    pub seal: SealFriction,
}

/// A setting chamber's own parameters.
#[derive(Debug, Clone, Copy)]
pub struct ChamberData {
    /// Volume at zero piston travel [m3].
    pub dead_volume: f64,
    /// Leakage conductance to the case [m3/(s.Pa)].
    pub leak: f64,
    /// Area of the lubrication orifice to the case [m2] (0: none).
    pub lubrication_area: f64,
    /// Index of the piston the chamber feeds.
    pub piston: usize,
}

/// The assembled physical machine (SI values, modules).
#[derive(Debug, Clone)]
pub struct Machine {
    pub beta_min: f64,
    pub beta_max: f64,
    pub j_swivel: f64,
    pub friction: Friction,
    /// The friction levels when they do not depend on the operating point
    /// (no load coefficient, no seal), decided at assembly; `None`: they do
    /// ([`Machine::friction_at`]). Why stored: the right-hand side of the
    /// free swivel asks for the friction at every evaluation. Whoever changes
    /// `friction` or a piston's `seal` afterwards calls
    /// [`Machine::refresh_friction`] (in the crate's tests `friction_at`
    /// checks that it was).
    pub constant_friction: Option<FrictionLevels>,
    pub pistons: Vec<SettingPiston>,
    pub chambers: Vec<ChamberData>,
    pub spring: Option<Spring>,
    /// What pressurises the bias faces.
    pub bias: BiasPressure,
    pub group: Arc<dyn PumpingGroup>,
    pub pulsation: PulsationMode,
    pub tables: Tables,
    /// The valve plate (the derived pulsation tables' geometry).
    pub valve_plate: ValvePlate,
    /// The piston-resolved pumping group (`pistons` mode only).
    pub bank: Option<PistonBank>,
    pub losses: LossModel,
    pub valve_mode: bool,
    /// The oil of the setting chambers (free air, void below release).
    pub fluid: Fluid,
    pub cd: f64,
    /// Oil density of the metering edges' orifice law [kg/m3] (the fluid's).
    pub rho: f64,
    pub dp_t: f64,
    pub scale: [f64; 4],
    pub v_max: f64,
    pub p_rated: f64,
    pub w_rated: f64,
    pub w_min: f64,
}

impl Machine {
    /// What this machine's derived pulsation tables depend on: the piston
    /// model at the reference point (largest swivel angle, rated pressure
    /// and speed), the dead volume and gap leakage from the lumped loss
    /// coefficients.
    pub fn table_inputs(&self) -> TableInputs<'_> {
        let z = self.group.pistons() as f64;
        TableInputs {
            group: self.group.as_ref(),
            plate: self.valve_plate.clone(),
            fluid: self.fluid.clone(),
            cd: self.cd,
            dp_t: self.dp_t,
            v_dead: self.losses.v_comp / z,
            k_gap: 2.0 * self.losses.k_ext / z,
            beta_min: self.beta_min,
            beta_max: self.beta_max,
            s_max: self
                .bank
                .as_ref()
                .map_or_else(std::cell::OnceCell::new, |b| b.s_max.into()),
            beta_ref: self.beta_max.abs().max(self.beta_min.abs()),
            dp_ref: self.p_rated,
            w_ref: self.w_rated,
        }
    }

    /// Travel of setting piston A between the stops [m].
    pub fn stroke(&self) -> f64 {
        let m = &self.pistons[0].mechanism;
        (m.kinematics(self.beta_min).x - m.kinematics(self.beta_max).x).abs()
    }
}

/// Inputs held over a step.
#[derive(Debug, Clone, Copy, Default)]
pub struct Inputs {
    pub w: f64,
    pub pa: f64,
    pub pb: f64,
    pub pcase: f64,
    /// Measured chamber pressures (A, B).
    pub p_meas: [f64; 2],
    /// P->chamber edge areas (A, B).
    pub a_p: [f64; 2],
    /// chamber->T edge areas (A, B).
    pub a_t: [f64; 2],
    pub p_sup: f64,
    pub p_tank: f64,
}

/// Quantities of one setting piston at an instant.
#[derive(Debug, Clone, Copy, Default)]
pub struct PistonState {
    pub x: f64,
    pub dx: f64,
    pub force: f64,
    pub torque: f64,
}

/// Torques and internal quantities at one instant.
#[derive(Debug, Clone, Copy, Default)]
pub struct Forces {
    pub t_setting: f64,
    pub t_spring: f64,
    /// Servo spring force [N] (compression positive; 0 without): kept for
    /// the bearing load, which would otherwise evaluate the spring's
    /// kinematics again.
    pub f_spring: f64,
    pub t_group: f64,
    pub t_pulsation: f64,
    /// Swivel flow [m3/s]: `t_pulsation * dbeta / |p_B - p_A|`, into the
    /// machine at the pressurised port and out at the other
    /// ([`Machine::pulsation_lever`]).
    pub q_swivel: f64,
    pub j_eff: f64,
    pub pistons: [PistonState; 2],
    /// Chamber pressures (A, B).
    pub p_ch: [f64; 2],
    /// Net flow into each chamber through its edges [m3/s].
    pub q_in: [f64; 2],
    pub q_leak: [f64; 2],
    pub q_sup: f64,
    pub q_tank: f64,
    pub mx: f64,
    pub mz: f64,
    /// Sums over the pistons (`pistons` mode; set by the caller, see
    /// [`Machine::forces_with_pistons`]).
    pub bank: PistonSums,
}

impl Forces {
    pub fn active(&self) -> f64 {
        self.t_setting + self.t_spring + self.t_group + self.t_pulsation
    }
}

/// The pulsation lever of `table` mode over one communication step, its
/// inputs held ([`Machine::lever_slice`]): the grid read at the held
/// pressure difference and speed, with the sign and scale of
/// [`Machine::pulsation_lever`].
#[derive(Debug, Clone, Default)]
pub struct LeverSlice {
    pump: GridSlice,
    /// The motor table's (unused when `one`).
    motor: GridSlice,
    /// One table for pump and motor.
    one: bool,
    /// `scale.pulsation`, negated when port A is pressurised.
    scale: f64,
    /// Half a turn when port A is pressurised (the mirror), else 0.
    half_turn: f64,
}

impl LeverSlice {
    /// [`Machine::table_lever`] of one table's slice `g`.
    #[inline]
    fn of(&self, g: &GridSlice, beta: f64, phi: f64) -> f64 {
        self.scale * g.moment(beta, phi + self.half_turn)
    }
}

impl Machine {
    /// Chamber pressures and torques at a state; `p_state` holds the chamber
    /// pressure states (valve mode).
    pub fn forces(
        &self,
        inp: &Inputs,
        beta: f64,
        dbeta: f64,
        phi: f64,
        p_state: [f64; 2],
    ) -> Forces {
        self.forces_sliced(inp, (beta, dbeta, phi), p_state, None)
    }

    /// Read `table` mode's lever for the held inputs `inp` into `out`
    /// ([`LeverSlice`]); `false` (and `out` not to be used) unless the
    /// machine is in `table` mode with derived grids for pump and motor,
    /// the case the slice stands for.
    pub fn lever_slice(&self, inp: &Inputs, out: &mut LeverSlice) -> bool {
        if self.pulsation != PulsationMode::Table {
            return false;
        }
        let (Some(pump), Some(motor)) = (&self.tables.pump, &self.tables.motor) else {
            return false;
        };
        let (Some(gp), Some(gm)) = (&pump.grid, &motor.grid) else {
            return false;
        };
        // as in `table_lever`
        let kidney_a = inp.pb < inp.pa;
        let dp = inp.pb - inp.pa;
        gp.slice_into(dp, inp.w, &mut out.pump);
        out.one = Arc::ptr_eq(pump, motor);
        if !out.one {
            gm.slice_into(dp, inp.w, &mut out.motor);
        }
        out.scale = if kidney_a {
            -self.scale[3]
        } else {
            self.scale[3]
        };
        out.half_turn = if kidney_a { std::f64::consts::PI } else { 0.0 };
        true
    }

    /// [`Machine::pulsation_lever`] from the slice `sl` of the inputs
    /// `inp` ([`Machine::lever_slice`]): the same choice and blend of pump
    /// and motor table, each read from its slice.
    pub fn sliced_lever(&self, sl: &LeverSlice, inp: &Inputs, beta: f64, phi: f64) -> f64 {
        if sl.one {
            return sl.of(&sl.pump, beta, phi);
        }
        let s = self.operating_blend(inp, beta);
        if s >= 1.0 {
            return sl.of(&sl.pump, beta, phi);
        }
        if s <= -1.0 {
            return sl.of(&sl.motor, beta, phi);
        }
        let (lp, lm) = (sl.of(&sl.pump, beta, phi), sl.of(&sl.motor, beta, phi));
        0.5 * (1.0 + s) * lp + 0.5 * (1.0 - s) * lm
    }

    /// [`Machine::forces`], the pulsation lever from `slice` when given
    /// (made by [`Machine::lever_slice`] for `inp`): equal to rounding.
    pub fn forces_sliced(
        &self,
        inp: &Inputs,
        (beta, dbeta, phi): (f64, f64, f64),
        p_state: [f64; 2],
        slice: Option<&LeverSlice>,
    ) -> Forces {
        let mut f = Forces::default();
        for (c, ch) in self.chambers.iter().enumerate() {
            let p = if self.valve_mode {
                // The chamber state: the pressure, or below the release
                // pressure a void at it (`model::fluid`).
                self.fluid.pressure(p_state[c])
            } else {
                inp.p_meas[c]
            };
            f.p_ch[c] = p;
            f.q_leak[c] = ch.leak * (p - inp.pcase)
                + orifice_flow(
                    ch.lubrication_area,
                    p - inp.pcase,
                    self.cd,
                    self.rho,
                    self.dp_t,
                );
            if self.valve_mode {
                let qs = orifice_flow(inp.a_p[c], inp.p_sup - p, self.cd, self.rho, self.dp_t);
                let qt = orifice_flow(inp.a_t[c], p - inp.p_tank, self.cd, self.rho, self.dp_t);
                f.q_in[c] = qs - qt;
                f.q_sup += qs;
                f.q_tank += qt;
            }
        }
        let mut j_sp = 0.0;
        let p_bias = self.bias.at(inp.pa, inp.pb);
        // one sincos for every mechanism and the pumping group
        let sc = beta.sin_cos();
        for (i, sp) in self.pistons.iter().enumerate() {
            let k = sp.mechanism.kinematics_sc(beta, sc);
            let p = match sp.pressure {
                PistonPressure::Chamber(c) => f.p_ch[c],
                PistonPressure::PortB => p_bias,
            };
            let force =
                self.scale[0] * ((p - inp.pcase) * sp.a_control - (p_bias - inp.pcase) * sp.a_bias);
            let torque = force * k.dx - sp.mass * k.dx * k.ddx * dbeta * dbeta;
            j_sp += sp.mass * k.dx * k.dx;
            f.t_setting += torque;
            f.pistons[i] = PistonState {
                x: k.x,
                dx: k.dx,
                force,
                torque,
            };
            if let Some((mx, mz)) = sp.mechanism.side_moments(beta, force) {
                f.mx += mx;
                f.mz += mz;
            }
        }
        if let Some(s) = &self.spring {
            let ks = s.mechanism.kinematics_sc(beta, sc);
            let force = self.scale[1] * s.k * (s.free_length - s.length(ks.x)).max(0.0);
            f.f_spring = force;
            f.t_spring = force * ks.dx;
        }
        let (j_pg, t_pg) = self.group.inertia_sc(beta, sc, dbeta, phi, inp.w, 0.0);
        f.t_group = self.scale[2] * t_pg;
        f.j_eff = self.j_swivel + j_sp + self.scale[2] * j_pg;
        let lever = match slice {
            Some(sl) => self.sliced_lever(sl, inp, beta, phi),
            None => self.pulsation_lever(inp, beta, phi),
        };
        f.t_pulsation = lever * (inp.pb - inp.pa).abs();
        f.q_swivel = lever * dbeta;
        f
    }

    /// The pumping pistons' axial force [N]: `z/2 A (|p_A - p_case| + |p_B -
    /// p_case|)` (half the pistons on each kidney), in `pistons` mode their
    /// own sum `A sum (p_i - p_case)` from `f`.
    fn pumping_force(&self, inp: &Inputs, f: &Forces) -> f64 {
        if self.bank.is_some() {
            return f.bank.axial_force;
        }
        let a = self.group.piston_area() * self.group.pistons() as f64 / 2.0;
        a * ((inp.pa - inp.pcase).abs() + (inp.pb - inp.pcase).abs())
    }

    /// Load on the swivel bearing [N] at swivel angle `_beta` [rad] with the
    /// forces `f` computed there: the pumping pistons' axial force, the
    /// setting pistons' and the servo spring's forces and the side moment
    /// `Mx` over the bearing span, as magnitudes added (an upper bound: the
    /// directions are not resolved). The angle is not read: everything that
    /// depends on it comes with `f` (the spring force too, so that the load
    /// costs no second spring kinematics); the parameter stays for the
    /// callers.
    pub fn bearing_load(&self, inp: &Inputs, _beta: f64, f: &Forces) -> f64 {
        let setting: f64 = f.pistons[..self.pistons.len()]
            .iter()
            .map(|p| p.force.abs())
            .sum();
        let side = if self.friction.bearing_span > 0.0 {
            f.mx.abs() / self.friction.bearing_span
        } else {
            0.0
        };
        self.pumping_force(inp, f).abs() + setting + f.f_spring.abs() + side
    }

    /// The friction on the swivel at swivel angle `beta` [rad] with the
    /// forces `f` computed there (bearing under its load, seals under their
    /// pressures). Without load or seal terms the levels are the constant
    /// ones of assembly ([`Machine::constant_friction`]), and the load is not
    /// computed (the hot path).
    pub fn friction_at(&self, inp: &Inputs, beta: f64, f: &Forces) -> FrictionLevels {
        // a stale `constant_friction` would silently keep the old levels
        #[cfg(test)]
        assert_eq!(
            self.constant_friction,
            self.constant_friction_now(),
            "friction or a seal changed without Machine::refresh_friction"
        );
        if let Some(levels) = self.constant_friction {
            return levels;
        }
        let mut seals = [(SealFriction::default(), 0.0, 0.0); 2];
        for (i, sp) in self.pistons.iter().enumerate() {
            let p = match sp.pressure {
                PistonPressure::Chamber(c) => f.p_ch[c],
                PistonPressure::PortB => self.bias.at(inp.pa, inp.pb),
            };
            seals[i] = (sp.seal, p - inp.pcase, f.pistons[i].dx);
        }
        let load = self.bearing_load(inp, beta, f);
        self.friction.levels(load, &seals[..self.pistons.len()])
    }

    /// Decide [`Machine::constant_friction`] from `friction` and the
    /// pistons' seals: at assembly, and after any change of them.
    pub fn refresh_friction(&mut self) {
        self.constant_friction = self.constant_friction_now();
    }

    /// The constant friction levels, or `None` when they depend on the
    /// operating point.
    fn constant_friction_now(&self) -> Option<FrictionLevels> {
        (!self.friction_depends_on_state()).then(|| self.friction.levels(0.0, &[]))
    }

    /// Whether the friction depends on the operating point (a load
    /// coefficient or a seal): see [`Machine::friction_at`].
    pub fn friction_depends_on_state(&self) -> bool {
        let seal = |s: &SealFriction| *s != SealFriction::default();
        self.friction.mu_coulomb != 0.0
            || self.friction.mu_stiction != 0.0
            || self.pistons.iter().any(|p| seal(&p.seal))
    }

    /// [`Machine::forces`] in `pistons` mode: the chamber states `zs` (one
    /// per piston) give the pistons' sums and the swivel moment (scaled by
    /// `scale.pulsation` like the tables' moment); each chamber's state
    /// rate into `rates` when given. Other modes: `forces`.
    pub fn forces_with_pistons(
        &self,
        inp: &Inputs,
        (beta, dbeta, phi): (f64, f64, f64),
        p_state: [f64; 2],
        zs: &[f64],
        rates: Option<&mut [f64]>,
    ) -> Forces {
        let mut f = self.forces(inp, beta, dbeta, phi, p_state);
        if self.bank.is_some() {
            f.bank = self.piston_sums(inp, (beta, dbeta, phi), zs, rates);
            f.t_pulsation = self.scale[3] * f.bank.moment;
        }
        f
    }

    /// Pressure-pulsation torque on the swivel [N.m]:
    /// [`Machine::pulsation_lever`] times `|p_B - p_A|`.
    pub fn pulsation_torque(&self, inp: &Inputs, beta: f64, phi: f64) -> f64 {
        self.pulsation_lever(inp, beta, phi) * (inp.pb - inp.pa).abs()
    }

    /// Pressure-pulsation torque per pascal of port pressure difference
    /// [N.m/Pa = m3/rad]: pump or motor table by the operating mode, read at
    /// the shaft angle (port B pressurised) or half a turn
    /// later with the point of application mirrored (port A pressurised).
    ///
    /// Why the mirror: the valve plate is symmetric under a half-turn, so
    /// the pistons kidney A pressurises at shaft angle `phi` are those kidney
    /// B pressurises at `phi + pi`, and each one's `cos(phi_i)` changes sign.
    /// Kidney A's resultant is therefore `(F(phi + pi), -y(phi + pi))`. What
    /// that does to the torque is the pumping group's business: a term odd in
    /// `y` (the ideal-axis inline moment, the bent-axis linear term) changes
    /// sign, a term even in `y` (the inline axis offsets `a`, `e`, which act on
    /// the whole force, and the bent-axis tilt term in `cos^2`) does not.
    ///
    /// Why per pascal: the pulsation torque `lever |dp|` does work
    /// `lever |dp| beta'` on the swivel, which the pistons take from the
    /// ports as the swivel flow `lever beta'` at `|dp|` (the swivel's motion
    /// changes the pistons' volumes); the lever stays defined at `dp = 0`.
    ///
    /// Pump or motor table: the pump table when `disp w (p_B - p_A) > 0`,
    /// the motor table when it is negative; within `|w| <` 2 % of the rated
    /// speed the two are blended linearly in `w` (at standstill the
    /// machine neither pumps nor motors, and a switch there would make the
    /// torque jump with the sign of a speed near zero).
    pub fn pulsation_lever(&self, inp: &Inputs, beta: f64, phi: f64) -> f64 {
        if !matches!(self.pulsation, PulsationMode::Mean | PulsationMode::Table) {
            return 0.0;
        }
        let (Some(pump), Some(motor)) = (&self.tables.pump, &self.tables.motor) else {
            return 0.0;
        };
        // one table for both: the operating mode (a displacement, a `tan`)
        // is not needed
        if Arc::ptr_eq(pump, motor) {
            return self.table_lever(pump, inp, beta, phi);
        }
        let s = self.operating_blend(inp, beta);
        if s >= 1.0 {
            return self.table_lever(pump, inp, beta, phi);
        }
        if s <= -1.0 {
            return self.table_lever(motor, inp, beta, phi);
        }
        let (lp, lm) = (
            self.table_lever(pump, inp, beta, phi),
            self.table_lever(motor, inp, beta, phi),
        );
        0.5 * (1.0 + s) * lp + 0.5 * (1.0 - s) * lm
    }

    /// The share of the pump table in the pulsation lever, from -1 (the
    /// motor table's alone) to 1 (the pump table's), see
    /// [`Machine::pulsation_lever`].
    #[inline]
    fn operating_blend(&self, inp: &Inputs, beta: f64) -> f64 {
        let sense = (self.group.displacement(beta) * (inp.pb - inp.pa)).signum();
        if sense == 0.0 {
            1.0
        } else {
            (sense * inp.w / (0.02 * self.w_rated.max(1e-9))).clamp(-1.0, 1.0)
        }
    }

    /// The lever [m3/rad] of one table: read at the shaft angle (port B
    /// pressurised) or half a turn on (port A pressurised), see
    /// [`Machine::pulsation_lever`].
    fn table_lever(&self, tab: &PulsationTable, inp: &Inputs, beta: f64, phi: f64) -> f64 {
        let kidney_a = inp.pb < inp.pa;
        let half_turn = if kidney_a { std::f64::consts::PI } else { 0.0 };
        if let Some(g) = &tab.grid {
            // a derived grid holds the pistons' own moment: port A's reading
            // is half a turn on, negated (see `model::pulsation_derive`)
            let dp = inp.pb - inp.pa;
            let m = if self.pulsation == PulsationMode::Mean {
                g.mean_moment_at(beta, dp, inp.w)
            } else {
                g.moment(beta, dp, inp.w, phi + half_turn)
            };
            return self.scale[3] * if kidney_a { -m } else { m };
        }
        let sc = self.scale[3] / tab.dp_ref;
        let (f, y) = if self.pulsation == PulsationMode::Table {
            tab.at(phi + half_turn)
        } else {
            // the period mean is the same read at phi or phi + pi
            let y = if tab.mean_force.abs() > 0.0 {
                tab.mean_moment / tab.mean_force
            } else {
                0.0
            };
            (tab.mean_force, y)
        };
        let y = if kidney_a { -y } else { y };
        self.group.pressure_torque(beta, sc * f, y)
    }

    /// Port flows and shaft torque from the losses alone (the swivel at rest
    /// at `beta`): the steady operating point.
    pub fn steady_ports(&self, inp: &Inputs, beta: f64) -> PortResult {
        self.losses.evaluate(
            self.group.displacement(beta),
            inp.w,
            inp.pa,
            inp.pb,
            inp.pcase,
        )
    }

    /// Port flows and shaft torque at a state: the steady operating point
    /// ([`Machine::steady_ports`]) plus what the swivel's motion exchanges
    /// with the ports and the shaft, so that shaft + port power equals the
    /// losses plus the power into the swivel and its pistons:
    /// - the swivel flow `f.q_swivel` into the pressurised port, out of the
    ///   other (the work of the pulsation torque);
    /// - the volume the setting pistons sweep under case pressure;
    /// - the setting-chamber leakage, which drains through the case port;
    /// - the pistons' inertia seen from the shaft
    ///   ([`PumpingGroup::shaft_inertia`]), with the swivel acceleration
    ///   `ddbeta` [rad/s2].
    ///
    /// `f` are the forces at the same state (`dbeta` as given to them).
    ///
    /// Not yet drawn from port B: the volume the setting pistons' faces
    /// under port-B pressure sweep ([`Machine::system_face_rate`]). Drawn,
    /// it puts a right-half-plane zero (near 120 Hz on the PVplus 360) into
    /// the pressure compensator's loop, which the undamped setting circuit
    /// turns into a limit cycle of about +/-20 bar at 100 L/min. It follows
    /// once the setting circuit has its physical damping; until then its
    /// work `p_B * system_face_rate` is the one term shaft + ports miss.
    pub fn ports(
        &self,
        inp: &Inputs,
        (beta, dbeta, ddbeta, phi): (f64, f64, f64, f64),
        f: &Forces,
    ) -> PortResult {
        let mut r = if self.bank.is_some() {
            self.piston_ports(inp, beta, &f.bank)
        } else {
            self.steady_ports(inp, beta)
        };
        if inp.pb >= inp.pa {
            r.q_b += f.q_swivel;
            r.q_a -= f.q_swivel;
        } else {
            r.q_a += f.q_swivel;
            r.q_b -= f.q_swivel;
        }
        for (sp, ps) in self.pistons.iter().zip(&f.pistons) {
            r.q_case -= (sp.a_control - sp.a_bias) * ps.dx * dbeta;
        }
        r.q_case -= f.q_leak[..self.chambers.len()].iter().sum::<f64>();
        let (j_x, t_x) = self.group.shaft_inertia(beta, dbeta, phi, inp.w, 0.0);
        r.torque += self.scale[2] * (j_x * ddbeta + t_x);
        r
    }
}

impl Machine {
    /// Rate [m3/s] at which the setting pistons' faces under the bias
    /// pressure ([`BiasPressure`]: a bias face, a piston under system
    /// pressure) draw oil, at swivel
    /// rate `dbeta` with the forces `f` (see [`Machine::ports`]).
    pub fn system_face_rate(&self, f: &Forces, dbeta: f64) -> f64 {
        self.pistons
            .iter()
            .zip(&f.pistons)
            .map(|(sp, ps)| {
                let face = match sp.pressure {
                    PistonPressure::PortB => sp.a_control - sp.a_bias,
                    PistonPressure::Chamber(_) => -sp.a_bias,
                };
                face * ps.dx * dbeta
            })
            .sum()
    }
}

#[cfg(test)]
mod accuracy_tests;
#[cfg(test)]
mod breakaway_tests;
#[cfg(test)]
mod chamber_tests;
#[cfg(test)]
mod energy_tests;
#[cfg(test)]
mod feedthrough_tests;
#[cfg(test)]
mod forces_tests;
#[cfg(test)]
mod friction_tests;
#[cfg(test)]
mod jacobian_tests;
#[cfg(test)]
mod kidney_tests;
#[cfg(test)]
mod piston_tests;
#[cfg(test)]
mod shuttle_tests;
#[cfg(test)]
mod slice_tests;
#[cfg(test)]
mod table_tests;
#[cfg(test)]
mod tests;
#[cfg(test)]
mod warning_tests;
