//! Bad input to the AeroDyn and airfoil readers: each error names the file, the line and the
//! variable, and says what was found.

use std::path::{Path, PathBuf};

use curvefast::input::aerodyn::{AeroDynInput, InfModel, MultiTab, TowerInfluence};
use curvefast::input::airfoil::{AirfoilFile, AirfoilOptions};
use curvefast::input::grammar::SourceFile;

fn certtest() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest")
}

fn text(name: &str) -> String {
    let b = std::fs::read(certtest().join(name)).unwrap();
    b.iter().map(|&c| c as char).collect()
}

/// Replaces 1-based line `n` of `t`.
fn with_line(t: &str, n: usize, new: &str) -> String {
    t.split('\n')
        .enumerate()
        .map(|(i, l)| if i + 1 == n { format!("{new}\r") } else { l.to_string() })
        .collect::<Vec<_>>()
        .join("\n")
}

/// Parses text as if it were `name` in the CertTest folder (so its relative names resolve).
fn parse_as(name: &str, t: &str) -> Result<AeroDynInput, String> {
    AeroDynInput::parse(&SourceFile::from_str(&certtest().join(name), t)).map_err(|e| e.to_string())
}

fn err(t: &str) -> String {
    parse_as("Test01_AD.ipt", t).unwrap_err()
}

fn has(e: &str, want: &str) {
    assert!(e.contains(want), "\n  error: {e}\n  wanted: {want}");
}

