//! FAST's binary tabular output, `<RootName>.outb` (FAST v7.02 `WrBinOutput`, the layout
//! FAST v8 / OpenFAST kept and that `ReadFASTbinary.m`, openfast_io and welib read).
//!
//! Little-endian stream, no record markers:
//!
//! | field | type |
//! |---|---|
//! | FileID: 1 with packed time, 2 time as first + increment, 3 unpacked (float64), 4 as 2 with name length | i16 |
//! | (FileID 4) length of names and units | i16 |
//! | NumOutChans, NT | i32, i32 |
//! | FileID 1: TimeScl, TimeOff; else TimeOut1, TimeIncrement | f64, f64 |
//! | (FileID != 3) ColScl, ColOff per channel | f32 x n, f32 x n |
//! | LenDesc, then the description | i32, LenDesc bytes |
//! | names, then units (Time first, each padded to 10 characters; units in parentheses) | (n+1) x 10 bytes each |
//! | (FileID 1) packed time | i32 x NT |
//! | data, row by row | i16 (FileID 3: f64) x n x NT |
//!
//! FAST v7.02 as a program writes FileID 2: each channel is mapped linearly onto the 16-bit
//! range by its own minimum and maximum (`ColScl = 65535 / (max - min)`, 1 for a constant
//! channel; `ColOff = -32768 - ColScl min`), in single precision like FAST's `AllOutData`, and
//! rounded to the nearest integer. A value reads back as `(packed - ColOff) / ColScl`, within
//! half a step, `(max - min) / 131070`, of what was computed.
#![allow(non_snake_case)]

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::error::InputError;
use crate::output::out_file::OutFile;

/// FileFmtID_WithTime: time packed as 32-bit integers.
pub const FILE_FMT_WITH_TIME: i16 = 1;
/// FileFmtID_WithoutTime: the first time and the increment (what FAST v7.02 writes).
pub const FILE_FMT_WITHOUT_TIME: i16 = 2;
/// FileFmtID_NoCompressWithoutTime (FAST v8): float64 data, no scaling.
pub const FILE_FMT_NO_COMPRESS: i16 = 3;
/// FileFmtID_ChanLen_In (OpenFAST): as 2, with the name length in the header.
pub const FILE_FMT_CHAN_LEN_IN: i16 = 4;

/// Characters per channel name and unit (FAST's LenName, LenUnit).
pub const LEN_NAME: usize = 10;

/// The packing of one channel: `packed = round(scl v + off)` in single precision.
fn scale(min: f32, max: f32) -> (f32, f32) {
    const INT_MIN: f32 = -32768.0;
    const INT_RNG: f32 = 65535.0;
    let scl = if max == min { 1.0 } else { INT_RNG / (max - min) };
    (scl, INT_MIN - scl * min)
}

/// Fortran NINT of a clamped single-precision value.
fn pack(v: f32, scl: f32, off: f32) -> i16 {
    (scl * v + off).clamp(-32768.0, 32767.0).round() as i16
}

/// `s` cut or blank-padded to [`LEN_NAME`] bytes (latin-1; other characters become `?`).
fn padded(s: &str) -> Vec<u8> {
    let mut b: Vec<u8> = s.chars().take(LEN_NAME).map(|c| if (c as u32) < 256 { c as u8 } else { b'?' }).collect();
    b.resize(LEN_NAME, b' ');
    b
}

/// Writes a FileID-2 `.outb` (FAST v7.02 `WrBinOutput`): `names`/`units` without the time
/// column, `rows` one per output time, starting at `time0` and `dt` apart.
pub fn write(
    path: &Path,
    desc: &str,
    names: &[String],
    units: &[String],
    time0: f64,
    dt: f64,
    rows: &[Vec<f32>],
) -> crate::Result<()> {
    let bytes = encode(desc, names, units, time0, dt, rows);
    let io = |e| crate::Error::io(path, e);
    let mut f = std::fs::File::create(path).map_err(io)?;
    f.write_all(&bytes).map_err(io)?;
    f.flush().map_err(io)
}

