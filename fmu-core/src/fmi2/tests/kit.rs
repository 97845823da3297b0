//! The test kit: a capturing logger, the test_lag FMU unpacked on disk, and
//! [`H`], one instance with its log sink and short-hand calls.

use std::ffi::{CStr, CString};
use std::os::raw::{c_char, c_int, c_void};
use std::path::PathBuf;
use std::ptr;
use std::sync::Mutex;

use crate::description::guid_of;
use crate::fmi2::instance::{Instance, State};
use crate::fmi2::uri::percent_encode_path;
use crate::fmi2::*;

// ----- capturing logger -----------------------------------------------------------

#[derive(Debug, Clone)]
pub struct Msg {
    pub instance: String,
    pub status: c_int,
    pub category: String,
    /// The format string as received.
    pub raw: String,
    /// What printf would print.
    pub text: String,
}

#[derive(Default)]
pub struct Sink {
    pub msgs: Mutex<Vec<Msg>>,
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

pub fn logger_fn() -> Fmi2CallbackLogger {
    // SAFETY: see the module comment and Fmi2CallbackLogger.
    unsafe { std::mem::transmute::<Logger5, Fmi2CallbackLogger>(capture as Logger5) }
}

// ----- the test_lag FMU on disk ---------------------------------------------------

const MODEL_JSON: &str = r#"{"kind":"test_lag","model_identifier":"TestLag","parameters":{"tau":{"value":0.1,"unit":"s","provenance":"assumed"},"y0":{"value":0.0,"provenance":"assumed"}}}"#;

pub const TAU: u32 = 0;
pub const Y0: u32 = 1;
pub const U: u32 = 2;
pub const Y: u32 = 3;

/// An unpacked test_lag FMU: `<tmp>/apfmu tests ü 100%/<tag>/resources`.
pub struct Fmu {
    root: PathBuf,
    pub guid: CString,
    /// `file:/...`
    pub uri1: CString,
    /// `file:///...`
    pub uri3: CString,
}

impl Fmu {
    pub fn new(tag: &str) -> Fmu {
        let root = std::env::temp_dir()
            .join(format!("apfmu tests ü 100% {}", std::process::id()))
            .join(format!("{tag} dïr"));
        let res = root.join("resources");
        std::fs::create_dir_all(&res).unwrap();
        std::fs::write(res.join("model.json"), MODEL_JSON).unwrap();
        let enc = percent_encode_path(&res);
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

/// `fmi2GetReal`, `fmi2GetInteger`, ...
type GetFn<T> =
    unsafe extern "C" fn(Fmi2Component, *const Fmi2ValueReference, usize, *mut T) -> Fmi2Status;

/// One instance plus its log sink; freed on drop.
pub struct H {
    pub c: Fmi2Component,
    pub sink: Box<Sink>,
}

/// Callbacks with the capturing logger writing into `sink`.
pub fn callbacks(sink: &Sink) -> Fmi2CallbackFunctions {
    callbacks_with(Some(logger_fn()), env_of(sink))
}

/// Callbacks with this logger (maybe none) and component environment.
pub fn callbacks_with(
    logger: Option<Fmi2CallbackLogger>,
    env: *mut c_void,
) -> Fmi2CallbackFunctions {
    Fmi2CallbackFunctions {
        logger,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: env,
    }
}

pub fn env_of(sink: &Sink) -> *mut c_void {
    sink as *const Sink as *mut c_void
}

/// `fmi2Instantiate` of a Co-Simulation instance named "x", not visible,
/// with raw pointers (any may be NULL).
pub fn instantiate_raw(
    guid: *const c_char,
    uri: *const c_char,
    cb: *const Fmi2CallbackFunctions,
    logging_on: c_int,
) -> Fmi2Component {
    unsafe {
        fmi2Instantiate(
            c"x".as_ptr(),
            FMI2_CO_SIMULATION,
            guid,
            uri,
            cb,
            0,
            logging_on,
        )
    }
}

/// `fmi2Instantiate` with the given arguments; the instance (maybe NULL)
/// and its sink.
pub fn instantiate(name: &str, kind: Fmi2Type, guid: &CStr, uri: &CStr, logging_on: bool) -> H {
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

/// [`instantiate`] (logging off) that must fail: the NULL instance and its
/// sink with the reason.
#[track_caller]
pub fn refused(name: &str, kind: Fmi2Type, guid: &CStr, uri: &CStr) -> H {
    let h = instantiate(name, kind, guid, uri, false);
    assert!(h.c.is_null());
    h
}

pub fn lag(fmu: &Fmu) -> H {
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
    pub fn inst(&self) -> &mut Instance {
        unsafe { &mut *(self.c as *mut Instance) }
    }
    pub fn state(&self) -> State {
        self.inst().state
    }
    pub fn time(&self) -> f64 {
        self.inst().clock.time
    }
    pub fn msgs(&self) -> Vec<Msg> {
        self.sink.msgs.lock().unwrap().clone()
    }
    pub fn clear(&self) {
        self.sink.msgs.lock().unwrap().clear();
    }
    /// True if an error-status message holds every needle.
    pub fn logged_error(&self, needles: &[&str]) -> bool {
        self.msgs().iter().any(|m| {
            m.status == Fmi2Status::Error as c_int && needles.iter().all(|n| m.text.contains(n))
        })
    }
    /// Assert [`logged_error`](Self::logged_error), showing the log if not.
    #[track_caller]
    pub fn assert_logged_error(&self, needles: &[&str]) {
        assert!(self.logged_error(needles), "{:?}", self.msgs());
    }
    pub fn logged(&self, needles: &[&str]) -> bool {
        self.msgs()
            .iter()
            .any(|m| needles.iter().all(|n| m.text.contains(n)))
    }
    /// One value through a getter, `x` until it writes.
    fn get1<T>(&self, f: GetFn<T>, vr: u32, mut x: T) -> (Fmi2Status, T) {
        let s = unsafe { f(self.c, &vr, 1, &mut x) };
        (s, x)
    }
    pub fn gr(&self, vr: u32) -> (Fmi2Status, f64) {
        self.get1(fmi2GetReal, vr, f64::NAN)
    }
    pub fn real(&self, vr: u32) -> f64 {
        let (s, x) = self.gr(vr);
        assert_eq!(s, Fmi2Status::Ok, "{:?}", self.msgs());
        x
    }
    pub fn sr(&self, vr: u32, x: f64) -> Fmi2Status {
        unsafe { fmi2SetReal(self.c, &vr, 1, &x) }
    }
    pub fn gi(&self, vr: u32) -> (Fmi2Status, i32) {
        self.get1(fmi2GetInteger, vr, -99)
    }
    pub fn si(&self, vr: u32, x: i32) -> Fmi2Status {
        unsafe { fmi2SetInteger(self.c, &vr, 1, &x) }
    }
    pub fn gb(&self, vr: u32) -> (Fmi2Status, c_int) {
        self.get1(fmi2GetBoolean, vr, -99)
    }
    pub fn sb(&self, vr: u32, x: c_int) -> Fmi2Status {
        unsafe { fmi2SetBoolean(self.c, &vr, 1, &x) }
    }
    pub fn gs(&self, vr: u32) -> (Fmi2Status, String) {
        let (s, p) = self.get1(fmi2GetString, vr, ptr::null());
        (s, unsafe { lossy(p) })
    }
    pub fn ss(&self, vr: u32, x: &str) -> Fmi2Status {
        let cs = CString::new(x).unwrap();
        let p = cs.as_ptr();
        unsafe { fmi2SetString(self.c, &vr, 1, &p) }
    }
    pub fn setup(&self) -> Fmi2Status {
        unsafe { fmi2SetupExperiment(self.c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0) }
    }
    pub fn enter(&self) -> Fmi2Status {
        unsafe { fmi2EnterInitializationMode(self.c) }
    }
    pub fn exit(&self) -> Fmi2Status {
        unsafe { fmi2ExitInitializationMode(self.c) }
    }
    pub fn init(&self) {
        assert_eq!(self.setup(), Fmi2Status::Ok, "{:?}", self.msgs());
        assert_eq!(self.enter(), Fmi2Status::Ok, "{:?}", self.msgs());
        assert_eq!(self.exit(), Fmi2Status::Ok, "{:?}", self.msgs());
    }
    /// test_lag: set tau, initialize, set the input u (statuses unchecked).
    pub fn init_lag(&self, tau: f64, u: f64) {
        self.sr(TAU, tau);
        self.init();
        self.sr(U, u);
    }
    pub fn step(&self, h: f64) -> Fmi2Status {
        unsafe { fmi2DoStep(self.c, self.time(), h, FMI2_TRUE) }
    }
    pub fn reset(&self) -> Fmi2Status {
        unsafe { fmi2Reset(self.c) }
    }
    pub fn get_state(&self) -> Fmi2FmuState {
        let mut s: Fmi2FmuState = ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut s) }, Fmi2Status::Ok);
        assert!(!s.is_null());
        s
    }
    pub fn serialize(&self, s: Fmi2FmuState) -> Vec<u8> {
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
    pub fn deserialize(&self, bytes: &[u8], slot: &mut Fmi2FmuState) -> Fmi2Status {
        unsafe {
            fmi2DeSerializeFMUstate(self.c, bytes.as_ptr() as *const Fmi2Byte, bytes.len(), slot)
        }
    }
    /// `n` steps of `h`, the output after each.
    pub fn run(&self, n: usize, h: f64) -> Vec<u64> {
        (0..n)
            .map(|_| {
                assert_eq!(self.step(h), Fmi2Status::Ok, "{:?}", self.msgs());
                self.real(Y).to_bits()
            })
            .collect()
    }
}
