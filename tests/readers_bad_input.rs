//! Bad input for every FAST-side reader: each case asserts the exact start of the message,
//! `file:line: variable ...`, so that a user is sent to the offending line.

use std::path::{Path, PathBuf};

use curvefast::input::blade::BladeFile;
use curvefast::input::deck::Deck;
use curvefast::input::fst::PrimaryFile;
use curvefast::input::furl::FurlFile;
use curvefast::input::grammar::SourceFile;
use curvefast::input::linear::{LinContext, LinearFile};
use curvefast::input::platform::{PlatformFile, PtfmContext};
use curvefast::input::tower::TowerFile;

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest")
}

fn text(name: &str) -> String {
    std::fs::read(dir().join(name)).unwrap().iter().map(|&b| b as char).collect()
}

/// The text with 1-based line `n` replaced (line ends kept).
fn set_line(t: &str, n: usize, new: &str) -> String {
    let mut lines: Vec<&str> = t.split("\r\n").collect();
    assert!(n >= 1 && n <= lines.len(), "no line {n}");
    lines[n - 1] = new;
    lines.join("\r\n")
}

/// The first `n` lines only.
fn keep_lines(t: &str, n: usize) -> String {
    t.split("\r\n").take(n).map(|l| format!("{l}\r\n")).collect()
}

/// Binary garbage: every byte value, in lines of 16 bytes.
fn garbage() -> Vec<u8> {
    let mut v = Vec::new();
    for chunk in (0u8..=255).collect::<Vec<_>>().chunks(16) {
        v.extend(chunk.iter().map(|&b| if b == b'\n' { 0 } else { b }));
        v.push(b'\n');
    }
    v
}

fn starts(e: impl std::fmt::Display, prefix: &str) {
    let s = e.to_string();
    assert!(s.starts_with(prefix), "\n   got: {s}\nwanted: {prefix}...");
}

// ------------------------------------------------------------------ primary file

fn primary(t: &str) -> String {
    PrimaryFile::parse(&SourceFile::from_str(Path::new("Test01.fst"), t)).unwrap_err().to_string()
}

#[test]
fn primary_empty_and_garbage() {
    starts(primary(""), "Test01.fst: FTitle expected, found an empty file");
    let g = PrimaryFile::parse(&SourceFile::from_bytes(Path::new("Test01.fst"), &garbage())).unwrap_err();
    starts(g, "Test01.fst:6: Echo (logical) expected, found");
    let one_line = PrimaryFile::parse(&SourceFile::from_bytes(Path::new("Test01.fst"), b"\x00\x01\x02")).unwrap_err();
    starts(one_line, "Test01.fst:2: FTitle expected, found end of file");
}

#[test]
fn primary_truncated() {
    let t = text("Test01.fst");
    starts(primary(&keep_lines(&t, 100)), "Test01.fst:101: TipMass(2) expected, found end of file");
    starts(primary(&keep_lines(&t, 10)), "Test01.fst:11: DT expected, found end of file");
    starts(primary(&keep_lines(&t, 181)), "Test01.fst:182: BldGagNd expected, found end of file");
}

#[test]
fn primary_wrong_types() {
    let t = text("Test01.fst");
    starts(primary(&set_line(&t, 11, "abc  DT - step")), "Test01.fst:11: DT (real) expected, found \"abc\"");
    starts(primary(&set_line(&t, 9, "2.5  NumBl")), "Test01.fst:9: NumBl (integer) expected, found \"2.5\"");
    starts(primary(&set_line(&t, 55, "yes  FlapDOF1")), "Test01.fst:55: FlapDOF1 (logical) expected, found \"yes\"");
    starts(primary(&set_line(&t, 47, "  BlPitch(2)")), "Test01.fst:47: BlPitch(2) (real) expected, found \"BlPitch(2)\"");
    starts(primary(&set_line(&t, 91, "")), "Test01.fst:91: Delta3 (real) expected, found an empty line");
    // A gage list shorter than NBlGages runs into the label, as Fortran's list read does.
    starts(
        primary(&set_line(&t, 181, "   4        NBlGages")),
        "Test01.fst:182: BldGagNd (integer) expected, found \"BldGagNd\"",
    );
    // CurveFAST's optional TorsDOF line, present but not a flag.
    let tors = set_line(&t, 57, "True EdgeDOF - edge\r\nmaybe TorsDOF - torsion");
    starts(primary(&tors), "Test01.fst:58: TorsDOF (logical) expected, found \"maybe\"");
}

