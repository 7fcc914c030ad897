//! Full-field wind file readers (InflowWind in AeroDyn v13.00.00a, FFWind.f90): Bladed-style
//! binary `.wnd` with its `.sum` summary (and `.twr` tower file when present), and TurbSim `.bts`.
//! Also the choice of wind-file kind (InflowWindMod.f90 `GetWindType`, then `FF_Init`'s
//! first-integer test).
//!
//! Binary files are little-endian streams (Fortran `ACCESS='STREAM'`), no record markers.
//! Velocities are stored as f64 m/s in [`FullFieldWind::data`] with the layout
//! `[it][iz][iy][component]` (component 0 = u along the mean wind, 1 = v lateral, 2 = w up),
//! where grid point `(iz, iy)` sits at `z = GridBase + iz FFDZ` above the ground and
//! `y = -FFYHWid + iy FFDY` (AeroDyn's y, to the left looking downwind; the Bladed column order
//! is already reversed for clockwise files, as `Read_Bladed_Grids` does). Time slice `it` is
//! `it FFDTime` after the start of the field; InflowWind shifts time by `(FFYHWid - x)/MeanFFWS`
//! when it interpolates (the inflow module's job, not the reader's).

#![allow(non_snake_case)]

use std::path::{Path, PathBuf};

use crate::error::InputError;
use crate::input::grammar::{items, parse_logical, parse_real, SourceFile};
use crate::input::hh_wind::HubHeightWind;
use crate::input::paths;

/// The kind of a wind file, with the files located on disk.
#[derive(Debug, Clone, PartialEq)]
pub enum WindFileKind {
    /// Hub-height text file (HHWind).
    HubHeight { path: PathBuf },
    /// Bladed-style binary full field (`.wnd`) with its summary file (`.sum`) and, if one exists
    /// beside it, the binary tower file (`.twr`).
    Bladed { wnd: PathBuf, sum: PathBuf, twr: Option<PathBuf> },
    /// TurbSim binary full field (file ID 7).
    TurbSim { bts: PathBuf },
}

impl WindFileKind {
    /// The main wind file.
    pub fn path(&self) -> &Path {
        match self {
            WindFileKind::HubHeight { path } => path,
            WindFileKind::Bladed { wnd, .. } => wnd,
            WindFileKind::TurbSim { bts } => bts,
        }
    }
}

/// A wind file read into memory.
#[derive(Debug, Clone)]
pub enum WindData {
    HubHeight(HubHeightWind),
    FullField(FullFieldWind),
}

/// Reads the wind file of the given kind.
pub fn read_wind(kind: &WindFileKind) -> Result<WindData, InputError> {
    match kind {
        WindFileKind::HubHeight { path } => HubHeightWind::read(path).map(WindData::HubHeight),
        _ => FullFieldWind::read_kind(kind).map(WindData::FullField),
    }
}

/// The kind of the wind file at `path` (a path as written, joined to its directory), chosen as
/// InflowWind's `GetWindType` and `FF_Init` do:
///
/// * a name starting with `USERWIND` is user-defined wind: refused (not supported);
/// * no extension: a Bladed-style full field, `.wnd` appended;
/// * extension starting `WND` (3 characters compared, any case): full field if a `.sum` file
///   exists beside it, otherwise hub-height;
/// * `BTS`: binary full field; `CTP` (coherent turbulence) and `FDP` (4-D wind): refused;
/// * anything else: hub-height text.
///
/// A full-field file is then opened and its first 2-byte integer decides: 7 is TurbSim,
/// -1, -2, -3, -99 Bladed-style (which needs the `.sum`), anything else is refused.
///
/// Unlike GetWindType, only the last path component is searched for the extension dot (a dot in
/// a directory name such as `..\Wind\turb` is not an extension); names are matched on disk
/// case-insensitively, as on Windows.
pub fn wind_kind(path: &Path) -> Result<WindFileKind, InputError> {
    classify(path).map_err(|m| InputError::invalid(path, None, "WindFile", m))
}

/// [`wind_kind`] for a name written in `referrer` at `line` for `variable`: errors name that line.
pub fn wind_kind_named(referrer: &Path, line: usize, variable: &str, name: &str) -> Result<WindFileKind, InputError> {
    let joined = paths::joined(referrer, name);
    classify(&joined).map_err(|m| {
        let m = match paths::windows_drive(name) {
            Some(d) if m.contains("does not exist") => paths::drive_message(d),
            _ => m,
        };
        InputError::invalid(referrer, Some(line), variable, format!("\"{name}\": {m}"))
    })
}

