//! The module catalogue: for every slot of the generic machine, the modules
//! that can fill it, their parameters, and how to build them from values.
//!
//! This is the one place a new module is registered; the machine core only
//! sees the traits (`Mechanism`, `PumpingGroup`).

use std::sync::Arc;

use crate::model::mechanism::ball_joint::BallJoint;
use crate::model::mechanism::chain_link::ChainLink;
use crate::model::mechanism::direct_piston::DirectPiston;
use crate::model::mechanism::double_spring::DoubleSpring;
use crate::model::mechanism::inclined_spring::InclinedSpring;
use crate::model::mechanism::p2_chain::{P2Chain, P2ChainParams as P2Geometry};
use crate::model::mechanism::pin_slider::PinSlider;
use crate::model::mechanism::spring_pin::SpringPin;
use crate::model::mechanism::Mechanism;
use crate::model::pumping_group::bent_axis::BentAxisGroup;
use crate::model::pumping_group::inline::InlineGroup;
use crate::model::pumping_group::PumpingGroup;
use crate::params::{declare_params, ParamSpec, Provenance};

/// A module slot: its key in `modules`, the choices (name, description), a
/// description.
pub struct Slot {
    pub key: &'static str,
    pub choices: &'static [(&'static str, &'static str)],
    pub description: &'static str,
    /// Value when the description omits the slot (None: required).
    pub default: Option<&'static str>,
}

pub const SETTING_MECHANISMS: &[(&str, &str)] = &[
    (
        "chain_link",
        "chain link to a setting piston on a straight, possibly inclined axis (PVplus)",
    ),
    (
        "p2_chain",
        "chain link to an inclined setting piston with its end stop, exact geometry (P2)",
    ),
    (
        "direct_piston",
        "setting piston pushing directly on a face of the swash plate (VP1 upper)",
    ),
    (
        "ball_joint",
        "setting piston on ball joints in 3D, head tilting in a yoke bore (C24 piston A)",
    ),
    (
        "pin_slider",
        "setting piston on a straight axis driving the yoke through a pin (V14; V12 with thetas)",
    ),
];

pub const SETTING_MECHANISMS_B: &[(&str, &str)] = &[
    ("none", "no second setting piston"),
    (
        "chain_link",
        "chain link to a setting piston on a straight, possibly inclined axis",
    ),
    (
        "p2_chain",
        "chain link to an inclined setting piston with its end stop, exact geometry",
    ),
    (
        "direct_piston",
        "setting piston pushing directly on a face of the swash plate from below (VP1 lower)",
    ),
    (
        "ball_joint",
        "setting piston on ball joints in 3D on the other side of the yoke (C24 piston B)",
    ),
    (
        "pin_slider",
        "setting piston on a straight axis driving the yoke through a pin",
    ),
];

pub const SLOTS: &[Slot] = &[
    Slot {
        key: "setting_piston_A",
        choices: SETTING_MECHANISMS,
        description: "Connection mechanism of setting piston A (fed by setting chamber A)",
        default: None,
    },
    Slot {
        key: "setting_piston_B",
        choices: SETTING_MECHANISMS_B,
        description: "Connection mechanism of setting piston B",
        default: Some("none"),
    },
    Slot {
        key: "setting_piston_B_pressure",
        choices: &[
            (
                "chamber_B",
                "setting piston B has its own setting chamber B (controller edges P->B, B->T)",
            ),
            (
                "port_B",
                "setting piston B is under system pressure (port B)",
            ),
        ],
        description: "What pressurises setting piston B",
        default: Some("chamber_B"),
    },
    Slot {
        key: "servo_spring",
        choices: &[
            ("spring_pin", "servo spring on a pin (PVplus)"),
            ("none", "no servo spring (motors)"),
            (
                "inclined_spring",
                "servo spring on an inclined axis, ball on a plate face (P2)",
            ),
            (
                "double_spring",
                "two parallel servo springs on a pin, k = k1 + k2 (VP1)",
            ),
        ],
        description: "Connection mechanism of the servo spring",
        default: None,
    },
    Slot {
        key: "pumping_group",
        choices: &[
            ("inline", "inline swash-plate pumping group, harmonic kinematics"),
            ("bent_axis", "bent-axis pumping group: piston heads on elliptical paths, exact rigid-piston kinematics"),
        ],
        description: "Pumping group kinematics",
        default: None,
    },
    Slot {
        key: "control_mode",
        choices: &[
            (
                "measured_pressure",
                "setting chamber pressures are inputs (validation against rig data)",
            ),
            (
                "valve",
                "metering-edge areas are inputs; the machine owns the chamber pressures",
            ),
        ],
        description: "How the setting chambers are driven",
        default: None,
    },
    Slot {
        key: "pulsation",
        choices: &[
            ("off", "no pressure-pulsation torque"),
            (
                "mean",
                "period mean of the pulsation table only (long duty cycles)",
            ),
            ("table", "full pulsation table at the current shaft angle"),
            (
                "pistons",
                "every displacement chamber resolved (one pressure state per piston, valve-plate openings): port flow, shaft torque and swivel moment with their ripple",
            ),
        ],
        description: "Pressure-pulsation torque",
        default: None,
    },
    Slot {
        key: "bias_pressure",
        choices: &[
            (
                "port_B",
                "the bias faces (and a setting piston under system pressure) take port B's pressure",
            ),
            (
                "higher_port",
                "a shuttle valve gives the bias faces the higher of the two port pressures, smoothly selected (motors fed at either port keep their stroke-back force)",
            ),
        ],
        description: "What pressurises the bias faces of the setting pistons",
        default: Some("port_B"),
    },
];

