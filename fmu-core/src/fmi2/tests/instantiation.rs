//! Instantiation: URIs, GUIDs, NULL and wrong arguments, the logger.

use std::ffi::{CStr, CString};
use std::ptr;

use super::kit::*;
use crate::fmi2::*;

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
    let h = refused("x", FMI2_CO_SIMULATION, bad, &fmu.uri1);
    h.assert_logged_error(&[
        "GUID mismatch",
        bad.to_str().unwrap(),
        fmu.guid.to_str().unwrap(),
    ]);
}

#[test]
fn null_callbacks_give_null() {
    let fmu = Fmu::new("nullcb");
    let c = instantiate_raw(fmu.guid.as_ptr(), fmu.uri1.as_ptr(), ptr::null(), 1);
    assert!(c.is_null());
    // A struct without logger is accepted: the instance just cannot log.
    let cb = callbacks_with(None, ptr::null_mut());
    let c = instantiate_raw(fmu.guid.as_ptr(), fmu.uri1.as_ptr(), &cb, 1);
    assert!(!c.is_null());
    unsafe {
        assert_eq!(fmi2GetReal(c, &Y, 1, &mut 0.0), Fmi2Status::Error); // logs into the void
        fmi2FreeInstance(c);
    }
}

#[test]
fn model_exchange_and_bad_arguments_give_null_with_reason() {
    let fmu = Fmu::new("args");
    let h = refused("x", FMI2_MODEL_EXCHANGE, &fmu.guid, &fmu.uri1);
    assert!(h.logged_error(&["fmi2Instantiate", "fmi2ModelExchange", "Co-Simulation only"]));
    let h = refused("x", 7, &fmu.guid, &fmu.uri1);
    assert!(h.logged_error(&["fmuType 7"]));
    let h = refused("", FMI2_CO_SIMULATION, &fmu.guid, &fmu.uri1);
    assert!(h.logged_error(&["instanceName"]));
    let h = refused("x", FMI2_CO_SIMULATION, &fmu.guid, c"http://example.com/r");
    assert!(h.logged_error(&["http://example.com/r", "not a file: URI"]));
    let missing = CString::new(format!("{}/nowhere", fmu.uri3.to_str().unwrap())).unwrap();
    let h = refused("x", FMI2_CO_SIMULATION, &fmu.guid, &missing);
    h.assert_logged_error(&["cannot read", "nowhere/model.json"]);
    // NULL GUID and location.
    let sink = Sink::default();
    let cb = callbacks(&sink);
    let c = instantiate_raw(ptr::null(), fmu.uri1.as_ptr(), &cb, 0);
    assert!(c.is_null());
    let c = instantiate_raw(fmu.guid.as_ptr(), ptr::null(), &cb, 0);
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
    let h = refused("x", FMI2_CO_SIMULATION, bad, &fmu.uri1);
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
