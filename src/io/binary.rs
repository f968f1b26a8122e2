//! A little-endian byte writer and a bounds-checked reader for the checkpoint format. The reader
//! never allocates more than the bytes it has: a declared length is checked against what is
//! left of the input before anything is reserved.

/// FNV-1a 64-bit hash: stable across runs and platforms (unlike std's RandomState).
pub fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf29ce484222325;
    for b in bytes {
        h ^= *b as u64;
        h = h.wrapping_mul(0x100000001b3);
    }
    h
}

/// Appends little-endian values to a byte vector.
#[derive(Debug, Default)]
pub struct Writer {
    pub bytes: Vec<u8>,
}

impl Writer {
    pub fn u8(&mut self, v: u8) {
        self.bytes.push(v);
    }

    pub fn u32(&mut self, v: u32) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }

    pub fn u64(&mut self, v: u64) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }

    pub fn f64(&mut self, v: f64) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }

    pub fn bool(&mut self, v: bool) {
        self.u8(v as u8);
    }

    /// A length-prefixed UTF-8 string.
    pub fn str(&mut self, s: &str) {
        self.u64(s.len() as u64);
        self.bytes.extend_from_slice(s.as_bytes());
    }

    /// A length-prefixed sequence, each item written by `item`.
    pub fn seq<T>(&mut self, items: &[T], mut item: impl FnMut(&mut Self, &T)) {
        self.u64(items.len() as u64);
        for x in items {
            item(self, x);
        }
    }
}

/// Reads little-endian values from a byte slice; every error says what was expected where.
#[derive(Debug)]
pub struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        Reader { bytes, at: 0 }
    }

    /// Bytes not read yet.
    pub fn remaining(&self) -> usize {
        self.bytes.len() - self.at
    }

    pub fn position(&self) -> usize {
        self.at
    }

    pub fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        if n > self.remaining() {
            return Err(format!(
                "truncated at byte {}: expected {n} bytes of {what}, {} left",
                self.at,
                self.remaining()
            ));
        }
        let s = &self.bytes[self.at..self.at + n];
        self.at += n;
        Ok(s)
    }

    fn array<const N: usize>(&mut self, what: &str) -> Result<[u8; N], String> {
        let mut a = [0u8; N];
        a.copy_from_slice(self.take(N, what)?);
        Ok(a)
    }

    pub fn u8(&mut self, what: &str) -> Result<u8, String> {
        Ok(self.array::<1>(what)?[0])
    }

    pub fn u32(&mut self, what: &str) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.array(what)?))
    }

    pub fn u64(&mut self, what: &str) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.array(what)?))
    }

    pub fn f64(&mut self, what: &str) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.array(what)?))
    }

    pub fn bool(&mut self, what: &str) -> Result<bool, String> {
        match self.u8(what)? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!(
                "byte {}: expected 0 or 1 for {what}, got {b}",
                self.at - 1
            )),
        }
    }

    pub fn str(&mut self, what: &str) -> Result<String, String> {
        let n = self.len(1, what)?;
        let at = self.at;
        let s = self.take(n, what)?;
        String::from_utf8(s.to_vec()).map_err(|_| format!("byte {at}: {what} is not UTF-8"))
    }

    /// A sequence length whose items take at least `min_item_bytes` each, checked against the
    /// bytes left so that a corrupt length cannot make the caller allocate without bound.
    pub fn len(&mut self, min_item_bytes: usize, what: &str) -> Result<usize, String> {
        let at = self.at;
        let n = self.u64(what)?;
        let fits = usize::try_from(n)
            .ok()
            .filter(|&n| n.saturating_mul(min_item_bytes.max(1)) <= self.remaining());
        fits.ok_or_else(|| {
            format!(
                "byte {at}: {what} declares {n} items, more than the {} bytes left can hold",
                self.remaining()
            )
        })
    }

    /// A length-prefixed sequence, each item read by `item` (at least `min_item_bytes` each).
    pub fn seq<T>(
        &mut self,
        min_item_bytes: usize,
        what: &str,
        mut item: impl FnMut(&mut Self) -> Result<T, String>,
    ) -> Result<Vec<T>, String> {
        let n = self.len(min_item_bytes, what)?;
        (0..n).map(|_| item(self)).collect()
    }

    /// Fails unless every byte was read.
    pub fn finish(&self, what: &str) -> Result<(), String> {
        match self.remaining() {
            0 => Ok(()),
            n => Err(format!("{n} unexpected bytes after the {what}")),
        }
    }
}

