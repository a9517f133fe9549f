//! A zip bomb written by hand: one entry whose deflate stream (fixed Huffman codes: a literal
//! 0, then length-258 distance-1 matches) expands to about 2 GB from about 12 MB. Nothing is
//! compressed at test time and no blob is stored in the repo.

use std::io::Write;
use std::path::Path;

/// LSB-first bit packer (deflate's bit order).
struct Bits {
    out: Vec<u8>,
    acc: u64,
    n: u32,
}

impl Bits {
    /// `len` bits of `value`, least significant first.
    fn put(&mut self, value: u64, len: u32) {
        self.acc |= value << self.n;
        self.n += len;
        while self.n >= 8 {
            self.out.push(self.acc as u8);
            self.acc >>= 8;
            self.n -= 8;
        }
    }

    /// A Huffman code: its bits go most significant first.
    fn code(&mut self, code: u64, len: u32) {
        let rev = (0..len).fold(0, |r, i| r | (((code >> i) & 1) << (len - 1 - i)));
        self.put(rev, len);
    }

    fn finish(mut self) -> Vec<u8> {
        if self.n > 0 {
            self.out.push(self.acc as u8);
        }
        self.out
    }
}

/// Matches of 258 bytes after the first literal: 1 + 258 * MATCHES = 2_000_000_005 bytes.
const MATCHES: u64 = 7_751_938;

/// Uncompressed size of the bomb entry.
pub const BOMB_BYTES: u64 = 1 + 258 * MATCHES;

/// The raw deflate stream of BOMB_BYTES zero bytes.
fn zeros_stream() -> Vec<u8> {
    let mut b = Bits {
        out: Vec::with_capacity((MATCHES * 13 / 8 + 16) as usize),
        acc: 0,
        n: 0,
    };
    b.put(1, 1); // BFINAL
    b.put(1, 2); // BTYPE = 01, fixed Huffman
    b.code(0x30, 8); // literal 0
    for _ in 0..MATCHES {
        b.code(0xc5, 8); // length code 285 = 258 bytes
        b.code(0, 5); // distance code 0 = distance 1
    }
    b.code(0, 7); // end of block
    b.finish()
}

fn u16le(v: &mut Vec<u8>, x: u16) {
    v.extend_from_slice(&x.to_le_bytes());
}
fn u32le(v: &mut Vec<u8>, x: u32) {
    v.extend_from_slice(&x.to_le_bytes());
}

/// Writes a zip with one deflated entry `name` of BOMB_BYTES zeros whose headers declare
/// `declared` uncompressed bytes (the truth, or a lie). The CRC is not computed: a reader
/// that respects its size limit stops long before it could check it.
pub fn write_bomb(path: &Path, name: &str, declared: u32) {
    let data = zeros_stream();
    let csize = u32::try_from(data.len()).expect("small");
    let crc = 0u32;
    let mut local = Vec::new();
    u32le(&mut local, 0x0403_4b50);
    for x in [20u16, 0, 8, 0, 0x21] {
        u16le(&mut local, x); // version, flags, deflate, time, date 1980-01-01
    }
    u32le(&mut local, crc);
    u32le(&mut local, csize);
    u32le(&mut local, declared);
    u16le(&mut local, name.len() as u16);
    u16le(&mut local, 0);
    local.extend_from_slice(name.as_bytes());

    let mut central = Vec::new();
    u32le(&mut central, 0x0201_4b50);
    for x in [20u16, 20, 0, 8, 0, 0x21] {
        u16le(&mut central, x);
    }
    u32le(&mut central, crc);
    u32le(&mut central, csize);
    u32le(&mut central, declared);
    for x in [name.len() as u16, 0, 0, 0, 0] {
        u16le(&mut central, x); // name, extra, comment, disk, internal attributes
    }
    u32le(&mut central, 0); // external attributes
    u32le(&mut central, 0); // local header offset
    central.extend_from_slice(name.as_bytes());

    let cd_offset = (local.len() + data.len()) as u32;
    let mut end = Vec::new();
    u32le(&mut end, 0x0605_4b50);
    for x in [0u16, 0, 1, 1] {
        u16le(&mut end, x);
    }
    u32le(&mut end, central.len() as u32);
    u32le(&mut end, cd_offset);
    u16le(&mut end, 0);

    let mut f = std::fs::File::create(path).expect("create bomb");
    for part in [&local, &data, &central, &end] {
        f.write_all(part).expect("write bomb");
    }
}
