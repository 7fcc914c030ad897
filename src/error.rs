//! Error types shared by every module.
//!
//! Input errors always carry the file, the 1-based line, the variable FAST expects there and
//! what was found, so that a user can go straight to the offending line of a legacy deck.

use std::fmt;
use std::path::{Path, PathBuf};

/// An error in an input file: `file:line: variable <message>`.
#[derive(Debug, Clone, PartialEq)]
pub struct InputError {
    /// The file as the user (or the file that named it) spelled it.
    pub file: PathBuf,
    /// 1-based line number, `None` for whole-file problems (empty file, unreadable file).
    pub line: Option<usize>,
    /// The FAST variable name expected at that line (e.g. `DT`, `BldNodes`, `OutList`).
    pub variable: String,
    /// What is wrong, already phrased for the user (e.g. `(real) expected, found "abc"`).
    pub message: String,
}

impl InputError {
    /// `variable (what) expected, found "found"`.
    pub fn expected(
        file: &Path,
        line: Option<usize>,
        variable: &str,
        what: &str,
        found: &str,
    ) -> Self {
        InputError {
            file: file.to_path_buf(),
            line,
            variable: variable.to_string(),
            message: format!("({what}) expected, found {}", quote_found(found)),
        }
    }

    /// Any other problem with the value of `variable` (range checks, consistency checks, ...).
    pub fn invalid(file: &Path, line: Option<usize>, variable: &str, message: impl Into<String>) -> Self {
        InputError {
            file: file.to_path_buf(),
            line,
            variable: variable.to_string(),
            message: message.into(),
        }
    }
}

/// Shows what was found in the way the messages quote it; an empty find reads "end of file".
fn quote_found(found: &str) -> String {
    if found.is_empty() {
        "an empty line".to_string()
    } else {
        format!("\"{}\"", truncate_for_message(found, 60))
    }
}

/// Shortens long finds (binary garbage, whole lines) so that messages stay one line.
pub fn truncate_for_message(s: &str, max: usize) -> String {
    let clean: String = s
        .chars()
        .map(|c| if c.is_control() { '?' } else { c })
        .collect();
    if clean.chars().count() <= max {
        clean
    } else {
        let mut t: String = clean.chars().take(max).collect();
        t.push_str("...");
        t
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let name = self.file.display();
        match self.line {
            Some(l) => write!(f, "{name}:{l}: {} {}", self.variable, self.message),
            None => write!(f, "{name}: {} {}", self.variable, self.message),
        }
    }
}

impl std::error::Error for InputError {}

/// A simulation that cannot go on: the time, the degree of freedom (or subsystem) and why.
#[derive(Debug, Clone, PartialEq)]
pub struct SimError {
    pub time: f64,
    pub dof: String,
    pub reason: String,
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "simulation stopped at t = {:.4} s in {}: {}", self.time, self.dof, self.reason)
    }
}

impl std::error::Error for SimError {}

/// The crate-wide error.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error("{0}")]
    Input(#[from] InputError),
    #[error("{0}")]
    Sim(#[from] SimError),
    /// A feature the deck asks for that this program does not provide (yet).
    #[error("not supported: {0}")]
    Unsupported(String),
    /// Inputs that are each valid but do not fit together (FAST's consistency checks of Coeff and
    /// AD_Init): the message names the inputs and, where known, their files and lines.
    #[error("{0}")]
    Inconsistent(String),
    #[error("{path}: {source}")]
    Io { path: PathBuf, source: std::io::Error },
}

impl Error {
    pub fn io(path: &Path, source: std::io::Error) -> Self {
        Error::Io { path: path.to_path_buf(), source }
    }
}

pub type Result<T, E = Error> = std::result::Result<T, E>;
