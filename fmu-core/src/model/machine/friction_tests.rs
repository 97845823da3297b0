//! Swivel friction: the stick-slip closed form of a spring dragged at
//! constant speed, the event-located stick band (instants independent of
//! the communication step), the seals' virtual work and the bearing load.

use std::sync::Arc;

use super::tests::{get, model_with};
use crate::error::VecLogger;
use crate::model::machine::{Inputs, Machine};
use crate::model::mechanism::{Kinematics, Mechanism};
use crate::model::modules::Spring;
use crate::model::pulsation::PulsationMode;
use crate::model::swivel::{reactions, Friction, SealFriction, SwivelMode};
use crate::sim::machine_piece::{Piece, IB};
use crate::sim::{communication_step, Integrator, NMAX};
use crate::slave::SimModel;

const DEG: f64 = std::f64::consts::PI / 180.0;

/// Test scaffolding: a mechanism with a constant lever, `x = r beta`, so
/// that the dragged swivel is exactly the linear system of the closed form.
#[derive(Debug)]
struct Linear {
    r: f64,
}

impl Mechanism for Linear {
    fn kind(&self) -> &'static str {
        "linear (test)"
    }
    fn kinematics(&self, beta: f64) -> Kinematics {
        Kinematics {
            x: self.r * beta,
            dx: self.r,
            ddx: 0.0,
            valid: true,
        }
    }
    fn points(&self, _beta: f64) -> Vec<(&'static str, [f64; 2])> {
        Vec::new()
    }
    fn equations_html(&self) -> String {
        String::new()
    }
}

/// Swivel stiffness of the dragged machine [N.m/rad], its Coulomb and
/// stiction torques [N.m] and the drag speed [rad/s].
const K_BETA: f64 = 2000.0;
const T_C: f64 = 20.0;
const T_S: f64 = 30.0;
const DRAG: f64 = 0.5;

/// The PVplus 360 reduced to a swivel on a linear spring (stiffness
/// `K_BETA`), driven by setting piston A on a constant lever: no pulsation,
/// no pumping-group torque (shaft at rest), no setting-piston mass.
fn dragged_machine() -> Machine {
    let m = model_with("pvplus_360.json", &[("module.pulsation", 1.0)]);
    let mut mach = m.machine().unwrap().clone();
    mach.pulsation = PulsationMode::Off;
    mach.pistons.truncate(1);
    mach.chambers.truncate(1);
    let sp = &mut mach.pistons[0];
    sp.mechanism = Arc::new(Linear { r: 0.05 });
    sp.mass = 0.0;
    sp.a_bias = 0.0;
    // the closed form has no viscous friction: the seal's off too
    sp.seal = SealFriction::default();
    // compression 0.01 m + 0.05 beta: torque -0.05 k (0.01 + 0.05 beta)
    let (r_s, k) = (-0.05, K_BETA / 0.0025);
    mach.spring = Some(Spring {
        mechanism: Arc::new(Linear { r: r_s }),
        k,
        free_length: 0.01,
        length_offset: 0.0,
    });
    mach.scale = [1.0, 1.0, 0.0, 1.0];
    mach.beta_min = -30.0 * DEG;
    mach.beta_max = 30.0 * DEG;
    mach.friction = Friction {
        coulomb: T_C,
        stiction: T_S,
        stick_band: 1e-4 * DRAG,
        ..Friction::default()
    };
    mach.refresh_friction();
    mach
}

/// Setting-chamber pressure [Pa] whose torque on the lever balances the
/// spring at `beta` plus `extra` [N.m].
fn balancing_pressure(mach: &Machine, beta: f64, extra: f64) -> f64 {
    let sp = &mach.pistons[0];
    let spring_torque = -0.05 * (K_BETA / 0.0025) * (0.01 + 0.05 * beta);
    1e5 + (extra - spring_torque) / (sp.a_control * 0.05)
}