fn classify(path: &Path) -> Result<WindFileKind, String> {
    let file_name = path.file_name().map(|s| s.to_string_lossy().to_string()).unwrap_or_default();
    if file_name.is_empty() {
        return Err("no file name".to_string());
    }
    if file_name.get(..8).is_some_and(|h| h.eq_ignore_ascii_case("USERWIND")) {
        return Err("user-defined wind (USERWIND) is not supported".to_string());
    }
    let find = |p: &Path| -> Result<PathBuf, String> {
        let f = paths::find_existing(p).ok_or_else(|| format!("file {} does not exist", p.display()))?;
        if f != p {
            log::info!("wind file {} found as {} (case-insensitive match)", p.display(), f.display());
        }
        Ok(f)
    };
    let Some(dot) = file_name.rfind('.') else {
        // No extension: a Bladed-style full-field file with ".wnd" appended.
        let wnd = find(&path.with_file_name(format!("{file_name}.wnd")))?;
        return full_field(wnd);
    };
    let ext: String = file_name[dot + 1..].chars().take(3).collect::<String>().to_ascii_uppercase();
    match ext.as_str() {
        "WND" => {
            let wnd = find(path)?;
            let sum = path.with_file_name(format!("{}sum", &file_name[..=dot]));
            if paths::find_existing(&sum).is_some() {
                full_field(wnd)
            } else {
                Ok(WindFileKind::HubHeight { path: wnd })
            }
        }
        "BTS" => full_field(find(path)?),
        "CTP" => Err("coherent-turbulence (.ctp) wind files are not supported".to_string()),
        "FDP" => Err("4-dimensional (.fdp) wind files are not supported".to_string()),
        _ => Ok(WindFileKind::HubHeight { path: find(path)? }),
    }
}

/// FF_Init: the first 2-byte integer chooses TurbSim (7) or Bladed style (-1, -2, -3, -99).
fn full_field(file: PathBuf) -> Result<WindFileKind, String> {
    let head = crate::input::grammar::read_prefix(&file, 2).map_err(|e| e.to_string())?;
    if head.len() < 2 {
        return Err(format!("{} is too short for a binary full-field file", file.display()));
    }
    let id = i16::from_le_bytes([head[0], head[1]]);
    match id {
        7 => Ok(WindFileKind::TurbSim { bts: file }),
        -1 | -2 | -3 | -99 => {
            let root = root_of(&file);
            let sum = paths::find_existing(&with_ext(&root, "sum")).ok_or_else(|| {
                format!("Bladed-style full-field file {} needs its summary file {}", file.display(), with_ext(&root, "sum").display())
            })?;
            let twr = paths::find_existing(&with_ext(&root, "twr"));
            Ok(WindFileKind::Bladed { wnd: file, sum, twr })
        }
        8 => Err(format!(
            "{}: periodic TurbSim files (ID 8) are not read by AeroDyn 13 (ID 7 expected)",
            file.display()
        )),
        _ => Err(format!("{}: unrecognized binary wind file type (first integer {id})", file.display())),
    }
}

/// NWTC GetRoot: the name without what follows its last dot (in the last component).
fn root_of(p: &Path) -> PathBuf {
    let name = p.file_name().map(|s| s.to_string_lossy().to_string()).unwrap_or_default();
    match name.rfind('.') {
        Some(i) => p.with_file_name(&name[..i]),
        None => p.to_path_buf(),
    }
}

fn with_ext(root: &Path, ext: &str) -> PathBuf {
    let name = root.file_name().map(|s| s.to_string_lossy().to_string()).unwrap_or_default();
    root.with_file_name(format!("{name}.{ext}"))
}

/// Which binary layout a full-field file had.
#[derive(Debug, Clone, PartialEq)]
pub enum FullFieldFormat {
    /// Bladed style. `TurbType` is the new-style header's turbulence type (`None` for the old
    /// style, IDs -1..-3). `CWise` is the summary file's clockwise flag; `TI` the scaling
    /// intensities used (%, the binary header's when it has them, else the summary file's).
    Bladed { sum: PathBuf, TurbType: Option<i32>, CWise: bool, TI: [f64; 3], ZGOffset: f64 },
    /// TurbSim: the description string of the file.
    TurbSim { description: String },
}

/// A full-field wind file in memory.
#[derive(Debug, Clone)]
pub struct FullFieldWind {
    pub path: PathBuf,
    pub format: FullFieldFormat,
    /// Number of wind components in the file (1 or 3; missing components are zero in `data`).
    pub NFFComp: usize,
    /// Grid points across (y) and up (z).
    pub NYGrids: usize,
    pub NZGrids: usize,
    /// Number of time slices stored.
    pub NFFSteps: usize,
    /// Number of tower points below the grid (0 when none).
    pub NTGrids: usize,
    /// Grid spacing across and up (m).
    pub FFDY: f64,
    pub FFDZ: f64,
    /// Time between slices (s) and its inverse (Hz).
    pub FFDTime: f64,
    pub FFRate: f64,
    /// Half the grid width and height (m).
    pub FFYHWid: f64,
    pub FFZHWid: f64,
    /// Reference (hub) height of the grid (m).
    pub RefHt: f64,
    /// Height of the bottom grid row above the ground (m).
    pub GridBase: f64,
    /// Mean wind speed of the field (m/s), as the file defines it.
    pub MeanFFWS: f64,
    /// Whether the field repeats in time. AeroDyn 13 has no periodic full-field wind: a time
    /// past the last slice is an error there, so this is always false for the files it reads.
    pub Periodic: bool,
    /// Velocities (m/s), `[it][iz][iy][c]`, length `NFFSteps NZGrids NYGrids 3`.
    pub data: Vec<f64>,
    /// Tower-point velocities (m/s), `[it][itower][c]`; tower point `k` is at
    /// `z = GridBase - k FFDZ` on the tower centreline.
    pub tower: Vec<f64>,
}

