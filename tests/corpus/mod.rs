//! The mutated-deck corpus: CertTest decks from `legacy_inputs/` changed one way each, made
//! deterministically from a deck number, and the verdicts of `check` and of the start of the
//! run on each (see `tests/deck_corpus.rs` and the README).
//!
//! Deck `i` mutates CertTest deck `DECKS[i % DECKS.len()]` by the mutation drawn from a
//! xorshift generator seeded with `i`: one value changed to something absurd, negative, NaN,
//! huge or of the wrong type; a line deleted, duplicated or swapped with the next; the file
//! cut short, a byte overwritten, the file emptied or replaced by another deck file; a file
//! the deck names removed; the line ends switched between CRLF and LF. The target is any file
//! the deck reads (primary, tower, blade, furl, AeroDyn, airfoil, wind, Bladed `.sum`,
//! Pitch.ipt, Spd_Trq.dat). Each deck lives in its own folder, every unchanged file a
//! symbolic link to `legacy_inputs/`.

#![allow(dead_code)]

use std::collections::HashSet;
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use curvefast::input::deck::Deck;
use curvefast::input::ff_wind::WindFileKind;

/// The CertTest decks the corpus mutates (Test14 is AnalMode 2, refused by both).
pub const DECKS: [u32; 17] = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17];

/// Per-deck time bound.
pub const TIME_LIMIT: Duration = Duration::from_secs(10);

pub fn certtest() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest")
}

/// xorshift64*, seeded per deck.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        let mut r = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0xD1B5_4A32_D192_ED03);
        for _ in 0..4 {
            r.next();
        }
        r
    }
    pub fn next(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    pub fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            (self.next() % n as u64) as usize
        }
    }
}

/// A file a deck reads, relative to the CertTest folder.
#[derive(Debug, Clone)]
pub struct Target {
    pub rel: PathBuf,
    pub binary: bool,
}

/// The files each original deck reads, from the deck itself.
pub struct Originals {
    pub root: PathBuf,
    /// Every file under the root, relative.
    pub all_files: Vec<PathBuf>,
    /// Per deck in [`DECKS`]: the primary file and the files it reads.
    pub targets: Vec<Vec<Target>>,
    /// Names a message may cite: FAST variable names (the label of each line of every
    /// original file, table column names) and file names.
    pub variables: HashSet<String>,
}

fn rel(root: &Path, p: &Path) -> PathBuf {
    p.strip_prefix(root).map(Path::to_path_buf).unwrap_or_else(|_| p.to_path_buf())
}

fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            walk(&p, out);
        } else {
            out.push(p);
        }
    }
}

