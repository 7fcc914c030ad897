//! Interpolation of the distributed blade and tower properties onto the analysis nodes
//! (FAST_IO.f90 InterpBld, InterpTwr; NWTC_Num InterpStp).

#![allow(non_snake_case, non_upper_case_globals)]

/// NWTC InterpStp: linear interpolation of `y(x)` at `xval` with `x` ascending, holding the
/// end values outside the table. `ind` is the search start and is updated (FAST keeps it
/// between successive calls to speed up monotone sweeps; the result does not depend on it).
pub fn InterpStp(xval: f64, x: &[f64], y: &[f64], ind: &mut usize) -> f64 {
    let n = x.len();
    if n == 0 {
        return 0.0;
    }
    if n == 1 || xval <= x[0] {
        *ind = 0;
        return y[0];
    }
    if xval >= x[n - 1] {
        *ind = n - 2;
        return y[n - 1];
    }
    let mut i = (*ind).min(n - 2);
    loop {
        if xval < x[i] {
            i -= 1;
        } else if xval >= x[i + 1] {
            i += 1;
        } else {
            *ind = i;
            return (y[i + 1] - y[i]) * (xval - x[i]) / (x[i + 1] - x[i]) + y[i];
        }
    }
}

/// The distributed properties of one blade file, as InterpBld reads them (FAST names; mass
/// and stiffness already multiplied by AdjBlMs / AdjFlSt / AdjEdSt; StrcTwst in radians:
/// FAST interpolates degrees and converts after, which is the same linear map).
/// Columns a file does not have (FAST decks without the ADAMS columns) are empty.
#[derive(Debug, Clone, Default)]
pub struct BladeStations {
    pub BlFract: Vec<f64>,
    pub AerCen: Vec<f64>,
    pub StrcTwst: Vec<f64>,
    pub BMassDen: Vec<f64>,
    pub FlpStff: Vec<f64>,
    pub EdgStff: Vec<f64>,
    pub GJStff: Vec<f64>,
    pub EAStff: Vec<f64>,
    pub Alpha: Vec<f64>,
    pub FlpIner: Vec<f64>,
    pub EdgIner: Vec<f64>,
    pub PrecrvRef: Vec<f64>,
    pub PreswpRef: Vec<f64>,
    pub FlpcgOf: Vec<f64>,
    pub EdgcgOf: Vec<f64>,
    pub FlpEAOf: Vec<f64>,
    pub EdgEAOf: Vec<f64>,
}

/// One blade's properties at the analysis nodes (InterpBld's output for blade K).
#[derive(Debug, Clone, Default)]
pub struct InterpolatedBlade {
    pub AeroCent: Vec<f64>,
    /// Structural twist (rad).
    pub ThetaS: Vec<f64>,
    pub MassB: Vec<f64>,
    pub StiffBF: Vec<f64>,
    pub StiffBE: Vec<f64>,
    pub StiffBGJ: Vec<f64>,
    pub StiffBEA: Vec<f64>,
    pub BAlpha: Vec<f64>,
    pub InerBFlp: Vec<f64>,
    pub InerBEdg: Vec<f64>,
    /// BldNodes + 1 entries: the last is the tip (the last input station's value).
    pub RefAxisxb: Vec<f64>,
    pub RefAxisyb: Vec<f64>,
    pub cgOffBFlp: Vec<f64>,
    pub cgOffBEdg: Vec<f64>,
    pub EAOffBFlp: Vec<f64>,
    pub EAOffBEdg: Vec<f64>,
}

/// Interpolates column `y` of a station table at every node; an empty column gives zeros.
fn interp_column(nodes: &[f64], x: &[f64], y: &[f64]) -> Vec<f64> {
    if y.is_empty() {
        return vec![0.0; nodes.len()];
    }
    let mut ind = 0;
    nodes.iter().map(|&v| InterpStp(v, x, y, &mut ind)).collect()
}

/// FAST InterpBld: the blade-file columns at the normalised node radii `RNodesNorm`
/// (a single input station means a uniform blade).
pub fn InterpBld(RNodesNorm: &[f64], s: &BladeStations) -> InterpolatedBlade {
    let x = &s.BlFract;
    let c = |y: &Vec<f64>| interp_column(RNodesNorm, x, y);
    let with_tip = |y: &Vec<f64>| {
        let mut v = interp_column(RNodesNorm, x, y);
        v.push(y.last().copied().unwrap_or(0.0));
        v
    };
    InterpolatedBlade {
        AeroCent: c(&s.AerCen),
        ThetaS: c(&s.StrcTwst),
        MassB: c(&s.BMassDen),
        StiffBF: c(&s.FlpStff),
        StiffBE: c(&s.EdgStff),
        StiffBGJ: c(&s.GJStff),
        StiffBEA: c(&s.EAStff),
        BAlpha: c(&s.Alpha),
        InerBFlp: c(&s.FlpIner),
        InerBEdg: c(&s.EdgIner),
        RefAxisxb: with_tip(&s.PrecrvRef),
        RefAxisyb: with_tip(&s.PreswpRef),
        cgOffBFlp: c(&s.FlpcgOf),
        cgOffBEdg: c(&s.EdgcgOf),
        EAOffBFlp: c(&s.FlpEAOf),
        EAOffBEdg: c(&s.EdgEAOf),
    }
}

