//! Little-endian byte codec of saved states, every read checked against
//! the bytes left before anything is allocated.

/// Appends little-endian values to a byte buffer.
pub struct Writer(pub Vec<u8>);

impl Writer {
    /// A byte.
    pub fn u8(&mut self, v: u8) {
        self.0.push(v);
    }
    /// A u32.
    pub fn u32(&mut self, v: u32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    /// A u64.
    pub fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    /// An f64.
    pub fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    /// A u32 count and that many f64s.
    pub fn reals(&mut self, v: &[f64]) {
        self.u32(v.len() as u32);
        v.iter().for_each(|&x| self.f64(x));
    }
    /// A u64 count and that many f64s.
    pub fn long_reals(&mut self, v: &[f64]) {
        self.u64(v.len() as u64);
        v.iter().for_each(|&x| self.f64(x));
    }
}

/// Reads little-endian values, every read checked against the bytes left.
pub struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    /// A reader of `bytes` from byte `at`.
    pub fn new(bytes: &'a [u8], at: usize) -> Self {
        Self { bytes, at }
    }

    /// The next byte to be read.
    pub fn position(&self) -> usize {
        self.at
    }

    /// The next `n` bytes.
    pub fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        if self.bytes.len() - self.at < n {
            return Err(format!(
                "truncated at byte {} while reading {what}",
                self.at
            ));
        }
        let s = &self.bytes[self.at..self.at + n];
        self.at += n;
        Ok(s)
    }
    /// The next `N` bytes.
    pub fn array<const N: usize>(&mut self, what: &str) -> Result<[u8; N], String> {
        let mut a = [0; N];
        a.copy_from_slice(self.take(N, what)?);
        Ok(a)
    }
    /// A byte.
    pub fn u8(&mut self, what: &str) -> Result<u8, String> {
        Ok(self.array::<1>(what)?[0])
    }
    /// A u32.
    pub fn u32(&mut self, what: &str) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.array(what)?))
    }
    /// A u64.
    pub fn u64(&mut self, what: &str) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.array(what)?))
    }
    /// An f64.
    pub fn f64(&mut self, what: &str) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.array(what)?))
    }
    /// Checks that `n` items of `item` bytes fit in what is left.
    pub fn count(&mut self, n: u64, item: usize, what: &str) -> Result<usize, String> {
        let left = (self.bytes.len() - self.at) as u64;
        if n.saturating_mul(item as u64) > left {
            return Err(format!(
                "{what}: {n} values announced, only {left} bytes left"
            ));
        }
        Ok(n as usize)
    }
    /// `n` f64s.
    pub fn reals_n(&mut self, n: usize, what: &str) -> Result<Vec<f64>, String> {
        (0..n).map(|_| self.f64(what)).collect()
    }
    /// A u32 count and that many f64s.
    pub fn reals(&mut self, what: &str) -> Result<Vec<f64>, String> {
        let n = self.u32(what)?;
        let n = self.count(u64::from(n), 8, what)?;
        self.reals_n(n, what)
    }
    /// A u64 count and that many f64s.
    pub fn long_reals(&mut self, what: &str) -> Result<Vec<f64>, String> {
        let n = self.u64(what)?;
        let n = self.count(n, 8, what)?;
        self.reals_n(n, what)
    }
    /// A u32 count that must equal `expected`.
    pub fn expect_len(&mut self, what: &str, expected: usize) -> Result<(), String> {
        let n = self.u32(what)? as usize;
        if n != expected {
            return Err(format!("{what}: {n} values where this FMU has {expected}"));
        }
        Ok(())
    }
}