/// Index of a slot in [`SLOTS`].
pub fn slot_index(key: &str) -> usize {
    SLOTS.iter().position(|s| s.key == key).unwrap_or(0)
}

pub const G_SPM: &str = "setting piston mechanism";
pub const G_SPD: &str = "setting piston dimensions";
pub const G_SPRING: &str = "servo spring mechanism";
pub const G_PG: &str = "stroking piston inertial forces (pumping group)";

const DEG: f64 = std::f64::consts::PI / 180.0;

pub use crate::params::Lookup;

// The setting piston mechanisms' parameters (names after the prefix
// "setting_piston_A." or "setting_piston_B."). The mechanism's own
// geometry type of `p2_chain` is `P2Geometry` below.

declare_params! {
    /// Parameters of the `chain_link` setting piston mechanism.
    pub struct ChainLinkParams {
        rswash: "Rswash", "m", G_SPM, "Radius of the swash plate's circular cradle face about the swivel axis".range(1e-3, 1.0);
        dess: "dess", "m", G_SPM, "Horizontal distance from the cradle face end point to the chain attachment point".range(-1.0, 1.0);
        dl2s: "dl2s", "m", G_SPM, "Height of the chain attachment point above the swivel axis at zero swivel angle".range(-1.0, 1.0);
        lact: "Lact", "m", G_SPM, "Height of the setting piston axis above the swivel axis".range(-1.0, 1.0);
        lchain: "lchain", "m", G_SPM, "Length of the chain link between its pins".range(1e-3, 1.0);
        alpha: "alpha", "rad", G_SPM, "Inclination of the setting piston axis to the shaft axis (0: horizontal)".range(-60.0 * DEG, 60.0 * DEG).default(0.0, Provenance::Assumed, "horizontal setting piston");
    }
}

declare_params! {
    /// Parameters of the `p2_chain` setting piston mechanism.
    pub struct P2ChainParams {
        b1: "b1", "rad", G_SPM, "Swivel angle where Lact1 is measured (min angle)".range(-0.8, 0.8).display("deg");
        b2: "b2", "rad", G_SPM, "Swivel angle where Lact2 is measured (max angle)".range(-0.8, 0.8).display("deg");
        lact1: "Lact1", "m", G_SPM, "Height of the piston pin above the swivel axis at b1 (the thesis's linear fit only)".range(-1.0, 1.0);
        lact2: "Lact2", "m", G_SPM, "Height of the piston pin above the swivel axis at b2 (locates the inclined axis)".range(-1.0, 1.0);
        dl2s: "dl2s", "m", G_SPM, "Height of the chain attachment on the swash plate above the swivel axis at zero angle".range(-1.0, 1.0);
        dcs: "dcs", "m", G_SPM, "x of the chain attachment on the swash plate at zero angle (negative: behind the swivel axis)".range(-1.0, 1.0);
        rswash: "Rswash", "m", G_SPM, "Swash plate cradle radius (drawing only)".range(1e-3, 1.0);
        lchain: "Lchain", "m", G_SPM, "Chain link length between its pins".range(1e-3, 1.0);
        l1: "l1", "m", G_SPM, "x of the setting piston end stop".range(-1.0, 1.0);
        l2: "l2", "m", G_SPM, "Setting piston length, pin to rear face".range(1e-3, 1.0);
        alpha: "alpha", "rad", G_SPM, "Inclination of the setting piston axis to the shaft axis".range(-1.39, 1.39).display("deg");
    }
}

