//! Tests of the FMI 2.0 layer, calling the exported functions directly.
//!
//! Two models: the crate's `test_lag` (through `fmi2Instantiate`, with a
//! real `resources/model.json` in a directory whose path holds spaces,
//! non-ASCII characters and '%'), and `Probe`, defined here and placed in an
//! [`Instance`] directly, which has every variable type and can be told to
//! discard, warn, fail, panic or output NaN, so that every reachable state
//! of the state machine can be entered.
//!
//! The logger: C variadic functions cannot be defined in stable Rust, so the
//! capturing logger is a 5-argument `extern "C"` fn transmuted to the
//! variadic type; see [`Fmi2CallbackLogger`] for why that is sound here. The
//! message arrives printf-escaped; the capture undoes `%%` to compare text.
#![allow(clippy::undocumented_unsafe_blocks)]

use std::any::Any;
use std::ffi::{CStr, CString};
use std::os::raw::{c_char, c_int, c_void};
use std::path::PathBuf;
use std::ptr;
use std::sync::Mutex;

use super::instance::{Instance, State};
use super::logger::FmiLogger;
use super::*;
use crate::description::guid_of;
use crate::registry::{
    Causality, EnumType, Initial, Registry, Values, VarSpec, VarType, Variability,
};
use crate::slave::{Category, Logger, ModelError, Severity, SimModel, StepOutcome};
use crate::units::u;

// ----- capturing logger -----------------------------------------------------------

#[derive(Debug, Clone)]
struct Msg {
    instance: String,
    status: c_int,
    category: String,
    /// The format string as received.
    raw: String,
    /// What printf would print.
    text: String,
}

#[derive(Default)]
struct Sink {
    msgs: Mutex<Vec<Msg>>,
}

unsafe fn lossy(p: *const c_char) -> String {
    if p.is_null() {
        "<NULL>".into()
    } else {
        CStr::from_ptr(p).to_string_lossy().into_owned()
    }
}

/// Must not panic: it is called from `extern "C"` context.
unsafe extern "C" fn capture(
    env: *mut c_void,
    name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    let sink = &*(env as *const Sink);
    let raw = lossy(message);
    let msg = Msg {
        instance: lossy(name),
        status,
        category: lossy(category),
        text: raw.replace("%%", "%"),
        raw,
    };
    if let Ok(mut g) = sink.msgs.lock() {
        g.push(msg);
    }
}

type Logger5 =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

fn logger_fn() -> Fmi2CallbackLogger {
    // SAFETY: see the module comment and Fmi2CallbackLogger.
    unsafe { std::mem::transmute::<Logger5, Fmi2CallbackLogger>(capture as Logger5) }
}

// ----- the test_lag FMU on disk ---------------------------------------------------

const MODEL_JSON: &str = r#"{"kind":"test_lag","model_identifier":"TestLag","parameters":{"tau":{"value":0.1,"unit":"s","provenance":"assumed"},"y0":{"value":0.0,"provenance":"assumed"}}}"#;

const TAU: u32 = 0;
const Y0: u32 = 1;
const U: u32 = 2;
const Y: u32 = 3;

/// Percent-encode a path for a file URI (RFC 3986 unreserved and '/' kept).
fn encode(path: &std::path::Path) -> String {
    use std::os::unix::ffi::OsStrExt;
    let mut s = String::new();
    for &b in path.as_os_str().as_bytes() {
        if b.is_ascii_alphanumeric() || b"-._~/".contains(&b) {
            s.push(b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}

/// An unpacked test_lag FMU: `<tmp>/apfmu tests ü 100%/<tag>/resources`.
struct Fmu {
    root: PathBuf,
    guid: CString,
    /// `file:/...`
    uri1: CString,
    /// `file:///...`
    uri3: CString,
}

impl Fmu {
    fn new(tag: &str) -> Fmu {
        let root = std::env::temp_dir()
            .join(format!("apfmu tests ü 100% {}", std::process::id()))
            .join(format!("{tag} dïr"));
        let res = root.join("resources");
        std::fs::create_dir_all(&res).unwrap();
        std::fs::write(res.join("model.json"), MODEL_JSON).unwrap();
        let enc = encode(&res);
        assert!(
            enc.contains("%20") && enc.contains("%25") && enc.contains("%C3%BC"),
            "{enc}"
        );
        Fmu {
            guid: CString::new(guid_of(MODEL_JSON.as_bytes())).unwrap(),
            uri1: CString::new(format!("file:{enc}")).unwrap(),
            uri3: CString::new(format!("file://{enc}")).unwrap(),
            root,
        }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.root);
        // The shared parent goes with the last test using it (fails while
        // others still have their directories there, which is fine).
        if let Some(parent) = self.root.parent() {
            let _ = std::fs::remove_dir(parent);
        }
    }
}

// ----- harness ------------------------------------------------------------------------

/// One instance plus its log sink; freed on drop.
struct H {
    c: Fmi2Component,
    sink: Box<Sink>,
}

fn callbacks(sink: &Sink) -> Fmi2CallbackFunctions {
    Fmi2CallbackFunctions {
        logger: Some(logger_fn()),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: sink as *const Sink as *mut c_void,
    }
}

fn env_of(sink: &Sink) -> *mut c_void {
    sink as *const Sink as *mut c_void
}

/// `fmi2Instantiate` with the given arguments; the instance (maybe NULL)
/// and its sink.
fn instantiate(name: &str, kind: Fmi2Type, guid: &CStr, uri: &CStr, logging_on: bool) -> H {
    let sink = Box::<Sink>::default();
    let c = {
        let cb = callbacks(&sink);
        let name = CString::new(name).unwrap();
        unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                kind,
                guid.as_ptr(),
                uri.as_ptr(),
                &cb,
                FMI2_FALSE,
                logging_on as c_int,
            )
        }
        // The name and the callback struct die here: the instance must
        // have copied what it needs.
    };
    H { c, sink }
}

fn lag(fmu: &Fmu) -> H {
    let h = instantiate(
        "lag inst ü %s",
        FMI2_CO_SIMULATION,
        &fmu.guid,
        &fmu.uri3,
        false,
    );
    assert!(!h.c.is_null(), "{:?}", h.msgs());
    h
}

impl Drop for H {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

impl H {
    /// The instance behind the C pointer (tests peek at its state). Like
    /// the importer, the test owns it through a raw pointer, hence `&self`.
    #[allow(clippy::mut_from_ref)]
    fn inst(&self) -> &mut Instance {
        unsafe { &mut *(self.c as *mut Instance) }
    }
    fn state(&self) -> State {
        self.inst().state
    }
    fn time(&self) -> f64 {
        self.inst().clock.time
    }
    fn msgs(&self) -> Vec<Msg> {
        self.sink.msgs.lock().unwrap().clone()
    }
    fn clear(&self) {
        self.sink.msgs.lock().unwrap().clear();
    }
    /// True if an error-status message holds every needle.
    fn logged_error(&self, needles: &[&str]) -> bool {
        self.msgs().iter().any(|m| {
            m.status == Fmi2Status::Error as c_int && needles.iter().all(|n| m.text.contains(n))
        })
    }
    fn logged(&self, needles: &[&str]) -> bool {
        self.msgs()
            .iter()
            .any(|m| needles.iter().all(|n| m.text.contains(n)))
    }
    fn gr(&self, vr: u32) -> (Fmi2Status, f64) {
        let mut x = f64::NAN;
        let s = unsafe { fmi2GetReal(self.c, &vr, 1, &mut x) };
        (s, x)
    }
    fn real(&self, vr: u32) -> f64 {
        let (s, x) = self.gr(vr);
        assert_eq!(s, Fmi2Status::Ok, "{:?}", self.msgs());
        x
    }
    fn sr(&self, vr: u32, x: f64) -> Fmi2Status {
        unsafe { fmi2SetReal(self.c, &vr, 1, &x) }
    }
    fn gi(&self, vr: u32) -> (Fmi2Status, i32) {
        let mut x = -99;
        let s = unsafe { fmi2GetInteger(self.c, &vr, 1, &mut x) };
        (s, x)
    }
    fn si(&self, vr: u32, x: i32) -> Fmi2Status {
        unsafe { fmi2SetInteger(self.c, &vr, 1, &x) }
    }
    fn gb(&self, vr: u32) -> (Fmi2Status, c_int) {
        let mut x = -99;
        let s = unsafe { fmi2GetBoolean(self.c, &vr, 1, &mut x) };
        (s, x)
    }
    fn sb(&self, vr: u32, x: c_int) -> Fmi2Status {
        unsafe { fmi2SetBoolean(self.c, &vr, 1, &x) }
    }
    fn gs(&self, vr: u32) -> (Fmi2Status, String) {
        let mut p: Fmi2String = ptr::null();
        let s = unsafe { fmi2GetString(self.c, &vr, 1, &mut p) };
        (s, unsafe { lossy(p) })
    }
    fn ss(&self, vr: u32, x: &str) -> Fmi2Status {
        let cs = CString::new(x).unwrap();
        let p = cs.as_ptr();
        unsafe { fmi2SetString(self.c, &vr, 1, &p) }
    }
    fn setup(&self) -> Fmi2Status {
        unsafe { fmi2SetupExperiment(self.c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0) }
    }
    fn enter(&self) -> Fmi2Status {
        unsafe { fmi2EnterInitializationMode(self.c) }
    }
    fn exit(&self) -> Fmi2Status {
        unsafe { fmi2ExitInitializationMode(self.c) }
    }
    fn init(&self) {
        assert_eq!(self.setup(), Fmi2Status::Ok, "{:?}", self.msgs());
        assert_eq!(self.enter(), Fmi2Status::Ok, "{:?}", self.msgs());
        assert_eq!(self.exit(), Fmi2Status::Ok, "{:?}", self.msgs());
    }
    fn step(&self, h: f64) -> Fmi2Status {
        unsafe { fmi2DoStep(self.c, self.time(), h, FMI2_TRUE) }
    }
    fn reset(&self) -> Fmi2Status {
        unsafe { fmi2Reset(self.c) }
    }
    fn get_state(&self) -> Fmi2FmuState {
        let mut s: Fmi2FmuState = ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut s) }, Fmi2Status::Ok);
        assert!(!s.is_null());
        s
    }
    fn serialize(&self, s: Fmi2FmuState) -> Vec<u8> {
        let mut n = 0usize;
        assert_eq!(
            unsafe { fmi2SerializedFMUstateSize(self.c, s, &mut n) },
            Fmi2Status::Ok
        );
        let mut buf = vec![0u8; n];
        assert_eq!(
            unsafe { fmi2SerializeFMUstate(self.c, s, buf.as_mut_ptr() as *mut Fmi2Byte, n) },
            Fmi2Status::Ok
        );
        buf
    }
    fn deserialize(&self, bytes: &[u8], slot: &mut Fmi2FmuState) -> Fmi2Status {
        unsafe {
            fmi2DeSerializeFMUstate(self.c, bytes.as_ptr() as *const Fmi2Byte, bytes.len(), slot)
        }
    }
    /// `n` steps of `h`, the output after each.
    fn run(&self, n: usize, h: f64) -> Vec<u64> {
        (0..n)
            .map(|_| {
                assert_eq!(self.step(h), Fmi2Status::Ok, "{:?}", self.msgs());
                self.real(Y).to_bits()
            })
            .collect()
    }
}

