//! The scaled swept blade of Larwood (2009), section 4.3.1 (tables 4.2-4.5): the baseline rotor
//! stretched for more swept area, its planform re-designed by the Betz method, its structure
//! carried over at the same blade fraction, its mass scaled to keep the static moment, and its
//! tip swept by eq. 3.27.
//!
//! [`derive`] is the recipe on plain data ([`BaseRotor`] in, [`ScaledBlade`] out);
//! [`super::scaled_deck`] writes it as a deck.

use super::betz;
use crate::error::{InputError, Result};
use crate::input::aerodyn::AeroDynInput;
use crate::input::airfoil::AirfoilFile;
use crate::input::blade::BladeFile;
use crate::input::fst::PrimaryFile;
use std::path::{Path, PathBuf};

/// The recipe's parameters; [`Default`] gives the Curve1500 of table 4.5.
#[derive(Debug, Clone, PartialEq)]
pub struct Recipe {
    /// Swept-area ratio new / baseline (1.25: "increasing the rotor swept area by 25%").
    pub area_ratio: f64,
    /// The baseline's design tip-speed ratio (WindPACT: 7), scaled by the radius ratio.
    pub design_tsr: f64,
    /// Radius fraction that keeps the baseline's maximum chord (0.25).
    pub max_chord_at: f64,
    /// Radius fraction of the Betz chord and of the design airfoil (0.75).
    pub betz_at: f64,
    /// Smallest chord (m) anywhere on the taper (0.3).
    pub min_chord: f64,
    /// Largest twist (deg) (11.1, the WindPACT value).
    pub max_twist_deg: f64,
    /// Tip sweep of eq. 3.27 (m), positive aft (PreswpRef) (2.8 for the Curve1500).
    pub tip_sweep: f64,
    /// Blade fraction where the sweep of eq. 3.27 starts.
    pub sweep_onset: f64,
    /// Exponent of eq. 3.27.
    pub sweep_exponent: f64,
    /// Factor on GJ (0.26: "74% lower").
    pub gj_factor: f64,
}

impl Default for Recipe {
    fn default() -> Self {
        Recipe {
            area_ratio: 1.25,
            design_tsr: 7.0,
            max_chord_at: 0.25,
            betz_at: 0.75,
            min_chord: 0.3,
            max_twist_deg: 11.1,
            tip_sweep: 2.8,
            sweep_onset: 0.4,
            sweep_exponent: 2.0,
            gj_factor: 0.26,
        }
    }
}

impl Recipe {
    /// Checks the parameters' ranges; the message names the parameter.
    pub fn validate(&self) -> std::result::Result<(), String> {
        let checks: [(&str, f64, bool); 9] = [
            ("area_ratio", self.area_ratio, self.area_ratio > 0.0),
            ("design_tsr", self.design_tsr, self.design_tsr > 0.0),
            ("max_chord_at", self.max_chord_at, self.max_chord_at > 0.0 && self.max_chord_at < self.betz_at),
            ("betz_at", self.betz_at, self.betz_at < 1.0),
            ("min_chord", self.min_chord, self.min_chord > 0.0),
            ("tip_sweep", self.tip_sweep, self.tip_sweep.is_finite()),
            ("sweep_onset", self.sweep_onset, (0.0..1.0).contains(&self.sweep_onset)),
            ("sweep_exponent", self.sweep_exponent, self.sweep_exponent > 0.0),
            ("gj_factor", self.gj_factor, self.gj_factor > 0.0),
        ];
        for (name, v, ok) in checks {
            if !ok || !v.is_finite() {
                return Err(format!("{name} = {v} is out of range"));
            }
        }
        Ok(())
    }
}

/// One structural station of a blade table (the columns the recipe touches).
#[derive(Debug, Clone, PartialEq)]
pub struct Station {
    pub fract: f64,
    /// kg/m
    pub mass: f64,
    pub flp_stff: f64,
    pub edg_stff: f64,
    pub gj_stff: f64,
    pub ea_stff: f64,
    /// Structural twist (deg).
    pub twist_deg: f64,
    /// PreswpRef (m).
    pub sweep: f64,
}

/// One AeroDyn element.
#[derive(Debug, Clone, PartialEq)]
pub struct Element {
    /// Element centre from the apex (m).
    pub r: f64,
    pub twist_deg: f64,
    pub dr: f64,
    pub chord: f64,
    /// 1-based airfoil number.
    pub foil: usize,
}

