//! Pumping group: the reciprocating pistons. Their inertia acts on the swivel
//! (summed over the individual pistons at the current shaft angle), their
//! pressure forces give the pulsation torque, their stroke the displacement.
//!
//! For a piston whose axial coordinate is `s(beta, phi)`, Lagrange's equations
//! give the generalized force on the swivel
//! `Q = -m s'' ds/dbeta`, with the full acceleration
//! `s'' = s_b beta'' + s_bb beta'^2 + 2 s_bp beta' w + s_pp w^2 + s_p w'`.
//! The `beta''` part is a reflected inertia `m s_b^2` (added to the swivel
//! inertia); the rest is the pumping-group torque.

pub mod bent_axis;
pub mod inline;

/// Axial coordinate of one piston and its partial derivatives.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PistonKinematics {
    /// Axial position [m], positive into the cylinder barrel.
    pub s: f64,
    pub s_b: f64,
    pub s_bb: f64,
    pub s_p: f64,
    pub s_pp: f64,
    pub s_bp: f64,
}

/// A pumping-group module.
pub trait PumpingGroup: Send + Sync + std::fmt::Debug {
    fn kind(&self) -> &'static str;
    /// Number of pistons.
    fn pistons(&self) -> usize;
    /// Mass of one piston with its slipper [kg].
    fn piston_mass(&self) -> f64;
    /// Piston area [m2].
    fn piston_area(&self) -> f64;
    /// Pitch radius of the bores on the valve plate [m] (`pumping_group.Rb`):
    /// the radius a pulsation table's `y` is measured on.
    fn valve_plate_radius(&self) -> f64;
    /// Kinematics of the piston at shaft angle `phi` (from its bottom dead
    /// centre, in the direction of rotation) [rad].
    fn piston(&self, beta: f64, phi: f64) -> PistonKinematics;
    /// Geometric displacement per shaft revolution [m3] at swivel angle `beta`.
    fn displacement(&self, beta: f64) -> f64;
    /// Reflected inertia `sum m s_b^2` [kg.m2] and the pumping-group torque
    /// [N.m] at swivel angle and rate, shaft angle `phi` of piston 0, shaft
    /// speed `w` and acceleration `dw`.
    fn inertia(&self, beta: f64, dbeta: f64, phi: f64, w: f64, dw: f64) -> (f64, f64) {
        let s = per_piston_sums(self, beta, dbeta, phi, w, dw);
        (s.j, s.torque)
    }
    /// [`PumpingGroup::inertia`] with `sc = beta.sin_cos()` given: bitwise
    /// the same values (see [`crate::model::mechanism::Mechanism::kinematics_sc`]
    /// for why). Default: `inertia`.
    fn inertia_sc(
        &self,
        beta: f64,
        _sc: (f64, f64),
        dbeta: f64,
        phi: f64,
        w: f64,
        dw: f64,
    ) -> (f64, f64) {
        self.inertia(beta, dbeta, phi, w, dw)
    }
    /// The pistons' inertia seen from the shaft: the cross inertia
    /// `sum m s_b s_p` [kg.m2] and the torque the shaft applies to the
    /// pistons' axial motion apart from the swivel acceleration,
    /// `sum m (s'' - s_b beta'') s_p` [N.m]. The shaft's total reaction is
    /// `cross * beta'' + torque`.
    ///
    /// Why: the pumping-group torque on the swivel (`inertia`) is work done by
    /// the pistons' momentum, which the shaft supplies; with this term the
    /// shaft power, the swivel power and the pistons' kinetic energy
    /// `1/2 m sum (s_b beta' + s_p w)^2` balance exactly.
    fn shaft_inertia(&self, beta: f64, dbeta: f64, phi: f64, w: f64, dw: f64) -> (f64, f64) {
        let s = per_piston_sums(self, beta, dbeta, phi, w, dw);
        (s.j_shaft, s.torque_shaft)
    }
    /// Kinetic energy of the pistons' motion that `inertia` and
    /// `shaft_inertia` account for [J], `1/2 m sum (s_b beta' + s_p w)^2`
    /// (for energy balances).
    fn kinetic_energy(&self, beta: f64, dbeta: f64, phi: f64, w: f64) -> f64 {
        let z = self.pistons();
        (0..z)
            .map(|i| {
                let k = self.piston(beta, phi + std::f64::consts::TAU * i as f64 / z as f64);
                let v = k.s_b * dbeta + k.s_p * w;
                0.5 * self.piston_mass() * v * v
            })
            .sum()
    }
    /// Torque on the swivel [N.m] of a resultant axial pressure force `force`
    /// [N] (pushing the pistons out of the barrel) whose point of application
    /// lies at `y` [m] in the plane of the swivel moment.
    fn pressure_torque(&self, beta: f64, force: f64, y: f64) -> f64;
    /// The geometric parameters the piston kinematics depend on, as
    /// `(name, value)` in SI units (the names after `pumping_group.`): what a
    /// derived pulsation table records to be checked against a machine.
    fn parameters(&self) -> Vec<(&'static str, f64)>;
    fn equations_html(&self) -> String;
}

/// The pistons' inertia sums from their axial kinematics.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct InertiaSums {
    /// Reflected inertia on the swivel `sum m s_b^2` [kg.m2].
    pub j: f64,
    /// Pumping-group torque on the swivel [N.m].
    pub torque: f64,
    /// Cross inertia `sum m s_b s_p` [kg.m2].
    pub j_shaft: f64,
    /// Torque the shaft applies to the pistons apart from the swivel
    /// acceleration [N.m].
    pub torque_shaft: f64,
}

/// Per-piston sums of [`PumpingGroup::inertia`] and
/// [`PumpingGroup::shaft_inertia`] over the pistons of `g` (the defaults,
/// and the reference the closed forms are tested against).
pub fn per_piston_sums<G: PumpingGroup + ?Sized>(
    g: &G,
    beta: f64,
    dbeta: f64,
    phi: f64,
    w: f64,
    dw: f64,
) -> InertiaSums {
    let z = g.pistons();
    let m = g.piston_mass();
    let mut s = InertiaSums::default();
    for i in 0..z {
        let k = g.piston(beta, phi + std::f64::consts::TAU * i as f64 / z as f64);
        let acc = k.s_bb * dbeta * dbeta + 2.0 * k.s_bp * dbeta * w + k.s_pp * w * w + k.s_p * dw;
        s.j += m * k.s_b * k.s_b;
        s.torque -= m * acc * k.s_b;
        s.j_shaft += m * k.s_b * k.s_p;
        s.torque_shaft += m * acc * k.s_p;
    }
    s
}