impl Originals {
    pub fn load() -> Self {
        let root = certtest();
        let mut all = Vec::new();
        walk(&root, &mut all);
        let all_files: Vec<PathBuf> = all.iter().map(|p| rel(&root, p)).collect();
        let mut targets = Vec::new();
        for n in DECKS {
            let fst = root.join(format!("Test{n:02}.fst"));
            let d = Deck::load(&fst).unwrap_or_else(|e| panic!("original Test{n:02} does not load: {e}"));
            let mut t = vec![Target { rel: rel(&root, &fst), binary: false }];
            let mut add = |p: &Path, binary: bool| {
                let r = rel(&root, p);
                if !t.iter().any(|x| x.rel == r) {
                    t.push(Target { rel: r, binary });
                }
            };
            add(&d.paths.tower, false);
            for b in &d.paths.blades {
                add(b, false);
            }
            add(&d.paths.aerodyn, false);
            for p in [&d.paths.furl, &d.paths.platform, &d.paths.linear].into_iter().flatten() {
                add(p, false);
            }
            if let Some(ad) = &d.aerodyn {
                for af in &ad.airfoils {
                    add(&af.path, false);
                }
                match &ad.Wind {
                    WindFileKind::HubHeight { path } => add(path, false),
                    WindFileKind::Bladed { wnd, sum, twr } => {
                        add(wnd, true);
                        add(sum, false);
                        if let Some(tw) = twr {
                            add(tw, true);
                        }
                    }
                    WindFileKind::TurbSim { bts } => add(bts, true),
                }
            }
            let p = &d.primary;
            if p.PCMode == 1 {
                add(&root.join("Pitch.ipt"), false);
            }
            if p.VSContrl == 2 || p.GenModel == 3 {
                add(&root.join("Spd_Trq.dat"), false);
            }
            targets.push(t);
        }
        let mut variables: HashSet<String> = [
            "RElm", "Twist", "DR", "Chord", "NFoil", "PrnElm", "BlFract", "AeroCent", "StrcTwst", "BMassDen", "FlpStff", "EdgStff",
            "GJStff", "EAStff", "Alpha", "FlpIner", "EdgIner", "PrecrvRef", "PreswpRef", "FlpcgOf", "EdgcgOf", "FlpEAOf", "EdgEAOf",
            "HtFract", "TMassDen", "TwFAStif", "TwSSStif", "TwGJStif", "TwEAStif", "TwFAIner", "TwSSIner", "TwFAcgOf", "TwSScgOf",
            "CL", "CD", "CM", "OutList", "HubRad", "TipRad", "HubRadius", "TipRadius", "BldNodes", "NumFoil", "FoilNm",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        for f in &all_files {
            let Ok(text) = std::fs::read_to_string(root.join(f)) else { continue };
            for line in text.lines() {
                let mut w = line.split_whitespace();
                if let (Some(_), Some(name)) = (w.next(), w.next()) {
                    let name: String = name.chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '_').collect();
                    if name.len() >= 2 && name.chars().next().is_some_and(|c| c.is_ascii_alphabetic()) {
                        variables.insert(name);
                    }
                }
            }
        }
        Originals { root, all_files, targets, variables }
    }
}

/// One mutation, with a description for the report.
#[derive(Debug, Clone)]
pub struct Mutation {
    pub deck: u32,
    pub file: PathBuf,
    pub what: String,
    kind: Kind,
}

#[derive(Debug, Clone)]
enum Kind {
    /// Replace the file's bytes.
    Bytes(Vec<u8>),
    /// Remove the file.
    Missing,
}

/// The values a mutated field may take.
const VALUES: &[&str] = &[
    "-1", "0", "-0.0", "1e30", "-1e30", "1E+308", "NaN", "Inf", "-Inf", "abc", "\"text\"", "True", "False", "2147483647",
    "-2147483648", "99999999999999999999", "1e-30", "0.5", "3", "1.5E", "", ",", "1,2", "\"\"", "1e5", "-1e5", "1d3", "-",
];

fn split_lines(b: &[u8]) -> Vec<Vec<u8>> {
    let mut lines = Vec::new();
    let mut cur = Vec::new();
    for &c in b {
        cur.push(c);
        if c == b'\n' {
            lines.push(std::mem::take(&mut cur));
        }
    }
    if !cur.is_empty() {
        lines.push(cur);
    }
    lines
}

/// The first whitespace-separated token of a line: (start, end) byte offsets.
fn first_token(line: &[u8]) -> Option<(usize, usize)> {
    let s = line.iter().position(|c| !c.is_ascii_whitespace())?;
    let e = line[s..].iter().position(|c| c.is_ascii_whitespace() || *c == b',').map_or(line.len(), |e| s + e);
    Some((s, e.max(s + 1).min(line.len())))
}

/// A token of the line at random (tables hold several values a line).
fn some_token(line: &[u8], rng: &mut Rng) -> Option<(usize, usize)> {
    let mut toks = Vec::new();
    let mut i = 0;
    while i < line.len() {
        while i < line.len() && (line[i].is_ascii_whitespace() || line[i] == b',') {
            i += 1;
        }
        let s = i;
        while i < line.len() && !(line[i].is_ascii_whitespace() || line[i] == b',') {
            i += 1;
        }
        if i > s {
            toks.push((s, i));
        }
    }
    if toks.is_empty() {
        None
    } else if rng.below(2) == 0 {
        Some(toks[0])
    } else {
        Some(toks[rng.below(toks.len().min(8))])
    }
}

