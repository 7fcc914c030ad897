//! Batch-use safety (issue 12): overlapping runs, closed pipes, signals, write errors, torn
//! rows, input size limits, and the scoreboard's tolerance rule. Each test spawns the
//! `curvefast` binary on a scratch copy of a short CertTest deck.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use curvefast::output::out_file::OutFile;

const BIN: &str = env!("CARGO_BIN_EXE_curvefast");

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn certtest() -> PathBuf {
    root().join("legacy_inputs/fast-v7.00.01a-certtest")
}

/// A fresh scratch copy of the CertTest decks.
fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("curvefast-hardio-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    curvefast::input::paths::copy_tree(&certtest(), &d).unwrap();
    d
}

/// Every line after the units line is a whole row: CRLF-terminated, one number per channel.
fn assert_whole_rows(path: &Path) -> usize {
    let bytes = std::fs::read(path).unwrap();
    assert!(!bytes.contains(&0), "{} holds NUL bytes (two runs mixed)", path.display());
    assert!(bytes.ends_with(b"\r\n"), "{} ends in a torn row", path.display());
    let f = OutFile::from_bytes(path, &bytes).unwrap_or_else(|e| panic!("{e}"));
    assert!(f.time().windows(2).all(|w| w[1] > w[0]), "{}: time not increasing (mixed runs)", path.display());
    f.rows()
}

