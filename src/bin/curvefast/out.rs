//! Standard output of the commands, written fallibly. A reader that goes away
//! (`curvefast regress | head`) is the ordinary end of the output: the program then ends
//! quietly with status 0, as `head`'s writers expect; any other write error ends it with a
//! message and status 1. (Rust ignores SIGPIPE, so `println!` would panic on EPIPE instead.)

use std::io::{ErrorKind, Write};

/// Writes `args` to stdout (the `out!` and `outln!` macros).
pub fn write(args: std::fmt::Arguments<'_>) {
    let mut stdout = std::io::stdout().lock();
    if let Err(e) = stdout.write_fmt(args) {
        if e.kind() == ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: writing to standard output: {e}");
        std::process::exit(1);
    }
}

/// `print!` through [`write`].
macro_rules! out {
    ($($arg:tt)*) => { $crate::out::write(format_args!($($arg)*)) };
}

/// `println!` through [`write`].
macro_rules! outln {
    () => { $crate::out::write(format_args!("\n")) };
    ($($arg:tt)*) => { $crate::out::write(format_args!("{}\n", format_args!($($arg)*))) };
}
