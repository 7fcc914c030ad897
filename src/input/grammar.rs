//! The FAST line grammar shared by every legacy reader.
//!
//! FAST and AeroDyn input files are positional: each line holds a value (or a list of values),
//! then the variable's name, then a description, and the program reads the lines in a fixed
//! order with Fortran list-directed `READ`. This module reproduces what that read accepts:
//!
//! * items separated by blanks, tabs or commas; a `/` ends the record;
//! * quoted strings (`"..."` or `'...'`) that may be glued to the next text
//!   (Test14: `"Baseline_ADAMS_LIN.dat"ADAMSFile`);
//! * Fortran reals: `1.4639E-5`, `9999.9E-9`, `1.0D0`, `.5`, `3.`, `+2`, and the repeat form
//!   `3*0.0` inside lists;
//! * logicals: an optional `.` then `T` or `F`, the rest of the word ignored (`True`, `.TRUE.`, `f`);
//! * CRLF or LF line ends, latin-1 bytes (decoded one byte to one char), tabs.
//!
//! Files are read whole into a [`SourceFile`]; a [`Cursor`] walks its lines and every read
//! returns an [`InputError`] naming the file, the 1-based line, the variable and what was found.

use std::path::{Path, PathBuf};

use nom::{
    branch::alt,
    bytes::complete::{tag, take_while, take_while1},
    character::complete::{char, digit0, digit1, one_of},
    combinator::{opt, recognize},
    sequence::{pair, tuple},
    IResult,
};

use crate::error::InputError;

/// A text input file read into lines (line ends stripped, latin-1 decoded).
#[derive(Debug, Clone)]
pub struct SourceFile {
    /// The path as resolved (used in messages).
    pub path: PathBuf,
    pub lines: Vec<String>,
}

/// The largest input file read whole (256 MiB): text decks, airfoil tables, hub-height wind
/// files, `.out` files read back. Binary wind files are bounded by what their header declares.
pub const MAX_INPUT_FILE: u64 = 256 << 20;

/// Bytes as a short human size (`1.5 GiB`).
pub fn human_size(n: u64) -> String {
    let units = ["bytes", "KiB", "MiB", "GiB", "TiB"];
    let mut v = n as f64;
    let mut u = 0;
    while v >= 1024.0 && u + 1 < units.len() {
        v /= 1024.0;
        u += 1;
    }
    if u == 0 { format!("{n} bytes") } else { format!("{v:.1} {}", units[u]) }
}

/// The one place input files are read: refuses anything but a regular file (a device such as
/// /dev/zero, a FIFO, a directory) before opening it, and a file longer than `limit` bytes
/// (checked on the size and again while reading, for a file that grows). Errors name the file
/// and the limit.
pub fn read_limited(path: &Path, limit: u64) -> Result<Vec<u8>, InputError> {
    use std::io::Read;
    let err = |m: String| InputError::invalid(path, None, "file", m);
    let len = regular_file_len(path)?;
    let too_big = |n: u64| err(format!("is {} long, more than the {} an input file of this kind may have", human_size(n), human_size(limit)));
    if len > limit {
        return Err(too_big(len));
    }
    let f = std::fs::File::open(path).map_err(|e| err(format!("cannot be read: {e}")))?;
    let mut bytes = Vec::with_capacity(len as usize);
    f.take(limit + 1).read_to_end(&mut bytes).map_err(|e| err(format!("cannot be read: {e}")))?;
    if bytes.len() as u64 > limit {
        return Err(too_big(bytes.len() as u64));
    }
    Ok(bytes)
}

/// The first `n` bytes of a regular file (fewer if it is shorter); non-regular files are
/// refused as by [`read_limited`].
pub fn read_prefix(path: &Path, n: u64) -> Result<Vec<u8>, InputError> {
    use std::io::Read;
    regular_file_len(path)?;
    let f = std::fs::File::open(path).map_err(|e| InputError::invalid(path, None, "file", format!("cannot be read: {e}")))?;
    let mut bytes = Vec::new();
    f.take(n).read_to_end(&mut bytes).map_err(|e| InputError::invalid(path, None, "file", format!("cannot be read: {e}")))?;
    Ok(bytes)
}