impl FullFieldWind {
    /// Velocity `[u, v, w]` (m/s) at time slice `it`, row `iz`, column `iy` (0-based).
    pub fn velocity(&self, it: usize, iz: usize, iy: usize) -> [f64; 3] {
        let k = ((it * self.NZGrids + iz) * self.NYGrids + iy) * 3;
        [self.data[k], self.data[k + 1], self.data[k + 2]]
    }

    /// Velocity `[u, v, w]` (m/s) at time slice `it`, tower point `k` (0-based).
    pub fn tower_velocity(&self, it: usize, k: usize) -> [f64; 3] {
        let j = (it * self.NTGrids + k) * 3;
        [self.tower[j], self.tower[j + 1], self.tower[j + 2]]
    }

    /// Reads a full-field file, choosing its kind as [`wind_kind`] does (refusing hub-height files).
    pub fn read(path: &Path) -> Result<FullFieldWind, InputError> {
        let kind = wind_kind(path)?;
        Self::read_kind(&kind)
    }

    /// Reads a full-field file of a known kind (FF_Init).
    pub fn read_kind(kind: &WindFileKind) -> Result<FullFieldWind, InputError> {
        match kind {
            WindFileKind::Bladed { wnd, sum, twr } => read_bladed(wnd, sum, twr.as_deref()),
            WindFileKind::TurbSim { bts } => read_turbsim(bts),
            WindFileKind::HubHeight { path } => Err(InputError::invalid(
                path,
                None,
                "WindFile",
                "is a hub-height text file, not a full-field file",
            )),
        }
    }
}

/// A little-endian byte stream with errors naming the file, the variable and the byte offset.
struct Bin<'a> {
    path: &'a Path,
    b: &'a [u8],
    pos: usize,
}

impl<'a> Bin<'a> {
    fn take(&mut self, n: usize, var: &str) -> Result<&'a [u8], InputError> {
        if self.pos + n > self.b.len() {
            return Err(InputError::invalid(
                self.path,
                None,
                var,
                format!(
                    "expected at byte {}, found end of file (file truncated: {} bytes)",
                    self.pos,
                    self.b.len()
                ),
            ));
        }
        let s = &self.b[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    fn i16(&mut self, var: &str) -> Result<i16, InputError> {
        let s = self.take(2, var)?;
        Ok(i16::from_le_bytes([s[0], s[1]]))
    }
    fn i32(&mut self, var: &str) -> Result<i32, InputError> {
        let s = self.take(4, var)?;
        Ok(i32::from_le_bytes([s[0], s[1], s[2], s[3]]))
    }
    fn f32(&mut self, var: &str) -> Result<f64, InputError> {
        let s = self.take(4, var)?;
        Ok(f32::from_le_bytes([s[0], s[1], s[2], s[3]]) as f64)
    }
    fn remaining(&self) -> usize {
        self.b.len() - self.pos
    }
    fn err(&self, var: &str, msg: impl Into<String>) -> InputError {
        InputError::invalid(self.path, None, var, msg.into())
    }
}

/// The largest Bladed-style `.twr` file read, and `.wnd` file whose header cannot tell its
/// size (4 GiB); a `.wnd` is read as far as its header declares ([`bladed_declared_len`]), a
/// TurbSim file likewise ([`turbsim_declared_len`]).
pub const MAX_BLADED_FILE: u64 = 4 << 30;

fn read_bytes(path: &Path) -> Result<Vec<u8>, InputError> {
    crate::input::grammar::read_limited(path, MAX_BLADED_FILE)
}

/// A `.wnd` read up to the length its header declares (a longer file only so far, as AeroDyn
/// reads it; a shorter one is reported truncated by the parser). A header that cannot tell
/// falls back to the 4 GiB bound, and the parser then names what is wrong with it.
fn read_wnd_bytes(path: &Path) -> Result<Vec<u8>, InputError> {
    use std::io::Read;
    let head = crate::input::grammar::read_prefix(path, 512)?;
    let Some(limit) = bladed_declared_len(&head) else {
        return read_bytes(path);
    };
    let f = std::fs::File::open(path).map_err(|e| InputError::invalid(path, None, "file", format!("cannot be read: {e}")))?;
    let mut bytes = Vec::new();
    f.take(limit).read_to_end(&mut bytes).map_err(|e| InputError::invalid(path, None, "file", format!("cannot be read: {e}")))?;
    Ok(bytes)
}

/// The length a TurbSim `.bts` header declares: 70 header bytes, the description, then
/// NFFSteps x (NZGrids x NYGrids + NTGrids) x 3 components of 2 bytes; None when the header
/// is too short or its counts negative (the parser then says which).
pub fn turbsim_declared_len(head: &[u8]) -> Option<u64> {
    if head.len() < 70 {
        return None;
    }
    let i = |o: usize| i32::from_le_bytes([head[o], head[o + 1], head[o + 2], head[o + 3]]) as i64;
    let (nz, ny, ntwr, nt, nchar) = (i(2), i(6), i(10), i(14), i(66));
    if nz < 0 || ny < 0 || ntwr < 0 || nt < 0 || nchar < 0 {
        return None;
    }
    let data = (nz as u64).checked_mul(ny as u64)?.checked_add(ntwr as u64)?.checked_mul(nt as u64)?.checked_mul(6)?;
    data.checked_add(70 + nchar as u64)
}

/// A TurbSim file read up to the length its header declares (a longer file is read only so
/// far, as TurbSim's readers do; a shorter one is reported truncated by the parser).
fn read_turbsim_bytes(path: &Path) -> Result<Vec<u8>, InputError> {
    use std::io::Read;
    let head = crate::input::grammar::read_prefix(path, 70)?;
    let limit = turbsim_declared_len(&head).unwrap_or(70);
    let f = std::fs::File::open(path).map_err(|e| InputError::invalid(path, None, "file", format!("cannot be read: {e}")))?;
    let mut bytes = Vec::new();
    f.take(limit).read_to_end(&mut bytes).map_err(|e| InputError::invalid(path, None, "file", format!("cannot be read: {e}")))?;
    Ok(bytes)
}

/// Grid sizes must be positive and the whole field must fit the bytes that remain (so a
/// corrupt header cannot ask for an absurd allocation).
fn check_grid(bin: &Bin, ny: i64, nz: i64, nt: i64, ncomp: i64, ntwr: i64, min_steps: i64) -> Result<(), InputError> {
    if nz < 1 {
        return Err(bin.err("NZGrids", format!("must be at least 1, found {nz}")));
    }
    if ny < 1 {
        return Err(bin.err("NYGrids", format!("must be at least 1, found {ny}")));
    }
    if nt < 1 {
        return Err(bin.err("NFFSteps", format!("must be at least 1, found {nt}")));
    }
    if ntwr < 0 {
        return Err(bin.err("NTGrids", format!("must not be negative, found {ntwr}")));
    }
    let need = (nz * ny + ntwr).saturating_mul(ncomp).saturating_mul(min_steps).saturating_mul(2);
    if need > bin.remaining() as i64 {
        return Err(bin.err(
            "grid data",
            format!(
                "{min_steps} time steps of {ny} x {nz} points ({ncomp} components) need {need} bytes, found {} (file truncated)",
                bin.remaining()
            ),
        ));
    }
    Ok(())
}

fn positive(bin: &Bin, var: &str, v: f64) -> Result<f64, InputError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(bin.err(var, format!("must be positive, found {v}")))
    }
}

