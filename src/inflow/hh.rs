//! Hub-height wind (InflowWind HHWind.f90): a time series of speed, direction, vertical speed,
//! horizontal linear shear, vertical power-law shear, vertical linear shear and gust, linearly
//! interpolated in time and held beyond the first and last rows.

/// A hub-height wind file, in the units HH_Init stores (direction in radians, unwrapped so that
/// consecutive rows differ by less than pi).
#[derive(Debug, Clone, PartialEq)]
pub struct HubHeight {
    pub time: Vec<f64>,
    /// Horizontal hub-height speed V (m/s).
    pub speed: Vec<f64>,
    /// Direction Delta (rad), positive clockwise seen from above (wind from the left of the rotor).
    pub direction: Vec<f64>,
    /// Vertical speed VZ (m/s).
    pub vertical: Vec<f64>,
    /// Horizontal linear shear HShr (-).
    pub horiz_shear: Vec<f64>,
    /// Vertical power-law shear exponent VShr (-).
    pub vert_shear: Vec<f64>,
    /// Vertical linear shear VLinShr (-).
    pub vert_lin_shear: Vec<f64>,
    /// Gust speed VGust (m/s).
    pub gust: Vec<f64>,
    /// RefHt: the AeroDyn reference height HH (m).
    pub ref_ht: f64,
    /// RefWid: the rotor diameter 2R AeroDyn passes as the reference width (m).
    pub ref_width: f64,
    /// HH_SetLinearizeDels: when set, the first row plus these perturbations of (V, Delta, VZ,
    /// HShr, VShr, VLinShr, VGust) is used at every time (FAST's linearization).
    pub linearize: Option<[f64; 7]>,
}

/// The parameters of one time with sin and cos of the direction (see [`HubHeight::at_time`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HhAtTime {
    pub s: HhState,
    pub sd: f64,
    pub cd: f64,
}

impl HhAtTime {
    /// HH_GetWindSpeed at `p` for this time.
    #[inline]
    pub fn velocity(&self, hh: &HubHeight, p: &[f64; 3]) -> [f64; 3] {
        hh.velocity_of(self, p)
    }
}

/// The interpolated parameters at one time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HhState {
    pub speed: f64,
    pub direction: f64,
    pub vertical: f64,
    pub horiz_shear: f64,
    pub vert_shear: f64,
    pub vert_lin_shear: f64,
    pub gust: f64,
}

