//! Integration tests: the built FMUs loaded through the Rust `fmi` crate
//! (crates.io `fmi` 0.8, FMI 2.0 Co-Simulation import).
//!
//! The FMUs are taken from `$FMU_DIR`, default `<workspace>/build/fmus`
//! (built by `cargo xtask build-fmus`). A missing FMU fails the test.
//!
//! fmi 0.8 API used: `fmi::import::from_path::<Fmi2Import>` (unzips the FMU and
//! parses `modelDescription.xml` into `fmi::fmi2::schema::Fmi2ModelDescription`),
//! `Fmi2Import::instantiate_cs` -> `InstanceCS`, the `Common` trait
//! (`setup_experiment`, `enter_initialization_mode`, `exit_initialization_mode`,
//! `get_*`/`set_*`, `terminate`) and the `CoSimulation` trait (`do_step`).

use std::collections::HashMap;
use std::ffi::CString;
use std::path::{Path, PathBuf};

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::schema::{Causality, Fmi2ModelDescription, ScalarVariable, ScalarVariableElement};
use fmi::fmi2::{Fmi2Error, Fmi2Res};
use fmi::traits::FmiImport;
use integration_tests::{fmu_file, fmu_files, xml_start_values, XmlStart};

/// Communication step [s].
const H: f64 = 1e-3;

/// An FMU imported by the `fmi` crate, with the raw start values of its XML.
struct Fmu {
    path: PathBuf,
    import: Fmi2Import,
    /// Name -> type element and `start` text, read from the extracted
    /// modelDescription.xml (the crate drops String/Enumeration starts).
    xml: HashMap<String, XmlStart>,
}

impl Fmu {
    fn load(path: &Path) -> Fmu {
        let import: Fmi2Import = fmi::import::from_path(path).unwrap_or_else(|e| {
            panic!(
                "{}: the fmi crate cannot load the FMU or parse its modelDescription.xml: {e} ({e:?})",
                path.display()
            )
        });
        let md_path = import.archive_path().join("modelDescription.xml");
        let text = std::fs::read_to_string(&md_path)
            .unwrap_or_else(|e| panic!("{}: {e}", md_path.display()));
        Fmu {
            path: path.to_path_buf(),
            import,
            xml: xml_start_values(&text),
        }
    }

    fn name(&self) -> String {
        self.path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    }

    fn md(&self) -> &Fmi2ModelDescription {
        self.import.model_description()
    }

    fn var(&self, name: &str) -> &ScalarVariable {
        self.md()
            .model_variable_by_name(name)
            .unwrap_or_else(|e| panic!("{}: {e}", self.name()))
    }

    fn vr(&self, name: &str) -> u32 {
        self.var(name).value_reference
    }

    fn has(&self, name: &str) -> bool {
        self.md().model_variable_by_name(name).is_ok()
    }

    fn instantiate(&self, instance_name: &str) -> InstanceCS {
        self.import
            .instantiate_cs(instance_name, false, false)
            .unwrap_or_else(|e| {
                panic!(
                    "{}: fmi2Instantiate({instance_name}) failed: {e}",
                    self.name()
                )
            })
    }

    /// Real, Integer and Boolean outputs: (name, value reference).
    fn outputs(&self) -> Outputs {
        let mut o = Outputs::default();
        for sv in self.md().get_model_variables() {
            if sv.causality != Causality::Output {
                continue;
            }
            let e = (sv.name.clone(), sv.value_reference);
            match sv.elem {
                ScalarVariableElement::Real(_) => o.reals.push(e),
                ScalarVariableElement::Integer(_) | ScalarVariableElement::Enumeration => {
                    o.integers.push(e)
                }
                ScalarVariableElement::Boolean(_) => o.booleans.push(e),
                ScalarVariableElement::String => {}
            }
        }
        o
    }
}

#[derive(Default)]
struct Outputs {
    reals: Vec<(String, u32)>,
    integers: Vec<(String, u32)>,
    booleans: Vec<(String, u32)>,
}

/// OK or Warning; anything else (Pending, Discard, Error, Fatal) is an error.
fn ok(what: &str, r: Result<Fmi2Res, Fmi2Error>) -> Result<(), String> {
    match r {
        Ok(Fmi2Res::OK) | Ok(Fmi2Res::Warning) => Ok(()),
        Ok(Fmi2Res::Pending) => Err(format!("{what} returned fmi2Pending")),
        Err(e) => Err(format!("{what} returned fmi2{e}")),
    }
}