/// The length of a regular file; anything else (a device, FIFO, socket, directory) is refused
/// before it is opened, since opening a FIFO blocks and a device never ends.
pub fn regular_file_len(path: &Path) -> Result<u64, InputError> {
    let err = |m: String| InputError::invalid(path, None, "file", m);
    let meta = std::fs::metadata(path).map_err(|e| err(format!("cannot be read: {e}")))?;
    if !meta.is_file() {
        let what = if meta.is_dir() { "a directory" } else { "not a regular file (a device, FIFO or socket)" };
        return Err(err(format!("is {what}; input files must be regular files")));
    }
    Ok(meta.len())
}

/// [`read_limited`] at [`MAX_INPUT_FILE`].
pub fn read_input(path: &Path) -> Result<Vec<u8>, InputError> {
    read_limited(path, MAX_INPUT_FILE)
}

/// A text file through [`read_limited`], UTF-8 or else latin-1 (one char per byte).
pub fn read_text_limited(path: &Path, limit: u64) -> Result<String, InputError> {
    let b = read_limited(path, limit)?;
    Ok(match String::from_utf8(b) {
        Ok(s) => s,
        Err(e) => e.into_bytes().iter().map(|&c| c as char).collect(),
    })
}

impl SourceFile {
    /// Reads a file from disk ([`read_input`]). A missing, unreadable, non-regular or oversized
    /// file is an error naming the file.
    pub fn read(path: &Path) -> Result<Self, InputError> {
        let bytes = read_input(path)?;
        Ok(Self::from_bytes(path, &bytes))
    }

    /// Builds a source from bytes: one char per byte (latin-1), lines split at LF, a trailing CR
    /// removed. A final line end does not make an extra empty line.
    pub fn from_bytes(path: &Path, bytes: &[u8]) -> Self {
        let text: String = bytes.iter().map(|&b| b as char).collect();
        let mut lines: Vec<String> = text
            .split('\n')
            .map(|l| l.strip_suffix('\r').unwrap_or(l).to_string())
            .collect();
        if lines.last().is_some_and(|l| l.is_empty()) {
            lines.pop();
        }
        SourceFile { path: path.to_path_buf(), lines }
    }

    /// Builds a source from text (tests, generated files).
    pub fn from_str(path: &Path, text: &str) -> Self {
        let bytes: Vec<u8> = text.chars().map(|c| if (c as u32) < 256 { c as u8 } else { b'?' }).collect();
        Self::from_bytes(path, &bytes)
    }

    /// A cursor at the first line.
    pub fn cursor(&self) -> Cursor<'_> {
        Cursor { src: self, next: 0 }
    }
}

/// One list-directed item of a line.
#[derive(Debug, Clone, PartialEq)]
pub struct Item<'a> {
    /// The item's text; for a quoted string, the text between the quotes.
    pub text: &'a str,
    pub quoted: bool,
}

/// Splits a line into list-directed items, as Fortran's `READ(*,*)` would see them.
/// Reading stops at a `/` outside quotes (the Fortran record terminator).
pub fn items(line: &str) -> Vec<Item<'_>> {
    let mut out = Vec::new();
    let mut rest = line;
    loop {
        rest = rest.trim_start_matches(|c: char| c == ' ' || c == '\t' || c == ',');
        if rest.is_empty() || rest.starts_with('/') {
            break;
        }
        match quoted(rest) {
            Ok((r, text)) => {
                out.push(Item { text, quoted: true });
                rest = r;
            }
            Err(_) => {
                let end = rest
                    .find([' ', '\t', ',', '/'])
                    .unwrap_or(rest.len());
                out.push(Item { text: &rest[..end], quoted: false });
                rest = &rest[end..];
            }
        }
    }
    out
}

/// A quoted string: `"..."` or `'...'`; a doubled quote inside stands for one quote char
/// (Fortran), which we keep as the two chars since FAST file names never contain quotes.
fn quoted(input: &str) -> IResult<&str, &str> {
    let (rest, q) = one_of("\"'")(input)?;
    let end = rest.find(q).ok_or_else(|| {
        nom::Err::Error(nom::error::Error::new(input, nom::error::ErrorKind::Char))
    })?;
    Ok((&rest[end + 1..], &rest[..end]))
}

/// Fortran real constant (list-directed input): optional sign, digits with an optional point,
/// optional exponent with E, D or Q (upper or lower case). Integers are valid reals.
fn fortran_real(input: &str) -> IResult<&str, &str> {
    recognize(tuple((
        opt(one_of("+-")),
        alt((
            recognize(tuple((digit1, opt(pair(char('.'), digit0))))),
            recognize(pair(char('.'), digit1)),
        )),
        opt(tuple((one_of("eEdDqQ"), opt(one_of("+-")), digit1))),
    )))(input)
}