declare_params! {
    /// Parameters of the `direct_piston` setting piston mechanism.
    pub struct DirectPistonParams {
        lact: "lact", "m", G_SPM, "Distance from the swivel axis to the piston axis on the vertical through it".range(1e-4, 1.0);
        theta: "theta", "rad", G_SPM, "Inclination of the piston axis from the shaft axis".range(-1.39, 1.39).display("deg");
        dface: "dface", "m", G_SPM, "Signed distance from the swivel axis to the plate face the piston tip runs on".range(-1.0, 1.0);
        gamma: "gamma", "rad", G_SPM, "Angle of the plate face normal from the shaft axis at zero swivel angle".range(-1.39, 1.39).display("deg");
    }
}

declare_params! {
    /// Parameters of the `ball_joint` setting piston mechanism.
    pub struct BallJointParams {
        l1: "l1", "m", G_SPM, "Rod length from the housing ball joint centre to the piston head centre".range(1e-3, 1.0);
        l3: "l3", "m", G_SPM, "Horizontal distance from the swivel axis to the chamber axis at the ball height, at zero angle".range(-1.0, 1.0);
        l4: "l4", "m", G_SPM, "Horizontal (shaft-axis) distance from the swivel axis to the housing ball joint".range(-1.0, 1.0);
        l5: "l5", "m", G_SPM, "Vertical distance from the swivel axis to the housing ball joint".range(-1.0, 1.0);
        l6: "l6", "m", G_SPM, "Lateral distance from the swivel axis to the housing ball joint".range(-1.0, 1.0);
        l6c: "l6c", "m", G_SPM, "Lateral distance from the swivel axis to the chamber axis".range(-1.0, 1.0);
        a: "a", "m", G_SPM, "Vertical distance from the swivel axis to the closed end of the chamber at zero angle (yoke)".range(-1.0, 1.0);
        b: "b", "m", G_SPM, "Horizontal distance from the swivel axis to the closed end of the chamber at zero angle (yoke)".range(-1.0, 1.0);
        travel: TravelParams();
    }
}

declare_params! {
    /// Parameters of the `pin_slider` setting piston mechanism.
    pub struct PinSliderParams {
        lact: "lact", "m", G_SPM, "Distance from the swivel axis along the shaft axis to where the piston axis crosses it".range(-1.0, 1.0);
        thetas: "thetas", "rad", G_SPM, "Inclination of the piston axis from the normal to the shaft axis (0: V14)".range(-1.39, 1.39).display("deg");
        lpin: "lpin", "m", G_SPM, "Pin length between its joint centres".range(1e-3, 1.0);
        lyoke: "lyoke", "m", G_SPM, "Yoke joint of the pin at zero angle, along the barrel axis from the swivel axis".range(-1.0, 1.0);
        hyoke: "hyoke", "m", G_SPM, "Yoke joint of the pin at zero angle, off the barrel axis".range(-1.0, 1.0).default(0.0, Provenance::Assumed, "on the barrel axis");
        branch: "branch", "1", G_SPM, "Assembly branch of the pin: +1 pulled along the piston axis, -1 pushed".range(-1.0, 1.0);
        travel: TravelParams();
    }
}

declare_params! {
    /// Where the travel of a ball-joint or pin-slider setting piston is
    /// counted from.
    pub struct TravelParams {
        xmin: "xmin", "m", G_SPM, "Setting piston travel at its reference angle (most retracted)".range(-1.0, 1.0).default(0.0, Provenance::Assumed, "travel counted from the most retracted position");
    }
}

/// Where a setting piston acts: what its mechanism needs besides its own
/// parameters.
#[derive(Debug, Clone, Copy)]
pub struct PistonSite<'a> {
    /// Prefix of the piston's parameter names, e.g. "setting_piston_A.".
    pub prefix: &'a str,
    /// Swivel angle limits [rad].
    pub beta_min: f64,
    pub beta_max: f64,
    /// The lower (stroking) piston B rather than the upper piston A.
    pub lower: bool,
}

