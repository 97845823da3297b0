//! FMU state calls on the shared state table: get, set, free, size,
//! serialize (keeping the bytes), and deserialize saved, mutated, truncated
//! or random bytes.

use std::ptr;

use axial_piston_fmu::fmi2::*;

use crate::harness::{Harness, BLOBS, STATES};
use crate::input::{Blob, Size};

impl Harness {
    /// `fmi2GetFMUstate` into table entry `st` (or a NULL slot).
    pub fn get_state(&mut self, slot: u8, st: u8, null: bool) {
        let got = self.with_state_slot(slot, st, null, "fmi2GetFMUstate", fmi2GetFMUstate);
        let Some((i, k, s)) = got else { return };
        if s == Fmi2Status::Ok {
            assert!(!self.states[k].is_null(), "fmi2GetFMUstate OK but no state");
            self.from_bytes[k] = self.tainted(i);
        }
    }

    /// `fmi2SetFMUstate` from table entry `st`, which may be foreign,
    /// stale or NULL.
    pub fn set_state(&mut self, slot: u8, st: u8) {
        let Some((i, c, _)) = self.slot(slot) else {
            return;
        };
        let k = st as usize % STATES;
        let s = unsafe { fmi2SetFMUstate(c, self.states[k]) };
        self.after(i, "fmi2SetFMUstate", s);
        if s == Fmi2Status::Ok && self.from_bytes[k] {
            self.slots[i].as_mut().unwrap().tainted = true;
        }
    }

    /// `fmi2FreeFMUstate` of table entry `st` (or a NULL slot).
    pub fn free_state(&mut self, slot: u8, st: u8, null: bool) {
        let got = self.with_state_slot(slot, st, null, "fmi2FreeFMUstate", fmi2FreeFMUstate);
        let Some((_, k, s)) = got else { return };
        if s == Fmi2Status::Ok && !null {
            assert!(
                self.states[k].is_null(),
                "fmi2FreeFMUstate OK but the pointer is not NULL"
            );
        }
    }

    /// `f` (named `name`) on the op's slot with a pointer to table entry
    /// `st` (or NULL), then the common checks: (slot index, entry, status),
    /// None if the slot is empty.
    fn with_state_slot(
        &mut self,
        slot: u8,
        st: u8,
        null: bool,
        name: &str,
        f: unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> Fmi2Status,
    ) -> Option<(usize, usize, Fmi2Status)> {
        let (i, c, _) = self.slot(slot)?;
        let k = st as usize % STATES;
        let p = self.state_slot(k, null);
        let s = unsafe { f(c, p) };
        self.after(i, name, s);
        Some((i, k, s))
    }

    /// `fmi2SerializedFMUstateSize` of table entry `st` (or into NULL).
    pub fn state_size(&mut self, slot: u8, st: u8, null: bool) {
        let Some((i, c, _)) = self.slot(slot) else {
            return;
        };
        let mut n = 0usize;
        let p = if null {
            ptr::null_mut()
        } else {
            &mut n as *mut usize
        };
        let s = unsafe { fmi2SerializedFMUstateSize(c, self.states[st as usize % STATES], p) };
        self.after(i, "fmi2SerializedFMUstateSize", s);
    }

    /// `fmi2SerializeFMUstate` of table entry `st` into a buffer of the
    /// size asked for, or less, more, none; the bytes are kept for
    /// [`deserialize`](Self::deserialize).
    pub fn serialize(&mut self, slot: u8, st: u8, size: Size, null_buf: bool) {
        let Some((i, c, _)) = self.slot(slot) else {
            return;
        };
        let state = self.states[st as usize % STATES];
        let mut n = 0usize;
        let s = unsafe { fmi2SerializedFMUstateSize(c, state, &mut n) };
        self.after(i, "fmi2SerializedFMUstateSize", s);
        if s != Fmi2Status::Ok {
            return;
        }
        let len = match size {
            Size::Exact => n,
            Size::Less(k) => n.saturating_sub(k as usize + 1),
            Size::More(k) => n + k as usize,
            Size::Zero => 0,
        };
        let mut buf = vec![0u8; len];
        let bp = if null_buf {
            ptr::null_mut()
        } else {
            buf.as_mut_ptr() as *mut Fmi2Byte
        };
        let s = unsafe { fmi2SerializeFMUstate(c, state, bp, len) };
        self.after(i, "fmi2SerializeFMUstate", s);
        if s == Fmi2Status::Ok {
            assert!(
                len >= n,
                "fmi2SerializeFMUstate OK into a buffer of {len} < {n} bytes"
            );
            buf.truncate(n);
            if self.blobs.len() == BLOBS {
                self.blobs.remove(0);
            }
            self.blobs.push(buf);
        }
    }

    /// `fmi2DeSerializeFMUstate` of `blob` into table entry `st` (or a
    /// NULL slot).
    pub fn deserialize(&mut self, slot: u8, blob: Blob, st: u8, null_slot: bool) {
        let Some((i, c, _)) = self.slot(slot) else {
            return;
        };
        let (bytes, null_bytes, len) = self.blob_bytes(blob);
        let bp = if null_bytes {
            ptr::null()
        } else {
            bytes.as_ptr() as *const Fmi2Byte
        };
        let k = st as usize % STATES;
        let sp = self.state_slot(k, null_slot);
        let s = unsafe { fmi2DeSerializeFMUstate(c, bp, len, sp) };
        self.after(i, "fmi2DeSerializeFMUstate", s);
        if s == Fmi2Status::Ok {
            self.from_bytes[k] = true;
        }
    }

    /// The bytes a [`Blob`] stands for: a saved state with up to 8 bytes
    /// flipped, cut and extended, or random bytes, or NULL with a length.
    /// Returns (bytes, NULL pointer?, length passed).
    fn blob_bytes(&self, blob: Blob) -> (Vec<u8>, bool, usize) {
        match blob {
            Blob::Saved {
                idx,
                flips,
                cut,
                extra,
            } if !self.blobs.is_empty() => {
                let mut b = self.blobs[idx as usize % self.blobs.len()].clone();
                for (pos, x) in flips.iter().take(8) {
                    if !b.is_empty() {
                        let k = *pos as usize % b.len();
                        b[k] ^= x;
                    }
                }
                if let Some(cut) = cut {
                    b.truncate(cut as usize);
                }
                b.extend(extra.iter().take(16));
                let n = b.len();
                (b, false, n)
            }
            Blob::Saved { extra, .. } => {
                let n = extra.len();
                (extra, false, n)
            }
            Blob::Random(b) => {
                let n = b.len();
                (b, false, n)
            }
            Blob::Null(n) => (Vec::new(), true, n as usize),
        }
    }
}