/// The baseline rotor the recipe starts from.
#[derive(Debug, Clone)]
pub struct BaseRotor {
    pub tip_rad: f64,
    pub hub_rad: f64,
    pub blades: usize,
    pub stations: Vec<Station>,
    pub elements: Vec<Element>,
    pub airfoils: Vec<AirfoilFile>,
    pub foil_names: Vec<String>,
    pub fst: PathBuf,
    pub blade_file: PathBuf,
    pub ad_file: PathBuf,
}

impl BaseRotor {
    /// Reads the baseline from a FAST deck: blade 1's file, the AeroDyn elements and airfoils.
    pub fn from_deck(fst_path: &Path) -> Result<BaseRotor> {
        let fst = PrimaryFile::read(fst_path)?;
        let line = |v: &str| fst.line_of(v).unwrap_or(0);
        let blade_file = crate::input::paths::resolve(fst_path, line("BldFile(1)"), "BldFile(1)", &fst.BldFile[0])?;
        let ad_file = crate::input::paths::resolve(fst_path, line("ADFile"), "ADFile", &fst.ADFile)?;
        let blade = BladeFile::read(&blade_file)?;
        let ad = AeroDynInput::read(&ad_file)?;
        let mut stations = Vec::with_capacity(blade.stations.len());
        for (k, s) in blade.stations.iter().enumerate() {
            let Some(a) = &s.adams else {
                return Err(InputError::invalid(&blade_file, blade.lines.get(&format!("BlFract({})", k + 1)), "GJStff", "the scaling recipe needs the 17-column blade table (GJStff, EAStff, PreswpRef)").into());
            };
            stations.push(Station {
                fract: s.BlFract,
                mass: s.BMassDen,
                flp_stff: s.FlpStff,
                edg_stff: s.EdgStff,
                gj_stff: a.GJStff,
                ea_stff: a.EAStff,
                twist_deg: s.StrcTwst.to_degrees(),
                sweep: a.PreswpRef,
            });
        }
        let elements = ad
            .elements
            .iter()
            .map(|e| Element { r: e.RNodes, twist_deg: e.AeroTwst.to_degrees(), dr: e.DRNodes, chord: e.Chord, foil: e.NFoil })
            .collect();
        Ok(BaseRotor {
            tip_rad: fst.TipRad,
            hub_rad: fst.HubRad,
            blades: fst.NumBl,
            stations,
            elements,
            airfoils: ad.airfoils.clone(),
            foil_names: ad.FoilNm.clone(),
            fst: fst_path.to_path_buf(),
            blade_file,
            ad_file,
        })
    }

    pub fn blade_length(&self) -> f64 {
        self.tip_rad - self.hub_rad
    }

    /// The baseline chord at radius `r` (m), linear through the element centres, held at the ends.
    pub fn chord_at(&self, r: f64) -> f64 {
        interp(r, &self.elements.iter().map(|e| (e.r, e.chord)).collect::<Vec<_>>())
    }

    /// The airfoil of the element nearest blade fraction `f`.
    pub fn foil_at_fraction(&self, f: f64) -> usize {
        let l = self.blade_length();
        self.elements
            .iter()
            .min_by(|a, b| ((a.r - self.hub_rad) / l - f).abs().total_cmp(&((b.r - self.hub_rad) / l - f).abs()))
            .map(|e| e.foil)
            .unwrap_or(1)
    }
}

/// Linear interpolation in (x, y) pairs sorted by x, held constant beyond the ends.
pub fn interp(x: f64, xy: &[(f64, f64)]) -> f64 {
    match xy {
        [] => 0.0,
        [p] => p.1,
        _ => {
            if x <= xy[0].0 {
                return xy[0].1;
            }
            for w in xy.windows(2) {
                if x <= w[1].0 {
                    let t = (x - w[0].0) / (w[1].0 - w[0].0);
                    return w[0].1 + t * (w[1].1 - w[0].1);
                }
            }
            xy[xy.len() - 1].1
        }
    }
}

/// First moment of blade mass (kg·m) about a point `offset` metres inboard of the blade root
/// (0: about the root; the hub radius: about the rotor apex), trapezoids over the stations of a
/// blade of length `length`.
pub fn static_moment(stations: &[Station], length: f64, offset: f64) -> f64 {
    stations
        .windows(2)
        .map(|w| {
            let (ra, rb) = (offset + w[0].fract * length, offset + w[1].fract * length);
            0.5 * (w[0].mass * ra + w[1].mass * rb) * (rb - ra)
        })
        .sum()
}

/// Blade mass (kg), trapezoids.
pub fn blade_mass(stations: &[Station], length: f64) -> f64 {
    stations.windows(2).map(|w| 0.5 * (w[0].mass + w[1].mass) * (w[1].fract - w[0].fract) * length).sum()
}

