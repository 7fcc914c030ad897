//! FAST v7's RtHS: the right-hand side of the equations of motion by Kane's method.
//!
//! One evaluation takes the DOF displacements and velocities (`QT`, `QDT`), computes the
//! positions, the partial angular and linear velocities (and the parts of the accelerations
//! that do not depend on `QD2T`) of every body and point, the generalised active and inertia
//! forces, fills the augmented matrix `AugMat = [M | f]` of the enabled DOFs and solves it for
//! the DOF accelerations `QD2T` (Gauss elimination, as FAST does).
//!
//! The stages, in FAST's order, each in its own file: [`kinematics`] (SetCoordSy and the
//! positions, angular velocities and partials, linear velocities and partials), [`forces`]
//! (partial forces and moments body by body, the augmented matrix), [`solve`].
//!
//! Bodies and points follow FAST: Z platform reference, Y platform CM, T tower nodes,
//! O tower top / yaw bearing, U nacelle CM, V rotor-furl pivot, D rotor-furl CM, IMU,
//! P teeter pin, Q apex of coning, C hub CM, S blade nodes, W tail-furl pivot, I boom CM,
//! J tail-fin CM, K tail-fin centre of pressure. Frames: X platform, F tower node, B tower top,
//! N nacelle, R rotor-furl, L low-speed shaft, H hub, G generator, A tail, M blade element.
//!
//! [`RtHS`] is the workspace of [`super::eom::eval`], which takes the parameters, states and
//! inputs as arguments. Aerodynamics and the control torques enter through the [`Forcing`]
//! trait, which [`super::eom::rths_call`] calls between the kinematics and the assembly
//! exactly where FAST calls AD_CalculateLoads, Control, Teeter, RFurling, TFurling, TFinAero
//! and DrvTrTrq.

#![allow(non_snake_case)]

use nalgebra::Matrix3;

use super::coords::{CoordSys, V3};
use super::eom::{Inputs, OtherStates};
use super::params::*;
use crate::error::SimError;

/// `[deriv 0 | deriv 1]` partial velocity of one body or point, per DOF.
pub type Partials = [[V3; 2]; MAXDOF];
/// A per-DOF vector (partial forces and moments).
pub type PerDof = [V3; MAXDOF];

const Z3: V3 = V3::new(0.0, 0.0, 0.0);
const ZP: Partials = [[Z3; 2]; MAXDOF];
const ZD: PerDof = [Z3; MAXDOF];

/// Inputs to the structure that the controllers set (FAST's BlPitch, YawNeut, YawRateNeut).
#[derive(Debug, Clone, Copy, Default)]
pub struct StructInputs {
    pub BlPitch: [f64; MAXBL],
    pub YawNeut: f64,
    pub YawRateNeut: f64,
}

/// Loads from aerodynamics and controls for one RtHS evaluation.
#[derive(Debug, Clone)]
pub struct Loads {
    /// Whether aerodynamic loads are applied (FAST's CompAero).
    pub CompAero: bool,
    /// Per blade and node: force along te1, force along te2 (N/m), pitching moment about te3
    /// (N m/m); AeroDyn's AllAeroLoads Force(1), Force(2), Moment(3).
    pub blade: Vec<Vec<[f64; 3]>>,
    /// Tip-brake drag coefficient times area, per blade (TBDrCon, m^2).
    pub TBDrCon: [f64; MAXBL],
    /// Tail-fin aerodynamic force components along p1, -p3 and moment about p2 (TFinAero).
    pub TFinKFx: f64,
    pub TFinKFy: f64,
    pub TFinKMz: f64,
    /// Teeter, rotor-furl and tail-furl spring/damper/stop moments (N m).
    pub TeetMom: f64,
    pub RFrlMom: f64,
    pub TFrlMom: f64,
    /// Gearbox torque on the low-speed shaft from generator, brake and losses (DrvTrTrq, N m).
    pub GBoxTrq: f64,
}

impl Loads {
    pub fn new(p: &StructParams) -> Self {
        Loads {
            CompAero: false,
            blade: vec![vec![[0.0; 3]; p.BldNodes]; p.NumBl],
            TBDrCon: [0.0; MAXBL],
            TFinKFx: 0.0,
            TFinKFy: 0.0,
            TFinKMz: 0.0,
            TeetMom: 0.0,
            RFrlMom: 0.0,
            TFrlMom: 0.0,
            GBoxTrq: 0.0,
        }
    }
}