#[test]
fn two_overlapping_runs_never_mix_one_out() {
    let d = scratch("overlap");
    let deck = d.join("Test10.fst");
    let expected = OutFile::read(&root().join("regression/fast-v7.00.01a/Test10.out")).unwrap().rows();
    for round in 0..3 {
        let spawn = || Command::new(BIN).arg(&deck).env("RUST_LOG", "warn").stdout(Stdio::null()).stderr(Stdio::piped()).spawn().unwrap();
        let (a, b) = (spawn(), spawn());
        let (a, b) = (a.wait_with_output().unwrap(), b.wait_with_output().unwrap());
        let ok = [a.status.success(), b.status.success()];
        assert!(ok[0] || ok[1], "round {round}: neither run finished");
        for o in [&a, &b].iter().filter(|o| !o.status.success()) {
            let e = String::from_utf8_lossy(&o.stderr);
            assert!(e.contains("Test10.out") && e.contains("another run") && e.contains("pid "), "round {round}: {e}");
        }
        assert_eq!(assert_whole_rows(&d.join("Test10.out")), expected, "round {round}");
        assert!(!d.join("Test10.lock").exists() && !d.join("Test10.out.partial").exists());
    }
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn a_closed_stdout_pipe_ends_quietly() {
    let out = root().join("regression/fast-v7.00.01a/Test13.out");
    for args in [vec!["crunch", "--json"], vec!["crunch"], vec!["compare"]] {
        let mut child = Command::new(BIN).args(&args).arg(&out).arg(&out).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap();
        drop(child.stdout.take());
        let o = child.wait_with_output().unwrap();
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(!e.contains("panicked"), "{args:?}: {e}");
        assert_eq!(o.status.code(), Some(0), "{args:?}: {e}");
    }
}

#[test]
fn sigterm_stops_a_run_with_a_message_and_whole_rows() {
    let d = scratch("sigterm");
    let deck = d.join("Test15.fst");
    let child = Command::new(BIN).arg(&deck).env("RUST_LOG", "warn").stdout(Stdio::null()).stderr(Stdio::piped()).spawn().unwrap();
    let partial = d.join("Test15.out.partial");
    let t0 = Instant::now();
    // Wait for some rows (the header is about 600 bytes).
    while std::fs::metadata(&partial).map_or(true, |m| m.len() < 3000) {
        assert!(t0.elapsed() < Duration::from_secs(60), "no rows appeared");
        std::thread::sleep(Duration::from_millis(20));
    }
    let st = Command::new("kill").arg("-TERM").arg(child.id().to_string()).status().unwrap();
    assert!(st.success());
    let o = child.wait_with_output().unwrap();
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(143), "{e}");
    assert!(e.contains("interrupted by SIGTERM") && e.contains("rows kept in") && e.contains("t = "), "{e}");
    let rows = assert_whole_rows(&d.join("Test15.out"));
    assert!(rows > 0 && e.contains(&format!("{rows} rows kept")), "{rows} rows; {e}");
    assert!(!partial.exists() && !d.join("Test15.lock").exists());
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn a_file_size_limit_leaves_only_whole_rows() {
    let d = scratch("fsize");
    let deck = d.join("Test10.fst");
    // ulimit -f counts 1024-byte blocks: 20 KiB stops Test10's 49 KB .out part-way.
    let o = Command::new("bash").arg("-c").arg(format!("ulimit -f 20; exec {BIN} {}", deck.display())).env("RUST_LOG", "warn").output().unwrap();
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{e}");
    assert!(e.contains("Test10.out") && e.contains("the row at t = ") && e.contains("kept whole"), "{e}");
    let rows = assert_whole_rows(&d.join("Test10.out"));
    assert!(rows > 10, "{rows}");
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn crunch_warns_on_a_torn_last_row_and_works() {
    let d = std::env::temp_dir().join(format!("curvefast-hardio-torn-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    let mut bytes = std::fs::read(root().join("regression/fast-v7.00.01a/Test10.out")).unwrap();
    let n = bytes.len();
    bytes.truncate(n - 40);
    let torn = d.join("torn.out");
    std::fs::write(&torn, &bytes).unwrap();
    let lines = bytes.split(|&b| b == b'\n').count();
    let o = Command::new(BIN).arg("crunch").arg(&torn).output().unwrap();
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{e}");
    assert!(e.contains(&format!("torn.out:{lines}")) && e.contains("last row is incomplete"), "{e}");
    std::fs::remove_dir_all(&d).ok();
}

/// A copy of Test10 whose TwrFile names `tower`.
fn deck_with_tower(d: &Path, tower: &Path) -> PathBuf {
    let text = std::fs::read_to_string(d.join("Test10.fst")).unwrap();
    let text = text.replace("\"UAE_Ames_Tower.dat\"    TwrFile", &format!("\"{}\"    TwrFile", tower.display()));
    let deck = d.join("Tower.fst");
    std::fs::write(&deck, text).unwrap();
    deck
}

#[test]
fn dev_zero_and_a_huge_sparse_file_are_refused_as_input() {
    let d = scratch("limits");
    let check = |deck: &Path| {
        let t0 = Instant::now();
        let o = Command::new(BIN).arg("check").arg(deck).output().unwrap();
        assert!(t0.elapsed() < Duration::from_secs(20));
        assert!(!o.status.success());
        String::from_utf8_lossy(&o.stderr).to_string()
    };
    let e = check(&deck_with_tower(&d, Path::new("/dev/zero")));
    assert!(e.contains("/dev/zero") && e.contains("not a regular file"), "{e}");
    let sparse = d.join("huge_tower.dat");
    std::fs::File::create(&sparse).unwrap().set_len(10 << 30).unwrap();
    let e = check(&deck_with_tower(&d, &sparse));
    assert!(e.contains("huge_tower.dat") && e.contains("10.0 GiB") && e.contains("256.0 MiB"), "{e}");
    std::fs::remove_dir_all(&d).ok();
}

/// A project root for `regress --root`: the decks, Test08's reference (edited by `edit`) and
/// a classification.
fn regress_root(name: &str, edit: impl Fn(&mut OutFile), classification: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("curvefast-hardio-regress-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    curvefast::input::paths::copy_tree(&certtest(), &d.join("legacy_inputs/fast-v7.00.01a-certtest")).unwrap();
    let refs = d.join("regression/fast-v7.00.01a");
    std::fs::create_dir_all(&refs).unwrap();
    let mut r = OutFile::read(&root().join("regression/fast-v7.00.01a/Test08.out")).unwrap();
    edit(&mut r);
    // Tab-separated, four significant digits, as FAST writes it.
    let mut text = String::from("\n\n Test08 edited\n\n");
    text.push_str(&r.names.join("\t"));
    text.push('\n');
    text.push_str(&r.units.join("\t"));
    text.push('\n');
    for i in 0..r.rows() {
        let row: Vec<String> = r.columns.iter().map(|c| format!("{:.6E}", c[i])).collect();
        text.push_str(&row.join("\t"));
        text.push('\n');
    }
    std::fs::write(refs.join("Test08.out"), text).unwrap();
    std::fs::write(d.join("regression/chaotic-channels.tsv"), classification).unwrap();
    d
}

/// Adds `frac` of the channel's range to every sample of channel `name`.
fn shift(name: &'static str, frac: f64) -> impl Fn(&mut OutFile) {
    move |r: &mut OutFile| {
        let i = r.names.iter().position(|n| n == name).unwrap();
        let c = &mut r.columns[i];
        let range = c.iter().cloned().fold(f64::MIN, f64::max) - c.iter().cloned().fold(f64::MAX, f64::min);
        c.iter_mut().for_each(|v| *v += frac * range);
    }
}

fn regress(root: &Path) -> (Option<i32>, String, String) {
    let o = Command::new(BIN).args(["regress", "--tests", "08", "--root"]).arg(root).env("RUST_LOG", "warn").output().unwrap();
    (o.status.code(), String::from_utf8_lossy(&o.stdout).to_string(), String::from_utf8_lossy(&o.stderr).to_string())
}

#[test]
fn regress_holds_only_listed_chaotic_channels_of_07_09_to_the_looser_rule() {
    let stored = std::fs::read_to_string(root().join("regression/chaotic-channels.tsv")).unwrap();
    assert!(stored.contains("# written by: curvefast regress --ensemble"), "provenance missing");
    assert!(stored.lines().any(|l| l.starts_with("Test08\tYawBrRAyp\t")));

    // Test08 as it stands: YawBrRAyp (1.07% RMS) passes only with the classification.
    let d = regress_root("stored", |_| {}, &stored);
    let (code, out, err) = regress(&d);
    assert_eq!(code, Some(0), "{out}{err}");
    assert!(out.contains("2% RMS / 10% max (chaotic): ") && out.contains("YawBrRAyp"), "{out}");
    let (code, out, _) = regress(&regress_root("empty", |_| {}, "# no chaotic channels\n"));
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains("beyond tolerance: YawBrRAyp"), "{out}");

    // A non-chaotic channel 1.5% off (RMS) fails even though listed channels are loosened.
    let (code, out, _) = regress(&regress_root("rotspeed", shift("RootFyb1", 0.015), &stored));
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains("beyond tolerance: RootFyb1"), "{out}");
    // The same shift on a listed channel passes; twice the looser tolerance fails.
    let (code, out, _) = regress(&regress_root("listed", shift("Spn1ALxb1", 0.015), &stored));
    assert_eq!(code, Some(0), "{out}");
    let (code, out, _) = regress(&regress_root("listed2", shift("Spn1ALxb1", 0.03), &stored));
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains("beyond tolerance: Spn1ALxb1"), "{out}");

    // A classification may not loosen another deck.
    let (code, _, err) = regress(&regress_root("other", |_| {}, &format!("{stored}Test13\tRotSpeed\t1e-2\t5e-2\t-\n")));
    assert_eq!(code, Some(2));
    assert!(err.contains("chaotic-channels.tsv:") && err.contains("Tests 07-09"), "{err}");
    for name in ["stored", "empty", "rotspeed", "listed", "listed2", "other"] {
        std::fs::remove_dir_all(std::env::temp_dir().join(format!("curvefast-hardio-regress-{name}-{}", std::process::id()))).ok();
    }
}

#[test]
fn help_shows_the_deck_usage() {
    let o = Command::new(BIN).arg("--help").output().unwrap();
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(s.contains("Usage: curvefast DECK.fst"), "{s}");
}
