//! The degree-of-freedom layout (FAST_Mods.f90 module DOFs; FAST.f90 Initialize and
//! SetEnabledDOFIndexArrays), laid out as CurveFAST's table 3.2 (Larwood 2009, section 3.3).
//!
//! | 0-based index | DOF | FAST v7 1-based index |
//! |---|---|---|
//! | 0..=5 | platform Sg, Sw, Hv, R, P, Y | 1..=6 |
//! | 6, 7, 8, 9 | TFA1, TSS1, TFA2, TSS2 | 7, 8, 9, 10 |
//! | 10, 11, 12, 13, 14 | Yaw, RFrl, GeAz, DrTr, TFrl | 11, 12, 13, 14, 15 |
//! | 15 + 4k + (0, 1, 2) | blade k (0-based) F1, E1, F2 | 16 + 3k + (0, 1, 2) |
//! | 15 + 4k + 3 | blade k T1 (torsion, CurveFAST) | none |
//! | 23 | teeter (2-bladed rotors) | 22 |
//!
//! So NDOF is 24 for a 2-bladed rotor (15 + 2*4 + teeter) and 27 for a 3-bladed one. For
//! plain FAST decks the torsion DOFs exist but are disabled (their flag is false and no mode
//! shape drives them); FAST v7 itself counts 22 / 24 DOFs, which the `.fsm` summary reports
//! ([`DOFs::NDOF_FAST`]). [`fast_v7_to_layout`] maps FAST v7 indices to this layout.

#![allow(non_snake_case, non_upper_case_globals)]

/// Platform surge.
pub const DOF_Sg: usize = 0;
/// Platform sway.
pub const DOF_Sw: usize = 1;
/// Platform heave.
pub const DOF_Hv: usize = 2;
/// Platform roll.
pub const DOF_R: usize = 3;
/// Platform pitch.
pub const DOF_P: usize = 4;
/// Platform yaw.
pub const DOF_Y: usize = 5;
/// First tower fore-aft mode.
pub const DOF_TFA1: usize = 6;
/// First tower side-to-side mode.
pub const DOF_TSS1: usize = 7;
/// Second tower fore-aft mode.
pub const DOF_TFA2: usize = 8;
/// Second tower side-to-side mode.
pub const DOF_TSS2: usize = 9;
/// Nacelle yaw.
pub const DOF_Yaw: usize = 10;
/// Rotor furl.
pub const DOF_RFrl: usize = 11;
/// Generator azimuth.
pub const DOF_GeAz: usize = 12;
/// Drivetrain torsional flexibility.
pub const DOF_DrTr: usize = 13;
/// Tail furl.
pub const DOF_TFrl: usize = 14;
/// Teeter (2-bladed rotors only; for 3 blades this index is blade 3's first flap mode).
pub const DOF_Teet: usize = 23;
/// Number of DOFs ahead of the blade DOFs.
pub const NDOF_NON_BLADE: usize = 15;
/// Blade DOFs per blade (F1, E1, F2, T1).
pub const NDOF_PER_BLADE: usize = 4;
/// Number of time levels kept by FAST's predictor-corrector integrator (FAST `NMX`).
pub const NMX: usize = 9;

/// First index of blade `k`'s DOFs (0-based blade).
pub const fn blade_dof_base(k: usize) -> usize {
    NDOF_NON_BLADE + NDOF_PER_BLADE * k
}

/// Total DOF count of the layout for `num_bl` blades (24 or 27).
pub const fn ndof(num_bl: usize) -> usize {
    NDOF_NON_BLADE + NDOF_PER_BLADE * num_bl + if num_bl == 2 { 1 } else { 0 }
}