fn fortran_int(input: &str) -> IResult<&str, &str> {
    recognize(pair(opt(one_of("+-")), digit1))(input)
}

/// Parses a whole token as a Fortran real. Accepts `NaN`/`Inf` spellings too? No: FAST data
/// never has them and a NaN in a deck is an error, so they are refused.
pub fn parse_real(token: &str) -> Option<f64> {
    let t = token.trim();
    match fortran_real(t) {
        // Out-of-range exponents (1E999) overflow in Fortran too: refused, never infinite.
        Ok(("", s)) => s.replace(['d', 'D', 'q', 'Q'], "e").parse::<f64>().ok().filter(|v| v.is_finite()),
        _ => None,
    }
}

/// Parses a whole token as a Fortran integer.
pub fn parse_int(token: &str) -> Option<i64> {
    let t = token.trim();
    match fortran_int(t) {
        Ok(("", s)) => s.parse::<i64>().ok(),
        _ => None,
    }
}

/// Parses a Fortran logical: optional `.`, then `T`/`F` (any case), the rest ignored.
pub fn parse_logical(token: &str) -> Option<bool> {
    fn logical(input: &str) -> IResult<&str, bool> {
        let (rest, _) = opt(tag("."))(input)?;
        let (rest, c) = one_of("tTfF")(rest)?;
        let (rest, _) = take_while(|_| true)(rest)?;
        Ok((rest, c == 't' || c == 'T'))
    }
    logical(token.trim()).ok().map(|(_, v)| v)
}

/// Expands a Fortran repeat item `r*c` (e.g. `3*0.0`) into `r` copies of `c`.
fn repeat_item(text: &str) -> Option<(usize, &str)> {
    fn rep(input: &str) -> IResult<&str, &str> {
        let (rest, n) = take_while1(|c: char| c.is_ascii_digit())(input)?;
        let (rest, _) = char('*')(rest)?;
        Ok((rest, n))
    }
    match rep(text) {
        Ok((value, n)) if !value.is_empty() => n.parse::<usize>().ok().filter(|&n| n > 0).map(|n| (n, value)),
        _ => None,
    }
}

/// Walks the lines of a [`SourceFile`] in FAST's fixed order.
#[derive(Debug, Clone)]
pub struct Cursor<'a> {
    src: &'a SourceFile,
    next: usize,
}