/// One value through `get` (a getter of the `fmi` crate), named `fname` in
/// the error.
fn get1<T: Copy + Default>(
    fname: &str,
    vr: u32,
    get: impl FnOnce(&[u32], &mut [T]) -> Result<Fmi2Res, Fmi2Error>,
) -> Result<T, String> {
    let mut v = [T::default()];
    ok(&format!("{fname}(vr {vr})"), get(&[vr], &mut v))?;
    Ok(v[0])
}

fn get_real(inst: &mut InstanceCS, vr: u32) -> Result<f64, String> {
    get1("fmi2GetReal", vr, |vr, v| inst.get_real(vr, v))
}

fn get_integer(inst: &mut InstanceCS, vr: u32) -> Result<i32, String> {
    get1("fmi2GetInteger", vr, |vr, v| inst.get_integer(vr, v))
}

fn get_boolean(inst: &mut InstanceCS, vr: u32) -> Result<bool, String> {
    let b: i32 = get1("fmi2GetBoolean", vr, |vr, v| inst.get_boolean(vr, v))?;
    Ok(b != 0)
}

fn get_string(inst: &mut InstanceCS, vr: u32) -> Result<String, String> {
    let mut v = [CString::default()];
    inst.get_string(&[vr], &mut v)
        .map_err(|e| format!("fmi2GetString(vr {vr}) returned fmi2{e}"))?;
    Ok(v[0].to_string_lossy().into_owned())
}

fn set_real(inst: &mut InstanceCS, vr: u32, x: f64) -> Result<(), String> {
    ok(
        &format!("fmi2SetReal(vr {vr}, {x})"),
        inst.set_real(&[vr], &[x]),
    )
}

/// setup_experiment (default-experiment tolerance, start 0, no stop time),
/// enter and exit initialization mode.
fn initialize(fmu: &Fmu, inst: &mut InstanceCS) -> Result<(), String> {
    initialize_with(fmu, inst, |_| {})
}

/// [`initialize`], running `in_init` in initialization mode.
fn initialize_with(
    fmu: &Fmu,
    inst: &mut InstanceCS,
    in_init: impl FnOnce(&mut InstanceCS),
) -> Result<(), String> {
    let tol = fmu
        .md()
        .default_experiment
        .as_ref()
        .and_then(|d| d.tolerance);
    ok("fmi2SetupExperiment", inst.setup_experiment(tol, 0.0, None))?;
    ok(
        "fmi2EnterInitializationMode",
        inst.enter_initialization_mode(),
    )?;
    in_init(inst);
    ok(
        "fmi2ExitInitializationMode",
        inst.exit_initialization_mode(),
    )
}

/// do_step from communication point `k * H` over `H`.
fn step(inst: &mut InstanceCS, k: usize) -> Result<(), String> {
    let t = k as f64 * H;
    ok(
        &format!("fmi2DoStep(t = {t}, h = {H})"),
        inst.do_step(t, H, true),
    )
}

fn same_real(a: f64, b: f64) -> bool {
    a == b || (a.is_nan() && b.is_nan())
}

/// Read every `causality="parameter"` variable and compare it with its XML
/// start value. Returns (number checked, mismatches).
fn check_parameters(fmu: &Fmu, inst: &mut InstanceCS, phase: &str) -> (usize, Vec<String>) {
    let mut bad = Vec::new();
    let mut n = 0;
    for sv in fmu.md().get_model_variables() {
        if sv.causality != Causality::Parameter {
            continue;
        }
        n += 1;
        let (name, vr) = (&sv.name, sv.value_reference);
        let at = format!("{phase}: parameter {name} (vr {vr})");
        let xml = fmu.xml.get(name);
        let xml_start = xml.and_then(|x| x.start.clone());
        let r: Result<(), String> = (|| match &sv.elem {
            ScalarVariableElement::Real(r) => {
                let start = r.start.ok_or("Real parameter without a start value")?;
                let got = get_real(inst, vr)?;
                agree("fmi2GetReal", same_real(got, start), got, start)
            }
            ScalarVariableElement::Integer(i) => {
                let start = i.start.ok_or("Integer parameter without a start value")?;
                let got = get_integer(inst, vr)?;
                agree("fmi2GetInteger", got == start, got, start)
            }
            ScalarVariableElement::Boolean(b) => {
                let start = b.start.ok_or("Boolean parameter without a start value")?;
                let got = get_boolean(inst, vr)?;
                agree("fmi2GetBoolean", got == start, got, start)
            }
            ScalarVariableElement::String => {
                check_xml_type(xml, "String")?;
                let start = xml_start.ok_or("String parameter without a start value")?;
                let got = get_string(inst, vr)?;
                agree("fmi2GetString", got == start, got, start)
            }
            ScalarVariableElement::Enumeration => {
                check_xml_type(xml, "Enumeration")?;
                let text = xml_start.ok_or("Enumeration parameter without a start value")?;
                let start: i32 = text
                    .trim()
                    .parse()
                    .map_err(|e| format!("Enumeration start {text:?} is not an int: {e}"))?;
                let got = get_integer(inst, vr)?;
                agree("fmi2GetInteger (enumeration)", got == start, got, start)
            }
        })();
        if let Err(e) = r {
            bad.push(format!("{at}: {e}"));
        }
    }
    (n, bad)
}

