//! The fuzz input: one [`Op`] per FMI call, with arguments chosen to reach
//! the edges (NaN, infinities, value references out of range, NULL
//! pointers, corrupt FMU states). The derived `Arbitrary` reads the
//! variants and fields in declaration order: reordering them changes what
//! every saved corpus input means. A variant holding a struct ([`Get`],
//! [`Set`]) reads the struct's fields in order, exactly as if they were
//! written in the variant.

use std::ffi::CString;

use arbitrary::Arbitrary;

use crate::models::Model;

/// Largest step size the harness sends [s].
const H_CAP: f64 = 10.0;

#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Real {
    Zero,
    NegZero,
    One,
    MinusOne,
    Nan,
    Inf,
    NegInf,
    Max,
    Lowest,
    MinPositive,
    Subnormal,
    Bits(u64),
    /// m * 10^(e mod 40)
    Dec(i16, i8),
    /// p * 1e4 Pa (0 .. 655 bar)
    Pressure(u16),
    /// s * 0.1 rad/s
    Speed(i16),
    /// k * 1e-4
    Small(u8),
}

impl Real {
    pub fn get(self) -> f64 {
        match self {
            Real::Zero => 0.0,
            Real::NegZero => -0.0,
            Real::One => 1.0,
            Real::MinusOne => -1.0,
            Real::Nan => f64::NAN,
            Real::Inf => f64::INFINITY,
            Real::NegInf => f64::NEG_INFINITY,
            Real::Max => f64::MAX,
            Real::Lowest => f64::MIN,
            Real::MinPositive => f64::MIN_POSITIVE,
            Real::Subnormal => 4.9e-324,
            Real::Bits(b) => f64::from_bits(b),
            Real::Dec(m, e) => m as f64 * 10f64.powi((e % 40) as i32),
            Real::Pressure(p) => p as f64 * 1e4,
            Real::Speed(s) => s as f64 * 0.1,
            Real::Small(k) => k as f64 * 1e-4,
        }
    }
}

#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Vr {
    /// Index into the model's variables, a few past the end.
    Var(u8),
    Output(u8),
    Input(u8),
    Raw(u32),
}

impl Vr {
    pub fn get(self, m: &Model) -> u32 {
        let pick = |v: &[u32], i: u8| {
            if v.is_empty() {
                0
            } else {
                v[i as usize % v.len()]
            }
        };
        match self {
            Vr::Var(i) => {
                let k = i as u32 % (m.n_vars + 3);
                m.vars.get(k as usize).copied().unwrap_or(m.n_vars + k)
            }
            Vr::Output(i) => pick(&m.real_outputs, i),
            Vr::Input(i) => pick(&m.real_inputs, i),
            Vr::Raw(x) => x,
        }
    }
}

#[derive(Arbitrary, Debug, Clone)]
pub enum Str {
    Table,
    Empty,
    Percent,
    Traversal,
    Bytes(Vec<u8>),
    Null,
}

impl Str {
    pub fn get(&self) -> Option<CString> {
        let s: Vec<u8> = match self {
            Str::Table => b"pvplus_360_pulsation.csv".to_vec(),
            Str::Empty => vec![],
            Str::Percent => b"%s%n%x %% 100%".to_vec(),
            Str::Traversal => b"../../../../../../etc/passwd".to_vec(),
            Str::Bytes(b) => b.iter().copied().take_while(|&c| c != 0).take(64).collect(),
            Str::Null => return None,
        };
        CString::new(s).ok()
    }
}

#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Guid {
    Right,
    OtherModel,
    Wrong,
    Null,
}

#[derive(Arbitrary, Debug, Clone)]
pub enum Uri {
    File3,
    File1,
    Plain,
    OtherModel,
    Http,
    Missing,
    Random(Vec<u8>),
    Null,
}

#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Name {
    Normal,
    Percent,
    Empty,
    Null,
}

#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum FmuType {
    CoSimulation,
    ModelExchange,
    Raw(i32),
}

#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Callbacks {
    Logger,
    NoLogger,
    NullStruct,
}