/// The bytes [`write`] writes.
pub fn encode(desc: &str, names: &[String], units: &[String], time0: f64, dt: f64, rows: &[Vec<f32>]) -> Vec<u8> {
    let n = names.len();
    let nt = rows.len();
    // Each channel's range, from its first value (WrBinOutput's ColMin/ColMax loop).
    let mut lo = rows.first().cloned().unwrap_or_else(|| vec![0.0; n]);
    let mut hi = lo.clone();
    for r in rows.iter().skip(1) {
        for (i, &v) in r.iter().enumerate() {
            if v > hi[i] {
                hi[i] = v;
            } else if v < lo[i] {
                lo[i] = v;
            }
        }
    }
    let (scl, off): (Vec<f32>, Vec<f32>) = lo.iter().zip(&hi).map(|(&a, &b)| scale(a, b)).unzip();
    let desc = desc.trim_end();
    let mut out = Vec::with_capacity(64 + desc.len() + 2 * LEN_NAME * (n + 1) + 8 * n + 2 * n * nt);
    out.extend(FILE_FMT_WITHOUT_TIME.to_le_bytes());
    out.extend((n as i32).to_le_bytes());
    out.extend((nt as i32).to_le_bytes());
    out.extend(time0.to_le_bytes());
    out.extend(dt.to_le_bytes());
    scl.iter().for_each(|v| out.extend(v.to_le_bytes()));
    off.iter().for_each(|v| out.extend(v.to_le_bytes()));
    let d: Vec<u8> = desc.chars().map(|c| if (c as u32) < 256 { c as u8 } else { b'?' }).collect();
    out.extend((d.len() as i32).to_le_bytes());
    out.extend(&d);
    out.extend(padded("Time"));
    names.iter().for_each(|s| out.extend(padded(s)));
    out.extend(padded("(s)"));
    units.iter().for_each(|s| out.extend(padded(s)));
    for r in rows {
        for (i, &v) in r.iter().enumerate() {
            out.extend(pack(v, scl[i], off[i]).to_le_bytes());
        }
    }
    out
}

/// A `.outb` read back (any FileID 1-4).
#[derive(Debug, Clone, PartialEq)]
pub struct OutbFile {
    pub path: PathBuf,
    pub file_id: i16,
    pub description: String,
    /// Names and units, the time column first (units without their parentheses trimmed).
    pub names: Vec<String>,
    pub units: Vec<String>,
    /// By column, the time first.
    pub columns: Vec<Vec<f64>>,
    /// Half the packing step of each channel (0 for unpacked data); time first.
    pub resolution: Vec<f64>,
}

struct Bytes<'a> {
    b: &'a [u8],
    at: usize,
    path: &'a Path,
}

impl<'a> Bytes<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], InputError> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.b.len()).ok_or_else(|| {
            InputError::invalid(
                self.path,
                None,
                what,
                format!("expected at byte {}, found end of file ({} bytes)", self.at, self.b.len()),
            )
        })?;
        let s = &self.b[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn i16(&mut self, what: &str) -> Result<i16, InputError> {
        Ok(i16::from_le_bytes(self.take(2, what)?.try_into().unwrap()))
    }
    fn i32(&mut self, what: &str) -> Result<i32, InputError> {
        Ok(i32::from_le_bytes(self.take(4, what)?.try_into().unwrap()))
    }
    fn f32s(&mut self, n: usize, what: &str) -> Result<Vec<f32>, InputError> {
        Ok(self.take(4 * n, what)?.chunks_exact(4).map(|c| f32::from_le_bytes(c.try_into().unwrap())).collect())
    }
    fn f64(&mut self, what: &str) -> Result<f64, InputError> {
        Ok(f64::from_le_bytes(self.take(8, what)?.try_into().unwrap()))
    }
    fn text(&mut self, n: usize, what: &str) -> Result<String, InputError> {
        Ok(self.take(n, what)?.iter().map(|&c| c as char).collect::<String>().trim().to_string())
    }
}

impl OutbFile {
    pub fn read(path: &Path) -> Result<OutbFile, InputError> {
        let bytes = crate::input::grammar::read_input(path)?;
        Self::from_bytes(path, &bytes)
    }