/// What the structure needs from aerodynamics and control at each RtHS evaluation.
pub trait Forcing {
    /// FAST's Control, called first in RtHS when time > 0: may change pitch, yaw neutral
    /// angle and rate, and switch DOFs. `other` holds what the previous evaluation left
    /// (e.g. the tower-top acceleration PitchCntrl reads).
    fn control(&mut self, time: f64, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF], other: &OtherStates, inputs: &mut StructInputs, dofs: &mut Dofs) -> crate::Result<()>;
    /// Aerodynamic and control loads from the kinematics just computed (`kin`): blade loads
    /// (AD_CalculateLoads), tip-brake drag, tail-fin aerodynamics, teeter, furl and drivetrain
    /// torques.
    fn loads(&mut self, time: f64, kin: &RtHS, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF], loads: &mut Loads) -> crate::Result<()>;
    /// Whether the high-speed shaft brake is deployed at `time` (FAST: ZTime > THSSBrDp),
    /// so that the integrator must check whether it locks the generator (FixHSSBrTq).
    fn hss_brake_deployed(&self, _time: f64) -> bool {
        false
    }
    /// The brake torque the brake model currently applies, before FixHSSBrTq (HSSBrTrqC).
    fn hss_brake_torque_applied(&self) -> f64 {
        0.0
    }
    /// FixHSSBrTq's outcome: the brake torque actually needed (`locked` = the brake holds
    /// the shaft, which also switches AeroDyn's dynamic inflow to equilibrium in FAST).
    fn set_hss_brake_torque(&mut self, _torque: f64, _locked: bool) {}
}

/// No aerodynamics, no controls: free structural dynamics under gravity and the springs of
/// the model (yaw spring, drivetrain, mode stiffnesses).
pub struct NoForcing;

impl Forcing for NoForcing {
    fn control(&mut self, _: f64, _: &[f64; MAXDOF], _: &[f64; MAXDOF], _: &OtherStates, _: &mut StructInputs, _: &mut Dofs) -> crate::Result<()> {
        Ok(())
    }
    fn loads(&mut self, _: f64, _: &RtHS, _: &[f64; MAXDOF], _: &[f64; MAXDOF], l: &mut Loads) -> crate::Result<()> {
        l.CompAero = false;
        Ok(())
    }
}

/// A short list of DOF indices (FAST's PS, PCE, PSE, ... with their counts).
#[derive(Debug, Clone, Copy)]
pub struct DofList {
    pub n: usize,
    pub v: [usize; MAXDOF],
}

impl Default for DofList {
    fn default() -> Self {
        DofList { n: 0, v: [0; MAXDOF] }
    }
}

impl DofList {
    #[inline]
    pub fn push(&mut self, i: usize) {
        self.v[self.n] = i;
        self.n += 1;
    }
    #[inline]
    pub fn as_slice(&self) -> &[usize] {
        &self.v[..self.n]
    }
}

/// FAST's SetEnabledDOFIndexArrays: which enabled DOFs move which points.
#[derive(Debug, Clone, Default)]
pub struct DofSets {
    /// Sorted enabled DOFs (SrtPS) and the position of each DOF in it (Diag).
    pub SrtPS: DofList,
    pub Diag: [usize; MAXDOF],
    /// Hub CM, rotor-furl CM, tail boom, tower (incl. platform), tower only, nacelle,
    /// platform DOFs.
    pub PCE: DofList,
    pub PDE: DofList,
    pub PIE: DofList,
    pub PTE: DofList,
    pub PTTE: DofList,
    pub PUE: DofList,
    pub PYE: DofList,
    /// Per blade: every DOF moving its nodes, and its own mode DOFs.
    pub PSE: [DofList; MAXBL],
    pub PSBE: [DofList; MAXBL],
}