#[test]
fn aerodyn_bad_values() {
    let t = text("Test01_AD.ipt");
    assert!(parse_as("Test01_AD.ipt", &t).is_ok());
    has(&err(""), "Test01_AD.ipt: Title expected, found an empty file");
    has(
        &err(&with_line(&t, 2, "ENGLISH   SysUnits")),
        "Test01_AD.ipt:2: SysUnits (one of SI; English units are not allowed) expected, found \"ENGLISH\"",
    );
    has(&err(&with_line(&t, 3, "DYNAMIC StallMod")), "Test01_AD.ipt:3: StallMod (one of BEDDOES, STEADY) expected, found \"DYNAMIC\"");
    has(&err(&with_line(&t, 4, "CM UseCm")), "Test01_AD.ipt:4: UseCm (one of USE_CM, NO_CM) expected, found \"CM\"");
    has(&err(&with_line(&t, 5, "BEM InfModel")), "Test01_AD.ipt:5: InfModel (one of DYNIN, EQUIL");
    has(&err(&with_line(&t, 6, "ALL IndModel")), "Test01_AD.ipt:6: IndModel (one of NONE, WAKE, SWIRL) expected, found \"ALL\"");
    has(&err(&with_line(&t, 7, "abc AToler")), "Test01_AD.ipt:7: AToler (real) expected, found \"abc\"");
    has(&err(&with_line(&t, 7, "-0.1 AToler")), "Test01_AD.ipt:7: AToler must be positive, found -0.1");
    // Under DYNIN AeroDyn does not decode TLModel; under EQUIL a bad word is an error.
    assert!(parse_as("Test01_AD.ipt", &with_line(&t, 8, "BOGUS TLModel")).is_ok());
    let eq = with_line(&t, 5, "EQUILDB InfModel");
    assert_eq!(parse_as("Test01_AD.ipt", &eq).unwrap().InfModel, InfModel::EquilDB);
    has(&err(&with_line(&eq, 8, "BOGUS TLModel")), "Test01_AD.ipt:8: TLModel (one of PRANDtl, GTECH, NONE) expected, found \"BOGUS\"");
    has(&err(&with_line(&eq, 9, "GTECH HLModel")), "Test01_AD.ipt:9: HLModel (one of PRANDtl, NONE) expected, found \"GTECH\"");
    has(&err(&with_line(&t, 10, "\"Wind/AWT27/nothere.wnd\" WindFile")), "Test01_AD.ipt:10: WindFile \"Wind/AWT27/nothere.wnd\": file");
    has(&err(&with_line(&t, 10, "\"Wind/AWT27/x.ctp\" WindFile")), "Test01_AD.ipt:10: WindFile \"Wind/AWT27/x.ctp\": coherent-turbulence");
    has(&err(&with_line(&t, 11, "0 HH")), "Test01_AD.ipt:11: HH must be positive, found 0");
    has(&err(&with_line(&t, 12, "T  TwrShad")), "Test01_AD.ipt:12: TwrShad (real) expected, found \"T\"");
    has(&err(&with_line(&t, 12, "x.y  TwrShad")), "Test01_AD.ipt:12: TwrShad (real) expected, found \"x.y\"");
    // AeroDyn replaces TwrShad >= 1 and ShadHWid <= 0 (warning), as here.
    let a = parse_as("Test01_AD.ipt", &with_line(&with_line(&t, 12, "1.5 TwrShad"), 13, "-2 ShadHWid")).unwrap();
    assert_eq!(a.Tower, TowerInfluence::Shadow { TwrShad: 0.3, ShadHWid: 1.0, T_Shad_Refpt: 2.432 });
    // T_Shad_Refpt = 0: AeroDyn's wake strength TShadC2 is zero, the shadow is off.
    let a = parse_as("Test01_AD.ipt", &with_line(&t, 14, "0.0 T_Shad_Refpt")).unwrap();
    assert_eq!(a.Tower.shadow_constants().unwrap().1, 0.0);
    has(&err(&with_line(&t, 15, "-1 AirDens")), "Test01_AD.ipt:15: AirDens must not be negative, found -1");
    // Zero density turns DYNIN off, as in AeroDyn.
    assert_eq!(parse_as("Test01_AD.ipt", &with_line(&t, 15, "0 AirDens")).unwrap().InfModel, InfModel::Equil);
    has(&err(&with_line(&t, 16, "0 KinVisc")), "Test01_AD.ipt:16: KinVisc must be positive, found 0");
    has(&err(&with_line(&t, 17, "0 DTAero")), "Test01_AD.ipt:17: DTAero must be positive, found 0");
    has(&err(&with_line(&t, 17, "")), "Test01_AD.ipt:17: DTAero (real) expected, found an empty line");
    has(&err(&with_line(&t, 18, "0 NumFoil")), "Test01_AD.ipt:18: NumFoil must be a positive integer, found 0");
    has(&err(&with_line(&t, 18, "2.5 NumFoil")), "Test01_AD.ipt:18: NumFoil (integer) expected, found \"2.5\"");
    has(
        &err(&with_line(&t, 20, "\"AeroData/AWT27/none.dat\"")),
        "Test01_AD.ipt:20: FoilNm names file \"AeroData/AWT27/none.dat\", which does not exist",
    );
    has(&err(&with_line(&t, 29, "0 BldNodes")), "Test01_AD.ipt:29: BldNodes must be at least 1, found 0");
    // More BldNodes than rows: the blank line after the table is not a row.
    has(&err(&with_line(&t, 29, "11 BldNodes")), "Test01_AD.ipt:41: RNodes, AeroTwst, DRNodes, Chord, NFoil (5 values) expected, found 0");
    has(&err(&with_line(&t, 29, "13 BldNodes")), "Test01_AD.ipt:41: RNodes, AeroTwst, DRNodes, Chord, NFoil (5 values) expected");
    has(&err(&with_line(&t, 33, " 4.32725  4.66    1.2573  1.145")), "Test01_AD.ipt:33: RNodes, AeroTwst, DRNodes, Chord, NFoil (5 values) expected, found 4");
    has(&err(&with_line(&t, 33, " 4.32725  4.66    1.2573  1.145  11 NOPRINT")), "Test01_AD.ipt:33: NFoil must be an airfoil file number between 1 and 10 (NumFoil), found 11");
    has(&err(&with_line(&t, 33, " 4.32725  4.66    1.2573  -1.145  3 NOPRINT")), "Test01_AD.ipt:33: Chord must be larger than 0, found -1.145");
    has(&err(&with_line(&t, 33, " 4.32725  four    1.2573  1.145  3 NOPRINT")), "Test01_AD.ipt:33: RNodes, AeroTwst, DRNodes, Chord, NFoil (real) expected, found \"four\"");
    // Truncated file.
    let cut: String = t.split('\n').take(16).collect::<Vec<_>>().join("\n");
    has(&err(&cut), "Test01_AD.ipt:17: DTAero expected, found end of file");
    // Garbage.
    let garbage: String = (0..400u32).map(|i| char::from_u32((i * 7919 % 251) + 1).unwrap()).collect();
    assert!(parse_as("Test01_AD.ipt", &garbage).is_err());
    // Missing file.
    let e = AeroDynInput::read(&certtest().join("Test99_AD.ipt")).unwrap_err().to_string();
    has(&e, "Test99_AD.ipt: file cannot be read");
}

