//! Inquiry, logging control, creation and destruction, initialization,
//! termination and reset.

use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;
use std::ptr;

use super::{c_string, in_slice, panic_message, quoted, with_instance};
use crate::description::{guid_of, Description};
use crate::fmi2::instance::{mask, Instance, MAGIC};
use crate::fmi2::logger::FmiLogger;
use crate::fmi2::types::*;
use crate::fmi2::uri;
use crate::slave::{Category, SimModel};

// ----- inquiry, logging ---------------------------------------------------

/// `fmi2GetTypesPlatform`: "default".
#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: "2.0".
#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2SetDebugLogging`: categories by name (`logEvents`,
/// `logStatusWarning`, `logStatusError`, `logCalls`); none given means all.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n_categories: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    with_instance(
        c,
        "fmi2SetDebugLogging",
        mask::SET_DEBUG_LOGGING,
        || format!("loggingOn={logging_on}, nCategories={n_categories}"),
        |inst| {
            let cats = in_slice(categories, n_categories, "categories[]")?;
            inst.set_debug_logging(logging_on != 0, cats)
        },
    )
}

// ----- creation and destruction ---------------------------------------------

/// Read the FMU's description from the resource directory, check the GUID,
/// build the model.
fn build_model(guid: &str, location: &str) -> Result<Box<dyn SimModel>, String> {
    let dir = uri::resource_dir(location)?;
    let file = dir.join("model.json");
    let bytes = std::fs::read(&file).map_err(|e| {
        format!(
            "cannot read '{}' ({e}); resource location was '{location}'",
            file.display()
        )
    })?;
    let actual = guid_of(&bytes);
    if actual != guid {
        return Err(format!(
            "GUID mismatch: the importer passed fmuGUID '{guid}' but '{}' belongs to GUID '{actual}'; \
             modelDescription.xml and resources/ are not from the same FMU build",
            file.display()
        ));
    }
    let text = std::str::from_utf8(&bytes)
        .map_err(|e| format!("'{}' is not valid UTF-8: {e}", file.display()))?;
    let desc = Description::parse(text).map_err(|e| format!("'{}': {e}", file.display()))?;
    crate::models::instantiate(&desc, Some(Path::new(&dir)))
        .map_err(|e| format!("cannot build the model from '{}': {e}", file.display()))
}

/// The arguments of `fmi2Instantiate` checked in order (name, type, GUID,
/// location), then the model built: the model and the GUID, or why not.
fn checked_model(
    name: Option<String>,
    fmu_type: Fmi2Type,
    guid: Option<String>,
    location: Option<String>,
) -> Result<(Box<dyn SimModel>, String), String> {
    let name = name
        .filter(|n| !n.is_empty())
        .ok_or("instanceName is NULL or empty")?;
    if fmu_type != FMI2_CO_SIMULATION {
        return Err(if fmu_type == FMI2_MODEL_EXCHANGE {
            format!("instance '{name}': fmuType fmi2ModelExchange is not supported; this FMU is Co-Simulation only")
        } else {
            format!(
                "instance '{name}': fmuType {fmu_type} is not an fmi2Type (1 = fmi2CoSimulation)"
            )
        });
    }
    let guid = guid.ok_or_else(|| format!("instance '{name}': fmuGUID is NULL"))?;
    let location =
        location.ok_or_else(|| format!("instance '{name}': fmuResourceLocation is NULL"))?;
    let model = build_model(&guid, &location).map_err(|e| format!("instance '{name}': {e}"))?;
    Ok((model, guid))
}

/// After a panic in `fmi2Instantiate`: log it through a fresh logger (there
/// is no instance), itself guarded against panics.
///
/// # Safety
/// `functions` must point to valid callbacks (checked non-NULL before).
unsafe fn log_instantiate_panic(
    functions: *const Fmi2CallbackFunctions,
    payload: Box<dyn std::any::Any + Send>,
) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let cb = &*functions;
        let log = FmiLogger::new(cb.logger, cb.component_environment, "", true);
        log.emit(
            Fmi2Status::Fatal,
            Category::Error,
            &format!(
                "fmi2Instantiate: internal error (panic: {})",
                panic_message(&*payload)
            ),
        );
    }));
}

