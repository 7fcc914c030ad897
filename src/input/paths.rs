//! File names as FAST v7 resolves them.
//!
//! A name in a deck is relative to the directory of the file that names it (absolute names
//! stand as they are). Windows decks use back slashes and do not care about case, so back
//! slashes are read as separators and, where the exact name does not exist, each path
//! component is matched case-insensitively (and the substitution logged).

use std::path::{Component, Path, PathBuf};

use crate::error::InputError;

/// Turns a name as written in a deck into a path: back slashes become separators.
pub fn normalise(name: &str) -> PathBuf {
    let s = name.trim().replace('\\', "/");
    PathBuf::from(s)
}

/// The path `name` refers to when written in `referrer` (before any case matching).
pub fn joined(referrer: &Path, name: &str) -> PathBuf {
    let p = normalise(name);
    if p.is_absolute() {
        p
    } else {
        referrer.parent().unwrap_or(Path::new("")).join(p)
    }
}

/// Finds an existing file for `path`, exactly or by case-insensitive match of each component.
pub fn find_existing(path: &Path) -> Option<PathBuf> {
    if path.exists() {
        return Some(path.to_path_buf());
    }
    let mut cur = PathBuf::new();
    for comp in path.components() {
        match comp {
            Component::Normal(part) => {
                let exact = cur.join(part);
                if exact.exists() {
                    cur = exact;
                    continue;
                }
                let dir = if cur.as_os_str().is_empty() { Path::new(".") } else { cur.as_path() };
                let want = part.to_string_lossy().to_lowercase();
                let found = std::fs::read_dir(dir).ok()?.filter_map(|e| e.ok()).find(|e| {
                    e.file_name().to_string_lossy().to_lowercase() == want
                })?;
                cur = cur.join(found.file_name());
            }
            other => cur.push(other.as_os_str()),
        }
    }
    cur.exists().then_some(cur)
}

/// The drive letter of an absolute Windows name such as `L:\\Projects\\wind.wnd`, if it is one.
pub fn windows_drive(name: &str) -> Option<char> {
    let b = name.trim().as_bytes();
    (b.len() >= 3 && b[0].is_ascii_alphabetic() && b[1] == b':' && (b[2] == b'\\' || b[2] == b'/')).then(|| b[0] as char)
}

/// What to say of a name on a Windows drive that is not here (decks written on Windows often
/// name files on the author's drives, e.g. the NREL 5 MW deck's WindFile on drive L:).
pub fn drive_message(drive: char) -> String {
    format!(
        "names a file on drive {drive}: (an absolute Windows path from the machine the deck was written on), \
         which is not on this machine; write the path of a wind file you have on this line \
         (a relative name is taken from this file's folder)"
    )
}

/// Resolves a file name read from `referrer` at `line` for `variable`. A file that exists
/// under no spelling is an error naming it and the line that named it.
pub fn resolve(referrer: &Path, line: usize, variable: &str, name: &str) -> Result<PathBuf, InputError> {
    let wanted = joined(referrer, name);
    match find_existing(&wanted) {
        Some(p) => {
            if p != wanted {
                log::info!(
                    "{}:{line}: {variable} \"{name}\" found as {} (case-insensitive match)",
                    referrer.display(),
                    p.display()
                );
            }
            Ok(p)
        }
        None => Err(InputError::invalid(
            referrer,
            Some(line),
            variable,
            match windows_drive(name) {
                Some(d) => format!("\"{name}\" {}", drive_message(d)),
                None => format!("names file \"{name}\", which does not exist (looked for {})", wanted.display()),
            },
        )),
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn windows_drive_names() {
        assert_eq!(super::windows_drive(r"L:\Projects T-V\AR3_s3.wnd"), Some('L'));
        assert_eq!(super::windows_drive("c:/wind/x.hh"), Some('c'));
        assert_eq!(super::windows_drive(r"Wind\x.hh"), None);
        assert_eq!(super::windows_drive("L:x"), None);
    }

    use super::*;

    #[test]
    fn backslashes_and_case() {
        let dir = std::env::temp_dir().join(format!("cf_paths_{}", std::process::id()));
        std::fs::create_dir_all(dir.join("AeroData/AOC")).unwrap();
        std::fs::write(dir.join("AeroData/AOC/S812_15.DAT"), "x").unwrap();
        let deck = dir.join("Test06_AD.ipt");
        let p = resolve(&deck, 20, "FoilNm", "AeroData\\AOC\\s812_15.dat").unwrap();
        assert_eq!(p, dir.join("AeroData/AOC/S812_15.DAT"));
        let e = resolve(&deck, 21, "FoilNm", "AeroData\\AOC\\nothere.dat").unwrap_err();
        assert!(e.to_string().contains("Test06_AD.ipt:21: FoilNm names file \"AeroData\\AOC\\nothere.dat\""), "{e}");
        std::fs::remove_dir_all(&dir).ok();
    }
}

/// Copies the folder `from` with everything below it into `to` (created as needed): how the
/// scoreboard, benchmarks and tests run a deck in a scratch copy so that no run writes into
/// the source tree.
pub fn copy_tree(from: &Path, to: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(to)?;
    for e in std::fs::read_dir(from)? {
        let e = e?;
        let dest = to.join(e.file_name());
        if e.file_type()?.is_dir() {
            copy_tree(&e.path(), &dest)?;
        } else {
            std::fs::copy(e.path(), dest)?;
        }
    }
    Ok(())
}