/// Ok if `same`, else "`what` = got, XML start = start" (Debug: for
/// integers and booleans the same text as Display, strings quoted).
fn agree<T: std::fmt::Debug>(what: &str, same: bool, got: T, start: T) -> Result<(), String> {
    if same {
        Ok(())
    } else {
        Err(format!("{what} = {got:?}, XML start = {start:?}"))
    }
}

/// The crate's element type must agree with the raw XML (sanity check of
/// the two parses).
fn check_xml_type(xml: Option<&XmlStart>, expected: &str) -> Result<(), String> {
    match xml {
        Some(x) if x.type_name == expected => Ok(()),
        Some(x) => Err(format!(
            "the fmi crate says {expected}, the XML says {}",
            x.type_name
        )),
        None => Err("not found in the raw XML".into()),
    }
}

fn non_finite_outputs(
    inst: &mut InstanceCS,
    reals: &[(String, u32)],
) -> Result<Vec<String>, String> {
    let mut bad = Vec::new();
    for (name, vr) in reals {
        let x = get_real(inst, *vr)?;
        if !x.is_finite() {
            bad.push(format!("{name} = {x}"));
        }
    }
    Ok(bad)
}

/// Test 1 for one FMU.
fn exercise(fmu: &Fmu) -> Result<(), String> {
    let md = fmu.md();
    if md.fmi_version != "2.0" {
        return Err(format!(
            "fmiVersion is {:?}, expected \"2.0\"",
            md.fmi_version
        ));
    }
    let cs = md
        .co_simulation
        .as_ref()
        .ok_or("the model description has no CoSimulation element")?;
    let stem = fmu.path.file_stem().unwrap_or_default().to_string_lossy();
    if cs.model_identifier != stem {
        return Err(format!(
            "modelIdentifier {:?} differs from the file name {stem:?}",
            cs.model_identifier
        ));
    }
    let outputs = fmu.outputs();
    if outputs.reals.is_empty() {
        return Err("no Real output in the model description".into());
    }

    let mut inst = fmu.instantiate("exercise");
    let (mut n, mut bad) = (0, Vec::new());
    initialize_with(fmu, &mut inst, |inst| {
        (n, bad) = check_parameters(fmu, inst, "initialization mode");
    })?;
    let (_, bad_after) = check_parameters(fmu, &mut inst, "after initialization");
    bad.extend(bad_after);
    if n == 0 {
        return Err("no parameter in the model description".into());
    }
    if !bad.is_empty() {
        return Err(format!(
            "{} of {n} parameters differ from their XML start value:\n    {}",
            bad.len(),
            bad.join("\n    ")
        ));
    }

    let bad = non_finite_outputs(&mut inst, &outputs.reals)?;
    if !bad.is_empty() {
        return Err(format!("after initialization: non-finite outputs {bad:?}"));
    }
    for k in 0..100 {
        step(&mut inst, k)?;
        let bad = non_finite_outputs(&mut inst, &outputs.reals)?;
        if !bad.is_empty() {
            return Err(format!(
                "after step {} (t = {}): non-finite outputs {bad:?}",
                k + 1,
                (k + 1) as f64 * H
            ));
        }
    }
    ok("fmi2Terminate", inst.terminate())
}

/// `check` on every built FMU in turn, collecting what it reports: the
/// failures and the FMU files.
fn on_every_fmu(mut check: impl FnMut(&Fmu, &mut Vec<String>)) -> (Vec<String>, Vec<PathBuf>) {
    let files = fmu_files();
    let mut failures = Vec::new();
    for path in &files {
        let fmu = Fmu::load(path);
        check(&fmu, &mut failures);
    }
    (failures, files)
}