// ----- the Probe model ------------------------------------------------------------

mod pvr {
    pub const TAU: u32 = 0;
    pub const GAIN: u32 = 1;
    pub const U: u32 = 2;
    pub const Y: u32 = 3;
    pub const N: u32 = 4;
    pub const MODE: u32 = 5;
    pub const FLAG: u32 = 6;
    pub const LABEL: u32 = 7;
    pub const K2: u32 = 8;
    pub const C0: u32 = 9;
    pub const FAULT: u32 = 10;
}

/// What `Probe::do_step` does, by the `fault` input.
const FAULT_DISCARD: i32 = 1;
const FAULT_PANIC: i32 = 2;
const FAULT_NAN: i32 = 3;
const FAULT_ERROR: i32 = 4;
const FAULT_WARNING: i32 = 5;

/// `tau y' = gain u - y`, exact per step, with variables of every kind.
#[derive(Clone)]
struct Probe {
    reg: std::sync::Arc<Registry>,
    start: Values,
    values: Values,
    y: f64,
    changed: u32,
    updates: u32,
}

fn probe_registry() -> Registry {
    let mut k2 = VarSpec::real_parameter("k2", u("s"), 0.0, Variability::Fixed);
    k2.causality = Causality::CalculatedParameter;
    k2.initial = Some(Initial::Calculated);
    k2.start = None;
    let mut c0 = VarSpec::real_parameter("c0", u("1"), 7.0, Variability::Fixed);
    c0.causality = Causality::Local;
    c0.variability = Variability::Constant;
    c0.initial = Some(Initial::Exact);
    let mut label = VarSpec::string_parameter("label", "abc");
    label.causality = Causality::Input;
    label.variability = Variability::Discrete;
    label.initial = None;
    let mut flag = VarSpec::integer_parameter("flag", 0, Variability::Fixed);
    flag.var_type = VarType::Boolean;
    flag.causality = Causality::Input;
    flag.variability = Variability::Discrete;
    flag.initial = None;
    flag.start = Some(crate::registry::Start::Boolean(true));
    let mut fault = VarSpec::integer_parameter("fault", 0, Variability::Fixed);
    fault.causality = Causality::Input;
    fault.variability = Variability::Discrete;
    fault.initial = None;
    fault.min = Some(0.0);
    fault.max = Some(5.0);
    let specs = vec![
        VarSpec::real_parameter("tau", u("s"), 0.1, Variability::Fixed)
            .range(Some(1e-6), Some(1e6)),
        VarSpec::real_parameter("gain", u("1"), 1.0, Variability::Tunable)
            .range(Some(0.0), Some(10.0)),
        VarSpec::real_input("u", u("1"), 1.0).range(Some(-100.0), Some(100.0)),
        VarSpec::real_output("y", u("1")),
        VarSpec::integer_parameter("n", 3, Variability::Fixed).range(Some(1.0), Some(10.0)),
        VarSpec::enum_parameter("mode", 0, 1),
        flag,
        label,
        k2,
        c0,
        fault,
        VarSpec::integer_output("ok"),
    ];
    let modes = EnumType {
        name: "Mode".into(),
        description: "test choice".into(),
        items: vec![
            ("a".into(), "".into()),
            ("b".into(), "".into()),
            ("c".into(), "".into()),
        ],
    };
    Registry::build(specs, vec![modes]).unwrap()
}

impl Probe {
    fn new() -> Probe {
        let reg = probe_registry();
        let start = reg.start_values();
        Probe {
            reg: std::sync::Arc::new(reg),
            values: start.clone(),
            start,
            y: 0.0,
            changed: 0,
            updates: 0,
        }
    }
    fn r(&self, vr: u32) -> f64 {
        self.values.reals[self.reg.by_vr(vr).unwrap().slot]
    }
    fn set_y(&mut self, y: f64) {
        self.y = y;
        let s = self.reg.by_vr(pvr::Y).unwrap().slot;
        self.values.reals[s] = y;
    }
}

impl SimModel for Probe {
    fn registry(&self) -> &Registry {
        &self.reg
    }
    fn values(&self) -> &Values {
        &self.values
    }
    fn values_mut(&mut self) -> &mut Values {
        &mut self.values
    }
    fn setup_experiment(&mut self, _: Option<f64>, _: f64) {}
    fn update_initial(&mut self, _: &mut dyn Logger) -> Result<(), ModelError> {
        self.updates += 1;
        let k2 = 2.0 * self.r(pvr::TAU);
        let s = self.reg.by_vr(pvr::K2).unwrap().slot;
        self.values.reals[s] = k2;
        self.set_y(0.0);
        Ok(())
    }
    fn exit_initialization(&mut self, log: &mut dyn Logger) -> Result<(), ModelError> {
        self.update_initial(log)
    }
    fn parameters_changed(&mut self, _: &mut dyn Logger) -> Result<(), ModelError> {
        self.changed += 1;
        Ok(())
    }
    fn do_step(
        &mut self,
        _t: f64,
        h: f64,
        log: &mut dyn Logger,
    ) -> Result<StepOutcome, ModelError> {
        let fault = self.values.integers[self.reg.by_vr(pvr::FAULT).unwrap().slot];
        let target = self.r(pvr::GAIN) * self.r(pvr::U);
        let tau = self.r(pvr::TAU);
        let advance = |y: f64, dt: f64| target + (y - target) * (-dt / tau).exp();
        match fault {
            FAULT_DISCARD => {
                self.set_y(advance(self.y, h / 2.0));
                log.log(Severity::Info, Category::Events, "probe: stopping half way");
                Ok(StepOutcome::Discard {
                    last_successful_time: _t + h / 2.0,
                })
            }
            FAULT_PANIC => panic!("probe panics on purpose"),
            FAULT_NAN => {
                self.set_y(f64::NAN);
                Ok(StepOutcome::Ok)
            }
            FAULT_ERROR => Err(ModelError("probe refuses: 100% broken".into())),
            FAULT_WARNING => {
                self.set_y(advance(self.y, h));
                log.log(Severity::Warning, Category::Warning, "probe: rough step");
                Ok(StepOutcome::Warning)
            }
            _ => {
                // FAULT_NONE (0)
                self.set_y(advance(self.y, h));
                Ok(StepOutcome::Ok)
            }
        }
    }
    fn reset(&mut self) {
        self.values = self.start.clone();
        self.y = 0.0;
    }
    fn snapshot(&self) -> Box<dyn SimModel> {
        Box::new(self.clone())
    }
    fn restore(&mut self, from: &dyn SimModel) -> Result<(), ModelError> {
        let m = from
            .as_any()
            .downcast_ref::<Probe>()
            .ok_or_else(|| ModelError("not a probe".into()))?;
        *self = m.clone();
        Ok(())
    }
    fn serialize_state(&self) -> Vec<u8> {
        let mut w = crate::state_bytes::Writer::new("probe");
        w.values(&self.values);
        w.f64(self.y);
        w.finish()
    }
    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = crate::state_bytes::Reader::new(bytes, "probe")?;
        let values = r.values(&self.values)?;
        let y = r.f64()?;
        r.end()?;
        self.values = values;
        self.y = y;
        Ok(())
    }
    fn as_any(&self) -> &dyn Any {
        self
    }
}

const PROBE_GUID: &str = "{probe-guid}";

fn probe() -> H {
    let sink = Box::<Sink>::default();
    let log = FmiLogger::new(Some(logger_fn()), env_of(&sink), "probe", false);
    let inst = Instance::new(Box::new(Probe::new()), PROBE_GUID.into(), log);
    H {
        c: Box::into_raw(Box::new(inst)) as Fmi2Component,
        sink,
    }
}

fn probe_model(h: &H) -> &Probe {
    h.inst().model.as_any().downcast_ref::<Probe>().unwrap()
}

