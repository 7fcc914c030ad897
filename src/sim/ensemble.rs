//! Ensembles of a deck: how far do faithful runs land from each other?
//!
//! The unperturbed run (k = 0) and N members whose initial state differs by k x scale
//! (k = 1..N, a [`Perturbation`] of the rotor speed or the azimuth) run one after the other.
//! The default, azimuth + k 1e-6 rad (k = 1..50: 2 to 100 single-precision rounding steps of
//! an azimuth near 4.7 rad, the references' build; a 0.003 deg phase at most), parts every
//! member of Test08 from the unperturbed run before its first output row. Smaller steps leave
//! members on the unperturbed run's trajectory for part of the run or all of it (rotor speed x
//! (1 + k 1e-9) on Test08: 15 of 20 members part at 11-15 s, 5 never); past about 1e-4 rad of
//! azimuth or 1e-6 of rotor speed (a phase drift) the change itself starts to show in the scores. Each run's `.out` is
//! scored against a reference `.out` as the scoreboard scores it (post::compare on the printed
//! file), and every pair of runs is compared at full f64 precision (the `.out` channels kept in
//! memory). On a non-chaotic deck the runs agree to about the perturbation; on a chaotic one
//! they part as two builds differing only in floating-point mode do, and the spread is the
//! closest a faithful port can be expected to get.

use std::path::Path;

use serde::Serialize;

use super::driver::{run_deck, Perturbation, RunOptions};
use crate::output::out_file::OutFile;
use crate::post::compare::{compare, CompareOptions, Comparison};

/// What the members perturb.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub enum PerturbWhat {
    /// The initial (or fixed) rotor speed, relatively: x (1 + k scale).
    RotSpeed,
    /// The initial azimuth: + k scale rad.
    #[default]
    Azimuth,
}

/// The ensemble's size, perturbation and scoring tolerances.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EnsembleOptions {
    /// N, the perturbed members (the unperturbed run comes on top).
    pub members: usize,
    pub what: PerturbWhat,
    /// Member k's perturbation is k x scale (relative, or rad for the azimuth).
    pub scale: f64,
    /// Tolerances and range floors of every comparison (the scoreboard's by default).
    pub compare: CompareOptions,
    /// A member has parted from the unperturbed run once some channel differs from it by more
    /// than this fraction of range (default 1e-3).
    pub part_at: f64,
}

impl Default for EnsembleOptions {
    fn default() -> Self {
        EnsembleOptions { members: 20, what: PerturbWhat::Azimuth, scale: 1e-6, compare: CompareOptions::default(), part_at: 1e-3 }
    }
}

impl EnsembleOptions {
    /// Member k's perturbation (none for k = 0).
    pub fn perturbation(&self, k: usize) -> Perturbation {
        let d = k as f64 * self.scale;
        match self.what {
            PerturbWhat::RotSpeed => Perturbation { rot_speed_rel: d, ..Default::default() },
            PerturbWhat::Azimuth => Perturbation { azimuth: d, ..Default::default() },
        }
    }
}

/// Minimum, median (the mean of the two middle values for an even count) and maximum.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Spread {
    pub min: f64,
    pub median: f64,
    pub max: f64,
}

impl Spread {
    /// None for no values.
    pub fn of(values: &[f64]) -> Option<Spread> {
        if values.is_empty() {
            return None;
        }
        let mut v = values.to_vec();
        v.sort_by(f64::total_cmp);
        let n = v.len();
        let median = if n % 2 == 1 { v[n / 2] } else { 0.5 * (v[n / 2 - 1] + v[n / 2]) };
        Some(Spread { min: v[0], median, max: v[n - 1] })
    }
}

/// The worst channels of one comparison: the largest RMS and maximum differences over the
/// channels (fractions of range, as the scoreboard reports them) and the verdict.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Worst {
    pub rms: f64,
    pub rms_channel: String,
    pub max: f64,
    pub max_channel: String,
    pub pass: bool,
}

impl Worst {
    pub fn of(c: &Comparison) -> Worst {
        let mut w = Worst { rms: 0.0, rms_channel: String::new(), max: 0.0, max_channel: String::new(), pass: c.passed() };
        for ch in &c.channels {
            // Written so that a NaN score counts as worst, as in the scoreboard.
            if !(ch.rms_rel <= w.rms) {
                w.rms = ch.rms_rel;
                w.rms_channel = ch.name.clone();
            }
            if !(ch.max_rel <= w.max) {
                w.max = ch.max_rel;
                w.max_channel = ch.name.clone();
            }
        }
        w
    }
}

