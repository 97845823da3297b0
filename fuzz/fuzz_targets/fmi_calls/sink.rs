//! The importer's logger: counts the messages of an instance and records
//! the first problem with a logger call (a NULL string, a bad status, a
//! lone '%' in the printf-style message).

use std::cell::{Cell, RefCell};
use std::ffi::CStr;
use std::os::raw::{c_char, c_int, c_void};

use axial_piston_fmu::fmi2::Fmi2CallbackLogger;

/// What the logger saw for one instance (single-threaded: Cells).
#[derive(Default)]
pub struct Sink {
    pub messages: Cell<u64>,
    /// First problem with a logger call, if any.
    pub problem: RefCell<Option<String>>,
}

/// True if `fmt` holds a '%' that is not part of "%%".
fn lone_percent(fmt: &[u8]) -> bool {
    let mut i = 0;
    while i < fmt.len() {
        if fmt[i] == b'%' {
            if fmt.get(i + 1) == Some(&b'%') {
                i += 2;
                continue;
            }
            return true;
        }
        i += 1;
    }
    false
}

/// Must not panic (called from C context): records problems instead.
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
    sink.messages.set(sink.messages.get() + 1);
    let problem = if name.is_null() || category.is_null() || message.is_null() {
        Some("logger called with a NULL string".to_string())
    } else if !(0..=4).contains(&status) {
        Some(format!("logger called with status {status}"))
    } else {
        let m = CStr::from_ptr(message).to_bytes();
        lone_percent(m).then(|| {
            format!(
                "log message with an unescaped '%': {}",
                String::from_utf8_lossy(m)
            )
        })
    };
    if let Some(p) = problem {
        if let Ok(mut slot) = sink.problem.try_borrow_mut() {
            slot.get_or_insert(p);
        }
    }
}

type Logger5 =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

pub fn logger_fn() -> Fmi2CallbackLogger {
    // SAFETY: as in fmu-core's own tests (see `Fmi2CallbackLogger`): the
    // named arguments of a variadic call travel as in a non-variadic one.
    unsafe { std::mem::transmute::<Logger5, Fmi2CallbackLogger>(capture as Logger5) }
}