fn numeric_variant(tok: &str, rng: &mut Rng) -> Option<String> {
    let v: f64 = tok.trim_matches('"').replace(['d', 'D'], "e").parse().ok()?;
    Some(match rng.below(6) {
        0 => format!("{}", -v),
        1 => format!("{:e}", v * 1e3),
        2 => format!("{:e}", v * 1e12),
        3 => format!("{:e}", v * 1e-6),
        4 => format!("{}", v + 1.0),
        _ => format!("{:e}", v * 1e30),
    })
}

/// Deck `i` of the corpus: which CertTest deck, which file, which change.
pub fn mutation(o: &Originals, i: u64) -> Mutation {
    let mut rng = Rng::new(i);
    let d = (i % DECKS.len() as u64) as usize;
    let deck = DECKS[d];
    let targets = &o.targets[d];
    // The primary and AeroDyn files hold most variables: weigh them more.
    let t = if rng.below(3) == 0 { &targets[rng.below(2.min(targets.len()))] } else { &targets[rng.below(targets.len())] };
    let t = if rng.below(3) == 0 { targets.iter().find(|x| x.rel.extension().is_some_and(|e| e == "ipt") && x.rel.to_string_lossy().contains("_AD")).unwrap_or(t) } else { t };
    let orig = std::fs::read(o.root.join(&t.rel)).unwrap();
    let lines = split_lines(&orig);
    let nl = lines.len().max(1);
    let join = |ls: &[Vec<u8>]| ls.concat();
    let file = t.rel.clone();
    let m = |what: String, kind: Kind| Mutation { deck, file: file.clone(), what, kind };
    let choice = if t.binary { [75, 80, 84, 89, 93][rng.below(5)] } else { rng.below(100) };
    match choice {
        // A value replaced (half the text mutations).
        0..=49 => {
            let k = rng.below(nl);
            let mut ls = lines.clone();
            let Some((s, e)) = (if rng.below(3) == 0 { some_token(&ls[k], &mut rng) } else { first_token(&ls[k]) }) else {
                return m(format!("line {} deleted (blank)", k + 1), Kind::Bytes(join(&[&lines[..k], &lines[k + 1..]].concat())));
            };
            let tok = String::from_utf8_lossy(&ls[k][s..e]).to_string();
            let new = if rng.below(3) == 0 { numeric_variant(&tok, &mut rng) } else { None }
                .unwrap_or_else(|| VALUES[rng.below(VALUES.len())].to_string());
            let mut line = ls[k][..s].to_vec();
            line.extend_from_slice(new.as_bytes());
            line.extend_from_slice(&ls[k][e..]);
            ls[k] = line;
            m(format!("line {}: {tok:?} -> {new:?}", k + 1), Kind::Bytes(join(&ls)))
        }
        50..=59 => {
            let k = rng.below(nl);
            let ls: Vec<Vec<u8>> = lines.iter().enumerate().filter(|(j, _)| *j != k).map(|(_, l)| l.clone()).collect();
            m(format!("line {} deleted", k + 1), Kind::Bytes(join(&ls)))
        }
        60..=67 => {
            let k = rng.below(nl);
            let mut ls = lines.clone();
            if k < ls.len() {
                ls.insert(k, ls[k].clone());
            }
            m(format!("line {} duplicated", k + 1), Kind::Bytes(join(&ls)))
        }
        68..=74 => {
            let k = rng.below(nl.saturating_sub(1).max(1));
            let mut ls = lines.clone();
            if k + 1 < ls.len() {
                ls.swap(k, k + 1);
            }
            m(format!("lines {} and {} swapped", k + 1, k + 2), Kind::Bytes(join(&ls)))
        }
        // Cut short.
        75..=79 => {
            let at = rng.below(orig.len().max(1));
            m(format!("cut to {at} of {} bytes", orig.len()), Kind::Bytes(orig[..at].to_vec()))
        }
        // A byte overwritten.
        80..=83 => {
            let mut b = orig.clone();
            let at = rng.below(b.len().max(1));
            let v = (rng.next() & 0xFF) as u8;
            if at < b.len() {
                b[at] = v;
            }
            m(format!("byte {at} set to 0x{v:02x}"), Kind::Bytes(b))
        }
        // Replaced by another file of the CertTest (a swapped file name).
        84..=88 => {
            let other = &o.all_files[rng.below(o.all_files.len())];
            m(format!("replaced by {}", other.display()), Kind::Bytes(std::fs::read(o.root.join(other)).unwrap()))
        }
        89..=92 => m("removed".into(), Kind::Missing),
        93..=94 => m("emptied".into(), Kind::Bytes(Vec::new())),
        // Line ends switched.
        _ => {
            let crlf = orig.windows(2).any(|w| w == b"\r\n");
            let b = if crlf {
                orig.iter().copied().filter(|&c| c != b'\r').collect()
            } else {
                let mut b = Vec::with_capacity(orig.len() + nl);
                for &c in &orig {
                    if c == b'\n' {
                        b.push(b'\r');
                    }
                    b.push(c);
                }
                b
            };
            m(if crlf { "CRLF -> LF".into() } else { "LF -> CRLF".into() }, Kind::Bytes(b))
        }
    }
}