/// The summary-file values Read_Summary_FF extracts.
#[derive(Debug, Clone, PartialEq)]
pub struct BladedSummary {
    /// Clockwise rotation: the binary columns run from right to left.
    pub CWise: bool,
    /// Hub height (m).
    pub RefHt: f64,
    /// Mean wind speed used to normalize the binary data (m/s).
    pub UBar: f64,
    /// Turbulence intensities used to normalize the binary data (%).
    pub TI: [f64; 3],
    /// Height offset of the grid centre below the hub (m), 0 if absent.
    pub ZGOffset: f64,
}

impl BladedSummary {
    /// Reads a summary file as Read_Summary_FF does: line by line (upper-cased), it looks in
    /// turn for `CLOCKWISE` (T/F, or Y/N as first character), then `HUB HEIGHT` or `ZHUB` (first
    /// number on the line), then `UBAR` (number after `=`) followed by three TI lines (number
    /// between `=` and `%`), then optionally `HEIGHT OFFSET` (number after `=`).
    pub fn read(path: &Path) -> Result<BladedSummary, InputError> {
        let src = SourceFile::read(path)?;
        Self::parse(&src)
    }

    pub fn parse(src: &SourceFile) -> Result<BladedSummary, InputError> {
        let path = src.path.as_path();
        let mut cwise = None;
        let mut refht = None;
        let mut ubar = None;
        let mut ti = [0.0; 3];
        let mut zgoff = 0.0;
        let mut i = 0;
        let after_eq = |l: &str| -> String {
            match l.find('=') {
                Some(k) => l[k + 1..].to_string(),
                None => l.to_string(),
            }
        };
        let first_real = |s: &str| {
            items(s).into_iter().next().filter(|it| !it.quoted).and_then(|it| parse_real(it.text)).filter(|v| v.is_finite())
        };
        while i < src.lines.len() {
            let ln = i + 1;
            let up = src.lines[i].to_ascii_uppercase();
            i += 1;
            if cwise.is_none() {
                if up.contains("CLOCKWISE") {
                    let first = items(&up).into_iter().next().map(|it| it.text.to_string()).unwrap_or_default();
                    let v = parse_logical(&first).or_else(|| match up.trim_start().chars().next() {
                        Some('Y') => Some(true),
                        Some('N') => Some(false),
                        _ => None,
                    });
                    cwise = Some(v.ok_or_else(|| InputError::expected(path, Some(ln), "CLOCKWISE", "T, F, Y or N", first.as_str()))?);
                }
            } else if refht.is_none() {
                if up.contains("HUB HEIGHT") || up.contains("ZHUB") {
                    let v = first_real(&up).ok_or_else(|| {
                        InputError::expected(path, Some(ln), "HUB HEIGHT", "real", up.trim())
                    })?;
                    refht = Some(v);
                }
            } else if ubar.is_none() {
                if up.contains("UBAR") {
                    let s = after_eq(&up);
                    let v = first_real(&s).ok_or_else(|| InputError::expected(path, Some(ln), "UBAR", "real after =", s.trim()))?;
                    ubar = Some(v);
                    for (k, name) in ["TI(u)", "TI(v)", "TI(w)"].iter().enumerate() {
                        let ln = i + 1;
                        let l = src.lines.get(i).ok_or_else(|| {
                            InputError::invalid(path, Some(ln), name, "expected, found end of file")
                        })?;
                        i += 1;
                        let a = l.find('=').map(|p| p + 1).unwrap_or(0);
                        let b = l.find('%').filter(|&p| p > a).unwrap_or(l.len());
                        let s = &l[a..b];
                        ti[k] = first_real(s).ok_or_else(|| InputError::expected(path, Some(ln), name, "real between = and %", s.trim()))?;
                    }
                }
            } else if up.contains("HEIGHT OFFSET") {
                let s = after_eq(&up);
                zgoff = first_real(&s).ok_or_else(|| InputError::expected(path, Some(ln), "HEIGHT OFFSET", "real after =", s.trim()))?;
                break;
            }
        }
        let missing = if cwise.is_none() {
            Some("CLOCKWISE")
        } else if refht.is_none() {
            Some("HUB HEIGHT")
        } else if ubar.is_none() {
            Some("UBAR")
        } else {
            None
        };
        if let Some(m) = missing {
            return Err(InputError::invalid(
                path,
                Some(src.lines.len() + 1),
                m,
                "expected, found end of file (the summary file lacks required parameters)",
            ));
        }
        Ok(BladedSummary {
            CWise: cwise.unwrap_or(false),
            RefHt: refht.unwrap_or(0.0),
            UBar: ubar.unwrap_or(0.0),
            TI: ti,
            ZGOffset: zgoff,
        })
    }
}

