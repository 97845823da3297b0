//! The machine's energy balance over a stroke-and-destroke cycle, closed
//! through the swivel's own energy.
//!
//! Independent of what it checks: the trajectory is integrated by the
//! test's own fixed-step RK4 (not the project's integrator), each power is
//! integrated separately alongside it, and the stored energies are state
//! functions written here from first principles: the swivel's, the setting
//! pistons' and the pumping pistons' kinetic energy (`1/2 m v^2` of each
//! piston from its kinematics), the servo spring's `1/2 k (compression)^2`.
//! Nothing in the balance uses the swivel flow, the case's swept volume or
//! the shaft's inertia reaction except through the port flows and the
//! shaft torque the machine reports: if any of them were missing or had
//! the wrong sign, the balance would be off by that term's work (printed;
//! the pulsation torque's is asserted to be above 1e-4 of the throughput).
//! One term is booked apart, named: port B's work on the setting pistons'
//! system-pressure faces, whose swept volume the port flows do not carry
//! yet (see `Machine::ports`).

use super::*;
use crate::description::Description;
use crate::fmu::machine::MachineModel;
use crate::model::chamber::orifice_flow;
use crate::model::swivel::{reactions, SwivelMode};
use crate::sim::machine_piece::{Piece, IB, IP, IPHI, IV};
use crate::sim::{OdeSystem, State};
use crate::slave::{SimModel, VecLogger};
use std::path::PathBuf;

/// A library machine in valve mode with its pulsation table (as built from
/// its own parameters) and unit setting-piston force scale.
fn valve_machine(file: &str) -> Machine {
    let repo = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let text = std::fs::read_to_string(repo.join("machines").join(file)).unwrap();
    let desc = Description::parse(&text).unwrap();
    let mut mm = MachineModel::new(&desc, Some(&repo.join("machines/resources"))).unwrap();
    mm.exit_initialization(&mut VecLogger::default()).unwrap();
    let mut m = mm.machine().unwrap().clone();
    m.valve_mode = true;
    m.pulsation = PulsationMode::Table;
    m.scale[0] = 1.0;
    m
}

/// Powers [W] at a state, each booked once: what enters the machine and
/// where it goes.
#[derive(Default, Clone, Copy)]
struct Powers {
    shaft: f64,
    ports: f64,
    /// Port-B pressure's work on the setting pistons' system-pressure faces,
    /// whose swept volume port B does not supply yet (`Machine::ports`).
    system_faces: f64,
    control_edges: f64,
    port_losses: f64,
    edge_losses: f64,
    chamber_leakage: f64,
    swivel_friction: f64,
    compression: f64,
    /// Not in the balance: |work| of the pulsation torque and of the shaft's
    /// inertia reaction, to show the balance would see them missing.
    pulsation_work: f64,
    shaft_inertia_work: f64,
}

impl Powers {
    fn to_array(self) -> [f64; 11] {
        [
            self.shaft,
            self.ports,
            self.system_faces,
            self.control_edges,
            self.port_losses,
            self.edge_losses,
            self.chamber_leakage,
            self.swivel_friction,
            self.compression,
            self.pulsation_work,
            self.shaft_inertia_work,
        ]
    }
}

/// The machine's state derivative and the powers at `y`, with the Coulomb
/// friction's direction taken from the swivel's velocity.
fn evaluate(m: &Machine, inp: &Inputs, y: &State) -> (State, Powers) {
    let dir = if y[IV] < 0.0 { -1.0 } else { 1.0 };
    let mode = SwivelMode::Free { dir };
    let piece = Piece {
        m,
        inp,
        mode,
        rtol: 1e-9,
        lever: None,
    };
    let mut dy = [0.0; crate::sim::NMAX];
    piece.rhs(y, &mut dy);
    let (beta, dbeta) = (y[IB], y[IV]);
    let p_state = [y[IP], y[IP + 1]];
    let f = m.forces(inp, beta, dbeta, y[IPHI], p_state);
    let (t_fric, _) = reactions(mode, f.active(), dbeta, &m.friction_at(inp, beta, &f));
    let r = m.ports(inp, (beta, dbeta, dy[IV], y[IPHI]), &f);
    let mut p = Powers {
        shaft: r.torque * inp.w,
        ports: inp.pa * r.q_a + inp.pb * r.q_b + inp.pcase * r.q_case,
        system_faces: m.bias.at(inp.pa, inp.pb) * m.system_face_rate(&f, dbeta),
        control_edges: inp.p_sup * f.q_sup - inp.p_tank * f.q_tank,
        port_losses: r.loss_total(),
        swivel_friction: -t_fric * dbeta,
        pulsation_work: (f.t_pulsation * dbeta).abs(),
        shaft_inertia_work: ((r.torque - m.steady_ports(inp, beta).torque) * inp.w).abs(),
        ..Powers::default()
    };
    for (c, ch) in m.chambers.iter().enumerate() {
        let pc = f.p_ch[c];
        let orifice = |a, dp| orifice_flow(a, dp, m.cd, m.rho, m.dp_t);
        let qs = orifice(inp.a_p[c], inp.p_sup - pc);
        let qt = orifice(inp.a_t[c], pc - inp.p_tank);
        p.edge_losses += (inp.p_sup - pc) * qs + (pc - inp.p_tank) * qt;
        p.chamber_leakage += (pc - inp.pcase) * f.q_leak[c];
        let sp = &m.pistons[ch.piston];
        let dv = sp.a_control * f.pistons[ch.piston].dx * dbeta;
        p.compression += pc * (qs - qt - f.q_leak[c] - dv);
    }
    (dy, p)
}