impl<'a> Cursor<'a> {
    pub fn source(&self) -> &'a SourceFile {
        self.src
    }

    pub fn path(&self) -> &'a Path {
        &self.src.path
    }

    /// 1-based number of the line the next read will take.
    pub fn line_no(&self) -> usize {
        self.next + 1
    }

    /// 1-based number of the line last read (0 before any read).
    pub fn last_line_no(&self) -> usize {
        self.next
    }

    pub fn at_eof(&self) -> bool {
        self.next >= self.src.lines.len()
    }

    /// The next line without consuming it.
    pub fn peek_line(&self) -> Option<&'a str> {
        self.src.lines.get(self.next).map(|s| s.as_str())
    }

    /// The second item of the next line (its label, in FAST's value-label-description layout),
    /// without consuming it. Used for optional lines (e.g. CurveFAST's `TorsDOF`).
    pub fn peek_label(&self) -> Option<&'a str> {
        self.peek_line().and_then(|l| items(l).get(1).map(|i| i.text))
    }

    /// Takes the next line; at end of file, an error naming the variable that was expected.
    pub fn line(&mut self, variable: &str) -> Result<(usize, &'a str), InputError> {
        match self.src.lines.get(self.next) {
            Some(l) => {
                self.next += 1;
                Ok((self.next, l.as_str()))
            }
            None => Err(InputError::invalid(
                &self.src.path,
                Some(self.next + 1),
                variable,
                "expected, found end of file",
            )),
        }
    }

    /// Skips `n` comment or section lines (FAST's `ReadCom`); they must exist.
    pub fn skip(&mut self, n: usize, what: &str) -> Result<(), InputError> {
        for _ in 0..n {
            self.line(what)?;
        }
        Ok(())
    }

    /// Skips a single comment/section line and returns its text.
    pub fn comment(&mut self, what: &str) -> Result<&'a str, InputError> {
        self.line(what).map(|(_, l)| l)
    }

    /// Steps back one line (for readers that must try a line two ways).
    pub fn back(&mut self) {
        self.next = self.next.saturating_sub(1);
    }

    /// An error at the line last read.
    pub fn error(&self, variable: &str, message: impl Into<String>) -> InputError {
        InputError::invalid(&self.src.path, Some(self.last_line_no().max(1)), variable, message)
    }

    /// An `expected, found` error at the line last read.
    pub fn expected(&self, variable: &str, what: &str, found: &str) -> InputError {
        InputError::expected(&self.src.path, Some(self.last_line_no().max(1)), variable, what, found)
    }

    fn first_item(&mut self, variable: &str, what: &str) -> Result<(usize, Item<'a>), InputError> {
        let (n, l) = self.line(variable)?;
        match items(l).into_iter().next() {
            Some(it) => Ok((n, it)),
            None => Err(InputError::expected(&self.src.path, Some(n), variable, what, l.trim())),
        }
    }

    /// A real value (FAST `ReadVar` of a REAL).
    pub fn real(&mut self, variable: &str) -> Result<f64, InputError> {
        let (n, it) = self.first_item(variable, "real")?;
        if it.quoted {
            return Err(InputError::expected(&self.src.path, Some(n), variable, "real", it.text));
        }
        parse_real(it.text)
            .ok_or_else(|| InputError::expected(&self.src.path, Some(n), variable, "real", it.text))
    }

    /// An integer value.
    pub fn int(&mut self, variable: &str) -> Result<i64, InputError> {
        let (n, it) = self.first_item(variable, "integer")?;
        if it.quoted {
            return Err(InputError::expected(&self.src.path, Some(n), variable, "integer", it.text));
        }
        parse_int(it.text)
            .ok_or_else(|| InputError::expected(&self.src.path, Some(n), variable, "integer", it.text))
    }

    /// A logical (flag) value.
    pub fn logical(&mut self, variable: &str) -> Result<bool, InputError> {
        let (n, it) = self.first_item(variable, "logical")?;
        parse_logical(it.text)
            .ok_or_else(|| InputError::expected(&self.src.path, Some(n), variable, "logical", it.text))
    }

    /// A character value: the quoted text, or the first bare word.
    pub fn string(&mut self, variable: &str) -> Result<String, InputError> {
        let (_, it) = self.first_item(variable, "quoted string")?;
        Ok(it.text.to_string())
    }

    /// A keyword from `allowed` (case-insensitive), returned upper-cased. The error lists the
    /// allowed values.
    pub fn keyword(&mut self, variable: &str, allowed: &[&str]) -> Result<String, InputError> {
        let (n, it) = self.first_item(variable, "keyword")?;
        let up = it.text.to_ascii_uppercase();
        if allowed.iter().any(|a| a.eq_ignore_ascii_case(&up)) {
            Ok(up)
        } else {
            Err(InputError::expected(
                &self.src.path,
                Some(n),
                variable,
                &format!("one of {}", allowed.join(", ")),
                it.text,
            ))
        }
    }

    /// The raw first item of the next line (for values that may be a number or a keyword).
    pub fn token(&mut self, variable: &str) -> Result<(usize, String, bool), InputError> {
        let (n, it) = self.first_item(variable, "value")?;
        Ok((n, it.text.to_string(), it.quoted))
    }

    /// `n` reals from one line (FAST `ReadAry`); `r*c` repeat items are expanded.
    pub fn reals(&mut self, variable: &str, n: usize) -> Result<Vec<f64>, InputError> {
        let (ln, l) = self.line(variable)?;
        parse_reals(&self.src.path, ln, l, variable, n)
    }

    /// `n` integers from one line.
    pub fn ints(&mut self, variable: &str, n: usize) -> Result<Vec<i64>, InputError> {
        let (ln, l) = self.line(variable)?;
        let vals = expand_items(l);
        if vals.len() < n {
            return Err(short_row(&self.src.path, ln, variable, n, vals.len(), l));
        }
        vals.iter()
            .take(n)
            .map(|t| parse_int(t).ok_or_else(|| InputError::expected(&self.src.path, Some(ln), variable, "integer", t)))
            .collect()
    }

    /// All integers of the line's first item list, stopping at the first non-integer item
    /// (FAST's gage-node lists such as `4,7` or `0`). At most `max` are taken.
    pub fn int_list(&mut self, variable: &str, max: usize) -> Result<Vec<i64>, InputError> {
        let (_, l) = self.line(variable)?;
        Ok(expand_items(l).iter().map_while(|t| parse_int(t)).take(max).collect())
    }

    /// A table row of `n` reals (distributed properties, airfoil tables, ...).
    pub fn row(&mut self, table: &str, n: usize) -> Result<Vec<f64>, InputError> {
        self.reals(table, n)
    }

    /// FAST's OutList: lines until one whose first item starts with `END`. Only the first item
    /// of each line counts (a quoted list such as `"RootMxc1, RootMyc1"` or a bare word); it is
    /// split into channel names at blanks, tabs, commas, semicolons and quotes. A missing `END`
    /// line is accepted at end of file, as FAST reaches end of file without error only there.
    /// Returns the names with the 1-based line each came from.
    pub fn out_list(&mut self, variable: &str) -> Result<Vec<(String, usize)>, InputError> {
        let mut names = Vec::new();
        while let Some(l) = self.peek_line() {
            let n = self.line_no();
            self.next += 1;
            let Some(first) = items(l).into_iter().next() else {
                // A blank line inside the list: Fortran's list-directed read skips it.
                continue;
            };
            if first.text.get(..3).is_some_and(|s| s.eq_ignore_ascii_case("END")) {
                return Ok(names);
            }
            for w in first.text.split([' ', '\t', ',', ';', '"', '\'']) {
                if !w.is_empty() {
                    names.push((w.to_string(), n));
                }
            }
        }
        let _ = variable;
        Ok(names)
    }
}

