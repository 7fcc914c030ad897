//! Tower effects on the wind (AeroDyn AD_WindVelocityWithDisturbance): the AeroDyn 12 tower
//! shadow (TwrShad, ShadHWid, T_Shad_Refpt) and the NEWTOWER influence model (GetTwrInfluence,
//! GetTwrSectProp) with its tower drag file.

use super::airfoil::{locate_bin, mpi2pi};
use super::bem::reynolds;
use super::params::{TowerDragTable, TowerModel};
use std::f64::consts::{FRAC_PI_2, PI};

/// The precomputed tower model.
#[derive(Debug, Clone, PartialEq)]
pub enum Tower {
    /// TShadC1 = ShadHWid / sqrt|T_Shad_Refpt|, TShadC2 = TwrShad * sqrt|T_Shad_Refpt|.
    Shadow { c1: f64, c2: f64 },
    Influence { potential: bool, shadow: bool, table: Option<TowerDragTable> },
}

impl Tower {
    pub fn new(model: &TowerModel) -> Self {
        match model {
            TowerModel::Shadow { twr_shad, shad_hwid, t_shad_refpt } => {
                let root = t_shad_refpt.abs().sqrt();
                Tower::Shadow { c1: shad_hwid / root, c2: twr_shad * root }
            }
            TowerModel::Influence { potential, shadow, table } => {
                Tower::Influence { potential: *potential, shadow: *shadow, table: table.clone() }
            }
        }
    }

    /// Applies the tower effect to the undisturbed wind `v` at `p` (AeroDyn coordinates).
    /// `ref_ht` is AeroDyn's HH. `strike_warned` latches the tower-strike warning.
    #[inline(always)]
    pub fn disturb(&self, v: &mut [f64; 3], p: &[f64; 3], ref_ht: f64, kin_visc: f64, strike_warned: &mut bool) {
        match self {
            Tower::Shadow { c1, c2 } => {
                if *c2 > 0.0 && (v[0] != 0.0 || v[1] != 0.0) {
                    let phi = v[1].atan2(v[0]);
                    let theta = p[1].atan2(p[0]);
                    let angle = mpi2pi((theta - phi).abs()).abs();
                    // Only points downwind of the tower see the shadow.
                    if angle <= FRAC_PI_2 {
                        let radius = (p[0] * p[0] + p[1] * p[1]).sqrt();
                        let root_r = radius.sqrt();
                        let width = c1 * root_r;
                        if width > 0.0 {
                            let mut dist = radius * angle.sin();
                            if p[2] > ref_ht {
                                dist = (dist * dist + (p[2] - ref_ht).powi(2)).sqrt();
                            }
                            if width > dist {
                                let t = (FRAC_PI_2 * dist / width).cos();
                                let shadow = c2 / root_r * t * t;
                                v[0] *= 1.0 - shadow;
                                v[1] *= 1.0 - shadow;
                            }
                        }
                    }
                }
            }
            Tower::Influence { potential, shadow, table } => {
                let Some(table) = table else { return };
                if !potential && !shadow {
                    return;
                }
                influence(v, p, ref_ht, kin_visc, *potential, *shadow, table, strike_warned);
            }
        }
    }
}

/// InterpBin with end clamping.
fn interp_bin(x: f64, xs: &[f64], ys: &[f64]) -> (f64, usize) {
    let n = xs.len();
    let i = locate_bin(x, xs);
    if i == 0 {
        (ys[0], 0)
    } else if i >= n {
        (ys[n - 1], n)
    } else {
        let lo = i - 1;
        (ys[lo] + (ys[lo + 1] - ys[lo]) * (x - xs[lo]) / (xs[lo + 1] - xs[lo]), i)
    }
}