/// Checks shared by the codecs' tests.
#[cfg(test)]
pub(crate) mod testing {
    use super::{Reader, Writer};
    use std::fmt::Debug;

    /// Encodes `value`, decodes it (every byte read) and checks that the decoded value prints
    /// the same and encodes to the same bytes; returns the bytes and the decoded value.
    pub fn round_trip<T: Debug>(
        value: &T,
        encode: impl Fn(&mut Writer, &T),
        decode: impl Fn(&mut Reader) -> Result<T, String>,
    ) -> (Vec<u8>, T) {
        let mut w = Writer::default();
        encode(&mut w, value);
        let mut r = Reader::new(&w.bytes);
        let back = decode(&mut r).unwrap();
        r.finish("round trip").unwrap();
        assert_eq!(format!("{value:?}"), format!("{back:?}"));
        let mut again = Writer::default();
        encode(&mut again, &back);
        assert_eq!(w.bytes, again.bytes);
        (w.bytes, back)
    }

    /// Every proper prefix of `bytes` fails to decode.
    pub fn every_truncation_fails<T>(
        bytes: &[u8],
        decode: impl Fn(&mut Reader) -> Result<T, String>,
    ) {
        for cut in 0..bytes.len() {
            assert!(
                decode(&mut Reader::new(&bytes[..cut])).is_err(),
                "cut at {cut}"
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_is_bitwise() {
        let mut w = Writer::default();
        w.u8(7);
        w.u32(0xdead_beef);
        w.u64(u64::MAX - 3);
        w.f64(-0.0);
        w.f64(f64::from_bits(0x7ff8_0000_0000_0123));
        w.bool(true);
        w.str("Δt ok");
        w.seq(&[1.5, 2.5], |w, x| w.f64(*x));
        let mut r = Reader::new(&w.bytes);
        assert_eq!(r.u8("a").unwrap(), 7);
        assert_eq!(r.u32("b").unwrap(), 0xdead_beef);
        assert_eq!(r.u64("c").unwrap(), u64::MAX - 3);
        assert_eq!(r.f64("d").unwrap().to_bits(), (-0.0f64).to_bits());
        assert_eq!(r.f64("e").unwrap().to_bits(), 0x7ff8_0000_0000_0123);
        assert!(r.bool("f").unwrap());
        assert_eq!(r.str("g").unwrap(), "Δt ok");
        assert_eq!(r.seq(8, "h", |r| r.f64("x")).unwrap(), [1.5, 2.5]);
        r.finish("test").unwrap();
    }

    #[test]
    fn huge_declared_length_is_refused_before_allocating() {
        let mut w = Writer::default();
        w.u64(u64::MAX / 2);
        w.f64(1.0);
        let err = Reader::new(&w.bytes)
            .seq(8, "pressures", |r| r.f64("p"))
            .unwrap_err();
        assert!(err.contains("pressures declares"), "{err}");
    }

    #[test]
    fn truncation_names_the_position() {
        let err = Reader::new(&[1, 2, 3]).u64("step").unwrap_err();
        assert_eq!(err, "truncated at byte 0: expected 8 bytes of step, 3 left");
    }

    #[test]
    fn fnv1a_known_values() {
        assert_eq!(fnv1a(b""), 0xcbf29ce484222325);
        assert_eq!(fnv1a(b"a"), 0xaf63dc4c8601ec8c);
    }
}
