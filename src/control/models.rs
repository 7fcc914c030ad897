//! The stateless models of FAST v7's drivetrain and hinges, one function per formula, so
//! that each can be checked by hand. [`super::ServoDyn`] strings them together with the
//! on/off logic and the user routines.
#![allow(non_snake_case)]

use super::params::{FurlSpring, SimpleInductionGen, SimpleVs, TeeterParams, TheveninGen};

/// Fortran `SIGN(a, b)`: |a| with the sign of b (b = 0 counts as positive).
pub fn fsign(a: f64, b: f64) -> f64 {
    if b >= 0.0 {
        a.abs()
    } else {
        -a.abs()
    }
}

/// Electrical power from mechanical torque and speed with the generator efficiency
/// subtractive when generating and additive when motoring (DrvTrTrq).
pub fn elec_pwr_with_eff(GenTrq: f64, HSS_Spd: f64, GenEff: f64) -> f64 {
    if GenTrq > 0.0 {
        GenTrq * HSS_Spd * GenEff
    } else {
        GenTrq * HSS_Spd / GenEff
    }
}

/// Simple induction generator (DrvTrTrq, GenModel 1): linear in slip up to the pull-out
/// slip, constant pull-out torque beyond. Returns the torque (N·m, HSS side).
pub fn sig_torque(g: &SimpleInductionGen, HSS_Spd: f64) -> f64 {
    let Slip = HSS_Spd - g.SIG_SySp;
    if Slip.abs() > g.SIG_POSl {
        fsign(g.SIG_POTq, Slip)
    } else {
        Slip * g.SIG_Slop
    }
}

/// Thevenin-equivalent induction generator torque (DrvTrTrq, GenModel 2):
/// `T = A0 VLL² s / (C0 + C1 s + C2 s²)` with the slip ratio `s = (Ω - Ωsync)/Ωsync`.
pub fn thevenin_torque(g: &TheveninGen, HSS_Spd: f64) -> f64 {
    let SlipRat = (HSS_Spd - g.TEC_SySp) / g.TEC_SySp;
    g.TEC_A0 * g.TEC_VLL * g.TEC_VLL * SlipRat / (g.TEC_C0 + g.TEC_C1 * SlipRat + g.TEC_C2 * SlipRat * SlipRat)
}

/// Thevenin generator electrical power: mechanical power less the stator and rotor copper
/// losses from the equivalent-circuit currents (DrvTrTrq, GenModel 2). `GenTrq` is the torque
/// actually applied (including any linearisation perturbation). At exactly synchronous speed
/// FAST's formula divides by zero (0/0 currents); the limit, no rotor current, is used there.
pub fn thevenin_elec_pwr(g: &TheveninGen, HSS_Spd: f64, GenTrq: f64) -> f64 {
    let SlipRat = (HSS_Spd - g.TEC_SySp) / g.TEC_SySp;
    let xe = g.TEC_Xe1 + g.TEC_RLR;
    // Rotor current I2 = V1a (re - j xe)/ComDenom, magnetising current Im = -j V1a/MR.
    let i2 = if SlipRat == 0.0 {
        (0.0, 0.0)
    } else {
        let re = g.TEC_Re1 - g.TEC_RRes / SlipRat;
        let ComDenom = re * re + xe * xe;
        (g.TEC_V1a * re / ComDenom, -g.TEC_V1a * xe / ComDenom)
    };
    let im = (0.0, -g.TEC_V1a / g.TEC_MR);
    let i1 = (i2.0 + im.0, i2.1 + im.1);
    let PwrLossS = 3.0 * (i1.0 * i1.0 + i1.1 * i1.1) * g.TEC_SRes;
    let PwrLossR = 3.0 * (i2.0 * i2.0 + i2.1 * i2.1) * g.TEC_RRes;
    GenTrq * HSS_Spd - PwrLossS - PwrLossR
}

/// Simple variable-speed torque (DrvTrTrq, VSContrl 1): region 2 `K Ω²` below the
/// transition speed, the region-2½ induction line `slope (Ω - Ωsync)` up to rated, constant
/// rated torque in region 3. (Region 1, below cut-in, is the generator being off line.)
pub fn simple_vs_torque(v: &SimpleVs, HSS_Spd: f64) -> f64 {
    if HSS_Spd >= v.VS_RtGnSp {
        v.VS_RtTq
    } else if HSS_Spd < v.VS_TrGnSp {
        v.VS_Rgn2K * HSS_Spd * HSS_Spd
    } else {
        v.VS_Slope * (HSS_Spd - v.VS_SySp)
    }
}