/// FF_Init for Bladed-style files: summary, header (Read_Bladed_FF_Header0/1), grids
/// (Read_Bladed_Grids), tower file (Read_FF_Tower).
fn read_bladed(wnd: &Path, sum_path: &Path, twr: Option<&Path>) -> Result<FullFieldWind, InputError> {
    let sum = BladedSummary::read(sum_path)?;
    let bytes = read_wnd_bytes(wnd)?;
    let mut ff = FullFieldWind::parse_bladed(wnd, &bytes, &sum, sum_path)?;
    if let Some(t) = twr {
        let tb = read_bytes(t)?;
        ff.parse_bladed_tower(t, &tb)?;
    }
    Ok(ff)
}

impl FullFieldWind {
    /// Parses the bytes of a Bladed-style `.wnd` file (Read_Bladed_FF_Header0/1 and
    /// Read_Bladed_Grids) with the values of its summary file; `wnd` names it in messages and
    /// `sum_path` is recorded in [`FullFieldFormat::Bladed`].
    pub fn parse_bladed(wnd: &Path, bytes: &[u8], sum: &BladedSummary, sum_path: &Path) -> Result<FullFieldWind, InputError> {
        parse_bladed_impl(wnd, bytes, sum, sum_path)
    }

    /// Parses the bytes of a Bladed-style `.twr` tower file into this field (Read_FF_Tower).
    pub fn parse_bladed_tower(&mut self, path: &Path, bytes: &[u8]) -> Result<(), InputError> {
        read_bladed_tower(self, path, bytes)
    }

    /// Parses the bytes of a TurbSim `.bts` file (Read_TurbSim_FF).
    pub fn parse_turbsim(path: &Path, bytes: &[u8]) -> Result<FullFieldWind, InputError> {
        parse_turbsim_impl(path, bytes)
    }
}

/// The header of a Bladed-style `.wnd` (Read_Bladed_FF_Header0/1), as read.
struct BladedHeader {
    ncomp: i64,
    dz: f64,
    dy: f64,
    dx: f64,
    nsteps: i64,
    mean: f64,
    nz: i64,
    ny: i64,
    turb_type: Option<i32>,
    /// Header bytes (where the grid data start).
    len: usize,
}

