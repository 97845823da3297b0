//! What crosses the boundary between the machine and its controllers inside
//! a unit FMU: the machine outputs a controller may read, the machine inputs
//! a controller may set, by their variable names.

use crate::model::machine::Inputs;
use crate::sim::coupled::{CoupledFlows, MachineView};

/// A machine output a part inside a unit can read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MachineSignal {
    SwivelAngle,
    SwivelVelocity,
    /// Setting chamber pressure (A: 0, B: 1) [Pa].
    ChamberPressure(usize),
    /// Setting piston travel (A: 0, B: 1) [m].
    PistonPosition(usize),
    QA,
    QB,
    QCase,
    ShaftTorque,
    QSupply,
    QTank,
}

/// The readable machine outputs by name.
const SIGNALS: &[(&str, MachineSignal)] = &[
    ("swivel_angle", MachineSignal::SwivelAngle),
    ("swivel_velocity", MachineSignal::SwivelVelocity),
    ("chamber_A.pressure", MachineSignal::ChamberPressure(0)),
    ("chamber_B.pressure", MachineSignal::ChamberPressure(1)),
    (
        "setting_piston_A.position",
        MachineSignal::PistonPosition(0),
    ),
    (
        "setting_piston_B.position",
        MachineSignal::PistonPosition(1),
    ),
    ("Q_A", MachineSignal::QA),
    ("Q_B", MachineSignal::QB),
    ("Q_case", MachineSignal::QCase),
    ("shaft_torque", MachineSignal::ShaftTorque),
    ("valve.Q_supply", MachineSignal::QSupply),
    ("valve.Q_tank", MachineSignal::QTank),
];

impl MachineSignal {
    /// The signal a machine output name stands for.
    pub fn of_name(name: &str) -> Option<MachineSignal> {
        SIGNALS.iter().find(|(n, _)| *n == name).map(|(_, s)| *s)
    }

    /// Names a part may read, for error messages.
    pub fn names() -> String {
        SIGNALS
            .iter()
            .map(|(n, _)| *n)
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// A function of the machine's states alone: known before the machine's
    /// inputs are (what a controller feeding the machine may read).
    pub fn state_only(self) -> bool {
        matches!(
            self,
            MachineSignal::SwivelAngle
                | MachineSignal::SwivelVelocity
                | MachineSignal::ChamberPressure(_)
        )
    }

    /// The value from the machine's view (state-only signals); None for the
    /// others.
    pub fn from_view(self, v: &MachineView) -> Option<f64> {
        match self {
            MachineSignal::SwivelAngle => Some(v.beta),
            MachineSignal::SwivelVelocity => Some(v.dbeta),
            MachineSignal::ChamberPressure(c) => Some(v.p_chamber[c]),
            _ => None,
        }
    }

    /// The value from the machine's flows at a state.
    pub fn from_flows(self, f: &CoupledFlows) -> f64 {
        match self {
            MachineSignal::PistonPosition(c) => f.x_setting[c],
            MachineSignal::QA => f.ports.q_a,
            MachineSignal::QB => f.ports.q_b,
            MachineSignal::QCase => f.ports.q_case,
            MachineSignal::ShaftTorque => f.ports.torque,
            MachineSignal::QSupply => f.q_supply,
            MachineSignal::QTank => f.q_tank,
            s => s.from_view(&f.view).unwrap_or(0.0),
        }
    }
}

/// A machine input a part inside a unit can set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MachineInput(usize);

/// The machine's inputs by name, in the order of [`MachineInput::field`].
const INPUTS: &[&str] = &[
    "shaft_speed",
    "p_A",
    "p_B",
    "p_case",
    "chamber_A.p_measured",
    "chamber_B.p_measured",
    "valve.area_PA",
    "valve.area_PB",
    "valve.area_AT",
    "valve.area_BT",
    "valve.p_supply",
    "valve.p_tank",
];

impl MachineInput {
    pub fn of_name(name: &str) -> Option<MachineInput> {
        INPUTS.iter().position(|n| *n == name).map(MachineInput)
    }

    /// The field of [`Inputs`] this input is.
    pub fn field(self, inp: &mut Inputs) -> &mut f64 {
        match self.0 {
            0 => &mut inp.w,
            1 => &mut inp.pa,
            2 => &mut inp.pb,
            3 => &mut inp.pcase,
            4 => &mut inp.p_meas[0],
            5 => &mut inp.p_meas[1],
            6 => &mut inp.a_p[0],
            7 => &mut inp.a_p[1],
            8 => &mut inp.a_t[0],
            9 => &mut inp.a_t[1],
            10 => &mut inp.p_sup,
            _ => &mut inp.p_tank,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every name maps to a distinct field of `Inputs` (checked by writing
    /// a distinct value through each and reading the struct back).
    #[test]
    fn every_machine_input_name_sets_its_own_field() {
        let mut inp = Inputs::default();
        for (k, n) in INPUTS.iter().enumerate() {
            *MachineInput::of_name(n).unwrap().field(&mut inp) = k as f64 + 1.0;
        }
        let mut got = vec![
            inp.w,
            inp.pa,
            inp.pb,
            inp.pcase,
            inp.p_meas[0],
            inp.p_meas[1],
            inp.a_p[0],
            inp.a_p[1],
            inp.a_t[0],
            inp.a_t[1],
            inp.p_sup,
            inp.p_tank,
        ];
        got.sort_by(f64::total_cmp);
        assert_eq!(got, (1..=12).map(f64::from).collect::<Vec<_>>());
    }
}
