//! Output files in TurbSim's layouts: full-field `.bts` (`WrBinTURBSIM`, ID 7, or 8 when
//! periodic), Bladed-style `.wnd` (`WrBinBLADED`), hub-height `.hh` (`WrHH_ADtxtfile`) and the
//! formatted `.u/.v/.w` (`WrFormattedFF`). Binary files are little-endian streams without
//! record markers, as TurbSim writes them. No date or time is written into any file, so the
//! same input always gives the same bytes.

use std::io::Write;
use std::path::Path;

use super::generate::{rotate, Field};
use super::params::{Params, SpecModel};
use super::summary::f;
use crate::error::Error;

fn write_file(path: &Path, bytes: &[u8]) -> Result<(), Error> {
    let mut fh = std::fs::File::create(path).map_err(|e| Error::io(path, e))?;
    fh.write_all(bytes).map_err(|e| Error::io(path, e))
}

/// Fortran `NINT` to a 2-byte integer (half away from zero), clamped.
fn nint16(x: f32) -> i16 {
    x.round().clamp(i16::MIN as f32, i16::MAX as f32) as i16
}

/// `.bts`: header, description, then per step the u, v, w integers of every grid point (rows
/// from the bottom, left to right looking downwind). `field` holds the mean.
pub fn write_bts(path: &Path, p: &Params, field: &Field, description: &str) -> Result<(), Error> {
    let g = &p.grid;
    let ng = g.ny * g.nz;
    let nout = g.num_out_steps;
    let int_min = -32768.0f32;
    let int_rng = 65535.0f32;
    let mut scl = [1f32; 3];
    let mut off = [0f32; 3];
    for c in 0..3 {
        let (mut vmin, mut vmax) = (field.at(c, 0, 0), field.at(c, 0, 0));
        for j in 0..g.npoints() {
            for &x in &field.series(c, j)[..nout] {
                if x > vmax {
                    vmax = x
                } else if x < vmin {
                    vmin = x
                }
            }
        }
        if vmax != vmin {
            scl[c] = int_rng / (vmax - vmin) as f32;
        }
        off[c] = int_min - scl[c] * vmin as f32;
    }
    let mut b: Vec<u8> = Vec::with_capacity(80 + description.len() + nout * ng * 6);
    b.extend_from_slice(&(if g.periodic { 8i16 } else { 7i16 }).to_le_bytes());
    for v in [g.nz as i32, g.ny as i32, 0, nout as i32] {
        b.extend_from_slice(&v.to_le_bytes());
    }
    for v in [g.res_z, g.res_y, g.dt, p.uhub, g.hub_ht, g.zbottom] {
        b.extend_from_slice(&(v as f32).to_le_bytes());
    }
    for c in 0..3 {
        b.extend_from_slice(&scl[c].to_le_bytes());
        b.extend_from_slice(&off[c].to_le_bytes());
    }
    b.extend_from_slice(&(description.len() as i32).to_le_bytes());
    b.extend_from_slice(description.as_bytes());
    for t in 0..nout {
        for j in 0..ng {
            for c in 0..3 {
                let x = (scl[c] * field.at(c, j, t) as f32 + off[c]).clamp(-32768.0, 32767.0);
                b.extend_from_slice(&nint16(x).to_le_bytes());
            }
        }
    }
    write_file(path, &b)
}

/// `.wnd`: the Bladed header (TurbSim's "-99, 4" variant) and per step the normalized integers
/// of every grid point, rows from the bottom, columns right to left when clockwise. `ti` are
/// the normalizing turbulence intensities (fractions).
pub fn write_wnd(path: &Path, p: &Params, field: &Field, ti: [f64; 3], clockwise: bool, seed: i64, latitude: f64) -> Result<(), Error> {
    let g = &p.grid;
    let mut b: Vec<u8> = Vec::new();
    let f32b = |b: &mut Vec<u8>, v: f64| b.extend_from_slice(&(v as f32).to_le_bytes());
    let i32b = |b: &mut Vec<u8>, v: i64| b.extend_from_slice(&(v as i32).to_le_bytes());
    b.extend_from_slice(&(-99i16).to_le_bytes());
    b.extend_from_slice(&4i16.to_le_bytes());
    i32b(&mut b, 3);
    f32b(&mut b, latitude);
    f32b(&mut b, p.z0);
    f32b(&mut b, g.zbottom + g.grid_height / 2.0);
    for t in ti {
        f32b(&mut b, 100.0 * t);
    }
    f32b(&mut b, g.res_z);
    f32b(&mut b, g.res_y);
    f32b(&mut b, g.dt * p.uhub);
    i32b(&mut b, (g.num_out_steps / 2) as i64);
    f32b(&mut b, p.uhub);
    for _ in 0..3 {
        f32b(&mut b, 0.0);
    }
    i32b(&mut b, 0);
    i32b(&mut b, seed);
    i32b(&mut b, g.nz as i64);
    i32b(&mut b, g.ny as i64);
    for _ in 0..6 {
        i32b(&mut b, 0);
    }
    let u_c1 = (1000.0 / (p.uhub * ti[0])) as f32;
    let u_c2 = (1000.0 / ti[0]) as f32;
    let v_c = (1000.0 / (p.uhub * ti[1])) as f32;
    let w_c = (1000.0 / (p.uhub * ti[2])) as f32;
    for t in 0..g.num_out_steps {
        for iz in 0..g.nz {
            for k in 0..g.ny {
                let iy = if clockwise { g.ny - 1 - k } else { k };
                let j = g.index(iz, iy);
                let vals = [
                    u_c1 * field.at(0, j, t) as f32 - u_c2,
                    v_c * field.at(1, j, t) as f32,
                    w_c * field.at(2, j, t) as f32,
                ];
                for v in vals {
                    b.extend_from_slice(&nint16(v).to_le_bytes());
                }
            }
        }
    }
    write_file(path, &b)
}

