//! The shared data folder (`shared/`): decks, controllers and reference outputs that this
//! repository may not hold (fetched files). The tests, `curvefast regress` and the NREL 5 MW
//! cases find it the one way given here; where it is absent they say so and skip.

use std::path::{Path, PathBuf};

/// The environment variable naming the shared folder explicitly.
pub const ENV: &str = "CURVEFAST_SHARED";

/// The folders where `shared/` is looked for, in order: `$CURVEFAST_SHARED`, `shared` beside
/// the project folder `root` (CI's copy at `../shared` relative to the clone), and
/// `/work/shared` (the development machine's).
pub fn candidates(root: &Path) -> Vec<PathBuf> {
    let mut v = Vec::new();
    if let Some(s) = std::env::var_os(ENV) {
        v.push(PathBuf::from(s));
    }
    if let Some(parent) = root.parent() {
        v.push(parent.join("shared"));
    }
    v.push(PathBuf::from("/work/shared"));
    v.dedup();
    v
}

/// `rel` (a file or folder below `shared/`) in each candidate folder, in order: where it is
/// looked for, for messages that say where it was not found.
pub fn looked_for(root: &Path, rel: &str) -> Vec<PathBuf> {
    candidates(root).into_iter().map(|d| d.join(rel)).collect()
}

/// `rel` in the first candidate folder that holds it.
pub fn find(root: &Path, rel: &str) -> Option<PathBuf> {
    looked_for(root, rel).into_iter().find(|p| p.exists())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn candidates_end_with_the_machine_folder_and_find_needs_the_entry() {
        let root = Path::new("/nowhere/clone");
        let c = candidates(root);
        assert!(c.contains(&PathBuf::from("/nowhere/shared")), "{c:?}");
        assert_eq!(c.last(), Some(&PathBuf::from("/work/shared")));
        assert_eq!(find(root, "no/such/entry/anywhere"), None);
        let l = looked_for(root, "a/b");
        assert!(l.iter().all(|p| p.ends_with("a/b")) && l.len() == c.len());
    }
}
