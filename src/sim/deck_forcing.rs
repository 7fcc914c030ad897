//! The aerodynamics and controls of a deck as the time loop sees them: AeroDyn (filled from
//! the RtHS kinematics as FAST.f90's RtHS fills ADAeroMarkers and ADInterfaceComponents) and
//! ServoDyn (Control, Teeter, RFurling, TFurling, DrvTrTrq, tip brakes, HSS brake).

#![allow(non_snake_case)]

use nalgebra::{Matrix3, Vector3};

use crate::aero::{AeroDyn, AeroMarkers, Marker};
use crate::control::{ControlInput, ServoDyn};
use crate::output::calcouts::OutputInputs;
use crate::structure::coords::V3;
use crate::structure::params::*;
use crate::structure::eom::OtherStates;
use crate::structure::rths::{Forcing, Loads, RtHS, StructInputs};

use super::SimForcing;

/// FAST's internal frame to AeroDyn's: `(x, -z, y)`.
#[inline]
fn ad(v: &V3) -> Vector3<f64> {
    Vector3::new(v.x, -v.z, v.y)
}

/// A position in AeroDyn's frame (origin at the nominal tower base: `- PtfmRef` on z).
#[inline]
fn ad_pos(v: &V3, ptfm_ref: f64) -> Vector3<f64> {
    Vector3::new(v.x, -v.z, v.y - ptfm_ref)
}

/// An orientation whose rows are the given FAST vectors, converted.
#[inline]
fn rows(a: &V3, b: &V3, c: &V3) -> Matrix3<f64> {
    let (a, b, c) = (ad(a), ad(b), ad(c));
    Matrix3::new(a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z)
}

/// AeroDyn and ServoDyn for one run.
pub struct DeckForcing {
    pub aero: Option<AeroDyn>,
    pub servo: ServoDyn,
    pub markers: AeroMarkers,
    /// Hub height (FASTHH), for the hub-height wind the controllers and outputs read.
    pub FASTHH: f64,
    /// AeroDyn's element file (`.elm`), written at every output time when some element is PRINT.
    pub elm: Option<(std::path::PathBuf, std::io::BufWriter<std::fs::File>)>,
    pub PtfmRef: f64,
    pub NumBl: usize,
    /// Aerodynamic-centre offsets (rSAerCenn1, rSAerCenn2) per blade and node.
    pub aer_cen: Vec<Vec<(f64, f64)>>,
    yaw_warned: bool,
}

impl DeckForcing {
    pub fn new(aero: Option<AeroDyn>, servo: ServoDyn, p: &StructParams, FASTHH: f64) -> Self {
        let nelm = p.BldNodes;
        DeckForcing {
            aero,
            servo,
            markers: AeroMarkers::new(p.NumBl, nelm),
            FASTHH,
            elm: None,
            PtfmRef: p.PtfmRef,
            NumBl: p.NumBl,
            aer_cen: p.blades.iter().map(|b| b.rSAerCenn1.iter().zip(&b.rSAerCenn2).map(|(&a, &b)| (a, b)).collect()).collect(),
            yaw_warned: false,
        }
    }

    fn hub_wind(&self, time: f64) -> Option<[f64; 3]> {
        self.aero.as_ref().and_then(|a| a.undisturbed_wind(time, &[0.0, 0.0, self.FASTHH]).ok())
    }

    /// FAST's RtHS marker block: blade elements at their aerodynamic centres with the
    /// element frames te1..te3 and the node velocities; blade roots, hub, rotor-furl,
    /// nacelle and tower components.
    fn fill_markers(&mut self, r: &RtHS, p_ref: f64) {
        let cs = &r.cs;
        for k in 0..self.NumBl {
            for (j, m) in self.markers.blade[k].iter_mut().enumerate() {
                let n = &r.blade[k][j];
                let t = &cs.nodes[k][j];
                let (c1, c2) = self.aer_cen[k][j];
                let rAerCen = n.rS + t.n1 * c1 + t.n2 * c2;
                m.position = ad_pos(&rAerCen, p_ref);
                m.orientation = rows(&t.te1, &t.te2, &t.te3);
                m.translation_vel = ad(&n.LinVelES);
            }
            let root = &mut self.markers.blade_root[k];
            root.orientation = rows(&cs.i1[k], &cs.i2[k], &cs.i3[k]);
        }
        self.markers.hub = Marker { position: ad_pos(&r.rP, p_ref), orientation: rows(&cs.e1, &cs.e2, &cs.e3), translation_vel: Vector3::zeros(), rotation_vel: ad(&r.AngVelEL) };
        self.markers.rotor_furl = Marker { position: ad_pos(&r.rV, p_ref), orientation: rows(&cs.c1, &(-cs.c3), &cs.c2), translation_vel: Vector3::zeros(), rotation_vel: ad(&r.AngVelER) };
        self.markers.nacelle = Marker { position: ad_pos(&r.rO, p_ref), orientation: rows(&cs.d1, &(-cs.d3), &cs.d2), translation_vel: Vector3::zeros(), rotation_vel: ad(&r.AngVelEN) };
        self.markers.tower.position = ad_pos(&r.rZ, p_ref);
        self.markers.tower.rotation_vel = ad(&r.AngVelEX);
    }
}

