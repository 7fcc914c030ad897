//! `curvefem FILE`: finite-element modes of rotating, tapered, twisted, curved blades.

use std::process::ExitCode;

fn main() -> ExitCode {
    eprintln!("curvefem: not available yet");
    ExitCode::from(2)
}