/// A probe instance brought into `state` the way an importer would.
fn probe_in(state: State) -> H {
    let h = probe();
    match state {
        State::Instantiated => {}
        State::InitializationMode => {
            assert_eq!(h.setup(), Fmi2Status::Ok);
            assert_eq!(h.enter(), Fmi2Status::Ok);
        }
        State::StepComplete => h.init(),
        State::StepFailed => {
            h.init();
            assert_eq!(h.si(pvr::FAULT, FAULT_DISCARD), Fmi2Status::Ok);
            assert_eq!(h.step(0.01), Fmi2Status::Discard);
        }
        State::Terminated => {
            h.init();
            assert_eq!(h.step(0.01), Fmi2Status::Ok);
            assert_eq!(unsafe { fmi2Terminate(h.c) }, Fmi2Status::Ok);
        }
        State::Error => {
            h.init();
            assert_eq!(
                unsafe { fmi2DoStep(h.c, 5.0, 0.01, FMI2_TRUE) },
                Fmi2Status::Error
            );
        }
        State::Fatal => {
            h.init();
            assert_eq!(h.si(pvr::FAULT, FAULT_PANIC), Fmi2Status::Ok);
            assert_eq!(h.step(0.01), Fmi2Status::Fatal);
        }
        State::StepInProgress | State::StepCanceled => unreachable!("never entered"),
    }
    assert_eq!(h.state(), state, "{:?}", h.msgs());
    h.clear();
    h
}

// ----- instantiation --------------------------------------------------------------

#[test]
fn instantiate_accepts_every_uri_spelling() {
    let fmu = Fmu::new("uri");
    let local = CString::new(
        fmu.uri3
            .to_str()
            .unwrap()
            .replacen("file://", "file://localhost", 1),
    )
    .unwrap();
    for uri in [&fmu.uri1, &fmu.uri3, &local] {
        let h = instantiate("x", FMI2_CO_SIMULATION, &fmu.guid, uri, false);
        assert!(!h.c.is_null(), "{uri:?}: {:?}", h.msgs());
    }
}

#[test]
fn instance_name_and_environment_are_kept() {
    let fmu = Fmu::new("name");
    let h = lag(&fmu);
    // An error after instantiation: the logger gets our environment (the
    // sink) and the copied name, though the caller's string is gone.
    assert_eq!(h.gr(Y).0, Fmi2Status::Error);
    let m = h.msgs();
    assert!(!m.is_empty());
    assert!(m.iter().all(|m| m.instance == "lag inst ü %s"), "{m:?}");
}

#[test]
fn wrong_guid_gives_null_and_names_both() {
    let fmu = Fmu::new("guid");
    let bad = c"{00000000-0000-0000-0000-000000000000}";
    let h = instantiate("x", FMI2_CO_SIMULATION, bad, &fmu.uri1, false);
    assert!(h.c.is_null());
    assert!(
        h.logged_error(&[
            "GUID mismatch",
            bad.to_str().unwrap(),
            fmu.guid.to_str().unwrap()
        ]),
        "{:?}",
        h.msgs()
    );
}

#[test]
fn null_callbacks_give_null() {
    let fmu = Fmu::new("nullcb");
    let c = unsafe {
        fmi2Instantiate(
            c"x".as_ptr(),
            FMI2_CO_SIMULATION,
            fmu.guid.as_ptr(),
            fmu.uri1.as_ptr(),
            ptr::null(),
            0,
            1,
        )
    };
    assert!(c.is_null());
    // A struct without logger is accepted: the instance just cannot log.
    let cb = Fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: ptr::null_mut(),
    };
    let c = unsafe {
        fmi2Instantiate(
            c"x".as_ptr(),
            FMI2_CO_SIMULATION,
            fmu.guid.as_ptr(),
            fmu.uri1.as_ptr(),
            &cb,
            0,
            1,
        )
    };
    assert!(!c.is_null());
    unsafe {
        assert_eq!(fmi2GetReal(c, &Y, 1, &mut 0.0), Fmi2Status::Error); // logs into the void
        fmi2FreeInstance(c);
    }
}

#[test]
fn model_exchange_and_bad_arguments_give_null_with_reason() {
    let fmu = Fmu::new("args");
    let h = instantiate("x", FMI2_MODEL_EXCHANGE, &fmu.guid, &fmu.uri1, false);
    assert!(h.c.is_null());
    assert!(h.logged_error(&["fmi2Instantiate", "fmi2ModelExchange", "Co-Simulation only"]));
    let h = instantiate("x", 7, &fmu.guid, &fmu.uri1, false);
    assert!(h.c.is_null());
    assert!(h.logged_error(&["fmuType 7"]));
    let h = instantiate("", FMI2_CO_SIMULATION, &fmu.guid, &fmu.uri1, false);
    assert!(h.c.is_null());
    assert!(h.logged_error(&["instanceName"]));
    let h = instantiate(
        "x",
        FMI2_CO_SIMULATION,
        &fmu.guid,
        c"http://example.com/r",
        false,
    );
    assert!(h.c.is_null());
    assert!(h.logged_error(&["http://example.com/r", "not a file: URI"]));
    let missing = CString::new(format!("{}/nowhere", fmu.uri3.to_str().unwrap())).unwrap();
    let h = instantiate("x", FMI2_CO_SIMULATION, &fmu.guid, &missing, false);
    assert!(h.c.is_null());
    assert!(
        h.logged_error(&["cannot read", "nowhere/model.json"]),
        "{:?}",
        h.msgs()
    );
    // NULL GUID and location.
    let sink = Sink::default();
    let cb = callbacks(&sink);
    let c = unsafe {
        fmi2Instantiate(
            c"x".as_ptr(),
            FMI2_CO_SIMULATION,
            ptr::null(),
            fmu.uri1.as_ptr(),
            &cb,
            0,
            0,
        )
    };
    assert!(c.is_null());
    let c = unsafe {
        fmi2Instantiate(
            c"x".as_ptr(),
            FMI2_CO_SIMULATION,
            fmu.guid.as_ptr(),
            ptr::null(),
            &cb,
            0,
            0,
        )
    };
    assert!(c.is_null());
    let m = sink.msgs.lock().unwrap();
    assert!(
        m[0].text.contains("fmuGUID is NULL") && m[1].text.contains("fmuResourceLocation is NULL"),
        "{m:?}"
    );
}

#[test]
fn log_messages_are_printf_escaped() {
    let fmu = Fmu::new("escape");
    let bad = c"{bad%sguid}";
    let h = instantiate("x", FMI2_CO_SIMULATION, bad, &fmu.uri1, false);
    assert!(h.c.is_null());
    let m = &h.msgs()[0];
    // Every '%' (in the GUID and in the path) doubled, nothing else changed.
    assert!(
        m.raw.contains("{bad%%sguid}") && m.raw.contains("100%% "),
        "{}",
        m.raw
    );
    assert!(!m.raw.replace("%%", "").contains('%'));
    assert!(m.text.contains("{bad%sguid}"));
    assert_eq!(m.category, "logStatusError");
}

#[test]
fn types_platform_and_version() {
    unsafe {
        assert_eq!(
            CStr::from_ptr(fmi2GetTypesPlatform()).to_str().unwrap(),
            "default"
        );
        assert_eq!(CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(), "2.0");
    }
}

// ----- call sequence --------------------------------------------------------------------

#[test]
fn getters_before_initialization_mode_are_errors() {
    let fmu = Fmu::new("early_get");
    let h = lag(&fmu);
    let (s, _) = h.gr(TAU);
    assert_eq!(s, Fmi2Status::Error);
    assert!(
        h.logged_error(&["fmi2GetReal: illegal call sequence in state instantiated"]),
        "{:?}",
        h.msgs()
    );
    assert_eq!(h.state(), State::Error);
    // After an error only reset (or free) brings it back.
    assert_eq!(h.setup(), Fmi2Status::Error);
    assert_eq!(h.reset(), Fmi2Status::Ok);
    h.init();
    assert_eq!(h.real(TAU), 0.1);
}

#[test]
fn do_step_before_exit_initialization_is_an_error() {
    let fmu = Fmu::new("early_step");
    let h = lag(&fmu);
    assert_eq!(h.step(0.01), Fmi2Status::Error);
    assert!(h.logged_error(&["fmi2DoStep: illegal call sequence in state instantiated"]));
    h.reset();
    h.setup();
    h.enter();
    assert_eq!(h.step(0.01), Fmi2Status::Error);
    assert!(h.logged_error(&["fmi2DoStep: illegal call sequence in state initializationMode"]));
}