impl PistonSite<'_> {
    /// Swivel angle [rad] where the piston is most retracted (its travel is
    /// zero there): the max angle for the upper (destroking) piston, the min
    /// angle for the lower one.
    fn retracted_at(&self) -> f64 {
        if self.lower {
            self.beta_min
        } else {
            self.beta_max
        }
    }
}

/// Builds a setting piston mechanism from the parameter values.
pub type BuildMechanism = fn(g: &dyn Lookup, at: &PistonSite) -> Result<Arc<dyn Mechanism>, String>;

/// A setting piston mechanism module: its choice name in the slots
/// `setting_piston_A` / `setting_piston_B`, its parameters and its builder.
pub struct SettingModule {
    pub choice: &'static str,
    /// Parameter specifications, names prefixed with the piston's prefix.
    pub specs: fn(prefix: &str) -> Vec<ParamSpec>,
    pub build: BuildMechanism,
}

/// Every setting piston mechanism (the choices of [`SETTING_MECHANISMS`]
/// but "none").
pub const SETTING_MODULES: &[SettingModule] = &[
    SettingModule {
        choice: "chain_link",
        specs: ChainLinkParams::specs,
        build: |g, at| {
            let q = ChainLinkParams::read(g, at.prefix);
            Ok(Arc::new(ChainLink::new(
                q.rswash,
                q.dess,
                q.dl2s,
                q.lact,
                q.lchain,
                q.alpha,
                at.beta_max,
            )))
        },
    },
    SettingModule {
        choice: "p2_chain",
        specs: P2ChainParams::specs,
        build: |g, at| {
            let q = P2ChainParams::read(g, at.prefix);
            let m = SettingPistonParams::read(g, at.prefix).mass;
            Ok(Arc::new(P2Chain::new(
                at.prefix,
                P2Geometry {
                    b1: q.b1,
                    b2: q.b2,
                    lact1: q.lact1,
                    lact2: q.lact2,
                    dl2s: q.dl2s,
                    dcs: q.dcs,
                    rswash: q.rswash,
                    lchain: q.lchain,
                    m,
                    l1: q.l1,
                    l2: q.l2,
                    alpha: q.alpha,
                },
            )?))
        },
    },
    SettingModule {
        choice: "direct_piston",
        specs: DirectPistonParams::specs,
        build: |g, at| {
            use crate::model::mechanism::direct_piston::Side;
            let q = DirectPistonParams::read(g, at.prefix);
            let side = if at.lower { Side::Lower } else { Side::Upper };
            Ok(Arc::new(DirectPiston::new(
                at.prefix,
                side,
                q.lact,
                q.theta,
                q.dface,
                q.gamma,
                at.retracted_at(),
            )?))
        },
    },
    SettingModule {
        choice: "ball_joint",
        specs: BallJointParams::specs,
        build: |g, at| {
            use crate::model::mechanism::ball_joint::Side;
            // Piston A pushes towards negative beta (retracted at the max
            // angle), piston B towards positive beta (retracted at the min).
            let q = BallJointParams::read(g, at.prefix);
            let side = if at.lower { Side::B } else { Side::A };
            Ok(Arc::new(BallJoint::new(
                at.prefix,
                side,
                q.l1,
                q.l3,
                q.l4,
                q.l5,
                q.l6,
                q.l6c,
                q.a,
                q.b,
                q.travel.xmin,
                at.retracted_at(),
            )?))
        },
    },
    SettingModule {
        choice: "pin_slider",
        specs: PinSliderParams::specs,
        build: |g, at| {
            // travel counted from the most retracted position (the max angle
            // for a destroking piston), so the chamber volume V0 + A x >= V0
            let q = PinSliderParams::read(g, at.prefix);
            let branch = if q.branch < 0.0 { -1.0 } else { 1.0 };
            Ok(Arc::new(PinSlider::new(
                at.prefix,
                q.lact,
                q.thetas,
                q.lpin,
                q.lyoke,
                q.hyoke,
                branch,
                q.travel.xmin,
                at.retracted_at(),
            )?))
        },
    },
];

fn setting_module(kind: &str) -> Option<&'static SettingModule> {
    SETTING_MODULES.iter().find(|m| m.choice == kind)
}

