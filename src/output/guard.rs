//! Output-file safety for runs: one run per output root at a time, and files that appear
//! under their final names only when written.
//!
//! * [`RunLock`]: an exclusive advisory lock (`File::try_lock`) on `ROOT.lock` beside the
//!   outputs, held for the whole run. A second run of the same output root fails at once,
//!   naming the file and the run that holds it (pid, deck, start time, written in the lock
//!   file). The lock file is removed at the end; the lock itself dies with the process, so a
//!   killed run leaves at most a stale, unlocked file that the next run takes over.
//! * [`Staged`]: each output (`.out`, `.opt`, `.elm`, `.fsm`) is written to `NAME.partial`
//!   beside the final name (readable while the run goes, e.g. with `tail -f`) and renamed into
//!   place when the run ends, also when it stops early (divergence, signal, write error), so
//!   that the final name holds one run's output or the previous file, never a mix. A run that
//!   dies without ending (SIGKILL, power loss, a panic) leaves `NAME.partial`.
//!
//! Both together: the lock keeps two runs out of one `.partial`, the rename keeps a reader of
//! the final name from ever seeing a half-written file.

use std::fs::{File, OpenOptions};
use std::io::{Read, Seek, Write};
use std::path::{Path, PathBuf};

use crate::error::Error;

/// The lock of one output root (`dir/Test08` for `dir/Test08.out`, `.opt`, ...).
#[derive(Debug)]
pub struct RunLock {
    path: PathBuf,
    file: File,
}

/// Same file (device and inode) on unix; elsewhere always true.
fn same_file(a: &File, path: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        match (a.metadata(), std::fs::metadata(path)) {
            (Ok(x), Ok(y)) => x.dev() == y.dev() && x.ino() == y.ino(),
            _ => false,
        }
    }
    #[cfg(not(unix))]
    {
        let _ = (a, path);
        true
    }
}

/// The holder's stamp. It writes it just after taking the lock, so a run that meets the
/// lock in that instant waits briefly for it rather than naming an unknown process.
fn read_holder(file: &mut File) -> String {
    let mut holder = String::new();
    for _ in 0..50 {
        holder.clear();
        let _ = file.rewind().and_then(|_| file.read_to_string(&mut holder));
        if holder.ends_with('\n') {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    holder
}

impl RunLock {
    /// Takes the lock of `root` for a run of `deck`, or fails at once if another run holds it.
    pub fn acquire(root: &Path, deck: &Path) -> crate::Result<RunLock> {
        let path = root.with_extension("lock");
        // A lock file removed by the run that held it between our open and our lock is
        // stale: open again until the locked file is the one at the path.
        for _ in 0..10 {
            let mut file = OpenOptions::new().read(true).write(true).create(true).truncate(false).open(&path).map_err(|e| Error::io(&path, e))?;
            match file.try_lock() {
                Ok(()) => {}
                Err(std::fs::TryLockError::WouldBlock) => {
                    let holder = read_holder(&mut file);
                    let holder = holder.trim();
                    let msg = format!(
                        "is being written by another run ({}); two runs of one output name at once would mix their rows. Wait for it, or write elsewhere with --out-dir (lock: {})",
                        if holder.is_empty() { "unknown process" } else { holder },
                        path.display()
                    );
                    return Err(Error::io(&root.with_extension("out"), std::io::Error::new(std::io::ErrorKind::WouldBlock, msg)));
                }
                Err(std::fs::TryLockError::Error(e)) => return Err(Error::io(&path, e)),
            }
            if !same_file(&file, &path) {
                continue;
            }
            let stamp = format!(
                "pid {}, deck {}, started {}\n",
                std::process::id(),
                deck.display(),
                chrono::Local::now().format("%Y-%m-%d %H:%M:%S")
            );
            file.set_len(0).and_then(|_| file.rewind()).and_then(|_| file.write_all(stamp.as_bytes())).and_then(|_| file.flush()).map_err(|e| Error::io(&path, e))?;
            return Ok(RunLock { path, file });
        }
        Err(Error::Unsupported(format!("{}: could not take the run lock (the file keeps being replaced)", path.display())))
    }

    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for RunLock {
    fn drop(&mut self) {
        // Remove the file while still holding the lock; a run waiting on the old file then
        // sees it is no longer the one at the path and opens a fresh one.
        if same_file(&self.file, &self.path) {
            let _ = std::fs::remove_file(&self.path);
        }
        let _ = self.file.unlock();
    }
}

/// An output file written under `NAME.partial` and renamed to `NAME` by [`Staged::commit`].
#[derive(Debug)]
pub struct Staged {
    final_path: PathBuf,
    partial: PathBuf,
    committed: bool,
}

impl Staged {
    pub fn new(final_path: &Path) -> Staged {
        let mut name = final_path.file_name().map(|s| s.to_os_string()).unwrap_or_default();
        name.push(".partial");
        Staged { final_path: final_path.to_path_buf(), partial: final_path.with_file_name(name), committed: false }
    }

    /// Where the file is written during the run.
    pub fn partial(&self) -> &Path {
        &self.partial
    }

    pub fn final_path(&self) -> &Path {
        &self.final_path
    }

    /// Renames the partial file into place (flush and close it first).
    pub fn commit(mut self) -> crate::Result<PathBuf> {
        self.committed = true;
        std::fs::rename(&self.partial, &self.final_path).map_err(|e| Error::io(&self.final_path, e))?;
        Ok(self.final_path.clone())
    }
}

impl Drop for Staged {
    /// A run that ends with an error before committing (an input refused after the `.fsm` was
    /// written) still puts what it wrote in place, as FAST leaves it; a panicking one keeps
    /// the partial file under its own name and says so.
    fn drop(&mut self) {
        if self.committed || !self.partial.exists() {
            return;
        }
        if std::thread::panicking() || std::fs::rename(&self.partial, &self.final_path).is_err() {
            log::warn!("{} was not finished: what was written is kept in {}", self.final_path.display(), self.partial.display());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("curvefast-guard-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn second_lock_fails_naming_the_holder_and_lock_file_goes_at_the_end() {
        let d = dir("lock");
        let root = d.join("Test08");
        let first = RunLock::acquire(&root, Path::new("Test08.fst")).unwrap();
        let e = RunLock::acquire(&root, Path::new("Test08.fst")).unwrap_err().to_string();
        assert!(e.contains("Test08.out") && e.contains(&format!("pid {}", std::process::id())) && e.contains("another run"), "{e}");
        drop(first);
        assert!(!root.with_extension("lock").exists());
        let again = RunLock::acquire(&root, Path::new("Test08.fst")).unwrap();
        drop(again);
        std::fs::remove_dir_all(&d).ok();
    }

    #[test]
    fn staged_file_appears_under_its_name_only_on_commit() {
        let d = dir("staged");
        let fin = d.join("a.out");
        std::fs::write(&fin, "old").unwrap();
        let s = Staged::new(&fin);
        assert_eq!(s.partial(), d.join("a.out.partial"));
        std::fs::write(s.partial(), "new").unwrap();
        assert_eq!(std::fs::read_to_string(&fin).unwrap(), "old");
        s.commit().unwrap();
        assert_eq!(std::fs::read_to_string(&fin).unwrap(), "new");
        assert!(!d.join("a.out.partial").exists());
        std::fs::remove_dir_all(&d).ok();
    }
}