/// Every function, with valid arguments, against the FMI 2.0 Co-Simulation
/// call-sequence table. The allowed sets are written out here from the
/// standard, independently of the implementation's masks.
#[test]
fn call_sequence_matrix() {
    use State::*;
    const REACHABLE: [State; 7] = [
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
        Fatal,
    ];
    const ALL_LIVE: &[State] = &[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ];
    const GETTERS: &[State] = &[
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ];
    const SETTERS: &[State] = &[Instantiated, InitializationMode, StepComplete];
    const STATUS: &[State] = &[StepComplete, StepFailed, Terminated];

    type Call = Box<dyn Fn(&H, Fmi2FmuState, &[u8]) -> Fmi2Status>;
    // (name, allowed states, status when allowed, message when allowed)
    let mut table: Vec<(&str, &[State], Fmi2Status, &str, Call)> = Vec::new();
    macro_rules! row {
        ($name:literal, $allowed:expr, $want:expr, $note:literal, $f:expr) => {
            table.push(($name, $allowed, $want, $note, Box::new($f)))
        };
    }
    use Fmi2Status as S;
    row!(
        "fmi2SetDebugLogging",
        ALL_LIVE,
        S::Ok,
        "",
        |h, _, _| unsafe { fmi2SetDebugLogging(h.c, 0, 0, ptr::null()) }
    );
    row!(
        "fmi2SetupExperiment",
        &[Instantiated],
        S::Ok,
        "",
        |h, _, _| h.setup()
    );
    row!(
        "fmi2EnterInitializationMode",
        &[Instantiated],
        S::Ok,
        "",
        |h, _, _| h.enter()
    );
    row!(
        "fmi2ExitInitializationMode",
        &[InitializationMode],
        S::Ok,
        "",
        |h, _, _| h.exit()
    );
    row!(
        "fmi2Terminate",
        &[StepComplete, StepFailed],
        S::Ok,
        "",
        |h, _, _| unsafe { fmi2Terminate(h.c) }
    );
    row!("fmi2Reset", ALL_LIVE, S::Ok, "", |h, _, _| h.reset());
    row!("fmi2GetReal", GETTERS, S::Ok, "", |h, _, _| h.gr(pvr::Y).0);
    row!("fmi2GetInteger", GETTERS, S::Ok, "", |h, _, _| h
        .gi(pvr::N)
        .0);
    row!("fmi2GetBoolean", GETTERS, S::Ok, "", |h, _, _| h
        .gb(pvr::FLAG)
        .0);
    row!("fmi2GetString", GETTERS, S::Ok, "", |h, _, _| h
        .gs(pvr::LABEL)
        .0);
    row!("fmi2SetReal", SETTERS, S::Ok, "", |h, _, _| h
        .sr(pvr::U, 2.0));
    row!("fmi2SetInteger", SETTERS, S::Ok, "", |h, _, _| h
        .si(pvr::FAULT, 0));
    row!("fmi2SetBoolean", SETTERS, S::Ok, "", |h, _, _| h
        .sb(pvr::FLAG, 1));
    row!("fmi2SetString", SETTERS, S::Ok, "", |h, _, _| h
        .ss(pvr::LABEL, "z"));
    row!("fmi2GetFMUstate", ALL_LIVE, S::Ok, "", |h, _, _| {
        let mut s = ptr::null_mut();
        unsafe { fmi2GetFMUstate(h.c, &mut s) }
    });
    row!("fmi2SetFMUstate", ALL_LIVE, S::Ok, "", |h, st, _| unsafe {
        fmi2SetFMUstate(h.c, st)
    });
    row!("fmi2FreeFMUstate", ALL_LIVE, S::Ok, "", |h, st, _| {
        let mut st = st;
        unsafe { fmi2FreeFMUstate(h.c, &mut st) }
    });
    row!(
        "fmi2SerializedFMUstateSize",
        ALL_LIVE,
        S::Ok,
        "",
        |h, st, _| unsafe { fmi2SerializedFMUstateSize(h.c, st, &mut 0) }
    );
    row!("fmi2SerializeFMUstate", ALL_LIVE, S::Ok, "", |h, st, _| {
        let mut buf = vec![0 as Fmi2Byte; 4096];
        unsafe { fmi2SerializeFMUstate(h.c, st, buf.as_mut_ptr(), buf.len()) }
    });
    row!(
        "fmi2DeSerializeFMUstate",
        ALL_LIVE,
        S::Ok,
        "",
        |h, _, bytes| {
            let mut s = ptr::null_mut();
            h.deserialize(bytes, &mut s)
        }
    );
    row!(
        "fmi2GetDirectionalDerivative",
        GETTERS,
        S::Error,
        "not supported",
        |h, _, _| unsafe {
            let mut d = 0.0;
            fmi2GetDirectionalDerivative(h.c, &pvr::Y, 1, &pvr::U, 1, &1.0, &mut d)
        }
    );
    row!(
        "fmi2SetRealInputDerivatives",
        SETTERS,
        S::Error,
        "not supported",
        |h, _, _| unsafe { fmi2SetRealInputDerivatives(h.c, &pvr::U, 1, &1, &1.0) }
    );
    row!(
        "fmi2GetRealOutputDerivatives",
        &[StepComplete, StepFailed, Terminated, Error],
        S::Error,
        "not supported",
        |h, _, _| unsafe { fmi2GetRealOutputDerivatives(h.c, &pvr::Y, 1, &1, &mut 0.0) }
    );
    row!("fmi2DoStep", &[StepComplete], S::Ok, "", |h, _, _| h
        .step(0.01));
    row!("fmi2CancelStep", &[], S::Ok, "", |h, _, _| unsafe {
        fmi2CancelStep(h.c)
    });
    row!(
        "fmi2GetStatus",
        STATUS,
        S::Discard,
        "no asynchronous step",
        |h, _, _| {
            let mut v = Fmi2Status::Ok;
            unsafe { fmi2GetStatus(h.c, FMI2_DO_STEP_STATUS, &mut v) }
        }
    );
    row!("fmi2GetRealStatus", STATUS, S::Ok, "", |h, _, _| unsafe {
        fmi2GetRealStatus(h.c, FMI2_LAST_SUCCESSFUL_TIME, &mut 0.0)
    });
    row!(
        "fmi2GetIntegerStatus",
        STATUS,
        S::Discard,
        "no status of kind",
        |h, _, _| unsafe { fmi2GetIntegerStatus(h.c, FMI2_LAST_SUCCESSFUL_TIME, &mut 0) }
    );
    row!(
        "fmi2GetBooleanStatus",
        STATUS,
        S::Ok,
        "",
        |h, _, _| unsafe { fmi2GetBooleanStatus(h.c, FMI2_TERMINATED, &mut 0) }
    );
    row!(
        "fmi2GetStringStatus",
        STATUS,
        S::Discard,
        "no asynchronous step",
        |h, _, _| {
            let mut p: Fmi2String = ptr::null();
            unsafe { fmi2GetStringStatus(h.c, FMI2_PENDING_STATUS, &mut p) }
        }
    );
    // Model Exchange: never legal on a Co-Simulation instance.
    let me = "Model Exchange is not supported";
    row!("fmi2EnterEventMode", &[], S::Ok, "", |h, _, _| unsafe {
        fmi2EnterEventMode(h.c)
    });
    row!("fmi2NewDiscreteStates", &[], S::Ok, "", |h, _, _| unsafe {
        let mut e = std::mem::zeroed::<Fmi2EventInfo>();
        fmi2NewDiscreteStates(h.c, &mut e)
    });
    row!(
        "fmi2EnterContinuousTimeMode",
        &[],
        S::Ok,
        "",
        |h, _, _| unsafe { fmi2EnterContinuousTimeMode(h.c) }
    );
    row!(
        "fmi2CompletedIntegratorStep",
        &[],
        S::Ok,
        "",
        |h, _, _| unsafe { fmi2CompletedIntegratorStep(h.c, 1, &mut 0, &mut 0) }
    );
    row!("fmi2SetTime", &[], S::Ok, "", |h, _, _| unsafe {
        fmi2SetTime(h.c, 0.0)
    });
    row!(
        "fmi2SetContinuousStates",
        &[],
        S::Ok,
        "",
        |h, _, _| unsafe { fmi2SetContinuousStates(h.c, &0.0, 1) }
    );
    row!("fmi2GetDerivatives", &[], S::Ok, "", |h, _, _| unsafe {
        fmi2GetDerivatives(h.c, &mut 0.0, 1)
    });
    row!("fmi2GetEventIndicators", &[], S::Ok, "", |h, _, _| unsafe {
        fmi2GetEventIndicators(h.c, &mut 0.0, 1)
    });
    row!(
        "fmi2GetContinuousStates",
        &[],
        S::Ok,
        "",
        |h, _, _| unsafe { fmi2GetContinuousStates(h.c, &mut 0.0, 1) }
    );
    row!(
        "fmi2GetNominalsOfContinuousStates",
        &[],
        S::Ok,
        "",
        |h, _, _| unsafe { fmi2GetNominalsOfContinuousStates(h.c, &mut 0.0, 1) }
    );
    let me_names = [
        "fmi2EnterEventMode",
        "fmi2NewDiscreteStates",
        "fmi2EnterContinuousTimeMode",
        "fmi2CompletedIntegratorStep",
        "fmi2SetTime",
        "fmi2SetContinuousStates",
        "fmi2GetDerivatives",
        "fmi2GetEventIndicators",
        "fmi2GetContinuousStates",
        "fmi2GetNominalsOfContinuousStates",
    ];
    assert_eq!(
        table.len() + 4,
        44,
        "every FMI 2.0 function but version, platform, instantiate, free"
    );

    let mut cells = 0;
    for (name, allowed, want, note, call) in &table {
        for state in REACHABLE {
            // A fresh instance per cell: an illegal call moves it to `error`.
            let h = probe_in(state);
            // A state to set/serialize, taken by a sibling instance would be
            // foreign, so take it here when legal, else smuggle one in.
            let st = {
                let inst = h.inst();
                let saved = inst.state;
                inst.state = StepComplete;
                let s = h.get_state();
                inst.state = saved;
                s
            };
            let bytes = {
                let inst = h.inst();
                let saved = inst.state;
                inst.state = StepComplete;
                let b = h.serialize(st);
                inst.state = saved;
                b
            };
            h.clear();
            let got = call(&h, st, &bytes);
            let msgs = h.msgs();
            let is_me = me_names.contains(name);
            if allowed.contains(&state) {
                assert_eq!(got, *want, "{name} in {}: {msgs:?}", state.name());
                assert!(
                    !msgs
                        .iter()
                        .any(|m| m.text.contains("illegal call sequence")),
                    "{name} in {}: {msgs:?}",
                    state.name()
                );
                if !note.is_empty() {
                    assert!(
                        msgs.iter().any(|m| m.text.contains(note)),
                        "{name} in {}: {msgs:?}",
                        state.name()
                    );
                }
            } else if is_me && state != Fatal {
                assert_eq!(got, Fmi2Status::Error, "{name} in {}", state.name());
                assert!(
                    h.logged_error(&[name, me]),
                    "{name} in {}: {msgs:?}",
                    state.name()
                );
                assert_eq!(h.state(), Error);
            } else {
                assert_eq!(got, Fmi2Status::Error, "{name} in {}", state.name());
                let line = format!("{name}: illegal call sequence in state {}", state.name());
                assert!(
                    h.logged_error(&[&line]),
                    "{name} in {}: {msgs:?}",
                    state.name()
                );
                assert_eq!(
                    h.state(),
                    if state == Fatal { Fatal } else { Error },
                    "{name}"
                );
            }
            cells += 1;
        }
    }
    assert_eq!(cells, table.len() * REACHABLE.len());
}

