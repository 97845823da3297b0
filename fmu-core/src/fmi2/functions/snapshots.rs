//! FMU states: get, set, free, serialize, deserialize.

use super::{in_slice, with_instance};
use crate::fmi2::instance::mask;
use crate::fmi2::types::*;

// ----- FMU state ----------------------------------------------------------------

/// `fmi2GetFMUstate`: a new state, or the one in `*FMUstate` overwritten if
/// it belongs to this instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: Fmi2Component,
    fmu_state: *mut Fmi2FmuState,
) -> Fmi2Status {
    with_instance(c, "fmi2GetFMUstate", mask::FMU_STATE, String::new, |inst| {
        inst.get_fmu_state(fmu_state)
    })
}

/// `fmi2SetFMUstate`: restores model, time and call-sequence state.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, fmu_state: Fmi2FmuState) -> Fmi2Status {
    with_instance(
        c,
        "fmi2SetFMUstate",
        mask::FMU_STATE,
        || format!("FMUstate={fmu_state:p}"),
        |inst| inst.set_fmu_state(fmu_state),
    )
}

/// `fmi2FreeFMUstate`: sets `*FMUstate` to NULL; a NULL state is ignored.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: Fmi2Component,
    fmu_state: *mut Fmi2FmuState,
) -> Fmi2Status {
    with_instance(
        c,
        "fmi2FreeFMUstate",
        mask::FMU_STATE,
        String::new,
        |inst| inst.free_fmu_state(fmu_state),
    )
}

/// `fmi2SerializedFMUstateSize`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    fmu_state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    with_instance(
        c,
        "fmi2SerializedFMUstateSize",
        mask::FMU_STATE,
        String::new,
        |inst| {
            let size = size.as_mut().ok_or("size is NULL")?;
            inst.serialized_size(fmu_state, size)
        },
    )
}

/// `fmi2SerializeFMUstate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    fmu_state: Fmi2FmuState,
    serialized_state: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    with_instance(
        c,
        "fmi2SerializeFMUstate",
        mask::FMU_STATE,
        || format!("size={size}"),
        |inst| inst.serialize(fmu_state, serialized_state, size),
    )
}

/// `fmi2DeSerializeFMUstate`: corrupt or foreign bytes are an error.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    serialized_state: *const Fmi2Byte,
    size: usize,
    fmu_state: *mut Fmi2FmuState,
) -> Fmi2Status {
    with_instance(
        c,
        "fmi2DeSerializeFMUstate",
        mask::FMU_STATE,
        || format!("size={size}"),
        |inst| {
            let bytes = in_slice(serialized_state as *const u8, size, "serializedState[]")?;
            inst.deserialize(bytes, fmu_state)
        },
    )
}