/// Second moment of blade mass about the rotor apex (kg·m²), trapezoids: one blade's rotor inertia.
pub fn second_moment(stations: &[Station], length: f64, hub_rad: f64) -> f64 {
    stations
        .windows(2)
        .map(|w| {
            let (ra, rb) = (hub_rad + w[0].fract * length, hub_rad + w[1].fract * length);
            0.5 * (w[0].mass * ra * ra + w[1].mass * rb * rb) * (rb - ra)
        })
        .sum()
}

/// Eq. 3.27: the reference-axis offset (PreswpRef, m) at blade fraction `f`:
/// S_tip ((f − f_s) / (1 − f_s))^γ outboard of the sweep onset f_s, 0 inboard.
pub fn sweep_eq_3_27(f: f64, tip_sweep: f64, onset: f64, exponent: f64) -> f64 {
    if f <= onset {
        0.0
    } else {
        tip_sweep * ((f - onset) / (1.0 - onset)).powf(exponent)
    }
}

/// The derived blade and every intermediate the recipe computed.
#[derive(Debug, Clone)]
pub struct ScaledBlade {
    pub recipe: Recipe,
    pub tip_rad: f64,
    pub hub_rad: f64,
    pub radius_ratio: f64,
    /// Design tip-speed ratio of the new rotor: the baseline's times the radius ratio.
    pub design_tsr: f64,
    /// The design airfoil (1-based) at `betz_at` and its point of maximum L/D.
    pub design_foil: usize,
    pub design_point: betz::DesignPoint,
    /// Chord kept from the baseline (its maximum) at `max_chord_at` (m).
    pub chord_max: f64,
    /// Betz chord at `betz_at` (m).
    pub chord_betz: f64,
    pub mass_factor: f64,
    pub stations: Vec<Station>,
    pub elements: Vec<Element>,
    /// Static moments about the root (kg·m), baseline and new.
    pub static_moment_base: f64,
    pub static_moment_new: f64,
}

impl ScaledBlade {
    pub fn blade_length(&self) -> f64 {
        self.tip_rad - self.hub_rad
    }

    /// The chord law (m) at radius `r`: linear through the kept maximum chord at `max_chord_at`
    /// and the Betz chord at `betz_at`, at least `min_chord`; inboard of `max_chord_at`, the
    /// baseline's root transition at the same blade fraction, scaled to meet the maximum chord.
    pub fn chord(&self, base: &BaseRotor, r: f64) -> f64 {
        chord_law(self, base, r)
    }

    /// The twist law (deg) at radius `r`: the Betz twist, capped.
    pub fn twist_deg(&self, r: f64) -> f64 {
        betz::twist(r, self.tip_rad, self.design_tsr, self.design_point.alpha).to_degrees().min(self.recipe.max_twist_deg)
    }
}

fn chord_law(s: &ScaledBlade, base: &BaseRotor, r: f64) -> f64 {
    let rc = &s.recipe;
    let x = r / s.tip_rad;
    if x >= rc.max_chord_at {
        let c = s.chord_max + (s.chord_betz - s.chord_max) * (x - rc.max_chord_at) / (rc.betz_at - rc.max_chord_at);
        return c.max(rc.min_chord);
    }
    let to_base = |rr: f64| base.hub_rad + (rr - s.hub_rad) / s.blade_length() * base.blade_length();
    let at_join = base.chord_at(to_base(rc.max_chord_at * s.tip_rad));
    base.chord_at(to_base(r)) * s.chord_max / at_join
}