/// Parameters of a setting piston mechanism module, names prefixed (e.g.
/// "setting_piston_A."); none for an unknown kind.
pub fn setting_mechanism_specs(kind: &str, prefix: &str) -> Vec<ParamSpec> {
    setting_module(kind).map_or_else(Vec::new, |m| (m.specs)(prefix))
}

/// Build a setting piston mechanism; its travel is zero where the piston is
/// most retracted (the max angle for piston A, the min angle for B).
pub fn build_setting_mechanism(
    kind: &str,
    prefix: &str,
    g: &dyn Lookup,
    beta_min: f64,
    beta_max: f64,
    lower: bool,
) -> Result<Arc<dyn Mechanism>, String> {
    let at = PistonSite {
        prefix,
        beta_min,
        beta_max,
        lower,
    };
    match setting_module(kind) {
        Some(m) => (m.build)(g, &at),
        None => Err(format!(
            "setting piston mechanism '{kind}' is not available"
        )),
    }
}

declare_params! {
    /// Parameters every setting piston has, whatever its mechanism.
    pub struct SettingPistonParams {
        mass: "mass", "kg", G_SPD, "Mass of the setting piston and its link (lumped on the piston)".range(0.0, 100.0);
        d_control: "d_control", "m", G_SPD, "Diameter of the piston face under its pressure (setting chamber or system pressure)".range(1e-3, 0.5);
    }
}

declare_params! {
    /// The opposing face of setting piston A.
    pub struct PistonBiasParams {
        d_bias: "d_bias", "m", G_SPD, "Diameter of an opposing face under system pressure (port B); 0: none".range(0.0, 0.5).default(0.0, Provenance::Assumed, "no opposing face");
    }
}

/// Parameters every setting piston has, whatever its mechanism.
pub fn setting_piston_specs(prefix: &str, with_bias: bool) -> Vec<ParamSpec> {
    let mut v = SettingPistonParams::specs(prefix);
    if with_bias {
        v.extend(PistonBiasParams::specs(prefix));
    }
    v
}

/// A servo spring: its mechanism, rate and free length.
#[derive(Debug, Clone)]
pub struct Spring {
    pub mechanism: Arc<dyn Mechanism>,
    /// Spring rate [N/m].
    pub k: f64,
    /// Free length [m].
    pub free_length: f64,
    /// Spring length minus source coordinate [m] (the coordinate runs along
    /// the spring axis, so the length is `x + length_offset`).
    pub length_offset: f64,
}

impl Spring {
    /// Spring length [m] at source coordinate `x`.
    #[inline]
    pub fn length(&self, x: f64) -> f64 {
        x + self.length_offset
    }
}

/// Prefix of the servo spring's parameter names.
const SPRING: &str = "servo_spring.";

declare_params! {
    /// Parameters of the `spring_pin` servo spring.
    pub struct SpringPinParams {
        k: "k", "N/m", G_SPRING, "Spring constant".range(0.0, 1e8);
        d1: "d1", "m", G_SPRING, "Radius of the swash plate (circular edge) for the spring pin".range(1e-3, 1.0);
        d3: "d3", "m", G_SPRING, "Horizontal distance from the swash plate circular edge to the pin attachment point".range(-1.0, 1.0);
        dsspring: "dsspring", "m", G_SPRING, "Depth of the pin attachment point below the swivel axis".range(-1.0, 1.0);
        lpinspring: "lpinspring", "m", G_SPRING, "Pin length".range(1e-3, 1.0);
        x0primespring: "x0primespring", "m", G_SPRING, "Horizontal distance from the swivel axis to the spring seat at zero swivel angle".range(-1.0, 1.0);
        x0prime: "x0prime", "m", G_SPRING, "Spring length at zero swivel angle".range(1e-3, 1.0);
        x0uncompressed: "x0uncompressed", "m", G_SPRING, "Free (uncompressed) spring length".range(1e-3, 1.0);
    }
}

declare_params! {
    /// Parameters of the `inclined_spring` servo spring.
    pub struct InclinedSpringParams {
        k: "k", "N/m", G_SPRING, "Spring constant".range(0.0, 1e8);
        l1: "l1", "m", G_SPRING, "Horizontal distance from the swivel axis to the spring's fixed end point".range(-1.0, 1.0);
        l3: "l3", "m", G_SPRING, "Depth of the spring axis below the swivel axis (thesis: lspring)".range(-1.0, 1.0);
        l4: "l4", "m", G_SPRING, "Horizontal distance from the swivel axis to the ball joint at zero swivel angle".range(-1.0, 1.0);
        alpha: "alpha", "rad", G_SPRING, "Angle of the spring axis to the pump axis".range(-1.39, 1.39).display("deg");
        xuncompressed: "xuncompressed", "m", G_SPRING, "Free (uncompressed) spring length".range(1e-3, 1.0);
    }
}

