//! The channel catalogue against FAST v7's own outputs: for every CertTest deck, the OutList
//! resolved with the deck's configuration must give exactly the channel-name and units lines
//! of FAST's reference `.out` header.

use std::path::{Path, PathBuf};

use curvefast::input::fst::PrimaryFile;
use curvefast::input::grammar::SourceFile;
use curvefast::channels::{resolve, Channel, OutChannelSpec};
use curvefast::input::deck::resolve_primary;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The deck's OutList and what ChckOutLst tests, from the FAST primary-file reader (no
/// CertTest deck uses the undocumented hydrodynamics, so CompHydro is false).
fn deck_outlist(deck: &Path) -> (OutChannelSpec, Vec<(String, usize)>) {
    let p = PrimaryFile::read(deck).unwrap_or_else(|e| panic!("{e}"));
    let spec = OutChannelSpec {
        NumBl: p.NumBl,
        NBlGages: p.NBlGages,
        NTwGages: p.NTwGages,
        CompAero: p.CompAero,
        CompHydro: false,
        ..OutChannelSpec::default()
    };
    (spec, p.OutList.iter().map(|c| (c.name.clone(), c.line)).collect())
}

/// The names and units lines of a reference `.out`, latin-1 decoded, TAB split, Time dropped.
fn reference_header(out: &Path) -> (Vec<String>, Vec<String>) {
    let src = SourceFile::read(out).unwrap();
    let split = |l: &str| l.split('\t').skip(1).map(str::to_string).collect::<Vec<_>>();
    (split(&src.lines[6]), split(&src.lines[7]))
}

#[test]
fn certtest_outlists_reproduce_reference_headers() {
    let mut checked = 0;
    for n in 1..=17 {
        let out = root().join(format!("regression/fast-v7.00.01a/Test{n:02}.out"));
        if !out.exists() {
            continue; // Test14 is a linearization: no time series
        }
        let deck = root().join(format!("legacy_inputs/fast-v7.00.01a-certtest/Test{n:02}.fst"));
        let (spec, names) = deck_outlist(&deck);
        let params = resolve(&names, &spec, &deck).unwrap_or_else(|e| panic!("{e}"));
        let primary = PrimaryFile::read(&deck).unwrap();
        assert_eq!(OutChannelSpec::from_primary(&primary), spec);
        assert_eq!(resolve_primary(&primary).unwrap(), params);
        let (ref_names, ref_units) = reference_header(&out);
        let got_names: Vec<&str> = params.iter().map(|p| p.name.as_str()).collect();
        let got_units: Vec<&str> = params.iter().map(|p| p.units.as_str()).collect();
        assert_eq!(got_names, ref_names, "Test{n:02} names");
        assert_eq!(got_units, ref_units, "Test{n:02} units");
        checked += 1;
    }
    assert_eq!(checked, 16);
}

#[test]
fn every_name_in_outlist_txt_resolves_with_its_units() {
    // The OutList.txt table: `Name | Other names | Description | Convention | Units`.
    let src = SourceFile::read(&root().join("legacy_inputs/fast-v7.00.01a-OutList.txt")).unwrap();
    let mut n = 0;
    for l in &src.lines {
        let cols: Vec<&str> = l.split('|').map(str::trim).collect();
        if cols.len() < 5 || cols[0].is_empty() || cols[0] == "Name" {
            continue;
        }
        let ch = Channel::lookup(cols[0]).unwrap_or_else(|| panic!("{} not found", cols[0]));
        assert_eq!(ch.name(), cols[0]);
        for alias in cols[1].split(',').map(str::trim).filter(|a| !a.is_empty()) {
            assert_eq!(Channel::lookup(alias), Some(ch), "alias {alias} of {}", cols[0]);
        }
        // OutList.txt writes angular accelerations as (deg/sec^2); FAST's header says (deg/sec2).
        assert_eq!(ch.units(), cols[4].replace("(deg/sec^2)", "(deg/sec2)"), "{}", cols[0]);
        n += 1;
    }
    assert_eq!(n, 440);
}