    /// Parses `.outb` bytes (ReadFASTbinary.m's reading); errors name the field and byte.
    pub fn from_bytes(path: &Path, bytes: &[u8]) -> Result<OutbFile, InputError> {
        let mut r = Bytes { b: bytes, at: 0, path };
        let file_id = r.i16("FileID")?;
        if !(1..=4).contains(&file_id) {
            return Err(InputError::invalid(path, None, "FileID", format!("must be 1, 2, 3 or 4, found {file_id}")));
        }
        let len_name = if file_id == FILE_FMT_CHAN_LEN_IN { r.i16("LenName")?.max(0) as usize } else { LEN_NAME };
        let n = r.i32("NumOutChans")?;
        let nt = r.i32("NT")?;
        if n < 0 || nt < 0 || (n as u64) * (nt as u64) * 2 > bytes.len() as u64 {
            return Err(InputError::invalid(
                path,
                None,
                "NumOutChans, NT",
                format!("{n} channels x {nt} steps do not fit in the file's {} bytes", bytes.len()),
            ));
        }
        let (n, nt) = (n as usize, nt as usize);
        let (t1, t2) = (r.f64("TimeScl/TimeOut1")?, r.f64("TimeOff/TimeIncrement")?);
        let (scl, off) = if file_id != FILE_FMT_NO_COMPRESS {
            (r.f32s(n, "ColScl")?, r.f32s(n, "ColOff")?)
        } else {
            (vec![1.0; n], vec![0.0; n])
        };
        let len_desc = r.i32("LenDesc")?.max(0) as usize;
        let description = r.text(len_desc, "DescStr")?;
        let names = (0..=n).map(|_| r.text(len_name, "ChanName")).collect::<Result<Vec<_>, _>>()?;
        let units = (0..=n).map(|_| r.text(len_name, "ChanUnit")).collect::<Result<Vec<_>, _>>()?;
        let time: Vec<f64> = if file_id == FILE_FMT_WITH_TIME {
            let raw = r.take(4 * nt, "packed time")?;
            raw.chunks_exact(4).map(|c| (i32::from_le_bytes(c.try_into().unwrap()) as f64 - t2) / t1).collect()
        } else {
            (0..nt).map(|i| t1 + t2 * i as f64).collect()
        };
        let mut columns = vec![Vec::with_capacity(nt); n + 1];
        columns[0] = time;
        if file_id == FILE_FMT_NO_COMPRESS {
            let raw = r.take(8 * n * nt, "channel data")?;
            for (k, c) in raw.chunks_exact(8).enumerate() {
                columns[1 + k % n].push(f64::from_le_bytes(c.try_into().unwrap()));
            }
        } else {
            let raw = r.take(2 * n * nt, "channel data")?;
            for (k, c) in raw.chunks_exact(2).enumerate() {
                let i = k % n;
                let p = i16::from_le_bytes(c.try_into().unwrap()) as f64;
                columns[1 + i].push((p - off[i] as f64) / scl[i] as f64);
            }
        }
        let mut resolution = vec![if file_id == FILE_FMT_WITH_TIME { 0.5 / t1 } else { 0.0 }];
        resolution.extend(scl.iter().map(|&s| if file_id == FILE_FMT_NO_COMPRESS { 0.0 } else { 0.5 / s as f64 }));
        Ok(OutbFile { path: path.to_path_buf(), file_id, description, names, units, columns, resolution })
    }

    /// As an [`OutFile`] (for `compare`, `crunch`, `plot`): the description as the header line.
    pub fn to_out_file(&self) -> OutFile {
        OutFile {
            path: self.path.clone(),
            header_lines: vec![self.description.clone()],
            title: String::new(),
            names: self.names.clone(),
            units: self.units.clone(),
            columns: self.columns.clone(),
            tab_delimited: true,
            crlf: false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_within_half_a_step() {
        let names = vec!["GenPwr".to_string(), "Const".to_string(), "RootMzc1".to_string()];
        let units = vec!["(kW)".to_string(), "(-)".to_string(), "(kN·m)".to_string()];
        let rows: Vec<Vec<f32>> =
            (0..500).map(|i| vec![(i as f32 * 0.37).sin() * 5000.0, 2.5, -1e-3 + (i as f32) * 1e-6]).collect();
        let b = encode("These predictions were generated by test.", &names, &units, 0.5, 0.0125, &rows);
        let f = OutbFile::from_bytes(Path::new("x.outb"), &b).unwrap();
        assert_eq!(f.file_id, FILE_FMT_WITHOUT_TIME);
        assert_eq!(f.names, vec!["Time", "GenPwr", "Const", "RootMzc1"]);
        assert_eq!(f.units, vec!["(s)", "(kW)", "(-)", "(kN·m)"]);
        assert_eq!(f.description, "These predictions were generated by test.");
        assert_eq!(f.columns[0].len(), 500);
        assert!((f.columns[0][499] - (0.5 + 499.0 * 0.0125)).abs() < 1e-12);
        for (k, r) in rows.iter().enumerate() {
            for i in 0..3 {
                let err = (f.columns[1 + i][k] - r[i] as f64).abs();
                // Half a step, plus single-precision rounding of scl*v+off (values up to 32768).
                assert!(err <= f.resolution[1 + i] * 1.01 + 1e-6 * r[i].abs() as f64, "{i} {k}: {err}");
            }
        }
        // A constant channel keeps its value exactly; the extremes map to the ends.
        assert!(f.columns[2].iter().all(|&v| v == 2.5));
        let packed = |k: usize, i: usize| i16::from_le_bytes(b[b.len() - 2 * 3 * (500 - k) + 2 * i..][..2].try_into().unwrap());
        let (kmax, _) = rows.iter().enumerate().max_by(|a, b| a.1[0].total_cmp(&b.1[0])).unwrap();
        assert_eq!(packed(kmax, 0), 32767);
        assert_eq!(packed(0, 2), -32768);
    }

    #[test]
    fn truncated_and_foreign_files_are_errors() {
        let b = encode("d", &["A".to_string()], &["(m)".to_string()], 0.0, 0.1, &[vec![1.0], vec![2.0]]);
        let e = OutbFile::from_bytes(Path::new("x.outb"), &b[..b.len() - 1]).unwrap_err().to_string();
        assert!(e.starts_with("x.outb: channel data expected at byte"), "{e}");
        let e = OutbFile::from_bytes(Path::new("x.outb"), b"Time  GenPwr").unwrap_err().to_string();
        assert!(e.contains("FileID must be 1, 2, 3 or 4"), "{e}");
    }
}