impl DeckForcing {
    /// FAST.f90's RtHS call of TFinAero: the fin's centre of pressure `(rK1, -rK3, rK2)` and
    /// its velocity along p1, -p3, p2; the wind with the tower disturbance at AeroDyn's time
    /// and the CL/CD of airfoil TFinNFoil (CLCD).
    fn tail_fin(&mut self, time: f64, kin: &RtHS, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF]) -> crate::Result<crate::control::TFinOutput> {
        use crate::control::TFinInput;
        let aero = self.aero.as_ref().expect("called with AeroDyn");
        let cs = &kin.cs;
        let arr = |v: &V3| [v.x, v.y, v.z];
        let v = &kin.LinVelEK;
        let u = TFinInput {
            TFinCPxi: kin.rK.x,
            TFinCPyi: -kin.rK.z,
            TFinCPzi: kin.rK.y,
            TFinCPVx: v.dot(&cs.p1),
            TFinCPVy: -v.dot(&cs.p3),
            TFinCPVz: v.dot(&cs.p2),
            p1: arr(&cs.p1),
            p2: arr(&cs.p2),
            p3: arr(&cs.p3),
            c1: arr(&cs.c1),
            TFrlDef: QT[DOF_TFrl],
            TFrlRate: QDT[DOF_TFrl],
            PtfmRef: self.PtfmRef,
            AirDens: aero.air_density(),
            AvgInfl: Some(aero.avg_infl()),
        };
        let foils = &aero.params.airfoils;
        let mut wind = |pos: [f64; 3]| -> crate::Result<[f64; 3]> {
            aero.wind_with_disturbance(&pos).map_err(|e| crate::Error::Sim(crate::error::SimError { time, dof: "TFinAero".into(), reason: format!("tail-fin wind: {e}") }))
        };
        let mut clcd = |alpha: f64, nfoil: i32| -> crate::Result<(f64, f64, f64)> {
            let k = usize::try_from(nfoil - 1).ok().filter(|&k| k < foils.len()).ok_or_else(|| {
                crate::Error::Unsupported(format!("TFinNFoil = {nfoil} names no AeroDyn airfoil"))
            })?;
            if foils[k].num_tables() > 1 {
                return Err(crate::Error::Unsupported("a multi-table tail-fin airfoil (TFinNFoil) is not supported".into()));
            }
            let mut multab = 0.0;
            crate::aero::airfoil::clcd(&foils[k], k, alpha, &mut multab).map_err(|o| {
                crate::Error::Sim(crate::error::SimError { time, dof: "TFinAero".into(), reason: format!("tail-fin angle of attack {} deg is outside the table of airfoil {}", o.alpha_deg, o.foil + 1) })
            })
        };
        self.servo.tfin_aero(time, &u, &mut wind, &mut clcd)
    }
}