impl HubHeight {
    /// Builds the series from file rows (direction in degrees), unwrapping the direction as
    /// HH_Init does. Errors when the rows are empty, of unequal length or the times do not increase.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        time: Vec<f64>,
        speed: Vec<f64>,
        direction_deg: Vec<f64>,
        vertical: Vec<f64>,
        horiz_shear: Vec<f64>,
        vert_shear: Vec<f64>,
        vert_lin_shear: Vec<f64>,
        gust: Vec<f64>,
        ref_ht: f64,
        ref_width: f64,
    ) -> Result<Self, String> {
        let n = time.len();
        if n == 0 {
            return Err("hub-height wind file has no data rows".into());
        }
        for v in [&speed, &direction_deg, &vertical, &horiz_shear, &vert_shear, &vert_lin_shear, &gust] {
            if v.len() != n {
                return Err("hub-height wind columns differ in length".into());
            }
        }
        if let Some(i) = time.windows(2).position(|w| !(w[1] > w[0])) {
            return Err(format!(
                "hub-height wind times must increase: row {} has {} after {}",
                i + 2,
                time[i + 1],
                time[i]
            ));
        }
        let two_pi = 2.0 * std::f64::consts::PI;
        let mut direction: Vec<f64> = direction_deg.iter().map(|d| d.to_radians()).collect();
        for i in 1..n {
            let mut tries = 0;
            while tries < 10 {
                let diff = direction[i] - direction[i - 1];
                if diff.abs() < std::f64::consts::PI {
                    break;
                }
                direction[i] -= two_pi.copysign(diff);
                tries += 1;
            }
        }
        Ok(HubHeight {
            time,
            speed,
            direction,
            vertical,
            horiz_shear,
            vert_shear,
            vert_lin_shear,
            gust,
            ref_ht,
            ref_width,
            linearize: None,
        })
    }

    /// From the reader's HH_Init data (direction already in radians and unwrapped).
    pub fn from_reader(h: crate::input::hh_wind::HubHeightWind) -> Self {
        HubHeight {
            time: h.Tdata,
            speed: h.V,
            direction: h.Delta,
            vertical: h.VZ,
            horiz_shear: h.HShr,
            vert_shear: h.VShr,
            vert_lin_shear: h.VLinShr,
            gust: h.VGust,
            ref_ht: 1.0,
            ref_width: 1.0,
            linearize: None,
        }
    }

    /// A steady uniform wind of `speed` along +x (used by tests and benchmarks).
    pub fn steady(speed: f64, ref_ht: f64, ref_width: f64) -> Self {
        HubHeight::new(
            vec![0.0],
            vec![speed],
            vec![0.0],
            vec![0.0],
            vec![0.0],
            vec![0.0],
            vec![0.0],
            vec![0.0],
            ref_ht,
            ref_width,
        )
        .expect("one valid row")
    }

    /// The parameters interpolated at `time` (held before the first and after the last row),
    /// or the perturbed first row when linearizing.
    pub fn state(&self, time: f64) -> HhState {
        self.interp(time, true)
    }

    fn interp(&self, time: f64, use_linearize: bool) -> HhState {
        let n = self.time.len();
        let at = |i: usize| HhState {
            speed: self.speed[i],
            direction: self.direction[i],
            vertical: self.vertical[i],
            horiz_shear: self.horiz_shear[i],
            vert_shear: self.vert_shear[i],
            vert_lin_shear: self.vert_lin_shear[i],
            gust: self.gust[i],
        };
        if let (true, Some(d)) = (use_linearize, self.linearize) {
            let s = at(0);
            return HhState {
                speed: s.speed + d[0],
                direction: s.direction + d[1],
                vertical: s.vertical + d[2],
                horiz_shear: s.horiz_shear + d[3],
                vert_shear: s.vert_shear + d[4],
                vert_lin_shear: s.vert_lin_shear + d[5],
                gust: s.gust + d[6],
            };
        }
        if time <= self.time[0] {
            return at(0);
        }
        if time >= self.time[n - 1] {
            return at(n - 1);
        }
        let i = self.time.partition_point(|&t| t <= time) - 1;
        let p = (time - self.time[i]) / (self.time[i + 1] - self.time[i]);
        let l = |v: &Vec<f64>| (v[i + 1] - v[i]) * p + v[i];
        HhState {
            speed: l(&self.speed),
            direction: l(&self.direction),
            vertical: l(&self.vertical),
            horiz_shear: l(&self.horiz_shear),
            vert_shear: l(&self.vert_shear),
            vert_lin_shear: l(&self.vert_lin_shear),
            gust: l(&self.gust),
        }
    }

    /// HH_GetWindSpeed.
    pub fn velocity(&self, time: f64, p: &[f64; 3]) -> [f64; 3] {
        self.at_time(time).velocity(self, p)
    }

    /// The parameters at `time` with the direction's sine and cosine, for evaluating many
    /// points at one time ([`HhAtTime::velocity`] equals [`HubHeight::velocity`]).
    #[inline]
    pub fn at_time(&self, time: f64) -> HhAtTime {
        let s = self.state(time);
        let (sd, cd) = s.direction.sin_cos();
        HhAtTime { s, sd, cd }
    }

    /// HH_GetWindSpeed from the parameters of one time.
    #[inline]
    fn velocity_of(&self, t: &HhAtTime, p: &[f64; 3]) -> [f64; 3] {
        let (s, sd, cd) = (&t.s, t.sd, t.cd);
        let v1 = s.speed
            * ((p[2] / self.ref_ht).powf(s.vert_shear)
                + (s.horiz_shear * (p[1] * cd + p[0] * sd) + s.vert_lin_shear * (p[2] - self.ref_ht))
                    / self.ref_width)
            + s.gust;
        [v1 * cd, -v1 * sd, s.vertical]
    }

    /// HH_Get_ADHack_WindSpeed: speed, direction and vertical speed only (it ignores the
    /// linearization perturbations, as AeroDyn's does).
    pub fn disk_velocity(&self, time: f64) -> [f64; 3] {
        let s = self.interp(time, false);
        let (sd, cd) = s.direction.sin_cos();
        [s.speed * cd, -s.speed * sd, s.vertical]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ramp() -> HubHeight {
        HubHeight::new(
            vec![0.0, 10.0],
            vec![5.0, 15.0],
            vec![0.0, 90.0],
            vec![0.0, 1.0],
            vec![0.0, 0.0],
            vec![0.2, 0.2],
            vec![0.0, 0.0],
            vec![0.0, 2.0],
            30.0,
            20.0,
        )
        .unwrap()
    }

    #[test]
    fn interpolates_and_holds() {
        let w = ramp();
        let v = w.velocity(5.0, &[0.0, 0.0, 30.0]);
        let d = 45f64.to_radians();
        assert!((v[0] - 11.0 * d.cos()).abs() < 1e-12);
        assert!((v[1] + 11.0 * d.sin()).abs() < 1e-12);
        assert!((v[2] - 0.5).abs() < 1e-12);
        let late = w.velocity(100.0, &[0.0, 0.0, 30.0]);
        assert!((late[1] + 17.0).abs() < 1e-12 && late[0].abs() < 1e-12);
        let early = w.velocity(-1.0, &[0.0, 0.0, 30.0]);
        assert_eq!(early, [5.0, 0.0, 0.0]);
    }

    #[test]
    fn one_time_many_points_equals_velocity() {
        let mut w = ramp();
        w.ref_ht = 30.0;
        for &t in &[-1.0, 0.0, 3.3, 7.0, 10.0, 12.0] {
            let at = w.at_time(t);
            for p in [[0.0, 0.0, 30.0], [1.0, -4.0, 22.0], [-2.0, 6.0, 41.0]] {
                assert_eq!(at.velocity(&w, &p), w.velocity(t, &p));
            }
        }
    }

    #[test]
    fn power_law_and_linear_shears() {
        let mut w = HubHeight::steady(10.0, 30.0, 20.0);
        w.vert_shear[0] = 0.2;
        let v = w.velocity(0.0, &[0.0, 0.0, 60.0]);
        assert!((v[0] - 10.0 * 2f64.powf(0.2)).abs() < 1e-12);
        w.vert_shear[0] = 0.0;
        w.horiz_shear[0] = 0.1;
        w.vert_lin_shear[0] = 0.3;
        let v = w.velocity(0.0, &[0.0, 5.0, 40.0]);
        assert!((v[0] - 10.0 * (1.0 + (0.1 * 5.0 + 0.3 * 10.0) / 20.0)).abs() < 1e-12);
    }

    #[test]
    fn linearization_perturbs_first_row() {
        let mut w = ramp();
        w.linearize = Some([1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        let v = w.velocity(7.0, &[0.0, 0.0, 30.0]);
        assert!((v[0] - 6.0).abs() < 1e-12, "{v:?}");
        assert_eq!(w.disk_velocity(0.0), [5.0, 0.0, 0.0]);
    }

    #[test]
    fn direction_unwrapped() {
        let w = HubHeight::new(
            vec![0.0, 1.0],
            vec![1.0, 1.0],
            vec![170.0, -170.0],
            vec![0.0; 2],
            vec![0.0; 2],
            vec![0.0; 2],
            vec![0.0; 2],
            vec![0.0; 2],
            1.0,
            1.0,
        )
        .unwrap();
        assert!((w.direction[1].to_degrees() - 190.0).abs() < 1e-9);
        assert!(HubHeight::new(vec![0.0, 0.0], vec![1.0; 2], vec![0.0; 2], vec![0.0; 2], vec![0.0; 2], vec![0.0; 2], vec![0.0; 2], vec![0.0; 2], 1.0, 1.0).is_err());
    }
}