/// Maps a FAST v7 DOF index (1-based, as in FAST_Mods / `DOF_Desc`) to this layout (0-based).
/// Returns `None` for indices FAST does not have for this blade count.
pub fn fast_v7_to_layout(fast_index: usize, num_bl: usize) -> Option<usize> {
    let fast_ndof = if num_bl == 2 { 22 } else { 24 };
    if fast_index == 0 || fast_index > fast_ndof {
        return None;
    }
    if fast_index <= NDOF_NON_BLADE {
        return Some(fast_index - 1);
    }
    if num_bl == 2 && fast_index == 22 {
        return Some(DOF_Teet);
    }
    let b = fast_index - 16; // 0-based position among FAST's blade DOFs
    Some(blade_dof_base(b / 3) + b % 3)
}

/// The DOF parameters (FAST module DOFs, the parameter part) and the DOF-index arrays of
/// Initialize. DOF indices are 0-based into the state vectors of length `NDOF`.
#[derive(Debug, Clone, PartialEq)]
pub struct DOFs {
    /// Number of DOFs in this layout (24 for 2 blades, 27 for 3).
    pub NDOF: usize,
    /// The number FAST v7 would have (22 / 24): the `.fsm` count.
    pub NDOF_FAST: usize,
    /// `NDOF + 1`, the width of the augmented matrix `[M | f]`.
    pub NAug: usize,
    /// Flap-mode DOF indices, `DOF_BF[k][mode]` (mode 0 = first, 1 = second).
    pub DOF_BF: Vec<[usize; 2]>,
    /// Edge-mode DOF indices, `DOF_BE[k][0]`.
    pub DOF_BE: Vec<[usize; 1]>,
    /// Torsion-mode DOF indices, `DOF_BT[k][0]` (CurveFAST).
    pub DOF_BT: Vec<[usize; 1]>,
    /// Whether each DOF is enabled at start-up (FAST `DOF_Flag` / `DOF_FlagInit`).
    pub DOF_Flag: Vec<bool>,
    /// FAST's DOF descriptions (with the 0-based internal index name).
    pub DOF_Desc: Vec<String>,
    /// DOFs contributing to the angular velocity of the platform (body X). `NPX = PX.len()`.
    pub PX: Vec<usize>,
    /// ... of the tower elements (body F).
    pub PF: Vec<usize>,
    /// ... of the tower top / base plate (body B).
    pub PB: Vec<usize>,
    /// ... of the nacelle (body N).
    pub PN: Vec<usize>,
    /// ... of the structure that furls with the rotor (body R).
    pub PR: Vec<usize>,
    /// ... of the low-speed shaft (body L).
    pub PL: Vec<usize>,
    /// ... of the hub (body H); includes teeter for 2 blades.
    pub PH: Vec<usize>,
    /// ... of the blade elements of blade k (body M), `PM[k]`; FAST's list plus the blade's
    /// torsion DOF (whose partial velocities vanish for polynomial modes).
    pub PM: Vec<Vec<usize>>,
    /// ... of the generator (body G).
    pub PG: Vec<usize>,
    /// ... of the tail (body A).
    pub PA: Vec<usize>,
}