/// Writes deck `m` into `dir` (created empty): every CertTest file a link to the original,
/// the mutated one rewritten. Returns the primary file.
pub fn materialize(o: &Originals, m: &Mutation, dir: &Path) -> PathBuf {
    let _ = std::fs::remove_dir_all(dir);
    for f in &o.all_files {
        let dst = dir.join(f);
        std::fs::create_dir_all(dst.parent().unwrap()).unwrap();
        if *f == m.file {
            if let Kind::Bytes(b) = &m.kind {
                std::fs::write(&dst, b).unwrap();
            }
        } else {
            link(&o.root.join(f), &dst);
        }
    }
    dir.join(format!("Test{:02}.fst", m.deck))
}

#[cfg(unix)]
fn link(src: &Path, dst: &Path) {
    std::os::unix::fs::symlink(src, dst).unwrap();
}

#[cfg(not(unix))]
fn link(src: &Path, dst: &Path) {
    std::fs::copy(src, dst).unwrap();
}

/// What `check` and the start of the run said about one deck.
#[derive(Debug, Clone)]
pub struct Verdict {
    /// `curvefast check`'s verdict: Ok, or the message.
    pub check: Result<(), String>,
    /// The run's first time step ([`curvefast::sim::driver::RunOptions::max_steps`] = 1).
    pub run: Result<(), String>,
    /// A panic message from either.
    pub panic: Option<String>,
    pub hung: bool,
    /// `prepare` alone accepted the deck (the start-up step refused it).
    pub prepare_ok: bool,
    pub seconds: f64,
}

fn catch<T>(f: impl FnOnce() -> curvefast::Result<T>) -> (Result<(), String>, Option<String>) {
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)) {
        Ok(Ok(_)) => (Ok(()), None),
        Ok(Err(e)) => (Err(e.to_string()), None),
        Err(p) => {
            let msg = p.downcast_ref::<String>().cloned().or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string())).unwrap_or_default();
            (Err(format!("panic: {msg}")), Some(msg))
        }
    }
}