#[test]
fn every_fmu_loads_initializes_with_xml_start_values_and_steps() {
    let (failures, files) = on_every_fmu(|fmu, failures| {
        if let Err(e) = exercise(fmu) {
            failures.push(format!("{}: {e}", fmu.name()));
        }
    });
    assert!(
        failures.is_empty(),
        "{} of {} FMUs failed:\n{}",
        failures.len(),
        files.len(),
        failures.join("\n")
    );
}

/// Instantiate, set `params` and `inputs` (by name) before initialization,
/// initialize and step `n` steps of `H`.
fn run(fmu: &Fmu, params: &[(&str, f64)], inputs: &[(&str, f64)], n: usize) -> InstanceCS {
    let ctx = fmu.name();
    let mut inst = fmu.instantiate("scenario");
    for (name, x) in params.iter().chain(inputs) {
        let vr = fmu.vr(name);
        set_real(&mut inst, vr, *x).unwrap_or_else(|e| panic!("{ctx}: {name}: {e}"));
    }
    initialize(fmu, &mut inst).unwrap_or_else(|e| panic!("{ctx}: {e}"));
    for (name, x) in params {
        let got = get_real(&mut inst, fmu.vr(name)).unwrap_or_else(|e| panic!("{ctx}: {e}"));
        assert!(
            same_real(got, *x),
            "{ctx}: parameter {name} set to {x} reads back {got}"
        );
    }
    for k in 0..n {
        step(&mut inst, k).unwrap_or_else(|e| panic!("{ctx}: step {}: {e}", k + 1));
    }
    inst
}

fn real(fmu: &Fmu, inst: &mut InstanceCS, name: &str) -> f64 {
    get_real(inst, fmu.vr(name)).unwrap_or_else(|e| panic!("{}: {name}: {e}", fmu.name()))
}

fn integer(fmu: &Fmu, inst: &mut InstanceCS, name: &str) -> i32 {
    get_integer(inst, fmu.vr(name)).unwrap_or_else(|e| panic!("{}: {name}: {e}", fmu.name()))
}

/// `swivel_state` codes (fmu-core `SwivelMode::code`).
const AT_MIN_STOP: i32 = 2;
const AT_MAX_STOP: i32 = 3;

#[test]
fn pvplus_360_control_pressure_destrokes_to_min_stop() {
    let fmu = Fmu::load(&fmu_file("PVplus_360"));
    let mut inst = run(
        &fmu,
        &[],
        &[("p_B", 200e5), ("chamber_A.p_measured", 100e5)],
        300,
    );
    let angle = real(&fmu, &mut inst, "swivel_angle");
    let state = integer(&fmu, &mut inst, "swivel_state");
    let stop = real(&fmu, &mut inst, "torque.stop_reaction");
    let active = real(&fmu, &mut inst, "torque.active");
    assert!(
        angle.abs() < 1e-9,
        "after 0.3 s swivel_angle = {angle} rad, expected the min stop 0"
    );
    assert_eq!(
        state, AT_MIN_STOP,
        "after 0.3 s swivel_state = {state}, expected {AT_MIN_STOP} (at min stop)"
    );
    assert!(
        active != 0.0,
        "torque.active is 0: the stop balance below would say nothing"
    );
    assert!(
        (stop + active).abs() <= 1e-9 * active.abs().max(stop.abs()),
        "at the min stop torque.stop_reaction = {stop} N.m, expected -torque.active = {} N.m",
        -active
    );
    ok("fmi2Terminate", inst.terminate()).unwrap();
}

#[test]
fn pvplus_360_servo_spring_strokes_to_max_stop() {
    let fmu = Fmu::load(&fmu_file("PVplus_360"));
    let mut inst = run(
        &fmu,
        &[("swivel.beta_start", 8f64.to_radians())],
        &[("chamber_A.p_measured", 1e5), ("p_B", 1e5)],
        300,
    );
    let angle = real(&fmu, &mut inst, "swivel_angle");
    let state = integer(&fmu, &mut inst, "swivel_state");
    let max = 20f64.to_radians();
    assert!(
        (angle - max).abs() < 1e-9,
        "after 0.3 s swivel_angle = {angle} rad ({} deg), expected the max stop 20 deg = {max} rad",
        angle.to_degrees()
    );
    assert_eq!(
        state, AT_MAX_STOP,
        "after 0.3 s swivel_state = {state}, expected {AT_MAX_STOP} (at max stop)"
    );
    ok("fmi2Terminate", inst.terminate()).unwrap();
}