#[test]
fn free_instance_is_safe_in_every_state_and_with_null() {
    unsafe { fmi2FreeInstance(ptr::null_mut()) };
    for s in [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
        State::Error,
        State::Fatal,
    ] {
        let mut h = probe_in(s);
        if s != State::Fatal {
            h.get_state(); // owned states are freed with the instance
        }
        unsafe { fmi2FreeInstance(h.c) };
        h.c = ptr::null_mut();
    }
}

#[test]
fn null_component_is_an_error_everywhere() {
    let c = ptr::null_mut();
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            Fmi2Status::Error
        );
        assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Error);
        assert_eq!(fmi2ExitInitializationMode(c), Fmi2Status::Error);
        assert_eq!(fmi2DoStep(c, 0.0, 1.0, 0), Fmi2Status::Error);
        assert_eq!(fmi2GetReal(c, &0, 1, &mut 0.0), Fmi2Status::Error);
        assert_eq!(fmi2SetReal(c, &0, 1, &0.0), Fmi2Status::Error);
        assert_eq!(fmi2Reset(c), Fmi2Status::Error);
        assert_eq!(fmi2Terminate(c), Fmi2Status::Error);
        assert_eq!(fmi2SetDebugLogging(c, 1, 0, ptr::null()), Fmi2Status::Error);
        assert_eq!(fmi2GetFMUstate(c, &mut ptr::null_mut()), Fmi2Status::Error);
        assert_eq!(fmi2GetDerivatives(c, &mut 0.0, 1), Fmi2Status::Error);
        assert_eq!(
            fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut 0.0),
            Fmi2Status::Error
        );
    }
}

#[test]
fn getters_stay_legal_after_terminate_and_error() {
    let h = probe_in(State::Terminated);
    assert_eq!(h.gr(pvr::Y).0, Fmi2Status::Ok);
    assert_eq!(h.gs(pvr::LABEL), (Fmi2Status::Ok, "abc".to_string()));
    let h = probe_in(State::Error);
    assert_eq!(h.gr(pvr::TAU), (Fmi2Status::Ok, 0.1));
}

// ----- values ------------------------------------------------------------------------------

#[test]
fn defaults_read_back_as_start_values() {
    let fmu = Fmu::new("defaults");
    let h = lag(&fmu);
    assert_eq!(h.setup(), Fmi2Status::Ok);
    assert_eq!(h.enter(), Fmi2Status::Ok);
    assert_eq!(h.real(TAU), 0.1);
    assert_eq!(h.real(Y0), 0.0);
    assert_eq!(h.real(U), 1.0);
    assert_eq!(h.real(Y), 0.0);
    // Several at once.
    let vrs = [TAU, Y0, U, Y];
    let mut out = [f64::NAN; 4];
    assert_eq!(
        unsafe { fmi2GetReal(h.c, vrs.as_ptr(), 4, out.as_mut_ptr()) },
        Fmi2Status::Ok
    );
    assert_eq!(out, [0.1, 0.0, 1.0, 0.0]);
    let p = probe_in(State::InitializationMode);
    assert_eq!(p.gi(pvr::N), (Fmi2Status::Ok, 3));
    assert_eq!(p.gi(pvr::MODE), (Fmi2Status::Ok, 1));
    assert_eq!(p.gb(pvr::FLAG), (Fmi2Status::Ok, FMI2_TRUE));
    assert_eq!(p.gs(pvr::LABEL), (Fmi2Status::Ok, "abc".into()));
    assert_eq!(p.gr(pvr::K2), (Fmi2Status::Ok, 0.2));
    assert_eq!(p.gr(pvr::C0), (Fmi2Status::Ok, 7.0));
}

#[test]
fn set_get_round_trips() {
    let fmu = Fmu::new("roundtrip");
    let h = lag(&fmu);
    assert_eq!(h.sr(TAU, 0.25), Fmi2Status::Ok); // instantiated
    assert_eq!(h.setup(), Fmi2Status::Ok);
    assert_eq!(h.enter(), Fmi2Status::Ok);
    let vrs = [Y0, U];
    let vals = [0.5, -3.0];
    assert_eq!(
        unsafe { fmi2SetReal(h.c, vrs.as_ptr(), 2, vals.as_ptr()) },
        Fmi2Status::Ok
    );
    assert_eq!((h.real(TAU), h.real(Y0), h.real(U)), (0.25, 0.5, -3.0));

    let p = probe_in(State::Instantiated);
    assert_eq!(p.si(pvr::N, 7), Fmi2Status::Ok);
    assert_eq!(p.si(pvr::MODE, 3), Fmi2Status::Ok);
    assert_eq!(p.sb(pvr::FLAG, 42), Fmi2Status::Ok); // any non-zero is true
    assert_eq!(p.ss(pvr::LABEL, "grüße 100%"), Fmi2Status::Ok);
    assert_eq!(p.setup(), Fmi2Status::Ok);
    assert_eq!(p.enter(), Fmi2Status::Ok);
    assert_eq!(p.gi(pvr::N), (Fmi2Status::Ok, 7));
    assert_eq!(p.gi(pvr::MODE), (Fmi2Status::Ok, 3));
    assert_eq!(p.gb(pvr::FLAG), (Fmi2Status::Ok, FMI2_TRUE));
    assert_eq!(p.sb(pvr::FLAG, 0), Fmi2Status::Ok);
    assert_eq!(p.gb(pvr::FLAG), (Fmi2Status::Ok, FMI2_FALSE));
    assert_eq!(p.gs(pvr::LABEL), (Fmi2Status::Ok, "grüße 100%".into()));
}

#[test]
fn get_string_pointers_stay_valid_until_the_next_call() {
    let p = probe_in(State::InitializationMode);
    let vrs = [pvr::LABEL, pvr::LABEL];
    let mut out = [ptr::null::<c_char>(); 2];
    assert_eq!(
        unsafe { fmi2GetString(p.c, vrs.as_ptr(), 2, out.as_mut_ptr()) },
        Fmi2Status::Ok
    );
    // Other calls in between do not invalidate them.
    assert_eq!(p.gr(pvr::Y).0, Fmi2Status::Ok);
    assert_eq!(p.sr(pvr::U, 3.0), Fmi2Status::Ok);
    unsafe {
        assert_eq!(CStr::from_ptr(out[0]).to_str().unwrap(), "abc");
        assert_eq!(CStr::from_ptr(out[1]).to_str().unwrap(), "abc");
    }
}

#[test]
fn nan_and_inf_are_refused_naming_the_variable() {
    let fmu = Fmu::new("nan");
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let h = lag(&fmu);
        h.init();
        assert_eq!(h.sr(U, bad), Fmi2Status::Error);
        assert!(
            h.logged_error(&["fmi2SetReal", "'u'", "finite"]),
            "{:?}",
            h.msgs()
        );
        assert_eq!(h.state(), State::Error);
        assert_eq!(h.real(U), 1.0, "nothing written");
    }
}

#[test]
fn a_failing_set_writes_nothing() {
    let p = probe_in(State::InitializationMode);
    let vrs = [pvr::U, pvr::TAU, pvr::Y];
    let vals = [5.0, 0.3, 1.0];
    assert_eq!(
        unsafe { fmi2SetReal(p.c, vrs.as_ptr(), 3, vals.as_ptr()) },
        Fmi2Status::Error
    );
    assert!(p.logged_error(&["'y'", "output"]));
    assert_eq!(p.gr(pvr::U), (Fmi2Status::Ok, 1.0));
    assert_eq!(p.gr(pvr::TAU), (Fmi2Status::Ok, 0.1));
}