impl DofSets {
    pub fn set(&mut self, p: &StructParams, di: &DofIndex, dofs: &Dofs) {
        let f = &dofs.DOF_Flag;
        *self = DofSets::default();
        for i in 0..di.NDOF {
            if f[i] {
                self.Diag[i] = self.SrtPS.n;
                self.SrtPS.push(i);
            }
        }
        let nb = p.NumBl;
        for i in [DOF_Sg, DOF_Sw, DOF_Hv, DOF_R, DOF_P, DOF_Y] {
            if f[i] {
                self.PCE.push(i);
                self.PDE.push(i);
                self.PIE.push(i);
                self.PTE.push(i);
                self.PUE.push(i);
                self.PYE.push(i);
                for k in 0..nb {
                    self.PSE[k].push(i);
                }
            }
        }
        for i in [DOF_TFA1, DOF_TSS1, DOF_TFA2, DOF_TSS2] {
            if f[i] {
                self.PCE.push(i);
                self.PDE.push(i);
                self.PIE.push(i);
                self.PTE.push(i);
                self.PTTE.push(i);
                self.PUE.push(i);
                for k in 0..nb {
                    self.PSE[k].push(i);
                }
            }
        }
        if f[DOF_Yaw] {
            self.PCE.push(DOF_Yaw);
            self.PDE.push(DOF_Yaw);
            self.PIE.push(DOF_Yaw);
            self.PUE.push(DOF_Yaw);
            for k in 0..nb {
                self.PSE[k].push(DOF_Yaw);
            }
        }
        if f[DOF_TFrl] {
            self.PIE.push(DOF_TFrl);
        }
        if f[DOF_RFrl] {
            self.PCE.push(DOF_RFrl);
            self.PDE.push(DOF_RFrl);
            for k in 0..nb {
                self.PSE[k].push(DOF_RFrl);
            }
        }
        for i in [DOF_GeAz, DOF_DrTr] {
            if f[i] {
                self.PCE.push(i);
                for k in 0..nb {
                    self.PSE[k].push(i);
                }
            }
        }
        if nb == 2 && f[di.DOF_Teet] {
            self.PCE.push(di.DOF_Teet);
            for k in 0..nb {
                self.PSE[k].push(di.DOF_Teet);
            }
        }
        for k in 0..nb {
            for i in [di.DOF_BF[k][0], di.DOF_BE[k], di.DOF_BF[k][1], di.DOF_BT[k]] {
                if f[i] {
                    self.PSE[k].push(i);
                    self.PSBE[k].push(i);
                }
            }
        }
    }
}

/// Kinematics of one blade node (or the tip).
#[derive(Debug, Clone, Copy)]
pub struct BladeNodeKin {
    /// Position of the node relative to the undeflected blade root (rS0S), to the apex (rQS)
    /// and absolute (rS).
    pub rS0S: V3,
    pub rQS: V3,
    pub rS: V3,
    /// Absolute velocity.
    pub LinVelES: V3,
    /// QD2T-independent acceleration.
    pub LinAccESt: V3,
    /// Partial velocities `[deriv 0 | deriv 1]`; deriv 1 is not stored (the kinematics sum
    /// the own modes' into LinAccESt, the other DOFs' terms come from the hub's motion, and
    /// nothing else reads it).
    pub PLinVelES: Partials,
    /// Partial angular velocities of the element frame for F1, F2, E1 and (CurveFAST) T1;
    /// the other DOFs share the hub's, PAngVelEH.
    pub PAngVelEM: [V3; 4],
    /// Angular velocity of the element and its QD2T-independent acceleration (CurveFAST
    /// blades only: the element twist inertia of eq. 3.24 needs them).
    pub AngVelEM: V3,
    pub AngAccEMt: V3,
    /// Angular deflection of the element relative to the hub (AngPosHM): the tip only, as in
    /// FAST (CalcOuts reads no other; the other nodes keep zero).
    pub AngPosHM: V3,
}

impl Default for BladeNodeKin {
    fn default() -> Self {
        BladeNodeKin {
            rS0S: Z3,
            rQS: Z3,
            rS: Z3,
            LinVelES: Z3,
            LinAccESt: Z3,
            PLinVelES: ZP,
            PAngVelEM: [Z3; 4],
            AngVelEM: Z3,
            AngAccEMt: Z3,
            AngPosHM: Z3,
        }
    }
}

/// Kinematics of one tower node.
#[derive(Debug, Clone, Copy)]
pub struct TowerNodeKin {
    pub rT0T: V3,
    pub rZT: V3,
    pub rT: V3,
    pub LinVelET: V3,
    pub LinAccETt: V3,
    pub AngVelEF: V3,
    pub AngPosEF: V3,
    pub AngAccEFt: V3,
    pub PLinVelET: Partials,
    pub PAngVelEF: Partials,
}

impl Default for TowerNodeKin {
    fn default() -> Self {
        TowerNodeKin {
            rT0T: Z3,
            rZT: Z3,
            rT: Z3,
            LinVelET: Z3,
            LinAccETt: Z3,
            AngVelEF: Z3,
            AngPosEF: Z3,
            AngAccEFt: Z3,
            PLinVelET: ZP,
            PAngVelEF: ZP,
        }
    }
}

