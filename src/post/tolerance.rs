//! The scoreboard's tolerance rule and the chaotic-channel classification it reads.
//!
//! Every channel of every CertTest deck is held to 1% RMS / 5% max of range, except the
//! channels that an ensemble (sim::ensemble) shows chaotic in Tests 07-09: member-to-member
//! median RMS above 0.1% of range. Those are held to 2% RMS / 10% max. The classification is a
//! file written by `curvefast regress --ensemble N --write-classification FILE` (by
//! [`Classification::render`]), kept in `regression/chaotic-channels.tsv`: `#` header lines with
//! its provenance, then one tab-separated row per chaotic channel,
//! `test  channel  median_pair_rms  largest_pair_max  median_ref_rms` (fractions of range).

use std::path::{Path, PathBuf};

use crate::error::{Error, InputError};
use crate::post::compare::{ChannelStats, Comparison};
use crate::sim::ensemble::Ensemble;

/// The tolerance of every channel not classified chaotic.
pub const STRICT: Tolerance = Tolerance { rms: 0.01, max: 0.05 };
/// The tolerance of a chaotic channel of Tests 07-09.
pub const CHAOTIC: Tolerance = Tolerance { rms: 0.02, max: 0.10 };
/// The member-to-member median RMS (fraction of range) above which a channel is chaotic.
pub const CHAOTIC_THRESHOLD: f64 = 1e-3;
/// The only decks whose chaotic channels may be held to [`CHAOTIC`].
pub const LOOSENED_TESTS: [u32; 3] = [7, 8, 9];

/// RMS and maximum tolerances, as fractions of the reference channel's range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    pub rms: f64,
    pub max: f64,
}

/// One chaotic channel of one test.
#[derive(Debug, Clone, PartialEq)]
pub struct ChaoticChannel {
    pub test: u32,
    pub channel: String,
    pub pair_rms_median: f64,
    pub pair_max_largest: f64,
    pub ref_rms_median: Option<f64>,
}

/// The chaotic channels of Tests 07-09 and where they came from.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Classification {
    /// The file read (empty when built in memory).
    pub path: PathBuf,
    /// The `#` header lines, without the `# `.
    pub provenance: Vec<String>,
    pub channels: Vec<ChaoticChannel>,
}

fn bad(path: &Path, line: usize, what: &str, msg: impl Into<String>) -> Error {
    Error::Input(InputError::invalid(path, Some(line), what, msg))
}

impl Classification {
    /// From an ensemble per test: the channels whose median member-vs-member RMS exceeds
    /// [`CHAOTIC_THRESHOLD`], largest first; `provenance` goes into the header.
    pub fn from_ensembles(ensembles: &[(u32, &Ensemble)], provenance: Vec<String>) -> Self {
        let mut channels = Vec::new();
        for &(test, en) in ensembles {
            for c in en.chaotic(CHAOTIC_THRESHOLD) {
                channels.push(ChaoticChannel {
                    test,
                    channel: c.name.clone(),
                    pair_rms_median: c.pair_rms.median,
                    pair_max_largest: c.pair_max.max,
                    ref_rms_median: c.ref_rms.map(|s| s.median),
                });
            }
        }
        Classification { path: PathBuf::new(), provenance, channels }
    }

    /// The file's text (see the module docs).
    pub fn render(&self) -> String {
        let mut s = String::new();
        for p in &self.provenance {
            s.push_str(&format!("# {p}\n"));
        }
        s.push_str("# test\tchannel\tmedian_pair_rms\tlargest_pair_max\tmedian_ref_rms\n");
        for c in &self.channels {
            let r = c.ref_rms_median.map(|v| format!("{v:.6e}")).unwrap_or_else(|| "-".into());
            s.push_str(&format!("Test{:02}\t{}\t{:.6e}\t{:.6e}\t{r}\n", c.test, c.channel, c.pair_rms_median, c.pair_max_largest));
        }
        s
    }

    /// Reads a classification file. Rows must name one of Tests 07-09 (the rule loosens no
    /// other deck) and carry a median pair RMS above the threshold; errors name file and line.
    pub fn read(path: &Path) -> crate::Result<Self> {
        let text = crate::input::grammar::read_text_limited(path, 1 << 20)?;
        Self::parse(path, &text)
    }

