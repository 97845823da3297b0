//! The datasheet section of a machine FMU's `documentation/index.html`:
//! what a catalogue page shows, computed at build time by simulating the
//! FMU's own model (`MachineModel`, the `SimModel` behind the FMI
//! functions) through its variables, as an importer would.
//!
//! - [`efficiency`]: volumetric, hydromechanical and overall efficiency
//!   over pressure at three speeds and over swivel angle, the rated point;
//! - [`response`]: stroke and destroke times (10-90 %);
//! - [`ripple`]: the flow-ripple spectrum of the piston-resolved model;
//! - [`controlled`]: a unit FMU's stroke and destroke under its own
//!   controller (and the table a machine's page repeats from its unit);
//! - [`svg`] draws the charts, [`html`] writes the section, [`cache`]
//!   keeps finished sections so rebuilds stay fast.

pub mod cache;
pub mod controlled;
pub mod efficiency;
pub mod html;
pub mod response;
pub mod rig;
pub mod ripple;
pub mod svg;

use std::path::Path;

use axial_piston_fmu::description::Description;

use efficiency::{Grid, Point};
use response::Transition;
use rig::Rig;
use ripple::Ripple;

/// How the datasheet runs the machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Operation {
    /// Takes in at port A, delivers at port B.
    Pump,
    /// Fed at port A, returns at port B; the shaft drives a load.
    Motor,
}

impl Operation {
    /// A machine whose title or description calls it a motor (the V12 and
    /// V14 motors, the C24 pump-motor, a motor at positive swivel angle) is
    /// shown as a motor, every other machine as a pump. The description
    /// files hold no other field that says so.
    pub fn of(desc: &Description) -> Operation {
        let text = format!("{} {}", desc.title, desc.description).to_lowercase();
        if text.contains("motor") {
            Operation::Motor
        } else {
            Operation::Pump
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Operation::Pump => "pump",
            Operation::Motor => "motor",
        }
    }
}

/// Everything the datasheet shows. A part that could not be computed
/// holds its error, which the page states.
#[derive(Debug, Clone)]
pub struct Datasheet {
    pub op: Operation,
    pub grid: Grid,
    /// Rows of [`efficiency::PRESSURE_FRACTIONS`], columns of
    /// [`efficiency::SPEED_FRACTIONS`].
    pub over_pressure: Result<Vec<[Point; 3]>, String>,
    pub over_angle: Result<Vec<Point>, String>,
    /// Rated pressure and speed at full angle.
    pub rated: Result<Point, String>,
    pub response: Result<[Transition; 2], String>,
    pub ripple: Result<Ripple, String>,
}

/// The operating grid of a machine from its start values.
fn grid_of(rig: &Rig) -> Result<Grid, String> {
    let beta_max = rig.start("swivel.beta_max")?;
    let beta_min = rig.start("swivel.beta_min")?;
    if beta_max <= 0.0 {
        return Err(format!(
            "swivel.beta_max = {beta_max} rad: the datasheet needs a positive maximum angle"
        ));
    }
    Ok(Grid {
        dp_rated: rig.start("machine.pressure_rated")?,
        speed_rated: rig.start("machine.speed_rated")?,
        beta_max,
        beta_low: beta_min.max(0.1 * beta_max),
    })
}

/// Simulate a machine description (`res_dir`: its resources folder).
/// Errors only when the model cannot be built at all.
pub fn compute(desc: &Description, res_dir: &Path) -> Result<Datasheet, String> {
    let rig = Rig::new(desc, res_dir)?;
    let op = Operation::of(desc);
    let g = grid_of(&rig)?;
    Ok(Datasheet {
        op,
        grid: g,
        over_pressure: efficiency::over_pressure(&rig, op, &g),
        over_angle: efficiency::over_angle(&rig, op, &g),
        rated: efficiency::point(&rig, op, g.dp_rated, g.speed_rated, g.beta_max),
        response: response::responses(&rig, op, g.dp_rated, g.speed_rated),
        ripple: ripple::ripple(&rig, op, g.dp_rated, g.speed_rated, g.beta_max),
    })
}

/// The datasheet section (HTML fragment) of a machine or unit description
/// (`desc_bytes`: a unit's with its parts inlined; `resources`: the files
/// the FMU ships, (name, path)), from the cache when `cache_dir` holds it.
/// `None` for the other FMU kinds.
pub fn section(
    desc: &Description,
    desc_bytes: &[u8],
    res_dir: &Path,
    resources: &[(String, std::path::PathBuf)],
    cache_dir: Option<&Path>,
) -> Result<Option<String>, String> {
    if desc.kind != "machine" && desc.kind != "unit" {
        return Ok(None);
    }
    let key = cache_dir
        .map(|_| cache::key(desc_bytes, resources))
        .transpose()?;
    if let (Some(dir), Some(k)) = (cache_dir, &key) {
        if let Some(hit) = cache::load(dir, k) {
            return Ok(Some(hit));
        }
    }
    let frag = if desc.kind == "unit" {
        controlled::section(desc, res_dir)
    } else {
        html::section(&compute(desc, res_dir)?)
    };
    if let (Some(dir), Some(k)) = (cache_dir, &key) {
        cache::store(dir, k, &frag)?;
    }
    Ok(Some(frag))
}
