//! Reproducibility: reset, FMU state get/set, serialization, garbage bytes.

use std::ptr;

use super::kit::*;
use super::probe::*;
use crate::fmi2::instance::State;
use crate::fmi2::*;

#[test]
fn reset_then_rerun_is_bit_exact() {
    let fmu = Fmu::new("reset");
    let h = lag(&fmu);
    h.init_lag(0.037, 0.7);
    let a = h.run(200, 0.003);
    assert_eq!(h.reset(), Fmi2Status::Ok);
    assert_eq!(h.state(), State::Instantiated);
    h.setup();
    h.enter();
    assert_eq!(h.real(TAU), 0.1, "reset restores start values");
    assert_eq!(h.real(U), 1.0);
    assert_eq!(h.reset(), Fmi2Status::Ok);
    h.init_lag(0.037, 0.7);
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
    h.init_lag(0.05, -2.0);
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
        g.assert_logged_error(&["fmi2DeSerializeFMUstate", "serialized FMU state"]);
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
    p.assert_logged_error(&["belongs to the FMU with GUID", PROBE_GUID]);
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