#[test]
fn bad_value_references_types_and_pointers() {
    let fmu = Fmu::new("badvr");
    let h = lag(&fmu);
    h.init();
    assert_eq!(h.gr(99).0, Fmi2Status::Error);
    assert!(
        h.logged_error(&["fmi2GetReal", "value reference 99", "valid: 0 .. 3"]),
        "{:?}",
        h.msgs()
    );
    h.reset();
    h.init();
    assert_eq!(h.sr(1234, 1.0), Fmi2Status::Error);
    assert!(h.logged_error(&["fmi2SetReal", "value reference 1234"]));
    h.reset();
    h.init();
    assert_eq!(h.gi(TAU).0, Fmi2Status::Error);
    assert!(
        h.logged_error(&["fmi2GetInteger", "'tau'", "Real", "use fmi2GetReal"]),
        "{:?}",
        h.msgs()
    );
    h.reset();
    h.init();
    assert_eq!(h.si(U, 1), Fmi2Status::Error);
    assert!(h.logged_error(&["fmi2SetInteger", "'u'", "use fmi2SetReal"]));
    // nvr == 0: nothing to do, NULL arrays fine.
    h.reset();
    h.init();
    unsafe {
        assert_eq!(
            fmi2GetReal(h.c, ptr::null(), 0, ptr::null_mut()),
            Fmi2Status::Ok
        );
        assert_eq!(
            fmi2SetReal(h.c, ptr::null(), 0, ptr::null()),
            Fmi2Status::Ok
        );
        assert_eq!(
            fmi2GetString(h.c, ptr::null(), 0, ptr::null_mut()),
            Fmi2Status::Ok
        );
    }
    // NULL arrays with nvr > 0.
    unsafe {
        assert_eq!(
            fmi2GetReal(h.c, ptr::null(), 1, &mut 0.0),
            Fmi2Status::Error
        );
        assert!(h.logged_error(&["fmi2GetReal", "vr[] is NULL"]));
        h.reset();
        h.init();
        assert_eq!(fmi2SetReal(h.c, &U, 1, ptr::null()), Fmi2Status::Error);
        assert!(h.logged_error(&["fmi2SetReal", "value[] is NULL"]));
    }
    let p = probe_in(State::InitializationMode);
    let np: Fmi2String = ptr::null();
    assert_eq!(
        unsafe { fmi2SetString(p.c, &pvr::LABEL, 1, &np) },
        Fmi2Status::Error
    );
    assert!(p.logged_error(&["fmi2SetString", "value[0]", "NULL"]));
}

#[test]
fn ranges_are_errors_for_parameters_and_inputs() {
    let p = probe_in(State::InitializationMode);
    assert_eq!(p.sr(pvr::TAU, -1.0), Fmi2Status::Error);
    assert!(
        p.logged_error(&["'tau'", "-1 s", "allowed 0.000001 .. 1000000 s"]),
        "{:?}",
        p.msgs()
    );
    // Inputs outside their declared min/max are errors too (a negative
    // absolute pressure is no operating point), and nothing is written.
    let p = probe_in(State::StepComplete);
    assert_eq!(p.sr(pvr::U, 250.0), Fmi2Status::Error);
    assert!(
        p.logged_error(&["'u' = 250", "-100 .. 100"]),
        "{:?}",
        p.msgs()
    );
    let p = probe_in(State::Instantiated);
    assert_eq!(p.si(pvr::N, 11), Fmi2Status::Error);
    assert!(p.logged_error(&["'n' = 11", "allowed 1 .. 10"]));
    let p = probe_in(State::StepComplete);
    assert_eq!(p.si(pvr::FAULT, 9), Fmi2Status::Error);
}

#[test]
fn enumerations_must_name_an_item() {
    for bad in [0, 4, -1] {
        let p = probe_in(State::Instantiated);
        assert_eq!(p.si(pvr::MODE, bad), Fmi2Status::Error);
        assert!(
            p.logged_error(&["'mode'", "enumeration 'Mode'", "1 = a, 2 = b, 3 = c"]),
            "{:?}",
            p.msgs()
        );
    }
    let p = probe_in(State::Instantiated);
    assert_eq!(p.si(pvr::MODE, 2), Fmi2Status::Ok);
}

#[test]
fn what_can_be_set_when() {
    use State::*;
    // (vr, settable in instantiated, initializationMode, stepComplete)
    let cases: [(u32, [bool; 3]); 8] = [
        (pvr::TAU, [true, true, false]),  // fixed parameter
        (pvr::GAIN, [true, true, true]),  // tunable parameter
        (pvr::U, [true, true, true]),     // input
        (pvr::Y, [false, false, false]),  // output
        (pvr::K2, [false, false, false]), // calculated parameter
        (pvr::C0, [false, false, false]), // constant
        (pvr::N, [true, true, false]),    // fixed integer parameter
        (pvr::FAULT, [true, true, true]), // integer input
    ];
    for (vr, ok) in cases {
        for (i, state) in [Instantiated, InitializationMode, StepComplete]
            .into_iter()
            .enumerate()
        {
            let p = probe_in(state);
            let s = if vr == pvr::N || vr == pvr::FAULT {
                p.si(vr, 1)
            } else {
                let x = if vr == pvr::GAIN { 2.0 } else { 0.5 };
                p.sr(vr, x)
            };
            let name = p.inst().model.registry().by_vr(vr).unwrap().name.clone();
            if ok[i] {
                assert_eq!(
                    s,
                    Fmi2Status::Ok,
                    "{name} in {}: {:?}",
                    state.name(),
                    p.msgs()
                );
            } else {
                assert_eq!(s, Fmi2Status::Error, "{name} in {}", state.name());
                assert!(
                    p.logged_error(&[&format!("'{name}'"), "cannot be set"]),
                    "{:?}",
                    p.msgs()
                );
            }
        }
    }
    // A tunable parameter set after initialization reaches the model.
    let p = probe_in(StepComplete);
    assert_eq!(probe_model(&p).changed, 0);
    assert_eq!(p.sr(pvr::GAIN, 2.0), Fmi2Status::Ok);
    assert_eq!(probe_model(&p).changed, 1);
    assert_eq!(p.sr(pvr::U, 2.0), Fmi2Status::Ok);
    assert_eq!(
        probe_model(&p).changed,
        1,
        "inputs do not trigger parameters_changed"
    );
}

#[test]
fn update_initial_keeps_getters_consistent_in_initialization_mode() {
    let fmu = Fmu::new("update");
    let h = lag(&fmu);
    h.setup();
    h.enter();
    assert_eq!(h.real(Y), 0.0);
    assert_eq!(h.sr(Y0, 2.5), Fmi2Status::Ok);
    assert_eq!(h.real(Y), 2.5, "y follows y0 before exit");
    h.exit();
    assert_eq!(h.real(Y), 2.5);
    let p = probe_in(State::InitializationMode);
    let n = probe_model(&p).updates;
    p.gr(pvr::K2);
    assert_eq!(probe_model(&p).updates, n, "no recompute without a set");
    p.sr(pvr::TAU, 0.3);
    assert_eq!(p.gr(pvr::K2), (Fmi2Status::Ok, 0.6));
    assert_eq!(probe_model(&p).updates, n + 1);
}

#[test]
fn setup_experiment_checks_its_arguments() {
    for (tol, start, stop, needle) in [
        (0.0, 0.0, None, "tolerance = 0"),
        (f64::NAN, 0.0, None, "tolerance = NaN"),
        (1e-6, f64::INFINITY, None, "startTime = inf"),
        (1e-6, 1.0, Some(0.5), "stopTime = 0.5"),
    ] {
        let p = probe();
        let s = unsafe {
            fmi2SetupExperiment(
                p.c,
                1,
                tol,
                start,
                stop.is_some() as c_int,
                stop.unwrap_or(0.0),
            )
        };
        assert_eq!(s, Fmi2Status::Error);
        assert!(
            p.logged_error(&["fmi2SetupExperiment", needle]),
            "{:?}",
            p.msgs()
        );
    }
    // Start time and stop time are honoured.
    let p = probe();
    assert_eq!(
        unsafe { fmi2SetupExperiment(p.c, 1, 1e-6, 2.0, 1, 2.02) },
        Fmi2Status::Ok
    );
    p.enter();
    p.exit();
    assert_eq!(p.time(), 2.0);
    assert_eq!(p.step(0.01), Fmi2Status::Ok);
    assert_eq!(p.step(0.01), Fmi2Status::Ok);
    assert_eq!(p.step(0.01), Fmi2Status::Error);
    assert!(p.logged_error(&["past stopTime = 2.02"]));
}

// ----- stepping ------------------------------------------------------------------------------

#[test]
fn do_step_checks_time_and_step_size() {
    let fmu = Fmu::new("steps");
    for (t, h, needle) in [
        (0.0, 0.0, "communicationStepSize = 0"),
        (0.0, -0.1, "communicationStepSize = -0.1"),
        (0.0, f64::NAN, "communicationStepSize = NaN"),
        (0.0, f64::INFINITY, "communicationStepSize = inf"),
        (
            0.5,
            0.1,
            "currentCommunicationPoint = 0.5 does not match the FMU's time 0",
        ),
        (-0.1, 0.1, "currentCommunicationPoint = -0.1"),
        (f64::NAN, 0.1, "currentCommunicationPoint = NaN"),
    ] {
        let x = lag(&fmu);
        x.init();
        assert_eq!(unsafe { fmi2DoStep(x.c, t, h, 1) }, Fmi2Status::Error);
        assert!(
            x.logged_error(&["fmi2DoStep", needle]),
            "{needle}: {:?}",
            x.msgs()
        );
    }
    // Drift is tolerated; the FMU's own time is used.
    let x = lag(&fmu);
    x.init();
    let mut t = 0.0;
    for _ in 0..1000 {
        assert_eq!(unsafe { fmi2DoStep(x.c, t, 0.001, 1) }, Fmi2Status::Ok);
        t += 0.001; // accumulates rounding differently from a product
    }
    assert_eq!(
        unsafe { fmi2DoStep(x.c, 1.0 + 1e-12, 0.001, 1) },
        Fmi2Status::Ok
    );
    // Going back in time is refused, naming both times.
    assert_eq!(unsafe { fmi2DoStep(x.c, 0.5, 0.001, 1) }, Fmi2Status::Error);
    assert!(
        x.logged_error(&["currentCommunicationPoint = 0.5", "FMU's time 1.00"]),
        "{:?}",
        x.msgs()
    );
}