/// `.hh`: AeroDyn hub-height file from the zero-mean field (before the mean is added).
pub fn write_hh(path: &Path, p: &Params, field: &Field, program: &str) -> Result<(), Error> {
    let g = &p.grid;
    let h = g.hub_index;
    let mut s = String::new();
    s.push_str(&format!("! This hub-height wind-speed file was generated by {program}.\n!\n"));
    s.push_str("! The requested statistics for this data were:\n");
    s.push_str(&format!("!    Mean Total Wind Speed = {} m/s\n", f(8, 3, p.uhub)));
    if p.model != SpecModel::None {
        s.push_str(&format!("!    Turbulence Intensity  = {}%\n", f(8, 3, 100.0 * p.turb_int)));
    } else {
        s.push_str("!\n");
    }
    s.push_str("!\n!   Time  HorSpd  WndDir  VerSpd  HorShr  VerShr  LnVShr  GstSpd\n");
    s.push_str("!  (sec)   (m/s)   (deg)   (m/s)     (-)     (-)     (-)   (m/s)\n");
    for t in 0..g.num_out_steps {
        let v = [field.at(0, h, t), field.at(1, h, t), field.at(2, h, t)];
        let x = rotate(v, p.uhub, p.hflow_ang, p.vflow_ang);
        let uh = (x[0] * x[0] + x[1] * x[1]).sqrt();
        let dir = -x[1].atan2(x[0]).to_degrees();
        s.push_str(&format!(
            "{}{}{}{}{}{}{}{}\n",
            f(8, 3, g.dt * t as f64),
            f(8, 2, uh),
            f(8, 2, dir),
            f(8, 2, x[2]),
            f(8, 3, 0.0),
            f(8, 3, p.pl_exp),
            f(8, 3, 0.0),
            f(8, 2, 0.0)
        ));
    }
    write_file(path, s.as_bytes())
}

/// `.u`, `.v`, `.w`: formatted full field (with the mean), rows from the top, hub value after
/// each time.
pub fn write_formatted(root: &Path, p: &Params, field: &Field, program: &str) -> Result<(), Error> {
    let g = &p.grid;
    for (c, ext) in ["u", "v", "w"].iter().enumerate() {
        let path = root.with_extension(ext);
        let mut s = String::new();
        s.push_str(&format!("\nThis full-field turbulence file was generated by {program}.\n\n"));
        s.push_str(&format!(" | {ext}-comp |  Y  x  Z  | Grid Resolution (Y x Z) | Time-step | Hub Elev | Mean U |\n"));
        s.push_str(&format!(
            "{:>14}{:>6}{}{}{}{}{}\n",
            g.ny,
            g.nz,
            f(11, 3, g.res_y),
            f(11, 3, g.res_z),
            f(15, 3, g.dt),
            f(11, 2, g.hub_ht),
            f(10, 2, p.uhub)
        ));
        let row = |vals: &mut dyn Iterator<Item = f64>| -> String {
            let mut l = String::from(" ");
            for v in vals {
                l.push_str(&f(8, 3, v));
            }
            l.push('\n');
            l
        };
        let nmax = g.ny.max(g.nz);
        let wrap = |vals: Vec<f64>| -> String { vals.chunks(nmax).map(|ch| row(&mut ch.iter().copied())).collect() };
        s.push_str("\n Z Coordinates (m):\n");
        s.push_str(&wrap((0..g.nz).map(|iz| g.z[g.index(iz, 0)] - g.hub_ht).collect()));
        s.push_str("\n Y Coordinates (m):\n");
        s.push_str(&wrap((0..g.ny).map(|iy| g.y[g.index(0, iy)]).collect()));
        for t in 0..g.num_out_steps {
            s.push_str(&format!("\n {}{}\n", f(8, 3, g.dt * t as f64), f(8, 3, field.at(c, g.hub_index, t))));
            for iz in (0..g.nz).rev() {
                s.push_str(&wrap((0..g.ny).map(|iy| field.at(c, g.index(iz, iy), t)).collect()));
            }
        }
        write_file(&path, s.as_bytes())?;
    }
    Ok(())
}