#[test]
fn primary_short_rows_and_lists() {
    let t = text("Test01.fst");
    starts(
        primary(&set_line(&t, 182, "3,5")),
        "Test01.fst:182: BldGagNd (3 values) expected, found 2",
    );
    starts(
        primary(&set_line(&set_line(&t, 179, "2 NTwGages"), 180, "4")),
        "Test01.fst:180: TwrGagNd (2 values) expected, found 1",
    );
}

#[test]
fn primary_out_of_range() {
    let t = text("Test01.fst");
    let cases: &[(usize, &str, &str)] = &[
        (7, "0 ADAMSPrep", "Test01.fst:7: ADAMSPrep must be 1, 2, or 3, found 0"),
        (8, "3 AnalMode", "Test01.fst:8: AnalMode must be 1 or 2, found 3"),
        (9, "4 NumBl", "Test01.fst:9: NumBl must be either 2 or 3, found 4"),
        (10, "10000.0 TMax", "Test01.fst:10: TMax must be between 0.0 and 9999.999 (inclusive), found 10000"),
        (11, "-0.1 DT", "Test01.fst:11: DT must be greater than 0, found -0.1"),
        (13, "2 YCMode", "Test01.fst:13: YCMode must be 0 or 1"),
        (22, "4 GenModel", "Test01.fst:22: GenModel must be either 1, 2, or 3, found 4"),
        (38, "1.0 TYawManE", "Test01.fst:38: TYawManE must not be less than TYawManS, found 1"),
        (47, "200 BlPitch(2)", "Test01.fst:47: BlPitch(2) must be greater than -180 and less than or equal to 180, found 200"),
        (53, "-9.8 Gravity", "Test01.fst:53: Gravity must not be negative, found -9.8"),
        (72, "360 Azimuth", "Test01.fst:72: Azimuth must be greater or equal to 0 and less than 360, found 360"),
        (73, "-1 RotSpeed", "Test01.fst:73: RotSpeed must not be negative, found -1"),
        (79, "14 HubRad", "Test01.fst:79: HubRad must be between 0 (inclusive) and TipRad (exclusive), found 14"),
        (87, "10 TowerHt", "Test01.fst:90: ShftTilt TowerHt + Twr2Shft + OverHang*SIN(ShftTilt) must be greater than TipRad"),
        (91, "90 Delta3", "Test01.fst:91: Delta3 must be between -90 and 90 (exclusive), found 90"),
        (93, "95 PreCone(2)", "Test01.fst:93: PreCone(2) must be between -90 and 90 degrees (exclusive), found 95"),
        (107, "0 GBoxEff", "Test01.fst:107: GBoxEff must be greater than 0 and less than or equal to 100, found 0"),
        (118, "0 SIG_SySp", "Test01.fst:118: SIG_SySp must be greater than 0, found 0"),
        (131, "4 PtfmModel", "Test01.fst:131: PtfmModel must be either 0, 1, 2, or 3, found 4"),
        (134, "0 TwrNodes", "Test01.fst:134: TwrNodes must not be less than 1, found 0"),
        (135, "\"\" TwrFile", "Test01.fst:135: TwrFile must not be an empty string"),
        (144, "3 TeetMod", "Test01.fst:144: TeetMod must be 0, 1, or 2, found 3"),
        (149, "-1 TeetHStP", "Test01.fst:149: TeetHStP must be between TeetSStP and 180 (inclusive), found -1"),
        (154, "-1 TBDrConD", "Test01.fst:154: TBDrConD must not be less than TBDrConN, found -1"),
        (158, "\"\" BldFile(2)", "Test01.fst:158: BldFile(2) must not be an empty string"),
        (172, "30 TStart", "Test01.fst:172: TStart must not be greater than TMax (20), found 30"),
        (173, "0 DecFact", "Test01.fst:173: DecFact must be greater than 0, found 0"),
        (179, "10 NTwGages", "Test01.fst:179: NTwGages must be between 0 and 9 (inclusive), found 10"),
    ];
    for (n, line, want) in cases {
        starts(primary(&set_line(&t, *n, line)), want);
    }
    // Thevenin generator checks apply only with GenModel 2.
    let tec = set_line(&set_line(&t, 22, "2 GenModel"), 123, "5 TEC_NPol");
    starts(primary(&tec), "Test01.fst:123: TEC_NPol must be an even number greater than zero, found 5");
    // Tower gage nodes are checked against TwrNodes.
    let gage = set_line(&set_line(&t, 179, "1 NTwGages"), 180, "22 TwrGagNd");
    starts(primary(&gage), "Test01.fst:180: TwrGagNd values must be between 1 and 21 (TwrNodes, inclusive), found 22");
    // CompNoise needs CompAero.
    let noise = set_line(&set_line(&t, 66, "False CompAero"), 67, "True CompNoise");
    starts(primary(&noise), "Test01.fst:67: CompNoise requires CompAero to be True");
}