/// The RtHS workspace of [`super::eom::eval`]: the kinematics, partial loads and augmented
/// matrix of the last evaluation (FAST's RtHndSid module), which CalcOuts and AeroDyn's
/// markers read afterwards, and its outputs `y`. Holds no state: the parameters, states and
/// inputs are the evaluation's arguments. Allocated once; an evaluation allocates nothing. A
/// workspace serves the one `StructParams` it was made for (it keeps what did not change).
pub struct RtHS {
    pub di: DofIndex,
    pub cs: CoordSys,
    pub sets: DofSets,
    pub TeetAng: f64,
    pub TeetAngVel: f64,

    // Positions.
    pub rZ: V3,
    pub rZY: V3,
    pub rZT0: V3,
    pub rZO: V3,
    pub rOU: V3,
    pub rOV: V3,
    pub rVIMU: V3,
    pub rVD: V3,
    pub rVP: V3,
    pub rPQ: V3,
    pub rQC: V3,
    pub rOW: V3,
    pub rWI: V3,
    pub rWJ: V3,
    pub rWK: V3,
    pub rPC: V3,
    pub rT0O: V3,
    pub rO: V3,
    pub rV: V3,
    pub rP: V3,
    pub rQ: V3,
    pub rK: V3,

    // Angular velocities, their partials and QD2T-independent accelerations.
    pub PAngVelEX: Partials,
    pub PAngVelEB: Partials,
    pub PAngVelEN: Partials,
    pub PAngVelER: Partials,
    pub PAngVelEL: Partials,
    pub PAngVelEH: Partials,
    pub PAngVelEG: Partials,
    pub PAngVelEA: Partials,
    pub AngVelEX: V3,
    pub AngVelEB: V3,
    pub AngVelEN: V3,
    pub AngVelER: V3,
    pub AngVelEL: V3,
    pub AngVelEH: V3,
    pub AngVelEG: V3,
    pub AngVelEA: V3,
    pub AngPosEX: V3,
    pub AngPosXB: V3,
    pub AngAccEXt: V3,
    pub AngAccEBt: V3,
    pub AngAccENt: V3,
    pub AngAccERt: V3,
    pub AngAccELt: V3,
    pub AngAccEHt: V3,
    pub AngAccEGt: V3,
    pub AngAccEAt: V3,

    // Linear velocities of points, partials and QD2T-independent accelerations.
    pub PLinVelEZ: Partials,
    pub PLinVelEY: Partials,
    pub PLinVelEO: Partials,
    pub PLinVelEU: Partials,
    pub PLinVelEV: Partials,
    pub PLinVelED: Partials,
    pub PLinVelEIMU: Partials,
    pub PLinVelEP: Partials,
    pub PLinVelEQ: Partials,
    pub PLinVelEC: Partials,
    pub PLinVelEW: Partials,
    pub PLinVelEI: Partials,
    pub PLinVelEJ: Partials,
    pub PLinVelEK: Partials,
    pub LinVelEZ: V3,
    pub LinVelXO: V3,
    pub LinVelEIMU: V3,
    pub LinVelEK: V3,
    pub LinAccEYt: V3,
    pub LinAccEOt: V3,
    pub LinAccEUt: V3,
    pub LinAccEVt: V3,
    pub LinAccEDt: V3,
    pub LinAccEIMUt: V3,
    pub LinAccEPt: V3,
    pub LinAccEQt: V3,
    pub LinAccECt: V3,
    pub LinAccEWt: V3,
    pub LinAccEIt: V3,
    pub LinAccEJt: V3,
    pub LinAccEKt: V3,

    /// `blade[k][j]`, `j` = 0..BldNodes, and `BldNodes` = the tip.
    pub blade: Vec<Vec<BladeNodeKin>>,
    /// Velocity of the tip along m2 of the outermost node (for tip-brake drag).
    pub LinVelESm2: [f64; MAXBL],
    pub tower: Vec<TowerNodeKin>,