declare_params! {
    /// Parameters of the `double_spring` servo spring.
    pub struct DoubleSpringParams {
        k1: "k1", "N/m", G_SPRING, "Spring constant of the inner spring".range(0.0, 1e8);
        k2: "k2", "N/m", G_SPRING, "Spring constant of the outer spring".range(0.0, 1e8);
        l1: "l1", "m", G_SPRING, "Horizontal distance from the swivel axis to the springs' fixed end point".range(-1.0, 1.0);
        l2: "l2", "m", G_SPRING, "Length of the spring pin".range(1e-4, 1.0);
        lspring: "lspring", "m", G_SPRING, "Depth of the spring axis below the swivel axis".range(-1.0, 1.0);
        l4: "l4", "m", G_SPRING, "Horizontal distance from the swivel axis to the pin ball joint at zero swivel angle".range(-1.0, 1.0);
        xuncompressed: "xuncompressed", "m", G_SPRING, "Free (uncompressed) spring length".range(1e-3, 1.0);
    }
}

/// A servo spring module: its choice name in the slot `servo_spring`, its
/// parameters (names after "servo_spring.") and its builder.
pub struct SpringModule {
    pub choice: &'static str,
    pub specs: fn(prefix: &str) -> Vec<ParamSpec>,
    pub build: fn(g: &dyn Lookup) -> Result<Spring, String>,
}

/// Every servo spring module (the choices of the `servo_spring` slot but
/// "none").
pub const SPRING_MODULES: &[SpringModule] = &[
    SpringModule {
        choice: "spring_pin",
        specs: SpringPinParams::specs,
        build: |g| {
            let q = SpringPinParams::read(g, SPRING);
            let sp = SpringPin::new(
                q.d1,
                q.d3,
                q.dsspring,
                q.lpinspring,
                q.x0primespring,
                q.x0prime,
            )?;
            let x0 = sp.kinematics(0.0).x;
            let offset = sp.length(x0) - x0;
            Ok(Spring {
                mechanism: Arc::new(sp),
                k: q.k,
                free_length: q.x0uncompressed,
                length_offset: offset,
            })
        },
    },
    SpringModule {
        choice: "inclined_spring",
        specs: InclinedSpringParams::specs,
        build: |g| {
            let q = InclinedSpringParams::read(g, SPRING);
            let sp = InclinedSpring::new(q.l1, q.l3, q.l4, q.alpha, q.xuncompressed, q.k)?;
            let (k, free) = (sp.stiffness(), q.xuncompressed);
            let c = sp.clone();
            spring_of(Arc::new(sp), move |x| c.length(x), k, free)
        },
    },
    SpringModule {
        choice: "double_spring",
        specs: DoubleSpringParams::specs,
        build: |g| {
            let q = DoubleSpringParams::read(g, SPRING);
            let sp = DoubleSpring::new(q.l1, q.l2, q.lspring, q.l4, q.xuncompressed, q.k1, q.k2)?;
            let (k, free) = (sp.stiffness(), q.xuncompressed);
            let c = sp.clone();
            spring_of(Arc::new(sp), move |x| c.length(x), k, free)
        },
    },
];

fn spring_module(kind: &str) -> Option<&'static SpringModule> {
    SPRING_MODULES.iter().find(|m| m.choice == kind)
}

/// Parameters of a servo spring module (none for "none").
pub fn spring_specs(kind: &str) -> Vec<ParamSpec> {
    spring_module(kind).map_or_else(Vec::new, |m| (m.specs)(SPRING))
}

/// Spring from a mechanism whose length is its source coordinate plus a
/// constant (checked at two angles).
fn spring_of(
    mech: Arc<dyn Mechanism>,
    length: impl Fn(f64) -> f64,
    k: f64,
    free: f64,
) -> Result<Spring, String> {
    let x0 = mech.kinematics(0.0).x;
    let x1 = mech.kinematics(0.2).x;
    let (o0, o1) = (length(x0) - x0, length(x1) - x1);
    if (o0 - o1).abs() > 1e-9 {
        return Err(
            "internal: servo spring length is not its source coordinate plus a constant".into(),
        );
    }
    Ok(Spring {
        mechanism: mech,
        k,
        free_length: free,
        length_offset: o0,
    })
}

