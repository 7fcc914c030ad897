//! The mutated-deck corpus (`tests/corpus/`): on every deck, `curvefast check` accepts exactly
//! when the run starts (prepare and the first time step), nothing panics, nothing takes past
//! 10 s, and every refusal names a file and line, or a file and the input variable.
//!
//! CI runs the first 240 decks. The full corpus (the README's figures):
//!
//!     CURVEFAST_CORPUS_DECKS=5100 cargo test --release --test deck_corpus -- --nocapture
//!
//! `CURVEFAST_CORPUS_FIRST` starts elsewhere, `CURVEFAST_CORPUS_JOBS` (default 2) sets the
//! worker threads, `CURVEFAST_CORPUS_KEEP=1` keeps the folders of failing decks.

mod corpus;

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

use corpus::{judge, materialize, mutation, Originals, Tally};

fn env_u64(name: &str, default: u64) -> u64 {
    std::env::var(name).ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

#[test]
fn check_agrees_with_the_run_on_mutated_decks() {
    let o = Originals::load();
    let first = env_u64("CURVEFAST_CORPUS_FIRST", 0);
    let count = env_u64("CURVEFAST_CORPUS_DECKS", 240);
    let jobs = env_u64("CURVEFAST_CORPUS_JOBS", 2).max(1);
    let keep = std::env::var("CURVEFAST_CORPUS_KEEP").is_ok_and(|v| v == "1");
    let base = std::env::temp_dir().join(format!("curvefast-corpus-{}", std::process::id()));
    let next = AtomicU64::new(first);
    let tally = Mutex::new(Tally::default());
    std::thread::scope(|s| {
        for _ in 0..jobs {
            let (o, next, tally, base) = (&o, &next, &tally, &base);
            s.spawn(move || loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                if i >= first + count {
                    break;
                }
                let m = mutation(o, i);
                let dir = base.join(format!("deck{i}"));
                let fst = materialize(o, &m, &dir);
                let v = judge(&fst);
                let mut t = tally.lock().unwrap();
                let bad = t.disagreements.len() + t.panics.len() + t.hangs.len() + t.unnamed.len();
                t.add(o, i, &m, &v);
                let failed = t.disagreements.len() + t.panics.len() + t.hangs.len() + t.unnamed.len() > bad;
                drop(t);
                if !(keep && failed) && !v.hung {
                    let _ = std::fs::remove_dir_all(&dir);
                }
            });
        }
    });
    let t = tally.into_inner().unwrap();
    let report = t.report();
    println!("{report}");
    if !keep {
        let _ = std::fs::remove_dir_all(&base);
    }
    assert!(t.disagreements.is_empty() && t.panics.is_empty() && t.hangs.is_empty() && t.unnamed.is_empty(), "{report}");
    // The corpus exercises both verdicts.
    assert!(t.accepted > 0 && t.refused > 0, "{report}");
}