    // Loads.
    pub FSTipDrag: [V3; MAXBL],
    /// Aerodynamic force and moment per unit length at each blade node, `[k][j]`.
    pub FSAero: Vec<Vec<V3>>,
    pub MMAero: Vec<Vec<V3>>,
    pub FKAero: V3,
    pub MAAero: V3,
    pub PFrcS0B: [PerDof; MAXBL],
    pub PMomH0B: [PerDof; MAXBL],
    pub FrcS0Bt: [V3; MAXBL],
    pub MomH0Bt: [V3; MAXBL],
    pub PFrcPRot: PerDof,
    pub PMomLPRot: PerDof,
    pub FrcPRott: V3,
    pub MomLPRott: V3,
    pub PFrcVGnRt: PerDof,
    pub PMomNGnRt: PerDof,
    pub FrcVGnRtt: V3,
    pub MomNGnRtt: V3,
    pub PFrcWTail: PerDof,
    pub PMomNTail: PerDof,
    pub FrcWTailt: V3,
    pub MomNTailt: V3,
    pub PFrcONcRt: PerDof,
    pub PMomBNcRt: PerDof,
    pub FrcONcRtt: V3,
    pub MomBNcRtt: V3,
    pub PFrcT0Trb: PerDof,
    pub PMomX0Trb: PerDof,
    pub FrcT0Trbt: V3,
    pub MomX0Trbt: V3,
    pub PFrcZAll: PerDof,
    pub PMomXAll: PerDof,
    pub FrcZAllt: V3,
    pub MomXAllt: V3,
    /// The low-speed-shaft moment at the teeter pin including the QD2T terms (MomLPRot).
    pub MomLPRot: V3,

    /// `[M | f]` over all DOFs (only the enabled rows and columns are meaningful).
    pub AugMat: [[f64; MAXDOF + 1]; MAXDOF],
    /// The generator-azimuth row before the known-acceleration adjustments (OgnlGeAzRo).
    pub OgnlGeAzRo: [f64; MAXDOF + 1],
    /// The outputs of the last [`super::eom::eval`]: the accelerations and the values the
    /// next evaluation, the integrator and CalcOuts read.
    pub y: Outputs,
    /// The gearbox-efficiency factor for the shaft-torque sign `GBoxEffSgn` (a cache of
    /// `GBoxEff^SgnPrvLSTQ`).
    GBoxEffFac: f64,
    GBoxEffSgn: Option<u64>,
    /// Set once a small-angle violation has been reported.
    pub warned_large_rotation: bool,
    /// The DOF flags `sets` was built from (SetEnabledDOFIndexArrays reruns only when a
    /// controller switches a DOF).
    sets_flags: Option<[bool; MAXDOF]>,
    /// The state, blade pitch and DOF flags the kinematics in this workspace were computed
    /// for ([`super::eom::motions`]); `eval` recomputes them when they differ.
    kin_key: Option<KinKey>,
    /// The platform and tower QT, QDT and liveness the tower nodes were last computed for.
    twr_key: Option<[u64; 3 * DOF_Yaw]>,
    /// Per blade: whether the last kinematics stored the hub DOFs' PLinVelES at every node
    /// (else at the tip only; see [`RtHS::plinvel_es`]).
    hub_at_nodes: [bool; MAXBL],
    /// The compacted `[M | f]` of the enabled DOFs that Gauss solves (only the first
    /// `n x (n + 1)` entries are written and read).
    sys: [[f64; MAXDOF + 1]; MAXDOF],
    /// The gearbox ratio (FixHSSBrTq needs it with the AugMat it modifies).
    pub GBRatio: f64,
}

/// What the kinematics of a workspace were computed from, compared bit for bit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct KinKey {
    q: [u64; MAXDOF],
    qd: [u64; MAXDOF],
    pitch: [u64; MAXBL],
    flags: [bool; MAXDOF],
}

impl KinKey {
    pub(super) fn new(q: &[f64; MAXDOF], qd: &[f64; MAXDOF], pitch: &[f64; MAXBL], flags: &[bool; MAXDOF]) -> Self {
        KinKey { q: q.map(f64::to_bits), qd: qd.map(f64::to_bits), pitch: pitch.map(f64::to_bits), flags: *flags }
    }
}

/// The outputs of one evaluation of the equations of motion ([`super::eom::eval`]).
#[derive(Debug, Clone, Copy)]
pub struct Outputs {
    /// DOF accelerations (FAST's QD2T; zero for the disabled DOFs).
    pub QD2T: [f64; MAXDOF],
    /// Sign of the low-speed-shaft torque about e1 (+1 or -1): the next evaluation's
    /// SgnPrvLSTQ, once the caller updates its other states.
    pub SgnLSTQ: f64,
    /// Tower-top acceleration along b1 (FAST sums the enabled tower and platform DOFs'
    /// terms): what PitchCntrl reads as TwrAccel at the next control call.
    pub TwrAccel: f64,
    /// The gearbox-efficiency factor this evaluation used (`GBoxEff^SgnPrvLSTQ`).
    pub GBoxEffFac: f64,
}