/// Kinetic energy of the swivel, the setting pistons and the pumping
/// pistons plus the servo spring's energy [J], from positions and
/// velocities alone.
fn stored_energy(m: &Machine, inp: &Inputs, y: &State) -> f64 {
    let (beta, dbeta) = (y[IB], y[IV]);
    let mut e = 0.5 * m.j_swivel * dbeta * dbeta;
    for sp in &m.pistons {
        let v = sp.mechanism.kinematics(beta).dx * dbeta;
        e += 0.5 * sp.mass * v * v;
    }
    e += m.scale[2] * m.group.kinetic_energy(beta, dbeta, y[IPHI], inp.w);
    if let Some(s) = &m.spring {
        let compression = (s.free_length - s.length(s.mechanism.kinematics(beta).x)).max(0.0);
        e += 0.5 * m.scale[1] * s.k * compression * compression;
    }
    e
}

/// One RK4 step of the machine's state and the eight power integrals.
fn rk4(m: &Machine, inp: &Inputs, y: &mut State, acc: &mut [f64; 11], h: f64) {
    let n = 3 + m.chambers.len();
    let stage = |y0: &State, k: &State, c: f64| {
        let mut s = *y0;
        for i in 0..n {
            s[i] += c * k[i];
        }
        s
    };
    let (k1, p1) = evaluate(m, inp, y);
    let (k2, p2) = evaluate(m, inp, &stage(y, &k1, 0.5 * h));
    let (k3, p3) = evaluate(m, inp, &stage(y, &k2, 0.5 * h));
    let (k4, p4) = evaluate(m, inp, &stage(y, &k3, h));
    for i in 0..n {
        y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    let (p1, p2, p3, p4) = (p1.to_array(), p2.to_array(), p3.to_array(), p4.to_array());
    for j in 0..11 {
        acc[j] += h / 6.0 * (p1[j] + 2.0 * p2[j] + 2.0 * p3[j] + p4[j]);
    }
}

/// Destroke through the P edge(s), then stroke back through the T edge(s),
/// from `beta0` at rest; returns the relative residual of the balance and
/// the swivel's range [rad].
fn cycle(m: &Machine, mut inp: Inputs, beta0: f64, p0: f64, t_half: f64) -> (f64, f64, f64) {
    let mut y = [0.0; crate::sim::NMAX];
    y[IB] = beta0;
    y[IPHI] = 0.3;
    for c in 0..m.chambers.len() {
        y[IP + c] = p0;
    }
    let e0 = stored_energy(m, &inp, &y);
    let mut acc = [0.0; 11];
    let mut scale = 0.0;
    let (mut lo, mut hi) = (beta0, beta0);
    let h = 2e-7;
    let steps = (t_half / h).round() as usize;
    for phase in 0..2 {
        for c in 0..m.chambers.len() {
            let a = 2e-6;
            (inp.a_p[c], inp.a_t[c]) = if phase == 0 { (a, 0.0) } else { (0.0, a) };
        }
        for _ in 0..steps {
            let before = acc;
            rk4(m, &inp, &mut y, &mut acc, h);
            scale += acc[..9]
                .iter()
                .zip(before)
                .map(|(a, b)| (a - b).abs())
                .sum::<f64>();
            lo = lo.min(y[IB]);
            hi = hi.max(y[IB]);
        }
    }
    let [shaft, ports, faces, edges, port_loss, edge_loss, leak, fric, comp, puls, inertia] = acc;
    let stored = stored_energy(m, &inp, &y) - e0;
    let residual =
        shaft + ports + faces + edges - (port_loss + edge_loss + leak + fric + comp + stored);
    println!(
        "{:>14}: shaft {shaft:.4e} J, ports {ports:.4e} J, system-pressure faces {faces:.3e} J, edges {edges:.4e} J; losses {:.4e} J, friction {fric:.4e} J, compression {comp:.4e} J, stored {stored:.4e} J; residual {:.2e} of {scale:.3e} J; |work| of the pulsation torque {puls:.3e} J, of the shaft's inertia reaction {inertia:.3e} J",
        m.group.kind(),
        port_loss + edge_loss + leak,
        residual / scale,
    );
    assert!(
        puls > 1e-4 * scale,
        "the pulsation torque must do work the balance would miss"
    );
    (residual / scale, lo, hi)
}

fn inputs(w: f64, pa: f64, pb: f64) -> Inputs {
    Inputs {
        w,
        pa,
        pb,
        pcase: 1.5e5,
        p_sup: pa.max(pb),
        p_tank: 1e5,
        ..Inputs::default()
    }
}

#[test]
fn energy_balance_closes_over_a_stroke_and_destroke_cycle() {
    let deg = std::f64::consts::PI / 180.0;
    // (machine, inputs, start angle, chamber start pressure, half-cycle)
    let cases = [
        (
            "pvplus_360.json",
            inputs(157.0, 1e5, 200e5),
            14.0,
            30e5,
            0.03,
        ),
        (
            "pvplus_360.json",
            inputs(157.0, 200e5, 1e5),
            14.0,
            30e5,
            0.03,
        ),
        ("c24_195.json", inputs(157.0, 1e5, 200e5), 20.0, 30e5, 0.03),
    ];
    for (file, inp, beta0, p0, t_half) in cases {
        let m = valve_machine(file);
        let (res, lo, hi) = cycle(&m, inp, beta0 * deg, p0, t_half);
        assert!(
            lo > m.beta_min && hi < m.beta_max && hi - lo > 2.0 * deg,
            "{file}: the cycle must swing the swivel freely between the stops: {:.3} .. {:.3} deg",
            lo / deg,
            hi / deg
        );
        assert!(res.abs() < 1e-9, "{file}: energy residual {res:.2e}");
    }
}
