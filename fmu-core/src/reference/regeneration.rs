//! Study `regeneration`: a PVplus 360 under its MMC charges an accumulator
//! that drives a C24 motor (D1FB valve and angle controller) on a flywheel;
//! the set point takes the C24 over centre and the flywheel's energy flows
//! back into the accumulator.

use std::path::Path;

use crate::components::accumulator::Accumulator;
use crate::components::mmc::Mmc;
use crate::components::prime_mover::PrimeMover;
use crate::components::rotary_load::RotaryLoad;
use crate::components::Component;
use crate::fmu::machine::MachineModel;
use crate::model::machine::Inputs;
use crate::reference::c24::{d1fb_controls, C24Circuit};
use crate::reference::study::{get, view_of, Row, Run, Study};
use crate::sim::coupled::{Circuit, CoupledFlows, MachineView};
use crate::slave::{NullLogger, SimModel};

/// Variables the regeneration study's reference records: the study's names
/// (as `scripts/regeneration.py` reads them), then the reference's exact
/// energy integrals (`ref.*`, integrated as states of the solver).
pub const REGEN_RECORD: &[&str] = &[
    "acc.pressure",
    "acc.energy.stored",
    "fly.speed",
    "fly.energy.stored",
    "fly.power.loss",
    "motor.swivel_angle",
    "motor.Q_A",
    "motor.Q_B",
    "motor.Q_case",
    "motor.shaft_torque",
    "motor.power.loss",
    "motor.power.swivel",
    "motor.valve.Q_supply",
    "motor.valve.Q_tank",
    "motor.chamber_A.pressure",
    "motor.chamber_B.pressure",
    "pump.Q_A",
    "pump.Q_B",
    "pump.Q_case",
    "pump.power.loss",
    "pump.power.swivel",
    "pump.valve.Q_supply",
    "pump.valve.Q_tank",
    "pump.swivel_angle",
    "pm.energy.delivered",
    "ctl.command",
    "ref.energy.machine_loss",
    "ref.energy.setting_circuits",
    "ref.energy.tank",
    "ref.energy.flywheel_loss",
];

/// The connections the regeneration reference implements.
const REGEN_CONNECTIONS: &[&str] = &[
    "pm.speed -> pump.shaft_speed",
    "pump.shaft_torque -> pm.torque_load",
    "acc.pressure -> pump.p_B",
    "acc.pressure -> pump.valve.p_supply",
    "pump.Q_B -> acc.Q_out_1",
    "pump.valve.Q_supply -> acc.Q_out_2",
    "acc.pressure -> mmc.p_sys",
    "pump.chamber_A.pressure -> mmc.p_A",
    "mmc.valve.area_PA -> pump.valve.area_PA",
    "mmc.valve.area_AT -> pump.valve.area_AT",
    "acc.pressure -> motor.p_A",
    "motor.Q_A -> acc.Q_out_3",
    "acc.pressure -> motor.valve.p_supply",
    "motor.valve.Q_supply -> acc.Q_out_4",
    "acc.pressure -> valve.p_P",
    "motor.chamber_A.pressure -> valve.p_A",
    "motor.chamber_B.pressure -> valve.p_B",
    "valve.valve.area_PA -> motor.valve.area_PA",
    "valve.valve.area_AT -> motor.valve.area_AT",
    "valve.valve.area_PB -> motor.valve.area_PB",
    "valve.valve.area_BT -> motor.valve.area_BT",
    "motor.swivel_angle -> ctl.angle",
    "ctl.command -> valve.command",
    "fly.speed -> motor.shaft_speed",
    "motor.shaft_torque -> fly.torque_load",
];

/// Circuit states of [`RegenerationCircuit`]: accumulator pressure, MMC
/// spool (2), D1FB spool (2), angle controller (2), flywheel speed, prime
/// mover (speed, energy delivered), then the energy integrals.
const RX_ACC: usize = 0;
const RX_MMC: usize = 1;
const RX_D1FB: usize = 3;
const RX_FLY: usize = 7;
const RX_PM: usize = 8;
const RX_ENERGY: usize = 10;
/// Energy integrals: machine friction and leakage, setting circuits, power
/// into the tank, flywheel bearing [J].
const N_ENERGY: usize = 4;

/// PVplus 360 + MMC (machine 0) and C24 + D1FB + angle controller
/// (machine 1) on one accumulator, with the prime mover and the flywheel.
pub struct RegenerationCircuit {
    pub mmc: Mmc,
    pub mmc_p_ref: f64,
    pub mmc_p_tank: f64,
    pub acc: Accumulator,
    /// The C24's D1FB and angle controller (its `p_supply` unused: the
    /// valve is fed from the accumulator).
    pub c24: C24Circuit,
    pub fly: RotaryLoad,
    pub pm: PrimeMover,
    pub pm_speed_set: f64,
    /// Pressure the setting circuits and the machines return to [Pa].
    pub p_tank: f64,
}

