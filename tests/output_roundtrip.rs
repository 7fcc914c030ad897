//! Every FAST v7 reference `.out` read and written back with the same header values is
//! byte-identical to the original (CRLF, TABs, ES10.3E2, latin-1 units).

use std::path::{Path, PathBuf};

use curvefast::input::fst::PrimaryFile;
use curvefast::output::fortran_fmt::FortranFormat;
use curvefast::output::out_file::{OutColumn, OutFile, OutHeader, OutWriter};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `TabDelim` and `OutFmt` from the deck, read by the FAST primary-file reader.
fn deck_layout(deck: &Path) -> (bool, FortranFormat) {
    let p = PrimaryFile::read(deck).unwrap_or_else(|e| panic!("{e}"));
    (p.TabDelim, FortranFormat::parse(&p.OutFmt).unwrap())
}

fn rewrite(f: &OutFile, header: &OutHeader) -> Vec<u8> {
    let cols: Vec<OutColumn> = f.names[1..]
        .iter()
        .zip(&f.units[1..])
        .map(|(n, u)| OutColumn { name: n.clone(), units: u.clone() })
        .collect();
    let mut w = OutWriter::from_writer(Vec::new(), &f.path, header, &cols).unwrap();
    for r in 0..f.rows() {
        w.write_row(f.time()[r], &f.row(r)).unwrap();
    }
    w.finish().unwrap()
}

#[test]
fn reference_out_files_round_trip_byte_identical() {
    let mut n = 0;
    for t in 1..=17 {
        let path = root().join(format!("regression/fast-v7.00.01a/Test{t:02}.out"));
        if !path.exists() {
            continue;
        }
        let (tab, fmt) = deck_layout(&root().join(format!("legacy_inputs/fast-v7.00.01a-certtest/Test{t:02}.fst")));
        let original = std::fs::read(&path).unwrap();
        let f = OutFile::read(&path).unwrap();
        assert!(f.crlf && f.tab_delimited == tab);
        let (program, version, date, time) = f.generated_by().expect("generated-by line");
        let (aero_program, aero_version) = f.aero_by().expect("AeroDyn line");
        let header = OutHeader {
            program,
            version,
            date,
            time,
            aero_program,
            aero_version,
            title: f.title.clone(),
            TabDelim: tab,
            OutFmt: fmt,
            crlf: f.crlf,
            v702: false,
        };
        let written = rewrite(&f, &header);
        if written != original {
            let a = String::from_utf8_lossy(&original).into_owned();
            let b = String::from_utf8_lossy(&written).into_owned();
            for (i, (x, y)) in a.lines().zip(b.lines()).enumerate() {
                assert_eq!(x, y, "{} line {}", path.display(), i + 1);
            }
            panic!("{}: lengths differ {} vs {}", path.display(), original.len(), written.len());
        }

        // A header dated now differs only in the generation line.
        let fresh = OutHeader { program: "FAST".into(), ..OutHeader::new(&f.title, tab, fmt) };
        let fresh = OutHeader { version: header.version.clone(), aero_version: header.aero_version.clone(), ..fresh };
        let w2 = rewrite(&f, &fresh);
        let differing: Vec<usize> = original
            .split(|&b| b == b'\n')
            .zip(w2.split(|&b| b == b'\n'))
            .enumerate()
            .filter(|(_, (x, y))| x != y)
            .map(|(i, _)| i + 1)
            .collect();
        assert!(differing.is_empty() || differing == vec![2], "{}: lines {differing:?} differ", path.display());
        n += 1;
    }
    assert_eq!(n, 16);
}

#[test]
fn streaming_writer_keeps_rows_of_an_interrupted_run() {
    let dir = std::env::temp_dir().join(format!("curvefast-output-rt-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("partial.out");
    let header = OutHeader::new("partial run", true, FortranFormat::parse("ES10.3E2").unwrap());
    let cols = vec![OutColumn { name: "RotSpeed".into(), units: "(rpm)".into() }];
    let mut w = OutWriter::create(&path, &header, &cols).unwrap();
    w.write_row(0.0, &[1.0]).unwrap();
    w.write_row(0.1, &[2.0]).unwrap();
    // The run "fails" here: the writer is still open, yet the file already holds both rows.
    let f = OutFile::read(&path).unwrap();
    assert_eq!(f.rows(), 2);
    assert_eq!(f.column("RotSpeed").unwrap(), &[1.0, 2.0]);
    drop(w);
    std::fs::remove_dir_all(&dir).unwrap();
}
