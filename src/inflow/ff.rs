//! Full-field wind (InflowWind FFWind.f90, FF_Interp): a y-z grid of velocity components marching
//! past the rotor at the mean speed, Taylor's frozen turbulence with the time shifted by the grid
//! half-width, linear in y, z and time; optional tower points below the grid.

use super::WindError;

/// Points closer than this (in grid units) to the last grid line or time slice count as on it.
const TOL: f64 = 1.0e-3;

/// A full-field grid in physical units (velocities in m/s, the mean already added to U), as
/// Read_Bladed_Grids / Read_TurbSim_FF leave FFData.
#[derive(Debug, Clone, PartialEq)]
pub struct FullField {
    /// Number of grid points across (y) and up (z), components (1..=3) and time steps.
    pub ny: usize,
    pub nz: usize,
    pub ncomp: usize,
    pub nt: usize,
    /// Time step of the series (s).
    pub dt: f64,
    /// Grid spacing (m).
    pub dy: f64,
    pub dz: f64,
    /// Half the grid width (FFYHWid) and height (FFZHWid) (m).
    pub y_half_width: f64,
    pub z_half_height: f64,
    /// Height of the lowest grid line (GridBase, m).
    pub grid_base: f64,
    /// Reference (hub) height of the grid (m).
    pub ref_ht: f64,
    /// MeanFFWS (m/s).
    pub mean_ws: f64,
    /// Velocities `[it][iz][iy][c]` with three components per point (components beyond
    /// `ncomp` are zero), the layout of [`crate::input::ff_wind::FullFieldWind`].
    pub data: Vec<f64>,
    /// Tower points below the grid, spaced dz downward from the grid base:
    /// `[it][k][c]` (empty when the field has none).
    pub n_tower: usize,
    pub tower: Vec<f64>,
}

impl FullField {
    /// Checks the grid description against the data sizes.
    pub fn validate(&self) -> Result<(), String> {
        if self.ny < 1 || self.nz < 1 || self.nt < 1 || !(1..=3).contains(&self.ncomp) {
            return Err(format!(
                "full-field grid needs at least one point, time step and component (ny={}, nz={}, nt={}, ncomp={})",
                self.ny, self.nz, self.nt, self.ncomp
            ));
        }
        if self.data.len() != self.ny * self.nz * 3 * self.nt {
            return Err(format!(
                "full-field data has {} values, the grid needs {}",
                self.data.len(),
                self.ny * self.nz * 3 * self.nt
            ));
        }
        if self.tower.len() != self.n_tower * 3 * self.nt {
            return Err("full-field tower data does not match its point count".into());
        }
        if !(self.dt > 0.0 && self.mean_ws > 0.0 && self.dy > 0.0 && self.dz > 0.0) {
            return Err("full-field time step, grid spacing and mean wind speed must be positive".into());
        }
        Ok(())
    }

    /// From the reader's FF_Init data (moves the velocity arrays).
    pub fn from_reader(f: crate::input::ff_wind::FullFieldWind) -> crate::Result<Self> {
        let ff = FullField {
            ny: f.NYGrids,
            nz: f.NZGrids,
            ncomp: f.NFFComp,
            nt: f.NFFSteps,
            dt: f.FFDTime,
            dy: f.FFDY,
            dz: f.FFDZ,
            y_half_width: f.FFYHWid,
            z_half_height: f.FFZHWid,
            grid_base: f.GridBase,
            ref_ht: f.RefHt,
            mean_ws: f.MeanFFWS,
            data: f.data,
            n_tower: f.NTGrids,
            tower: f.tower,
        };
        ff.validate()
            .map_err(|m| crate::Error::Unsupported(format!("{}: {m}", f.path.display())))?;
        Ok(ff)
    }

    #[inline]
    fn tower_at(&self, it: usize, comp: usize, iz: usize) -> f64 {
        self.tower[(it * self.n_tower + iz) * 3 + comp]
    }