impl Default for Outputs {
    fn default() -> Self {
        Outputs { QD2T: [0.0; MAXDOF], SgnLSTQ: 1.0, TwrAccel: 0.0, GBoxEffFac: 1.0 }
    }
}

mod forces;
mod kinematics;
mod solve;

pub use solve::{gauss, ldlt};

#[inline]
fn cross(a: &V3, b: &V3) -> V3 {
    a.cross(b)
}

#[inline]
fn pangvel_em(di: &DofIndex, n: &BladeNodeKin, pH: &Partials, k: usize, i: usize) -> V3 {
    if i == di.DOF_BF[k][0] {
        n.PAngVelEM[0]
    } else if i == di.DOF_BF[k][1] {
        n.PAngVelEM[1]
    } else if i == di.DOF_BE[k] {
        n.PAngVelEM[2]
    } else if i == di.DOF_BT[k] {
        n.PAngVelEM[3]
    } else {
        pH[i][0]
    }
}

impl RtHS {
    pub fn new(p: &StructParams) -> Self {
        let nb = p.BldNodes;
        RtHS {
            di: p.dof_index(),
            cs: CoordSys::new(p),
            sets: DofSets::default(),
            TeetAng: 0.0,
            TeetAngVel: 0.0,
            rZ: Z3,
            rZY: Z3,
            rZT0: Z3,
            rZO: Z3,
            rOU: Z3,
            rOV: Z3,
            rVIMU: Z3,
            rVD: Z3,
            rVP: Z3,
            rPQ: Z3,
            rQC: Z3,
            rOW: Z3,
            rWI: Z3,
            rWJ: Z3,
            rWK: Z3,
            rPC: Z3,
            rT0O: Z3,
            rO: Z3,
            rV: Z3,
            rP: Z3,
            rQ: Z3,
            rK: Z3,
            PAngVelEX: ZP,
            PAngVelEB: ZP,
            PAngVelEN: ZP,
            PAngVelER: ZP,
            PAngVelEL: ZP,
            PAngVelEH: ZP,
            PAngVelEG: ZP,
            PAngVelEA: ZP,
            AngVelEX: Z3,
            AngVelEB: Z3,
            AngVelEN: Z3,
            AngVelER: Z3,
            AngVelEL: Z3,
            AngVelEH: Z3,
            AngVelEG: Z3,
            AngVelEA: Z3,
            AngPosEX: Z3,
            AngPosXB: Z3,
            AngAccEXt: Z3,
            AngAccEBt: Z3,
            AngAccENt: Z3,
            AngAccERt: Z3,
            AngAccELt: Z3,
            AngAccEHt: Z3,
            AngAccEGt: Z3,
            AngAccEAt: Z3,
            PLinVelEZ: ZP,
            PLinVelEY: ZP,
            PLinVelEO: ZP,
            PLinVelEU: ZP,
            PLinVelEV: ZP,
            PLinVelED: ZP,
            PLinVelEIMU: ZP,
            PLinVelEP: ZP,
            PLinVelEQ: ZP,
            PLinVelEC: ZP,
            PLinVelEW: ZP,
            PLinVelEI: ZP,
            PLinVelEJ: ZP,
            PLinVelEK: ZP,
            LinVelEZ: Z3,
            LinVelXO: Z3,
            LinVelEIMU: Z3,
            LinVelEK: Z3,
            LinAccEYt: Z3,
            LinAccEOt: Z3,
            LinAccEUt: Z3,
            LinAccEVt: Z3,
            LinAccEDt: Z3,
            LinAccEIMUt: Z3,
            LinAccEPt: Z3,
            LinAccEQt: Z3,
            LinAccECt: Z3,
            LinAccEWt: Z3,
            LinAccEIt: Z3,
            LinAccEJt: Z3,
            LinAccEKt: Z3,
            blade: vec![vec![BladeNodeKin::default(); nb + 1]; p.NumBl],
            LinVelESm2: [0.0; MAXBL],
            tower: vec![TowerNodeKin::default(); p.TwrNodes],
            FSTipDrag: [Z3; MAXBL],
            FSAero: vec![vec![Z3; nb]; p.NumBl],
            MMAero: vec![vec![Z3; nb]; p.NumBl],
            FKAero: Z3,
            MAAero: Z3,
            PFrcS0B: [ZD; MAXBL],
            PMomH0B: [ZD; MAXBL],
            FrcS0Bt: [Z3; MAXBL],
            MomH0Bt: [Z3; MAXBL],
            PFrcPRot: ZD,
            PMomLPRot: ZD,
            FrcPRott: Z3,
            MomLPRott: Z3,
            PFrcVGnRt: ZD,
            PMomNGnRt: ZD,
            FrcVGnRtt: Z3,
            MomNGnRtt: Z3,
            PFrcWTail: ZD,
            PMomNTail: ZD,
            FrcWTailt: Z3,
            MomNTailt: Z3,
            PFrcONcRt: ZD,
            PMomBNcRt: ZD,
            FrcONcRtt: Z3,
            MomBNcRtt: Z3,
            PFrcT0Trb: ZD,
            PMomX0Trb: ZD,
            FrcT0Trbt: Z3,
            MomX0Trbt: Z3,
            PFrcZAll: ZD,
            PMomXAll: ZD,
            FrcZAllt: Z3,
            MomXAllt: Z3,
            MomLPRot: Z3,
            AugMat: [[0.0; MAXDOF + 1]; MAXDOF],
            OgnlGeAzRo: [0.0; MAXDOF + 1],
            y: Outputs::default(),
            GBoxEffFac: 1.0,
            GBoxEffSgn: None,
            warned_large_rotation: false,
            sets_flags: None,
            kin_key: None,
            twr_key: None,
            hub_at_nodes: [true; MAXBL],
            sys: [[0.0; MAXDOF + 1]; MAXDOF],
            GBRatio: p.GBRatio,
        }
    }

