//! The FMU states an instance owns (`fmi2GetFMUstate` and friends).
//!
//! The instance keeps the address of every state it handed out, so that a
//! foreign, freed or made-up `fmi2FMUstate` is refused by lookup instead of
//! being dereferenced; the states themselves and their serialized form are
//! in [`fmu_state`](crate::fmi2::fmu_state).

use super::Instance;
use crate::fmi2::fmu_state::FmuState;
use crate::fmi2::types::*;

impl Instance {
    /// Store `st` in `*slot`: reuse the state there if it is ours, else
    /// allocate a new one.
    ///
    /// # Safety
    /// `slot` must be valid for reads and writes.
    unsafe fn store_state(&mut self, slot: *mut Fmi2FmuState, st: FmuState) {
        let old = *slot;
        if !old.is_null() && self.fmu_states.contains(&(old as usize)) {
            // SAFETY: in the set, so a live Box<FmuState> of ours.
            *(old as *mut FmuState) = st;
        } else {
            // FMI 2.0 says a non-NULL *FMUstate is a state of this instance;
            // anything else (uninitialised, foreign) is not dereferenced but
            // replaced by a new state.
            let p = Box::into_raw(Box::new(st));
            self.fmu_states.insert(p as usize);
            *slot = p as Fmi2FmuState;
        }
    }

    /// The state behind `p`, if it is one of ours. The pointer is live
    /// until `fmi2FreeFMUstate` or the instance's drop, and no reference to
    /// it outlives one FMI call.
    fn state_ptr(&self, p: Fmi2FmuState) -> Result<*mut FmuState, String> {
        if p.is_null() {
            return Err("FMUstate is NULL".into());
        }
        if !self.fmu_states.contains(&(p as usize)) {
            return Err(format!(
                "FMUstate {p:p} was not created by this instance or has been freed"
            ));
        }
        Ok(p as *mut FmuState)
    }

    /// `fmi2GetFMUstate`.
    ///
    /// # Safety
    /// `slot` must be NULL or valid for reads and writes.
    pub unsafe fn get_fmu_state(&mut self, slot: *mut Fmi2FmuState) -> Result<Fmi2Status, String> {
        if slot.is_null() {
            return Err("FMUstate (the pointer to the state pointer) is NULL".into());
        }
        let st = FmuState::new(self.model.snapshot(), self.state, self.clock);
        self.store_state(slot, st);
        Ok(Fmi2Status::Ok)
    }

    /// `fmi2SetFMUstate`: model, time and call-sequence state as when taken.
    pub fn set_fmu_state(&mut self, p: Fmi2FmuState) -> Result<Fmi2Status, String> {
        // SAFETY: state_ptr checked that it is a live state of ours.
        let st = unsafe { &*self.state_ptr(p)? };
        self.model
            .restore(&*st.model)
            .map_err(|e| format!("restoring the FMU state failed: {e}"))?;
        self.clock = st.clock;
        self.state = st.state;
        Ok(Fmi2Status::Ok)
    }

    /// `fmi2FreeFMUstate`; `*slot == NULL` is ignored.
    ///
    /// # Safety
    /// `slot` must be NULL or valid for reads and writes.
    pub unsafe fn free_fmu_state(&mut self, slot: *mut Fmi2FmuState) -> Result<Fmi2Status, String> {
        if slot.is_null() {
            return Err("FMUstate (the pointer to the state pointer) is NULL".into());
        }
        let p = *slot;
        if p.is_null() {
            return Ok(Fmi2Status::Ok);
        }
        self.state_ptr(p)?;
        self.fmu_states.remove(&(p as usize));
        drop(Box::from_raw(p as *mut FmuState));
        *slot = std::ptr::null_mut();
        Ok(Fmi2Status::Ok)
    }

    /// `fmi2SerializedFMUstateSize`.
    pub fn serialized_size(&self, p: Fmi2FmuState, size: &mut usize) -> Result<Fmi2Status, String> {
        // SAFETY: state_ptr checked that it is a live state of ours.
        let st = unsafe { &mut *self.state_ptr(p)? };
        *size = st.bytes(&self.guid).len();
        Ok(Fmi2Status::Ok)
    }

    /// `fmi2SerializeFMUstate` into `buf` (at least the size reported by
    /// `fmi2SerializedFMUstateSize`).
    ///
    /// # Safety
    /// `buf` must be NULL or valid for `size` bytes of writes.
    pub unsafe fn serialize(
        &self,
        p: Fmi2FmuState,
        buf: *mut Fmi2Byte,
        size: usize,
    ) -> Result<Fmi2Status, String> {
        let st = &mut *self.state_ptr(p)?;
        let bytes = st.bytes(&self.guid);
        if bytes.len() > size {
            return Err(format!(
                "buffer of {size} bytes is too small; the state needs {} (fmi2SerializedFMUstateSize)",
                bytes.len()
            ));
        }
        if buf.is_null() {
            return Err("serializedState is NULL".into());
        }
        std::ptr::copy_nonoverlapping(bytes.as_ptr(), buf as *mut u8, bytes.len());
        Ok(Fmi2Status::Ok)
    }

    /// `fmi2DeSerializeFMUstate`: validates the bytes completely before
    /// touching `*slot`.
    ///
    /// # Safety
    /// `slot` must be NULL or valid for reads and writes.
    pub unsafe fn deserialize(
        &mut self,
        bytes: &[u8],
        slot: *mut Fmi2FmuState,
    ) -> Result<Fmi2Status, String> {
        if slot.is_null() {
            return Err("FMUstate (the pointer to the state pointer) is NULL".into());
        }
        let st = FmuState::decode(bytes, &self.guid, &*self.model)?;
        self.store_state(slot, st);
        Ok(Fmi2Status::Ok)
    }

    /// Number of FMU states this instance currently owns.
    pub fn fmu_state_count(&self) -> usize {
        self.fmu_states.len()
    }
}