/// Swivel transitions of a run parsed from the log: `(t [s], sticks,
/// beta [rad])`, `sticks` false for a release into motion.
fn transitions(log: &VecLogger) -> Vec<(f64, bool, f64)> {
    log.0
        .iter()
        .filter_map(|(_, _, m)| {
            let t: f64 = m.strip_prefix("t = ")?.split(' ').next()?.parse().ok()?;
            let sticks = m.contains("-> stuck") || m.contains("sticks in the stick band");
            if !sticks && !m.contains("-> moving") {
                return None;
            }
            let beta: f64 = m
                .rsplit_once(" at ")?
                .1
                .strip_suffix(" deg")?
                .parse()
                .ok()?;
            Some((t, sticks, beta * DEG))
        })
        .collect()
}

/// The closed form of stick-slip (mass on a spring dragged at constant
/// speed `v`, Coulomb `T_c`, stiction `T_s`, no viscous friction): every
/// slip starts at rest with the spring at `T_s` and ends at rest with it at
/// `2 T_c - T_s`; with `w = sqrt(k/J)` and `phi = atan(k v / (w (T_s - T_c)))`
/// the slip lasts `(pi + 2 phi)/w` and the stick `2 (T_s - T_c)/(k v)`, and
/// a slip advances the swivel by `2 (T_s - T_c)/k + v t_slip`.
/// Independent of the code: solved by hand from the linear ODE.
#[test]
fn dragged_spring_stick_slip_matches_closed_form() {
    let mach = dragged_machine();
    let j = mach.j_swivel;
    let w = (K_BETA / j).sqrt();
    let phi = (K_BETA * DRAG / (w * (T_S - T_C))).atan();
    let t_slip = (std::f64::consts::PI + 2.0 * phi) / w;
    let t_stick = 2.0 * (T_S - T_C) / (K_BETA * DRAG);
    let advance = 2.0 * (T_S - T_C) / K_BETA + DRAG * t_slip;

    let beta0 = 2.0 * DEG;
    // the drag: the active torque grows at K_BETA * DRAG, from zero
    let p0 = balancing_pressure(&mach, beta0, 0.0);
    let rate = K_BETA * DRAG / (mach.pistons[0].a_control * 0.05);
    let mut y = [0.0; NMAX];
    y[IB] = beta0;
    let h = 2e-6;
    let mut inp = Inputs {
        pa: 1e5,
        pb: 1e5,
        pcase: 1e5,
        ..Inputs::default()
    };
    let mut mode = SwivelMode::Stuck;
    let mut integ = Integrator::<NMAX>::new(h);
    let mut log = VecLogger::default();
    let t_end = T_S / (K_BETA * DRAG) + 4.5 * (t_slip + t_stick);
    let mut t = 0.0;
    while t < t_end {
        // the ramp at the middle of the step: held, it lags by h/2
        inp.p_meas[0] = p0 + rate * (t + 0.5 * h);
        let mut piece = Piece::<NMAX> {
            m: &mach,
            inp: &inp,
            mode,
            rtol: 1e-9,
            lever: None,
        };
        communication_step(&mut piece, &mut y, &mut integ, t, h, 1e-9, &mut log);
        mode = piece.mode;
        t += h;
    }
    let ev = transitions(&log);
    let slips: Vec<_> = ev.iter().filter(|e| !e.1).collect();
    let sticks: Vec<_> = ev.iter().filter(|e| e.1).collect();
    assert!(slips.len() >= 4 && sticks.len() >= 4, "{ev:?}");
    let want = t_slip + t_stick;
    for k in 1..slips.len() {
        let period = slips[k].0 - slips[k - 1].0;
        assert!(
            (period / want - 1.0).abs() < 5e-3,
            "period {period} s, closed form {want} s"
        );
    }
    for (k, (s, e)) in slips.iter().zip(&sticks).enumerate() {
        // a slip starts where the swivel stuck before (beta0 at first)
        let start = if k == 0 { beta0 } else { sticks[k - 1].2 };
        let (dt, db) = (e.0 - s.0, e.2 - start);
        assert!(
            (dt / t_slip - 1.0).abs() < 5e-3,
            "slip {dt} s vs {t_slip} s"
        );
        assert!(
            (db / advance - 1.0).abs() < 5e-3,
            "advance {db} vs {advance}"
        );
    }
}