    /// SetEnabledDOFIndexArrays when the DOF flags changed, then the kinematics at (`QT`,
    /// `QDT`) with blade pitch `BlPitch`, unless this workspace already holds exactly those.
    pub(super) fn motions(&mut self, p: &StructParams, dofs: &Dofs, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF], BlPitch: &[f64; MAXBL], time: f64) {
        let key = KinKey::new(QT, QDT, BlPitch, &dofs.DOF_Flag);
        if self.kin_key == Some(key) {
            return;
        }
        if self.sets_flags != Some(dofs.DOF_Flag) {
            self.sets.set(p, &self.di, dofs);
            self.sets_flags = Some(dofs.DOF_Flag);
        }
        self.kinematics(p, QT, QDT, BlPitch);
        if let Some(what) = self.cs.large_rotation {
            if !self.warned_large_rotation {
                self.warned_large_rotation = true;
                log::warn!(
                    "small angle assumption violated in SmllRotTrans at t = {time:.4} s due to a large {what}; \
                     the solution may be inaccurate (further warnings suppressed)"
                );
            }
        }
        self.kin_key = Some(key);
    }

    /// The partial linear velocity of blade node (k, j) for DOF `i` (FAST's PLinVelES(K,J,I,0)):
    /// the stored one where the kinematics stored it (always for the blade's own modes and the
    /// platform translations); otherwise, for the hub
    /// DOFs v_Q + w_H x r_QS, the same operations the kinematics use (which store it at every
    /// node only when the assembly reads it there, see [`RtHS::hub_by_moments`]).
    #[inline]
    pub fn plinvel_es(&self, k: usize, j: usize, i: usize) -> V3 {
        if self.hub_at_nodes[k] {
            return self.blade[k][j].PLinVelES[i][0];
        }
        let (di, n) = (&self.di, &self.blade[k][j]);
        let own = i == di.DOF_BF[k][0] || i == di.DOF_BF[k][1] || i == di.DOF_BE[k] || i == di.DOF_BT[k];
        if own || i == DOF_Sg || i == DOF_Sw || i == DOF_Hv {
            n.PLinVelES[i][0]
        } else {
            self.PLinVelEQ[i][0] + cross(&self.PAngVelEH[i][0], &n.rQS)
        }
    }

    /// The partial angular velocity of blade element (k, j) for DOF `i` (FAST's PAngVelEM).
    #[inline]
    pub fn pangvel_em(&self, k: usize, j: usize, i: usize) -> V3 {
        pangvel_em(&self.di, &self.blade[k][j], &self.PAngVelEH, k, i)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// FAST's Gauss loop order (column by column), the reference for [`gauss`].
    fn gauss_fast_order(a: &mut [[f64; MAXDOF + 1]; MAXDOF], n: usize) {
        let naug = n + 1;
        for l in 0..n {
            let piv = a[l][l];
            for i in (l + 1)..naug {
                a[l][i] /= piv;
                let ali = a[l][i];
                for j in 0..n {
                    if j != l {
                        a[j][i] -= a[j][l] * ali;
                    }
                }
            }
        }
    }

    /// Deterministic uniform numbers in [-0.5, 0.5) (xorshift64).
    fn uniform(mut seed: u64) -> impl FnMut() -> f64 {
        move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        }
    }

    #[test]
    fn gauss_row_order_is_bitwise_fast_order_and_solves() {
        let mut rnd = uniform(0x2545_f491_4f6c_dd1du64);
        for n in [1usize, 2, 5, 13, MAXDOF] {
            let mut a = [[0.0; MAXDOF + 1]; MAXDOF];
            for r in 0..n {
                for c in 0..n {
                    a[r][c] = rnd();
                }
                a[r][r] += n as f64;
                a[r][n] = rnd() * 10.0;
            }
            let orig = a;
            let mut b = a;
            gauss(&mut a, n);
            gauss_fast_order(&mut b, n);
            for r in 0..n {
                assert_eq!(a[r][n].to_bits(), b[r][n].to_bits(), "n = {n}, row {r}");
            }
            for r in 0..n {
                let lhs: f64 = (0..n).map(|c| orig[r][c] * a[c][n]).sum();
                assert!((lhs - orig[r][n]).abs() < 1e-10, "n = {n}: residual {}", lhs - orig[r][n]);
            }
        }
    }

    #[test]
    fn ldlt_solves_symmetric_systems_and_refuses_indefinite_ones() {
        let mut rnd = uniform(0x9e37_79b9_7f4a_7c15u64);
        for n in [1usize, 2, 5, 13, MAXDOF] {
            // B B^T + n I is symmetric positive definite
            let b: Vec<Vec<f64>> = (0..n).map(|_| (0..n).map(|_| rnd()).collect()).collect();
            let mut a = [[0.0; MAXDOF + 1]; MAXDOF];
            for r in 0..n {
                for c in 0..n {
                    a[r][c] = (0..n).map(|k| b[r][k] * b[c][k]).sum::<f64>() + if r == c { n as f64 } else { 0.0 };
                }
                a[r][n] = rnd() * 10.0;
            }
            let orig = a;
            let mut g = a;
            assert!(ldlt(&mut a, n));
            gauss(&mut g, n);
            for r in 0..n {
                let lhs: f64 = (0..n).map(|c| orig[r][c] * a[c][n]).sum();
                assert!((lhs - orig[r][n]).abs() < 1e-10, "n = {n}: residual {}", lhs - orig[r][n]);
                assert!((a[r][n] - g[r][n]).abs() < 1e-12 * (1.0 + g[r][n].abs()), "n = {n}: LDL^T and Gauss differ");
            }
        }
        let mut a = [[0.0; MAXDOF + 1]; MAXDOF];
        a[0][0] = 1.0;
        a[1][0] = 2.0;
        a[0][1] = 2.0;
        a[1][1] = 1.0;
        assert!(!ldlt(&mut a, 2), "an indefinite matrix has a negative pivot");
    }

    /// A DOF that is off but turning at a set rate (a fixed-speed rotor) still moves the
    /// blades, while one that is off and still contributes nothing.
    #[test]
    fn disabled_dof_moving_at_a_set_rate_still_moves_the_blades() {
        let mut p = StructParams::blank(3, 2, 2);
        p.BldFlexL = 30.0;
        p.RNodes = vec![10.0, 20.0];
        p.HubRad = 1.5;
        p.RefTwrHt = 80.0;
        let mut r = RtHS::new(&p);
        let q = [0.0; MAXDOF];
        let mut qd = [0.0; MAXDOF];
        r.kinematics(&p, &q, &qd, &[0.0; MAXBL]);
        assert_eq!(r.blade[0][p.BldNodes].LinVelES.norm(), 0.0);
        qd[DOF_GeAz] = 2.0;
        r.kinematics(&p, &q, &qd, &[0.0; MAXBL]);
        let tip = &r.blade[0][p.BldNodes];
        let speed = tip.LinVelES.norm();
        assert!((speed - 2.0 * (p.BldFlexL + p.HubRad)).abs() < 1e-9, "tip speed {speed}");
        // centripetal acceleration toward the shaft
        let acc = tip.LinAccESt.norm();
        assert!((acc - 4.0 * (p.BldFlexL + p.HubRad)).abs() < 1e-9, "tip acceleration {acc}");
    }
}