impl DOFs {
    /// Builds the layout for `num_bl` blades with every DOF disabled (FAST Initialize, the
    /// index part); [`crate::model::Turbine`] then sets the flags from the feature switches.
    pub fn new(num_bl: usize) -> DOFs {
        let n = ndof(num_bl);
        let DOF_BF: Vec<[usize; 2]> =
            (0..num_bl).map(|k| [blade_dof_base(k), blade_dof_base(k) + 2]).collect();
        let DOF_BE: Vec<[usize; 1]> = (0..num_bl).map(|k| [blade_dof_base(k) + 1]).collect();
        let DOF_BT: Vec<[usize; 1]> = (0..num_bl).map(|k| [blade_dof_base(k) + 3]).collect();

        let PX = vec![DOF_R, DOF_P, DOF_Y];
        let PF = vec![DOF_R, DOF_P, DOF_Y, DOF_TFA1, DOF_TSS1, DOF_TFA2, DOF_TSS2];
        let PB = PF.clone();
        let mut PN = PF.clone();
        PN.push(DOF_Yaw);
        let mut PR = PN.clone();
        PR.push(DOF_RFrl);
        let mut PL = PR.clone();
        PL.extend([DOF_GeAz, DOF_DrTr]);
        let mut PH = PL.clone();
        if num_bl == 2 {
            PH.push(DOF_Teet);
        }
        let PM = (0..num_bl)
            .map(|k| {
                let mut v = PH.clone();
                v.extend([DOF_BF[k][0], DOF_BE[k][0], DOF_BF[k][1], DOF_BT[k][0]]);
                v
            })
            .collect();
        let mut PG = PR.clone();
        PG.push(DOF_GeAz);
        let mut PA = PN.clone();
        PA.push(DOF_TFrl);

        let mut DOF_Desc = vec![String::new(); n];
        let named = [
            (DOF_Sg, "Platform horizontal surge translation DOF (internal DOF index = DOF_Sg)"),
            (DOF_Sw, "Platform horizontal sway translation DOF (internal DOF index = DOF_Sw)"),
            (DOF_Hv, "Platform vertical heave translation DOF (internal DOF index = DOF_Hv)"),
            (DOF_R, "Platform roll tilt rotation DOF (internal DOF index = DOF_R)"),
            (DOF_P, "Platform pitch tilt rotation DOF (internal DOF index = DOF_P)"),
            (DOF_Y, "Platform yaw rotation DOF (internal DOF index = DOF_Y)"),
            (DOF_TFA1, "1st tower fore-aft bending mode DOF (internal DOF index = DOF_TFA1)"),
            (DOF_TSS1, "1st tower side-to-side bending mode DOF (internal DOF index = DOF_TSS1)"),
            (DOF_TFA2, "2nd tower fore-aft bending mode DOF (internal DOF index = DOF_TFA2)"),
            (DOF_TSS2, "2nd tower side-to-side bending mode DOF (internal DOF index = DOF_TSS2)"),
            (DOF_Yaw, "Nacelle yaw DOF (internal DOF index = DOF_Yaw)"),
            (DOF_RFrl, "Rotor-furl DOF (internal DOF index = DOF_RFrl)"),
            (DOF_GeAz, "Variable speed generator DOF (internal DOF index = DOF_GeAz)"),
            (DOF_DrTr, "Drivetrain rotational-flexibility DOF (internal DOF index = DOF_DrTr)"),
            (DOF_TFrl, "Tail-furl DOF (internal DOF index = DOF_TFrl)"),
        ];
        for (i, d) in named {
            DOF_Desc[i] = d.to_string();
        }
        for k in 0..num_bl {
            let b = k + 1;
            DOF_Desc[DOF_BF[k][0]] = format!(
                "1st flapwise bending-mode DOF of blade {b} (internal DOF index = DOF_BF({b},1))"
            );
            DOF_Desc[DOF_BE[k][0]] = format!(
                "1st edgewise bending-mode DOF of blade {b} (internal DOF index = DOF_BE({b},1))"
            );
            DOF_Desc[DOF_BF[k][1]] = format!(
                "2nd flapwise bending-mode DOF of blade {b} (internal DOF index = DOF_BF({b},2))"
            );
            DOF_Desc[DOF_BT[k][0]] = format!(
                "1st torsion-mode DOF of blade {b} (internal DOF index = DOF_BT({b},1))"
            );
        }
        if num_bl == 2 {
            DOF_Desc[DOF_Teet] = "Hub teetering DOF (internal DOF index = DOF_Teet)".to_string();
        }

        DOFs {
            NDOF: n,
            NDOF_FAST: if num_bl == 2 { 22 } else { 24 },
            NAug: n + 1,
            DOF_BF,
            DOF_BE,
            DOF_BT,
            DOF_Flag: vec![false; n],
            DOF_Desc,
            PX,
            PF,
            PB,
            PN,
            PR,
            PL,
            PH,
            PM,
            PG,
            PA,
        }
    }

    /// Number of enabled DOFs for these flags (FAST `NActvDOF`).
    pub fn n_active(&self) -> usize {
        self.DOF_Flag.iter().filter(|&&f| f).count()
    }