/// Section 4.3.1's recipe on the baseline rotor.
pub fn derive(base: &BaseRotor, recipe: &Recipe) -> std::result::Result<ScaledBlade, String> {
    recipe.validate()?;
    let radius_ratio = recipe.area_ratio.sqrt();
    let tip_rad = base.tip_rad * radius_ratio;
    let hub_rad = base.hub_rad;
    let length = tip_rad - hub_rad;
    let design_tsr = recipe.design_tsr * radius_ratio;
    let f_betz = (recipe.betz_at * tip_rad - hub_rad) / length;
    let design_foil = base.foil_at_fraction(f_betz);
    let foil = base.airfoils.get(design_foil - 1).ok_or(format!("airfoil {design_foil} is not in the AeroDyn file"))?;
    let design_point = betz::max_lift_to_drag(foil).ok_or(format!("airfoil {} has no attached-flow row with C_D > 0", base.foil_names[design_foil - 1]))?;
    let chord_max = base.elements.iter().map(|e| e.chord).fold(0.0, f64::max);
    let chord_betz = betz::chord(recipe.betz_at * tip_rad, tip_rad, base.blades, design_point.cl, design_tsr);

    // Mass: one factor that keeps the first moment about the root. With the same m(f) on a
    // longer blade, S = L² ∫ m f df, so the factor is (L0/L1)² exactly; computed on the table.
    let s_base = static_moment(&base.stations, base.blade_length(), 0.0);
    let s_same = static_moment(&base.stations, length, 0.0);
    let mass_factor = s_base / s_same;

    let mut out = ScaledBlade {
        recipe: recipe.clone(),
        tip_rad,
        hub_rad,
        radius_ratio,
        design_tsr,
        design_foil,
        design_point,
        chord_max,
        chord_betz,
        mass_factor,
        stations: Vec::new(),
        elements: Vec::new(),
        static_moment_base: s_base,
        static_moment_new: 0.0,
    };
    out.stations = base
        .stations
        .iter()
        .map(|s| Station {
            fract: s.fract,
            mass: s.mass * mass_factor,
            flp_stff: s.flp_stff,
            edg_stff: s.edg_stff,
            gj_stff: s.gj_stff * recipe.gj_factor,
            ea_stff: s.ea_stff,
            twist_deg: out.twist_deg(hub_rad + s.fract * length),
            sweep: sweep_eq_3_27(s.fract, recipe.tip_sweep, recipe.sweep_onset, recipe.sweep_exponent),
        })
        .collect();
    out.static_moment_new = static_moment(&out.stations, length, 0.0);
    let n = base.elements.len();
    let dr = length / n as f64;
    out.elements = (0..n)
        .map(|k| {
            let r = hub_rad + (k as f64 + 0.5) * dr;
            let f = (r - hub_rad) / length;
            Element { r, twist_deg: out.twist_deg(r), dr, chord: out.chord(base, r), foil: base.foil_at_fraction(f) }
        })
        .collect();
    Ok(out)
}

/// Table 4.3 (WP1500 blade properties), the stations the dissertation prints:
/// (fraction, twist deg, chord m, mass kg/m, flap EI, edge EI, GJ).
pub const TABLE_4_3: [(f64, f64, f64, f64, f64, f64, f64); 6] = [
    (0.0000, 11.1, 1.925, 1447.61, 7.6815e9, 7.6815e9, 2.6552e9),
    (0.0211, 11.1, 1.890, 173.89, 1.1281e9, 1.1281e9, 3.9418e8),
    (0.2105, 11.1, 2.800, 204.04, 3.0477e8, 6.4782e8, 1.9215e7),
    (0.4737, 3.1, 2.147, 157.61, 8.5919e7, 2.7108e8, 8.4613e6),
    (0.7368, 0.6, 1.494, 72.66, 1.3668e7, 7.0329e7, 1.6868e6),
    (1.0000, 0.0, 0.906, 11.35, 2.3129e5, 7.8741e6, 1.7943e5),
];

/// Table 4.5 for the Curve1500: stretched radius (m), maximum chord (m), tip sweep (m), GJ factor.
pub const TABLE_4_5: (f64, f64, f64, f64) = (39.15, 2.8, 2.8, 0.26);