#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Time {
    Now,
    /// now + d * 1e-13 * max(1, |now|): inside or just outside the tolerance
    Drift(i8),
    Raw(Real),
}

#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Step {
    /// (k + 1) * 1e-4 s
    Comm(u8),
    /// (k + 1) * 1e-2 s
    Centi(u8),
    Any(Real),
}

impl Step {
    pub fn get(self) -> f64 {
        match self {
            Step::Comm(k) => (k as f64 + 1.0) * 1e-4,
            Step::Centi(k) => (k as f64 + 1.0) * 1e-2,
            Step::Any(r) => {
                let h = r.get();
                if h > H_CAP {
                    H_CAP
                } else {
                    h
                }
            }
        }
    }
}

#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Size {
    Exact,
    Less(u8),
    More(u8),
    Zero,
}

#[derive(Arbitrary, Debug, Clone)]
pub enum Blob {
    Saved {
        idx: u8,
        flips: Vec<(u16, u8)>,
        cut: Option<u16>,
        extra: Vec<u8>,
    },
    Random(Vec<u8>),
    Null(u16),
}

#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Cat {
    Events,
    Warning,
    Error,
    Calls,
    Unknown,
    Null,
}

/// The arguments of a getter: value references (the first `MAX_ARRAY` are
/// sent) and whether to pass NULL for the `vr` and `value` arrays.
#[derive(Arbitrary, Debug, Clone)]
pub struct Get {
    pub slot: u8,
    pub vrs: Vec<Vr>,
    pub null_vr: bool,
    pub null_val: bool,
}

/// The arguments of a setter: value references with values of type `V`.
#[derive(Arbitrary, Debug, Clone)]
pub struct Set<V> {
    pub slot: u8,
    pub items: Vec<(Vr, V)>,
    pub null_vr: bool,
    pub null_val: bool,
}

#[derive(Arbitrary, Debug, Clone)]
pub enum Op {
    Instantiate {
        slot: u8,
        /// 0 lag, 1 PVplus 360, 2 Generic (modulo)
        model: u8,
        guid: Guid,
        uri: Uri,
        name: Name,
        fmu_type: FmuType,
        callbacks: Callbacks,
        logging_on: bool,
        visible: bool,
    },
    Free {
        slot: u8,
    },
    SetDebugLogging {
        slot: u8,
        on: bool,
        cats: Vec<Cat>,
        null_array: bool,
    },
    Setup {
        slot: u8,
        tol_defined: bool,
        tol: Real,
        start: Real,
        stop_defined: bool,
        stop: Real,
    },
    Enter {
        slot: u8,
    },
    Exit {
        slot: u8,
    },
    Terminate {
        slot: u8,
    },
    Reset {
        slot: u8,
    },
    DoStep {
        slot: u8,
        t: Time,
        h: Step,
        no_prior: bool,
    },
    /// Up to 64 steps at the instance's own time.
    Steps {
        slot: u8,
        n: u8,
        h: Step,
    },
    /// Every Real input of the model, in order.
    SetInputs {
        slot: u8,
        vals: Vec<Real>,
    },
    GetReal(Get),
    GetInteger(Get),
    GetBoolean(Get),
    GetString(Get),
    SetReal(Set<Real>),
    SetInteger(Set<i32>),
    SetBoolean(Set<i32>),
    SetString(Set<Str>),
    GetState {
        slot: u8,
        st: u8,
        null: bool,
    },
    SetState {
        slot: u8,
        st: u8,
    },
    FreeState {
        slot: u8,
        st: u8,
        null: bool,
    },
    StateSize {
        slot: u8,
        st: u8,
        null: bool,
    },
    Serialize {
        slot: u8,
        st: u8,
        size: Size,
        null_buf: bool,
    },
    Deserialize {
        slot: u8,
        blob: Blob,
        st: u8,
        null_slot: bool,
    },
    Status {
        slot: u8,
        which: u8,
        kind: i32,
        null: bool,
    },
    Unsupported {
        slot: u8,
        which: u8,
        n: u8,
    },
    NullComponent {
        which: u8,
    },
}