/// An input value as a function of the communication point.
type InputFn = Box<dyn Fn(f64) -> f64>;

/// One run's configuration for the independence test.
struct Config {
    params: Vec<(u32, f64)>,
    /// Input values as functions of the communication point.
    inputs: Vec<(u32, InputFn)>,
}

/// The values of every Real, Integer and Boolean output after each step
/// (Reals as bit patterns: the comparison is exact).
type Trace = Vec<Vec<u64>>;

const INDEPENDENCE_STEPS: usize = 300;

/// Two different configurations, built from the variables the FMU has.
fn configs(fmu: &Fmu) -> [Config; 2] {
    let param = |name: &str, x: f64| fmu.has(name).then(|| (fmu.vr(name), x));
    let input = |name: &str, f: fn(f64) -> f64| {
        fmu.has(name)
            .then(|| (fmu.vr(name), Box::new(f) as InputFn))
    };
    fn pb_a(t: f64) -> f64 {
        if t < 0.1 {
            200e5
        } else {
            120e5
        }
    }
    fn pm_a(t: f64) -> f64 {
        if t < 0.1 {
            100e5
        } else {
            20e5
        }
    }
    fn pb_b(t: f64) -> f64 {
        1e5 + 1e8 * t
    }
    fn pm_b(_: f64) -> f64 {
        1e5
    }
    let mut cfgs = [
        Config {
            params: vec![],
            inputs: [input("p_B", pb_a), input("chamber_A.p_measured", pm_a)]
                .into_iter()
                .flatten()
                .collect(),
        },
        Config {
            params: [param("swivel.beta_start", 8f64.to_radians())]
                .into_iter()
                .flatten()
                .collect(),
            inputs: [input("p_B", pb_b), input("chamber_A.p_measured", pm_b)]
                .into_iter()
                .flatten()
                .collect(),
        },
    ];
    if cfgs
        .iter()
        .all(|c| c.params.is_empty() && c.inputs.is_empty())
    {
        // Not a machine (a controller or circuit component): drive its first
        // Real input, a pressure by a step and a ramp, else around its start.
        if let Some(sv) = fmu.md().get_model_variables().find(|sv| {
            sv.causality == Causality::Input && matches!(sv.elem, ScalarVariableElement::Real(_))
        }) {
            let vr = sv.value_reference;
            let start = match &sv.elem {
                ScalarVariableElement::Real(r) => r.start.unwrap_or(0.0),
                _ => 0.0,
            };
            let (a, b): (InputFn, InputFn) = if sv.name.starts_with('p') {
                // up to 450 bar: above the setting of a relief valve
                (
                    Box::new(|t| if t < 0.1 { 400e5 } else { 120e5 }),
                    Box::new(|t| 1e5 + 1.5e9 * t),
                )
            } else if sv.name.starts_with('Q') {
                (
                    Box::new(|t| if t < 0.1 { 1e-3 } else { -5e-4 }),
                    Box::new(|t| 1e-3 * t),
                )
            } else {
                let s = if start == 0.0 { 1.0 } else { start };
                (
                    Box::new(move |t| if t < 0.1 { 1.5 * s } else { 0.5 * s }),
                    Box::new(move |t| s * (1.0 + 3.0 * t)),
                )
            };
            cfgs[0].inputs.push((vr, a));
            cfgs[1].inputs.push((vr, b));
        } else if let Some(vr) = param("signal.y_1", 0.0).map(|p| p.0) {
            // A source without inputs (SignalSource): two constant levels
            // through its first table value.
            cfgs[0].params.push((vr, 2.5));
            cfgs[1].params.push((vr, -7.0));
        }
    }
    cfgs
}

/// An instance in a run of the independence test.
struct Run<'a> {
    cfg: &'a Config,
    ctx: String,
    outputs: Outputs,
    inst: InstanceCS,
    trace: Trace,
}