/// The derived blade against the dissertation's tables 4.3 and 4.5, as text.
pub fn report(base: &BaseRotor, s: &ScaledBlade) -> String {
    use std::fmt::Write;
    let mut o = String::new();
    let rc = &s.recipe;
    let (r45, c45, sw45, gj45) = TABLE_4_5;
    let _ = writeln!(o, "Scaled blade (Larwood 2009, section 4.3.1) from {}", base.fst.display());
    let _ = writeln!(o, "{:<44} {:>12} {:>12} {:>12}", "", "baseline", "derived", "table 4.5");
    let _ = writeln!(o, "{:<44} {:>12.3} {:>12.3} {:>12.2}", "tip radius (m)", base.tip_rad, s.tip_rad, r45);
    let area = |r: f64| std::f64::consts::PI * r * r;
    let _ = writeln!(o, "{:<44} {:>12.1} {:>12.1} {:>12}", "swept area pi R^2 (m^2)", area(base.tip_rad), area(s.tip_rad), format!("x{:.4}", area(r45) / area(base.tip_rad)));
    let _ = writeln!(o, "{:<44} {:>12.3} {:>12.3} {:>12.2}", "maximum chord (m), at 25% radius", s.chord_max, s.chord_max, c45);
    let _ = writeln!(o, "{:<44} {:>12.3} {:>12.3} {:>12.2}", "tip sweep, eq. 3.27 (m)", base.stations.last().map_or(0.0, |x| x.sweep), rc.tip_sweep, sw45);
    let _ = writeln!(o, "{:<44} {:>12} {:>12.2} {:>12.2}", "GJ factor", "1", rc.gj_factor, gj45);
    let _ = writeln!(o, "radius ratio {:.5}; design tip-speed ratio {} x {:.5} = {:.4}", s.radius_ratio, rc.design_tsr, s.radius_ratio, s.design_tsr);
    let dp = s.design_point;
    let _ = writeln!(
        o,
        "design airfoil at {:.0}% radius: {} (max L/D {:.1} at alpha {:.2} deg, C_L {:.4}, C_D {:.5})",
        100.0 * rc.betz_at,
        base.foil_names.get(s.design_foil - 1).map(String::as_str).unwrap_or("?"),
        dp.lift_to_drag(),
        dp.alpha.to_degrees(),
        dp.cl,
        dp.cd
    );
    let _ = writeln!(
        o,
        "Betz chord at {:.0}% radius: 16 pi R / (9 B C_L lambda sqrt(lambda_r^2 + 4/9)) = {:.4} m (baseline chord there {:.4} m)",
        100.0 * rc.betz_at,
        s.chord_betz,
        base.chord_at(rc.betz_at * base.tip_rad)
    );
    let _ = writeln!(o, "Betz twist: atan(2 / (3 lambda_r)) - alpha_D, at most {} deg; chord at least {} m", rc.max_twist_deg, rc.min_chord);
    let _ = writeln!(
        o,
        "mass factor {:.5} (static moment about the root {:.4e} kg m, baseline {:.4e}); blade mass {:.0} kg (baseline {:.0})",
        s.mass_factor,
        s.static_moment_new,
        s.static_moment_base,
        blade_mass(&s.stations, s.blade_length()),
        blade_mass(&base.stations, base.blade_length())
    );
    let _ = writeln!(o, "\nAt table 4.3's stations: WP1500 (table 4.3) | WP1500 deck | derived");
    let _ = writeln!(o, "{:>6} | {:>5} {:>6} {:>8} {:>9} {:>9} {:>9} | {:>5} {:>6} {:>8} {:>9} | {:>5} {:>6} {:>8} {:>9} {:>9} {:>9} {:>6}", "fract", "twist", "chord", "mass", "flap EI", "edge EI", "GJ", "twist", "chord", "mass", "GJ", "twist", "chord", "mass", "flap EI", "edge EI", "GJ", "sweep");
    let lb = base.blade_length();
    let col = |st: &[Station], f: f64, g: fn(&Station) -> f64| interp(f, &st.iter().map(|x| (x.fract, g(x))).collect::<Vec<_>>());
    for &(f, tw, ch, m, ef, ee, gj) in &TABLE_4_3 {
        let r0 = base.hub_rad + f * lb;
        let r1 = s.hub_rad + f * s.blade_length();
        let _ = writeln!(
            o,
            "{:>6.4} | {:>5.1} {:>6.3} {:>8.2} {:>9.3e} {:>9.3e} {:>9.3e} | {:>5.2} {:>6.3} {:>8.2} {:>9.3e} | {:>5.2} {:>6.3} {:>8.2} {:>9.3e} {:>9.3e} {:>9.3e} {:>6.3}",
            f,
            tw,
            ch,
            m,
            ef,
            ee,
            gj,
            col(&base.stations, f, |x| x.twist_deg),
            base.chord_at(r0),
            col(&base.stations, f, |x| x.mass),
            col(&base.stations, f, |x| x.gj_stff),
            col(&s.stations, f, |x| x.twist_deg),
            s.chord(base, r1),
            col(&s.stations, f, |x| x.mass),
            col(&s.stations, f, |x| x.flp_stff),
            col(&s.stations, f, |x| x.edg_stff),
            col(&s.stations, f, |x| x.gj_stff),
            col(&s.stations, f, |x| x.sweep),
        );
    }
    let _ = writeln!(o, "\nAeroDyn elements: r (m), twist (deg), chord (m), airfoil (baseline chord at the same r/R)");
    for e in &s.elements {
        let _ = writeln!(o, "  {:>8.4} {:>7.3} {:>7.4}  {}  ({:.4})", e.r, e.twist_deg, e.chord, e.foil, base.chord_at(e.r / s.tip_rad * base.tip_rad));
    }
    o
}
