//! Study `c24_over_centre`: the C24 motor under its D1FB valve and angle
//! controller, swung over centre by a set-point step.

use std::path::Path;

use crate::components::angle_controller::AngleController;
use crate::components::d1fb::D1fb;
use crate::components::Component;
use crate::fmu::machine::MachineModel;
use crate::model::machine::Inputs;
use crate::reference::study::{get, signal_at, view_of, Row, Run, Study};
use crate::sim::coupled::{Circuit, CoupledFlows, MachineView};
use crate::slave::{NullLogger, SimModel};

/// Variables the C24 study's reference records (the study's names).
pub const C24_RECORD: &[&str] = &[
    "c24.swivel_angle",
    "c24.Q_A",
    "c24.shaft_torque",
    "c24.chamber_A.pressure",
    "c24.chamber_B.pressure",
    "ctl.command",
];

/// The connections the C24 reference implements.
const C24_CONNECTIONS: &[&str] = &[
    "c24.swivel_angle -> ctl.angle",
    "ctl.command -> valve.command",
    "c24.chamber_A.pressure -> valve.p_A",
    "c24.chamber_B.pressure -> valve.p_B",
    "valve.valve.area_PA -> c24.valve.area_PA",
    "valve.valve.area_AT -> c24.valve.area_AT",
    "valve.valve.area_PB -> c24.valve.area_PB",
    "valve.valve.area_BT -> c24.valve.area_BT",
];

/// C24 + D1FB + angle controller as one circuit: states `[D1FB spool
/// position, velocity, controller integral, controller measurement filter]`.
pub struct C24Circuit {
    pub valve: D1fb,
    pub ctl: AngleController,
    pub p_supply: f64,
    pub p_tank: f64,
    /// Angle set point, held over a call [rad].
    pub angle_set: f64,
}

impl C24Circuit {
    pub(super) fn command(&self, x: &[f64], m: &MachineView) -> f64 {
        let mut y = [0.0; 4];
        self.ctl
            .outputs_at(&[self.angle_set, m.beta], &x[2..4], &mut y);
        y[0]
    }

    fn valve_inputs(&self, command: f64, p_supply: f64, m: &MachineView) -> [f64; 5] {
        [
            command,
            p_supply,
            self.p_tank,
            m.p_chamber[0],
            m.p_chamber[1],
        ]
    }
}

impl Circuit for C24Circuit {
    fn dim(&self) -> usize {
        D1fb::n_states() + AngleController::n_states()
    }

    fn machine_inputs(&self, _k: usize, base: &Inputs, x: &[f64], v: &[MachineView]) -> Inputs {
        let m = &v[0];
        let mut inp = *base;
        self.set_areas(&mut inp, self.p_supply, x, m);
        inp
    }

    fn rhs(&self, x: &[f64], f: &[CoupledFlows], dx: &mut [f64]) {
        let m = &f[0];
        self.spool_rhs(self.p_supply, x, &m.view, dx);
    }

    fn atol(&self, i: usize, rtol: f64) -> f64 {
        self.spool_atol(i, rtol)
    }
}

impl C24Circuit {
    /// The D1FB's edge areas into the machine's inputs, at supply pressure
    /// `p_supply` and states `x` (spool, controller).
    pub(super) fn set_areas(&self, inp: &mut Inputs, p_supply: f64, x: &[f64], m: &MachineView) {
        let u = self.valve_inputs(self.command(x, m), p_supply, m);
        let mut y = [0.0; 12];
        self.valve.outputs_at(&u, &x[0..2], &mut y);
        inp.a_p = [y[0], y[2]];
        inp.a_t = [y[1], y[3]];
    }

    /// Derivatives of the spool and controller states.
    pub(super) fn spool_rhs(&self, p_supply: f64, x: &[f64], m: &MachineView, dx: &mut [f64]) {
        let u = self.valve_inputs(self.command(x, m), p_supply, m);
        self.valve.rhs(&u, &x[0..2], &mut dx[0..2]);
        self.ctl
            .rhs(&[self.angle_set, m.beta], &x[2..4], &mut dx[2..4]);
    }

    pub(super) fn spool_atol(&self, i: usize, rtol: f64) -> f64 {
        rtol * if i < 2 {
            self.valve.state_scale(i)
        } else {
            self.ctl.state_scale(i - 2)
        }
    }
}

/// The D1FB (`valve`) and angle controller (`ctl`) of `motor` (initialized)
/// at supply pressure `p_supply`, and their start states: the controller
/// from the set point and the angle at the start, the valve at rest at
/// the controller's start command.
pub(super) fn d1fb_controls(
    st: &Study,
    motor: &MachineModel,
    p_supply: f64,
    signal: &[[f64; 2]],
    rtol: f64,
) -> Result<(C24Circuit, [f64; 4]), String> {
    let view = view_of(motor);
    let set0 = if signal.is_empty() {
        view.beta
    } else {
        signal_at(signal, 0.0)
    };
    let (ctl, x_ctl) =
        st.component::<AngleController>("ctl", &[("angle_set", set0), ("angle", view.beta)], rtol)?;
    let (valve, _) = st.component::<D1fb>("valve", &[], rtol)?;
    let c = C24Circuit {
        valve,
        ctl,
        p_supply,
        p_tank: st.value("valve", "p_T")?,
        angle_set: set0,
    };
    let cmd0 = c.command(&[0.0, 0.0, x_ctl[0], x_ctl[1]], &view);
    let x0 = [c.valve.target(cmd0), 0.0, x_ctl[0], x_ctl[1]];
    Ok((c, x0))
}

/// Monolithic run of the study `c24_over_centre`: samples of
/// [`C24_RECORD`] every `dt` seconds up to `stop` (default 0.8 s).
pub fn c24_over_centre(
    root: &Path,
    dt: f64,
    stop: Option<f64>,
    rtol: f64,
) -> Result<Vec<Row>, String> {
    let st = Study::load(root, "c24_over_centre", C24_CONNECTIONS)?;
    let mut c24 = st.machine("c24", rtol)?;
    c24.exit_initialization(&mut NullLogger).map_err(|e| e.0)?;
    let p_supply = st.value("valve", "p_P")?;
    let signal = st.signal("angle_set");
    let (mut c, x0) = d1fb_controls(&st, &c24, p_supply, &signal, rtol)?;
    let mut x = x0.to_vec();
    let rec = |ms: &[&mut MachineModel], c: &C24Circuit, x: &[f64], t: f64| -> Row {
        let m = &*ms[0];
        let view = view_of(m);
        vec![
            t,
            view.beta,
            get(m, "Q_A"),
            get(m, "shaft_torque"),
            view.p_chamber[0],
            view.p_chamber[1],
            c.command(x, &view),
        ]
    };
    let run = Run {
        dt,
        stop: stop.unwrap_or(0.8),
        rtol,
        signal: &signal,
    };
    run.march(&mut [&mut c24], &mut c, &mut x, |c, v| c.angle_set = v, rec)
}