/// Reads the header at the start of `bin`; `ti` takes the binary TIs where the file has them.
fn bladed_header(bin: &mut Bin, ti: &mut [f64; 3]) -> Result<BladedHeader, InputError> {
    let id = bin.i16("file ID")?;
    let (ncomp, dz, dy, dx, nsteps, mean, nz, ny, turb_type);
    if id == -99 {
        // Read_Bladed_FF_Header1.
        let tt = bin.i16("turbulence type")? as i32;
        let nc: i64 = match tt {
            1 | 2 => 1,
            3 | 5 => 3,
            4 => {
                let n = bin.i32("number of components")? as i64;
                bin.f32("latitude")?;
                bin.f32("roughness length")?;
                bin.f32("reference height")?;
                for (k, name) in ["TI(u)", "TI(v)", "TI(w)"].iter().enumerate() {
                    let v = bin.f32(name)?;
                    // The binary TIs replace the summary file's when positive.
                    if v > 0.0 && v.is_finite() {
                        ti[k] = v;
                    }
                }
                n
            }
            7 | 8 => {
                bin.i32("number of header bytes")?;
                bin.i32("number of components")? as i64
            }
            _ => {
                return Err(bin.err("turbulence type", format!("{tt} is not a full-field turbulence type AeroDyn recognizes (1-5, 7, 8)")));
            }
        };
        if nc != 1 && nc != 3 {
            return Err(bin.err("number of components", format!("must be 1 or 3, found {nc}")));
        }
        dz = bin.f32("dz")?;
        dy = bin.f32("dy")?;
        dx = bin.f32("dx")?;
        nsteps = 2 * bin.i32("half the number of time steps")? as i64;
        mean = bin.f32("mean wind speed")?;
        for name in ["zLu", "yLu", "xLu"] {
            bin.f32(name)?;
        }
        bin.i32("unused integer")?;
        bin.i32("random seed")?;
        nz = bin.i32("nz")? as i64;
        ny = bin.i32("ny")? as i64;
        if nc == 3 {
            for name in ["zLv", "yLv", "xLv", "zLw", "yLw", "xLw"] {
                bin.f32(name)?;
            }
        }
        if tt == 7 {
            bin.f32("coherence decay constant")?;
            bin.f32("coherence scale parameter")?;
        } else if tt == 8 {
            for _ in 0..6 {
                bin.f32("Mann model parameter")?;
            }
            for _ in 0..3 {
                bin.i32("Mann model parameter")?;
            }
            for _ in 0..2 {
                bin.f32("Mann model parameter")?;
            }
            for _ in 0..3 {
                bin.i32("Mann model parameter")?;
            }
            for _ in 0..2 {
                bin.f32("Mann model parameter")?;
            }
        }
        ncomp = nc;
        turb_type = Some(tt);
    } else {
        // Read_Bladed_FF_Header0: 2-byte integers, lengths in mm, speed in 0.1 m/s.
        let nc = -(id as i64);
        dz = 0.001 * bin.i16("dz")? as f64;
        dy = 0.001 * bin.i16("dy")? as f64;
        dx = 0.001 * bin.i16("dx")? as f64;
        nsteps = 2 * bin.i16("half the number of time steps")? as i64;
        mean = 0.1 * bin.i16("mean wind speed")? as f64;
        for name in ["zLu", "yLu", "xLu", "unused integer", "random seed"] {
            bin.i16(name)?;
        }
        nz = bin.i16("nz")? as i64 / 1000;
        ny = bin.i16("ny")? as i64 / 1000;
        if nc == 3 {
            for name in ["zLv", "yLv", "xLv", "zLw", "yLw", "xLw"] {
                bin.i16(name)?;
            }
        }
        ncomp = nc;
        turb_type = None;
    }
    Ok(BladedHeader { ncomp, dz, dy, dx, nsteps, mean, nz, ny, turb_type, len: bin.pos })
}

/// The bytes AeroDyn reads of a Bladed-style `.wnd`: the header, then one more time step than
/// it declares (the odd-count rule of the grid reader) of NZ x NY points of NComp 2-byte values;
/// None when the header is short, unreadable or declares a non-positive or overflowing grid.
pub fn bladed_declared_len(head: &[u8]) -> Option<u64> {
    let mut bin = Bin { path: Path::new(""), b: head, pos: 0 };
    let h = bladed_header(&mut bin, &mut [0.0; 3]).ok()?;
    if h.ncomp < 1 || h.nz < 1 || h.ny < 1 || h.nsteps < 0 {
        return None;
    }
    let step = (h.nz as u64).checked_mul(h.ny as u64)?.checked_mul(h.ncomp as u64)?.checked_mul(2)?;
    step.checked_mul(h.nsteps as u64 + 1)?.checked_add(h.len as u64)
}