    /// FF_Interp. Indices below are 1-based in the Fortran sense and converted on access.
    pub fn velocity(&self, time: f64, position: &[f64; 3]) -> Result<[f64; 3], WindError> {
        let mut out = [0.0; 3];
        let shifted = time + (self.y_half_width - position[0]) / self.mean_ws;
        let tgrid = shifted / self.dt;
        // Fortran INT truncates toward zero.
        let mut itlo = tgrid.trunc() as i64 + 1;
        let mut ithi = itlo + 1;
        let mut t = tgrid - (itlo - 1) as f64;
        let nt = self.nt as i64;
        if itlo >= nt || itlo < 1 {
            if itlo == nt {
                ithi = itlo;
                if t <= TOL {
                    t = 0.0;
                } else {
                    // one step of extrapolation past the last slice
                    itlo = ithi - 1;
                }
            } else {
                return Err(WindError::Exhausted { time, shifted_time: shifted });
            }
        }
        if itlo < 1 {
            return Err(WindError::Exhausted { time, shifted_time: shifted });
        }
        let outside = |reason: String| WindError::OutsideGrid { position: *position, reason };

        let zgrid = (position[2] - self.grid_base) / self.dz;
        let nz = self.nz as i64;
        let ny = self.ny as i64;
        if zgrid > -TOL {
            let mut izlo = zgrid.trunc() as i64 + 1;
            let mut izhi = izlo + 1;
            let mut z = zgrid - (izlo - 1) as f64;
            if izlo < 1 {
                if izlo == 0 && z >= 1.0 - TOL {
                    z = 0.0;
                    izlo = 1;
                } else {
                    return Err(outside(format!("z = {} m is below the grid", position[2])));
                }
            } else if izlo >= nz {
                if izlo == nz && z <= TOL {
                    z = 0.0;
                    izhi = izlo;
                } else {
                    return Err(outside(format!("z = {} m is above the grid", position[2])));
                }
            }
            let ygrid = (position[1] + self.y_half_width) / self.dy;
            let mut iylo = ygrid.trunc() as i64 + 1;
            let mut iyhi = iylo + 1;
            let mut y = ygrid - (iylo - 1) as f64;
            if iylo >= ny || iylo < 1 {
                if iylo == 0 && y >= 1.0 - TOL {
                    y = 0.0;
                    iylo = 1;
                } else if iylo == ny && y <= TOL {
                    y = 0.0;
                    iyhi = iylo;
                } else {
                    return Err(outside(format!(
                        "y = {} m is outside the grid [{}, {}]",
                        position[1], -self.y_half_width, self.y_half_width
                    )));
                }
            }
            // Degenerate one-line grids: stay on the line.
            let izhi = izhi.min(nz);
            let iyhi = iyhi.min(ny);
            let (zl, zh, yl, yh) = ((izlo - 1) as usize, (izhi - 1) as usize, (iylo - 1) as usize, (iyhi - 1) as usize);
            // The four corners of the two time slices, as offsets of component 0 (see `at`).
            let slices = [(itlo - 1) as usize, (ithi - 1) as usize];
            let corner = |it: usize, iy: usize, iz: usize| ((it * self.nz + iz) * self.ny + iy) * 3;
            let corners = slices.map(|it| [corner(it, yl, zl), corner(it, yl, zh), corner(it, yh, zl), corner(it, yh, zh)]);
            let d = &self.data;
            for (c, o) in out.iter_mut().enumerate().take(self.ncomp) {
                let mut wnd = [0.0; 2];
                for (w, k) in wnd.iter_mut().zip(&corners) {
                    let (w_yl_zl, w_yl_zh, w_yh_zl, w_yh_zh) = (d[k[0] + c], d[k[1] + c], d[k[2] + c], d[k[3] + c]);
                    let w_yl_z = (w_yl_zh - w_yl_zl) * z + w_yl_zl;
                    let w_yh_z = (w_yh_zh - w_yh_zl) * z + w_yh_zl;
                    *w = (w_yh_z - w_yl_z) * y + w_yl_z;
                }
                *o = (wnd[1] - wnd[0]) * t + wnd[0];
            }
        } else {
            if self.n_tower < 1 {
                return Err(outside(format!(
                    "z = {} m is below the grid and no tower points are defined",
                    position[2]
                )));
            }
            let ntg = self.n_tower as i64;
            let mut izlo = (-zgrid).trunc() as i64 + 1;
            let z;
            if izlo >= ntg {
                izlo = ntg;
                z = 1.0 - position[2] / (self.grid_base - (izlo - 1) as f64 * self.dz);
            } else {
                z = zgrid.abs() - (izlo - 1) as f64;
            }
            let izhi = izlo + 1;
            for (c, o) in out.iter_mut().enumerate().take(self.ncomp) {
                let mut wnd = [0.0; 2];
                for (ig, it) in (itlo..=ithi).enumerate() {
                    let it = (it - 1) as usize;
                    let lo = self.tower_at(it, c, (izlo - 1) as usize);
                    let hi = if izhi > ntg { 0.0 } else { self.tower_at(it, c, (izhi - 1) as usize) };
                    wnd[ig] = (hi - lo) * z + lo;
                }
                *o = (wnd[1] - wnd[0]) * t + wnd[0];
            }
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 3 x 3 grid, 2 components, 4 steps; U = 10 + y + 2 z_index + it, V = it.
    fn grid() -> FullField {
        let (ny, nz, nc, nt) = (3, 3, 2, 4);
        let mut data = vec![0.0; ny * nz * 3 * nt];
        for it in 0..nt {
            for iy in 0..ny {
                for iz in 0..nz {
                    data[((it * nz + iz) * ny + iy) * 3] = 10.0 + iy as f64 + 2.0 * iz as f64 + it as f64;
                    data[((it * nz + iz) * ny + iy) * 3 + 1] = it as f64;
                }
            }
        }
        FullField {
            ny,
            nz,
            ncomp: nc,
            nt,
            dt: 0.5,
            dy: 1.0,
            dz: 1.0,
            y_half_width: 1.0,
            z_half_height: 1.0,
            grid_base: 9.0,
            ref_ht: 10.0,
            mean_ws: 10.0,
            data,
            n_tower: 0,
            tower: vec![],
        }
    }

    #[test]
    fn interpolates_in_space_and_time() {
        let g = grid();
        g.validate().unwrap();
        // x = y_half_width: no time shift; t = 0.25 s is halfway between slices 1 and 2.
        let v = g.velocity(0.25, &[1.0, 0.5, 9.5]).unwrap();
        assert!((v[0] - (10.0 + 1.5 + 1.0 + 0.5)).abs() < 1e-12, "{v:?}");
        assert!((v[1] - 0.5).abs() < 1e-12);
        assert_eq!(v[2], 0.0);
        // Upwind points see the field later: x = -4 shifts by 0.5 s.
        let v = g.velocity(0.25, &[-4.0, 0.5, 9.5]).unwrap();
        assert!((v[1] - 1.5).abs() < 1e-12);
    }

    #[test]
    fn errors_outside() {
        let g = grid();
        assert!(matches!(g.velocity(0.0, &[1.0, 3.0, 10.0]), Err(WindError::OutsideGrid { .. })));
        assert!(matches!(g.velocity(0.0, &[1.0, 0.0, 20.0]), Err(WindError::OutsideGrid { .. })));
        assert!(matches!(g.velocity(0.0, &[1.0, 0.0, 2.0]), Err(WindError::OutsideGrid { .. })));
        assert!(matches!(g.velocity(100.0, &[1.0, 0.0, 10.0]), Err(WindError::Exhausted { .. })));
        // On the top edge and right edge is fine.
        assert!(g.velocity(0.0, &[1.0, 1.0, 11.0]).is_ok());
    }
}