impl RegenerationCircuit {
    fn p_acc(&self, x: &[f64]) -> f64 {
        self.acc.port.pressure(x[RX_ACC])
    }

    fn mmc_inputs(&self, p: f64, p_chamber: f64) -> [f64; 4] {
        [p, self.mmc_p_ref, self.mmc_p_tank, p_chamber]
    }
}

impl Circuit for RegenerationCircuit {
    fn dim(&self) -> usize {
        RX_ENERGY + N_ENERGY
    }

    fn machine_inputs(&self, k: usize, base: &Inputs, x: &[f64], v: &[MachineView]) -> Inputs {
        let p = self.p_acc(x);
        let mut inp = *base;
        inp.p_sup = p;
        if k == 0 {
            let mut y = [0.0; Mmc::N_OUTPUTS];
            self.mmc.outputs_at(
                &self.mmc_inputs(p, v[0].p_chamber[0]),
                &x[RX_MMC..RX_MMC + 2],
                &mut y,
            );
            inp.w = x[RX_PM];
            inp.pb = p;
            inp.a_p[0] = y[0];
            inp.a_t[0] = y[1];
        } else {
            inp.w = x[RX_FLY];
            inp.pa = p;
            self.c24
                .set_areas(&mut inp, p, &x[RX_D1FB..RX_D1FB + 4], &v[1]);
        }
        inp
    }

    fn rhs(&self, x: &[f64], f: &[CoupledFlows], dx: &mut [f64]) {
        let p = self.p_acc(x);
        let (pump, motor) = (&f[0], &f[1]);
        let u_acc = [
            0.0,
            0.0,
            pump.ports.q_b,
            pump.q_supply,
            motor.ports.q_a,
            motor.q_supply,
        ];
        self.acc
            .rhs(&u_acc, &x[RX_ACC..RX_ACC + 1], &mut dx[RX_ACC..RX_ACC + 1]);
        self.mmc.rhs(
            &self.mmc_inputs(p, pump.view.p_chamber[0]),
            &x[RX_MMC..RX_MMC + 2],
            &mut dx[RX_MMC..RX_MMC + 2],
        );
        self.c24.spool_rhs(
            p,
            &x[RX_D1FB..RX_D1FB + 4],
            &motor.view,
            &mut dx[RX_D1FB..RX_D1FB + 4],
        );
        let u_fly = [0.0, motor.ports.torque];
        self.fly
            .rhs(&u_fly, &x[RX_FLY..RX_FLY + 1], &mut dx[RX_FLY..RX_FLY + 1]);
        self.pm.rhs(
            &[self.pm_speed_set, pump.ports.torque],
            &x[RX_PM..RX_PM + 2],
            &mut dx[RX_PM..RX_PM + 2],
        );
        // exact energy integrals, as scripts/regeneration.py books them
        let mut y_fly = [0.0; 5];
        self.fly
            .outputs_at(&u_fly, &x[RX_FLY..RX_FLY + 1], &mut y_fly);
        let pt = self.p_tank;
        let q_tank = -(pump.ports.q_a + pump.ports.q_case) - (motor.ports.q_b + motor.ports.q_case)
            + pump.q_tank
            + motor.q_tank;
        let e = &mut dx[RX_ENERGY..RX_ENERGY + N_ENERGY];
        e[0] = pump.ports.loss_total() + motor.ports.loss_total();
        // the setting circuits take the control edges' power and what the
        // swivels take from the shafts and ports (`power.swivel`)
        e[1] = p * (pump.q_supply + motor.q_supply) - pt * (pump.q_tank + motor.q_tank)
            + pump.power_swivel
            + motor.power_swivel;
        e[2] = pt * q_tank;
        e[3] = y_fly[2];
    }

    fn atol(&self, i: usize, rtol: f64) -> f64 {
        rtol * match i {
            RX_ACC => 1e5,
            RX_MMC | 2 => self.mmc.state_scale(i - RX_MMC),
            3..=6 => self.c24.spool_atol(i - RX_D1FB, 1.0),
            RX_FLY => self.fly.state_scale(0),
            8 | 9 => self.pm.state_scale(i - RX_PM),
            _ => 1e3,
        }
    }
}