fn parse_bladed_impl(wnd: &Path, bytes: &[u8], sum: &BladedSummary, sum_path: &Path) -> Result<FullFieldWind, InputError> {
    let mut bin = Bin { path: wnd, b: bytes, pos: 0 };
    let mut ti = sum.TI;
    let BladedHeader { ncomp, dz, dy, dx, nsteps, mean, nz, ny, turb_type, .. } = bladed_header(&mut bin, &mut ti)?;
    if ncomp != 1 && ncomp != 3 {
        return Err(bin.err("number of components", format!("must be 1 or 3, found {ncomp}")));
    }
    let dz = positive(&bin, "dz", dz)?;
    let dy = positive(&bin, "dy", dy)?;
    let dx = positive(&bin, "dx", dx)?;
    let mean = positive(&bin, "mean wind speed", mean)?;
    if nsteps < 0 {
        return Err(bin.err("NFFSteps", format!("must not be negative, found {nsteps}")));
    }
    check_grid(&bin, ny, nz, nsteps.max(1), ncomp, 0, nsteps.max(1))?;
    if (sum.UBar - mean).abs() > 0.1 {
        return Err(InputError::invalid(
            wnd,
            None,
            "mean wind speed",
            format!(
                "{mean} m/s in the binary file differs from UBar = {} m/s in {} (were the .sum and .wnd files generated together?)",
                sum.UBar,
                sum_path.display()
            ),
        ));
    }
    let (nz, ny, ncomp) = (nz as usize, ny as usize, ncomp as usize);
    let ffdtime = dx / mean;
    let zhwid = 0.5 * dz * (nz as f64 - 1.0);
    let yhwid = 0.5 * dy * (ny as f64 - 1.0);
    let gridbase = sum.RefHt - sum.ZGOffset - zhwid;

    // Grids: one more step than the header says, in case the count is odd; a short final
    // step means the count was even.
    let header_steps = nsteps as usize;
    let step_values = nz * ny * ncomp;
    let avail = bin.remaining() / 2 / step_values;
    let steps = if avail > header_steps { header_steps + 1 } else { header_steps };
    if avail < header_steps {
        return Err(bin.err(
            "grid data",
            format!("{header_steps} time steps expected, the file holds {avail} (file truncated)"),
        ));
    }
    let offset = [1.0, 0.0, 0.0];
    let mut data = vec![0.0; steps * nz * ny * 3];
    for it in 0..steps {
        for iz in 0..nz {
            for col in 0..ny {
                let iy = if sum.CWise { ny - 1 - col } else { col };
                let k = ((it * nz + iz) * ny + iy) * 3;
                for c in 0..ncomp {
                    let v = bin.i16("grid data")? as f64;
                    data[k + c] = mean * (offset[c] + 0.00001 * ti[c] * v);
                }
            }
        }
    }

    Ok(FullFieldWind {
        path: wnd.to_path_buf(),
        format: FullFieldFormat::Bladed {
            sum: sum_path.to_path_buf(),
            TurbType: turb_type,
            CWise: sum.CWise,
            TI: ti,
            ZGOffset: sum.ZGOffset,
        },
        NFFComp: ncomp,
        NYGrids: ny,
        NZGrids: nz,
        NFFSteps: steps,
        NTGrids: 0,
        FFDY: dy,
        FFDZ: dz,
        FFDTime: ffdtime,
        FFRate: 1.0 / ffdtime,
        FFYHWid: yhwid,
        FFZHWid: zhwid,
        RefHt: sum.RefHt,
        GridBase: gridbase,
        MeanFFWS: mean,
        Periodic: false,
        data,
        tower: Vec::new(),
    })
}

/// Read_FF_Tower: the `.twr` file beside a Bladed-style field, checked against the grid.
fn read_bladed_tower(ff: &mut FullFieldWind, path: &Path, bytes: &[u8]) -> Result<(), InputError> {
    if ff.NFFComp != 3 {
        return Err(InputError::invalid(path, None, "tower file", "tower files require 3 wind components in the .wnd file"));
    }
    let mut bin = Bin { path, b: bytes, pos: 0 };
    const TOL: f64 = 1e-4;
    let dz = bin.f32("dz")?;
    if !((dz / ff.FFDZ - 1.0).abs() <= TOL) {
        return Err(bin.err("dz", format!("{dz} m does not match the grid's {} m", ff.FFDZ)));
    }
    let dx = bin.f32("dx")?;
    if !((dx / ff.MeanFFWS / ff.FFDTime - 1.0).abs() <= TOL) {
        return Err(bin.err("dx", "the time resolution does not match the full-field file"));
    }
    let zmax = bin.f32("Zmax")?;
    if !((zmax / ff.GridBase - 1.0).abs() <= TOL) {
        return Err(bin.err("Zmax", format!("{zmax} m does not match the grid base {} m", ff.GridBase)));
    }
    let nsteps = bin.i32("NumOutSteps")?;
    if nsteps as i64 != ff.NFFSteps as i64 {
        return Err(bin.err("NumOutSteps", format!("{nsteps} does not match the {} time steps of the full-field file", ff.NFFSteps)));
    }
    let nt = bin.i32("NumZ")? as i64;
    let uhub = bin.f32("UHub")?;
    if !((uhub / ff.MeanFFWS - 1.0).abs() <= TOL) {
        return Err(bin.err("UHub", format!("{uhub} m/s does not match the mean wind speed {} m/s", ff.MeanFFWS)));
    }
    let mut ti = [0.0; 3];
    for (k, name) in ["TI(u)", "TI(v)", "TI(w)"].iter().enumerate() {
        ti[k] = bin.f32(name)?;
        if !ti[k].is_finite() {
            return Err(bin.err(name, format!("must be a finite number, found {}", ti[k])));
        }
    }
    if nt < 0 {
        return Err(bin.err("NumZ", format!("must not be negative, found {nt}")));
    }
    let need = (nt as usize).saturating_mul(3).saturating_mul(ff.NFFSteps).saturating_mul(2);
    if need > bin.remaining() {
        return Err(bin.err("tower data", format!("needs {need} bytes, found {} (file truncated)", bin.remaining())));
    }
    let nt = nt as usize;
    let offset = [1.0, 0.0, 0.0];
    let mut tower = vec![0.0; ff.NFFSteps * nt * 3];
    for it in 0..ff.NFFSteps {
        for k in 0..nt {
            for c in 0..3 {
                let v = bin.i16("tower data")? as f64;
                tower[(it * nt + k) * 3 + c] = ff.MeanFFWS * (offset[c] + 0.00001 * ti[c] * v);
            }
        }
    }
    ff.NTGrids = nt;
    ff.tower = tower;
    Ok(())
}

/// Read_TurbSim_FF: a TurbSim `.bts` file (ID 7).
fn read_turbsim(path: &Path) -> Result<FullFieldWind, InputError> {
    let bytes = read_turbsim_bytes(path)?;
    parse_turbsim_impl(path, &bytes)
}