/// Items of a line with repeat counts expanded, as plain strings.
fn expand_items(line: &str) -> Vec<&str> {
    let mut out = Vec::new();
    for it in items(line) {
        match (it.quoted, repeat_item(it.text)) {
            (false, Some((r, v))) => out.extend(std::iter::repeat(v).take(r)),
            _ => out.push(it.text),
        }
    }
    out
}

fn short_row(path: &Path, ln: usize, variable: &str, n: usize, got: usize, line: &str) -> InputError {
    InputError::invalid(
        path,
        Some(ln),
        variable,
        format!(
            "({n} values) expected, found {got}: \"{}\"",
            crate::error::truncate_for_message(line.trim(), 60)
        ),
    )
}

/// Parses `n` reals from a line (public for readers of column files such as wind files).
pub fn parse_reals(path: &Path, ln: usize, line: &str, variable: &str, n: usize) -> Result<Vec<f64>, InputError> {
    let vals = expand_items(line);
    if vals.len() < n {
        return Err(short_row(path, ln, variable, n, vals.len(), line));
    }
    vals.iter()
        .take(n)
        .map(|t| parse_real(t).ok_or_else(|| InputError::expected(path, Some(ln), variable, "real", t)))
        .collect()
}


/// The 1-based line at which a reader found each variable, by FAST name; array elements read
/// one per line are stored as `Name(i)` and their first element also as `Name`.
/// Deck-level checks use it to name the line of a value they reject.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LineMap {
    map: indexmap::IndexMap<String, usize>,
}

impl LineMap {
    pub fn insert(&mut self, name: &str, line: usize) {
        self.map.entry(name.to_string()).or_insert(line);
    }

    /// The line of `name`, if the reader took it from the file.
    pub fn get(&self, name: &str) -> Option<usize> {
        self.map.get(name).copied()
    }

    /// The line of `name`, or of its first element, or of the array `Name` when `name` is
    /// `Name(i)`; `None` when the file never held it.
    pub fn find(&self, name: &str) -> Option<usize> {
        self.get(name).or_else(|| name.split_once('(').and_then(|(base, _)| self.get(base)))
    }

    pub fn iter(&self) -> impl Iterator<Item = (&str, usize)> {
        self.map.iter().map(|(k, v)| (k.as_str(), *v))
    }

    pub fn len(&self) -> usize {
        self.map.len()
    }

    pub fn is_empty(&self) -> bool {
        self.map.is_empty()
    }
}

/// A section of a file kept as raw text (for sections another reader will parse later, such as
/// CurveFAST's blade extension). Lines carry their 1-based numbers.
#[derive(Debug, Clone, PartialEq)]
pub struct RawSection {
    /// 1-based line of the section's header line.
    pub header_line: usize,
    /// The header line itself.
    pub header: String,
    /// The lines after the header, to the end of the file (trailing blank lines dropped).
    pub lines: Vec<(usize, String)>,
}

/// Formats a real as Fortran `ES11.4E2` (`" 1.2340E+01"`), the format FAST echoes reals in.
pub fn fortran_es11_4(v: f64) -> String {
    if !v.is_finite() {
        return format!("{:>11}", v);
    }
    let s = format!("{:.4e}", v.abs());
    let (mant, exp) = s.split_once('e').unwrap_or((&s, "0"));
    let e: i32 = exp.parse().unwrap_or(0);
    let sign = if v.is_sign_negative() && v != 0.0 { "-" } else { " " };
    format!("{sign}{mant}E{}{:02}", if e < 0 { '-' } else { '+' }, e.abs())
}

