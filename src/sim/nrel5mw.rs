//! The NREL 5 MW onshore deck (FAST v7.02, `NRELOffshrBsline5MW_Onshore/` of the public
//! old-NWTC/FAST repository) as comparison cases against FAST v7.02 built from source.
//!
//! The deck itself is not in this repository; it is looked for in the shared data folder
//! ([`find_deck`]). Each case is the deck with the built-in controllers of a standard FAST v7
//! build: the simple variable-speed controller with the 5 MW report's values (VSContrl 1,
//! VS_RtGnSp 1161.963 rpm, VS_RtTq 43093.55 N·m, VS_Rgn2K 0.0255764 N·m/rpm², VS_SlPc 10 %)
//! and PitchCntrl_ACH (PCMode 1, as the deck has it) with a `Pitch.ipt` holding the 5 MW
//! gains; 90 s (TMax), no ADAMS dataset (ADAMSPrep 1), and a hub-height wind file of this
//! project (`regression/fast-v7.02-nrel5mw/inputs/`). Everything else is the deck unchanged.

use std::path::{Path, PathBuf};

/// The cases: name and wind file.
pub const CASES: [(&str, &str); 3] = [("steady12", "steady12.hh"), ("steady8", "steady8.hh"), ("gust", "gust.hh")];

/// The deck's primary file name.
pub const PRIMARY: &str = "NRELOffshrBsline5MW_Onshore.fst";

/// The deck's folder below `shared/`.
pub const SHARED_DIR: &str = "legacy/fast-v7.02-nrel5mw";

/// Where the deck's folder is looked for ([`crate::shared_data::looked_for`]).
pub fn deck_candidates(root: &Path) -> Vec<PathBuf> {
    crate::shared_data::looked_for(root, SHARED_DIR)
}

/// The first candidate folder holding the deck's primary file.
pub fn find_deck(root: &Path) -> Option<PathBuf> {
    deck_candidates(root).into_iter().find(|d| d.join(PRIMARY).is_file())
}

/// `text` with the value (first item) of the line labelled `label` replaced by `value`.
fn set_value(text: &str, label: &str, value: &str) -> Result<String, String> {
    let mut done = false;
    let out: Vec<String> = text
        .split_inclusive('\n')
        .map(|l| {
            let items = crate::input::grammar::items(l);
            // The label is the 2nd item, or later where extra values precede it (the 5 MW
            // AeroDyn file's WindFile line names two files), or the first where the value is
            // empty (an unused gage list).
            if !done && items.iter().any(|i| !i.quoted && i.text.eq_ignore_ascii_case(label)) {
                done = true;
                let rest = &l[l.find(label).unwrap_or(0)..];
                format!("{value:<11} {rest}")
            } else {
                l.to_string()
            }
        })
        .collect();
    if done {
        Ok(out.concat())
    } else {
        Err(format!("no {label} line"))
    }
}

fn latin1(p: &Path) -> crate::Result<String> {
    Ok(std::fs::read(p).map_err(|e| crate::Error::io(p, e))?.iter().map(|&b| b as char).collect())
}

fn write_latin1(p: &Path, s: &str) -> crate::Result<()> {
    std::fs::write(p, s.chars().map(|c| c as u8).collect::<Vec<u8>>()).map_err(|e| crate::Error::io(p, e))
}