/// Released two degrees from its balance, the PVplus 360 under the
/// pulsation table's ripple sticks and slips some 200 times in 0.2 s (a
/// wide stick band, Coulomb 60 N.m, stiction 90 N.m): every transition
/// instant is the same at communication steps 1e-3 and 1e-4 s within
/// 1e-6 s at the default tolerance. Two things make it so: the stick band
/// is an event, not a check at the end of a step, and with a ripple the
/// internal step stays below a sixteenth of a piston pitch, so a release
/// shorter than a communication step is not stepped over (without that
/// the runs part after 6 ms). Independent of the code: two runs compared.
#[test]
fn stick_and_slip_instants_do_not_depend_on_the_communication_step() {
    let setup = |mode: f64, beta: f64, pm: f64| {
        model_with(
            "pvplus_360.json",
            &[
                ("module.pulsation", mode),
                ("swivel.beta_start", beta),
                ("p_B", 100e5),
                ("chamber_A.p_measured", pm),
                ("friction.coulomb", 60.0),
                ("friction.stiction", 90.0),
                ("friction.viscous", 0.0),
                ("friction.stick_band", 0.05),
            ],
        )
    };
    // the chamber pressure that balances the swivel at 10 deg (the active
    // torque is affine in it)
    let active = |pm: f64| get(&setup(2.0, 10.0 * DEG, pm), "torque.active");
    let (p0, p1) = (20e5, 40e5);
    let (t0, t1) = (active(p0), active(p1));
    let pm = p0 - t0 * (p1 - p0) / (t1 - t0);
    let run = |h: f64| {
        let mut m = setup(3.0, 12.0 * DEG, pm);
        let mut log = VecLogger::default();
        let mut t = 0.0;
        while t < 0.2 - 1e-12 {
            m.do_step(t, h, &mut log).unwrap();
            t += h;
        }
        transitions(&log)
    };
    let (a, b) = (run(1e-3), run(1e-4));
    let sticks = a.iter().filter(|e| e.1).count();
    assert!(sticks >= 10, "the swivel sticks {sticks} times: {a:?}");
    assert_eq!(a.len(), b.len(), "{a:?}\n{b:?}");
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x.1, y.1);
        assert!((x.0 - y.0).abs() <= 1e-6, "{x:?} vs {y:?}");
    }
}

