//! Versioned binary encoding of FMU states (fmi2SerializeFMUstate).
//!
//! Layout: magic "APFS", format version u32, model kind string, then fields
//! in little endian. The reader checks every length, so corrupt or foreign
//! bytes give an error, never a panic.

use crate::error::ModelError;
use crate::registry::{Registry, Values};

const MAGIC: &[u8; 4] = b"APFS";
const VERSION: u32 = 1;

pub struct Writer {
    buf: Vec<u8>,
}

impl Writer {
    pub fn new(kind: &str) -> Writer {
        let mut w = Writer {
            buf: Vec::with_capacity(256),
        };
        w.buf.extend_from_slice(MAGIC);
        w.u32(VERSION);
        w.str(kind);
        w
    }
    pub fn u32(&mut self, x: u32) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    pub fn u64(&mut self, x: u64) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    pub fn f64(&mut self, x: f64) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    pub fn i32(&mut self, x: i32) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    pub fn str(&mut self, s: &str) {
        self.u64(s.len() as u64);
        self.buf.extend_from_slice(s.as_bytes());
    }
    /// A length-prefixed byte string (a part's own serialized state).
    pub fn bytes(&mut self, b: &[u8]) {
        self.u64(b.len() as u64);
        self.buf.extend_from_slice(b);
    }
    pub fn f64s(&mut self, xs: &[f64]) {
        self.u64(xs.len() as u64);
        for &x in xs {
            self.f64(x);
        }
    }
    pub fn values(&mut self, v: &Values) {
        self.f64s(&v.reals);
        self.u64(v.integers.len() as u64);
        for &i in &v.integers {
            self.i32(i);
        }
        self.u64(v.booleans.len() as u64);
        for &b in &v.booleans {
            self.buf.push(b as u8);
        }
        self.u64(v.strings.len() as u64);
        for s in &v.strings {
            self.str(s);
        }
    }
    pub fn finish(self) -> Vec<u8> {
        self.buf
    }
}

pub struct Reader<'a> {
    b: &'a [u8],
    pos: usize,
}

fn bad(what: &str) -> ModelError {
    ModelError(format!(
        "serialized FMU state is corrupt or truncated ({what})"
    ))
}

impl<'a> Reader<'a> {
    pub fn new(b: &'a [u8], kind: &str) -> Result<Reader<'a>, ModelError> {
        let mut r = Reader { b, pos: 0 };
        if r.take(4)? != MAGIC {
            return Err(ModelError(
                "bytes are not a serialized FMU state of this library".into(),
            ));
        }
        let v = r.u32()?;
        if v != VERSION {
            return Err(ModelError(format!(
                "serialized FMU state has format version {v}; this library reads {VERSION}"
            )));
        }
        let k = r.str()?;
        if k != kind {
            return Err(ModelError(format!(
                "serialized FMU state is of model kind '{k}', this instance is '{kind}'"
            )));
        }
        Ok(r)
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], ModelError> {
        let end = self.pos.checked_add(n).ok_or_else(|| bad("length"))?;
        if end > self.b.len() {
            return Err(bad("length"));
        }
        let s = &self.b[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    pub fn u32(&mut self) -> Result<u32, ModelError> {
        let s = self.take(4)?;
        Ok(u32::from_le_bytes([s[0], s[1], s[2], s[3]]))
    }
    pub fn u64(&mut self) -> Result<u64, ModelError> {
        let s = self.take(8)?;
        let mut a = [0u8; 8];
        a.copy_from_slice(s);
        Ok(u64::from_le_bytes(a))
    }
    pub fn f64(&mut self) -> Result<f64, ModelError> {
        Ok(f64::from_bits(self.u64()?))
    }
    pub fn i32(&mut self) -> Result<i32, ModelError> {
        Ok(self.u32()? as i32)
    }
    pub fn str(&mut self) -> Result<String, ModelError> {
        let n = self.u64()? as usize;
        let s = self.take(n)?;
        String::from_utf8(s.to_vec()).map_err(|_| bad("string"))
    }
    /// A byte string written by [`Writer::bytes`].
    pub fn bytes(&mut self) -> Result<Vec<u8>, ModelError> {
        let n = self.u64()? as usize;
        Ok(self.take(n)?.to_vec())
    }
    pub fn f64s(&mut self, expect: usize) -> Result<Vec<f64>, ModelError> {
        let n = self.u64()? as usize;
        if n != expect {
            return Err(bad("vector size"));
        }
        (0..n).map(|_| self.f64()).collect()
    }
    /// Values of the same shape as `like`.
    pub fn values(&mut self, like: &Values) -> Result<Values, ModelError> {
        let reals = self.f64s(like.reals.len())?;
        let n = self.u64()? as usize;
        if n != like.integers.len() {
            return Err(bad("integer count"));
        }
        let integers = (0..n).map(|_| self.i32()).collect::<Result<Vec<_>, _>>()?;
        let n = self.u64()? as usize;
        if n != like.booleans.len() {
            return Err(bad("boolean count"));
        }
        let booleans = self.take(n)?.iter().map(|&b| b != 0).collect();
        let n = self.u64()? as usize;
        if n != like.strings.len() {
            return Err(bad("string count"));
        }
        let strings = (0..n).map(|_| self.str()).collect::<Result<Vec<_>, _>>()?;
        Ok(Values {
            reals,
            integers,
            booleans,
            strings,
        })
    }
    /// Values of the shape of `like`, checked against the registry they
    /// belong to (types, ranges).
    pub fn checked_values(&mut self, reg: &Registry, like: &Values) -> Result<Values, ModelError> {
        let values = self.values(like)?;
        reg.validate_values(&values)
            .map_err(|e| ModelError(format!("serialized FMU state rejected: {e}")))?;
        Ok(values)
    }
    pub fn end(&self) -> Result<(), ModelError> {
        if self.pos == self.b.len() {
            Ok(())
        } else {
            Err(bad("trailing bytes"))
        }
    }
}