impl Forcing for DeckForcing {
    fn control(&mut self, time: f64, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF], other: &OtherStates, inputs: &mut StructInputs, dofs: &mut Dofs) -> crate::Result<()> {
        let hh = self.hub_wind(time);
        let nb = self.NumBl;
        let u = ControlInput {
            ZTime: time,
            YawDOF: dofs.DOF_Flag[DOF_Yaw],
            QT_Yaw: QT[DOF_Yaw],
            QDT_Yaw: QDT[DOF_Yaw],
            QT_PtfmYaw: QT[DOF_Y],
            HHWndVec: hh,
            BlPitch: &inputs.BlPitch[..nb],
            QDT_GeAz: QDT[DOF_GeAz],
            TwrAccel: other.TwrAccel,
        };
        let (yaw_pos_com, _, set_yaw_states) = self.servo.control_in_place(&u)?;
        inputs.BlPitch[..nb].copy_from_slice(&self.servo.x.BlPitchCom[..nb]);
        if set_yaw_states {
            if (yaw_pos_com - QT[DOF_Yaw]).abs() > 1e-12 && !self.yaw_warned {
                self.yaw_warned = true;
                log::warn!("t = {time:.3} s: commanded yaw motion with the yaw DOF disabled is not applied yet (yaw stays at {:.3} deg)", QT[DOF_Yaw].to_degrees());
            }
        } else {
            inputs.YawNeut = self.servo.x.YawNeut;
            inputs.YawRateNeut = self.servo.x.YawRateNeut;
        }
        Ok(())
    }

    fn loads(&mut self, time: f64, kin: &RtHS, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF], loads: &mut Loads) -> crate::Result<()> {
        let p_ref = self.PtfmRef;
        if let Some(aero) = self.aero.as_ref() {
            // Between aerodynamic steps AeroDyn returns its last loads without reading the
            // markers (the corrector and later Runge-Kutta stages): skip filling them.
            if aero.reads_markers(time) {
                self.fill_markers(kin, p_ref);
            }
            let aero = self.aero.as_mut().expect("checked");
            let l = aero.calculate_loads(time, &self.markers)?;
            for (k, blade) in l.blade.iter().enumerate().take(self.NumBl) {
                for (j, e) in blade.iter().enumerate().take(loads.blade[k].len()) {
                    loads.blade[k][j] = [e.force[0], e.force[1], e.moment[2]];
                }
            }
            loads.CompAero = true;
            let rot_spd = QDT[DOF_GeAz] + QDT[DOF_DrTr];
            for k in 0..self.NumBl {
                loads.TBDrCon[k] = self.servo.tip_brake_drcon(k, time, rot_spd);
            }
            if self.servo.p.tfin.TFinMod != 0 {
                let t = self.tail_fin(time, kin, QT, QDT)?;
                loads.TFinKFx = t.TFinKFx;
                loads.TFinKFy = t.TFinKFy;
                loads.TFinKMz = t.TFinKMz;
            }
        } else {
            loads.CompAero = false;
        }
        let (teet, rfrl, tfrl, dt) = self.servo.rths_loads(time, kin.TeetAng, kin.TeetAngVel, QT[DOF_RFrl], QDT[DOF_RFrl], QT[DOF_TFrl], QDT[DOF_TFrl], QDT[DOF_GeAz])?;
        loads.TeetMom = teet;
        loads.RFrlMom = rfrl;
        loads.TFrlMom = tfrl;
        loads.GBoxTrq = dt.GBoxTrq;
        Ok(())
    }

    fn hss_brake_deployed(&self, time: f64) -> bool {
        self.servo.hss_brake_fix_needed(time, true)
    }

    fn hss_brake_torque_applied(&self) -> f64 {
        self.servo.x.HSSBrTrqC
    }

    fn set_hss_brake_torque(&mut self, torque: f64, _locked: bool) {
        self.servo.x.HSSBrTrq = torque;
    }
}

impl SimForcing for DeckForcing {
    fn measures_every_step(&self) -> bool {
        self.servo.bladed.is_some()
    }

    fn measured(&mut self, outs: &crate::output::calcouts::AllOuts) {
        if let Some(b) = &self.servo.bladed {
            b.borrow_mut().measure(outs);
        }
    }

    fn after_output(&mut self, _time: f64) -> crate::Result<()> {
        if let (Some((path, w)), Some(ad)) = (self.elm.as_mut(), self.aero.as_ref()) {
            // Rows go out before AeroDyn's next calculation, so they carry its last time, as FAST's do.
            ad.write_elm_row(w, "\r\n")
                .and_then(|_| std::io::Write::flush(w))
                .map_err(|e| crate::Error::io(path, e))?;
        }
        Ok(())
    }

    fn output_inputs(&mut self, time: f64, rths: &RtHS) -> OutputInputs {
        let _ = rths;
        let x = &self.servo.x;
        OutputInputs {
            HHWndVec: self.hub_wind(time),
            TFinAOA: x.tfin.TFinAOA,
            TFinCL: x.tfin.TFinCL,
            TFinCD: x.tfin.TFinCD,
            TFinQ: x.tfin.TFinQ,
            TFinKFx: x.tfin.TFinKFx,
            TFinKFy: x.tfin.TFinKFy,
            HSSBrTrq: x.HSSBrTrq,
            GenTrq: x.GenTrq,
            ElecPwr: x.ElecPwr,
        }
    }
}