#[test]
fn primary_output_list_limits() {
    let t = text("Test01.fst");
    // No channel at all for a time-marching run.
    let none: String = t.split("\r\n").enumerate().filter(|(i, _)| !(183..=195).contains(i)).map(|(_, l)| format!("{l}\r\n")).collect();
    starts(primary(&none), "Test01.fst:184: OutList must list at least one output channel");
    // More than FAST's 200.
    let many = "\"RotSpeed\"\r\n".repeat(201);
    let big = set_line(&t, 184, &format!("{}\"LSSGagPxa, TeetDefl\"", many));
    starts(primary(&big), "Test01.fst:384: OutList the maximum number of output channels allowed is 200, found 224");
}

// ------------------------------------------------------------------ deck and referenced files

/// A temporary directory removed when dropped.
struct TmpDir(PathBuf);

impl Drop for TmpDir {
    fn drop(&mut self) {
        std::fs::remove_dir_all(&self.0).ok();
    }
}

/// Test NN's primary file in a fresh temporary directory, its file names made absolute (so
/// that the other files are found where they are), after `edit`.
fn deck_copy(n: u32, tag: &str, edit: impl Fn(String) -> String) -> (PathBuf, TmpDir) {
    let tmp = std::env::temp_dir().join(format!("cf_readers_bad_{}_{tag}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let src = edit(text(&format!("Test{n:02}.fst")));
    let mut out = String::new();
    for l in src.split_inclusive("\r\n") {
        let abs = match l.find('"') {
            Some(0) if l[1..].find('"').is_some_and(|e| e > 0) => {
                let e = l[1..].find('"').unwrap() + 1;
                let name = &l[1..e];
                if name.contains('.') && dir().join(name.replace('\\', "/")).exists() {
                    format!("\"{}\"{}", dir().join(name).display(), &l[e + 1..])
                } else {
                    l.to_string()
                }
            }
            _ => l.to_string(),
        };
        out.push_str(&abs);
    }
    let fst = tmp.join(format!("Test{n:02}.fst"));
    std::fs::write(&fst, out.chars().map(|c| c as u8).collect::<Vec<u8>>()).unwrap();
    (fst, TmpDir(tmp))
}

/// The error of loading a deck that must not load (no Debug dump of a whole deck on success).
fn deck_err(fst: &Path) -> String {
    match Deck::load(fst) {
        Ok(_) => panic!("{} loaded, but should not", fst.display()),
        Err(e) => e.to_string(),
    }
}

#[test]
fn deck_missing_files() {
    // The primary file itself.
    starts(deck_err(Path::new("no/such/Deck.fst")), "no/such/Deck.fst: file cannot be read");
    // The tower file.
    let (fst, _tmp) = deck_copy(1, "twr", |t| set_line(&t, 135, "\"NoTower.dat\"   TwrFile"));
    starts(
        deck_err(&fst),
        &format!("{}:135: TwrFile names file \"NoTower.dat\", which does not exist", fst.display()),
    );
    // A blade file (blade 2 differs from blade 1).
    let (fst2, _gfst2) = deck_copy(1, "bld", |t| set_line(&t, 158, "\"..\\Blades\\Gone.dat\"  BldFile(2)"));
    starts(
        deck_err(&fst2),
        &format!("{}:158: BldFile(2) names file \"..\\Blades\\Gone.dat\", which does not exist", fst2.display()),
    );
    // The platform file when PtfmModel = 1.
    let (fst3, _gfst3) = deck_copy(1, "ptfm", |t| set_line(&set_line(&t, 131, "1 PtfmModel"), 132, "\"NoPlatform.dat\" PtfmFile"));
    starts(deck_err(&fst3), &format!("{}:132: PtfmFile names file \"NoPlatform.dat\"", fst3.display()));
    // The furling file when Furling.
    let (fst4, _gfst4) = deck_copy(15, "furl", |t| t.replacen("\"SWRT_Furl.dat\"", "\"NoFurl.dat\"", 1));
    let e = deck_err(&fst4);
    assert!(e.contains(": FurlFile names file \"NoFurl.dat\", which does not exist"), "{e}");
    // The linearization file when AnalMode = 2 (Test01 names AWT_Linear.dat, which exists,
    // so name a missing one).
    let (fst5, _gfst5) = deck_copy(14, "lin", |t| t.replacen("\"Baseline_Linear.dat\"", "\"NoLinear.dat\"", 1));
    let e = deck_err(&fst5);
    assert!(e.contains(": LinFile names file \"NoLinear.dat\", which does not exist"), "{e}");
}

#[test]
fn deck_linearization_conditions() {
    let (fst, _tmp) = deck_copy(14, "lincond", |t| t.replacen("   0        YCMode", "   1        YCMode", 1));
    let e = deck_err(&fst);
    assert!(e.contains(".fst:13: YCMode FAST can't linearize a model with yaw control enabled"), "{e}");
    let (fst, _gfst) = deck_copy(14, "lincond2", |t| {
        let p = PrimaryFile::parse(&SourceFile::from_str(Path::new("x.fst"), &t)).unwrap();
        let n = p.line_of("THSSBrDp").unwrap();
        set_line(&t, n, "0.0 THSSBrDp")
    });
    let e = deck_err(&fst);
    assert!(e.contains("THSSBrDp FAST can't linearize a model during a high-speed shaft brake shutdown event"), "{e}");
}

#[test]
fn deck_rigid_base_above_tower_top() {
    let (fst, _tmp) = deck_copy(1, "rbht", |t| set_line(&t, 89, "50.0 TwrRBHt"));
    starts(deck_err(&fst), &format!("{}:89: TwrRBHt must be less than TowerHt + TwrDraft", fst.display()));
}

// ------------------------------------------------------------------ tower file

fn tower(t: &str) -> String {
    TowerFile::parse(&SourceFile::from_str(Path::new("AWT_Tower.dat"), t), true).unwrap_err().to_string()
}

#[test]
fn tower_bad_input() {
    let t = text("AWT_Tower.dat");
    starts(tower(""), "AWT_Tower.dat: NTwInpSt expected, found an empty file");
    let g = TowerFile::parse(&SourceFile::from_bytes(Path::new("AWT_Tower.dat"), &garbage()), true).unwrap_err();
    starts(g, "AWT_Tower.dat:5: NTwInpSt (integer) expected, found");
    starts(tower(&keep_lines(&t, 30)), "AWT_Tower.dat:31: TwFAM2Sh(4) expected, found end of file");
    starts(tower(&set_line(&t, 16, "x AdjTwMa")), "AWT_Tower.dat:16: AdjTwMa (real) expected, found \"x\"");
    starts(tower(&set_line(&t, 22, "0.0 879.16 1.564E10 1.564E10")), "AWT_Tower.dat:22: HtFract(1) (10 values) expected, found 4");
    starts(tower(&set_line(&t, 8, "101 TwrFADmp(2)")), "AWT_Tower.dat:8: TwrFADmp(2) must be between 0 and 100 (inclusive), found 101");
    starts(tower(&set_line(&t, 13, "0 FAStTunr(2)")), "AWT_Tower.dat:13: FAStTunr(2) must be greater than zero, found 0");
    starts(
        tower(&set_line(&t, 22, "0.5 879.16 1.564E10 1.564E10 3.0E10 2.02E9 0 0 0 0")),
        "AWT_Tower.dat:22: HtFract(1) must be 0.0, found 0.5",
    );
    starts(
        tower(&set_line(&t, 22, "0.0 -879.16 1.564E10 1.564E10 3.0E10 2.02E9 0 0 0 0")),
        "AWT_Tower.dat:22: TMassDen(1) must be greater than zero, found -879.16",
    );
    starts(
        tower(&set_line(&t, 22, "0.0 879.16 1.564E10 1.564E10 3.0E10 2.02E9 -1 0 0 0")),
        "AWT_Tower.dat:22: TwFAIner(1) must not be less than zero, found -1",
    );
    starts(
        tower(&set_line(&t, 24, "1.74 TwFAM1Sh(2)")),
        "AWT_Tower.dat:28: TwFAM1Sh(6) Tower fore-aft mode-1 shape coefficients must add to 1.0",
    );
    // A count larger than the table runs into the next section, as FAST's read does.
    starts(tower(&set_line(&t, 5, "1000000 NTwInpSt")), "AWT_Tower.dat:23: HtFract(2) (10 values) expected, found 6");
    starts(tower(&set_line(&t, 5, "0 NTwInpSt")), "AWT_Tower.dat:5: NTwInpSt must be at least 1, found 0");
    // Without an ADAMS model the 4 FAST columns are enough.
    let four = set_line(&t, 22, "0.0 879.16 1.564E10 1.564E10");
    assert!(TowerFile::parse(&SourceFile::from_str(Path::new("AWT_Tower.dat"), &four), false).unwrap().stations[0].adams.is_none());
}

#[test]
fn tower_two_stations_must_end_at_one() {
    let t = text("AWT_Tower.dat");
    let two = set_line(&set_line(&t, 5, "2 NTwInpSt"), 22, "0.0 1 1 1 1 1 0 0 0 0\r\n0.9 1 1 1 1 1 0 0 0 0");
    starts(tower(&two), "AWT_Tower.dat:23: HtFract(2) must be 1.0, found 0.9");
}

// ------------------------------------------------------------------ blade file

fn blade(t: &str) -> String {
    BladeFile::parse(&SourceFile::from_str(Path::new("AWT_Blades.dat"), t), true).unwrap_err().to_string()
}

const ROW1: &str = "0.000 0.250 10.500 90.370 44200000 117000000 8.47E+06 1.81E+09 0.0 0.01 0.01 0.0 0.0 0.0 0.0 0.0 0.0";

#[test]
fn blade_bad_input() {
    let t = text("AWT_Blades.dat");
    starts(blade(""), "AWT_Blades.dat: NBlInpSt expected, found an empty file");
    let g = BladeFile::parse(&SourceFile::from_bytes(Path::new("AWT_Blades.dat"), &garbage()), true).unwrap_err();
    starts(g, "AWT_Blades.dat:5: NBlInpSt (integer) expected, found");
    starts(blade(&keep_lines(&t, 45)), "AWT_Blades.dat:46: BldFl2Sh(2) expected, found end of file");
    starts(blade(&keep_lines(&t, 30)), "AWT_Blades.dat:31: BlFract(13) expected, found end of file");
    starts(blade(&set_line(&t, 13, "one AdjBlMs")), "AWT_Blades.dat:13: AdjBlMs (real) expected, found \"one\"");
    starts(blade(&set_line(&t, 20, "0.050 0.250 10.500 58.496 27595540")), "AWT_Blades.dat:20: BlFract(2) (17 values) expected, found 5");
    starts(blade(&set_line(&t, 7, "-3.9 BldFlDmp(1)")), "AWT_Blades.dat:7: BldFlDmp(1) must not be negative, found -3.9");
    starts(blade(&set_line(&t, 14, "0 AdjFlSt")), "AWT_Blades.dat:14: AdjFlSt must be greater than zero, found 0");
    let row = |f: &dyn Fn(&mut Vec<String>)| {
        let mut w: Vec<String> = ROW1.split(' ').map(String::from).collect();
        f(&mut w);
        set_line(&t, 19, &w.join(" "))
    };
    starts(blade(&row(&|w| w[1] = "1.5".into())), "AWT_Blades.dat:19: AeroCent(1) must be between 0 and 1 (inclusive), found 1.5");
    starts(blade(&row(&|w| w[2] = "190".into())), "AWT_Blades.dat:19: StrcTwst(1) must be greater than -180 and less than or equal to 180, found 190");
    starts(blade(&row(&|w| w[4] = "0".into())), "AWT_Blades.dat:19: FlpStff(1) must be greater than zero, found 0");
    starts(blade(&row(&|w| w[8] = "1.0".into())), "AWT_Blades.dat:19: Alpha(1) (the blade flap/twist coupling coefficient) must be between -1 and 1");
    starts(blade(&row(&|w| w[12] = "0.1".into())), "AWT_Blades.dat:19: PrecrvRef(1) and PreswpRef(1) must both be zero, found 0 and 0.1");
    starts(blade(&row(&|w| w[0] = "0.1".into())), "AWT_Blades.dat:19: BlFract(1) must be 0.0, found 0.1");
    starts(
        blade(&set_line(&t, 25, "0.200 0.250 9.852 48.912 10427460 106544583 2.34E+06 9.48E+08 0.0 0.01 0.01 0.0 0.0 0.0 0.0 0.0 0.0")),
        "AWT_Blades.dat:25: BlFract(7) must be greater than 0.25, found 0.2",
    );
    starts(blade(&set_line(&t, 55, "0.0 BldEdgSh(6)")), "AWT_Blades.dat:55: BldEdgSh(6) Blade-edge mode shape coefficients must add to 1.0");
    starts(blade(&set_line(&t, 5, "-2 NBlInpSt")), "AWT_Blades.dat:5: NBlInpSt must be at least 1, found -2");
}

#[test]
fn blade_curve_extension_never_fails_the_reader() {
    let mut t = text("AWT_Blades.dat");
    t.push_str("---- BLADE TORSION AND FINITE-ELEMENT MODE SHAPES ----\r\n\x00\x7f garbage \"unclosed\r\n");
    let b = BladeFile::parse(&SourceFile::from_str(Path::new("AWT_Blades.dat"), &t), true).unwrap();
    assert_eq!(b.curve_ext.unwrap().lines.len(), 1);
}

// ------------------------------------------------------------------ furling file

fn furl(t: &str) -> String {
    FurlFile::parse(&SourceFile::from_str(Path::new("SWRT_Furl.dat"), t)).unwrap_err().to_string()
}

#[test]
fn furl_bad_input() {
    let t = text("SWRT_Furl.dat");
    starts(furl(""), "SWRT_Furl.dat: RFrlDOF expected, found an empty file");
    let g = FurlFile::parse(&SourceFile::from_bytes(Path::new("SWRT_Furl.dat"), &garbage())).unwrap_err();
    starts(g, "SWRT_Furl.dat:5: RFrlDOF (logical) expected, found");
    starts(furl(&keep_lines(&t, 60)), "SWRT_Furl.dat:61: TFrlCDmp expected, found end of file");
    starts(furl(&set_line(&t, 5, "maybe RFrlDOF")), "SWRT_Furl.dat:5: RFrlDOF (logical) expected, found \"maybe\"");
    starts(furl(&set_line(&t, 45, "1.0 RFrlMod")), "SWRT_Furl.dat:45: RFrlMod (integer) expected, found \"1.0\"");
    starts(furl(&set_line(&t, 12, "20 ShftSkew")), "SWRT_Furl.dat:12: ShftSkew must be between -15 and 15 (inclusive)");
    starts(furl(&set_line(&t, 26, "-91 TFinTilt")), "SWRT_Furl.dat:26: TFinTilt must be between -90 and 90 (inclusive), found -91");
    starts(furl(&set_line(&t, 40, "-1 BoomMass")), "SWRT_Furl.dat:40: BoomMass must not be negative, found -1");
    starts(furl(&set_line(&t, 45, "3 RFrlMod")), "SWRT_Furl.dat:45: RFrlMod must be 0, 1, or 2, found 3");
    starts(
        furl(&set_line(&t, 63, "90 TFrlDSSP")),
        "SWRT_Furl.dat:63: TFrlDSSP must be greater than -180 and less than or equal to TFrlUSSP, found 90",
    );
    starts(furl(&set_line(&t, 73, "-1 TFinArea")), "SWRT_Furl.dat:73: TFinArea must not be negative, found -1");
}

// ------------------------------------------------------------------ platform file

fn ctx() -> PtfmContext {
    PtfmContext { PtfmModel: 1, TowerHt: 80.0, TwrRBHt: 0.0, TMax: 60.0, TwrNodes: 20, Gravity: 9.80665 }
}

fn platform(t: &str) -> String {
    PlatformFile::parse(&SourceFile::from_str(Path::new("Platform.dat"), t), &ctx()).unwrap_err().to_string()
}

#[test]
fn platform_bad_input() {
    let t = text("Platform.dat");
    starts(platform(""), "Platform.dat: PtfmSgDOF expected, found an empty file");
    let g = PlatformFile::parse(&SourceFile::from_bytes(Path::new("Platform.dat"), &garbage()), &ctx()).unwrap_err();
    starts(g, "Platform.dat:5: PtfmSgDOF (logical) expected, found");
    starts(platform(&keep_lines(&t, 27)), "Platform.dat:28: PtfmLdMod expected, found end of file");
    starts(platform(&set_line(&t, 15, "x PtfmRoll")), "Platform.dat:15: PtfmRoll (real) expected, found \"x\"");
    starts(platform(&set_line(&t, 16, "20 PtfmPitch")), "Platform.dat:16: PtfmPitch must be between -15 and 15 (inclusive), found 20");
    starts(platform(&set_line(&t, 19, "-80 TwrDraft")), "Platform.dat:19: TwrDraft must be greater than -TowerHt (-80), found -80");
    starts(platform(&set_line(&t, 20, "-1 PtfmCM")), "Platform.dat:20: PtfmCM must not be less than TwrDraft, found -1");
    starts(platform(&set_line(&t, 23, "-1 PtfmMass")), "Platform.dat:23: PtfmMass must not be negative, found -1");
    starts(platform(&set_line(&t, 28, "2 PtfmLdMod")), "Platform.dat:28: PtfmLdMod must be 0 or 1, found 2");
    let floating = PtfmContext { PtfmModel: 3, ..ctx() };
    let e = PlatformFile::parse(&SourceFile::from_str(Path::new("Platform.dat"), &set_line(&t, 28, "Floating PtfmLdMod")), &floating)
        .unwrap_err();
    starts(e, "Platform.dat:28: PtfmLdMod (integer or FltngPtfmLd) expected, found \"Floating\"");
    // The floating sections, truncated right after the keyword.
    let e = PlatformFile::parse(&SourceFile::from_str(Path::new("Platform.dat"), &set_line(&t, 28, "FltngPtfmLd PtfmLdMod")), &floating)
        .unwrap_err();
    starts(e, "Platform.dat:29: WAMITFile (quoted string) expected, found an empty line");
}

// ------------------------------------------------------------------ linearization file

fn lctx(n: usize) -> LinContext {
    LinContext { NumBl: n, GenDOF: true, DrTrDOF: true, CompAero: true, BlPitch: vec![0.0; n] }
}

fn linear(t: &str, n: usize) -> String {
    LinearFile::parse(&SourceFile::from_str(Path::new("AWT_Linear.dat"), t), &lctx(n)).unwrap_err().to_string()
}

#[test]
fn linear_bad_input() {
    let t = text("AWT_Linear.dat");
    starts(linear("", 2), "AWT_Linear.dat: CalcStdy expected, found an empty file");
    let g = LinearFile::parse(&SourceFile::from_bytes(Path::new("AWT_Linear.dat"), &garbage()), &lctx(2)).unwrap_err();
    starts(g, "AWT_Linear.dat:5: CalcStdy (logical) expected, found");
    starts(linear(&keep_lines(&t, 13), 2), "AWT_Linear.dat:14: CntrlInpt expected, found end of file");
    starts(linear(&set_line(&t, 10, "twelve NAzimStep"), 2), "AWT_Linear.dat:10: NAzimStep (integer) expected, found \"twelve\"");
    starts(linear(&set_line(&t, 14, "3,5"), 2), "AWT_Linear.dat:14: CntrlInpt (3 values) expected, found 2");
    starts(linear(&set_line(&t, 6, "4 TrimCase"), 2), "AWT_Linear.dat:6: TrimCase must be 1, 2, or 3, found 4");
    starts(linear(&set_line(&t, 7, "0 DispTol"), 2), "AWT_Linear.dat:7: DispTol must be greater than 0, found 0");
    starts(linear(&set_line(&t, 11, "3 MdlOrder"), 2), "AWT_Linear.dat:11: MdlOrder must be 1 or 2, found 3");
    starts(linear(&set_line(&t, 13, "7 NInputs"), 2), "AWT_Linear.dat:13: NInputs must be between 0 and 6 (inclusive) for a 2-blader, found 7");
    starts(
        linear(&set_line(&t, 14, "3,5,7 CntrlInpt"), 2),
        "AWT_Linear.dat:14: CntrlInpt values must be between 1 and 6 (inclusive) for a 2-blader, found 7",
    );
    starts(linear(&set_line(&t, 16, "1,8"), 2), "AWT_Linear.dat:16: Disturbnc values must be between 1 and 7 (inclusive), found 8");
    starts(linear(&set_line(&t, 15, "8 NDisturbs"), 2), "AWT_Linear.dat:15: NDisturbs must be between 0 and 7 (inclusive), found 8");
    let no_aero = LinContext { CompAero: false, ..lctx(2) };
    let e = LinearFile::parse(&SourceFile::from_str(Path::new("AWT_Linear.dat"), &t), &no_aero).unwrap_err();
    starts(e, "AWT_Linear.dat:15: NDisturbs there can be no wind disturbances if CompAero is False");
    let uneven = LinContext { BlPitch: vec![0.0, 0.1], ..lctx(2) };
    let e = LinearFile::parse(&SourceFile::from_str(Path::new("AWT_Linear.dat"), &set_line(&t, 14, "4,5,6")), &uneven)
        .unwrap_err();
    starts(e, "AWT_Linear.dat:14: CntrlInpt all blade pitch angles (BlPitch) must be identical");
}

#[test]
fn deck_checks_against_aerodyn_and_channel_catalogue() {
    // Test01's AeroDyn file has 10 blade elements.
    let (fst, _tmp) = deck_copy(1, "gage", |t| set_line(&t, 182, " 3,5,11      BldGagNd"));
    starts(
        deck_err(&fst),
        &format!("{}:182: BldGagNd values must be between 1 and 10 (BldNodes, inclusive), found 11", fst.display()),
    );
    let (fst, _gfst) = deck_copy(1, "pspn", |t| set_line(&t, 80, "   0        PSpnElN"));
    starts(deck_err(&fst), &format!("{}:80: PSpnElN must be between 1 and 10 (BldNodes, inclusive), found 0", fst.display()));
    let (fst, _gfst) = deck_copy(1, "chan", |t| set_line(&t, 194, "\"RotTorq, NoSuchChan\""));
    starts(deck_err(&fst), &format!("{}:194: OutList NoSuchChan is not an available output channel", fst.display()));
}

#[test]
fn deck_tail_fin_airfoil_must_exist() {
    let tmp = std::env::temp_dir().join(format!("cf_readers_bad_{}_tfin", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let furl = set_line(&text("SWRT_Furl.dat"), 72, "   99       TFinNFoil");
    let furl_path = tmp.join("Furl.dat");
    std::fs::write(&furl_path, furl).unwrap();
    let fp = furl_path.display().to_string();
    let (fst, _gfst) = deck_copy(15, "tfin", move |t| t.replacen("\"SWRT_Furl.dat\"", &format!("\"{fp}\""), 1));
    let e = deck_err(&fst);
    assert!(e.starts_with(&format!("{}:72: TFinNFoil must be between 1 and NumFoil", furl_path.display())), "{e}");
}