#[test]
fn step_results_follow_the_lag() {
    let fmu = Fmu::new("physics");
    let h = lag(&fmu);
    h.init();
    let ys = h.run(100, 0.01);
    // y(t) = 1 - exp(-t / 0.1) for u = 1 from y = 0.
    let y = f64::from_bits(ys[99]);
    assert!((y - (1.0 - (-10.0f64).exp())).abs() < 1e-12, "{y}");
    let mut t = 0.0;
    assert_eq!(
        unsafe { fmi2GetRealStatus(h.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) },
        Fmi2Status::Ok
    );
    assert!((t - 1.0).abs() < 1e-12);
}

#[test]
fn discard_leads_to_step_failed() {
    let p = probe_in(State::StepComplete);
    assert_eq!(p.step(0.1), Fmi2Status::Ok);
    let before = p.get_state();
    assert_eq!(p.si(pvr::FAULT, FAULT_DISCARD), Fmi2Status::Ok);
    assert_eq!(p.step(0.1), Fmi2Status::Discard);
    assert_eq!(p.state(), State::StepFailed);
    assert!(p
        .msgs()
        .iter()
        .any(|m| m.status == Fmi2Status::Warning as c_int
            && m.text.contains("stopped early at t = 0.15")));
    let mut t = 0.0;
    assert_eq!(
        unsafe { fmi2GetRealStatus(p.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) },
        Fmi2Status::Ok
    );
    assert_eq!(t, 0.1 + 0.05);
    let mut term = 0;
    assert_eq!(
        unsafe { fmi2GetBooleanStatus(p.c, FMI2_TERMINATED, &mut term) },
        Fmi2Status::Ok
    );
    assert_eq!(term, FMI2_TRUE);
    assert_eq!(
        p.gr(pvr::Y).0,
        Fmi2Status::Ok,
        "outputs readable at the stop time"
    );
    // Back to the state before the discarded step: stepComplete, not terminated.
    assert_eq!(unsafe { fmi2SetFMUstate(p.c, before) }, Fmi2Status::Ok);
    assert_eq!(p.state(), State::StepComplete);
    assert_eq!(
        unsafe { fmi2GetBooleanStatus(p.c, FMI2_TERMINATED, &mut term) },
        Fmi2Status::Ok
    );
    assert_eq!(term, FMI2_FALSE);
    assert_eq!(p.time(), 0.1);
    assert_eq!(p.step(0.05), Fmi2Status::Ok);
    // Or terminate after a discard.
    let p = probe_in(State::StepFailed);
    assert_eq!(unsafe { fmi2Terminate(p.c) }, Fmi2Status::Ok);
}

#[test]
fn nan_output_is_never_published() {
    let p = probe_in(State::StepComplete);
    p.si(pvr::FAULT, FAULT_NAN);
    assert_eq!(p.step(0.01), Fmi2Status::Error);
    assert!(
        p.logged_error(&["fmi2DoStep", "output 'y'", "NaN"]),
        "{:?}",
        p.msgs()
    );
    assert_eq!(p.state(), State::Error);
}

#[test]
fn model_errors_and_warnings_are_forwarded() {
    let p = probe_in(State::StepComplete);
    p.si(pvr::FAULT, FAULT_ERROR);
    assert_eq!(p.step(0.01), Fmi2Status::Error);
    assert!(
        p.logged_error(&[
            "fmi2DoStep",
            "step from t = 0",
            "probe refuses: 100% broken"
        ]),
        "{:?}",
        p.msgs()
    );
    assert_eq!(p.state(), State::Error);
    let p = probe_in(State::StepComplete);
    p.si(pvr::FAULT, FAULT_WARNING);
    assert_eq!(p.step(0.01), Fmi2Status::Warning);
    assert_eq!(p.state(), State::StepComplete);
    assert!(p
        .msgs()
        .iter()
        .any(|m| m.status == Fmi2Status::Warning as c_int && m.text == "probe: rough step"));
    assert_eq!(p.step(0.01), Fmi2Status::Warning);
}

#[test]
fn a_panic_becomes_fatal_and_never_unwinds() {
    let p = probe_in(State::StepComplete);
    p.si(pvr::FAULT, FAULT_PANIC);
    assert_eq!(p.step(0.01), Fmi2Status::Fatal);
    assert!(p
        .msgs()
        .iter()
        .any(|m| m.status == Fmi2Status::Fatal as c_int
            && m.text
                .contains("fmi2DoStep: internal error (panic: probe panics on purpose)")));
    assert_eq!(p.state(), State::Fatal);
    assert_eq!(p.reset(), Fmi2Status::Error);
    assert_eq!(p.gr(pvr::Y).0, Fmi2Status::Error);
    assert_eq!(p.state(), State::Fatal);
}

#[test]
fn status_kinds() {
    let p = probe_in(State::StepComplete);
    let mut v = Fmi2Status::Ok;
    assert_eq!(
        unsafe { fmi2GetStatus(p.c, FMI2_PENDING_STATUS, &mut v) },
        Fmi2Status::Discard
    );
    assert_eq!(
        unsafe { fmi2GetRealStatus(p.c, FMI2_TERMINATED, &mut 0.0) },
        Fmi2Status::Discard
    );
    assert_eq!(
        unsafe { fmi2GetBooleanStatus(p.c, FMI2_LAST_SUCCESSFUL_TIME, &mut 0) },
        Fmi2Status::Discard
    );
    assert_eq!(
        p.state(),
        State::StepComplete,
        "discard leaves the state alone"
    );
    assert_eq!(
        unsafe { fmi2GetRealStatus(p.c, 17, &mut 0.0) },
        Fmi2Status::Error
    );
    assert!(p.logged_error(&["status kind 17"]));
    let p = probe_in(State::StepComplete);
    assert_eq!(
        unsafe { fmi2GetRealStatus(p.c, FMI2_LAST_SUCCESSFUL_TIME, ptr::null_mut()) },
        Fmi2Status::Error
    );
    assert!(p.logged_error(&["value is NULL"]));
}

// ----- reproducibility, FMU state ----------------------------------------------------------

#[test]
fn reset_then_rerun_is_bit_exact() {
    let fmu = Fmu::new("reset");
    let h = lag(&fmu);
    h.sr(TAU, 0.037);
    h.init();
    h.sr(U, 0.7);
    let a = h.run(200, 0.003);
    assert_eq!(h.reset(), Fmi2Status::Ok);
    assert_eq!(h.state(), State::Instantiated);
    h.setup();
    h.enter();
    assert_eq!(h.real(TAU), 0.1, "reset restores start values");
    assert_eq!(h.real(U), 1.0);
    assert_eq!(h.reset(), Fmi2Status::Ok);
    h.sr(TAU, 0.037);
    h.init();
    h.sr(U, 0.7);
    let b = h.run(200, 0.003);
    assert_eq!(a, b);
}

#[test]
fn fmu_state_get_set_is_bit_exact() {
    let fmu = Fmu::new("state");
    let h = lag(&fmu);
    h.init();
    h.run(50, 0.01);
    let s = h.get_state();
    let a = h.run(50, 0.01);
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, s) }, Fmi2Status::Ok);
    assert!((h.time() - 0.5).abs() < 1e-12);
    let b = h.run(50, 0.01);
    assert_eq!(a, b);
    // Getting into an existing state pointer reuses it.
    let mut s2 = s;
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut s2) }, Fmi2Status::Ok);
    assert_eq!(s2, s);
    assert_eq!(h.inst().fmu_state_count(), 1);
    let c = h.run(10, 0.01);
    unsafe { fmi2SetFMUstate(h.c, s) };
    assert_eq!(h.run(10, 0.01), c);
    // Free nulls the pointer; NULL is ignored; a freed pointer is refused.
    let mut s3 = s;
    assert_eq!(unsafe { fmi2FreeFMUstate(h.c, &mut s3) }, Fmi2Status::Ok);
    assert!(s3.is_null());
    assert_eq!(unsafe { fmi2FreeFMUstate(h.c, &mut s3) }, Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, s) }, Fmi2Status::Error);
    assert!(h.logged_error(&[
        "fmi2SetFMUstate",
        "not created by this instance or has been freed"
    ]));
}

#[test]
fn fmu_state_of_another_instance_is_refused() {
    let fmu = Fmu::new("foreign");
    let a = lag(&fmu);
    let b = lag(&fmu);
    a.init();
    b.init();
    let s = a.get_state();
    assert_eq!(unsafe { fmi2SetFMUstate(b.c, s) }, Fmi2Status::Error);
    assert_eq!(
        unsafe { fmi2SetFMUstate(b.c, ptr::null_mut()) },
        Fmi2Status::Error
    );
    // A non-NULL pointer that is not ours in fmi2GetFMUstate is not
    // dereferenced: a new state is allocated instead.
    let c = lag(&fmu);
    c.init();
    let mut t = s;
    assert_eq!(unsafe { fmi2GetFMUstate(c.c, &mut t) }, Fmi2Status::Ok);
    assert_ne!(t, s);
    assert_eq!(c.inst().fmu_state_count(), 1);
}