/// The seals' friction through the levers is the seals' own dissipation:
/// `-T_friction dbeta = sum (F_c |v_i| + c v_i^2)` with each piston's
/// velocity `v_i` from a central difference of its position `x(beta)` (the
/// mechanism alone), Stribeck off. Independent of the lever arithmetic in
/// `Friction::levels`.
#[test]
fn seal_friction_dissipates_what_the_seals_do() {
    let m = model_with("pvplus_360.json", &[("module.pulsation", 1.0)]);
    let mut mach = m.machine().unwrap().clone();
    mach.friction = Friction::default();
    let seal = SealFriction {
        coulomb: 150.0,
        stiction: 250.0,
        viscous: 800.0,
        pressure: 2e-6,
    };
    for sp in &mut mach.pistons {
        sp.seal = seal;
    }
    mach.refresh_friction();
    let inp = Inputs {
        w: 157.0,
        pa: 1e5,
        pb: 200e5,
        pcase: 1e5,
        p_meas: [60e5, 60e5],
        ..Inputs::default()
    };
    for (beta, dbeta) in [(5.0 * DEG, 0.8), (14.0 * DEG, -1.7)] {
        let f = mach.forces(&inp, beta, dbeta, 0.3, [0.0; 2]);
        let dir = dbeta.signum();
        let fr = mach.friction_at(&inp, beta, &f);
        let (t_fric, _) = reactions(SwivelMode::Free { dir }, f.active(), dbeta, &fr);
        let mut seals = 0.0;
        for (i, sp) in mach.pistons.iter().enumerate() {
            let d = 1e-6;
            let x = |b: f64| sp.mechanism.kinematics(b).x;
            let v = (x(beta + d) - x(beta - d)) / (2.0 * d) * dbeta;
            let p = match sp.pressure {
                crate::model::machine::PistonPressure::Chamber(c) => inp.p_meas[c],
                crate::model::machine::PistonPressure::PortB => inp.pb,
            };
            let fc = seal.coulomb + seal.pressure * (p - inp.pcase);
            seals += fc * v.abs() + seal.viscous * v * v;
            assert!(f.pistons[i].dx != 0.0);
        }
        let diss = -t_fric * dbeta;
        assert!(
            (diss / seals - 1.0).abs() < 1e-7,
            "friction dissipates {diss} W, the seals {seals} W"
        );
    }
}

/// The bearing's load-dependent friction holds what the unloaded bearing
/// cannot: an active torque between the stiction `T_s0` and `T_s0 + mu_s r_b
/// F`, with `F` the pumping pistons' axial force `z/2 A (|p_A - p_case| +
/// |p_B - p_case|)` from the piston count and area alone (a lower bound of
/// the bearing load), keeps the swivel stuck with `mu_s` and moves it
/// without. Independent of the code: the behaviour of two runs against a
/// load computed here.
#[test]
fn bearing_load_holds_what_the_unloaded_bearing_cannot() {
    let (mu, rb, pb) = (0.02, 0.06, 250e5);
    let base = |pm: f64, mu: f64| {
        model_with(
            "pvplus_360.json",
            &[
                ("module.pulsation", 1.0),
                ("shaft_speed", 0.0),
                ("swivel.beta_start", 10.0 * DEG),
                ("p_B", pb),
                ("chamber_A.p_measured", pm),
                ("friction.mu_stiction", mu),
                ("friction.mu_coulomb", mu),
                ("friction.bearing_radius", rb),
            ],
        )
    };
    // the active torque is affine in the chamber pressure
    let (pm0, pm1) = (40e5, 60e5);
    let (t0, t1) = (
        get(&base(pm0, 0.0), "torque.active"),
        get(&base(pm1, 0.0), "torque.active"),
    );
    let m0 = base(pm0, 0.0);
    let mach = m0.machine().unwrap();
    let pumping = mach.group.pistons() as f64 / 2.0 * mach.group.piston_area() * (pb - 1e5);
    let t_s0 = get(&m0, "friction.stiction");
    let target = t_s0 + 0.5 * mu * rb * pumping;
    let pm = pm0 + (target - t0) * (pm1 - pm0) / (t1 - t0);
    let run = |mu: f64| {
        let mut m = base(pm, mu);
        let mut t = 0.0;
        while t < 0.05 {
            m.do_step(t, 1e-3, &mut VecLogger::default()).unwrap();
            t += 1e-3;
        }
        (get(&m, "swivel_angle"), get(&m, "swivel.bearing_load"))
    };
    let (held, load) = run(mu);
    assert!(
        load >= pumping,
        "bearing load {load} N below the pistons' {pumping} N"
    );
    assert!(
        (held - 10.0 * DEG).abs() < 1e-9,
        "moved to {} deg",
        held.to_degrees()
    );
    let (moved, _) = run(0.0);
    assert!(
        (moved - 10.0 * DEG).abs() > 0.1 * DEG,
        "held at {} deg",
        moved.to_degrees()
    );
}