/// HSS-brake fraction of the simple model (DrvTrTrq, HSSBrMode 1): 0 before THSSBrDp, a
/// linear ramp over HSSBrDT, then 1.
pub fn hss_brake_frac_simple(ZTime: f64, THSSBrDp: f64, HSSBrDT: f64) -> f64 {
    if ZTime < THSSBrDp {
        0.0
    } else if ZTime < THSSBrDp + HSSBrDT {
        (ZTime - THSSBrDp) / HSSBrDT
    } else {
        1.0
    }
}

/// Tip-brake deployment S-curve between normal and full drag (RtHS's TBFract):
/// `f = r(2 - r)` with `r = ((t - start)/(start - end))²`, 0 before start, 1 after end.
pub fn tb_fract(ZTime: f64, BrakStrt: f64, BrakEnd: f64) -> f64 {
    if ZTime <= BrakStrt {
        0.0
    } else if ZTime < BrakEnd {
        let r = ((ZTime - BrakStrt) / (BrakStrt - BrakEnd)).powi(2);
        r * (2.0 - r)
    } else {
        1.0
    }
}

/// Tip-brake drag force along `m2` at the tip (RtHS): `m2 · sign(½ ρ v² TBDrCon, -v)` with
/// `v` the tip velocity along m2; returns the scalar factor of m2.
pub fn tip_drag_m2(TBDrCon: f64, AirDens: f64, LinVelESm2: f64) -> f64 {
    fsign(0.5 * AirDens * LinVelESm2 * LinVelESm2 * TBDrCon, -LinVelESm2)
}

/// Standard teeter model (Teeter, TeetMod 1): soft-stop spring past TeetSStP, hard-stop
/// spring past TeetHStP, linear damper and Coulomb friction. The damper acts at every angle:
/// FAST v7 reads TeetDmpP but never uses it.
pub fn teeter_moment(p: &TeeterParams, TeetDef: f64, TeetRate: f64) -> f64 {
    let AbsDef = TeetDef.abs();
    let SprgDef = AbsDef - p.TeetSStP;
    let TeetKMom = if SprgDef > 0.0 { -fsign(SprgDef * p.TeetSSSp, TeetDef) } else { 0.0 };
    let StopDef = AbsDef - p.TeetHStP;
    let TeetSMom = if StopDef > 0.0 { -p.TeetHSSp * fsign(StopDef, TeetDef) } else { 0.0 };
    let TeetDMom = -p.TeetDmp * TeetRate;
    let TeetFMom = if TeetRate == 0.0 { 0.0 } else { -fsign(p.TeetCDmp, TeetRate) };
    TeetSMom + TeetDMom + TeetKMom + TeetFMom
}

/// Standard furl model (RFurling / TFurling, mode 1): linear spring, up/down-stop springs,
/// linear damper, Coulomb damping and up/down-stop dampers.
pub fn furl_moment(p: &FurlSpring, Def: f64, Rate: f64) -> f64 {
    let mut SMom = -p.Spr * Def;
    if Def > p.USSP {
        SMom -= p.USSpr * (Def - p.USSP);
    } else if Def < p.DSSP {
        SMom -= p.DSSpr * (Def - p.DSSP);
    }
    let mut DMom = -p.Dmp * Rate;
    if Rate != 0.0 {
        DMom -= fsign(p.CDmp, Rate);
    }
    if Def > p.USDP {
        DMom -= p.USDmp * Rate;
    } else if Def < p.DSDP {
        DMom -= p.DSDmp * Rate;
    }
    SMom + DMom
}

/// Gearbox efficiency factors of RtHS for the sign of the previous LSS torque:
/// `GBoxEffFac = GBoxEff^SgnPrvLSTQ` (η when the rotor drives the generator, 1/η when power
/// flows back) and `GBoxEffFac2 = 1/GBoxEffFac - 1`, the friction term's factor.
pub fn gearbox_factors(GBoxEff: f64, SgnPrvLSTQ: i32) -> (f64, f64) {
    let fac = GBoxEff.powi(SgnPrvLSTQ);
    (fac, 1.0 / fac - 1.0)
}

/// `NINT(SIGN(1.0, LSSTorque))`, the SgnPrvLSTQ that RtHS stores for the next call.
pub fn sgn_lss_torque(torque: f64) -> i32 {
    if torque >= 0.0 {
        1
    } else {
        -1
    }
}