#[test]
fn serialize_deserialize_is_bit_exact_across_instances() {
    let fmu = Fmu::new("serial");
    let h = lag(&fmu);
    h.sr(TAU, 0.05);
    h.init();
    h.sr(U, -2.0);
    h.run(30, 0.01);
    let s = h.get_state();
    let bytes = h.serialize(s);
    let a = h.run(40, 0.01);
    // Too small a buffer.
    let mut small = vec![0 as Fmi2Byte; bytes.len() - 1];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(h.c, s, small.as_mut_ptr(), small.len()) },
        Fmi2Status::Error
    );
    assert!(h.logged_error(&["too small"]));
    // Into a fresh instance of the same FMU, never initialized.
    let g = lag(&fmu);
    let mut t: Fmi2FmuState = ptr::null_mut();
    assert_eq!(g.deserialize(&bytes, &mut t), Fmi2Status::Ok);
    assert!(!t.is_null());
    assert_eq!(unsafe { fmi2SetFMUstate(g.c, t) }, Fmi2Status::Ok);
    assert_eq!(g.state(), State::StepComplete);
    assert_eq!(g.real(TAU), 0.05);
    assert_eq!(g.run(40, 0.01), a);
    // Reserializing gives the same bytes; deserializing into an existing
    // state reuses it.
    assert_eq!(g.serialize(t), bytes);
    let mut t2 = t;
    assert_eq!(g.deserialize(&bytes, &mut t2), Fmi2Status::Ok);
    assert_eq!(t2, t);
    assert_eq!(g.inst().fmu_state_count(), 1);
}

#[test]
fn garbage_deserialization_is_an_error_never_a_panic() {
    let fmu = Fmu::new("garbage");
    let h = lag(&fmu);
    h.init();
    h.run(3, 0.01);
    let good = h.serialize(h.get_state());
    // Must be refused: empty and junk, every truncation, a trailing byte,
    // every corruption of a structural byte (magic, version, lengths, GUID,
    // machine state, flags, the model's own header), pseudo-random bytes.
    let mut refuse: Vec<Vec<u8>> = vec![vec![], b"hello".to_vec(), vec![0xff; 500]];
    for n in 0..good.len() {
        refuse.push(good[..n].to_vec());
    }
    let mut longer = good.clone();
    longer.push(0);
    refuse.push(longer);
    let g_len = fmu.guid.as_bytes().len();
    let times = 16 + g_len + 2; // three f64 times follow the flags
    let model = times + 24 + 8; // the model's bytes follow their length
    let structural: Vec<usize> = (0..times)
        .chain(times + 24..model)
        .chain(model..model + 4 + 4 + 8 + 8) // "APFS", version, kind
        .collect();
    let mut flips = Vec::new();
    for i in 0..good.len() {
        let mut b = good.clone();
        b[i] ^= 0x5a;
        if structural.contains(&i) {
            refuse.push(b);
        } else {
            flips.push(b);
        }
    }
    let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
    for k in 0..200 {
        let mut b: Vec<u8> = (0..(k * 7 % 300))
            .map(|_| {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                x as u8
            })
            .collect();
        if k % 2 == 0 && b.len() > 8 {
            b[..4].copy_from_slice(b"APF2");
            b[4..8].copy_from_slice(&1u32.to_le_bytes());
        }
        refuse.push(b);
    }
    for b in &refuse {
        let g = lag(&fmu);
        let mut t: Fmi2FmuState = ptr::null_mut();
        assert_eq!(g.deserialize(b, &mut t), Fmi2Status::Error, "{b:?}");
        assert!(t.is_null(), "no state handed out on error");
        assert!(
            g.logged_error(&["fmi2DeSerializeFMUstate", "serialized FMU state"]),
            "{:?}",
            g.msgs()
        );
    }
    // A flipped payload byte (a time, a value) may decode to another valid
    // state; it must never crash.
    for b in &flips {
        let g = lag(&fmu);
        let mut t: Fmi2FmuState = ptr::null_mut();
        let s = g.deserialize(b, &mut t);
        assert!(s == Fmi2Status::Ok || s == Fmi2Status::Error, "{s:?}");
        assert_eq!(s == Fmi2Status::Ok, !t.is_null());
    }
    // A state of another FMU (different GUID) is refused by name.
    let p = probe();
    let mut t: Fmi2FmuState = ptr::null_mut();
    assert_eq!(p.deserialize(&good, &mut t), Fmi2Status::Error);
    assert!(
        p.logged_error(&["belongs to the FMU with GUID", PROBE_GUID]),
        "{:?}",
        p.msgs()
    );
    // NULL arguments.
    let g = lag(&fmu);
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(g.c, ptr::null(), 10, &mut t) },
        Fmi2Status::Error
    );
    let g = lag(&fmu);
    assert_eq!(
        unsafe {
            fmi2DeSerializeFMUstate(
                g.c,
                good.as_ptr() as *const Fmi2Byte,
                good.len(),
                ptr::null_mut(),
            )
        },
        Fmi2Status::Error
    );
}

// ----- concurrency and scale ---------------------------------------------------------------

fn lag_run(fmu: &Fmu, k: usize) -> Vec<u64> {
    let h = lag(fmu);
    h.sr(TAU, 0.01 + 0.01 * k as f64);
    h.init();
    h.sr(U, k as f64 - 3.5);
    h.run(2000, 0.001)
}

#[test]
fn eight_threads_match_serial_results() {
    let fmu = Fmu::new("threads");
    let serial: Vec<Vec<u64>> = (0..8).map(|k| lag_run(&fmu, k)).collect();
    let parallel: Vec<Vec<u64>> = std::thread::scope(|s| {
        let hs: Vec<_> = (0..8)
            .map(|k| {
                let fmu = &fmu;
                s.spawn(move || lag_run(fmu, k))
            })
            .collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(serial, parallel);
}

#[test]
fn thousand_instances_alive_at_once() {
    let fmu = Fmu::new("thousand");
    let hs: Vec<H> = (0..1000).map(|_| lag(&fmu)).collect();
    for (i, h) in hs.iter().enumerate() {
        h.init();
        h.sr(U, i as f64);
    }
    for h in &hs {
        assert_eq!(h.step(0.1), Fmi2Status::Ok);
    }
    for (i, h) in hs.iter().enumerate() {
        let want = i as f64 * (1.0 - (-1.0f64).exp());
        assert!(
            (h.real(Y) - want).abs() <= 1e-12 * want.max(1.0),
            "instance {i}"
        );
    }
}

// ----- logging control ---------------------------------------------------------------------

#[test]
fn debug_logging_categories() {
    let fmu = Fmu::new("logging");
    let h = lag(&fmu);
    // Unknown category: error naming it and the allowed ones.
    let cats = [c"logEvents".as_ptr(), c"logNonsense".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(h.c, 1, 2, cats.as_ptr()) },
        Fmi2Status::Error
    );
    assert!(h.logged_error(&[
        "categories[1] = 'logNonsense'",
        "logEvents, logStatusWarning, logStatusError, logCalls"
    ]));
    let h = lag(&fmu);
    let np: Fmi2String = ptr::null();
    assert_eq!(
        unsafe { fmi2SetDebugLogging(h.c, 1, 1, &np) },
        Fmi2Status::Error
    );
    // logCalls on: every call is logged (Info status, its category).
    let h = lag(&fmu);
    let cats = [c"logCalls".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(h.c, 1, 1, cats.as_ptr()) },
        Fmi2Status::Ok
    );
    h.init();
    h.sr(U, 0.25);
    h.step(0.01);
    let calls: Vec<Msg> = h
        .msgs()
        .into_iter()
        .filter(|m| m.category == "logCalls")
        .collect();
    assert!(calls.iter().all(|m| m.status == Fmi2Status::Ok as c_int));
    for needle in [
        "fmi2SetupExperiment(",
        "fmi2EnterInitializationMode(",
        "fmi2ExitInitializationMode(",
        "u (vr 2) = 0.25",
        "fmi2DoStep(currentCommunicationPoint=0, communicationStepSize=0.01",
    ] {
        assert!(
            calls.iter().any(|m| m.text.contains(needle)),
            "{needle}: {calls:?}"
        );
    }
    // Logging off: no info, errors still come through.
    assert_eq!(
        unsafe { fmi2SetDebugLogging(h.c, 0, 0, ptr::null()) },
        Fmi2Status::Ok
    );
    h.clear();
    h.step(0.01);
    assert!(h.msgs().is_empty());
    h.sr(U, f64::NAN);
    assert!(h.logged_error(&["'u'"]));
    // loggingOn at instantiation enables everything.
    let v = instantiate("verbose", FMI2_CO_SIMULATION, &fmu.guid, &fmu.uri1, true);
    assert!(!v.c.is_null());
    v.init();
    assert!(
        v.logged(&["fmi2Instantiate(instanceName=\"verbose\", fmuType=1"]),
        "{:?}",
        v.msgs()
    );
    assert!(v.logged(&["fmi2ExitInitializationMode()"]));
}

#[test]
fn model_info_messages_respect_categories() {
    let p = probe_in(State::StepComplete);
    p.si(pvr::FAULT, FAULT_DISCARD);
    p.step(0.01);
    assert!(
        !p.logged(&["stopping half way"]),
        "Info suppressed with logging off"
    );
    let p = probe_in(State::StepComplete);
    let cats = [c"logEvents".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(p.c, 1, 1, cats.as_ptr()) },
        Fmi2Status::Ok
    );
    p.si(pvr::FAULT, FAULT_DISCARD);
    p.step(0.01);
    assert!(p
        .msgs()
        .iter()
        .any(|m| m.category == "logEvents" && m.text == "probe: stopping half way"));
    assert!(
        !p.msgs().iter().any(|m| m.category == "logCalls"),
        "only the chosen category"
    );
}