    /// FAST SetEnabledDOFIndexArrays for the flags `flag` (the start-up flags are
    /// `self.DOF_Flag`; the simulation calls this again whenever a flag changes).
    pub fn enabled_index_arrays(&self, flag: &[bool]) -> EnabledDofs {
        let num_bl = self.DOF_BF.len();
        let mut e = EnabledDofs {
            NActvDOF: 0,
            PS: Vec::new(),
            PCE: Vec::new(),
            PDE: Vec::new(),
            PIE: Vec::new(),
            PTTE: Vec::new(),
            PTE: Vec::new(),
            PSBE: vec![Vec::new(); num_bl],
            PSE: vec![Vec::new(); num_bl],
            PUE: Vec::new(),
            PYE: Vec::new(),
            SrtPS: Vec::new(),
            SrtPSNAUG: Vec::new(),
            Diag: vec![None; self.NDOF],
        };
        // which subscript arrays each non-blade DOF belongs to, in FAST's test order:
        // (dof, CE, DE, IE, TTE, TE, SE, UE, YE)
        type Row = (usize, bool, bool, bool, bool, bool, bool, bool, bool);
        let mut rows: Vec<Row> = Vec::new();
        for d in [DOF_Sg, DOF_Sw, DOF_Hv, DOF_R, DOF_P, DOF_Y] {
            rows.push((d, true, true, true, false, true, true, true, true));
        }
        for d in [DOF_TFA1, DOF_TSS1, DOF_TFA2, DOF_TSS2] {
            rows.push((d, true, true, true, true, true, true, true, false));
        }
        rows.push((DOF_Yaw, true, true, true, false, false, true, true, false));
        rows.push((DOF_TFrl, false, false, true, false, false, false, false, false));
        rows.push((DOF_RFrl, true, true, false, false, false, true, false, false));
        rows.push((DOF_GeAz, true, false, false, false, false, true, false, false));
        rows.push((DOF_DrTr, true, false, false, false, false, true, false, false));
        if num_bl == 2 {
            rows.push((DOF_Teet, true, false, false, false, false, true, false, false));
        }
        for (d, ce, de, ie, tte, te, se, ue, ye) in rows {
            if !flag[d] {
                continue;
            }
            e.PS.push(d);
            if ce {
                e.PCE.push(d);
            }
            if de {
                e.PDE.push(d);
            }
            if ie {
                e.PIE.push(d);
            }
            if tte {
                e.PTTE.push(d);
            }
            if te {
                e.PTE.push(d);
            }
            if se {
                for p in e.PSE.iter_mut() {
                    p.push(d);
                }
            }
            if ue {
                e.PUE.push(d);
            }
            if ye {
                e.PYE.push(d);
            }
        }
        // blade DOFs: all blades' F1, then all E1, then all F2, then (CurveFAST) all T1
        let blade_dof = |k: usize, m: usize| match m {
            0 => self.DOF_BF[k][0],
            1 => self.DOF_BE[k][0],
            2 => self.DOF_BF[k][1],
            _ => self.DOF_BT[k][0],
        };
        for m in 0..4 {
            for k in 0..num_bl {
                let d = blade_dof(k, m);
                if flag[d] {
                    e.PS.push(d);
                    e.PSBE[k].push(d);
                    e.PSE[k].push(d);
                }
            }
        }
        e.NActvDOF = e.PS.len();
        for (i, &f) in flag.iter().enumerate().take(self.NDOF) {
            if f {
                e.Diag[i] = Some(e.SrtPS.len());
                e.SrtPS.push(i);
            }
        }
        e.SrtPSNAUG = e.SrtPS.clone();
        e.SrtPSNAUG.push(self.NDOF); // the forcing column of the augmented matrix
        e
    }
}