/// Writes `text` into `buf` starting at 0-based column `col` (Fortran `Tn` positioning, which
/// may overwrite what is there).
fn put_at(buf: &mut Vec<char>, col: usize, text: &str) {
    if buf.len() < col {
        buf.resize(col, ' ');
    }
    for (i, c) in text.chars().enumerate() {
        if col + i < buf.len() {
            buf[col + i] = c;
        } else {
            buf.push(c);
        }
    }
}

/// One echo line in FAST's layout `( 2X, <value>, 2X, A, T30, ' - ', A )`.
fn echo_value_line(value: &str, name: &str, descr: &str) -> String {
    let mut buf: Vec<char> = format!("  {value}  {name}").chars().collect();
    put_at(&mut buf, 29, &format!(" - {descr}"));
    buf.into_iter().collect::<String>().trim_end().to_string()
}

/// The description part of a FAST input line (after the ` - ` that follows the label).
fn description(line: &str) -> &str {
    line.split_once(" - ").map(|(_, d)| d.trim()).unwrap_or("")
}

/// A [`Cursor`] that remembers where each variable was read ([`LineMap`]) and keeps an echo
/// record of every value in FAST's echo-file layout (`NWTC_IO`'s `ReadRVar`, `ReadIVar`,
/// `ReadLVar`, `ReadCVar`, `ReadCom`, `ReadAryLines` formats; the descriptions are the deck's own).
#[derive(Debug, Clone)]
pub struct Tracked<'a> {
    pub cur: Cursor<'a>,
    pub lines: LineMap,
    pub echo: Vec<String>,
}

impl<'a> Tracked<'a> {
    pub fn new(src: &'a SourceFile) -> Self {
        Tracked { cur: src.cursor(), lines: LineMap::default(), echo: Vec::new() }
    }