/// Build the servo spring of a module choice (`None` for "none").
pub fn build_spring(kind: &str, g: &dyn Lookup) -> Result<Option<Spring>, String> {
    match (kind, spring_module(kind)) {
        ("none", _) => Ok(None),
        (_, Some(m)) => (m.build)(g).map(Some),
        (other, None) => Err(format!("servo spring module '{other}' is not available")),
    }
}

/// Prefix of the pumping group's parameter names.
const GROUP: &str = "pumping_group.";

declare_params! {
    /// Parameters every pumping group has.
    pub struct GroupParams {
        z: "z", "1", G_PG, "Number of pistons".range(1.0, 15.0).integer();
    }
}

declare_params! {
    /// Parameters of the `inline` pumping group.
    pub struct InlineParams {
        rb: "Rb", "m", G_PG, "Pitch radius of the piston bores (barrel radius)".range(1e-3, 0.5);
        d_piston: "d_piston", "m", G_PG, "Piston diameter".range(1e-3, 0.2);
        mp: "mp", "kg", G_PG, "Mass of one piston with its slipper".range(0.0, 10.0);
        offset_axial: "offset_axial", "m", G_PG, "Swivel axis distance from the slipper plane along the shaft (0: ideal)".range(-0.2, 0.2).default(0.0, Provenance::Assumed, "ideal axis");
        offset_radial: "offset_radial", "m", G_PG, "Swivel axis distance from the shaft axis (0: ideal)".range(-0.2, 0.2).default(0.0, Provenance::Assumed, "ideal axis");
    }
}

declare_params! {
    /// Parameters of the `bent_axis` pumping group.
    pub struct BentAxisParams {
        rf: "Rf", "m", G_PG, "Pitch radius of the piston ball joints in the drive flange".range(1e-3, 0.5);
        rb: "Rb", "m", G_PG, "Pitch radius of the piston bores in the cylinder barrel".range(1e-3, 0.5);
        d_piston: "d_piston", "m", G_PG, "Piston diameter".range(1e-3, 0.2);
        mp: "mp", "kg", G_PG, "Mass of one piston".range(0.0, 10.0);
        lp: "lp", "m", G_PG, "Piston length, ball centre to head centre".range(1e-3, 1.0);
        cgheight: "cgheight", "m", G_PG, "Centre of gravity from the ball centre along the piston axis".range(0.0, 1.0);
    }
}

/// Parameters of a pumping group module (an unknown kind: the inline
/// group's).
pub fn group_specs(kind: &str) -> Vec<ParamSpec> {
    let mut v = GroupParams::specs(GROUP);
    match kind {
        "bent_axis" => v.extend(BentAxisParams::specs(GROUP)),
        _ => v.extend(InlineParams::specs(GROUP)),
    }
    v
}

/// Piston area [m2] of diameter `d` [m].
fn piston_area(d: f64) -> f64 {
    std::f64::consts::PI * d * d / 4.0
}

/// Build the pumping group of a module choice; `beta_abs_max` [rad] is the
/// largest swivel angle it must reach.
pub fn build_group(
    kind: &str,
    g: &dyn Lookup,
    beta_abs_max: f64,
) -> Result<Arc<dyn PumpingGroup>, String> {
    let z = GroupParams::read(g, GROUP).z as i32;
    if !(1..=15).contains(&z) {
        return Err(format!("pumping_group.z = {z}: allowed 1 .. 15"));
    }
    match kind {
        "inline" => {
            let q = InlineParams::read(g, GROUP);
            Ok(Arc::new(InlineGroup {
                z: z as usize,
                r: q.rb,
                area: piston_area(q.d_piston),
                m: q.mp,
                a: q.offset_axial,
                e: q.offset_radial,
            }))
        }
        "bent_axis" => {
            let q = BentAxisParams::read(g, GROUP);
            Ok(Arc::new(BentAxisGroup::new(
                GROUP,
                z as usize,
                q.rf,
                q.rb,
                q.d_piston,
                q.mp,
                q.lp,
                q.cgheight,
                beta_abs_max,
            )?))
        }
        other => Err(format!("pumping group module '{other}' is not available")),
    }
}
