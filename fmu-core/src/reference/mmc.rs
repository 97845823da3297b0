//! Study `mmc_load_steps`: the PVplus 360 under its MMC pressure
//! controller feeding a line volume and a load orifice whose area steps.

use std::path::Path;

use crate::components::mmc::Mmc;
use crate::components::orifice::Orifice;
use crate::components::volume::{Volume, PORTS};
use crate::components::Component;
use crate::fmu::machine::MachineModel;
use crate::model::machine::Inputs;
use crate::reference::study::{Row, Run, Study};
use crate::sim::coupled::{Circuit, CoupledFlows, MachineView};
use crate::slave::{NullLogger, SimModel};

/// Variables the MMC study's reference records (the study's names).
pub const MMC_RECORD: &[&str] = &[
    "line.pressure",
    "pump.swivel_angle",
    "pump.Q_B",
    "load.Q",
    "mmc.spool.position",
    "pump.chamber_A.pressure",
    "pump.valve.Q_supply",
];

/// The connections the MMC reference implements.
pub(super) const MMC_CONNECTIONS: &[&str] = &[
    "line.pressure -> pump.p_B",
    "line.pressure -> pump.valve.p_supply",
    "pump.Q_B -> line.Q_out_1",
    "load.Q -> line.Q_out_2",
    "pump.valve.Q_supply -> line.Q_out_3",
    "line.pressure -> load.p_1",
    "line.pressure -> mmc.p_sys",
    "pump.chamber_A.pressure -> mmc.p_A",
    "mmc.valve.area_PA -> pump.valve.area_PA",
    "mmc.valve.area_AT -> pump.valve.area_AT",
];

/// PVplus 360 + MMC + line volume + load orifice as one circuit: states
/// `[line pressure, MMC spool position, MMC spool velocity]`.
pub struct MmcCircuit {
    pub mmc: Mmc,
    pub volume: Volume,
    pub orifice: Orifice,
    pub p_ref: f64,
    pub p_tank: f64,
    /// Load orifice area, held over a call [m2].
    pub area: f64,
}

impl MmcCircuit {
    fn mmc_inputs(&self, p_line: f64, p_chamber: f64) -> [f64; 4] {
        [p_line, self.p_ref, self.p_tank, p_chamber]
    }
}

impl Circuit for MmcCircuit {
    fn dim(&self) -> usize {
        1 + Mmc::n_states()
    }

    fn machine_inputs(&self, _k: usize, base: &Inputs, x: &[f64], v: &[MachineView]) -> Inputs {
        let m = &v[0];
        let p = self.volume.pressure(x[0]);
        let mut y = [0.0; Mmc::N_OUTPUTS];
        self.mmc
            .outputs_at(&self.mmc_inputs(p, m.p_chamber[0]), &x[1..3], &mut y);
        let mut inp = *base;
        inp.pb = p;
        inp.p_sup = p;
        inp.a_p[0] = y[0];
        inp.a_t[0] = y[1];
        inp
    }

    fn rhs(&self, x: &[f64], f: &[CoupledFlows], dx: &mut [f64]) {
        let m = &f[0];
        let p = self.volume.pressure(x[0]);
        let q_load = self.orifice.flow(self.area, p, self.p_tank);
        let mut u = [0.0; 2 * PORTS];
        u[PORTS] = m.ports.q_b;
        u[PORTS + 1] = q_load;
        u[PORTS + 2] = m.q_supply;
        self.volume.rhs(&u, &x[..1], &mut dx[..1]);
        self.mmc.rhs(
            &self.mmc_inputs(p, m.view.p_chamber[0]),
            &x[1..3],
            &mut dx[1..3],
        );
    }

    fn atol(&self, i: usize, rtol: f64) -> f64 {
        rtol * if i == 0 {
            1e5
        } else {
            self.mmc.state_scale(i - 1)
        }
    }
}

/// Monolithic run of the study `mmc_load_steps`: samples of [`MMC_RECORD`]
/// every `dt` seconds up to `stop` (the study's stop time if `None`), relative
/// tolerance `rtol`. `root` is the workspace (studies/, machines/).
pub fn mmc_load_steps(
    root: &Path,
    dt: f64,
    stop: Option<f64>,
    rtol: f64,
) -> Result<Vec<Row>, String> {
    mmc_load_steps_with(root, dt, stop, rtol, &[])
}

/// [`mmc_load_steps`] with study parameters overridden or added by `set`
/// (`inst.var`, SI; module choices by their number), e.g.
/// `("pump.module.pulsation", 3.0)`.
pub fn mmc_load_steps_with(
    root: &Path,
    dt: f64,
    stop: Option<f64>,
    rtol: f64,
    set: &[(&str, f64)],
) -> Result<Vec<Row>, String> {
    let mut st = Study::load(root, "mmc_load_steps", MMC_CONNECTIONS)?;
    st.set(set);
    let mut pump = st.machine("pump", rtol)?;
    let (volume, x_vol) = st.component::<Volume>("line", &[], rtol)?;
    let (orifice, _) = st.component::<Orifice>("load", &[], rtol)?;
    let p0 = x_vol[0];
    let chamber0 = super::study::get(&pump, "chamber_A.p_start");
    let (mmc, x_mmc) = st.component::<Mmc>("mmc", &[("p_sys", p0), ("p_A", chamber0)], rtol)?;
    let signal = st.signal("load_area");
    let mut circuit = MmcCircuit {
        mmc,
        volume,
        orifice,
        p_ref: st.value("mmc", "p_ref")?,
        p_tank: st.value("mmc", "p_tank")?,
        area: st.value("load", "area")?,
    };
    // the pump's inputs the circuit sets, at the start
    st.set_inputs(&mut pump, &[("p_B", p0)])?;
    pump.exit_initialization(&mut NullLogger).map_err(|e| e.0)?;
    let mut x = vec![p0, x_mmc[0], x_mmc[1]];
    let rec = |ms: &[&mut MachineModel], c: &MmcCircuit, x: &[f64], t: f64| -> Row {
        let g = |n: &str| super::study::get(ms[0], n);
        vec![
            t,
            c.volume.pressure(x[0]),
            g("swivel_angle"),
            g("Q_B"),
            c.orifice.flow(c.area, c.volume.pressure(x[0]), c.p_tank),
            x[1],
            g("chamber_A.pressure"),
            g("valve.Q_supply"),
        ]
    };
    let run = Run {
        dt,
        stop: stop.unwrap_or(1.05),
        rtol,
        signal: &signal,
    };
    run.march(
        &mut [&mut pump],
        &mut circuit,
        &mut x,
        |c, v| c.area = v,
        rec,
    )
}