/// One output channel across the ensemble (fractions of range).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChannelSpread {
    pub name: String,
    /// Member against member: RMS and maximum differences over every pair of runs.
    pub pair_rms: Spread,
    pub pair_max: Spread,
    /// Against the reference: over the N members, and the unperturbed run's.
    pub ref_rms: Option<Spread>,
    pub ref_max: Option<Spread>,
    pub base_ref_rms: Option<f64>,
    pub base_ref_max: Option<f64>,
}

/// The result of [`run_ensemble`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Ensemble {
    pub options: EnsembleOptions,
    /// The unperturbed run against the reference (the scoreboard's score), if one was given.
    pub base: Option<Worst>,
    /// Members k = 1..N against the reference (empty without one).
    pub members: Vec<Worst>,
    /// The worst channel of each pair of the N + 1 runs (full precision).
    pub pair_rms: Spread,
    pub pair_max: Spread,
    /// The time of the first output row (TStart), s.
    pub start: f64,
    /// When each member parted from the unperturbed run (s; None if it never did, see
    /// [`EnsembleOptions::part_at`]).
    pub part_times: Vec<Option<f64>>,
    /// Per channel, in the `.out` order.
    pub channels: Vec<ChannelSpread>,
}

impl Ensemble {
    /// The members' worst RMS and maximum against the reference.
    pub fn member_rms(&self) -> Option<Spread> {
        Spread::of(&self.members.iter().map(|m| m.rms).collect::<Vec<_>>())
    }
    pub fn member_max(&self) -> Option<Spread> {
        Spread::of(&self.members.iter().map(|m| m.max).collect::<Vec<_>>())
    }
    /// Members within the tolerances against the reference.
    pub fn members_passing(&self) -> usize {
        self.members.iter().filter(|m| m.pass).count()
    }
    /// Members whose worst RMS against the reference is below the unperturbed run's.
    pub fn members_below_base(&self) -> Option<usize> {
        self.base.as_ref().map(|b| self.members.iter().filter(|m| m.rms < b.rms).count())
    }
    /// The members that parted from the unperturbed run, and when.
    pub fn part_time(&self) -> (usize, Option<Spread>) {
        let t: Vec<f64> = self.part_times.iter().flatten().copied().collect();
        (t.len(), Spread::of(&t))
    }
    /// Channels whose median member-vs-member RMS exceeds `threshold`, largest first.
    pub fn chaotic(&self, threshold: f64) -> Vec<&ChannelSpread> {
        let mut v: Vec<&ChannelSpread> = self.channels.iter().filter(|c| c.pair_rms.median > threshold).collect();
        v.sort_by(|a, b| b.pair_rms.median.total_cmp(&a.pair_rms.median));
        v
    }
}