#[test]
fn aerodyn_multitab_option() {
    let t = text("Test15_AD.ipt");
    assert_eq!(parse_as("Test15_AD.ipt", &t).unwrap().MultiTab, MultiTab::ReNum);
    let n = t.split('\n').position(|l| l.starts_with("ReNum")).unwrap() + 1;
    assert_eq!(parse_as("Test15_AD.ipt", &with_line(&t, n, "single")).unwrap().MultiTab, MultiTab::Single);
    let e = parse_as("Test15_AD.ipt", &with_line(&t, n, "BOGUS")).unwrap_err();
    has(&e, &format!("Test15_AD.ipt:{n}: MultiTab (one of SINGLE, USER, RENUM) expected, found \"BOGUS\""));
    // USER starts at 0, outside the SH3052 table IDs 0.3..1.2.
    let e = parse_as("Test15_AD.ipt", &with_line(&t, n, "USER")).unwrap_err();
    has(&e, &format!("Test15_AD.ipt:{n}: MultiTab USER interpolation starts at 0, outside the table IDs 0.3 to 1.2"));
    // No line at all: one table each.
    let cut: String = t.split('\n').take(n - 1).collect::<Vec<_>>().join("\n");
    assert_eq!(parse_as("Test15_AD.ipt", &cut).unwrap().MultiTab, MultiTab::Single);
}