/// GetTwrSectProp: tower radius and drag coefficient at the height of `p`.
fn section(p: &[f64; 3], vel_hor: f64, ref_ht: f64, kin_visc: f64, t: &TowerDragTable) -> (f64, f64) {
    let ht = p[2] / ref_ht;
    let (w, n2) = interp_bin(ht, &t.height_fraction, &t.width);
    let rad = 0.5 * w;
    let nre = t.reynolds.len();
    let ncd = t.cd.first().map_or(0, |r| r.len());
    let nht = t.height_fraction.len();
    let cd = if nre == 1 {
        if ncd == 1 {
            t.cd[0][0]
        } else if nht == 1 {
            t.cd[0][t.cd_column[0] - 1]
        } else {
            // AeroDyn interpolates the first CD row over the height fractions here.
            let row: Vec<f64> = (0..nht).map(|i| t.cd[0][i.min(ncd - 1)]).collect();
            interp_bin(ht, &t.height_fraction, &row).0
        }
    } else {
        let re = reynolds(vel_hor, 2.0 * rad, kin_visc);
        let col = |c: usize| -> Vec<f64> { t.cd.iter().map(|r| r[c]).collect() };
        if ncd == 1 {
            interp_bin(re, &t.reynolds, &col(0)).0
        } else if nht == 1 {
            interp_bin(re, &t.reynolds, &col(t.cd_column[0] - 1)).0
        } else {
            let n1 = locate_bin(re, &t.reynolds).clamp(1, nre - 1) - 1;
            let p1 = ((re - t.reynolds[n1]) / (t.reynolds[n1 + 1] - t.reynolds[n1])).clamp(0.0, 1.0);
            let n2 = n2.clamp(1, nht - 1) - 1;
            let p2 = ((ht - t.height_fraction[n2]) / (t.height_fraction[n2 + 1] - t.height_fraction[n2])).clamp(0.0, 1.0);
            let c = |r: usize, k: usize| t.cd[r][k.min(ncd - 1)];
            let cd1 = c(n1, n2) + p1 * (c(n1 + 1, n2) - c(n1, n2));
            let cd2 = c(n1, n2 + 1) + p1 * (c(n1 + 1, n2 + 1) - c(n1, n2 + 1));
            cd1 + p2 * (cd2 - cd1)
        }
    };
    (rad, cd)
}

/// GetTwrInfluence.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn influence(
    v: &mut [f64; 3],
    p: &[f64; 3],
    ref_ht: f64,
    kin_visc: f64,
    potential: bool,
    shadow: bool,
    t: &TowerDragTable,
    strike_warned: &mut bool,
) {
    let zgrnd = p[2] - ref_ht;
    let v_total = (v[0] * v[0] + v[1] * v[1]).sqrt();
    if v_total <= 0.0 {
        return;
    }
    let (rad, cd) = section(p, v_total, ref_ht, kin_visc, t);
    let distance = (p[0] * p[0] + p[1] * p[1]).sqrt() / rad;
    if distance < 1.0 && zgrnd < 0.0 {
        if !*strike_warned {
            log::warn!("tower model temporarily disabled due to possible tower strike");
            *strike_warned = true;
        }
        return;
    }
    let phi = v[1].atan2(v[0]);
    let (sphi, cphi) = phi.sin_cos();
    let (mut xinf, mut yinf) = (1.0, 0.0);
    if potential {
        let yg = if zgrnd > 0.0 { (p[1] * p[1] + zgrnd * zgrnd).sqrt() } else { p[1] };
        let xw = (p[0] * cphi + yg * sphi) / rad;
        let yw = (yg * cphi - p[0] * sphi) / rad;
        let xt = xw + t.wake_constant;
        let xt2 = xt * xt;
        let yt2 = yw * yw;
        let d = xt2 + yt2;
        xinf = 1.0 - (xt2 - yt2) / (d * d) + cd / (2.0 * PI) * xt / d;
        yinf = -2.0 * (xt * yw) / (d * d) + cd / (2.0 * PI) * yw / d;
    }
    if shadow {
        let theta = p[1].atan2(p[0]);
        let angle = mpi2pi((theta - phi).abs()).abs();
        if angle <= FRAC_PI_2 {
            let width = distance.sqrt();
            let mut center = distance * angle.sin();
            if zgrnd > 0.0 {
                center = (center * center + zgrnd * zgrnd).sqrt();
            }
            if center < width {
                let s = (FRAC_PI_2 * center / width).cos().powi(2) * cd / width;
                xinf = (1.0 - s).max(0.0);
            }
        }
    }
    let vx = xinf * v_total;
    let vy = yinf * v_total;
    v[0] = vx * cphi - vy * sphi;
    v[1] = vy * cphi + vx * sphi;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shadow_only_downwind() {
        let t = Tower::new(&TowerModel::Shadow { twr_shad: 0.3, shad_hwid: 1.0, t_shad_refpt: 4.0 });
        let mut w = false;
        let mut v = [10.0, 0.0, 0.0];
        t.disturb(&mut v, &[-4.0, 0.0, 20.0], 30.0, 1.5e-5, &mut w);
        assert_eq!(v, [10.0, 0.0, 0.0], "upwind element untouched");
        let mut v = [10.0, 0.0, 0.0];
        t.disturb(&mut v, &[4.0, 0.0, 20.0], 30.0, 1.5e-5, &mut w);
        // On the wake centreline at the reference distance the deficit is TwrShad.
        assert!((v[0] - 7.0).abs() < 1e-12, "{v:?}");
        let mut v = [10.0, 0.0, 0.0];
        t.disturb(&mut v, &[4.0, 1.5, 20.0], 30.0, 1.5e-5, &mut w);
        assert_eq!(v[0], 10.0, "outside the wake width");
    }
}
