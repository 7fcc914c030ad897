//! Mode tracking across the operating points of a Campbell diagram: each point's modes are
//! paired with the tracks of the point before by an optimal assignment (Kuhn-Munkres, the
//! shortest-augmenting-path form of Jonker and Volgenant) on a cost made of the complex modal
//! assurance criterion (MAC) of the MBC-transformed eigenvectors and of the frequency's
//! departure from its extrapolation along the track. The optimum is over all pairs at once, so
//! two nearly equal modes cannot swap because one pair happened to be looked at first, as they
//! could with a greedy largest-MAC-first pairing.

use nalgebra::Complex;
use serde::Serialize;

use super::mbc::Eigen;

/// Below this complex MAC a mode is not taken for the continuation of a track: it starts its own.
/// Under 0.5 on purpose: a parked rotor's standing cosine (or sine) mode and the whirling mode
/// (cosine ± i sine) it becomes once the rotor turns have a complex MAC of exactly 0.5 with
/// each other, so that the split into backward and forward whirl is decided by frequency.
pub const MAC_MIN: f64 = 0.3;

/// Weight of the relative frequency departure |f - f_pred| / f_pred against 1 - MAC: a 1%
/// departure from the extrapolated frequency costs as much as 0.05 of MAC.
pub const FREQ_WEIGHT: f64 = 5.0;

/// One tracked mode: its name (from the point it is last seen at) and per operating point its
/// natural frequency (Hz) and damping ratio, `None` where it was not found.
#[derive(Debug, Clone, Serialize)]
pub struct TrackedMode {
    pub name: String,
    pub frequency_hz: Vec<Option<f64>>,
    pub damping_ratio: Vec<Option<f64>>,
}

/// The complex MAC of two eigenvectors (Allemang): |a^H b|^2 / ((a^H a)(b^H b)); 1 for the same
/// shape up to a complex factor, 0 for orthogonal ones.
pub fn complex_mac(a: &[Complex<f64>], b: &[Complex<f64>]) -> f64 {
    let ab: Complex<f64> = a.iter().zip(b).map(|(x, y)| x.conj() * y).sum();
    let aa: f64 = a.iter().map(|x| x.norm_sqr()).sum();
    let bb: f64 = b.iter().map(|x| x.norm_sqr()).sum();
    if aa > 0.0 && bb > 0.0 {
        ab.norm_sqr() / (aa * bb)
    } else {
        0.0
    }
}

/// A cost no allowed pair reaches: the pair is forbidden.
const FORBIDDEN: f64 = 1.0e6;