/// A row of [`REGEN_RECORD`] at time `t`.
fn record(ms: &[&mut MachineModel], c: &RegenerationCircuit, x: &[f64], t: f64) -> Row {
    let (pump, motor) = (&*ms[0], &*ms[1]);
    let p = c.p_acc(x);
    let mut y_acc = [0.0; 6];
    c.acc
        .outputs_at(&[0.0; 6], &x[RX_ACC..RX_ACC + 1], &mut y_acc);
    let u_fly = [0.0, get(motor, "shaft_torque")];
    let mut y_fly = [0.0; 5];
    c.fly.outputs_at(&u_fly, &x[RX_FLY..RX_FLY + 1], &mut y_fly);
    let view = view_of(motor);
    let mut row = vec![t, p, y_acc[2], x[RX_FLY], y_fly[1], y_fly[2]];
    for n in [
        "swivel_angle",
        "Q_A",
        "Q_B",
        "Q_case",
        "shaft_torque",
        "power.loss",
        "power.swivel",
        "valve.Q_supply",
        "valve.Q_tank",
        "chamber_A.pressure",
        "chamber_B.pressure",
    ] {
        row.push(get(motor, n));
    }
    for n in [
        "Q_A",
        "Q_B",
        "Q_case",
        "power.loss",
        "power.swivel",
        "valve.Q_supply",
        "valve.Q_tank",
        "swivel_angle",
    ] {
        row.push(get(pump, n));
    }
    row.push(x[RX_PM + 1]);
    row.push(c.c24.command(&x[RX_D1FB..RX_D1FB + 4], &view));
    row.extend_from_slice(&x[RX_ENERGY..RX_ENERGY + N_ENERGY]);
    row
}

/// The machine instance `inst` with the inputs the circuit sets at the
/// start, initialized.
fn machine_at(
    st: &Study,
    inst: &str,
    set: &[(&str, f64)],
    rtol: f64,
) -> Result<MachineModel, String> {
    let mut m = st.machine(inst, rtol)?;
    st.set_inputs(&mut m, set)?;
    m.exit_initialization(&mut NullLogger).map_err(|e| e.0)?;
    Ok(m)
}

/// Monolithic run of the study `regeneration`: samples of
/// [`REGEN_RECORD`] every `dt` seconds up to `stop` (default 5 s): both
/// machines, the accumulator, the controllers, the flywheel and the prime
/// mover in one solver, with each machine's swivel events located.
pub fn regeneration(
    root: &Path,
    dt: f64,
    stop: Option<f64>,
    rtol: f64,
) -> Result<Vec<Row>, String> {
    let st = Study::load(root, "regeneration", REGEN_CONNECTIONS)?;
    let (acc, x_acc) = st.component::<Accumulator>("acc", &[], rtol)?;
    let p0 = x_acc[0];
    let (pm, x_pm) = st.component::<PrimeMover>("pm", &[], rtol)?;
    let (fly, x_fly) = st.component::<RotaryLoad>("fly", &[], rtol)?;
    // the machines' inputs the circuit sets, at the start
    let pump_in = [
        ("p_B", p0),
        ("valve.p_supply", p0),
        ("shaft_speed", x_pm[0]),
    ];
    let mut pump = machine_at(&st, "pump", &pump_in, rtol)?;
    let motor_in = [
        ("p_A", p0),
        ("valve.p_supply", p0),
        ("shaft_speed", x_fly[0]),
    ];
    let mut motor = machine_at(&st, "motor", &motor_in, rtol)?;
    let (mmc, x_mmc) = st.component::<Mmc>(
        "mmc",
        &[("p_sys", p0), ("p_A", get(&pump, "chamber_A.pressure"))],
        rtol,
    )?;
    let signal = st.signal("angle_set");
    let (c24, x_c24) = d1fb_controls(&st, &motor, p0, &signal, rtol)?;
    let mut c = RegenerationCircuit {
        mmc,
        mmc_p_ref: st.value("mmc", "p_ref")?,
        mmc_p_tank: st.value("mmc", "p_tank")?,
        acc,
        c24,
        fly,
        pm,
        pm_speed_set: st.value("pm", "speed_set")?,
        p_tank: st.value("valve", "p_T")?,
    };
    let mut x = vec![0.0; c.dim()];
    x[RX_ACC] = p0;
    x[RX_MMC..RX_MMC + 2].copy_from_slice(&x_mmc[..2]);
    x[RX_D1FB..RX_D1FB + 4].copy_from_slice(&x_c24);
    x[RX_FLY] = x_fly[0];
    x[RX_PM..RX_PM + 2].copy_from_slice(&x_pm[..2]);
    let run = Run {
        dt,
        stop: stop.unwrap_or(5.0),
        rtol,
        signal: &signal,
    };
    run.march(
        &mut [&mut pump, &mut motor],
        &mut c,
        &mut x,
        |c, v| c.c24.angle_set = v,
        record,
    )
}