/// The vector-subscript arrays of FAST SetEnabledDOFIndexArrays: which enabled DOFs
/// contribute to the QD2T-related accelerations of each point. All indices 0-based; the
/// `NP*` counts of FAST are the lengths.
#[derive(Debug, Clone, PartialEq)]
pub struct EnabledDofs {
    /// Number of enabled DOFs.
    pub NActvDOF: usize,
    /// All enabled DOFs, in FAST's (linearization state) order.
    pub PS: Vec<usize>,
    /// ... contributing to the rotor-furl axis / hub / rotor (point C etc.).
    pub PCE: Vec<usize>,
    /// ... to the center of mass of the structure that furls with the rotor (point D).
    pub PDE: Vec<usize>,
    /// ... to the tail boom CM (point I).
    pub PIE: Vec<usize>,
    /// ... to the tower nodes (point T), tower DOFs only.
    pub PTTE: Vec<usize>,
    /// ... to the tower nodes (point T).
    pub PTE: Vec<usize>,
    /// ... to blade k's elastic DOFs only, `PSBE[k]`.
    pub PSBE: Vec<Vec<usize>>,
    /// ... to blade k's nodes (point S), `PSE[k]`.
    pub PSE: Vec<Vec<usize>>,
    /// ... to the nacelle CM (point U).
    pub PUE: Vec<usize>,
    /// ... to the platform CM (point Y).
    pub PYE: Vec<usize>,
    /// Enabled DOFs sorted by index.
    pub SrtPS: Vec<usize>,
    /// `SrtPS` plus the forcing column `NDOF` of the augmented matrix.
    pub SrtPSNAUG: Vec<usize>,
    /// `Diag[i]` = position of DOF i within `SrtPS` (None when disabled).
    pub Diag: Vec<Option<usize>>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_sizes_and_mapping() {
        assert_eq!(ndof(2), 24);
        assert_eq!(ndof(3), 27);
        // FAST 16,17,18 -> blade 1 F1,E1,F2; 19 -> blade 2 F1; 22 (2 blades) -> teeter
        assert_eq!(fast_v7_to_layout(16, 3), Some(15));
        assert_eq!(fast_v7_to_layout(18, 3), Some(17));
        assert_eq!(fast_v7_to_layout(19, 3), Some(19));
        assert_eq!(fast_v7_to_layout(24, 3), Some(25));
        assert_eq!(fast_v7_to_layout(22, 2), Some(DOF_Teet));
        assert_eq!(fast_v7_to_layout(21, 2), Some(21));
        assert_eq!(fast_v7_to_layout(13, 2), Some(DOF_GeAz));
        assert_eq!(fast_v7_to_layout(23, 2), None);
        let d = DOFs::new(3);
        assert_eq!(d.DOF_BF[2], [23, 25]);
        assert_eq!(d.DOF_BE[2], [24]);
        assert_eq!(d.DOF_BT[2], [26]);
        assert_eq!(d.PM[0].len(), 15);
        let d2 = DOFs::new(2);
        assert_eq!(d2.PH.last(), Some(&DOF_Teet));
        assert_eq!(d2.DOF_BT[1], [22]);
    }

    #[test]
    fn enabled_arrays_follow_fast_order() {
        let d = DOFs::new(2);
        let mut f = vec![false; d.NDOF];
        for i in [DOF_TFA1, DOF_GeAz, DOF_Teet, d.DOF_BF[0][0], d.DOF_BF[1][0], d.DOF_BE[0][0]] {
            f[i] = true;
        }
        let e = d.enabled_index_arrays(&f);
        assert_eq!(e.NActvDOF, 6);
        assert_eq!(e.PS, vec![DOF_TFA1, DOF_GeAz, DOF_Teet, 15, 19, 16]);
        assert_eq!(e.PTTE, vec![DOF_TFA1]);
        assert_eq!(e.PSE[0], vec![DOF_TFA1, DOF_GeAz, DOF_Teet, 15, 16]);
        assert_eq!(e.PSBE[1], vec![19]);
        assert_eq!(e.SrtPS, vec![DOF_TFA1, DOF_GeAz, 15, 16, 19, DOF_Teet]);
        assert_eq!(e.Diag[DOF_Teet], Some(5));
        assert_eq!(*e.SrtPSNAUG.last().unwrap(), d.NDOF);
    }
}