/// Writes case `case` (one of [`CASES`]) into `out_dir`: a copy of the deck with the edits of
/// the module doc, the wind file and `Pitch.ipt` from `inputs`. Returns the primary file.
pub fn prepare(deck: &Path, inputs: &Path, case: &str, out_dir: &Path) -> crate::Result<PathBuf> {
    let (_, wind) = CASES
        .iter()
        .find(|(c, _)| *c == case)
        .ok_or_else(|| crate::Error::Unsupported(format!("no NREL 5 MW case \"{case}\"")))?;
    crate::input::paths::copy_tree(deck, out_dir).map_err(|e| crate::Error::io(out_dir, e))?;
    for (from, to) in [(inputs.join(wind), out_dir.join("wind.hh")), (inputs.join("Pitch.ipt"), out_dir.join("Pitch.ipt"))] {
        std::fs::copy(&from, &to).map_err(|e| crate::Error::io(&from, e))?;
    }
    let bad = |e: String| crate::Error::Unsupported(format!("{}: {e}", deck.display()));
    let mut fst = latin1(&deck.join(PRIMARY))?;
    for (label, value) in [
        ("TMax", "90.0"),
        ("ADAMSPrep", "1"),
        ("VSContrl", "1"),
        ("VS_RtGnSp", "1161.963"),
        ("VS_RtTq", "43093.55"),
        ("VS_Rgn2K", "0.0255764"),
        ("VS_SlPc", "10.0"),
    ] {
        fst = set_value(&fst, label, value).map_err(bad)?;
    }
    let primary = out_dir.join(format!("5MW_{case}.fst"));
    write_latin1(&primary, &fst)?;
    let ad_name = "NRELOffshrBsline5MW_AeroDyn.ipt";
    let ad = set_value(&latin1(&deck.join(ad_name))?, "WindFile", "\"wind.hh\"").map_err(bad)?;
    write_latin1(&out_dir.join(ad_name), &ad)?;
    Ok(primary)
}

/// The DISCON cases (references in `regression/fast-v7.02-nrel5mw-discon/CASE.out`): the
/// wind files of [`CASES`], the deck's own controllers (PCMode 1, VSContrl 2: the deck's
/// `DISCON.f90`, loaded as a Bladed-style library), TMax 90 s, ADAMSPrep 1. Writes case `case`
/// into `out_dir`; returns the primary file, `5MW_discon_<case>.fst`.
pub fn prepare_discon(deck: &Path, inputs: &Path, case: &str, out_dir: &Path) -> crate::Result<PathBuf> {
    let (_, wind) = CASES
        .iter()
        .find(|(c, _)| *c == case)
        .ok_or_else(|| crate::Error::Unsupported(format!("no NREL 5 MW case \"{case}\"")))?;
    crate::input::paths::copy_tree(deck, out_dir).map_err(|e| crate::Error::io(out_dir, e))?;
    let from = inputs.join(wind);
    std::fs::copy(&from, out_dir.join("wind.hh")).map_err(|e| crate::Error::io(&from, e))?;
    let bad = |e: String| crate::Error::Unsupported(format!("{}: {e}", deck.display()));
    let mut fst = latin1(&deck.join(PRIMARY))?;
    for (label, value) in [("TMax", "90.0"), ("ADAMSPrep", "1")] {
        fst = set_value(&fst, label, value).map_err(bad)?;
    }
    let primary = out_dir.join(format!("5MW_discon_{case}.fst"));
    write_latin1(&primary, &fst)?;
    let ad_name = "NRELOffshrBsline5MW_AeroDyn.ipt";
    let ad = set_value(&latin1(&deck.join(ad_name))?, "WindFile", "\"wind.hh\"").map_err(bad)?;
    write_latin1(&out_dir.join(ad_name), &ad)?;
    Ok(primary)
}

/// The controller the DISCON references were made with: the deck folder's `DISCON.f90`
/// (fetched with the deck, so never in this repository) compiled by gfortran into
/// `out_dir/libdiscon.so`, as `tests/control_nrel5mw.rs` does. `Err` says what is missing
/// (the source, gfortran) or how the compiler failed.
pub fn compile_discon(deck: &Path, out_dir: &Path) -> Result<PathBuf, String> {
    let src = deck.join("DISCON.f90");
    if !src.is_file() {
        return Err(format!("{} not found", src.display()));
    }
    std::fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let lib = out_dir.join("libdiscon.so");
    let out = std::process::Command::new("gfortran")
        .args(["-shared", "-fPIC", "-O2", "-ffree-line-length-none", "-J"])
        .arg(out_dir)
        .arg("-o")
        .arg(&lib)
        .arg(&src)
        .output()
        .map_err(|e| format!("gfortran not found ({e}), needed to compile {}", src.display()))?;
    if !out.status.success() {
        return Err(format!("gfortran failed on {}: {}", src.display(), String::from_utf8_lossy(&out.stderr).trim()));
    }
    Ok(lib)
}