/// The distributed properties of the tower file (FAST names; TMassDen, TwFAStif and
/// TwSSStif already multiplied by AdjTwMa / AdjFASt / AdjSSSt). Missing columns are empty.
#[derive(Debug, Clone, Default)]
pub struct TowerStations {
    pub HtFract: Vec<f64>,
    pub TMassDen: Vec<f64>,
    pub TwFAStif: Vec<f64>,
    pub TwSSStif: Vec<f64>,
    pub TwGJStif: Vec<f64>,
    pub TwEAStif: Vec<f64>,
    pub TwFAIner: Vec<f64>,
    pub TwSSIner: Vec<f64>,
    pub TwFAcgOf: Vec<f64>,
    pub TwSScgOf: Vec<f64>,
}

/// The tower at its analysis nodes (InterpTwr's output).
#[derive(Debug, Clone, Default)]
pub struct InterpolatedTower {
    pub DHNodes: Vec<f64>,
    pub HNodes: Vec<f64>,
    pub HNodesNorm: Vec<f64>,
    pub MassT: Vec<f64>,
    pub StiffTFA: Vec<f64>,
    pub StiffTSS: Vec<f64>,
    pub StiffTGJ: Vec<f64>,
    pub StiffTEA: Vec<f64>,
    pub InerTFA: Vec<f64>,
    pub InerTSS: Vec<f64>,
    pub cgOffTFA: Vec<f64>,
    pub cgOffTSS: Vec<f64>,
}

/// FAST InterpTwr: `TwrNodes` equal elements over the flexible length `TwrFlexL`, nodes at
/// the element centres, tower-file columns interpolated there.
pub fn InterpTwr(TwrNodes: usize, TwrFlexL: f64, s: &TowerStations) -> InterpolatedTower {
    let mut DHNodes = Vec::with_capacity(TwrNodes);
    let mut HNodes: Vec<f64> = Vec::with_capacity(TwrNodes);
    for j in 0..TwrNodes {
        let dh = TwrFlexL / TwrNodes as f64;
        let h = if j == 0 { 0.5 * dh } else { HNodes[j - 1] + 0.5 * (dh + DHNodes[j - 1]) };
        DHNodes.push(dh);
        HNodes.push(h);
    }
    let HNodesNorm: Vec<f64> = HNodes.iter().map(|h| h / TwrFlexL).collect();
    let x = &s.HtFract;
    let c = |y: &Vec<f64>| interp_column(&HNodesNorm, x, y);
    InterpolatedTower {
        MassT: c(&s.TMassDen),
        StiffTFA: c(&s.TwFAStif),
        StiffTSS: c(&s.TwSSStif),
        StiffTGJ: c(&s.TwGJStif),
        StiffTEA: c(&s.TwEAStif),
        InerTFA: c(&s.TwFAIner),
        InerTSS: c(&s.TwSSIner),
        cgOffTFA: c(&s.TwFAcgOf),
        cgOffTSS: c(&s.TwSScgOf),
        DHNodes,
        HNodes,
        HNodesNorm,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpstp_clamps_and_interpolates() {
        let x = [0.0, 0.5, 1.0];
        let y = [1.0, 3.0, 4.0];
        let mut i = 0;
        assert_eq!(InterpStp(-1.0, &x, &y, &mut i), 1.0);
        assert_eq!(InterpStp(2.0, &x, &y, &mut i), 4.0);
        assert!((InterpStp(0.25, &x, &y, &mut i) - 2.0).abs() < 1e-15);
        assert!((InterpStp(0.75, &x, &y, &mut i) - 3.5).abs() < 1e-15);
        // start index after the point still finds it
        i = 1;
        assert!((InterpStp(0.1, &x, &y, &mut i) - 1.4).abs() < 1e-15);
        // single station: uniform
        assert_eq!(InterpStp(0.3, &[0.0], &[7.0], &mut i), 7.0);
    }

    #[test]
    fn tower_nodes_are_element_centres() {
        let s = TowerStations {
            HtFract: vec![0.0, 1.0],
            TMassDen: vec![100.0, 50.0],
            TwFAStif: vec![1.0, 1.0],
            TwSSStif: vec![1.0, 1.0],
            ..Default::default()
        };
        let t = InterpTwr(4, 20.0, &s);
        assert_eq!(t.DHNodes, vec![5.0; 4]);
        assert_eq!(t.HNodes, vec![2.5, 7.5, 12.5, 17.5]);
        assert!((t.MassT[1] - (100.0 - 50.0 * 0.375)).abs() < 1e-12);
        assert_eq!(t.StiffTGJ, vec![0.0; 4]);
    }
}