    pub fn parse(path: &Path, text: &str) -> crate::Result<Self> {
        let mut out = Classification { path: path.to_path_buf(), ..Default::default() };
        for (i, line) in text.lines().enumerate() {
            let n = i + 1;
            let line = line.trim_end_matches('\r');
            if let Some(p) = line.strip_prefix('#') {
                out.provenance.push(p.trim().to_string());
                continue;
            }
            if line.trim().is_empty() {
                continue;
            }
            let f: Vec<&str> = line.split('\t').map(str::trim).collect();
            if f.len() != 5 {
                return Err(bad(path, n, "row", format!("wants 5 tab-separated fields (test, channel, median_pair_rms, largest_pair_max, median_ref_rms), found {}", f.len())));
            }
            let test = f[0]
                .strip_prefix("Test")
                .and_then(|t| t.parse::<u32>().ok())
                .ok_or_else(|| bad(path, n, "test", format!("(TestNN) expected, found \"{}\"", f[0])))?;
            if !LOOSENED_TESTS.contains(&test) {
                return Err(bad(path, n, "test", format!("{}: only the chaotic channels of Tests 07-09 may be held to 2% RMS / 10% max", f[0])));
            }
            let num = |k: usize, what: &str| {
                f[k].parse::<f64>().ok().filter(|v| v.is_finite() && *v >= 0.0).ok_or_else(|| bad(path, n, what, format!("(a non-negative number) expected, found \"{}\"", f[k])))
            };
            let pair_rms_median = num(2, "median_pair_rms")?;
            if pair_rms_median <= CHAOTIC_THRESHOLD {
                return Err(bad(path, n, "median_pair_rms", format!("{pair_rms_median:e} is not above the 0.1% of range that makes {} chaotic", f[1])));
            }
            let pair_max_largest = num(3, "largest_pair_max")?;
            let ref_rms_median = if f[4] == "-" { None } else { Some(num(4, "median_ref_rms")?) };
            out.channels.push(ChaoticChannel { test, channel: f[1].to_string(), pair_rms_median, pair_max_largest, ref_rms_median });
        }
        Ok(out)
    }

    /// Whether `channel` of `test` is classified chaotic (names ignore case, as compare does).
    pub fn is_chaotic(&self, test: u32, channel: &str) -> bool {
        LOOSENED_TESTS.contains(&test) && self.channels.iter().any(|c| c.test == test && c.channel.eq_ignore_ascii_case(channel))
    }

    /// The tolerance of `channel` in `test`.
    pub fn tolerance(&self, test: u32, channel: &str) -> Tolerance {
        if self.is_chaotic(test, channel) {
            CHAOTIC
        } else {
            STRICT
        }
    }

    /// The chaotic channels of one test.
    pub fn of_test(&self, test: u32) -> Vec<&str> {
        self.channels.iter().filter(|c| c.test == test && LOOSENED_TESTS.contains(&test)).map(|c| c.channel.as_str()).collect()
    }
}

/// A comparison judged channel by channel with the rule: the channels beyond their tolerance.
#[derive(Debug, Clone, PartialEq)]
pub struct Verdict<'a> {
    pub pass: bool,
    /// Channels beyond their own tolerance.
    pub failing: Vec<&'a ChannelStats>,
    /// Channels held to the chaotic tolerance.
    pub loosened: Vec<&'a ChannelStats>,
}

/// Judges `c` (computed with any tolerances: only its RMS and maximum are used) channel by
/// channel with `rule` for CertTest `test`. Missing channels, problems, an uncovered span or a
/// NaN mismatch fail as in [`Comparison::passed`].
pub fn judge<'a>(c: &'a Comparison, test: u32, rule: &Classification) -> Verdict<'a> {
    let mut failing = Vec::new();
    let mut loosened = Vec::new();
    for ch in &c.channels {
        let tol = rule.tolerance(test, &ch.name);
        if tol != STRICT {
            loosened.push(ch);
        }
        let ok = ch.nan_mismatches == 0 && ch.rms_rel <= tol.rms && ch.max_rel <= tol.max;
        if !ok {
            failing.push(ch);
        }
    }
    let pass = failing.is_empty()
        && c.problems.is_empty()
        && c.missing.is_empty()
        && c.time.samples > 0
        && (c.options.allow_partial || c.time.not_covered == 0);
    Verdict { pass, failing, loosened }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rule() -> Classification {
        Classification {
            channels: vec![ChaoticChannel { test: 8, channel: "YawBrRAyp".into(), pair_rms_median: 0.0099, pair_max_largest: 0.06, ref_rms_median: None }],
            ..Default::default()
        }
    }

    #[test]
    fn only_listed_channels_of_07_09_are_loosened() {
        let r = rule();
        assert_eq!(r.tolerance(8, "yawbrrayp"), CHAOTIC);
        assert_eq!(r.tolerance(8, "YawBrRAxp"), STRICT);
        assert_eq!(r.tolerance(13, "YawBrRAyp"), STRICT);
        // A row for another test, built in memory, still loosens nothing.
        let mut r = r;
        r.channels.push(ChaoticChannel { test: 13, channel: "RotSpeed".into(), pair_rms_median: 0.01, pair_max_largest: 0.05, ref_rms_median: None });
        assert_eq!(r.tolerance(13, "RotSpeed"), STRICT);
        assert!(r.of_test(13).is_empty());
    }

    #[test]
    fn file_round_trips_and_refuses_other_tests() {
        let mut r = rule();
        r.provenance = vec!["written by a test".into()];
        let text = r.render();
        let back = Classification::parse(Path::new("c.tsv"), &text).unwrap();
        assert_eq!(back.channels.len(), 1);
        assert_eq!(back.channels[0].channel, "YawBrRAyp");
        assert_eq!(back.provenance[0], "written by a test");
        let e = Classification::parse(Path::new("c.tsv"), "# x\nTest13\tRotSpeed\t1e-2\t5e-2\t-\n").unwrap_err().to_string();
        assert!(e.contains("c.tsv:2") && e.contains("Tests 07-09"), "{e}");
        let e = Classification::parse(Path::new("c.tsv"), "Test08\tRotSpeed\t1e-4\t5e-2\t-\n").unwrap_err().to_string();
        assert!(e.contains("c.tsv:1") && e.contains("not above"), "{e}");
    }
}