/// The v7.01 channel cases: the gust case (60 s, every 20th step written) with nine blade
/// gages (nodes 1, 3, ... 17) and nine tower gages (nodes 2, 4, ... 18), and as OutList part
/// `part` (0, 1 or 2) of the 453 channels FAST v7.01 added, in catalogue order.
pub const V701_PARTS: usize = 3;

/// The OutList of v7.01 channel case `part` (see [`prepare_v701_channels`]).
pub fn v701_channel_part(part: usize) -> Vec<&'static str> {
    let all: Vec<&str> = crate::channels::CATALOGUE.iter().map(|c| c.name).filter(|n| crate::channels::is_v701_channel(n)).collect();
    let per = all.len().div_ceil(V701_PARTS);
    all.chunks(per).nth(part).map(|c| c.to_vec()).unwrap_or_default()
}

/// Writes v7.01 channel case `part` into `out_dir` (the gust case with the edits of
/// [`V701_PARTS`]); returns the primary file, `5MW_v701ch<part+1>.fst`.
pub fn prepare_v701_channels(deck: &Path, inputs: &Path, part: usize, out_dir: &Path) -> crate::Result<PathBuf> {
    let gust = prepare(deck, inputs, "gust", out_dir)?;
    let bad = |e: String| crate::Error::Unsupported(format!("{}: {e}", deck.display()));
    let mut fst = latin1(&gust)?;
    std::fs::remove_file(&gust).map_err(|e| crate::Error::io(&gust, e))?;
    for (label, value) in [
        ("TMax", "60.0"),
        ("DecFact", "20"),
        ("NTwGages", "9"),
        ("TwrGagNd", "2,4,6,8,10,12,14,16,18"),
        ("NBlGages", "9"),
        ("BldGagNd", "1,3,5,7,9,11,13,15,17"),
    ] {
        fst = set_value(&fst, label, value).map_err(bad)?;
    }
    let start = fst.find("OutList").and_then(|i| fst[i..].find('\n').map(|j| i + j + 1)).ok_or_else(|| bad("no OutList line".into()))?;
    let end = fst[start..].find("END").map(|j| start + j).ok_or_else(|| bad("no END line".into()))?;
    let list: String = v701_channel_part(part).chunks(3).map(|c| format!("\"{}\"\r\n", c.join(", "))).collect();
    fst = format!("{}{list}{}", &fst[..start], &fst[end..]);
    let primary = out_dir.join(format!("5MW_v701ch{}.fst", part + 1));
    write_latin1(&primary, &fst)?;
    Ok(primary)
}

#[cfg(test)]
mod tests {
    #[test]
    fn set_value_replaces_the_labelled_line_only() {
        let t = "x\r\n 630.0      TMax        - Total run time (s)\r\n   0.0125   DT          - step\r\n";
        let s = super::set_value(t, "TMax", "90.0").unwrap();
        assert_eq!(s, "x\r\n90.0        TMax        - Total run time (s)\r\n   0.0125   DT          - step\r\n");
        assert!(super::set_value(t, "VSContrl", "1").is_err());
        let g = "            TwrGagNd    - List\r\n";
        assert_eq!(super::set_value(g, "TwrGagNd", "2,4,6,8,10,12").unwrap(), "2,4,6,8,10,12 TwrGagNd    - List\r\n");
        let w = "\"L:\\a b\\c.wnd\"  \"WindData\\x\"   WindFile    - Name\r\n";
        assert_eq!(super::set_value(w, "WindFile", "\"wind.hh\"").unwrap(), "\"wind.hh\"   WindFile    - Name\r\n");
    }

    #[test]
    fn the_v701_parts_cover_every_v701_channel_once() {
        let parts: Vec<Vec<&str>> = (0..super::V701_PARTS).map(super::v701_channel_part).collect();
        assert!(parts.iter().all(|p| !p.is_empty() && p.len() <= crate::channels::MAX_OUT_PTS));
        let all: Vec<&str> = parts.concat();
        assert_eq!(all.len(), 453);
        assert!(all.iter().all(|n| crate::channels::is_v701_channel(n)));
    }
}