/// The minimum-cost assignment of rows to columns of a rectangular cost matrix (rows <= columns
/// or not): `result[i]` is the column of row i, `None` when there are more rows than columns
/// and row i is left over. Kuhn-Munkres by shortest augmenting paths with potentials
/// (Jonker-Volgenant), O(n^3).
pub fn assign(cost: &[Vec<f64>]) -> Vec<Option<usize>> {
    let rows = cost.len();
    let cols = cost.first().map_or(0, Vec::len);
    let n = rows.max(cols);
    if n == 0 {
        return vec![None; rows];
    }
    // Square, padded with zero cost (a padded row or column is "unassigned").
    let c = |i: usize, j: usize| if i < rows && j < cols { cost[i][j] } else { 0.0 };
    // 1-based potentials and matching as in the classical formulation; p[j] = row of column j.
    let (mut u, mut v) = (vec![0.0; n + 1], vec![0.0; n + 1]);
    let mut p = vec![0usize; n + 1];
    let mut way = vec![0usize; n + 1];
    for i in 1..=n {
        p[0] = i;
        let mut j0 = 0;
        let mut minv = vec![f64::INFINITY; n + 1];
        let mut used = vec![false; n + 1];
        loop {
            used[j0] = true;
            let i0 = p[j0];
            let mut delta = f64::INFINITY;
            let mut j1 = 0;
            for j in 1..=n {
                if !used[j] {
                    let cur = c(i0 - 1, j - 1) - u[i0] - v[j];
                    if cur < minv[j] {
                        minv[j] = cur;
                        way[j] = j0;
                    }
                    if minv[j] < delta {
                        delta = minv[j];
                        j1 = j;
                    }
                }
            }
            for j in 0..=n {
                if used[j] {
                    u[p[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            j0 = j1;
            if p[j0] == 0 {
                break;
            }
        }
        loop {
            let j1 = way[j0];
            p[j0] = p[j1];
            j0 = j1;
            if j0 == 0 {
                break;
            }
        }
    }
    let mut out = vec![None; rows];
    for j in 1..=n {
        let i = p[j];
        if i >= 1 && i <= rows && j <= cols {
            out[i - 1] = Some(j - 1);
        }
    }
    out
}

/// The relative departure of frequency `f` at the point at `x` from what the track leads one to
/// expect: linear extrapolation from its last two points. With one point only, its frequency;
/// for a cosine or sine mode (`cyclic`) also that frequency ± the change of 1P, since in the
/// fixed frame a cyclic mode's frequency moves by the rotor speed as it whirls (MBC3, Bir,
/// NREL/TP-500-42553), the nearest of the three counting. `p`: the point of `f`.
fn departure(xs: &[f64], rpm: &[f64], track: &[Option<f64>], last: usize, p: usize, cyclic: bool, f: f64) -> f64 {
    let x = xs[p];
    let fl = track[last].unwrap_or(0.0);
    let prev = (0..last).rev().find(|&k| track[k].is_some());
    let rel = |fp: f64| (f - fp).abs() / fp.abs().max(1e-3);
    match prev {
        Some(k) if xs[last] != xs[k] => rel(fl + (fl - track[k].unwrap_or(fl)) * (x - xs[last]) / (xs[last] - xs[k])),
        _ if cyclic => {
            let dp = (rpm[p] - rpm[last]).abs() / 60.0;
            rel(fl).min(rel(fl + dp)).min(rel(fl - dp))
        }
        _ => rel(fl),
    }
}

/// The MBC base name of a cosine or sine coordinate name ("rotor sine 1st flapwise" gives
/// "1st flapwise"), `None` for a collective or fixed-frame one.
fn cyclic_base(name: &str) -> Option<&str> {
    name.strip_prefix("rotor cosine ").or_else(|| name.strip_prefix("rotor sine "))
}

/// Whether mode `k` of `e` whirls in the cosine and sine coordinates of `base` (the partner
/// moving at least half as far as the larger), and which way. With q_b = q_c cos(psi_b) +
/// q_s sin(psi_b) and (q_c, q_s) = Re((c, s) e^(i w t)), s = -i c makes q_b = |c| cos(w t -
/// psi_b): a pattern turning with the rotor, seen at w - Omega on the blades (forward whirl);
/// s = +i c turns against it (backward whirl, w + Omega on the blades). Bir,
/// NREL/TP-500-42553, section 3.
pub fn whirl(e: &Eigen, k: usize, base: &str) -> Option<&'static str> {
    let m = &e.modes[k];
    let find = |n: String| e.coordinates.iter().position(|c| *c == n);
    let (ic, is) = (find(format!("rotor cosine {base}"))?, find(format!("rotor sine {base}"))?);
    let (c, s) = (*m.shape_c.get(ic)?, *m.shape_c.get(is)?);
    if c.norm().min(s.norm()) < 0.5 * c.norm().max(s.norm()) {
        return None;
    }
    Some(if (s / c).im > 0.0 { "backward" } else { "forward" })
}

/// How purely mode `k` of `e` is what its name says: the share of its displacement magnitudes
/// in its largest-participation coordinate, or for a cosine or sine coordinate in the cosine
/// and sine pair together (a whirl moves both).
pub fn purity(e: &Eigen, k: usize) -> f64 {
    let m = &e.modes[k];
    let total: f64 = m.shape.iter().sum();
    let pair = cyclic_base(&m.name).and_then(|b| {
        let find = |n: String| e.coordinates.iter().position(|c| *c == n);
        let (ic, is) = (find(format!("rotor cosine {b}"))?, find(format!("rotor sine {b}"))?);
        Some(m.shape.get(ic)? + m.shape.get(is)?)
    });
    match pair {
        Some(p) if total > 0.0 => p / total,
        _ => m.participation,
    }
}

/// Tracks the modes of `points` (at abscissae `xs`, rotor speeds or wind speeds; rotor speed
/// `rpm` at each, for the 1P shift of cyclic modes): at each point the
/// tracks seen at the point before are assigned to its modes at least total cost
/// (1 - complex MAC) + [`FREQ_WEIGHT`] |f - f_pred| / f_pred ([`departure`]), pairs under [`MAC_MIN`] being
/// forbidden; a mode left unassigned starts a new track. A track not continued at a point ends
/// there. Tracks are named at the point where their mode is purest ([`purity`]; the later point
/// on a tie; a parked rotor's point only when the track has no other): a parked rotor's nearly
/// equal collective, cosine and sine modes mix, and so do modes that couple near a flutter
/// boundary, so neither the first nor the last point names a track reliably. The name is that mode's largest participation, or its backward or forward
/// whirl ([`whirl`]) when that is a cosine or sine coordinate (numbered when the name is taken).
pub fn track(xs: &[f64], rpm: &[f64], points: &[Eigen]) -> Vec<TrackedMode> {
    let n = points.len();
    let mut tracks: Vec<TrackedMode> = Vec::new();
    // Per track: every (point, mode) it holds, in point order (never empty).
    let mut members: Vec<Vec<(usize, usize)>> = Vec::new();
    let last = |m: &[(usize, usize)]| m[m.len() - 1];
    for (p, e) in points.iter().enumerate() {
        let live: Vec<usize> = (0..tracks.len()).filter(|&t| p > 0 && last(&members[t]).0 == p - 1).collect();
        let cost: Vec<Vec<f64>> = live
            .iter()
            .map(|&t| {
                let (lp, lm) = last(&members[t]);
                let prev = &points[lp].modes[lm];
                let (fp, fm) = members[t][0];
                let cyclic = cyclic_base(&points[fp].modes[fm].name).is_some();
                e.modes
                    .iter()
                    .map(|m| {
                        let mac = complex_mac(&prev.shape_c, &m.shape_c);
                        if mac < MAC_MIN {
                            FORBIDDEN
                        } else {
                            (1.0 - mac) + FREQ_WEIGHT * departure(xs, rpm, &tracks[t].frequency_hz, lp, p, cyclic, m.natural_hz)
                        }
                    })
                    .collect()
            })
            .collect();
        let mut mode_of: Vec<Option<usize>> = vec![None; e.modes.len()];
        for (r, col) in assign(&cost).into_iter().enumerate() {
            if let Some(k) = col {
                if cost[r][k] < FORBIDDEN {
                    mode_of[k] = Some(live[r]);
                }
            }
        }
        for (k, m) in e.modes.iter().enumerate() {
            let t = match mode_of[k] {
                Some(t) => t,
                None => {
                    tracks.push(TrackedMode { name: String::new(), frequency_hz: vec![None; n], damping_ratio: vec![None; n] });
                    members.push(Vec::new());
                    tracks.len() - 1
                }
            };
            members[t].push((p, k));
            tracks[t].frequency_hz[p] = Some(m.natural_hz);
            tracks[t].damping_ratio[p] = Some(m.damping_ratio);
        }
    }
    // Names: at the purest point, the mode's largest participation, or its whirl and direction
    // when that is a cosine or sine coordinate and the mode whirls in it.
    for t in 0..tracks.len() {
        // A parked rotor's point names a track only when nothing else does.
        let score = |p: usize, k: usize| purity(&points[p], k) + if points[p].rot_speed != 0.0 { 1.0 } else { 0.0 };
        // max_by keeps the last of equal maxima: the later point on a tie.
        let (np, nm) = members[t].iter().copied().max_by(|a, b| score(a.0, a.1).total_cmp(&score(b.0, b.1))).unwrap_or(members[t][0]);
        let name_there = &points[np].modes[nm].name;
        let base = match cyclic_base(name_there).and_then(|b| Some((b, whirl(&points[np], nm, b)?))) {
            Some((b, dir)) => format!("rotor {b} {dir} whirl"),
            None => name_there.clone(),
        };
        let mut name = base.clone();
        let mut i = 2;
        while tracks[..t].iter().any(|x| x.name == name) {
            name = format!("{base} ({i})");
            i += 1;
        }
        tracks[t].name = name;
    }
    tracks
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lin::mbc::Mode;

    fn c(re: f64, im: f64) -> Complex<f64> {
        Complex::new(re, im)
    }

    #[test]
    fn assignment_is_optimal() {
        // The greedy choice (0,0) = 1 forces (1,1) = 10: total 11; the optimum is 2 + 3 = 5.
        let cost = vec![vec![1.0, 2.0], vec![3.0, 10.0]];
        assert_eq!(assign(&cost), vec![Some(1), Some(0)]);
        // Rectangular both ways.
        assert_eq!(assign(&[vec![5.0, 1.0, 3.0]]), vec![Some(1)]);
        assert_eq!(assign(&[vec![5.0], vec![1.0], vec![3.0]]), vec![None, Some(0), None]);
        // Against all permutations of a 4x4.
        let m: Vec<Vec<f64>> = (0..4).map(|i| (0..4).map(|j| ((i * 7 + j * 3) % 5) as f64 + 0.1 * (i * j) as f64).collect()).collect();
        let a = assign(&m);
        let total: f64 = a.iter().enumerate().map(|(i, j)| m[i][j.unwrap()]).sum();
        let mut best = f64::INFINITY;
        let mut perm = [0, 1, 2, 3];
        permute(&mut perm, 0, &mut |p| best = best.min((0..4).map(|i| m[i][p[i]]).sum()));
        assert!((total - best).abs() < 1e-12, "{total} vs {best}");
    }

    fn permute(a: &mut [usize; 4], k: usize, f: &mut impl FnMut(&[usize; 4])) {
        if k == 4 {
            f(a);
            return;
        }
        for i in k..4 {
            a.swap(k, i);
            permute(a, k + 1, f);
            a.swap(k, i);
        }
    }

    #[test]
    fn complex_mac_sees_phase() {
        let a = [c(1.0, 0.0), c(0.0, 1.0)];
        let b = [c(0.0, 2.0), c(-2.0, 0.0)]; // 2i a: the same mode
        let d = [c(1.0, 0.0), c(0.0, -1.0)]; // same magnitudes, opposite phase: the other whirl
        assert!((complex_mac(&a, &b) - 1.0).abs() < 1e-12);
        assert!(complex_mac(&a, &d) < 1e-12);
    }

    fn mode(name: &str, hz: f64, shape: Vec<Complex<f64>>) -> Mode {
        Mode { natural_hz: hz, damped_hz: hz, damping_ratio: 0.01, name: name.into(), participation: 1.0, shape: shape.iter().map(|x| x.norm()).collect(), shape_c: shape }
    }

    fn point(modes: Vec<Mode>) -> Eigen {
        Eigen { states: 4, azimuth_steps: 1, rot_speed: 0.0, coordinates: vec!["a".into(), "b".into()], modes }
    }

    /// Two nearly equal modes whose shapes mix from one point to the next: the largest MAC pairs
    /// A with the mode at B's frequency, so a greedy largest-MAC-first pairing would swap them
    /// (and then A's former partner to B); the assignment keeps both on their frequencies.
    #[test]
    fn two_close_modes_do_not_swap() {
        let p0 = point(vec![mode("A", 1.228, vec![c(1.0, 0.0), c(0.30, 0.0)]), mode("B", 1.258, vec![c(0.45, 0.0), c(1.0, 0.0)])]);
        let x = vec![c(1.0, 0.0), c(0.78, 0.0)];
        let y = vec![c(0.97, 0.0), c(0.55, 0.0)];
        let p1 = point(vec![mode("x", 1.229, x.clone()), mode("y", 1.257, y.clone())]);
        let (a, b) = (&p0.modes[0].shape_c, &p0.modes[1].shape_c);
        let macs = [complex_mac(a, &x), complex_mac(a, &y), complex_mac(b, &x), complex_mac(b, &y)];
        // The greedy pairing's first pick: (A, y), the largest MAC of the four, all above MAC_MIN.
        assert!(macs[1] > macs[0] && macs[1] > macs[2] && macs[1] > macs[3] && macs.iter().all(|&m| m > MAC_MIN), "{macs:?}");
        let t = track(&[0.0, 2.0], &[0.0, 2.0], &[p0, p1]);
        assert_eq!(t.len(), 2, "{t:?}");
        assert_eq!(t[0].frequency_hz, vec![Some(1.228), Some(1.229)]);
        assert_eq!(t[1].frequency_hz, vec![Some(1.258), Some(1.257)]);
    }

    /// A mode unlike every earlier one starts its own track; a track not found at a point ends.
    #[test]
    fn unmatched_modes_start_tracks() {
        let p0 = point(vec![mode("A", 1.0, vec![c(1.0, 0.0), c(0.0, 0.0)])]);
        let p1 = point(vec![mode("A", 1.01, vec![c(0.0, 0.0), c(1.0, 0.0)])]);
        let t = track(&[0.0, 1.0], &[0.0, 1.0], &[p0, p1]);
        assert_eq!(t.len(), 2);
        assert_eq!(t[1].name, "A (2)");
        assert_eq!(t[0].frequency_hz, vec![Some(1.0), None]);
    }
}