fn parse_turbsim_impl(path: &Path, bytes: &[u8]) -> Result<FullFieldWind, InputError> {
    let mut bin = Bin { path, b: bytes, pos: 0 };
    let id = bin.i16("file ID")?;
    if id != 7 && id != 8 {
        return Err(bin.err("file ID", format!("7 (or 8, periodic) expected for a TurbSim file, found {id}")));
    }
    let nz = bin.i32("NZGrids")? as i64;
    let ny = bin.i32("NYGrids")? as i64;
    let ntwr = bin.i32("NTGrids")? as i64;
    let nt = bin.i32("NFFSteps")? as i64;
    let dz = bin.f32("dz")?;
    let dy = bin.f32("dy")?;
    let dt = bin.f32("dt")?;
    let mean = bin.f32("MeanFFWS")?;
    let refht = bin.f32("RefHt")?;
    let gridbase = bin.f32("GridBase")?;
    let mut slope = [0.0; 3];
    let mut off = [0.0; 3];
    for c in 0..3 {
        slope[c] = bin.f32("Vslope")?;
        off[c] = bin.f32("Voffset")?;
        if !(slope[c].is_finite() && slope[c] != 0.0 && off[c].is_finite()) {
            return Err(bin.err("Vslope", format!("component {}: slope {} / offset {} cannot scale the data", c + 1, slope[c], off[c])));
        }
    }
    let nchar = bin.i32("description length")?;
    if nchar < 0 {
        return Err(bin.err("description length", format!("must not be negative, found {nchar}")));
    }
    let desc: String = bin.take(nchar as usize, "description")?.iter().map(|&b| b as char).collect();
    let dz = positive(&bin, "dz", dz)?;
    let dy = positive(&bin, "dy", dy)?;
    let dt = positive(&bin, "dt", dt)?;
    let mean = positive(&bin, "MeanFFWS", mean)?;
    if !refht.is_finite() || !gridbase.is_finite() {
        return Err(bin.err("RefHt", "hub height and grid base must be finite"));
    }
    check_grid(&bin, ny, nz, nt, 3, ntwr, nt)?;
    let (nz, ny, ntwr, nt) = (nz as usize, ny as usize, ntwr as usize, nt as usize);
    let mut data = vec![0.0; nt * nz * ny * 3];
    let mut tower = vec![0.0; nt * ntwr * 3];
    for it in 0..nt {
        for iz in 0..nz {
            for iy in 0..ny {
                let k = ((it * nz + iz) * ny + iy) * 3;
                for c in 0..3 {
                    let v = bin.i16("grid data")? as f64;
                    data[k + c] = (v - off[c]) / slope[c];
                }
            }
        }
        for k in 0..ntwr {
            for c in 0..3 {
                let v = bin.i16("tower data")? as f64;
                tower[(it * ntwr + k) * 3 + c] = (v - off[c]) / slope[c];
            }
        }
    }
    Ok(FullFieldWind {
        path: path.to_path_buf(),
        format: FullFieldFormat::TurbSim { description: desc.trim_end().to_string() },
        NFFComp: 3,
        NYGrids: ny,
        NZGrids: nz,
        NFFSteps: nt,
        NTGrids: ntwr,
        FFDY: dy,
        FFDZ: dz,
        FFDTime: dt,
        FFRate: 1.0 / dt,
        FFYHWid: 0.5 * (ny as f64 - 1.0) * dy,
        FFZHWid: 0.5 * (nz as f64 - 1.0) * dz,
        RefHt: refht,
        GridBase: gridbase,
        MeanFFWS: mean,
        Periodic: id == 8,
        data,
        tower,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summary_rules() {
        let text = "x\n   T  Clockwise rotation when looking downwind?\n  90.0  Hub height [m]\n stuff\n   UBar  =  12.0000 m/s\n   TI(u) =  17.4514 %\n   TI(v) =  19.2261 %\n   TI(w) =  19.2261\n   Height Offset =   1.5000 m\n";
        let s = BladedSummary::parse(&SourceFile::from_str(Path::new("a.sum"), text)).unwrap();
        assert!(s.CWise);
        assert_eq!(s.RefHt, 90.0);
        assert_eq!(s.UBar, 12.0);
        assert_eq!(s.TI, [17.4514, 19.2261, 19.2261]);
        assert_eq!(s.ZGOffset, 1.5);
        let e = BladedSummary::parse(&SourceFile::from_str(Path::new("a.sum"), "N clockwise\n")).unwrap_err();
        assert_eq!(e.to_string(), "a.sum:2: HUB HEIGHT expected, found end of file (the summary file lacks required parameters)");
        let e = BladedSummary::parse(&SourceFile::from_str(Path::new("a.sum"), "maybe clockwise\n")).unwrap_err();
        assert!(e.to_string().starts_with("a.sum:1: CLOCKWISE (T, F, Y or N) expected"), "{e}");
    }

    #[test]
    fn root_and_ext() {
        assert_eq!(root_of(Path::new("a/b.c/d.wnd")), PathBuf::from("a/b.c/d"));
        assert_eq!(with_ext(Path::new("a/d"), "sum"), PathBuf::from("a/d.sum"));
    }
}