    pub fn path(&self) -> &'a Path {
        self.cur.path()
    }

    fn last_text(&self) -> &'a str {
        self.cur.source().lines.get(self.cur.last_line_no().wrapping_sub(1)).map(|s| s.as_str()).unwrap_or("")
    }

    fn note(&mut self, name: &str) {
        let n = self.cur.last_line_no();
        self.lines.insert(name, n);
    }

    /// A comment or section line (FAST `ReadCom`); echoed as it is.
    pub fn com(&mut self, what: &str) -> Result<&'a str, InputError> {
        let l = self.cur.comment(what)?;
        self.echo.push(l.trim_end().to_string());
        Ok(l)
    }

    /// A line FAST reads with `ReadCom` although it names a variable (`PSpnElN`, `TiDynBrk`,
    /// unused 3rd-blade lines, ...): skipped, its line recorded under `name`.
    pub fn skip_var(&mut self, name: &str) -> Result<&'a str, InputError> {
        let l = self.com(name)?;
        self.note(name);
        Ok(l)
    }

    pub fn real(&mut self, name: &str) -> Result<f64, InputError> {
        let v = self.cur.real(name)?;
        self.note(name);
        let l = echo_value_line(&fortran_es11_4(v), name, description(self.last_text()));
        self.echo.push(l);
        Ok(v)
    }

    pub fn int(&mut self, name: &str) -> Result<i64, InputError> {
        let v = self.cur.int(name)?;
        self.note(name);
        let l = echo_value_line(&format!("{v:>11}"), name, description(self.last_text()));
        self.echo.push(l);
        Ok(v)
    }

    /// An integer that must fit FAST's `INTEGER(4)`; returned as `i32`.
    pub fn int32(&mut self, name: &str) -> Result<i32, InputError> {
        let v = self.int(name)?;
        i32::try_from(v).map_err(|_| self.invalid(name, format!("is out of the integer range, found {v}")))
    }

    pub fn logical(&mut self, name: &str) -> Result<bool, InputError> {
        let v = self.cur.logical(name)?;
        self.note(name);
        let l = echo_value_line(&format!("{:>11}", if v { "T" } else { "F" }), name, description(self.last_text()));
        self.echo.push(l);
        Ok(v)
    }

    /// A character variable (FAST `ReadCVar`).
    pub fn string(&mut self, name: &str) -> Result<String, InputError> {
        let v = self.cur.string(name)?;
        self.note(name);
        let mut buf: Vec<char> = format!("{:15}{name}", "").chars().collect();
        put_at(&mut buf, 29, &format!(" - {}", description(self.last_text())));
        self.echo.push(buf.into_iter().collect::<String>().trim_end().to_string());
        self.echo.push(format!("  \"{v}\""));
        Ok(v)
    }

    /// The raw first item of the next line (a value that may be a number or a keyword).
    pub fn token(&mut self, name: &str) -> Result<(String, bool), InputError> {
        let (_, t, q) = self.cur.token(name)?;
        self.note(name);
        self.echo.push(echo_value_line(&format!("{t:>11}"), name, description(self.last_text())));
        Ok((t, q))
    }

    /// `n` reals, one per line (FAST `ReadAryLines`), recorded as `name(1)`..`name(n)`.
    pub fn real_lines(&mut self, name: &str, n: usize) -> Result<Vec<f64>, InputError> {
        let mut out = Vec::with_capacity(n);
        for i in 1..=n {
            let el = format!("{name}({i})");
            let v = self.real(&el)?;
            if i == 1 {
                self.note(name);
            }
            out.push(v);
        }
        Ok(out)
    }

    /// `n` strings, one per line (FAST `ReadAryLines` of a character array).
    pub fn string_lines(&mut self, name: &str, n: usize) -> Result<Vec<String>, InputError> {
        let mut out = Vec::with_capacity(n);
        for i in 1..=n {
            let el = format!("{name}({i})");
            let v = self.string(&el)?;
            if i == 1 {
                self.note(name);
            }
            out.push(v);
        }
        Ok(out)
    }

    /// `n` integers from one line (FAST's `READ (UnIn,*) ( Ary(I), I=1,n )`): with `n = 0` the
    /// line is consumed unread, as Fortran does.
    pub fn int_row(&mut self, name: &str, n: usize) -> Result<Vec<i64>, InputError> {
        let v = self.cur.ints(name, n)?;
        self.note(name);
        let mut head: Vec<char> = format!("{:15}{name}", "").chars().collect();
        put_at(&mut head, 26, &format!(" - {}", description(self.last_text())));
        self.echo.push(head.into_iter().collect::<String>().trim_end().to_string());
        self.echo.push(v.iter().map(|x| format!("{x:4}")).collect());
        Ok(v)
    }

    /// A table row of `n` reals; the row's line is recorded as `table(i)` by the caller's index.
    pub fn row(&mut self, table: &str, index: usize, n: usize) -> Result<Vec<f64>, InputError> {
        let v = self.cur.row(&format!("{table}({index})"), n)?;
        self.note(&format!("{table}({index})"));
        self.echo.push(format!("{index:5} {}", v.iter().map(|x| format!(" {}", fortran_es11_4(*x))).collect::<String>()));
        Ok(v)
    }

    /// The values of the next line as reals, as many as parse from its start (at most `max`),
    /// without consuming the line. Used for table rows whose trailing columns are optional.
    pub fn peek_reals(&self, max: usize) -> Vec<f64> {
        self.cur.peek_line().map(|l| expand_items(l).iter().take(max).map_while(|t| parse_real(t)).collect()).unwrap_or_default()
    }

    /// An error about `name` at the line it was read from (or the last line read).
    pub fn invalid(&self, name: &str, message: impl Into<String>) -> InputError {
        let line = self.lines.find(name).unwrap_or(self.cur.last_line_no().max(1));
        InputError::invalid(self.cur.path(), Some(line), name, message)
    }

    /// FAST's range checks: `Ok` when `ok`, else "`msg`, found `v`" about `name`.
    pub fn check(&self, ok: bool, name: &str, msg: &str, v: impl std::fmt::Display) -> Result<(), InputError> {
        if ok {
            Ok(())
        } else {
            Err(self.invalid(name, format!("{msg}, found {v}")))
        }
    }

    /// `v >= 0`, in FAST's words.
    pub fn nonneg(&self, v: f64, name: &str) -> Result<(), InputError> {
        self.check(v >= 0.0, name, "must not be negative", v)
    }

    /// `v > 0`, in FAST's words.
    pub fn positive(&self, v: f64, name: &str) -> Result<(), InputError> {
        self.check(v > 0.0, name, "must be greater than 0", v)
    }

    /// -180 < `v` <= 180, in FAST's words.
    pub fn angle180(&self, v: f64, name: &str) -> Result<(), InputError> {
        self.check(v > -180.0 && v <= 180.0, name, "must be greater than -180 and less than or equal to 180", v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn src(text: &str) -> SourceFile {
        SourceFile::from_str(Path::new("t.fst"), text)
    }

    #[test]
    fn reals_in_fortran_forms() {
        for (s, v) in [
            ("1.4639E-5", 1.4639e-5),
            ("9999.9E-9", 9999.9e-9),
            ("1.0D0", 1.0),
            ("1.0d+2", 100.0),
            (".5", 0.5),
            ("3.", 3.0),
            ("-2", -2.0),
            ("+7.25e1", 72.5),
        ] {
            assert_eq!(parse_real(s), Some(v), "{s}");
        }
        for s in ["abc", "1.0.0", "", "1e", "e5", "--1", "1,0", "nan", "inf", "1e999", "-1D400"] {
            assert_eq!(parse_real(s), None, "{s}");
        }
    }

    #[test]
    fn logicals() {
        for (s, v) in [("True", true), ("F", false), (".TRUE.", true), (".false.", false), ("t", true)] {
            assert_eq!(parse_logical(s), Some(v), "{s}");
        }
        assert_eq!(parse_logical("yes"), None);
        assert_eq!(parse_logical("1"), None);
    }

    #[test]
    fn quoted_glued_to_label() {
        let f = src("\"Baseline_ADAMS_LIN.dat\"ADAMSFile - desc\r\n");
        let mut c = f.cursor();
        assert_eq!(c.string("ADAMSFile").unwrap(), "Baseline_ADAMS_LIN.dat");
    }

    #[test]
    fn value_label_description() {
        let f = src("  0.005   DT   - Integration time step (s)\r\nabc DT - bad\n");
        let mut c = f.cursor();
        assert_eq!(c.real("DT").unwrap(), 0.005);
        let e = c.real("DT").unwrap_err();
        assert_eq!(e.to_string(), "t.fst:2: DT (real) expected, found \"abc\"");
    }

    #[test]
    fn lists_commas_spaces_repeat() {
        let f = src("4,7   BldGagNd - list\n 0.0 0.0\t0.0  BlPitch\n3*2.5 x\n");
        let mut c = f.cursor();
        assert_eq!(c.int_list("BldGagNd", 9).unwrap(), vec![4, 7]);
        assert_eq!(c.reals("BlPitch", 3).unwrap(), vec![0.0, 0.0, 0.0]);
        assert_eq!(c.reals("X", 3).unwrap(), vec![2.5, 2.5, 2.5]);
    }

    #[test]
    fn short_row_and_eof() {
        let f = src("1.0 2.0\n");
        let mut c = f.cursor();
        let e = c.reals("BlPitch", 3).unwrap_err();
        assert!(e.to_string().starts_with("t.fst:1: BlPitch (3 values) expected, found 2"), "{e}");
        let e = c.real("TMax").unwrap_err();
        assert_eq!(e.to_string(), "t.fst:2: TMax expected, found end of file");
    }

    #[test]
    fn out_list_rules() {
        let f = src(concat!(
            "\"NacYaw,NacYawV,NacYawA\"- glued\r\n",
            "WindVxi  uWind   - only the first item counts\r\n",
            "\"RootMxc1  RootMyc1\"\r\n",
            "\r\n",
            "END of FAST input file (the word \"END\" must appear in the first 3 columns of this last line).\r\n",
            "after\r\n",
        ));
        let mut c = f.cursor();
        let names: Vec<String> = c.out_list("OutList").unwrap().into_iter().map(|(n, _)| n).collect();
        assert_eq!(names, ["NacYaw", "NacYawV", "NacYawA", "WindVxi", "RootMxc1", "RootMyc1"]);
        assert_eq!(c.peek_line(), Some("after"));
    }

    #[test]
    fn slash_ends_record_and_latin1() {
        let f = SourceFile::from_bytes(Path::new("x"), b"1.0 / 2.0\n\xb7 3\n");
        let mut c = f.cursor();
        assert!(c.reals("A", 2).is_err());
        assert_eq!(f.lines[1].chars().next(), Some('\u{b7}'));
    }

    #[test]
    fn keyword_lists_allowed() {
        let f = src("ENGLISH  SysUnits\n");
        let e = f.cursor().keyword("SysUnits", &["SI"]).unwrap_err();
        assert_eq!(e.to_string(), "t.fst:1: SysUnits (one of SI) expected, found \"ENGLISH\"");
    }
}