/// `fmi2Instantiate`: Co-Simulation only. Returns NULL on any failure,
/// logged through `functions->logger` when there is one.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: Fmi2String,
    fmu_type: Fmi2Type,
    fmu_guid: Fmi2String,
    fmu_resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    if functions.is_null() {
        return ptr::null_mut();
    }
    let r = catch_unwind(AssertUnwindSafe(|| {
        let cb = &*functions;
        let name = c_string(instance_name);
        let log = FmiLogger::new(
            cb.logger,
            cb.component_environment,
            name.as_deref().unwrap_or(""),
            logging_on != 0,
        );
        let guid = c_string(fmu_guid);
        let location = c_string(fmu_resource_location);
        if log.enabled(Category::Calls) {
            log.info(
                Category::Calls,
                &format!(
                    "fmi2Instantiate(instanceName={}, fmuType={fmu_type}, fmuGUID={}, \
                     fmuResourceLocation={}, loggingOn={logging_on})",
                    quoted(&name),
                    quoted(&guid),
                    quoted(&location)
                ),
            );
        }
        let built = checked_model(name, fmu_type, guid, location);
        match built {
            Ok((model, guid)) => {
                Box::into_raw(Box::new(Instance::new(model, guid, log))) as Fmi2Component
            }
            Err(msg) => {
                log.error(&format!("fmi2Instantiate: {msg}"));
                ptr::null_mut()
            }
        }
    }));
    match r {
        Ok(c) => c,
        Err(payload) => {
            log_instantiate_panic(functions, payload);
            ptr::null_mut()
        }
    }
}

/// `fmi2FreeInstance`: frees the instance and every FMU state it owns.
/// NULL and already-freed pointers (as far as detectable) are ignored.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let p = c as *mut Instance;
        if (*p).magic != MAGIC {
            return;
        }
        (*p).log.info(Category::Calls, "fmi2FreeInstance()");
        drop(Box::from_raw(p));
    }));
}

// ----- initialization, termination, reset -----------------------------------

/// `fmi2SetupExperiment`: tolerance (if defined) must be finite and > 0;
/// stopping past a defined stop time is refused by `fmi2DoStep`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    tolerance_defined: Fmi2Boolean,
    tolerance: Fmi2Real,
    start_time: Fmi2Real,
    stop_time_defined: Fmi2Boolean,
    stop_time: Fmi2Real,
) -> Fmi2Status {
    with_instance(
        c,
        "fmi2SetupExperiment",
        mask::SETUP_EXPERIMENT,
        || {
            format!(
                "toleranceDefined={tolerance_defined}, tolerance={tolerance}, startTime={start_time}, \
                 stopTimeDefined={stop_time_defined}, stopTime={stop_time}"
            )
        },
        |inst| {
            inst.setup_experiment(
                (tolerance_defined != 0).then_some(tolerance),
                start_time,
                (stop_time_defined != 0).then_some(stop_time),
            )
        },
    )
}

/// `fmi2EnterInitializationMode`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    with_instance(
        c,
        "fmi2EnterInitializationMode",
        mask::ENTER_INITIALIZATION_MODE,
        String::new,
        |inst| inst.enter_initialization_mode(),
    )
}

/// `fmi2ExitInitializationMode`.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    with_instance(
        c,
        "fmi2ExitInitializationMode",
        mask::EXIT_INITIALIZATION_MODE,
        String::new,
        |inst| inst.exit_initialization_mode(),
    )
}

/// `fmi2Terminate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    with_instance(c, "fmi2Terminate", mask::TERMINATE, String::new, |inst| {
        inst.terminate()
    })
}

/// `fmi2Reset`: back to start values and state `instantiated`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    with_instance(c, "fmi2Reset", mask::RESET, String::new, |inst| {
        inst.reset()
    })
}