impl<'a> Run<'a> {
    fn start(fmu: &'a Fmu, cfg: &'a Config, name: &str) -> Run<'a> {
        let mut inst = fmu.instantiate(name);
        let ctx = format!("{} instance {name}", fmu.name());
        for (vr, x) in &cfg.params {
            set_real(&mut inst, *vr, *x).unwrap_or_else(|e| panic!("{ctx}: {e}"));
        }
        for (vr, f) in &cfg.inputs {
            set_real(&mut inst, *vr, f(0.0)).unwrap_or_else(|e| panic!("{ctx}: {e}"));
        }
        initialize(fmu, &mut inst).unwrap_or_else(|e| panic!("{ctx}: {e}"));
        Run {
            cfg,
            ctx,
            outputs: fmu.outputs(),
            inst,
            trace: Vec::new(),
        }
    }

    /// Set the inputs for communication point `k * H`, step, record outputs.
    fn step(&mut self, k: usize) {
        let ctx = &self.ctx;
        let t = k as f64 * H;
        for (vr, f) in &self.cfg.inputs {
            set_real(&mut self.inst, *vr, f(t)).unwrap_or_else(|e| panic!("{ctx}: {e}"));
        }
        step(&mut self.inst, k).unwrap_or_else(|e| panic!("{ctx}: step {}: {e}", k + 1));
        let o = &self.outputs;
        let fail = |e: String| -> u64 { panic!("{ctx}: after step {}: {e}", k + 1) };
        let mut row = Vec::new();
        for (_, vr) in &o.reals {
            row.push(get_real(&mut self.inst, *vr).map_or_else(fail, f64::to_bits));
        }
        for (_, vr) in &o.integers {
            row.push(get_integer(&mut self.inst, *vr).map_or_else(fail, |x| x as u64));
        }
        for (_, vr) in &o.booleans {
            row.push(get_boolean(&mut self.inst, *vr).map_or_else(fail, u64::from));
        }
        self.trace.push(row);
    }

    fn finish(mut self) -> Trace {
        let ctx = &self.ctx;
        ok("fmi2Terminate", self.inst.terminate()).unwrap_or_else(|e| panic!("{ctx}: {e}"));
        self.trace
    }
}

/// First difference between two traces, by step and output name.
fn first_difference(fmu: &Fmu, a: &Trace, b: &Trace) -> Option<String> {
    let o = fmu.outputs();
    let names: Vec<&str> = o
        .reals
        .iter()
        .chain(&o.integers)
        .chain(&o.booleans)
        .map(|(n, _)| n.as_str())
        .collect();
    if a.len() != b.len() {
        return Some(format!("{} steps vs {} steps", a.len(), b.len()));
    }
    for (k, (ra, rb)) in a.iter().zip(b).enumerate() {
        for (i, (x, y)) in ra.iter().zip(rb).enumerate() {
            if x != y {
                let show = |v: u64| {
                    if i < o.reals.len() {
                        format!("{:?}", f64::from_bits(v))
                    } else {
                        format!("{}", v as i64)
                    }
                };
                return Some(format!(
                    "after step {} (t = {}): {} = {} alone, {} interleaved",
                    k + 1,
                    (k + 1) as f64 * H,
                    names[i],
                    show(*x),
                    show(*y)
                ));
            }
        }
    }
    None
}

/// Both configurations of [`configs`] alone, then both at once on two
/// interleaved instances: each instance must give its lone trace.
fn independence_failures(fmu: &Fmu, failures: &mut Vec<String>) {
    let [a, b] = configs(fmu);
    // each configuration alone
    let alone: Vec<Trace> = [&a, &b]
        .into_iter()
        .map(|cfg| {
            let mut r = Run::start(fmu, cfg, "alone");
            for k in 0..INDEPENDENCE_STEPS {
                r.step(k);
            }
            r.finish()
        })
        .collect();
    // both at once, from the same import (same loaded library), interleaved
    let mut ra = Run::start(fmu, &a, "first");
    let mut rb = Run::start(fmu, &b, "second");
    for k in 0..INDEPENDENCE_STEPS {
        ra.step(k);
        rb.step(k);
    }
    let together = [ra.finish(), rb.finish()];
    if alone[0] == alone[1] {
        failures.push(format!(
            "{}: the two configurations give the same trace, the test would prove nothing",
            fmu.name()
        ));
    }
    for (i, (x, y)) in alone.iter().zip(&together).enumerate() {
        if let Some(d) = first_difference(fmu, x, y) {
            failures.push(format!("{}: instance {}: {d}", fmu.name(), i + 1));
        }
    }
}

#[test]
fn two_interleaved_instances_match_runs_alone() {
    let (failures, _) = on_every_fmu(independence_failures);
    assert!(
        failures.is_empty(),
        "interleaved instances are not independent:\n{}",
        failures.join("\n")
    );
}