#[test]
fn aerodyn_newtower_with_tower_file() {
    let d = std::env::temp_dir().join(format!("cf_readers_aero_bad_{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    let base = certtest();
    let foil = base.join("AeroData/AWT27/AWT27_05.dat");
    let wind = base.join("Wind/AWT27/NoShr_12.wnd");
    std::fs::write(
        d.join("tower.dat"),
        "tower\ncomment\n2 NTwrHt\n2 NTwrRe\n1 NTwrCD\n0.1 Tower_Wake_Constant\nh\nh\n0.0 3.0 1\n1.0 2.0 1\nh\nh\n1.0e5 1.2\n1.0e7 0.6\n",
    )
    .unwrap();
    let ad = format!(
        "NEWTOWER test\nSI\nSTEADY\nNO_CM\nEQUIL\nWAKE\n0.005\nPRANDtl\nNONE\n\"{}\" WindFile\n30.0 HH\nNEWTOWER\nTrue TwrPotent\nFalse TwrShadow\n\"tower.dat\" TwrFile\n1.225\n1.5e-5\n0.01\n1\n\"{}\"\n2\nRNodes ...\n5.0 3.0 2.0 1.0 1 PRINT\n7.0 2.0 2.0 0.8 1 NOPRINT WIND\n",
        wind.display(),
        foil.display()
    );
    let p = d.join("new_AD.ipt");
    std::fs::write(&p, &ad).unwrap();
    let a = AeroDynInput::read(&p).unwrap_or_else(|e| panic!("{e}"));
    let TowerInfluence::NewTower { TwrPotent, TwrShadow, TwrFile, tower } = &a.Tower else { panic!() };
    assert!(*TwrPotent && !*TwrShadow);
    assert_eq!(TwrFile, "tower.dat");
    let tw = tower.as_ref().unwrap();
    assert_eq!((tw.NTwrHt, tw.TwrWid.clone(), tw.TwrCD[1][0]), (2, vec![3.0, 2.0], 0.6));
    assert_eq!(a.AirDens, 1.225);
    assert!(a.elements[0].PrnElm && !a.elements[0].PrnWnd);
    assert!(!a.elements[1].PrnElm && a.elements[1].PrnWnd);
    assert_eq!(a.line_of("TwrFile"), Some(15));
    // Tower file errors name the tower file.
    std::fs::write(d.join("tower.dat"), "tower\ncomment\n2 NTwrHt\n2 NTwrRe\n1 NTwrCD\n0.1\nh\nh\n0.5 3.0 1\n0.4 2.0 1\n").unwrap();
    let e = AeroDynInput::read(&p).unwrap_err().to_string();
    has(&e, "tower.dat:10: TwrHtFr must increase from row to row");
    std::fs::remove_file(d.join("tower.dat")).unwrap();
    let e = AeroDynInput::read(&p).unwrap_err().to_string();
    has(&e, "new_AD.ipt:15: TwrFile names file \"tower.dat\", which does not exist");
    std::fs::remove_dir_all(&d).ok();
}

fn foil_err(t: &str) -> String {
    let src = SourceFile::from_str(Path::new("foil.dat"), t);
    AirfoilFile::parse(&src, AirfoilOptions { use_cm: false, dstall: true }).unwrap_err().to_string()
}

#[test]
fn airfoil_bad_values() {
    let t = text("AeroData/AWT27/AWT27_05.dat");
    let ok = AirfoilFile::parse(&SourceFile::from_str(Path::new("foil.dat"), &t), AirfoilOptions { use_cm: false, dstall: true });
    assert!(ok.is_ok());
    has(&foil_err(""), "foil.dat: Title expected, found an empty file");
    has(&foil_err(&with_line(&t, 3, "one tables")), "foil.dat:3: NTables (integer) expected, found \"one\"");
    has(&foil_err(&with_line(&t, 3, "0 tables")), "foil.dat:3: NTables must be at least 1, found 0");
    // Two tables announced, one ID given.
    has(&foil_err(&with_line(&t, 3, "2 tables")), "foil.dat:4: MulTabMet (real) expected, found \"Table\"");
    has(&foil_err(&with_line(&t, 10, "slope CNA")), "foil.dat:10: CNA (real) expected, found \"slope\"");
    // Truncated: header only, or cut in the header.
    let head: String = t.split('\n').take(14).collect::<Vec<_>>().join("\n");
    has(&foil_err(&head), "foil.dat:15: AL, CL, CD table rows expected after line 14, found end of file");
    let head: String = t.split('\n').take(11).collect::<Vec<_>>().join("\n");
    has(&foil_err(&head), "foil.dat:12: CNSL expected, found end of file");
    // Truncated table: rows stop at 0 deg.
    let half: String = t.split('\n').take(14 + 91).collect::<Vec<_>>().join("\n");
    has(&foil_err(&half), "foil.dat:105: AL the table covers -180 to 0 deg; AeroDyn needs -180 to 180 deg");
    has(&foil_err(&with_line(&t, 20, "-170 0.6274")), "foil.dat:20: AL, CL, CD (3 values) expected, found 2");
    has(&foil_err(&with_line(&t, 20, "-170 0.6274 high")), "foil.dat:20: AL, CL, CD (real) expected, found \"high\"");
    has(&foil_err(&with_line(&t, 20, "-190 0.6274 0.1")), "foil.dat:20: AL angle of attack -190 deg exceeds 185 deg");
    has(&foil_err(&with_line(&t, 20, "-178 0.6274 0.1")), "foil.dat:20: AL angles of attack must increase row by row: -178 deg follows -172 deg");
    has(&foil_err(&with_line(&t, 20, "-170 0.6274 4.0")), "foil.dat:20: CD CD of table 1 is 4");
    has(&foil_err(&with_line(&t, 195, "180 0.5 0.012")), "foil.dat:195: AL, CL, CD the coefficients at +180 deg differ from those at -180 deg");
    // With USE_CM a 3-column file is short of its CM column.
    let src = SourceFile::from_str(Path::new("foil.dat"), &t);
    let e = AirfoilFile::parse(&src, AirfoilOptions { use_cm: true, dstall: false }).unwrap_err().to_string();
    has(&e, "foil.dat:15: AL, CL, CD, CM (4 values) expected, found 3");
    // Garbage and missing files.
    let garbage: String = (0..600u32).map(|i| char::from_u32((i * 31 % 200) + 20).unwrap()).collect();
    assert!(AirfoilFile::parse(&SourceFile::from_str(Path::new("g.dat"), &garbage), AirfoilOptions { use_cm: false, dstall: false }).is_err());
    let e = AirfoilFile::read(&certtest().join("AeroData/none.dat")).unwrap_err().to_string();
    has(&e, "none.dat: file cannot be read");
}