/// Runs `deck` N + 1 times into `out_dir` (each run overwrites the last's files) and scores
/// the runs against `reference` and each other (see the module docs). A member that fails
/// stops the ensemble with its error, the member named.
pub fn run_ensemble(deck: &Path, reference: Option<&OutFile>, out_dir: &Path, opts: &EnsembleOptions) -> crate::Result<Ensemble> {
    let mut series = Vec::with_capacity(opts.members + 1);
    let mut vs_ref: Vec<Comparison> = Vec::new();
    for k in 0..=opts.members {
        let ro = RunOptions { out_dir: Some(out_dir.to_path_buf()), perturbation: opts.perturbation(k), keep_series: true, ..Default::default() };
        let outcome = run_deck(deck, &ro).map_err(|e| match e {
            crate::Error::Sim(mut s) => {
                s.reason = format!(
                    "{} (ensemble member {k}: rotor speed x (1 + {:e}), azimuth + {:e} rad)",
                    s.reason, ro.perturbation.rot_speed_rel, ro.perturbation.azimuth
                );
                crate::Error::Sim(s)
            }
            e => e,
        })?;
        if let Some(r) = reference {
            vs_ref.push(compare(r, &OutFile::read(&outcome.out_file)?, &opts.compare));
        }
        series.push(outcome.series.ok_or_else(|| crate::Error::Unsupported("run_deck kept no series".into()))?);
    }

    let nch = series[0].names.len() - 1;
    let (mut pair_rms, mut pair_max) = (Vec::new(), Vec::new());
    let mut ch_rms = vec![Vec::new(); nch];
    let mut ch_max = vec![Vec::new(); nch];
    let mut part_times = Vec::new();
    for i in 0..series.len() {
        for j in i + 1..series.len() {
            let c = compare(&series[i], &series[j], &opts.compare);
            let w = Worst::of(&c);
            pair_rms.push(w.rms);
            pair_max.push(w.max);
            if i == 0 {
                part_times.push(part_time(&series[0], &series[j], &c, opts.part_at));
            }
            // Same deck, same OutList: channel n of the comparison is column n + 1.
            for (n, ch) in c.channels.iter().enumerate().take(nch) {
                ch_rms[n].push(ch.rms_rel);
                ch_max[n].push(ch.max_rel);
            }
        }
    }
    let zero = Spread { min: 0.0, median: 0.0, max: 0.0 };
    let channels = (0..nch)
        .map(|n| {
            let name = series[0].names[n + 1].clone();
            // The k-th channel of this name matches the reference's k-th (post::compare's rule).
            let occurrence = series[0].names[1..=n].iter().filter(|m| m.eq_ignore_ascii_case(&name)).count();
            let find = |c: &Comparison| c.channels.iter().filter(|ch| ch.name.eq_ignore_ascii_case(&name)).nth(occurrence).cloned();
            let members: Vec<_> = vs_ref.iter().skip(1).filter_map(find).collect();
            let base = vs_ref.first().and_then(find);
            ChannelSpread {
                name,
                pair_rms: Spread::of(&ch_rms[n]).unwrap_or(zero),
                pair_max: Spread::of(&ch_max[n]).unwrap_or(zero),
                ref_rms: Spread::of(&members.iter().map(|c| c.rms_rel).collect::<Vec<_>>()),
                ref_max: Spread::of(&members.iter().map(|c| c.max_rel).collect::<Vec<_>>()),
                base_ref_rms: base.as_ref().map(|c| c.rms_rel),
                base_ref_max: base.as_ref().map(|c| c.max_rel),
            }
        })
        .collect();
    Ok(Ensemble {
        options: *opts,
        base: vs_ref.first().map(Worst::of),
        members: vs_ref.iter().skip(1).map(Worst::of).collect(),
        pair_rms: Spread::of(&pair_rms).unwrap_or(zero),
        pair_max: Spread::of(&pair_max).unwrap_or(zero),
        start: series[0].columns[0].first().copied().unwrap_or(f64::NAN),
        part_times,
        channels,
    })
}

/// The first time at which some channel of `b` differs from `a`'s by more than `frac` of the
/// range `c` (their comparison) normalises it by; same deck, so the same grid and channels.
fn part_time(a: &OutFile, b: &OutFile, c: &Comparison, frac: f64) -> Option<f64> {
    let rows = a.columns[0].len().min(b.columns[0].len());
    (0..rows).find(|&s| c.channels.iter().enumerate().any(|(n, ch)| (b.columns[n + 1][s] - a.columns[n + 1][s]).abs() > frac * ch.norm)).map(|s| a.columns[0][s])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spread_of_odd_even_and_empty() {
        assert_eq!(Spread::of(&[3.0, 1.0, 2.0]), Some(Spread { min: 1.0, median: 2.0, max: 3.0 }));
        assert_eq!(Spread::of(&[4.0, 1.0, 2.0, 3.0]), Some(Spread { min: 1.0, median: 2.5, max: 4.0 }));
        assert_eq!(Spread::of(&[]), None);
    }

    #[test]
    fn member_perturbations_grow_with_k() {
        let o = EnsembleOptions::default();
        assert!(o.perturbation(0).is_zero());
        assert_eq!(o.perturbation(3), Perturbation { rot_speed_rel: 0.0, azimuth: 3.0 * 1e-6 });
        let a = EnsembleOptions { what: PerturbWhat::RotSpeed, scale: 1e-9, ..o };
        assert_eq!(a.perturbation(2), Perturbation { rot_speed_rel: 2.0 * 1e-9, azimuth: 0.0 });
    }
}