/// Runs `check` and the start of the run on `fst` in a worker thread, bounded by
/// [`TIME_LIMIT`] for both together.
pub fn judge(fst: &Path) -> Verdict {
    let (tx, rx) = mpsc::channel();
    let fst = fst.to_path_buf();
    let start = Instant::now();
    std::thread::spawn(move || {
        let (prep, p0) = catch(|| curvefast::sim::prepare::prepare(&fst, None));
        let (check, p1) = catch(|| curvefast::sim::prepare::check(&fst, None));
        let out = fst.parent().unwrap().join("out");
        let opts = curvefast::sim::driver::RunOptions { out_dir: Some(out), max_steps: Some(1), ..Default::default() };
        let (run, p2) = catch(|| curvefast::sim::driver::run_deck(&fst, &opts));
        let _ = tx.send(Verdict { check, run, panic: p0.or(p1).or(p2), hung: false, prepare_ok: prep.is_ok(), seconds: 0.0 });
    });
    match rx.recv_timeout(TIME_LIMIT) {
        Ok(mut v) => {
            v.seconds = start.elapsed().as_secs_f64();
            v
        }
        Err(_) => Verdict { check: Err("timed out".into()), run: Err("timed out".into()), panic: None, hung: true, prepare_ok: false, seconds: TIME_LIMIT.as_secs_f64() },
    }
}

/// Whether a refusal names a file and a line, or a file and an input variable.
pub fn names_input(o: &Originals, msg: &str) -> bool {
    let lower = msg.to_ascii_lowercase();
    let mut names_file = false;
    let mut with_line = false;
    for f in &o.all_files {
        let base = f.file_name().unwrap().to_string_lossy().to_ascii_lowercase();
        let mut from = 0;
        while let Some(k) = lower[from..].find(&base) {
            names_file = true;
            let after = &lower[from + k + base.len()..];
            if after.starts_with(':') && after[1..].starts_with(|c: char| c.is_ascii_digit()) {
                with_line = true;
            }
            from += k + base.len();
        }
    }
    if lower.contains(" line ") && lower.split(" line ").skip(1).any(|s| s.starts_with(|c: char| c.is_ascii_digit())) {
        with_line = true;
    }
    let names_variable = msg
        .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .any(|w| o.variables.contains(w));
    names_file && (with_line || names_variable)
}

/// Counts over a corpus run.
#[derive(Debug, Default)]
pub struct Tally {
    pub decks: usize,
    pub accepted: usize,
    pub refused: usize,
    /// Refused by the start-up step after `prepare` accepted.
    pub refused_at_start_up: usize,
    pub disagreements: Vec<String>,
    pub panics: Vec<String>,
    pub hangs: Vec<String>,
    pub unnamed: Vec<String>,
    pub slowest: f64,
}

impl Tally {
    pub fn add(&mut self, o: &Originals, i: u64, m: &Mutation, v: &Verdict) {
        let id = format!("deck {i} (Test{:02}, {}: {})", m.deck, m.file.display(), m.what);
        self.decks += 1;
        self.slowest = self.slowest.max(v.seconds);
        if v.hung {
            self.hangs.push(id);
            return;
        }
        if let Some(p) = &v.panic {
            self.panics.push(format!("{id}: {p}"));
        }
        match (&v.check, &v.run) {
            (Ok(()), Ok(())) => self.accepted += 1,
            (Err(e), Err(_)) => {
                self.refused += 1;
                if v.prepare_ok {
                    self.refused_at_start_up += 1;
                }
                if !names_input(o, e) {
                    self.unnamed.push(format!("{id}: {e}"));
                }
            }
            (c, r) => self.disagreements.push(format!("{id}: check {c:?}, run {r:?}")),
        }
    }

    pub fn report(&self) -> String {
        let list = |name: &str, v: &[String]| {
            let mut s = format!("{name}: {}\n", v.len());
            for x in v.iter().take(40) {
                s.push_str(&format!("  {x}\n"));
            }
            s
        };
        format!(
            "{} decks: {} accepted, {} refused ({} of them by the start-up step after prepare accepted); slowest {:.2} s\n{}{}{}{}",
            self.decks,
            self.accepted,
            self.refused,
            self.refused_at_start_up,
            self.slowest,
            list("disagreements between check and the run's start", &self.disagreements),
            list("panics", &self.panics),
            list("hangs past 10 s", &self.hangs),
            list("refusals without a file and line or input name", &self.unnamed),
        )
    }
}
